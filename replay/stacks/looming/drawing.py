"""How seed 000's results are drawn in Rerun: one function per result type, registered on the
shared ``log_result`` dispatcher, plus the series styles and the state changes worth a text line."""

from __future__ import annotations

import cv2
import numpy as np
import rerun as rr

from replay.rerun_log import (
    INLIER_COLOUR,
    OUTLIER_COLOUR,
    WARNING_COLOURS,
    ShiftedCamera,
    event_state,
    frame_images,
    log_result,
    log_scalar,
    series_style,
    track_class_ids,
    xyxy_boxes,
)
from stages.looming.lgmd import LGMDResult
from stages.looming.motion import GlobalMotion
from stages.looming.proposals import DETECTION_ID_OFFSET, DetectedTargets
from stages.looming.stabilization import Stabilized
from stages.looming.targets import Foreground, Regions
from stages.looming.tracking import TrackingResult
from stages.looming.warning import CollisionWarning, TargetAssessment
from stages.looming.weather import LABELS as WEATHER_LABELS
from stages.looming.weather import Weather

# Motion vectors are a few pixels long: arrows drawn this many times longer so they can be seen.
ARROW_SCALE = 10.0
GLOBAL_COLOUR = (255, 200, 0)
FOREGROUND_COLOUR = (255, 140, 0)
REGION_COLOUR = (200, 80, 255)
DETECTION_COLOUR = (0, 200, 255)
ROI_COLOUR = (120, 120, 255)
WARNING_NAMES = {0: "safe", 1: "caution", 2: "WARNING"}
TTC_SHOWN_S = 10.0  # the TTC series is clipped here: a target barely growing has a TTC of minutes
# LGMD layers are logged at most this wide: enough to see the layer, cheap in the .rrd.
LAYER_WIDTH = 320
# Foreground masks wider than this are logged shrunk by a whole factor (any set pixel keeps its
# cell set) under a scale transform that lays them over the camera pixel for pixel: at 1280x720
# the PNG costs 1.05 ms instead of 3.1 ms (bench/bench_perf.py), and a cell is 2 px.
MASK_MAX_WIDTH = 640
# Each layer's fixed colour scale (grey levels -> the colormap's ends), the same on every frame so
# that frames and variants compare. Chosen from the layers' values on the bundled drives (synth_*
# and udacity_solidWhiteRight, both seed-000 variants, every 4th frame): in a typical frame the
# non-zero P values have a median of 4, a 99th percentile of 39 and a 99.9th of 67 grey levels;
# S is 0 or at least T_s = 30 with a median of 48. So P, E and S map 0..64: sensor noise stays
# dark, the moving edges of a looming target are orange to yellow, and only the strongest 0.1 %
# saturate. I = P(t-1) * w_I and w_I sums to 1.5, so I maps 0..96: a given luminance change has
# the same colour in I as in P.
LAYER_RANGES: dict[str, tuple[float, float]] = {
    "photoreceptor": (0.0, 64.0),
    "excitation": (0.0, 64.0),
    "inhibition": (0.0, 96.0),
    "summation": (0.0, 64.0),
}
LAYER_COLORMAP = rr.components.Colormap.Inferno


def log_series_styles(rec: rr.RecordingStream, variant: str, stages: list[str]) -> None:
    """Series names and colours of one variant, logged once so every frame carries only numbers."""
    for stage in stages:
        _stage_series_styles(rec, variant, stage)


def _stage_series_styles(rec: rr.RecordingStream, variant: str, stage: str) -> None:
    prefix = f"/{variant}/{stage}"
    if stage == "global_motion":
        for axis in ("dx", "dy"):
            series_style(rec, f"{prefix}/vector/{axis}", f"{variant} {axis}")
        rec.log(
            f"{prefix}/inlier_cells",
            rr.SeriesPoints(names=f"{variant} inlier cells", markers="circle", marker_sizes=2.0),
            static=True,
        )
    elif stage == "stabilization":
        for axis in ("dx", "dy"):
            series_style(rec, f"{prefix}/compensation/{axis}", f"{variant} compensation {axis}")
            series_style(rec, f"{prefix}/cumulative_offset/{axis}", f"{variant} M {axis}")
            series_style(rec, f"{prefix}/intended_motion/{axis}", f"{variant} U {axis}")
        series_style(rec, f"{prefix}/psnr", f"{variant} PSNR to previous (dB)")
    elif stage == "weather":
        for label in WEATHER_LABELS:
            series_style(rec, f"{prefix}/score/{label}", f"{variant} {label}")
    elif stage == "lgmd":
        series_style(rec, f"{prefix}/membrane_potential", f"{variant} Y_lob", widths=2.0)
        series_style(rec, f"{prefix}/threshold", f"{variant} T_sp", colors=(150, 150, 150))
        series_style(rec, f"{prefix}/ffi", f"{variant} FFI")
    elif stage == "collision_warning":
        series_style(rec, f"{prefix}/level", f"{variant} warning level", widths=2.0)
        series_style(rec, f"{prefix}/sigma_A", f"{variant} sigma_A", colors=(150, 150, 150))
        series_style(rec, f"{prefix}/max_behaviour", f"{variant} strongest target output")
        series_style(rec, f"{prefix}/ttc", f"{variant} TTC from growth, in-path targets (s)")
        series_style(rec, f"{prefix}/threat/ttc", f"{variant} most urgent threat's TTC (s)", widths=2.0)
        for side in ("low", "high"):
            series_style(
                rec,
                f"{prefix}/threat/ttc_{side}",
                f"{variant} TTC - / + one standard error (s)",
                colors=(150, 150, 150),
            )
        series_style(rec, f"{prefix}/ttc_threshold", f"{variant} warns under (s)", colors=(220, 60, 60))
        series_style(rec, f"{prefix}/threat/confidence", f"{variant} P(TTC under the threshold)")
    elif stage == "tracking":
        series_style(rec, f"{prefix}/count", f"{variant} live tracks")
    elif stage == "foreground":
        series_style(rec, f"{prefix}/road_speed", f"{variant} speed from the road's motion (m/s)")
        series_style(rec, f"{prefix}/road_yaw_rate", f"{variant} yaw rate from the road's motion (deg/s)")
        series_style(rec, f"{prefix}/road_cancelled", f"{variant} road cancelled (1) or plain difference (0)")


def target_name(track_id: int) -> str:
    """A target's id as labels show it: "#12" for the foreground's, "#d12" for the detector's."""
    if track_id >= DETECTION_ID_OFFSET:
        return f"#d{track_id - DETECTION_ID_OFFSET}"
    return f"#{track_id}"


@log_result.register
def _(result: GlobalMotion, rec: rr.RecordingStream, prefix: str) -> None:
    cells = result.cells.astype(np.float32)
    colours = np.where(result.inliers[:, None], INLIER_COLOUR, OUTLIER_COLOUR).astype(np.uint8)
    rec.log(
        f"{prefix}/cells",
        rr.Boxes2D(array=cells, array_format=rr.Box2DFormat.XYXY, colors=colours, radii=0.5),
    )
    if not result.valid:
        return
    centres = np.column_stack([(cells[:, 0] + cells[:, 2]) / 2, (cells[:, 1] + cells[:, 3]) / 2])
    rec.log(
        f"{prefix}/cell_vectors",
        rr.Arrows2D(
            origins=centres,
            vectors=result.cell_vectors.astype(np.float32) * ARROW_SCALE,
            colors=colours,
            # No per-cell labels: the viewer shows each arrow's vector on hover, and 81 formatted
            # strings a frame cost ~0.3 ms at 1280x720 (bench/bench_perf.py).
        ),
    )
    x0, y0 = cells[:, 0].min(), cells[:, 1].min()
    x1, y1 = cells[:, 2].max(), cells[:, 3].max()
    rec.log(
        f"{prefix}/global_vector",
        rr.Arrows2D(
            origins=[((x0 + x1) / 2, (y0 + y1) / 2)],
            vectors=[np.array(result.vector, dtype=np.float32) * ARROW_SCALE],
            colors=GLOBAL_COLOUR,
            labels=[f"global ({result.vector[0]:+.2f}, {result.vector[1]:+.2f}) px"],
            radii=2.0,
        ),
    )
    log_scalar(rec, f"{prefix}/vector/dx", result.vector[0])
    log_scalar(rec, f"{prefix}/vector/dy", result.vector[1])
    log_scalar(rec, f"{prefix}/inlier_cells", float(result.inliers.sum()))


@frame_images.register
def _(result: Stabilized) -> dict[str, np.ndarray | ShiftedCamera]:
    # The stabilised frame is the camera frame translated by the compensation (Fig. 2), so the
    # viewer draws it as such: the camera's own JPEG under a Transform3D, no second encoding
    # (3 ms a frame at 1280x720) and the same bytes in the .rrd. The stage's own frame (grey)
    # is what the later stages read.
    return {"frame": ShiftedCamera(result.compensation)}


@log_result.register
def _(result: Stabilized, rec: rr.RecordingStream, prefix: str) -> None:
    for name, value in (
        ("compensation", result.compensation),
        ("cumulative_offset", result.cumulative_offset),
        ("intended_motion", result.intended_motion),
    ):
        log_scalar(rec, f"{prefix}/{name}/dx", value[0])
        log_scalar(rec, f"{prefix}/{name}/dy", value[1])
    if result.psnr_to_previous is not None and np.isfinite(result.psnr_to_previous):
        log_scalar(rec, f"{prefix}/psnr", result.psnr_to_previous)
    if result.reset:
        rec.log(f"{prefix}/events", rr.TextLog("M reached T1: offset reset", level=rr.TextLogLevel.WARN))


def shrink_mask(mask: np.ndarray) -> tuple[np.ndarray, tuple[float, float]]:
    """A bool mask as uint8 0/255 at most ``MASK_MAX_WIDTH`` wide (a whole factor k: a cell is set
    where any of its k x k pixels is), and the scale from its pixels to the frame's."""
    height, width = mask.shape
    factor = -(-width // MASK_MAX_WIDTH)  # ceil
    image = mask.view(np.uint8) if mask.dtype == bool else (mask > 0).view(np.uint8)
    if factor == 1:
        return image * np.uint8(255), (1.0, 1.0)
    small_w, small_h = -(-width // factor), -(-height // factor)
    padded = np.zeros((small_h * factor, small_w * factor), np.uint8)
    padded[:height, :width] = image
    # Max over each k x k cell: a dilation by the cell, then every k-th pixel.
    cells = cv2.dilate(padded, np.ones((factor, factor), np.uint8), anchor=(0, 0))[::factor, ::factor]
    return np.ascontiguousarray(cells) * np.uint8(255), (float(factor), float(factor))


def _layer_png(layer: np.ndarray) -> bytes:
    """A float layer (grey levels) as a lossless 16-bit PNG of its values rounded to the grey level.

    Rounding loses only sub-grey-level fractions, which nothing reads, and keeps the PNG small
    (about 19 kB for a noisy 320x180 layer, 1.5 ms; the fractions in 1/16 steps cost 44 kB and
    6 ms, a float32 TIFF 230 kB). 16 bits because I can exceed 255 (w_I sums to 1.5) and because
    the viewer (0.41) draws an 8-bit PNG depth image black.
    """
    if layer.shape[1] > LAYER_WIDTH:
        height = max(1, round(layer.shape[0] * LAYER_WIDTH / layer.shape[1]))
        layer = cv2.resize(layer, (LAYER_WIDTH, height), interpolation=cv2.INTER_AREA)
    ok, png = cv2.imencode(".png", np.rint(np.clip(layer, 0, 65535)).astype(np.uint16))
    if not ok:
        raise ValueError("PNG encoding failed")
    return png.tobytes()


@log_result.register
def _(result: Weather, rec: rr.RecordingStream, prefix: str) -> None:
    for label, score in zip(WEATHER_LABELS, result.scores, strict=True):
        log_scalar(rec, f"{prefix}/score/{label}", score)
    rec.log(f"{prefix}/label", rr.TextDocument(result.label))
    for name, value in vars(result.features).items():
        log_scalar(rec, f"{prefix}/features/{name}", value)


@log_result.register
def _(result: Foreground, rec: rr.RecordingStream, prefix: str) -> None:
    mask, (shrink_x, shrink_y) = shrink_mask(result.mask)
    ok, png = cv2.imencode(".png", mask)
    # Shrunk for the log, and found at the stage's working width: both scales lay it over the frame.
    scale_x, scale_y = shrink_x * result.scale[0], shrink_y * result.scale[1]
    rec.log(f"{prefix}/mask", rr.Transform3D(scale=[scale_x, scale_y, 1.0]))
    # Half transparent, over the frame it was found in (images draw at -10 by default).
    rec.log(
        f"{prefix}/mask",
        rr.EncodedImage(contents=png.tobytes(), media_type="image/png", opacity=0.5, draw_order=-5.0),
    )
    rec.log(
        f"{prefix}/boxes",
        xyxy_boxes(
            result.boxes,
            colors=FOREGROUND_COLOUR,
            radii=0.5,
        ),
    )
    if result.road_speed_mps is not None:
        log_scalar(rec, f"{prefix}/road_speed", result.road_speed_mps)
        # 1 where the road cancelled, 0 where the difference was plain: the eval's share of frames.
        log_scalar(rec, f"{prefix}/road_cancelled", float(result.road_cancelled))
    if result.road_yaw_rate_rps is not None:
        # Degrees per second: a curve's 4 deg/s reads at a glance, 0.07 rad/s does not.
        log_scalar(rec, f"{prefix}/road_yaw_rate", float(np.degrees(result.road_yaw_rate_rps)))


@log_result.register
def _(result: Regions, rec: rr.RecordingStream, prefix: str) -> None:
    rec.log(
        f"{prefix}/boxes",
        xyxy_boxes(result.boxes, colors=REGION_COLOUR, radii=1.0),
    )
    rec.log(
        f"{prefix}/centres",
        rr.Points2D(np.asarray(result.centres, np.float32).reshape(-1, 2), colors=REGION_COLOUR, radii=2.0),
    )


@log_result.register
def _(result: TrackingResult, rec: rr.RecordingStream, prefix: str) -> None:
    tracks = result.tracks
    rec.log(
        f"{prefix}/boxes",
        xyxy_boxes(
            [t.box for t in tracks],
            class_ids=track_class_ids(t.track_id for t in tracks),
            labels=[
                f"#{t.track_id} dir {t.direction:+.2f} slope {t.slope:+.2f} growth {t.expansion_rate:+.2f}/s"
                for t in tracks
            ],
            show_labels=False,
        ),
    )
    curves = [np.asarray(t.history, np.float32) for t in tracks if len(t.history) >= 2]
    rec.log(
        f"{prefix}/curves",
        rr.LineStrips2D(curves, class_ids=track_class_ids(t.track_id for t in tracks if len(t.history) >= 2)),
    )
    log_scalar(rec, f"{prefix}/count", float(len(tracks)))


@log_result.register
def _(result: LGMDResult, rec: rr.RecordingStream, prefix: str) -> None:
    encoded: dict[int, bytes] = {}  # E is P (the same array): encoded once
    for name, depth_range in LAYER_RANGES.items():
        layer = getattr(result, name)
        if id(layer) not in encoded:
            encoded[id(layer)] = _layer_png(layer)
        # A depth image: the viewer colours it with the fixed scale and shows each cell's value
        # (in grey levels; meter = 1 so the value is not read as millimetres) under the cursor.
        rec.log(
            f"{prefix}/layers/{name}",
            rr.EncodedDepthImage(
                encoded[id(layer)],
                media_type="image/png",
                meter=1.0,
                colormap=LAYER_COLORMAP,
                depth_range=depth_range,
            ),
        )
    log_scalar(rec, f"{prefix}/membrane_potential", result.membrane_potential)
    log_scalar(rec, f"{prefix}/threshold", result.threshold)
    log_scalar(rec, f"{prefix}/ffi", result.ffi)
    log_scalar(rec, f"{prefix}/spike", float(result.spike))


@log_result.register
def _(result: CollisionWarning, rec: rr.RecordingStream, prefix: str) -> None:
    log_scalar(rec, f"{prefix}/level", float(result.level))
    log_scalar(rec, f"{prefix}/sigma_A", result.sigma_A)
    if result.ttc_s is not None:
        log_scalar(rec, f"{prefix}/ttc", min(result.ttc_s, TTC_SHOWN_S))
    # One series, not one per track id: real drives make hundreds of short-lived tracks.
    strongest = max((t.behaviour for t in result.targets), default=0.5)
    log_scalar(rec, f"{prefix}/max_behaviour", strongest)
    if result.ttc_threshold_s is not None:
        _log_threats(result, rec, prefix)
        rec.log(f"{prefix}/state", rr.TextDocument(WARNING_NAMES[result.level]))
        return
    dangerous = [t for t in result.targets if t.reason]
    rec.log(
        f"{prefix}/boxes",
        xyxy_boxes(
            [t.box for t in dangerous],
            colors=[WARNING_COLOURS[2 if t.track_id in result.warning_ids else 1] for t in dangerous],
            labels=[
                f"{target_name(t.track_id)} {t.reason} {t.dangerous_frames}f"
                + (f" TTC {t.ttc_s:.1f} s" if t.ttc_s is not None and t.reason == "scale" else "")
                for t in dangerous
            ],
            radii=2.0,
        ),
    )
    rec.log(f"{prefix}/state", rr.TextDocument(WARNING_NAMES[result.level]))


def _threat_label(t: TargetAssessment) -> str:
    low, high = t.ttc_band_s or (float("inf"), float("inf"))
    band = f"{low:.1f}-{high:.1f}" if high < TTC_SHOWN_S else f"{low:.1f}+"
    return f"{target_name(t.track_id)} TTC {t.ttc_s:.1f} s ({band}) p {t.confidence:.2f} " + "+".join(
        dict.fromkeys(t.cues)
    )


def _log_threats(result: CollisionWarning, rec: rr.RecordingStream, prefix: str) -> None:
    """The "ttc" rule: the most urgent threat's TTC, its one-sigma band, the threshold and the
    confidence as series; every in-path threat likely under the threshold boxed and labelled."""
    assert result.ttc_threshold_s is not None
    log_scalar(rec, f"{prefix}/ttc_threshold", result.ttc_threshold_s)
    urgent = result.most_urgent
    if urgent is not None and urgent.ttc_s is not None and urgent.ttc_band_s is not None:
        log_scalar(rec, f"{prefix}/threat/ttc", min(urgent.ttc_s, TTC_SHOWN_S))
        log_scalar(rec, f"{prefix}/threat/ttc_low", min(urgent.ttc_band_s[0], TTC_SHOWN_S))
        log_scalar(rec, f"{prefix}/threat/ttc_high", min(urgent.ttc_band_s[1], TTC_SHOWN_S))
        log_scalar(rec, f"{prefix}/threat/confidence", float(urgent.confidence or 0.0))
    shown = [
        t
        for t in result.targets
        if t.ttc_s is not None and t.in_path and (t.reason or (t.confidence or 0.0) >= 0.5)
    ]
    rec.log(
        f"{prefix}/boxes",
        xyxy_boxes(
            [t.box for t in shown],
            colors=[WARNING_COLOURS[2 if t.track_id in result.warning_ids else 1] for t in shown],
            labels=[_threat_label(t) for t in shown],
            radii=2.0,
        ),
    )
    rec.log(f"{prefix}/state", rr.TextDocument(WARNING_NAMES[result.level]))


@event_state.register
def _(result: CollisionWarning) -> tuple[object, str, str]:
    ids = ", ".join(target_name(i) for i in result.warning_ids)
    text = f"{WARNING_NAMES[result.level]}" + (f" (targets {ids})" if ids else "")
    return result.level, text, rr.TextLogLevel.WARN if result.level == 2 else rr.TextLogLevel.INFO


@event_state.register
def _(result: Weather) -> tuple[object, str, str]:
    return result.label, f"weather: {result.label}", rr.TextLogLevel.INFO


@event_state.register
def _(result: Foreground) -> tuple[object, str, str]:
    # Why the targets look as they do: the band under a vehicle (road cancelled) or its body.
    how = "road cancelled" if result.road_cancelled else "plain difference (road not cancelled)"
    text = f"foreground: {how}" + (", frames contrast-equalised for fog" if result.equalized else "")
    return (result.road_cancelled, result.equalized), text, rr.TextLogLevel.INFO


@log_result.register
def _(result: DetectedTargets, rec: rr.RecordingStream, prefix: str) -> None:
    found = result.detections
    rec.log(
        f"{prefix}/boxes",
        xyxy_boxes(
            found.boxes, labels=list(found.class_names), colors=DETECTION_COLOUR, radii=0.5, show_labels=False
        ),
    )
    if found.roi is not None:
        rec.log(
            f"{prefix}/roi",
            rr.Boxes2D(
                array=[found.roi], array_format=rr.Box2DFormat.XYXY, colors=ROI_COLOUR, labels=["band"]
            ),
        )
    tracks = result.tracking.tracks

    def label(track_id: int) -> str:
        rate = result.scale_rates.get(track_id)
        ttc = f"TTC {1.0 / rate:.1f} s" if rate is not None and rate > 0 else "no TTC"
        return f"{target_name(track_id)} scale {ttc}"

    rec.log(
        f"{prefix}/tracks",
        xyxy_boxes(
            [t.box for t in tracks],
            class_ids=track_class_ids(t.track_id for t in tracks),
            labels=[label(t.track_id) for t in tracks],
            show_labels=False,
        ),
    )
    log_scalar(rec, f"{prefix}/count", float(len(found.scores)))
