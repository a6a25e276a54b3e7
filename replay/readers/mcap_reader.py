"""MCAP drives: foxglove.CompressedImage / RawImage / CompressedVideo (protobuf) and ROS 2
sensor_msgs Image / CompressedImage (CDR), decoded by the mcap decoder packages, read as a stream.

Frames are read in one pass over the file's records, not through the summary's indexes, because
MCAP is built to be read up to the point where its writer died: a file cut short replays every
frame before the cut, and a chunk that fails its CRC or does not decompress is skipped and
counted (``problems``). The summary, when there is one, gives the channel list and counts at
once; without one the channels are found by the same scan.
"""

from __future__ import annotations

import io
import json
import os
import struct
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, BinaryIO

from mcap.decoder import DecoderFactory as McapDecoderFactory
from mcap.exceptions import McapError
from mcap.reader import make_reader
from mcap.records import Channel, Chunk, Message, MessageIndex, Metadata, Schema
from mcap.stream_reader import StreamReader, breakup_chunk
from mcap.well_known import MessageEncoding
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoderFactory
from mcap_ros2.decoder import DecoderFactory as Ros2DecoderFactory

from replay.camera_files import camera_from_intrinsics, choose_camera
from replay.errors import DamagedFrame, InputError
from replay.frames import Frame, ReadProblems, TopicInfo, VideoSample
from replay.ground_truth import GroundTruth
from replay.readers.images import decode_image_message
from replay.readers.video_decode import VideoDecoder, is_keyframe
from stages.camera import CameraModel

# Foxglove's schemas come in protobuf (foxglove.X) and as ROS 2 messages (foxglove_msgs/msg/X,
# what foxglove_bridge users record with ros2 bag); both are read.
COMPRESSED_SCHEMAS = {
    "foxglove.CompressedImage",
    "foxglove_msgs/msg/CompressedImage",
    "sensor_msgs/msg/CompressedImage",
}
RAW_SCHEMAS = {"foxglove.RawImage", "foxglove_msgs/msg/RawImage", "sensor_msgs/msg/Image"}
VIDEO_SCHEMAS = {"foxglove.CompressedVideo", "foxglove_msgs/msg/CompressedVideo"}
IMAGE_SCHEMAS = COMPRESSED_SCHEMAS | RAW_SCHEMAS | VIDEO_SCHEMAS
CALIBRATION_SCHEMAS = {"foxglove.CameraCalibration", "sensor_msgs/msg/CameraInfo"}
GROUND_TRUTH_TOPIC = "/ground_truth"
# What a damaged record raises while being read: the mcap package's own errors, short reads
# surfacing as struct errors, and the decompressors' errors (zstd, lz4) as plain exceptions.
_DAMAGE = (McapError, struct.error, EOFError, ValueError, OSError, RuntimeError)


def _one_line(exc: BaseException) -> str:
    """An exception as one short line: decoder messages can span lines and run long."""
    text = " ".join(f"{type(exc).__name__}: {exc}".split())
    return text if len(text) <= 160 else text[:157] + "..."


class _ClampedFile:
    """A file whose reads never ask for more than the bytes left in it.

    The mcap package reads a record's inner lengths (a chunk's records, a summary's offsets) as
    they are written and calls ``read(length)``: a damaged u64 length asks Python for terabytes
    and raises MemoryError (or OverflowError) before any check. Clamped, the read comes back
    short and the package's own short-read errors (the damage we handle) follow."""

    def __init__(self, file: BinaryIO) -> None:
        self._file = file
        self._size = os.fstat(file.fileno()).st_size

    def read(self, length: int | None = -1) -> bytes:
        if length is None or length < 0:
            return self._file.read()
        return self._file.read(max(0, min(length, self._size - self._file.tell())))

    def seek(self, offset: int, whence: int = io.SEEK_SET) -> int:
        return self._file.seek(offset, whence)

    def tell(self) -> int:
        return self._file.tell()

    def seekable(self) -> bool:
        return True


class JsonDecoderFactory(McapDecoderFactory):
    """JSON messages (our ground-truth channel) decode to plain Python values."""

    def decoder_for(self, message_encoding: str, schema: Schema | None) -> Callable[[bytes], Any] | None:
        return json.loads if message_encoding == MessageEncoding.JSON else None


def decoder_factories() -> list[McapDecoderFactory]:
    """Fresh factories per file: the ROS 2 one caches decoders by schema id, which another file
    reuses for another schema."""
    return [ProtobufDecoderFactory(), Ros2DecoderFactory(), JsonDecoderFactory()]


@dataclass
class _Scan:
    """What the file holds: channels, schemas, metadata and, per channel, counts and times."""

    channels: dict[int, Channel] = field(default_factory=dict)
    schemas: dict[int, Schema] = field(default_factory=dict)
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    counts: dict[int, int] = field(default_factory=dict)
    first_ns: dict[int, int] = field(default_factory=dict)
    last_ns: dict[int, int] = field(default_factory=dict)
    complete: bool = True  # False: read by scanning a file without a readable summary

    def schema_name(self, channel: Channel) -> str:
        schema = self.schemas.get(channel.schema_id)
        return schema.name if schema else ""


def _stamp_ns(message: Any, fallback: int) -> int:
    """Sensor timestamp of a Foxglove (timestamp: protobuf or ROS 2 time) or ROS 2 (header.stamp)
    message; the log time when the message has none."""
    stamp = getattr(message, "timestamp", None)
    if stamp is not None:
        if hasattr(message, "HasField"):  # protobuf
            if message.HasField("timestamp"):
                return stamp.seconds * 1_000_000_000 + stamp.nanos
        else:  # foxglove_msgs in ROS 2: builtin_interfaces/Time
            ns = stamp.sec * 1_000_000_000 + stamp.nanosec
            if ns:
                return ns
    header = getattr(message, "header", None)
    if header is not None:
        ns = header.stamp.sec * 1_000_000_000 + header.stamp.nanosec
        if ns:
            return ns
    return fallback


def _camera_from_calibration(message: Any, schema: str, mount: dict[str, str], source: Path) -> CameraModel:
    """CameraModel from foxglove.CameraCalibration or sensor_msgs/CameraInfo plus mount metadata."""
    ros = schema == "sensor_msgs/msg/CameraInfo"
    k = list(message.k if ros else message.K)
    d = list(message.d if ros else message.D)
    camera = camera_from_intrinsics(message.width, message.height, k, d, message.distortion_model, source)
    estimated = tuple(x for x in mount.get("estimated", "").split(",") if x)
    missing = [key for key in ("mounting_height_m", "pitch_rad") if key not in mount]
    try:
        return CameraModel(
            **{
                **camera.__dict__,
                "mounting_height_m": float(mount.get("mounting_height_m", 1.2)),
                "pitch_rad": float(mount.get("pitch_rad", 0.0)),
                "facing": mount.get("facing", "front"),
                "estimated": estimated + tuple(m for m in missing if m not in estimated),
            }
        )
    except ValueError as exc:  # the camera_mount metadata is text: "abc", "nan", a bad facing
        raise InputError(source, f"bad camera_mount metadata: {exc}") from None


@dataclass(frozen=True)
class LostMessages:
    """Messages of one channel in a chunk that could not be read, counted from the message
    index after it: frame numbers after the damage keep their meaning."""

    count: int


class RecordStream:
    """The messages of an MCAP file in file order, read past damage: a truncated file ends at
    its cut, a corrupt chunk is skipped; each is reported once through ``problems``."""

    def __init__(self, path: Path, problems: ReadProblems, report: bool = True) -> None:
        self.path = path
        self.problems = problems
        self.report = report
        self.channels: dict[int, Channel] = {}
        self.schemas: dict[int, Schema] = {}
        self.metadata: dict[str, dict[str, str]] = {}
        self.cut_at: int | None = None  # byte offset where reading stopped early
        self.size = path.stat().st_size

    def report_damage(self, text: str) -> None:
        """A damaged record met by the caller: said once (per text) like the stream's own."""
        self._problem(text)

    def _problem(self, text: str) -> None:
        if self.report and text not in self.problems.messages:
            print(f"replay: warning: {self.path}: {text}", file=sys.stderr)
        self.problems.add(text)

    def messages(self) -> Iterator[tuple[Channel, Message | LostMessages]]:
        with open(self.path, "rb") as file:
            stream = _ClampedFile(file)
            records = StreamReader(stream, emit_chunks=True, record_size_limit=2**31).records
            offset = 0
            skipped = False  # the last chunk was skipped: its message indexes count what was lost
            while True:
                try:
                    offset = stream.tell()
                    record = next(records)
                except StopIteration:
                    return
                except _DAMAGE as exc:
                    self.cut_at = offset
                    yield from self._salvage(stream, offset, exc)
                    return
                if isinstance(record, Chunk):
                    try:
                        inner = breakup_chunk(record, validate_crc=True)
                    except Exception as exc:  # noqa: BLE001 - any decompressor error means the same
                        self._problem(f"corrupt chunk at byte {offset} skipped ({type(exc).__name__}: {exc})")
                        skipped = True
                        continue
                    skipped = False
                    for item in inner:
                        yield from self._record(item)
                elif isinstance(record, MessageIndex):
                    if skipped and record.channel_id in self.channels:
                        yield self.channels[record.channel_id], LostMessages(len(record.records))
                else:
                    yield from self._record(record)

    def _salvage(self, stream: Any, offset: int, exc: Exception) -> Iterator[tuple[Channel, Message]]:
        """The record at ``offset`` did not read: a chunk cut short gives up its first part."""
        stream.seek(offset)
        tail = stream.read()
        salvaged = salvage_chunk(tail)
        if salvaged is None:
            self._problem(
                f"unreadable from byte {offset} of {self.size} ({type(exc).__name__}); "
                "replayed what came before"
            )
            return
        records, chunk_bytes = salvaged
        for record in records:
            yield from self._record(record)
        count = sum(isinstance(r, Message) for r in records)
        self._problem(
            f"truncated at byte {self.size}, inside the chunk at byte {offset} ({len(tail)} of its "
            f"{chunk_bytes} bytes); {count} messages recovered from it"
        )

    def _record(self, record: Any) -> Iterator[tuple[Channel, Message]]:
        if isinstance(record, Message):
            channel = self.channels.get(record.channel_id)
            if channel is not None:
                yield channel, record
        elif isinstance(record, Channel):
            self.channels[record.id] = record
        elif isinstance(record, Schema):
            self.schemas[record.id] = record
        elif isinstance(record, Metadata):
            self.metadata[record.name] = dict(record.metadata)


CHUNK_OPCODE = 0x06
# A truncated zstd stream decodes block by block (128 KiB): feeding it in pieces keeps what
# decoded before the cut.
_FEED_BYTES = 1 << 16


def salvage_chunk(tail: bytes) -> tuple[list[Any], int] | None:
    """The complete records at the start of a chunk cut short (``tail`` starts at its opcode),
    and the chunk's full length; None when ``tail`` is not a chunk or too short to say.

    A logger that dies mid-chunk leaves everything it logged since the previous chunk inside
    this one: without this, a 1 MiB chunk of video is a second or more of drive lost.
    """
    if len(tail) < 9 or tail[0] != CHUNK_OPCODE:
        return None
    try:
        (length,) = struct.unpack_from("<Q", tail, 1)
        start, end, _, _ = struct.unpack_from("<QQQI", tail, 9)
        (name_length,) = struct.unpack_from("<I", tail, 37)
        compression = tail[41 : 41 + name_length].decode()
        (records_length,) = struct.unpack_from("<Q", tail, 41 + name_length)
    except (struct.error, UnicodeDecodeError):
        return None
    body = tail[49 + name_length : 49 + name_length + records_length]
    data = _decompress_prefix(body, compression)
    cut = 0
    while cut + 9 <= len(data):
        (record_length,) = struct.unpack_from("<Q", data, cut + 1)
        if cut + 9 + record_length > len(data):
            break
        cut += 9 + record_length
    chunk = Chunk(
        compression="",
        data=data[:cut],
        message_start_time=start,
        message_end_time=end,
        uncompressed_crc=0,
        uncompressed_size=cut,
    )
    try:
        return breakup_chunk(chunk), length + 9
    except _DAMAGE:
        return None


def _decompress_prefix(body: bytes, compression: str) -> bytes:
    if compression == "":
        return body
    if compression == "zstd":
        import zstandard

        decoder = zstandard.ZstdDecompressor().decompressobj()
    elif compression == "lz4":
        import lz4.frame

        decoder = lz4.frame.LZ4FrameDecompressor()
    else:
        return b""
    out = bytearray()
    for begin in range(0, len(body), _FEED_BYTES):
        try:
            out += decoder.decompress(body[begin : begin + _FEED_BYTES])
        except Exception:  # noqa: BLE001 - a damaged tail: keep what decoded before it
            break
    return bytes(out)


def _scan_summary(path: Path) -> _Scan | None:
    """Channels, counts and metadata from the summary section; None when it cannot be read."""
    try:
        with open(path, "rb") as file:
            reader = make_reader(_ClampedFile(file))  # type: ignore[arg-type]
            summary = reader.get_summary()
            if summary is None or summary.statistics is None:
                return None
            scan = _Scan(channels=dict(summary.channels), schemas=dict(summary.schemas))
            scan.metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
            scan.counts = dict(summary.statistics.channel_message_counts)
            for chunk in summary.chunk_indexes:
                for channel_id in chunk.message_index_offsets:
                    scan.first_ns[channel_id] = min(
                        scan.first_ns.get(channel_id, chunk.message_start_time), chunk.message_start_time
                    )
                    scan.last_ns[channel_id] = max(scan.last_ns.get(channel_id, 0), chunk.message_end_time)
            return scan
    except _DAMAGE:
        return None


def scan_records(path: Path, problems: ReadProblems) -> _Scan:
    """The same by reading every record: for files whose summary is missing (cut short)."""
    stream = RecordStream(path, problems, report=False)
    scan = _Scan(complete=False)
    for channel, message in stream.messages():
        if isinstance(message, LostMessages):
            continue
        scan.counts[channel.id] = scan.counts.get(channel.id, 0) + 1
        scan.first_ns.setdefault(channel.id, message.log_time)
        scan.last_ns[channel.id] = message.log_time
    scan.channels, scan.schemas, scan.metadata = stream.channels, stream.schemas, stream.metadata
    return scan


class McapRecording:
    """A drive stored in MCAP: the channel list up front, frames lazily in one pass."""

    def __init__(
        self, path: str | Path, camera_file: str | Path | None = None, topic: str | None = None
    ) -> None:
        self.path = Path(path)
        self.name = self.path.stem
        self.format_name = "MCAP"
        self.problems = ReadProblems()
        scan = _scan_summary(self.path)
        if scan is None:
            scan = scan_records(self.path, self.problems)
            if not scan.channels:
                detail = f"; {self.problems.messages[0]}" if self.problems else ""
                raise InputError(self.path, f"not a readable MCAP file (no channels){detail}")
        self._scan = scan
        self._choose_topic(topic)
        try:
            embedded = self._embedded_camera(scan.metadata.get("camera_mount", {}))
            first = self._decode_first()
        except _DAMAGE as exc:
            raise InputError(self.path, f"cannot read MCAP: {exc}") from None
        if not scan.complete:
            cut = self.problems.messages[0] if self.problems else "no summary section"
            print(
                f"replay: warning: {self.path}: {cut}; {self.frame_count} frames on {self.image_topic} "
                "are readable",
                file=sys.stderr,
            )
        drive = scan.metadata.get("drive", {})
        self.fps = float(drive.get("fps", 0.0)) or self._fps_estimate
        h, w = first.shape[:2]
        calibration = f"{self._calibration[1]} on {self._calibration[0]}" if self._calibration else ""
        self.camera, self.camera_source = choose_camera(self.path, camera_file, embedded, calibration, w, h)

    # -- what the file holds ----------------------------------------------------------------
    def _choose_topic(self, wanted: str | None) -> None:
        scan = self._scan
        images = sorted(
            (c.topic, scan.schema_name(c))
            for c in scan.channels.values()
            if scan.schema_name(c) in IMAGE_SCHEMAS
        )
        self.topics = [self._topic_info(c) for c in sorted(scan.channels.values(), key=lambda c: c.topic)]
        self.has_ground_truth = any(
            c.topic == GROUND_TRUTH_TOPIC and c.message_encoding == "json" for c in scan.channels.values()
        )
        calibrations = sorted(
            (c.topic, scan.schema_name(c))
            for c in scan.channels.values()
            if scan.schema_name(c) in CALIBRATION_SCHEMAS
        )
        if not images:
            found = (
                ", ".join(
                    sorted(
                        f"{c.topic} ({scan.schema_name(c) or 'no schema'})" for c in scan.channels.values()
                    )
                )
                or "none"
            )
            raise InputError(
                self.path, f"no image channel (foxglove or sensor_msgs images or video); channels: {found}"
            )
        names = [t for t, _ in images]
        if wanted is not None:
            if wanted not in names:
                raise InputError(
                    self.path, f"--topic {wanted}: not an image topic here; image topics: {', '.join(names)}"
                )
            chosen = next(item for item in images if item[0] == wanted)
        else:
            chosen = images[0]
            if len(images) > 1:
                others = ", ".join(names[1:])
                print(
                    f"replay: {self.path}: replaying {chosen[0]} (also: {others}; pick with --topic)",
                    file=sys.stderr,
                )
        self.image_topic, self._image_schema = chosen
        self._image_channel = next(c.id for c in scan.channels.values() if c.topic == self.image_topic)
        # The calibration beside the camera (same namespace) first, then any.
        namespace = self.image_topic.rsplit("/", 1)[0]
        calibrations.sort(key=lambda item: not item[0].startswith(namespace + "/"))
        self._calibration: tuple[str, str] | None = calibrations[0] if calibrations else None
        count = scan.counts.get(self._image_channel)
        self.frame_count: int | None = count
        span_ns = scan.last_ns.get(self._image_channel, 0) - scan.first_ns.get(self._image_channel, 0)
        n = count or 0
        self._fps_estimate = (n - 1) / (span_ns / 1e9) if n > 1 and span_ns > 0 else 30.0
        self.duration_s: float | None = span_ns / 1e9 if span_ns > 0 else None

    def _topic_info(self, channel: Channel) -> TopicInfo:
        scan = self._scan
        count = scan.counts.get(channel.id)
        span = (scan.last_ns.get(channel.id, 0) - scan.first_ns.get(channel.id, 0)) / 1e9
        rate = (count - 1) / span if count and count > 1 and span > 0 else None
        return TopicInfo(channel.topic, scan.schema_name(channel) or channel.message_encoding, count, rate)

    def _decoder(self, channel: Channel, schemas: dict[int, Schema]) -> Callable[[bytes], Any]:
        schema = schemas.get(channel.schema_id)
        for factory in decoder_factories():
            try:
                decoder = factory.decoder_for(channel.message_encoding, schema)
            except Exception as exc:  # noqa: BLE001 - a damaged schema fails in the decoder package's own way
                raise InputError(
                    self.path, f"the schema of {channel.topic} does not parse ({_one_line(exc)})"
                ) from None
            if decoder is not None:
                return decoder
        raise InputError(self.path, f"no decoder for {channel.topic} ({channel.message_encoding})")

    def _embedded_camera(self, mount: dict[str, str]) -> CameraModel | None:
        if self._calibration is None:
            return None
        topic, schema = self._calibration
        stream = RecordStream(self.path, ReadProblems(), report=False)
        for channel, message in stream.messages():
            if channel.topic == topic and isinstance(message, Message):
                try:
                    decoded = self._decoder(channel, stream.schemas)(message.data)
                except InputError:
                    return None  # the calibration's schema is damaged: the camera comes from elsewhere
                except Exception:  # noqa: BLE001 - a damaged calibration message: try the next one
                    continue
                return _camera_from_calibration(decoded, schema, mount, self.path)
        return None

    def _decode_first(self) -> Any:
        quiet = ReadProblems()
        # No stop: a video's first picture may come many packets in (after its first keyframe).
        for frame in self._iterate(0, None, quiet, report=False):
            return frame.image
        raise InputError(self.path, f"image channel {self.image_topic} has no readable frames")

    # -- frames -------------------------------------------------------------------------------
    def frames(self, start: int = 0, stop: int | None = None) -> Iterator[Frame]:
        yield from self._iterate(start, stop, self.problems, report=True)

    def _iterate(self, start: int, stop: int | None, problems: ReadProblems, report: bool) -> Iterator[Frame]:
        stream = RecordStream(self.path, problems, report=report)
        video = VideoPackets(self) if self._image_schema in VIDEO_SCHEMAS else None
        index = -1
        # A frame waits for the next one, since its ground truth may be written just after it.
        pending: tuple[int, int, Any] | None = None
        truth: dict[int, GroundTruth] = {}
        decoders: dict[int, Callable[[bytes], Any]] = {}

        def release() -> Iterator[Frame]:
            if pending is None:
                return
            number, log_time, message = pending
            gt = truth.get(log_time)
            if video is None:
                try:
                    yield self._frame(number, log_time, message, gt)
                except DamagedFrame as exc:
                    stream._problem(str(exc))  # one damaged frame costs that frame, not the drive
            else:
                yield from (f for f in video.feed(number, log_time, message, gt) if f.index >= start)

        try:
            for channel, record in stream.messages():
                if isinstance(record, LostMessages):
                    if channel.id == self._image_channel:
                        yield from release()
                        pending = None
                        index += record.count  # the frames of a skipped chunk keep their numbers
                    continue
                if channel.topic == GROUND_TRUTH_TOPIC:
                    if self.has_ground_truth:
                        truth[record.log_time] = GroundTruth.from_dict(json.loads(record.data))
                    continue
                if channel.id != self._image_channel:
                    continue
                yield from release()
                truth = {k: v for k, v in truth.items() if k >= record.log_time}
                pending = None
                index += 1
                if stop is not None and index >= stop:
                    break
                if video is None and index < start:
                    continue  # no decoding before the range (video needs every packet from a keyframe)
                if channel.id not in decoders:
                    decoders[channel.id] = self._decoder(channel, stream.schemas)
                try:
                    message = decoders[channel.id](record.data)
                except Exception as exc:  # noqa: BLE001 - protobuf / CDR decoders raise their own types
                    # A message whose bytes are damaged (its chunk's CRC, if any, passed) is one
                    # damaged frame: skipped and said, the frames around it still replayed.
                    stream.report_damage(f"a damaged message on {channel.topic} skipped ({_one_line(exc)})")
                    continue
                pending = (index, record.log_time, message)
            yield from release()
        except (json.JSONDecodeError, TypeError, KeyError) as exc:
            raise InputError(self.path, f"bad ground-truth message: {exc}") from None
        if video is not None:
            yield from (f for f in video.flush() if f.index >= start)
            video.report(problems, report)

    def _frame(self, index: int, log_time: int, message: Any, truth: GroundTruth | None) -> Frame:
        stamp = _stamp_ns(message, log_time)
        try:
            image, jpeg = decode_image_message(message, self._image_schema in COMPRESSED_SCHEMAS)
        except ValueError as exc:
            raise DamagedFrame(f"frame {index} on {self.image_topic} skipped: {exc}") from None
        return Frame(index=index, timestamp_ns=stamp, image=image, jpeg=jpeg, ground_truth=truth)


class VideoPackets:
    """foxglove.CompressedVideo messages to frames: decoded in order from the first keyframe, each
    picture matched back to its message (index, stamp, ground truth, packet)."""

    def __init__(self, recording: McapRecording) -> None:
        self.recording = recording
        self.decoder: VideoDecoder | None = None
        self.waiting: dict[int, tuple[int, GroundTruth | None, VideoSample]] = {}
        self.failures: list[str] = []
        self.start = -1

    def feed(self, index: int, log_time: int, message: Any, truth: GroundTruth | None) -> Iterator[Frame]:
        codec = message.format.lower()
        if self.decoder is None:
            try:
                self.decoder = VideoDecoder(codec)  # type: ignore[arg-type]
            except ValueError as exc:
                raise InputError(self.recording.path, f"{self.recording.image_topic}: {exc}") from None
        data = bytes(message.data)
        sample = VideoSample(self.decoder.codec, data, is_keyframe(data, self.decoder.codec))
        self.waiting[index] = (_stamp_ns(message, log_time), truth, sample)
        skipped = self.decoder.skipped_before_keyframe
        pictures, problem = self.decoder.decode(index, data)
        if problem is not None:
            self.failures.append(problem)
            self.waiting.pop(index, None)
        elif self.decoder.skipped_before_keyframe > skipped:
            # Waiting for the first keyframe: counted there, not a packet that gave no picture.
            self.waiting.pop(index, None)
        yield from self._frames(pictures)

    def flush(self) -> Iterator[Frame]:
        if self.decoder is not None:
            yield from self._frames(self.decoder.flush())

    def _frames(self, pictures: list[Any]) -> Iterator[Frame]:
        for picture in pictures:
            entry = self.waiting.pop(picture.index, None)
            if entry is None:
                continue
            stamp, truth, sample = entry
            # Packets that never gave a picture before this one are dropped: no frame to show.
            for stale in [i for i in self.waiting if i < picture.index]:
                del self.waiting[stale]
                self.failures.append(f"packet {stale} gave no picture")
            yield Frame(picture.index, stamp, picture.image, ground_truth=truth, video=sample)

    def report(self, problems: ReadProblems, report: bool) -> None:
        if self.decoder is None:
            return
        skipped = self.decoder.skipped_before_keyframe
        if skipped:
            text = (
                f"{skipped} video packets before the first keyframe on {self.recording.image_topic} skipped"
            )
            problems.add(text)
            if report:
                print(f"replay: warning: {self.recording.path}: {text}", file=sys.stderr)
        for failure in self.failures:
            problems.add(failure)
            if report:
                print(f"replay: warning: {self.recording.path}: {failure}; skipped", file=sys.stderr)
