"""A run's .rrd back to MCAP with Foxglove schemas, so a Foxglove user opens our results in Foxglove.

    replay export RUN.rrd -o results.mcap

Topics:

- ``/camera``: foxglove.CompressedImage (``jpeg``/``png``, the .rrd's bytes unchanged), or
  foxglove.CompressedVideo (``h264``/``h265``/...) when ``/camera`` holds VideoStream samples.
- ``/<variant>/annotations`` and ``/ground_truth/annotations``: one foxglove.ImageAnnotations per
  frame (empty where nothing is drawn, so Foxglove clears the last boxes) with every Boxes2D (closed
  LINE_LOOP), LineStrips2D (LINE_STRIP), Points2D (POINTS) and Arrows2D (LINE_LIST) under that
  prefix, in the camera's pixel coordinates as logged, labels as TextAnnotations. Each annotation's
  ``metadata`` holds ``entity`` = the Rerun entity path it came from. Each frame holds what the
  viewer shows there (latest-at: the last value logged at or before it, nothing after a Clear);
  labels Rerun hides (``show_labels`` off) stay hidden. Seed 000's targets, which Rerun draws over
  the stabilised frame whose coordinates they are in, land on the raw camera here (a few px off).
- every Scalars entity: its own topic (the entity path), JSON ``{"value": float}`` (null for NaN or
  infinity, which JSON cannot write).
- every TextLog entity (events, markers): foxglove.Log on the entity path.

Every message's log time and ``timestamp`` is the ``time`` timeline of its frame. The run's manifest
(``replay.manifest``) is the metadata record ``adas_replay``, key ``manifest``.
"""

from __future__ import annotations

import json
import math
import zlib
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from foxglove_schemas_protobuf.Color_pb2 import Color
from foxglove_schemas_protobuf.CompressedImage_pb2 import CompressedImage
from foxglove_schemas_protobuf.CompressedVideo_pb2 import CompressedVideo
from foxglove_schemas_protobuf.ImageAnnotations_pb2 import ImageAnnotations
from foxglove_schemas_protobuf.KeyValuePair_pb2 import KeyValuePair
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.Point2_pb2 import Point2
from foxglove_schemas_protobuf.PointsAnnotation_pb2 import PointsAnnotation
from foxglove_schemas_protobuf.TextAnnotation_pb2 import TextAnnotation
from google.protobuf.message import Message
from google.protobuf.timestamp_pb2 import Timestamp
from mcap.well_known import MessageEncoding, SchemaEncoding
from mcap.writer import CompressionType
from mcap.writer import Writer as McapWriter
from mcap_protobuf.schema import register_schema

from replay.errors import InputError
from replay.manifest import PROPERTY, RunManifest
from replay.mcap_writer import CAMERA_FRAME_ID
from replay.signals import _load_store, read_manifest

CAMERA_ENTITY = "/camera"
CAMERA_TOPIC = "/camera"
GROUND_TRUTH = "ground_truth"
OVERLAY_ARCHETYPES = ("Boxes2D", "LineStrips2D", "Points2D", "Arrows2D")
# Top-level entities that are not a variant's (nor the truth's) drawing.
NOT_OVERLAY_GROUPS = {"camera", "markers", "run", "__properties"}
IMAGE_FORMATS = {"image/jpeg": "jpeg", "image/jpg": "jpeg", "image/png": "png"}
VIDEO_FORMATS = {"H264": "h264", "H265": "h265", "AV1": "av1", "VP9": "vp9"}
VIDEO_CODECS = {
    1635148593: "H264",
    1751479857: "H265",
    1635135537: "AV1",
    1987063864: "VP8",
    1987063865: "VP9",
}
LOG_LEVELS = {
    "TRACE": Log.DEBUG,
    "DEBUG": Log.DEBUG,
    "INFO": Log.INFO,
    "WARN": Log.WARNING,
    "WARNING": Log.WARNING,
    "ERROR": Log.ERROR,
    "CRITICAL": Log.FATAL,
}
SCALAR_SCHEMA = {
    "title": "adas_replay.Scalar",
    "type": "object",
    "properties": {"value": {"type": ["number", "null"], "description": "null where the run logged NaN"}},
    "required": ["value"],
}
SERIES_RANK = 1_000_000  # at one time: camera, then annotations, then scalars and logs
DEFAULT_THICKNESS = 2.0  # px; Rerun draws unstyled lines about this wide
FONT_SIZE = 12.0
LABEL_BACKGROUND = Color(r=0.0, g=0.0, b=0.0, a=0.6)
# Rerun colours an entity without colours from its path (and tracks by class id): a fixed palette
# keeps each entity (and each track) one colour from frame to frame here too.
PALETTE = [
    (0.12, 0.47, 0.71),
    (1.0, 0.5, 0.05),
    (0.17, 0.63, 0.17),
    (0.84, 0.15, 0.16),
    (0.58, 0.4, 0.74),
    (0.55, 0.34, 0.29),
    (0.89, 0.47, 0.76),
    (0.74, 0.74, 0.13),
    (0.09, 0.75, 0.81),
]


@dataclass
class ExportSummary:
    """What an export wrote: messages per topic and how many camera frames."""

    source: Path
    output: Path
    frames: int
    camera_format: str
    messages: dict[str, int] = field(default_factory=dict)

    @property
    def total_messages(self) -> int:
        return sum(self.messages.values())

    def topics(self, suffix: str = "") -> list[str]:
        return [t for t in self.messages if t.endswith(suffix)]


@dataclass
class CameraTrack:
    """The camera's frames in order, their times (ns) and their encoded bytes."""

    frames: np.ndarray
    time_ns: np.ndarray
    payloads: list[bytes]
    formats: list[str]  # each frame's: jpeg | png, or the video's h264 | h265 | av1 | vp9
    video: bool  # CompressedVideo rather than CompressedImage

    @property
    def format(self) -> str:
        return "/".join(sorted(set(self.formats)))


@dataclass(order=True)
class _Pending:
    """One message to write; sorted by log time, then by the order topics were produced."""

    log_time: int
    rank: int
    topic: str = field(compare=False)
    payload: bytes = field(compare=False)


# --- reading the .rrd -------------------------------------------------------------------------


def _present(cell: Any) -> bool:
    """Whether a dataframe cell holds data (not null/NaN from an outer join)."""
    if cell is None:
        return False
    if isinstance(cell, float):
        return not math.isnan(cell)
    return True


def _cell(row: dict[str, Any], entity: str, component: str) -> Any:
    value = row.get(f"{entity}:{component}")
    return value if _present(value) else None


def _blob(cell: Any) -> bytes:
    """A Blob cell as bytes: the reader gives bytes, a uint8 array, or a list holding one of them."""
    if isinstance(cell, bytes):
        return cell
    if isinstance(cell, np.ndarray) and cell.dtype == np.uint8:
        return cell.tobytes()
    if len(cell) != 1:
        raise ValueError(f"a blob cell with {len(cell)} entries")
    return _blob(cell[0])


def _image_format(media_type: Any, data: bytes) -> str:
    """jpeg or png, from the media type and, where none was logged, the bytes' signature."""
    if media_type is not None and len(media_type):
        name = IMAGE_FORMATS.get(str(media_type[0]).lower())
        if name is not None:
            return name
    return "png" if data[:4] == b"\x89PNG" else "jpeg"


def _camera_rows(path: Path, store: Any) -> Any:
    no_camera = InputError(path, "no /camera images in the recording (not a run of `replay run`?)")
    if CAMERA_ENTITY not in [str(e) for e in store.schema().entity_paths()]:
        raise no_camera
    try:
        frame = store.reader(index="frame", contents=[CAMERA_ENTITY]).to_pandas()
    except ValueError:  # the reader's error for a store without the `frame` timeline
        raise InputError(path, "/camera has no `frame` timeline") from None
    if frame.empty:
        raise no_camera
    if "time" not in frame.columns or frame["time"].isna().any():
        raise InputError(path, "/camera has no `time` timeline to give the messages their timestamps")
    return frame.sort_values("frame", kind="stable")


def read_camera(path: Path, store: Any) -> CameraTrack:
    """The /camera frames: EncodedImage blobs, or VideoStream samples with their static codec."""
    frame = _camera_rows(path, store)
    blob, sample = f"{CAMERA_ENTITY}:EncodedImage:blob", f"{CAMERA_ENTITY}:VideoStream:sample"
    video = blob not in frame.columns and sample in frame.columns
    column = sample if video else blob
    if column not in frame.columns:
        raise InputError(path, "/camera holds neither EncodedImage nor VideoStream data")
    frame = frame[frame[column].map(_present)].drop_duplicates("frame", keep="last")
    payloads = [_blob(c) for c in frame[column]]
    if video:
        formats = [_video_format(path, store, frame)] * len(payloads)
    else:
        media = f"{CAMERA_ENTITY}:EncodedImage:media_type"
        types = frame[media] if media in frame.columns else [None] * len(payloads)
        formats = [_image_format(t if _present(t) else None, p) for t, p in zip(types, payloads, strict=True)]
    return CameraTrack(
        frames=frame["frame"].to_numpy(np.int64),
        time_ns=frame["time"].to_numpy("datetime64[ns]").astype(np.int64),
        payloads=payloads,
        formats=formats,
        video=video,
    )


def _video_format(path: Path, store: Any, rows: Any) -> str:
    column = f"{CAMERA_ENTITY}:VideoStream:codec"
    cells = [c for c in rows.get(column, []) if _present(c) and len(c)]
    if not cells:  # the codec is logged static; the frame-indexed rows may not join it
        static = store.reader(index=None, contents=[CAMERA_ENTITY]).to_pandas()
        cells = [c for c in static.get(column, []) if _present(c) and len(c)]
    if not cells:
        raise InputError(path, "/camera VideoStream has no codec")
    codec = VIDEO_CODECS.get(int(cells[0][0]), str(cells[0][0]))
    if codec not in VIDEO_FORMATS:
        raise InputError(path, f"/camera is {codec} video, which Foxglove's CompressedVideo cannot carry")
    return VIDEO_FORMATS[codec]


def entity_archetypes(store: Any) -> dict[str, set[str]]:
    """{entity path: archetype names with non-static data} ("Boxes2D", "Scalars", ...)."""
    found: dict[str, set[str]] = {}
    for column in store.schema().component_columns():
        if column.is_static or column.is_property:
            continue
        archetype = str(column.component).split(":", 1)[0]
        found.setdefault(str(column.entity_path), set()).add(archetype)
    return found


def overlay_groups(archetypes: dict[str, set[str]], manifest: RunManifest | None) -> dict[str, list[str]]:
    """{group: its overlay entities}: every variant of the manifest (also one that draws nothing),
    every other top-level prefix that draws something, the ground truth last."""
    groups: dict[str, list[str]] = {v.name: [] for v in manifest.variants} if manifest else {}
    for entity in sorted(archetypes):
        if not archetypes[entity] & set(OVERLAY_ARCHETYPES):
            continue
        top = entity.strip("/").split("/", 1)[0]
        if top not in NOT_OVERLAY_GROUPS:
            groups.setdefault(top, []).append(entity)
    if GROUND_TRUTH in groups:
        groups[GROUND_TRUTH] = groups.pop(GROUND_TRUTH)
    return groups


def _rows_at(store: Any, entity: str, frames: np.ndarray) -> dict[int, dict[str, Any]]:
    """{frame: row} of what Rerun shows for ``entity`` at each camera frame (latest-at: the last
    value logged at or before it, empty after a Clear), as the viewer draws it."""
    frame = store.reader(
        index="frame", contents=[entity], fill_latest_at=True, using_index_values=frames
    ).to_pandas()
    return {int(f): row for f, row in zip(frame["frame"], frame.to_dict("records"), strict=True)}


def _logged_rows(store: Any, entity: str) -> Iterator[dict[str, Any]]:
    """The rows where ``entity`` was logged (scalars and text are events, not state)."""
    frame = store.reader(index="frame", contents=[entity]).to_pandas()
    if not frame.empty:
        yield from frame.sort_values("frame", kind="stable").to_dict("records")


# --- annotations ------------------------------------------------------------------------------


def _timestamp(ns: int) -> Timestamp:
    return Timestamp(seconds=ns // 1_000_000_000, nanos=ns % 1_000_000_000)


def _rgba(packed: int) -> Color:
    """Rerun's 0xRRGGBBAA as a Foxglove colour."""
    packed = int(packed)
    return Color(
        r=((packed >> 24) & 255) / 255.0,
        g=((packed >> 16) & 255) / 255.0,
        b=((packed >> 8) & 255) / 255.0,
        a=(packed & 255) / 255.0,
    )


def _palette(key: int) -> Color:
    r, g, b = PALETTE[key % len(PALETTE)]
    return Color(r=r, g=g, b=b, a=1.0)


def _clamped(cell: Any, i: int) -> Any:
    """Instance ``i`` of a component, Rerun's way: a shorter list repeats its last value."""
    if cell is None or not len(cell):
        return None
    return cell[min(i, len(cell) - 1)]


def _colours(row: dict[str, Any], entity: str, archetype: str, n: int) -> list[Color]:
    colors = _cell(row, entity, f"{archetype}:colors")
    class_ids = _cell(row, entity, f"{archetype}:class_ids")
    fallback = zlib.crc32(entity.encode())
    out = []
    for i in range(n):
        c = _clamped(colors, i)
        if c is not None:
            out.append(_rgba(c))
        else:
            k = _clamped(class_ids, i)
            out.append(_palette(int(k) if k is not None else fallback))
    return out


def _thickness(row: dict[str, Any], entity: str, archetype: str, i: int = 0) -> float:
    # Rerun radii: positive in scene units (px here), negative in UI points; Foxglove wants a width.
    radius = _clamped(_cell(row, entity, f"{archetype}:radii"), i)
    return max(2.0 * abs(float(radius)), 1.0) if radius is not None else DEFAULT_THICKNESS


def _labels(row: dict[str, Any], entity: str, archetype: str, n: int) -> list[str | None]:
    """Each instance's label; a single label over several instances is drawn once (as Rerun does)."""
    show = _cell(row, entity, f"{archetype}:show_labels")
    labels = _cell(row, entity, f"{archetype}:labels")
    if labels is None or not len(labels) or (show is not None and len(show) and not bool(show[0])):
        return [None] * n
    if len(labels) == n:
        return [str(t) for t in labels]
    return [str(labels[0])] + [None] * (n - 1)


def _xy(cell: Any) -> np.ndarray:
    if cell is None or not len(cell):
        return np.zeros((0, 2), np.float64)
    return np.stack([np.asarray(p, np.float64) for p in cell]).reshape(-1, 2)


def _points(xy: np.ndarray) -> list[Point2]:
    return [Point2(x=float(x), y=float(y)) for x, y in xy]


def _text(position: np.ndarray, text: str, colour: Color, ts: Timestamp, entity: str) -> TextAnnotation:
    return TextAnnotation(
        timestamp=ts,
        position=Point2(x=float(position[0]), y=float(position[1])),
        text=text,
        font_size=FONT_SIZE,
        text_color=colour,
        background_color=LABEL_BACKGROUND,
        metadata=[KeyValuePair(key="entity", value=entity)],
    )


def box_corners(centers: Any, half_sizes: Any) -> np.ndarray:
    """(N, 4, 2) corners, clockwise from the top-left, of boxes stored as centers + half sizes."""
    half = _xy(half_sizes)
    c = _xy(centers)
    if len(c) == 0:
        c = np.zeros_like(half)  # Rerun's default center is the origin
    n = len(half)
    c = c[np.minimum(np.arange(n), len(c) - 1)] if n else c[:0]
    lo, hi = c - half, c + half
    return np.stack(
        [lo, np.stack([hi[:, 0], lo[:, 1]], 1), hi, np.stack([lo[:, 0], hi[:, 1]], 1)], axis=1
    ).reshape(n, 4, 2)


def _annotation(
    kind: int, xy: np.ndarray, colour: Color, thickness: float, ts: Timestamp, entity: str
) -> PointsAnnotation:
    return PointsAnnotation(
        timestamp=ts,
        type=kind,
        points=_points(xy),
        outline_color=colour,
        thickness=thickness,
        metadata=[KeyValuePair(key="entity", value=entity)],
    )


def _boxes(row: dict[str, Any], entity: str, ts: Timestamp, out: ImageAnnotations) -> None:
    corners = box_corners(_cell(row, entity, "Boxes2D:centers"), _cell(row, entity, "Boxes2D:half_sizes"))
    n = len(corners)
    colours = _colours(row, entity, "Boxes2D", n)
    for i, (quad, colour, label) in enumerate(
        zip(corners, colours, _labels(row, entity, "Boxes2D", n), strict=True)
    ):
        thickness = _thickness(row, entity, "Boxes2D", i)
        out.points.append(_annotation(PointsAnnotation.LINE_LOOP, quad, colour, thickness, ts, entity))
        if label:
            out.texts.append(_text(quad[0], label, colour, ts, entity))


def _strips(row: dict[str, Any], entity: str, ts: Timestamp, out: ImageAnnotations) -> None:
    cell = _cell(row, entity, "LineStrips2D:strips")
    strips = [_xy(s) for s in (cell if cell is not None else [])]
    strips = [s for s in strips if len(s)]  # an empty strip draws nothing in Rerun either
    colours = _colours(row, entity, "LineStrips2D", len(strips))
    labels = _labels(row, entity, "LineStrips2D", len(strips))
    for i, (xy, colour, label) in enumerate(zip(strips, colours, labels, strict=True)):
        thickness = _thickness(row, entity, "LineStrips2D", i)
        out.points.append(_annotation(PointsAnnotation.LINE_STRIP, xy, colour, thickness, ts, entity))
        if label:
            out.texts.append(_text(xy[0], label, colour, ts, entity))


def _points2d(row: dict[str, Any], entity: str, ts: Timestamp, out: ImageAnnotations) -> None:
    xy = _xy(_cell(row, entity, "Points2D:positions"))
    if not len(xy):
        return
    colours = _colours(row, entity, "Points2D", len(xy))
    # One POINTS annotation per entity with a colour per point; Foxglove has one size for them all.
    points = _annotation(
        PointsAnnotation.POINTS, xy, colours[0], _thickness(row, entity, "Points2D"), ts, entity
    )
    points.outline_colors.extend(colours)
    out.points.append(points)
    for p, colour, label in zip(xy, colours, _labels(row, entity, "Points2D", len(xy)), strict=True):
        if label:
            out.texts.append(_text(p, label, colour, ts, entity))


def _arrows(row: dict[str, Any], entity: str, ts: Timestamp, out: ImageAnnotations) -> None:
    vectors = _xy(_cell(row, entity, "Arrows2D:vectors"))
    if not len(vectors):
        return
    origins = _xy(_cell(row, entity, "Arrows2D:origins"))
    if not len(origins):
        origins = np.zeros_like(vectors)
    origins = origins[np.minimum(np.arange(len(vectors)), len(origins) - 1)]
    tips = origins + vectors
    colours = _colours(row, entity, "Arrows2D", len(vectors))
    segments = np.stack([origins, tips], axis=1).reshape(-1, 2)
    # LINE_LIST: outline_colors is one colour per segment, i.e. per arrow.
    arrows = _annotation(
        PointsAnnotation.LINE_LIST, segments, colours[0], _thickness(row, entity, "Arrows2D"), ts, entity
    )
    arrows.outline_colors.extend(colours)
    out.points.append(arrows)
    for tip, colour, label in zip(tips, colours, _labels(row, entity, "Arrows2D", len(vectors)), strict=True):
        if label:
            out.texts.append(_text(tip, label, colour, ts, entity))


DRAWERS = {"Boxes2D": _boxes, "LineStrips2D": _strips, "Points2D": _points2d, "Arrows2D": _arrows}


def annotation_messages(
    store: Any, entities: Sequence[str], archetypes: dict[str, set[str]], camera: CameraTrack
) -> list[ImageAnnotations]:
    """One ImageAnnotations per camera frame with everything the entities draw at that frame."""
    per_entity = {e: _rows_at(store, e, camera.frames) for e in entities}
    messages = []
    for f, ns in zip(camera.frames.tolist(), camera.time_ns.tolist(), strict=True):
        ts = _timestamp(ns)
        message = ImageAnnotations()
        for entity in entities:
            row = per_entity[entity].get(f)
            if row is None:
                continue
            for archetype in OVERLAY_ARCHETYPES:
                if archetype in archetypes[entity]:
                    DRAWERS[archetype](row, entity, ts, message)
        messages.append(message)
    return messages


# --- scalars and logs -------------------------------------------------------------------------


def _row_time(row: dict[str, Any], times: dict[int, int]) -> int | None:
    """The frame's camera time; the row's own ``time`` for a frame the camera does not have."""
    f = row.get("frame")
    if _present(f) and int(f) in times:
        return times[int(f)]
    t = row.get("time")
    if t is None or t != t:  # null, or NaT (the only value unequal to itself)
        return None
    return int(np.datetime64(t, "ns").astype(np.int64))


def _json_number(value: float) -> float | None:
    return value if math.isfinite(value) else None


def scalar_messages(store: Any, entity: str, times: dict[int, int]) -> Iterator[tuple[int, bytes]]:
    """(time ns, JSON) of each value the entity logged; a Clear (an empty cell) writes nothing."""
    for row in _logged_rows(store, entity):
        cell = _cell(row, entity, "Scalars:scalars")
        t = _row_time(row, times)
        if cell is None or not len(cell) or t is None:
            continue
        values = [float(v) for v in cell]
        doc: dict[str, Any] = {"value": _json_number(values[0])}
        if len(values) > 1:  # several series in one entity: all of them, the first as "value"
            doc["values"] = [_json_number(v) for v in values]
        yield t, json.dumps(doc).encode()


def log_messages(store: Any, entity: str, times: dict[int, int]) -> Iterator[tuple[int, Log]]:
    """(time ns, foxglove.Log) of each line the entity logged, its level mapped to Foxglove's."""
    for row in _logged_rows(store, entity):
        texts = _cell(row, entity, "TextLog:text")
        t = _row_time(row, times)
        if texts is None or t is None:
            continue
        levels = _cell(row, entity, "TextLog:level")
        for i, text in enumerate(texts):
            level = _clamped(levels, i)
            mapped = LOG_LEVELS.get(str(level).upper(), Log.UNKNOWN) if level is not None else Log.INFO
            yield t, Log(timestamp=_timestamp(t), level=mapped, message=str(text), name=entity)


# --- writing ----------------------------------------------------------------------------------


class _Channels:
    """Registers each topic's schema and channel once, on first use."""

    def __init__(self, writer: McapWriter) -> None:
        self._writer = writer
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._sequence: Counter[str] = Counter()

    def protobuf(self, topic: str, message_type: type[Message]) -> None:
        name = message_type.DESCRIPTOR.full_name
        if name not in self._schemas:
            self._schemas[name] = register_schema(self._writer, message_type)
        if topic not in self._channels:
            self._channels[topic] = self._writer.register_channel(
                topic, MessageEncoding.Protobuf, self._schemas[name]
            )

    def json(self, topic: str) -> None:
        name = str(SCALAR_SCHEMA["title"])
        if name not in self._schemas:
            self._schemas[name] = self._writer.register_schema(
                name, SchemaEncoding.JSONSchema, json.dumps(SCALAR_SCHEMA).encode()
            )
        if topic not in self._channels:
            self._channels[topic] = self._writer.register_channel(
                topic, MessageEncoding.JSON, self._schemas[name]
            )

    def write(self, message: _Pending) -> None:
        seq = self._sequence[message.topic]
        self._writer.add_message(
            self._channels[message.topic], message.log_time, message.payload, message.log_time, seq
        )
        self._sequence[message.topic] = seq + 1

    @property
    def counts(self) -> dict[str, int]:
        return {topic: self._sequence[topic] for topic in self._channels}


def _camera_pending(camera: CameraTrack, channels: _Channels) -> list[_Pending]:
    kind = CompressedVideo if camera.video else CompressedImage
    channels.protobuf(CAMERA_TOPIC, kind)
    pending = []
    for ns, data, fmt in zip(camera.time_ns.tolist(), camera.payloads, camera.formats, strict=True):
        message = kind(timestamp=_timestamp(ns), frame_id=CAMERA_FRAME_ID, data=data, format=fmt)
        pending.append(_Pending(ns, 0, CAMERA_TOPIC, message.SerializeToString()))
    return pending


def _series_pending(
    store: Any, archetypes: dict[str, set[str]], times: dict[int, int], channels: _Channels, rank: int
) -> list[_Pending]:
    pending = []
    for entity in sorted(archetypes):
        if entity == CAMERA_ENTITY:
            continue
        if "Scalars" in archetypes[entity]:
            channels.json(entity)
            pending += [_Pending(t, rank, entity, data) for t, data in scalar_messages(store, entity, times)]
        if "TextLog" in archetypes[entity]:
            # A topic has one schema: an entity with both scalars and text puts its text beside.
            topic = f"{entity}/log" if "Scalars" in archetypes[entity] else entity
            channels.protobuf(topic, Log)
            pending += [
                _Pending(t, rank + 1, topic, m.SerializeToString())
                for t, m in log_messages(store, entity, times)
            ]
    return pending


def _manifest(path: Path, store: Any) -> RunManifest | None:
    """The run's manifest; None for a recording `replay run` did not make (it is optional here)."""
    try:
        return read_manifest(path, store)
    except InputError:
        return None


def _check_paths(source: Path, output: Path) -> None:
    if not source.is_file():
        raise InputError(source, "file not found")
    if source.suffix != ".rrd":
        raise InputError(source, "not an .rrd file (export reads the output of `replay run`)")
    if output.suffix != ".mcap":
        raise InputError(output, "output must be an .mcap file")
    if output.resolve() == source.resolve():
        raise InputError(output, "output would overwrite the input")


def export_run(source: str | Path, output: str | Path) -> ExportSummary:
    """Write the run ``source`` (.rrd) as ``output`` (.mcap) with Foxglove schemas."""
    source, output = Path(source), Path(output)
    _check_paths(source, output)
    # The camera's blobs are read on their own; the other images (stabilised frames, masks, LGMD
    # layers) are not exported and are dropped as the rest streams by, so memory stays small.
    camera = read_camera(source, _load_store(source, [CAMERA_ENTITY], keep_images=True))
    store = _load_store(source)
    manifest = _manifest(source, store)
    archetypes = entity_archetypes(store)
    times = dict(zip(camera.frames.tolist(), camera.time_ns.tolist(), strict=True))
    output.parent.mkdir(parents=True, exist_ok=True)
    with open(output, "wb") as file:
        writer = McapWriter(file, compression=CompressionType.ZSTD)
        writer.start(profile="", library="adas-replay export")
        if manifest is not None:
            writer.add_metadata(PROPERTY, {"manifest": manifest.to_json()})
        writer.add_metadata("export", {"source": source.name, "frames": str(len(camera.frames))})
        channels = _Channels(writer)
        pending = _camera_pending(camera, channels)
        for rank, (group, entities) in enumerate(overlay_groups(archetypes, manifest).items(), start=1):
            topic = f"/{group}/annotations"
            channels.protobuf(topic, ImageAnnotations)
            messages = annotation_messages(store, entities, archetypes, camera)
            pending += [
                _Pending(ns, rank, topic, m.SerializeToString())
                for ns, m in zip(camera.time_ns.tolist(), messages, strict=True)
            ]
        pending += _series_pending(store, archetypes, times, channels, rank=SERIES_RANK)
        for message in sorted(pending):  # time order across topics, as a recorder would write them
            channels.write(message)
        writer.finish()
    return ExportSummary(source, output, len(camera.frames), camera.format, channels.counts)
