"""Seed 000's stages wired together: which stage reads which frame and which earlier results.

The stages themselves are plain numpy-in, dataclass-out code in ``stages/looming/``.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, fields, replace
from typing import Any, Literal

import cv2
import numpy as np

from replay.models import load_detector
from replay.stacks.base import FrameContext, StageDef, StageRunner
from stages.camera import CameraModel
from stages.detector import DetectorParams
from stages.looming.lgmd import LGMD, LGMDParams
from stages.looming.motion import GlobalMotion, GlobalMotionEstimator, GlobalMotionParams
from stages.looming.proposals import (
    DETECTION_ID_OFFSET,
    DetectedTargets,
    ScaleRates,
    offset_ids,
    one_box_per_vehicle,
)
from stages.looming.road import RoadSpeedFilter, compensate_road, estimate_road_motion
from stages.looming.stabilization import StabilizationParams, Stabilized, Stabilizer, shift_image
from stages.looming.targets import (
    Foreground,
    ForegroundParams,
    RegionSynthesisParams,
    equalize_contrast,
    extract_foreground,
    synthesize_regions,
)
from stages.looming.tracking import TargetTracker, TrackerParams, TrackingResult
from stages.looming.warning import CollisionWarner, CollisionWarningParams, target_potential
from stages.looming.weather import PrevailingWeather, WeatherClassifier, WeatherParams


def stabilized_gray(ctx: FrameContext) -> np.ndarray:
    """The stabilised frame in grey, or the raw frame's when the variant does not stabilise."""
    stabilized: Stabilized | None = ctx.results.get("stabilization")
    # The stabilisation stage is fed the grey frame (below), so its frame is grey already.
    return ctx.gray if stabilized is None else stabilized.frame


# Frames a target must have been tracked for its cells to be left out of the global motion: the
# frame difference makes short-lived "targets" of road texture everywhere.
_CONFIRMED_AGE = 5


def _global_motion(params: GlobalMotionParams, earlier: dict[str, Any]) -> StageRunner:
    estimators: dict[int, GlobalMotionEstimator] = {}
    # The results of the last frames (filled in by the later stages of each frame): their tracked
    # targets move on their own and are left out of this frame's global motion. Three frames, so
    # a target its tracker loses for a frame or two still counts.
    previous: deque[dict[str, Any]] = deque(maxlen=3)

    def run(ctx: FrameContext) -> GlobalMotion:
        width = ctx.gray.shape[1]
        if width not in estimators:  # the pixel sizes for this drive's width
            estimators.clear()
            estimators[width] = GlobalMotionEstimator(params.at_width(width))
        estimator = estimators[width]
        trackings = [r["tracking"] for r in previous if "tracking" in r]
        previous.append(ctx.results)
        if not params.exclude_targets or not trackings:
            return estimator.update(ctx.gray)
        boxes = [t.box for tracking in trackings for t in tracking.tracks if t.age >= _CONFIRMED_AGE]
        return estimator.update(ctx.gray, exclude=np.array(boxes).reshape(-1, 4))

    return run


def _stabilization(params: StabilizationParams, earlier: dict[str, Any]) -> StageRunner:
    stabilizers: dict[int, Stabilizer] = {}

    def run(ctx: FrameContext) -> Stabilized:
        width = ctx.gray.shape[1]
        if width not in stabilizers:  # T1 for this drive's width
            stabilizers.clear()
            stabilizers[width] = Stabilizer(params.at_width(width))
        stabilizer = stabilizers[width]
        motion: GlobalMotion = ctx.results["global_motion"]
        # The grey frame: every later stage reads the stabilised frame in grey, and the viewer
        # shows it as the camera image under the same shift (drawing.py), so a colour warp
        # (2.4 ms at 1280x720) and its JPEG (3 ms) bought nothing.
        return stabilizer.update(ctx.gray, motion.vector, valid=motion.valid)

    return run


def _weather(params: WeatherParams, earlier: dict[str, Any]) -> StageRunner:
    classifier = WeatherClassifier(params)
    return lambda ctx: classifier.classify(ctx.gray)


def _valid_area(shape: tuple[int, int], compensation: tuple[float, float]) -> np.ndarray:
    """Pixels a shift by ``compensation`` filled from the image (not the black border)."""
    height, width = shape
    dx, dy = compensation
    valid = np.zeros(shape, bool)
    x0, x1 = max(0, math.ceil(dx)), min(width, width + math.floor(dx))
    y0, y1 = max(0, math.ceil(dy)), min(height, height + math.floor(dy))
    valid[y0:y1, x0:x1] = True
    return valid


def _moved(
    image: np.ndarray, valid: np.ndarray | None, shift: tuple[float, float]
) -> tuple[np.ndarray, np.ndarray]:
    """A kept frame and its valid area shifted by ``shift`` (px): where it is in the frames after a
    stabiliser reset. Pixels shifted in from outside are not valid."""
    area = np.ones(image.shape, bool) if valid is None else valid
    inside = shift_image(area.view(np.uint8) * np.uint8(255), shift) == 255
    return shift_image(image, shift), inside


def time_s(ctx: FrameContext) -> float:
    return ctx.frame.timestamp_ns * 1e-9


def _foreground(params: ForegroundParams, earlier: dict[str, Any]) -> StageRunner:
    # Recent frames (time, grey, valid area, road advance q and turn shift u from the frame
    # before): the one ``baseline_s`` back is differenced, and with road_plane the advances and
    # shifts since it add up.
    recent: deque[tuple[float, np.ndarray, np.ndarray | None, float, float]] = deque()
    scaled: dict[int, ForegroundParams] = {}
    speed_filter = RoadSpeedFilter(params.speed_window_s) if params.speed_window_s > 0 else None
    last_compensation: list[tuple[float, float]] = []
    prevailing = PrevailingWeather()
    # Each kept frame equalised once (as this frame, and again as the earlier one 0.2 s on).
    equalized_by_time: dict[float, np.ndarray] = {}

    def run(ctx: FrameContext) -> Foreground:
        # Every recording has a camera, calibrated or estimated (its horizon row is what counts).
        camera = ctx.camera
        gray = stabilized_gray(ctx)
        now = time_s(ctx)
        stabilized: Stabilized | None = ctx.results.get("stabilization")
        compensation = stabilized.compensation if stabilized is not None else None
        height, width = gray.shape
        scale_x = scale_y = 1.0
        if params.working_width and width > params.working_width:
            size = (params.working_width, max(1, round(height * params.working_width / width)))
            scale_x, scale_y = width / size[0], height / size[1]
            # Area averaging: each working pixel is the mean of its block, as a lower-resolution
            # sensor would see it (and the block's noise averages down).
            gray = cv2.resize(gray, size, interpolation=cv2.INTER_AREA)
            camera = camera.with_size(*size) if camera is not None else None
            if compensation is not None:
                compensation = (compensation[0] / scale_x, compensation[1] / scale_y)
        valid = _valid_area(gray.shape, compensation) if compensation is not None else None
        if recent and recent[-1][1].shape != gray.shape:
            recent.clear()
        if stabilized is not None and stabilized.reset and last_compensation and compensation is not None:
            # M went back to 0 (T1): this frame jumped by the whole offset against the kept ones.
            # Moved by the same jump, they are differenced like with like (before, on the shaky
            # drive with T1 = 4 px, 0.043 of the frame was foreground in the 0.2 s after a reset).
            jump = (compensation[0] - last_compensation[0][0], compensation[1] - last_compensation[0][1])
            moved = [(t, *_moved(g, v, jump), adv, turn) for t, g, v, adv, turn in recent]
            recent.clear()
            recent.extend(moved)
            equalized_by_time.clear()
        if compensation is not None:
            last_compensation[:] = [compensation]
        q = u = 0.0
        if params.road_plane and camera is not None and recent:
            last_time, last_gray = recent[-1][0], recent[-1][1]
            # q is the advance over f h: speed * interval / (f h).
            interval = max(now - last_time, 1e-3)
            per_mps = interval / (camera.fy * camera.mounting_height_m)
            q, u = estimate_road_motion(
                last_gray,
                gray,
                camera.horizon_row(),
                camera.cx,
                params.max_speed_mps * per_mps,
                params.max_yaw_rate_rps * interval * camera.fx,
                focal=camera.fx,
            )
            # A repeated frame (10 fps footage in a 30 fps file) has moved by nothing: it neither
            # advances the road nor says anything of the speed.
            if speed_filter is not None and not np.array_equal(last_gray, gray):
                q = speed_filter.update(now, q / per_mps) * per_mps
        recent.append((now, gray, valid, q, u))
        # Keep frames back to the baseline; difference against the newest at least that old (or
        # the oldest kept, early in a drive), and always against an earlier frame than this one.
        while len(recent) > 2 and recent[1][0] <= now - max(params.baseline_s, 1e-9):
            recent.popleft()
        if len(recent) > 1:
            before_time, before, before_valid, _, _ = recent[0]
        else:
            before_time, before, before_valid = now, gray, valid
        both = valid if before_valid is None else (before_valid if valid is None else valid & before_valid)
        working = gray.shape[1]
        if working not in scaled:
            scaled[working] = params.at_width(working)
        chosen = scaled[working]
        # The frames are kept as they came; the weather of the moment decides how both are seen.
        equalized = bool(params.equalize_weather) and (
            prevailing.update(now, ctx.results["weather"].label) in params.equalize_weather
        )
        current = gray
        if equalized:
            for time_key in [t for t in equalized_by_time if t < before_time]:
                del equalized_by_time[time_key]
            for time_key, frame in ((before_time, before), (now, gray)):
                if time_key not in equalized_by_time:
                    equalized_by_time[time_key] = equalize_contrast(
                        frame, params.equalize_clip_limit, params.equalize_tiles
                    )
            before, current = equalized_by_time[before_time], equalized_by_time[now]
        else:
            equalized_by_time.clear()
        if not params.road_plane or camera is None or len(recent) < 2:
            found = extract_foreground(before, current, chosen, valid=both)
        else:
            advance = sum(entry[3] for entry in list(recent)[1:])
            below = gray.shape[0] - 1 - camera.horizon_row()
            shift = below * advance * below / (1.0 + advance * below) if below > 0 else 0.0
            # The turn only where the road was found to advance: with no advance the sideways
            # search fits noise, and its sub-pixel shifts only blur the earlier frame.
            cancelled = abs(shift) >= 1.0
            turn = sum(entry[4] for entry in list(recent)[1:]) if cancelled else 0.0
            road = compensate_road(
                before, current, camera.horizon_row(), camera.cx, advance, shift=turn, focal=camera.fx
            )
            area = road.valid if both is None else road.valid & both
            found = extract_foreground(road.warped, current, chosen, valid=area)
            span = max(now - before_time, 1e-3)
            found = replace(
                found,
                road_speed_mps=advance * camera.fy * camera.mounting_height_m / span,
                # A turn to the right moves the view left: the earlier pixel is to the right (u > 0).
                road_yaw_rate_rps=turn / camera.fx / span,
                road_cancelled=cancelled,
            )
        if equalized:
            found = replace(found, equalized=True)
        if scale_x == scale_y == 1.0:
            return found
        return replace(
            found,
            boxes=found.boxes * np.array([scale_x, scale_y, scale_x, scale_y]),
            areas=np.rint(found.areas * (scale_x * scale_y)).astype(np.int64),
            scale=(scale_x, scale_y),
        )

    return run


def _regions(params: RegionSynthesisParams, earlier: dict[str, Any]) -> StageRunner:
    scaled: dict[int, RegionSynthesisParams] = {}

    def run(ctx: FrameContext) -> Any:
        width = ctx.gray.shape[1]
        if width not in scaled:
            scaled[width] = params.at_width(width)
        return synthesize_regions(ctx.results["foreground"].boxes, scaled[width])

    return run


def _tracking(params: TrackerParams, earlier: dict[str, Any]) -> StageRunner:
    tracker: dict[str, TargetTracker] = {}

    def run(ctx: FrameContext) -> TrackingResult:
        if "tracker" not in tracker:
            height, width = ctx.gray.shape
            tracker["tracker"] = TargetTracker(params.at_width(width), image_size=(width, height))
        return tracker["tracker"].update(ctx.results["regions"].boxes, time_s=time_s(ctx))

    return run


@dataclass(frozen=True)
class DetectionsParams(DetectorParams):
    """Vehicle proposals from an ONNX detector for the improved stack (ours, not the paper's), and
    the scale change of each one's image (``stages.looming.proposals``)."""

    classes: tuple[str, ...] = ("car", "motorcycle", "bus", "truck")
    # input_mode = "lane_roi": the second pass over a band around the horizon (no lanes here):
    # x0, x1 as fractions of the width, y0, y1 as fractions of the height from the horizon row.
    band: tuple[float, float, float, float] = (0.25, 0.75, -0.1, 0.2)
    vehicle_nms: float = 0.3  # class-agnostic NMS over the boxes (one box per vehicle)
    # Tracks of the boxes match within this many px (of a ``reference_width`` of [tracking]):
    # boxes are not fragments, and two cars side by side 100 m ahead are 30 px apart at 640 px.
    match_distance: float = 15.0
    scale_baseline_s: float = 0.33  # the scale change against the frame this long before
    scale_readings: int = 5  # a track's rate is the median of its last readings ...
    min_readings: int = 3  # ... once it has this many
    reading_max_age_s: float = 0.0  # readings older than this are dropped (0: never)

    def __post_init__(self) -> None:
        super().__post_init__()
        band = tuple(float(v) for v in self.band)
        if len(band) != 4 or not (0.0 <= band[0] < band[1] <= 1.0 and band[2] < band[3]):
            raise ValueError(
                f"band must be [x0, x1, y0, y1] with 0 <= x0 < x1 <= 1 and y0 < y1, got {self.band}"
            )
        object.__setattr__(self, "band", band)
        self.scale_rates()  # checks the scale parameters before any frame

    def scale_rates(self) -> ScaleRates:
        """A fresh per-track scale-rate estimator with these parameters."""
        return ScaleRates(
            self.scale_baseline_s, self.scale_readings, self.min_readings, max_age_s=self.reading_max_age_s
        )


def _band(
    params: DetectionsParams, camera: CameraModel | None, shape: tuple[int, ...]
) -> tuple[int, int, int, int]:
    height, width = shape[:2]
    horizon = camera.horizon_row() if camera is not None else height / 2.0
    x0, x1, y0, y1 = params.band
    top = int(np.clip(horizon + y0 * height, 0, height - 1))
    bottom = int(np.clip(horizon + y1 * height, top + 1, height))
    return int(x0 * width), top, int(x1 * width), bottom


def _detections(params: DetectionsParams, earlier: dict[str, Any]) -> StageRunner:
    base = DetectorParams(**{f.name: getattr(params, f.name) for f in fields(DetectorParams)})
    detector = load_detector(base, earlier.get("_source"))  # a bad model fails before any frame
    tracker_params = replace(earlier.get("tracking") or TrackerParams(), match_distance=params.match_distance)
    tracker: dict[str, TargetTracker] = {}
    rates = params.scale_rates()

    def run(ctx: FrameContext) -> DetectedTargets:
        roi = _band(params, ctx.camera, ctx.frame.image.shape) if params.input_mode == "lane_roi" else None
        found = one_box_per_vehicle(detector.detect(ctx.frame.image, roi), params.vehicle_nms)
        stabilized: Stabilized | None = ctx.results.get("stabilization")
        if stabilized is not None and len(found):
            # The detector saw the raw frame; the targets live in the stabilised one.
            dx, dy = stabilized.compensation
            found = replace(found, boxes=(found.boxes + np.float32([dx, dy, dx, dy])).astype(np.float32))
        gray = stabilized_gray(ctx)
        if "tracker" not in tracker:
            tracker["tracker"] = TargetTracker(
                tracker_params.at_width(gray.shape[1]), image_size=gray.shape[::-1]
            )
        now = time_s(ctx)
        tracked = tracker["tracker"].update(found.boxes.reshape(-1, 4), time_s=now)
        height, width = gray.shape
        columns = (params.band[0] * width, params.band[1] * width)
        horizon = ctx.camera.horizon_row() if ctx.camera is not None else None
        by_id = rates.update(now, gray, tracked, columns, horizon)
        scale_rates = {track_id + DETECTION_ID_OFFSET: rate for track_id, rate in by_id.items()}
        spread = {track_id + DETECTION_ID_OFFSET: value for track_id, value in rates.spread.items()}
        return DetectedTargets(found, offset_ids(tracked), scale_rates, spread)

    return run


@dataclass(frozen=True)
class LGMDStageParams(LGMDParams):
    """LGMD parameters plus what the variant feeds the network."""

    input: Literal["raw", "stabilized"] = "raw"  # original: raw frames; improved: stabilised
    foreground_mask: bool = False  # improved: the foreground mask gates the photoreceptors
    # Step at the network's own rate, 1000 / time_interval Hz (ours): its thresholds are grey-level
    # changes per 1/30 s, so on faster footage it steps on the frames that far apart and its
    # result holds in between (at 60 fps a car's edges move half as far per frame).
    at_own_rate: bool = False

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.input not in ("raw", "stabilized"):
            raise ValueError(f"input must be 'raw' or 'stabilized', got {self.input!r}")


def _lgmd(params: LGMDStageParams, earlier: dict[str, Any]) -> StageRunner:
    network = LGMD(params)
    last: list[tuple[float, Any]] = []  # (time, result) of the network's last step

    def run(ctx: FrameContext) -> Any:
        now = time_s(ctx)
        # A quarter interval of slack: 30 fps footage whose timestamps jitter steps every frame.
        if params.at_own_rate and last and 0 <= now - last[0][0] < 0.75 * params.time_interval / 1000.0:
            return last[0][1]
        frame = stabilized_gray(ctx) if params.input == "stabilized" else ctx.gray
        mask = ctx.results["foreground"].mask if params.foreground_mask else None
        result = network.step(frame, mask)
        last[:] = [(now, result)]
        return result

    return run


def _collision_warning(params: CollisionWarningParams, earlier: dict[str, Any]) -> StageRunner:
    camera: CameraModel | None = earlier.get("_camera")
    # Stabilised frames keep the camera's mean pitch, so the calibrated horizon holds for them.
    warner = CollisionWarner(
        params.at_width(camera.width) if camera is not None else params,
        horizon_row=camera.horizon_row() if camera is not None else None,
        image_width=camera.width if camera is not None else None,
        camera_height_m=camera.mounting_height_m if camera is not None else None,
    )
    lgmd_params: LGMDParams = earlier["lgmd"]

    def run(ctx: FrameContext) -> Any:
        lgmd = ctx.results["lgmd"]
        tracks = ctx.results["tracking"].tracks
        detected: DetectedTargets | None = ctx.results.get("detections")
        if detected is not None:
            tracks = tracks + detected.tracking.tracks
        scale = 1.0 / lgmd_params.downsample
        behaviour = {
            t.track_id: target_potential(lgmd.summation, t.box, scale, lgmd_params.C_sig) for t in tracks
        }
        foreground: Foreground | None = ctx.results.get("foreground")
        return warner.update(
            tracks,
            behaviour,
            lgmd.ffi,
            lgmd_params.T_ffi,
            time_s=time_s(ctx),
            membrane_potential=lgmd.membrane_potential,
            field_spike=lgmd.spike,
            road_cancelled=foreground.road_cancelled if foreground is not None else True,
            scale_rates=detected.scale_rates if detected is not None else None,
            scale_spread=detected.scale_spread if detected is not None else None,
        )

    return run


def _lgmd_requires(values: dict[str, Any]) -> tuple[str, ...]:
    return ("foreground",) if values.get("foreground_mask") else ()


def _foreground_requires(values: dict[str, Any]) -> tuple[str, ...]:
    return ("weather",) if values.get("equalize_weather") else ()


STAGES: dict[str, StageDef] = {
    "global_motion": StageDef(GlobalMotionParams, _global_motion, requires=()),
    "stabilization": StageDef(StabilizationParams, _stabilization, requires=("global_motion",)),
    "weather": StageDef(WeatherParams, _weather, requires=()),
    "foreground": StageDef(ForegroundParams, _foreground, requires=(), requires_when=_foreground_requires),
    "regions": StageDef(RegionSynthesisParams, _regions, requires=("foreground",)),
    "tracking": StageDef(TrackerParams, _tracking, requires=("regions",)),
    "detections": StageDef(DetectionsParams, _detections),
    "lgmd": StageDef(LGMDStageParams, _lgmd, requires_when=_lgmd_requires),
    "collision_warning": StageDef(CollisionWarningParams, _collision_warning, requires=("tracking", "lgmd")),
}
