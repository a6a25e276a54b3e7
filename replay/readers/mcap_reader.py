"""MCAP drives: foxglove.CompressedImage / RawImage (protobuf) and ROS 2 sensor_msgs Image /
CompressedImage (CDR), decoded by the mcap decoder packages, read as a stream."""

from __future__ import annotations

import json
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, BinaryIO

from mcap.decoder import DecoderFactory as McapDecoderFactory
from mcap.exceptions import McapError
from mcap.reader import McapReader, make_reader
from mcap.records import Schema
from mcap.well_known import MessageEncoding
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoderFactory
from mcap_ros2.decoder import DecoderFactory as Ros2DecoderFactory

from replay.camera_toml import load_camera_toml
from replay.errors import InputError
from replay.frames import Frame
from replay.ground_truth import GroundTruth
from replay.readers.images import decode_compressed, decode_raw
from stages.camera import CameraModel

COMPRESSED_SCHEMAS = {"foxglove.CompressedImage", "sensor_msgs/msg/CompressedImage"}
RAW_SCHEMAS = {"foxglove.RawImage", "sensor_msgs/msg/Image"}
CALIBRATION_SCHEMAS = {"foxglove.CameraCalibration", "sensor_msgs/msg/CameraInfo"}
GROUND_TRUTH_TOPIC = "/ground_truth"


class JsonDecoderFactory(McapDecoderFactory):
    """JSON messages (our ground-truth channel) decode to plain Python values."""

    def decoder_for(self, message_encoding: str, schema: Schema | None) -> Callable[[bytes], Any] | None:
        return json.loads if message_encoding == MessageEncoding.JSON else None


def _reader(stream: BinaryIO) -> McapReader:
    factories = [ProtobufDecoderFactory(), Ros2DecoderFactory(), JsonDecoderFactory()]
    return make_reader(stream, decoder_factories=factories)


def _stamp_ns(message: Any, fallback: int) -> int:
    """Sensor timestamp of a Foxglove (timestamp) or ROS 2 (header.stamp) message."""
    if hasattr(message, "timestamp") and message.HasField("timestamp"):
        return message.timestamp.seconds * 1_000_000_000 + message.timestamp.nanos
    header = getattr(message, "header", None)
    if header is not None:
        ns = header.stamp.sec * 1_000_000_000 + header.stamp.nanosec
        if ns:
            return ns
    return fallback


def _camera_from_calibration(message: Any, schema: str, mount: dict[str, str]) -> CameraModel:
    """CameraModel from foxglove.CameraCalibration or sensor_msgs/CameraInfo plus mount metadata."""
    ros = schema == "sensor_msgs/msg/CameraInfo"
    k = list(message.k if ros else message.K)
    d = [float(x) for x in (message.d if ros else message.D)]
    model = message.distortion_model
    if model in ("kannala_brandt", "equidistant", "fisheye"):
        distortion_model, distortion = "fisheye", tuple((d + [0.0] * 4)[:4])
    elif any(d):
        d5 = (d + [0.0] * 5)[:5]
        if d5[2] or d5[3]:
            raise ValueError("tangential distortion (p1, p2) is not supported")
        distortion_model, distortion = "radial", (d5[0], d5[1], d5[4])
    else:
        distortion_model, distortion = "none", ()
    estimated = tuple(x for x in mount.get("estimated", "").split(",") if x)
    missing = [key for key in ("mounting_height_m", "pitch_rad") if key not in mount]
    return CameraModel(
        width=int(message.width),
        height=int(message.height),
        fx=float(k[0]),
        fy=float(k[4]),
        cx=float(k[2]),
        cy=float(k[5]),
        distortion_model=distortion_model,  # type: ignore[arg-type]
        distortion=distortion,
        mounting_height_m=float(mount.get("mounting_height_m", 1.2)),
        pitch_rad=float(mount.get("pitch_rad", 0.0)),
        facing=mount.get("facing", "front"),  # type: ignore[arg-type]
        estimated=estimated + tuple(m for m in missing if m not in estimated),
    )


class McapRecording:
    """A drive stored in MCAP. Reads the summary up front, frames lazily."""

    def __init__(
        self, path: str | Path, camera_file: str | Path | None = None, topic: str | None = None
    ) -> None:
        self.path = Path(path)
        self._wanted_topic = topic
        self.name = self.path.stem
        try:
            with open(self.path, "rb") as stream:
                reader = _reader(stream)
                summary = reader.get_summary()
                metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
                self._scan(reader, summary)
                camera = self._embedded_camera(reader, metadata.get("camera_mount", {}))
                self._first_image = self._decode_first(reader)
        except McapError as exc:
            raise InputError(self.path, f"not a readable MCAP file ({type(exc).__name__}: {exc})") from None
        except (OSError, ValueError) as exc:
            raise InputError(self.path, f"cannot read MCAP: {exc}") from None
        drive = metadata.get("drive", {})
        self.fps = float(drive.get("fps", 0.0)) or self._fps_estimate
        if camera_file is not None:
            camera = load_camera_toml(camera_file)
        elif camera is None:
            sidecar = self.path.with_suffix(".toml")
            if sidecar.is_file():
                camera = load_camera_toml(sidecar)
        if camera is None:
            h, w = self._first_image.shape[:2]
            camera = CameraModel.from_fov(
                w, h, 60.0, estimated=("fx", "fy", "cx", "cy", "mounting_height_m", "pitch_rad")
            )
            print(
                f"replay: warning: {self.path}: no camera calibration; assuming a 60 degree pinhole",
                file=sys.stderr,
            )
        self.camera = camera

    def _scan(self, reader: McapReader, summary: Any) -> None:
        if summary is None:
            raise ValueError("no summary section (file truncated?)")
        images: list[tuple[str, str]] = []
        self._calibration: tuple[str, str] | None = None
        self.has_ground_truth = False
        for channel in summary.channels.values():
            schema = summary.schemas.get(channel.schema_id)
            name = schema.name if schema else ""
            if name in COMPRESSED_SCHEMAS | RAW_SCHEMAS:
                images.append((channel.topic, name))
            elif name in CALIBRATION_SCHEMAS and self._calibration is None:
                self._calibration = (channel.topic, name)
            elif channel.topic == GROUND_TRUTH_TOPIC and channel.message_encoding == "json":
                self.has_ground_truth = True
        if not images:
            found = ", ".join(sorted(c.topic for c in summary.channels.values())) or "none"
            raise InputError(
                self.path, f"no image channel (foxglove or sensor_msgs images); channels: {found}"
            )
        # Prefer a compressed stream: logging can then pass its JPEG through without re-encoding.
        images.sort(key=lambda item: (item[1] not in COMPRESSED_SCHEMAS, item[0]))
        self.image_topic, self._image_schema = images[0]
        counts = summary.statistics.channel_message_counts if summary.statistics else {}
        channel_id = next(c.id for c in summary.channels.values() if c.topic == self.image_topic)
        self.frame_count: int | None = counts.get(channel_id)
        stats = summary.statistics
        span_s = (stats.message_end_time - stats.message_start_time) / 1e9 if stats else 0.0
        n = self.frame_count or 0
        self._fps_estimate = (n - 1) / span_s if n > 1 and span_s > 0 else 30.0

    def _embedded_camera(self, reader: McapReader, mount: dict[str, str]) -> CameraModel | None:
        if self._calibration is None:
            return None
        topic, schema = self._calibration
        for _, _, _, message in reader.iter_decoded_messages(topics=[topic]):
            return _camera_from_calibration(message, schema, mount)
        return None

    def _decode_first(self, reader: McapReader) -> Any:
        for frame in self._iterate(reader, 0, 1):
            return frame.image
        raise InputError(self.path, f"image channel {self.image_topic} has no messages")

    def frames(self, start: int = 0, stop: int | None = None) -> Iterator[Frame]:
        with open(self.path, "rb") as stream:
            yield from self._iterate(_reader(stream), start, stop)

    def _iterate(self, reader: McapReader, start: int, stop: int | None) -> Iterator[Frame]:
        topics = [self.image_topic] + ([GROUND_TRUTH_TOPIC] if self.has_ground_truth else [])
        index = -1
        pending: tuple[int, int, Any] | None = None  # (index, stamp, message) waiting for its ground truth
        truth: dict[int, GroundTruth] = {}
        try:
            for _, channel, raw, decoded in reader.iter_decoded_messages(topics=topics, log_time_order=True):
                if channel.topic == GROUND_TRUTH_TOPIC:
                    truth[raw.log_time] = GroundTruth.from_dict(decoded)
                    continue
                if pending is not None:
                    yield self._frame(*pending, truth.get(pending[1]))
                truth.clear()
                index += 1
                if stop is not None and index >= stop:
                    pending = None
                    break
                pending = (index, raw.log_time, decoded) if index >= start else None
            if pending is not None:
                yield self._frame(*pending, truth.pop(pending[1], None))
        except McapError as exc:
            raise InputError(self.path, f"corrupt MCAP after frame {index}: {exc}") from None
        except (json.JSONDecodeError, TypeError, KeyError) as exc:
            raise InputError(self.path, f"bad ground-truth message: {exc}") from None

    def _frame(self, index: int, log_time: int, message: Any, truth: GroundTruth | None) -> Frame:
        stamp = _stamp_ns(message, log_time)
        jpeg = None
        try:
            if self._image_schema in COMPRESSED_SCHEMAS:
                data = bytes(message.data)
                image = decode_compressed(data)
                if image is None:
                    raise ValueError(f"image data does not decode (format {message.format!r})")
                if data[:2] == b"\xff\xd8":
                    jpeg = data
            else:
                image = decode_raw(
                    bytes(message.data),
                    message.width,
                    message.height,
                    message.step,
                    message.encoding,
                    is_bigendian=bool(getattr(message, "is_bigendian", False)),
                )
        except ValueError as exc:
            raise InputError(self.path, f"frame {index} on {self.image_topic}: {exc}") from None
        return Frame(index=index, timestamp_ns=stamp, image=image, jpeg=jpeg, ground_truth=truth)
