"""Generic Rerun logging: timelines, camera frames, ground truth, and the dispatcher that the
stacks register their drawing on (``log_result``, ``event_state``).

Entity paths: ``/camera`` (the frames, JPEG), ``/ground_truth/...`` (what the synthetic scene
knows), ``/<variant>/<stage>/<output>`` (every stage's intermediate outputs).
Timelines: ``frame`` (sequence number) and ``time`` (sensor timestamp, integer nanoseconds).
Each stack draws its own result types in ``replay/stacks/<stack>/drawing.py``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import singledispatch
from typing import Any

import cv2
import numpy as np
import rerun as rr

from replay.frames import Frame, VideoSample
from replay.ground_truth import GroundTruth
from replay.video_encode import H264Encoder

CAMERA_ENTITY = "/camera"  # the raw camera frames, one image entity per recording

JPEG_QUALITY = 85
INLIER_COLOUR = (80, 220, 80)
OUTLIER_COLOUR = (230, 60, 60)
GT_COLOUR = (0, 170, 255)
WARNING_COLOURS = {0: (80, 220, 80), 1: (255, 200, 0), 2: (255, 40, 40)}


def set_frame_time(rec: rr.RecordingStream, frame: Frame) -> None:
    rec.set_time("frame", sequence=frame.index)
    rec.set_time("time", timestamp=np.datetime64(frame.timestamp_ns, "ns"))


class ScalarColumns:
    """A recording stream whose single-value scalars wait here and go out as one column per
    entity (``send_columns``) at each ``flush``; everything else passes straight through.

    A stack logs ~25 scalars per variant and frame; one ``rr.log`` each costs ~90 us (building
    the archetype, then the call), and each row then waits in rerun's batcher at ~2.7 KB until
    its chunk is cut (bench/bench_soak.py). Here a value costs a list append. The runner
    flushes on its chunk cadence and before it reads its own file back; a live viewer gets
    the plain stream, so its plots do not lag.
    """

    def __init__(self, rec: rr.RecordingStream) -> None:
        self.rec = rec
        self._frame: int | None = None
        self._time_ns: int | None = None
        self._pending: dict[str, tuple[list[int], list[int], list[float]]] = {}

    def set_frame(self, frame: Frame) -> None:
        self._frame, self._time_ns = frame.index, frame.timestamp_ns

    def add(self, path: str, value: float) -> None:
        if self._frame is None or self._time_ns is None:
            raise RuntimeError("ScalarColumns.add before set_frame")
        frames, times, values = self._pending.setdefault(path, ([], [], []))
        frames.append(self._frame)
        times.append(self._time_ns)
        values.append(float(value))

    def flush(self) -> None:
        for path, (frames, times, values) in self._pending.items():
            self.rec.send_columns(
                path,
                indexes=[
                    rr.TimeColumn("frame", sequence=np.asarray(frames, np.int64)),
                    rr.TimeColumn("time", timestamp=np.asarray(times, np.int64).astype("datetime64[ns]")),
                ],
                columns=rr.Scalars.columns(scalars=np.asarray(values, np.float64)),
            )
        self._pending.clear()

    def log(self, *args: Any, **kwargs: Any) -> None:
        self.rec.log(*args, **kwargs)

    def __getattr__(self, name: str) -> Any:  # send_property, send_blueprint, ...
        return getattr(self.rec, name)


def log_scalar(rec: rr.RecordingStream | ScalarColumns, path: str, value: float) -> None:
    """One scalar at the current frame: held for its column by a ``ScalarColumns``, else logged."""
    if isinstance(rec, ScalarColumns):
        rec.add(path, value)
    else:
        rec.log(path, rr.Scalars(value))


def encode_jpeg(image: np.ndarray, quality: int = JPEG_QUALITY) -> bytes:
    ok, buf = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, quality])
    if not ok:
        raise ValueError("JPEG encoding failed")
    return buf.tobytes()


def log_camera(rec: rr.RecordingStream, frame: Frame) -> None:
    """The camera frame, compressed: the source's JPEG when it has one, else encoded here."""
    jpeg = frame.jpeg if frame.jpeg is not None else encode_jpeg(frame.image)
    rec.log(CAMERA_ENTITY, rr.EncodedImage(contents=jpeg, media_type="image/jpeg"))


RERUN_CODECS = {"h264": rr.VideoCodec.H264, "h265": rr.VideoCodec.H265}


class ImageStreams:
    """Logs the frames of each image entity (the camera, stabilised frames) in one of three ways,
    chosen at its first frame and kept for the run:

    - the recording's own H.264/H.265 packets as ``rr.VideoStream`` samples, when its frames
      carry them and the first one is a keyframe (no re-encoding; a range that starts mid-GOP
      falls back to the next two ways, since the viewer cannot decode without the keyframe);
    - H.264 encoded here (``video=True``, ``replay run --video``): a tenth of the JPEG size;
    - JPEG per frame (the default): the source's own JPEG bytes when it has them.

    The viewer decodes VideoStream with the platform's decoder: the web viewer through the
    browser's WebCodecs, the native viewer through an ``ffmpeg`` executable on PATH for H.264
    and H.265.
    """

    def __init__(self, rec: rr.RecordingStream, video: bool = False, fps: float = 30.0) -> None:
        self.rec = rec
        self.video = video
        self.fps = fps
        self._mode: dict[str, str] = {}
        self._encoders: dict[str, H264Encoder] = {}
        self._codecs: dict[str, Any] = {}
        self._latest: dict[str, list[Any]] = {}  # what each path logged for its latest frame

    def log(
        self,
        path: str,
        image: np.ndarray,
        jpeg: bytes | None = None,
        sample: VideoSample | None = None,
        *,
        send: bool = True,
    ) -> None:
        """Log one frame at ``path``; ``send=False`` only keeps it for ``log_shifted`` (for a
        caller that logged the frame itself before, as ``replay tune`` logs the camera once)."""
        mode = self._mode.get(path)
        if mode is None:
            mode = self._start(path, image, sample)
        logged: list[Any] = []
        if mode == "passthrough" and sample is not None:
            logged.append(rr.VideoStream.from_fields(sample=sample.data, is_keyframe=sample.is_keyframe))
        elif mode == "encode":
            logged += [
                rr.VideoStream.from_fields(sample=packet.data, is_keyframe=packet.is_keyframe)
                for packet in self._encoders[path].encode(image)
            ]
        else:
            contents = jpeg if jpeg is not None else encode_jpeg(image)
            logged.append(rr.EncodedImage(contents=contents, media_type="image/jpeg"))
        if send:
            for archetype in logged:
                self.rec.log(path, archetype)
        self._latest[path] = logged

    def log_shifted(self, source: str, path: str, shift: tuple[float, float]) -> None:
        """At ``path``, the frame ``source`` logged last (its JPEG or video samples, no
        re-encoding) translated by ``shift``: what a stabilised frame is, drawn by the viewer."""
        if source not in self._latest:
            raise RuntimeError(f"log_shifted: nothing logged at {source} yet")
        if path not in self._mode:
            self._mode[path] = "shifted"
            source_mode = self._mode[source]
            if source_mode in ("passthrough", "encode"):
                codec = self._codecs[source]
                self.rec.log(path, rr.VideoStream(codec=codec), static=True)
        self.rec.log(path, rr.Transform3D(translation=[shift[0], shift[1], 0.0]))
        for archetype in self._latest[source]:
            self.rec.log(path, archetype)

    def _start(self, path: str, image: np.ndarray, sample: VideoSample | None) -> str:
        if sample is not None and sample.is_keyframe:
            mode = "passthrough"
            self._codecs[path] = RERUN_CODECS[sample.codec]
            self.rec.log(path, rr.VideoStream(codec=self._codecs[path]), static=True)
        elif self.video:
            mode = "encode"
            self._encoders[path] = H264Encoder(image.shape[1], image.shape[0], self.fps)
            self._codecs[path] = rr.VideoCodec.H264
            self.rec.log(path, rr.VideoStream(codec=rr.VideoCodec.H264), static=True)
        else:
            mode = "jpeg"
        self._mode[path] = mode
        return mode

    def close(self) -> None:
        """Packets an encoder still holds (none with zero latency, but an encoder may)."""
        for path, encoder in self._encoders.items():
            for packet in encoder.flush():
                self.rec.log(
                    path, rr.VideoStream.from_fields(sample=packet.data, is_keyframe=packet.is_keyframe)
                )


def series_style(rec: rr.RecordingStream, path: str, name: str, **style: Any) -> None:
    """A time series' name and style, logged once (static)."""
    rec.log(path, rr.SeriesLines(names=name, **style), static=True)


def track_class_ids(track_ids: Any) -> np.ndarray:
    """Track ids as Rerun class ids (uint16, which picks each track's colour): a long drive's ids
    pass 65,535 (a 30-minute drive reaches 100,000) and would be refused, box and all, with a
    warning per frame; wrapped, ids 65,536 apart share a colour."""
    return np.asarray(list(track_ids), dtype=np.int64).reshape(-1) % 65536


def boxes_array(array: Any) -> np.ndarray:
    """Boxes as an (N, 4) float32 array, also for an empty list."""
    return np.asarray(array, dtype=np.float32).reshape(-1, 4)


def xyxy_boxes(boxes: Any, **style: Any) -> rr.Boxes2D:
    """Boxes given as (x1, y1, x2, y2) rows (any sequence, also empty), with their style
    (labels, colors, class_ids, radii, show_labels...): how every stack draws its boxes."""
    return rr.Boxes2D(array=boxes_array(boxes), array_format=rr.Box2DFormat.XYXY, **style)


def log_ground_truth_styles(rec: rr.RecordingStream) -> None:
    series_style(rec, "/ground_truth/pitch_deg", "true pitch (deg)", colors=GT_COLOUR, widths=2.0)
    for axis in ("dx", "dy"):
        series_style(
            rec, f"/ground_truth/shake_motion/{axis}", f"true shake {axis}", colors=GT_COLOUR, widths=2.0
        )


class GroundTruthLogger:
    """Logs ground truth; remembers the previous frame's shake to log the true inter-frame motion."""

    def __init__(self) -> None:
        self._previous_shake: tuple[float, float] | None = None
        self._logged_weather: str | None = None
        self._tracks: set[int] = set()

    def log(self, rec: rr.RecordingStream, truth: GroundTruth) -> None:
        objects = [o for o in truth.objects if o.visible]
        if objects:
            rec.log(
                "/ground_truth/boxes",
                rr.Boxes2D(
                    array=np.array([o.box_xyxy for o in objects], dtype=np.float32),
                    array_format=rr.Box2DFormat.XYXY,
                    labels=[
                        f"{o.label} #{o.track_id} {o.distance_m:.1f} m"
                        + (f" TTC {o.ttc_s:.1f} s" if o.ttc_s is not None else "")
                        for o in objects
                    ],
                    colors=GT_COLOUR,
                    show_labels=True,
                ),
            )
        else:
            rec.log("/ground_truth/boxes", rr.Clear(recursive=False))
        seen = set()
        for o in truth.objects:
            seen.add(o.track_id)
            log_scalar(rec, f"/ground_truth/distance/{o.track_id}", o.distance_m)
            if o.ttc_s is not None:
                log_scalar(rec, f"/ground_truth/ttc/{o.track_id}", o.ttc_s)
        for gone in self._tracks - seen:
            rec.log(f"/ground_truth/distance/{gone}", rr.Clear(recursive=False))
        self._tracks = seen
        if truth.lanes:
            rec.log(
                "/ground_truth/lanes",
                rr.LineStrips2D(
                    [np.asarray(line, dtype=np.float32) for line in truth.lanes], colors=GT_COLOUR
                ),
            )
        if truth.vanishing_point is not None:
            rec.log(
                "/ground_truth/vanishing_point",
                rr.Points2D([truth.vanishing_point], colors=GT_COLOUR, radii=4.0),
            )
        if truth.pitch_rad is not None:
            log_scalar(rec, "/ground_truth/pitch_deg", float(np.degrees(truth.pitch_rad)))
        log_scalar(rec, "/ground_truth/shake_offset/x", truth.shake_offset[0])
        log_scalar(rec, "/ground_truth/shake_offset/y", truth.shake_offset[1])
        if self._previous_shake is not None:
            log_scalar(rec, "/ground_truth/shake_motion/dx", truth.shake_offset[0] - self._previous_shake[0])
            log_scalar(rec, "/ground_truth/shake_motion/dy", truth.shake_offset[1] - self._previous_shake[1])
        self._previous_shake = truth.shake_offset
        if truth.weather != self._logged_weather:
            rec.log(
                "/ground_truth/weather", rr.TextLog(f"weather: {truth.weather}", level=rr.TextLogLevel.INFO)
            )
            self._logged_weather = truth.weather
        if truth.collision_frame is not None and truth.collision_frame == truth.frame_index:
            rec.log("/ground_truth/events", rr.TextLog("collision", level=rr.TextLogLevel.CRITICAL))


@singledispatch
def log_result(result: Any, rec: rr.RecordingStream, prefix: str) -> None:
    """Log one stage's typed result under ``prefix`` (``/<variant>/<stage>``)."""
    raise TypeError(f"no Rerun logging for {type(result).__name__}")


@dataclass(frozen=True)
class ShiftedCamera:
    """A whole frame that is the camera image translated by ``shift`` (x, y pixels): logged as
    the camera's own JPEG or video samples under a ``Transform3D`` translation, which the 2-D
    view draws, so the frame costs no encoding (a stabilised frame is exactly this)."""

    shift: tuple[float, float]


@singledispatch
def frame_images(result: Any) -> dict[str, np.ndarray | ShiftedCamera]:
    """Whole frames in a result (``{"frame": stabilised}``), logged under its prefix by the run's
    ``ImageStreams`` (JPEG or video), not by ``log_result``."""
    return {}


@singledispatch
def event_state(result: Any) -> tuple[object, str, str] | None:
    """(state, text, level) of a result whose state changes deserve a line in the events log."""
    return None


class ResultLogger:
    """Logs each stage result, plus a text line whenever a labelled state changes.

    The state (last warning level, last weather label per variant) lives here, one instance per
    recording, so the stateless ``log_result`` functions stay pure mappings.
    """

    def __init__(self, rec: rr.RecordingStream, images: ImageStreams | None = None) -> None:
        self.rec = rec
        self.images = images if images is not None else ImageStreams(rec)
        self._last: dict[str, object] = {}

    def log(self, prefix: str, result: Any) -> None:
        log_result(result, self.rec, prefix)
        for name, image in frame_images(result).items():
            if isinstance(image, ShiftedCamera):
                self.images.log_shifted(CAMERA_ENTITY, f"{prefix}/{name}", image.shift)
            else:
                self.images.log(f"{prefix}/{name}", image)
        state = event_state(result)
        if state is not None:
            value, text, level = state
            if self._last.get(prefix) != value:
                self.rec.log(f"{prefix}/events", rr.TextLog(text, level=level))
                self._last[prefix] = value
