"""What a synthetic drive is made of: the scenario, its vehicles and its camera shake (data only).

Road coordinates used throughout the package: ``s`` is the arclength along the ego lane centre
(positive in the ego vehicle's driving direction) and ``d`` the lateral offset from the ego lane
centre, positive to the ego vehicle's right. Lane ``k`` has its centre at ``d = k * lane_width_m``.
The ego lane is the one the ego vehicle starts in; ``Scenario.ego_lane_change`` may move it off.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from stages.camera import CameraModel

Weather = Literal["sunny", "overcast", "foggy"]
# "dots": raised pavement markers (Botts' dots) instead of paint: round, 0.1 m, every 1.2 m (4 ft).
MarkingStyle = Literal["solid", "dashed", "dots", "none"]
WEATHERS: tuple[str, ...] = ("sunny", "overcast", "foggy")
# 2023-11-14T22:13:20Z: any fixed instant will do, it only has to be the same for every run.
DEFAULT_START_NS = 1_700_000_000_000_000_000


def default_camera() -> CameraModel:
    """640x360 pinhole, 60 deg horizontal FOV, 1.2 m high; the pitch puts the horizon at ~45 % height."""
    return CameraModel.from_fov(640, 360, 60.0, mounting_height_m=1.2, pitch_rad=0.035)


@dataclass(frozen=True)
class LaneChange:
    """A smooth (raised-cosine) lateral move of a vehicle (e.g. a cut-in) or of the ego vehicle."""

    start_s: float  # time since the start of the drive
    duration_s: float
    target_lateral_m: float  # road-frame d at the end of the manoeuvre


@dataclass(frozen=True)
class SpeedChange:
    """A smooth (raised-cosine) change of a vehicle's speed relative to the ego vehicle: from its
    ``rel_speed_mps`` to ``target_rel_speed_mps`` over ``duration_s`` from ``start_s``."""

    start_s: float
    duration_s: float
    target_rel_speed_mps: float


@dataclass(frozen=True)
class VehicleSpec:
    """One vehicle moving at a constant speed relative to the ego vehicle (or changing it once).

    ``gap_m`` is measured along the road in the camera's viewing direction, from the camera to the
    vehicle's nearest face (for a rear camera: behind the ego vehicle). ``rel_speed_mps`` is the rate of
    change of that gap (negative = closing). ``lateral_m`` is the road-frame ``d`` of the vehicle's
    centre (positive to the ego vehicle's right).
    """

    track_id: int
    label: Literal["car", "truck"] = "car"
    size_m: tuple[float, float, float] = (1.8, 1.5, 4.5)  # width, height, length
    colour_bgr: tuple[int, int, int] = (40, 40, 160)
    gap_m: float = 20.0
    rel_speed_mps: float = 0.0
    lateral_m: float = 0.0
    lane_change: LaneChange | None = None
    speed_change: SpeedChange | None = None

    @property
    def width_m(self) -> float:
        return self.size_m[0]

    @property
    def height_m(self) -> float:
        return self.size_m[1]

    @property
    def length_m(self) -> float:
        return self.size_m[2]


@dataclass(frozen=True)
class ShakeSpec:
    """Camera shake: an oscillating principal-point shift, an oscillating pitch and per-frame jitter.

    The shift is applied as a principal-point offset, the pitch as a real camera rotation (the
    camera looks further down for positive pitch). Phases are drawn from the scenario seed.
    """

    shift_amplitude_px: tuple[float, float] = (1.5, 2.0)  # (x, y) amplitude of the shift oscillation
    shift_frequency_hz: float = 2.1
    pitch_amplitude_rad: float = 0.004
    pitch_frequency_hz: float = 1.3
    jitter_px: float = 0.4  # standard deviation of white, per-frame shift jitter (x and y)

    @classmethod
    def bumps(cls, pitch_amplitude_rad: float, pitch_frequency_hz: float) -> ShakeSpec:
        """Road bumps: a pitch oscillation only (the camera is rigid, its image does not shift)."""
        return cls((0.0, 0.0), 0.0, pitch_amplitude_rad, pitch_frequency_hz, 0.0)


@dataclass(frozen=True)
class Scenario:
    """A complete, deterministic description of one synthetic drive."""

    name: str
    seed: int = 0
    n_frames: int = 150
    fps: float = 30.0
    camera: CameraModel = field(default_factory=default_camera)
    curvature: float = 0.0  # 1/m, positive curves to the right, 0 = straight
    lane_width_m: float = 3.5
    n_lanes: int = 3
    ego_lane: int = 1  # index of the ego lane counted from the left, 0-based
    # One style per lane boundary, left to right; None: outer boundaries solid, inner ones dashed.
    marking_styles: tuple[MarkingStyle, ...] | None = None
    dash_m: tuple[float, float] = (3.0, 9.0)  # dash length, gap length
    marking_width_m: float = 0.15
    ego_speed_mps: float = 20.0
    # The ego vehicle's own lane change (road-frame d from 0, its starting lane centre, to the target);
    # the camera moves and turns with it.
    ego_lane_change: LaneChange | None = None
    vehicles: tuple[VehicleSpec, ...] = ()
    shake: ShakeSpec | None = None
    weather: Weather = "sunny"
    noise_sigma: float = 2.0  # sensor noise, grey levels
    # The ego vehicle's bonnet at the bottom of the image, as most dashcams see it: the fraction of
    # the image height it covers at the centre (0 = none). It is fixed to the camera, so it does not
    # move with shake or ego motion; it is not in the ground truth (it occludes what is under it).
    hood_fraction: float = 0.0
    # Light that is not weather (replay.synth.lighting): "day", "dusk" or "glare" (a low sun ahead).
    lighting: str = "day"
    start_ns: int = DEFAULT_START_NS
    # Ground-truth lane polylines start this far from the camera (a wide rear camera sees the road
    # from about 1 m; 3 m suits a windscreen camera).
    lane_truth_near_m: float = 3.0

    def __post_init__(self) -> None:
        if self.weather not in WEATHERS:
            raise ValueError(f"weather must be one of {WEATHERS}, got {self.weather!r}")
        if self.n_frames < 0 or self.fps <= 0:
            raise ValueError(f"need n_frames >= 0 and fps > 0, got {self.n_frames}, {self.fps}")
        if not 0 <= self.ego_lane < self.n_lanes:
            raise ValueError(f"ego_lane {self.ego_lane} outside 0..{self.n_lanes - 1}")
        if self.marking_styles is not None and len(self.marking_styles) != self.n_lanes + 1:
            raise ValueError(f"need {self.n_lanes + 1} marking styles, got {len(self.marking_styles)}")
        if not 0.0 <= self.hood_fraction < 0.5:
            raise ValueError(f"hood_fraction must be in [0, 0.5), got {self.hood_fraction}")
        if self.noise_sigma < 0:
            raise ValueError(f"noise_sigma must be >= 0, got {self.noise_sigma}")
        if self.lighting not in ("day", "dusk", "glare"):
            raise ValueError(f"lighting must be 'day', 'dusk' or 'glare', got {self.lighting!r}")
        if not 0.0 < self.lane_truth_near_m < 80.0:
            raise ValueError(f"lane_truth_near_m must be in (0, 80), got {self.lane_truth_near_m}")
        if self.ego_lane_change is not None:
            bounds = self.boundary_offsets()
            if not bounds[0] < self.ego_lane_change.target_lateral_m < bounds[-1]:
                raise ValueError(f"ego lane change target outside the road {bounds[0]}..{bounds[-1]} m")
        ids = [v.track_id for v in self.vehicles]
        if len(set(ids)) != len(ids):
            raise ValueError(f"track ids must be unique, got {ids}")

    def boundary_offsets(self) -> tuple[float, ...]:
        """Road-frame d of every lane boundary, left to right (ego vehicle's view)."""
        w = self.lane_width_m
        return tuple((k - self.ego_lane - 0.5) * w for k in range(self.n_lanes + 1))

    def boundary_styles(self) -> tuple[MarkingStyle, ...]:
        """Marking style of every lane boundary, left to right."""
        if self.marking_styles is not None:
            return self.marking_styles
        inner: tuple[MarkingStyle, ...] = ("dashed",) * (self.n_lanes - 1)
        return ("solid", *inner, "solid")

    def timestamp_ns(self, index: int) -> int:
        """Capture time of frame ``index``."""
        return self.start_ns + round(index * 1e9 / self.fps)
