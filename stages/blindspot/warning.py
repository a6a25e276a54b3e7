"""Distance, relative speed, time to collision and the warning level (Lee & Park 2025, formulas 11-13).

Per tracked object:

- distance ``d_n``: the ground-plane range of the box's bottom centre, undistorted and projected
  with the current pitch (formula 6, ``stages/blindspot/vanishing.py``); for a rear camera the range
  behind the ego vehicle. Through a lens that bends rows (fisheye, barrel) the bottom centre is
  not on the vehicle's near face: ``contact_pixel`` takes the face's outer corner there. A box seen
  whole that then runs out of the image's side measures no range (its face is passing the camera):
  the range coasts on the track's filter, through 0 for a vehicle drawing alongside, and it keeps
  the zone it was seen whole in (a fisheye's ego boundaries run outside the image near its
  bottom, where the cut box's bottom would read as the ego lane).
- relative speed ``v_rel = (d_n - d_{n-1}) * f`` (formula 11, f the frame rate). The raw difference
  of two noisy ranges is useless at 30 fps (1 px of box jitter at 20 m is ~0.5 m, i.e. 15 m/s), so,
  as the paper smooths it by the track's filter, each track carries a constant-velocity Kalman
  filter over (d, v_rel); the raw formula-11 value is kept in the result for display.
- ``t_C = d_rel / v_rel`` (formula 12) for an approaching object (``v_rel < 0``), else none; and
  none from a range filter younger than ``min_track_s`` (ours, 0.5 s in the variants). The filter
  starts at v_rel = 0 with a loose rate, so its first few rates are the box's jitter: at 25 m, 1 px
  of box bottom is ~1 m, over 0.2 s a fake 5 m/s. On the front drives (seeds 1-2, where it was
  chosen) the false caution frames behind a car closing at 1.5 m/s went from 12-14 % to none; on
  the bundled seed 0 W_C agreement went from 90.8 to 96.7 %. The cost: no t_C in a vehicle's first
  half second of ranges (the rear drives' first true level-1 frame came 0.2 s late on one seed).
- ``W_C`` (formula 13): level 3 when ``t_C < Tt1`` or ``d < Td1``, level 2 when ``t_C < Tt2`` or
  ``d < Td2``, level 1 when ``t_C < Tt3`` or ``d < Td3``, else 0; all six in the variant file.
  The paper gives the three levels but not the numbers; our defaults (1.5 / 2.5 / 3.5 s and
  5 / 10 / 15 m) follow ISO 17387's closing-vehicle warning, whose most demanding class must warn
  at a TTC of 3.5 s.

Warnings only for approaching objects (closing faster than ``min_closing_mps``) inside the
warning zones: for a rear camera the adjacent lanes (the blind-spot zones), for a front camera the
ego lane (a forward-collision warning from the same stages). Zones come from the tracked lane
boundaries at the object's image row; when the lanes are lost (or the object lies beyond the rows
the fits cover) from fixed lateral bands of ``lane_width_m`` on the ground.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from filterpy.kalman import KalmanFilter

Zone = Literal["ego", "left", "right"]
ZONES: tuple[str, ...] = ("ego", "left", "right")
LEVEL_NAMES = {0: "safe", 1: "notice", 2: "caution", 3: "WARNING"}


@dataclass(frozen=True)
class WarningParams:
    """Thresholds of formula 13 and what counts as approaching and in a zone."""

    Tt1: float = 1.5  # s, t_C below this: level 3
    Tt2: float = 2.5  # s, level 2
    Tt3: float = 3.5  # s, level 1
    Td1: float = 5.0  # m, range below this (and approaching): level 3
    Td2: float = 10.0  # m, level 2
    Td3: float = 15.0  # m, level 1
    min_closing_mps: float = 0.5  # slower closing is "not approaching" (noise, same speed)
    min_track_s: float = 0.0  # a range filter younger than this gives no t_C yet
    max_range_m: float = 80.0  # ranges beyond this (near the horizon) are not trusted
    # Zones warned about: "auto" = the adjacent lanes for a rear camera, the ego lane for a front one.
    zones: str | tuple[str, ...] = "auto"
    lane_width_m: float = 3.5  # fixed zones when the lanes are lost
    # Constant-velocity filter over (d, v_rel): process noise (m/s^2) and range noise (fraction of d).
    accel_noise_mps2: float = 3.0
    range_noise_fraction: float = 0.03

    def __post_init__(self) -> None:
        if not 0 < self.Tt1 <= self.Tt2 <= self.Tt3:
            raise ValueError(f"need 0 < Tt1 <= Tt2 <= Tt3, got {self.Tt1}, {self.Tt2}, {self.Tt3}")
        if not 0 <= self.Td1 <= self.Td2 <= self.Td3:
            raise ValueError(f"need 0 <= Td1 <= Td2 <= Td3, got {self.Td1}, {self.Td2}, {self.Td3}")
        zones = self.zones if isinstance(self.zones, str) else tuple(self.zones)
        if isinstance(zones, str):
            if zones != "auto" and zones not in ZONES:
                raise ValueError(f"zones must be 'auto' or a list of {ZONES}, got {zones!r}")
            if zones != "auto":
                zones = (zones,)
        elif any(z not in ZONES for z in zones):
            raise ValueError(f"zones must be among {ZONES}, got {zones}")
        object.__setattr__(self, "zones", zones)
        if self.accel_noise_mps2 <= 0 or self.range_noise_fraction <= 0:
            raise ValueError("accel_noise_mps2 and range_noise_fraction must be positive")
        if self.min_track_s < 0:
            raise ValueError(f"min_track_s must be >= 0, got {self.min_track_s}")

    def zones_for(self, facing: str) -> tuple[str, ...]:
        if self.zones == "auto":
            return ("left", "right") if facing == "rear" else ("ego",)
        return self.zones  # type: ignore[return-value]


def warning_level(distance_m: float, ttc_s: float | None, params: WarningParams) -> int:
    """W_C of formula 13 for an approaching object in a warning zone."""
    for level, (Tt, Td) in zip(
        (3, 2, 1), ((params.Tt1, params.Td1), (params.Tt2, params.Td2), (params.Tt3, params.Td3)), strict=True
    ):
        if (ttc_s is not None and ttc_s < Tt) or distance_m < Td:
            return level
    return 0


@dataclass(frozen=True)
class ObjectRisk:
    """One tracked object's range, speed, TTC, zone and level in one frame."""

    track_id: int
    box: tuple[float, float, float, float]
    class_name: str
    distance_m: float | None  # None: the box bottom lies above the horizon or beyond max_range_m
    lateral_m: float | None
    v_rel_raw_mps: float | None  # formula 11 on the last two ranges
    v_rel_mps: float | None  # smoothed by the track's filter; < 0 approaching
    ttc_s: float | None  # formula 12, approaching objects only
    zone: str | None  # "ego", "left", "right", or None (outside the three lanes)
    zone_source: str  # "lanes" or "fixed"
    level: int  # W_C, 0 outside the warning zones or when not approaching


@dataclass(frozen=True)
class CollisionRisk:
    """All objects of one frame and the frame's warning level (the highest)."""

    objects: tuple[ObjectRisk, ...]
    level: int
    zones: tuple[str, ...]
    pitch_rad: float  # the pitch the ranges were computed with
    warning_ids: tuple[int, ...] = field(default=())
    # Filled in by the replay when the recording has ground truth (a synthetic drive), for display
    # and scoring beside the estimates; the stage itself never sees the truth.
    true_level: int | None = None

    @property
    def nearest(self) -> ObjectRisk | None:
        """The object of the highest level, nearest first: the one a driver is warned about."""
        ranked = [o for o in self.objects if o.distance_m is not None]
        if not ranked:
            return None
        return min(ranked, key=lambda o: (-o.level, o.distance_m))


def contact_pixel(
    box: tuple[float, float, float, float], principal_point: tuple[float, float] | None = None
) -> tuple[float, float]:
    """The pixel whose road range is the vehicle's: where its near face meets the box's bottom row.

    The near face's foot is a road line at one range, and the range of an image point depends on
    its undistorted row alone. Through a pinhole every row is one range, so any point of the bottom
    row will do: the bottom centre, as the paper takes. A barrel or fisheye lens bends each row
    about the principal point: above its row, points further out undistort further up, i.e.
    farther away, so the face's foot touches the box's bottom row at its outer end, and the bottom
    centre (nearer the middle) reads short. On the rendered rear fisheye (140 degrees), vehicles in
    the next lanes at 5-30 m, true boxes and true pitch: median error -0.55 m with the centre,
    +0.03 m at the outer end (seeds 0-2, ``bench/bench_ranging.py``). Below the principal row the
    foot touches at the face's inner corner, which the box does not show (the vehicle's side runs on
    inwards), so the centre is kept there (median +0.01 m within 5 m). ``principal_point`` None:
    the centre.
    """
    x0, _, x1, bottom = box
    if principal_point is None or bottom >= principal_point[1]:
        return ((x0 + x1) / 2.0, bottom)
    cx = principal_point[0]
    return (x0 if abs(x0 - cx) > abs(x1 - cx) else x1, bottom)


class _RangeFilter:
    """Constant-velocity Kalman filter over (range d, its rate v_rel), one per track."""

    def __init__(self, distance: float, params: WarningParams) -> None:
        kf = KalmanFilter(dim_x=2, dim_z=1)
        kf.x = np.array([[distance], [0.0]])
        kf.H = np.array([[1.0, 0.0]])  # only the range is measured
        kf.P = np.diag([(params.range_noise_fraction * distance) ** 2, 10.0**2])
        self.kf = kf
        self.params = params
        self.last_distance = distance
        self.age_s = 0.0  # time since the first range

    def _predict(self, dt: float) -> None:
        self.age_s += dt
        self.kf.F = np.array([[1.0, dt], [0.0, 1.0]])  # d' = d + v dt
        q = self.params.accel_noise_mps2**2  # white acceleration noise, discretised
        self.kf.Q = q * np.array([[dt**4 / 4, dt**3 / 2], [dt**3 / 2, dt**2]])
        self.kf.predict()

    def update(self, distance: float, dt: float) -> tuple[float, float]:
        """The filtered (range, rate) after measuring ``distance`` ``dt`` seconds after the last one."""
        self._predict(dt)
        # Range noise grows with range: 1 px of box bottom is worth d^2 / (f h) metres.
        self.kf.R = np.array([[(self.params.range_noise_fraction * max(distance, 1.0)) ** 2]])
        self.kf.update(np.array([[distance]]))
        self.last_distance = distance
        return float(self.kf.x[0, 0]), float(self.kf.x[1, 0])

    def coast(self, dt: float) -> tuple[float, float]:
        """The predicted (range, rate) ``dt`` seconds on, with nothing measured."""
        self._predict(dt)
        return float(self.kf.x[0, 0]), float(self.kf.x[1, 0])


# (bottom-centre pixel) -> (range, lateral) on the ground with the current pitch, or None
GroundProjector = Callable[[tuple[float, float]], "tuple[float, float] | None"]
# (image row) -> x of each boundary role at that row (NaN where a boundary does not reach it)
BoundaryLookup = Callable[[float], "dict[str, float]"]


def zone_from_boundaries(x: float, boundaries: dict[str, float], facing: str) -> str | None:
    """Which lane the point at image column x is in, from the boundaries' x at its row."""
    left, right = boundaries.get("ego_left", np.nan), boundaries.get("ego_right", np.nan)
    if not (np.isfinite(left) and np.isfinite(right)):
        return None
    # A rear camera sees the world mirrored: the image's left is the ego vehicle's right.
    image_left, image_right = ("right", "left") if facing == "rear" else ("left", "right")
    if left <= x <= right:
        return "ego"
    width = right - left
    outer_left = boundaries.get("adjacent_left", left - width)
    outer_right = boundaries.get("adjacent_right", right + width)
    outer_left = outer_left if np.isfinite(outer_left) else left - width
    outer_right = outer_right if np.isfinite(outer_right) else right + width
    if outer_left <= x < left:
        return image_left
    if right < x <= outer_right:
        return image_right
    return None


def zone_from_lateral(lateral_m: float, lane_width_m: float, facing: str) -> str | None:
    """Fixed zones: lanes of ``lane_width_m`` centred on the camera (lateral > 0: image right)."""
    lane = round(lateral_m / lane_width_m)
    if lane == 0:
        return "ego"
    if abs(lane) > 1:
        return None
    image_side = "right" if lane > 0 else "left"
    if facing == "rear":  # the image's right is the ego vehicle's left
        return "left" if image_side == "right" else "right"
    return image_side


class RiskEstimator:
    """Formulas 11-13 over the tracks of each frame; one range filter per track id."""

    def __init__(
        self,
        params: WarningParams,
        facing: str = "front",
        principal_point: tuple[float, float] | None = None,
        image_width: int | None = None,
    ) -> None:
        self.params = params
        self.facing = facing
        self.principal_point = principal_point  # the lens's centre, px (contact_pixel); None: a pinhole
        self.image_width = image_width  # boxes at its left or right border are cut (None: never)
        # Per track seen whole: its last lateral offset, zone and zone source then.
        self._seen_whole: dict[int, tuple[float, tuple[str | None, str]]] = {}
        self.zones = params.zones_for(facing)
        self._filters: dict[int, _RangeFilter] = {}
        self._last_ns: int | None = None

    def update(
        self,
        tracks: Sequence[object],
        project: GroundProjector,
        boundaries: BoundaryLookup | None,
        pitch_rad: float,
        timestamp_ns: int,
    ) -> CollisionRisk:
        """``tracks`` have ``track_id``, ``box`` (x0, y0, x1, y1) and ``class_name``.

        The frame rate f of formula 11 comes from the timestamps, so dropped frames and variable
        rates give the right speed.
        """
        dt = 1.0 / 30.0 if self._last_ns is None else max(1e-3, (timestamp_ns - self._last_ns) * 1e-9)
        self._last_ns = timestamp_ns
        objects = []
        alive = set()
        for track in tracks:
            track_id = int(track.track_id)  # type: ignore[attr-defined]
            box = tuple(float(v) for v in track.box)  # type: ignore[attr-defined]
            alive.add(track_id)
            bottom = ((box[0] + box[2]) / 2.0, box[3])  # zones: where the vehicle is across the road
            ground = project(contact_pixel(box, self.principal_point))
            previous = self._filters.get(track_id)
            cut = self._cut(box)
            if previous is not None and cut and track_id in self._seen_whole:
                # A box seen whole now runs out of the image: its bottom is no longer the near
                # face's foot (a vehicle drawing alongside, its face passing the camera). The range
                # coasts on the filter, below 0 once the face is level with the camera (the blind
                # spot itself). A vehicle only ever seen cut (coming into view) is measured as it is.
                # Its zone is the one it had seen whole: the cut box's bottom is at the image's
                # border, where a fisheye's ego boundaries can run outside the image (the car
                # alongside in the next lane read as "ego", and its warning dropped to 0).
                distance, v_rel = previous.coast(dt)
                settled = previous.age_s >= self.params.min_track_s
                lateral, zone = self._seen_whole[track_id]
                objects.append(
                    self._risk(track, box, bottom, boundaries, distance, lateral, None, v_rel, settled, zone)
                )
                continue
            if ground is None or not (0 < ground[0] <= self.params.max_range_m):
                self._filters.pop(track_id, None)
                objects.append(
                    ObjectRisk(
                        track_id, box, track.class_name, None, None, None, None, None, None, "fixed", 0
                    )  # type: ignore[attr-defined]
                )
                continue
            distance, lateral = ground
            if previous is None:
                previous = self._filters[track_id] = _RangeFilter(distance, self.params)
                v_raw = None
                v_rel = None
            else:
                v_raw = (distance - previous.last_distance) / dt  # formula 11, f = 1 / dt
                distance, v_rel = previous.update(distance, dt)
            settled = previous.age_s >= self.params.min_track_s
            risk = self._risk(track, box, bottom, boundaries, distance, lateral, v_raw, v_rel, settled)
            if not cut:
                self._seen_whole[track_id] = (lateral, (risk.zone, risk.zone_source))
            objects.append(risk)
        for gone in set(self._filters) - alive:
            del self._filters[gone]
        for gone in set(self._seen_whole) - alive:
            del self._seen_whole[gone]
        level = max((o.level for o in objects), default=0)
        warning_ids = tuple(o.track_id for o in objects if o.level == level and level > 0)
        return CollisionRisk(tuple(objects), level, self.zones, pitch_rad, warning_ids)

    def _zone_of(
        self, bottom: tuple[float, float], boundaries: BoundaryLookup | None, lateral: float
    ) -> tuple[str | None, str]:
        """The zone of a box's bottom centre and its source: the tracked lanes at its row, else
        fixed lateral bands."""
        if boundaries is not None:
            at_row = boundaries(bottom[1])
            zone = zone_from_boundaries(bottom[0], at_row, self.facing)
            if zone is not None or _has_ego(at_row):
                return zone, "lanes"
        return zone_from_lateral(lateral, self.params.lane_width_m, self.facing), "fixed"

    def _cut(self, box: tuple[float, float, float, float]) -> bool:
        """The box touches the image's left or right border (within a pixel)."""
        return self.image_width is not None and (box[0] <= 1.0 or box[2] >= self.image_width - 1.0)

    def _risk(
        self,
        track: object,
        box: tuple[float, float, float, float],
        bottom: tuple[float, float],
        boundaries: BoundaryLookup | None,
        distance: float,
        lateral: float,
        v_raw: float | None,
        v_rel: float | None,
        settled: bool,
        kept_zone: tuple[str | None, str] | None = None,
    ) -> ObjectRisk:
        """Formulas 12-13 for one object with its range and rate: t_C, zone and level
        (``kept_zone``: the zone and its source to use instead of finding it)."""
        closing = -v_rel if v_rel is not None else 0.0
        approaching = settled and closing > self.params.min_closing_mps
        ttc = distance / closing if approaching else None  # formula 12
        zone, source = kept_zone if kept_zone is not None else self._zone_of(bottom, boundaries, lateral)
        level = 0
        if zone in self.zones and ttc is not None:
            level = warning_level(distance, ttc, self.params)
        track_id = int(track.track_id)  # type: ignore[attr-defined]
        return ObjectRisk(
            track_id,
            box,
            track.class_name,
            distance,
            lateral,
            v_raw,
            v_rel,
            ttc,
            zone,
            source,
            level,  # type: ignore[attr-defined]
        )


def _has_ego(boundaries: dict[str, float]) -> bool:
    return bool(
        np.isfinite(boundaries.get("ego_left", np.nan)) and np.isfinite(boundaries.get("ego_right", np.nan))
    )
