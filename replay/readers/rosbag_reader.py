"""ROS bags: rosbag2 folders (mcap or sqlite3 storage) and ROS 1 .bag files, read with rosbags'
AnyReader and its typestore (no hand-written CDR / ROS 1 deserialisation).

A bag cut short (the recorder killed, a copy interrupted) has no index or summary at its end and
AnyReader refuses it. Such a file is then read record by record up to the cut: mcap storage with
the ``mcap`` package's records, ROS 1 with rosbags' own record headers, messages decoded with a
typestore built from the definitions the file carries. Every message whose bytes lie wholly
before the cut is replayed. A cut-short sqlite3 .db3 cannot be read this way (SQLite refuses the
database as malformed), so it is reported as bad input.
"""

from __future__ import annotations

import bz2
import os
import struct
import sys
from collections.abc import Callable, Iterable, Iterator
from contextlib import suppress
from dataclasses import dataclass
from io import BytesIO
from pathlib import Path
from typing import Any, BinaryIO, Protocol

import apsw
import lz4.frame
import yaml
import zstandard
from mcap.data_stream import ReadDataStream
from mcap.exceptions import EndOfFile, McapError
from mcap.opcode import Opcode
from mcap.records import Channel as McapChannel
from mcap.records import Chunk as McapChunk
from mcap.records import Message as McapMessage
from mcap.records import Schema as McapSchema
from rosbags.highlevel import AnyReader, AnyReaderError
from rosbags.rosbag1.reader import Header as Ros1Header
from rosbags.rosbag1.reader import ReaderError as Ros1ReaderError
from rosbags.rosbag1.reader import RecordType as Ros1Record
from rosbags.rosbag1.reader import read_bytes, read_uint32
from rosbags.rosbag2 import ReaderError as Rosbag2ReaderError
from rosbags.serde import SerdeError
from rosbags.typesys import Stores, TypesysError, get_types_from_idl, get_types_from_msg, get_typestore
from rosbags.typesys.msg import normalize_msgtype
from rosbags.typesys.store import Typestore

from replay.camera_files import camera_from_intrinsics, choose_camera
from replay.errors import DamagedFrame, InputError
from replay.frames import Frame, ReadProblems, TopicInfo
from replay.readers.images import decode_image_message
from stages.camera import CameraModel

IMAGE_TYPE = "sensor_msgs/msg/Image"
COMPRESSED_TYPE = "sensor_msgs/msg/CompressedImage"
IMAGE_TYPES = {IMAGE_TYPE, COMPRESSED_TYPE}
CAMERA_INFO_TYPE = "sensor_msgs/msg/CameraInfo"
FORMAT_NAMES = {"mcap": "rosbag2 (mcap)", "sqlite3": "rosbag2 (sqlite3)"}
# What a damaged file raises while its records are read: the cut is then where reading stops.
# Besides the readers' own errors, rosbags passes damaged lengths straight to read() (MemoryError,
# OverflowError), unpacks short buffers (struct.error, IndexError), looks up ids that a flipped
# byte changed (KeyError) and checks some record sizes with ``assert``.
DAMAGE = (
    EndOfFile,
    McapError,
    Ros1ReaderError,
    Rosbag2ReaderError,
    SerdeError,
    ValueError,
    EOFError,
    OSError,
    struct.error,
    OverflowError,
    MemoryError,
    AssertionError,
    IndexError,
    KeyError,
    TypeError,  # rosbags' mcap storage: ord() of the empty read at a cut
    RuntimeError,  # lz4's decompressor
    apsw.Error,  # a damaged .db3 (rosbags reads sqlite3 storage through apsw)
)


@dataclass
class _TopicStats:
    """One topic as a scan over the bag saw it."""

    topic: str
    msgtype: str
    count: int = 0
    first_ns: int | None = None
    last_ns: int | None = None

    def add(self, time_ns: int) -> None:
        self.count += 1
        self.first_ns = time_ns if self.first_ns is None else min(self.first_ns, time_ns)
        self.last_ns = time_ns if self.last_ns is None else max(self.last_ns, time_ns)

    def info(self) -> TopicInfo:
        span_s = (self.last_ns - self.first_ns) / 1e9 if self.first_ns is not None else 0.0
        rate = (self.count - 1) / span_s if self.count > 1 and span_s > 0 else None
        return TopicInfo(self.topic, self.msgtype, self.count, rate)


# (topic, bag time in ns, decoded message) in file order.
Messages = Iterator[tuple[str, int, Any]]


class _Source(Protocol):
    """Where a bag's messages come from: AnyReader for a sound bag, a record scan for a cut one."""

    format_name: str
    stats: dict[str, _TopicStats]
    damage: str | None  # what went wrong, when the bag could not be read to its end

    def messages(self, topics: set[str]) -> Messages: ...


class _ReadStopped(Exception):
    """Damage met while replaying that the scan at open did not see (a message that does not
    decode): the frames before it are kept."""


def _collect(stats: dict[str, _TopicStats], topic: str, msgtype: str, time_ns: int) -> None:
    stats.setdefault(topic, _TopicStats(topic, msgtype)).add(time_ns)


# --- sound bags: AnyReader ------------------------------------------------------------------------


class _AnyReaderSource:
    """A bag AnyReader opens. One pass over the raw records at open (nothing decoded) gives the
    per-topic counts and time spans: the metadata has counts but not each topic's span."""

    def __init__(self, paths: list[Path], format_name: str, ros1: bool) -> None:
        self.paths = paths
        self.format_name = format_name
        # Used only when the bag carries no message definitions (old sqlite3 rosbag2 bags).
        self.typestore = get_typestore(Stores.ROS1_NOETIC if ros1 else Stores.ROS2_HUMBLE)
        self.stats: dict[str, _TopicStats] = {}
        self.damage: str | None = None
        try:
            reader = self._open()
        except AnyReaderError as exc:  # the metadata, not the storage: no point scanning records
            raise InputError(paths[0], f"not a readable bag: {exc}") from None
        with reader:
            try:
                for connection, time_ns, _ in reader.messages():
                    _collect(self.stats, connection.topic, connection.msgtype, time_ns)
            except (AnyReaderError, *DAMAGE) as exc:
                self.damage = f"damaged after {sum(s.count for s in self.stats.values())} messages ({exc})"
            for connection in reader.connections:  # topics without messages are topics too
                self.stats.setdefault(connection.topic, _TopicStats(connection.topic, connection.msgtype))

    def _open(self) -> AnyReader:
        return AnyReader(self.paths, default_typestore=self.typestore)  # type: ignore[arg-type]

    def messages(self, topics: set[str]) -> Messages:
        with self._open() as reader:
            connections = [c for c in reader.connections if c.topic in topics]
            try:
                for connection, time_ns, raw in reader.messages(connections=connections):
                    yield connection.topic, time_ns, reader.deserialize(raw, connection.msgtype)
            except (AnyReaderError, *DAMAGE) as exc:
                if self.damage is None:  # else the scan at open met it and it has been reported
                    raise _ReadStopped(str(exc)) from None


# --- cut-short rosbag2 mcap storage: the mcap records up to the cut ------------------------------


def _partial_decompress(compression: str, data: bytes) -> bytes:
    """As much of a compressed block as decodes: a cut block yields the bytes before the cut."""
    if not compression or compression == "none":
        return data
    try:
        if compression == "zstd":
            return zstandard.ZstdDecompressor().decompressobj().decompress(data)
        if compression == "lz4":
            return lz4.frame.LZ4FrameDecompressor().decompress(data)
        if compression == "bz2":
            return bz2.BZ2Decompressor().decompress(data)
    except (zstandard.ZstdError, RuntimeError, OSError, EOFError, ValueError):
        return b""
    raise ValueError(f"unsupported compression {compression!r}")


def _chunk_records(data: bytes) -> Iterator[Any]:
    """Schema, Channel and Message records of a chunk's (possibly cut) records block."""
    stream = ReadDataStream(BytesIO(data))
    while len(data) - stream.count >= 9:
        try:
            opcode = stream.read1()
            length = stream.read8()
            if len(data) - stream.count < length:
                return  # the record the cut went through: ReadDataStream would return it short
            if opcode == Opcode.MESSAGE:
                yield McapMessage.read(stream, length)
            elif opcode == Opcode.CHANNEL:
                yield McapChannel.read(stream)
            elif opcode == Opcode.SCHEMA:
                yield McapSchema.read(stream)
            else:
                stream.read(length)
        except EndOfFile:
            return


def _mcap_records(path: Path, damage: Callable[[str], None]) -> Iterator[Any]:
    """Schema, Channel and Message records of an MCAP file in file order, to the end or the cut."""
    with open(path, "rb") as file:
        size = os.fstat(file.fileno()).st_size
        if file.read(8) != b"\x89MCAP0\r\n":
            damage("not an MCAP file (bad magic bytes)")
            return
        while True:
            start = file.tell()
            head = file.read(9)
            if not head:
                damage("no footer (file cut short)")
                return
            if len(head) < 9:
                damage(f"cut short at byte {start + len(head)}")
                return
            opcode, length = head[0], int.from_bytes(head[1:], "little")
            # A damaged length can exceed memory: never ask for more than the file has left.
            body = file.read(min(length, size - file.tell()))
            if opcode == Opcode.FOOTER:
                return
            if len(body) < length:
                if opcode == Opcode.CHUNK:
                    yield from _chunk_records(_cut_chunk_records(body))
                damage(f"cut short at byte {start + 9 + len(body)} (no summary or footer)")
                return
            if opcode == Opcode.CHUNK:
                chunk = McapChunk.read(ReadDataStream(BytesIO(body)))
                yield from _chunk_records(_partial_decompress(chunk.compression, chunk.data))
            elif opcode in (Opcode.SCHEMA, Opcode.CHANNEL, Opcode.MESSAGE):
                yield from _chunk_records(head + body)


def _cut_chunk_records(body: bytes) -> bytes:
    """The records block of a cut Chunk record, decompressed as far as it goes."""
    stream = ReadDataStream(BytesIO(body))
    try:
        stream.read(8 + 8 + 8 + 4)
        compression = stream.read_prefixed_string()
        stream.read(8)
    except EndOfFile:
        return b""
    return _partial_decompress(compression, body[stream.count :])


def _register(typestore: Typestore, types: Callable[[], dict[str, Any]]) -> None:
    """Adds the types a file defines. A definition that does not parse, or clashes with one
    already read, leaves that type undecodable: its messages are skipped, the bag still read."""
    with suppress(TypesysError):
        typestore.register(types())


def _schema_types(schema: McapSchema) -> dict[str, Any]:
    """The types a rosbag2 mcap schema defines (ros2msg text, or ros2idl as AnyReader reads it)."""
    text = schema.data.decode(errors="replace")
    if schema.encoding != "ros2idl":
        return get_types_from_msg(text, schema.name)
    separator = "=" * 80 + "\n"
    if not text.startswith(f"{separator}IDL: "):
        return get_types_from_idl(text)
    typs: dict[str, Any] = {}
    for part in text.split(separator)[1:]:
        typs.update(get_types_from_idl(part.split("\n", 1)[1]))
    return typs


class _McapScanSource:
    """rosbag2 mcap storage read record by record (the files in order), for a cut-short bag."""

    def __init__(self, files: list[Path]) -> None:
        self.files = files
        self.format_name = FORMAT_NAMES["mcap"]
        self.stats: dict[str, _TopicStats] = {}
        self.damage: str | None = None
        self.typestore = get_typestore(Stores.EMPTY)
        problems: list[str] = []
        for _, topic, msgtype, time_ns, _ in self._scan(problems.append):
            _collect(self.stats, topic, msgtype, time_ns)
        if problems:
            self.damage = problems[0]

    def _scan(self, damage: Callable[[str], None]) -> Iterator[tuple[Path, str, str, int, bytes]]:
        for file in self.files:
            schemas: dict[int, str] = {}
            channels: dict[int, tuple[str, str]] = {}
            for record in _mcap_records(file, lambda problem, f=file: damage(f"{f.name}: {problem}")):
                if isinstance(record, McapSchema):
                    schemas[record.id] = record.name
                    self._add_types(record)
                elif isinstance(record, McapChannel):
                    channels[record.id] = (record.topic, schemas.get(record.schema_id, ""))
                    self.stats.setdefault(record.topic, _TopicStats(*channels[record.id]))
                elif isinstance(record, McapMessage) and record.channel_id in channels:
                    topic, msgtype = channels[record.channel_id]
                    yield file, topic, msgtype, record.log_time, record.data

    def _add_types(self, schema: McapSchema) -> None:
        if schema.name not in self.typestore.fielddefs and schema.data:
            _register(self.typestore, lambda: _schema_types(schema))

    def messages(self, topics: set[str]) -> Messages:
        for _, topic, msgtype, time_ns, data in self._scan(lambda _: None):
            if topic in topics:
                try:
                    message = self.typestore.deserialize_cdr(data, msgtype)
                except (SerdeError, KeyError, ValueError, IndexError) as exc:
                    raise _ReadStopped(f"a {msgtype} message does not decode ({exc})") from None
                yield topic, time_ns, message


# --- cut-short ROS 1 bags: records from the start with rosbags' record headers -------------------


def _ros1_records(file: BinaryIO) -> Iterator[tuple[Ros1Header, bytes]]:
    """(header, data) of each record until the stream ends or a record is cut."""
    while True:
        try:
            header = Ros1Header.read(file)
            data = read_bytes(file, read_uint32(file))
        except Ros1ReaderError:
            return
        yield header, data


def _ros1_chunk_data(file: BinaryIO, header: Ros1Header) -> tuple[bytes, bool]:
    """The uncompressed bytes of a chunk record and whether it was whole."""
    compression = header.get_string("compression")
    try:
        size = read_uint32(file)
    except Ros1ReaderError:
        return b"", False
    data = file.read(size)
    return _partial_decompress(compression, data), len(data) == size


class _Ros1ScanSource:
    """A ROS 1 bag read record by record from its start, for a bag whose index is missing."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.format_name = "ROS 1 bag"
        self.stats: dict[str, _TopicStats] = {}
        self.damage: str | None = None
        self.typestore = get_typestore(Stores.EMPTY)
        self._connections: dict[int, tuple[str, str]] = {}
        problems: list[str] = []
        for topic, msgtype, time_ns, _ in self._scan(problems.append):
            _collect(self.stats, topic, msgtype, time_ns)
        if problems:
            self.damage = problems[0]

    def _scan(self, damage: Callable[[str], None]) -> Iterator[tuple[str, str, int, bytes]]:
        with open(self.path, "rb") as file:
            if file.readline() != b"#ROSBAG V2.0\n":
                damage("not a ROS 1 bag (no '#ROSBAG V2.0' line)")
                return
            while True:
                try:
                    header = Ros1Header.read(file)
                    op = header.get_uint8("op")
                except Ros1ReaderError:
                    damage(f"cut short at byte {self.path.stat().st_size} (no index after the last chunk)")
                    return
                if op == Ros1Record.CHUNK:
                    data, whole = _ros1_chunk_data(file, header)
                    yield from self._messages_in(_ros1_records(BytesIO(data)))
                    if not whole:
                        damage(f"cut short at byte {self.path.stat().st_size}, inside a chunk (no index)")
                        return
                    continue
                try:
                    data = read_bytes(file, read_uint32(file))
                except Ros1ReaderError:
                    damage(f"cut short at byte {self.path.stat().st_size}")
                    return
                if op == Ros1Record.CHUNK_INFO:
                    return  # the index: every chunk has been read, the bag is whole to here
                yield from self._messages_in([(header, data)])

    def _messages_in(
        self, records: Iterable[tuple[Ros1Header, bytes]]
    ) -> Iterator[tuple[str, str, int, bytes]]:
        for header, data in records:
            op = header.get_uint8("op")
            if op == Ros1Record.CONNECTION:
                self._add_connection(header, data)
            elif op == Ros1Record.MSGDATA:
                connection = self._connections.get(header.get_uint32("conn"))
                if connection is not None:
                    yield connection[0], connection[1], header.get_time("time"), data

    def _add_connection(self, header: Ros1Header, data: bytes) -> None:
        conn = header.get_uint32("conn")
        if conn in self._connections:
            return
        fields = Ros1Header.read(BytesIO(len(data).to_bytes(4, "little") + data))
        topic = header.get_string("topic")
        msgtype = normalize_msgtype(fields.get_string("type"))
        if msgtype not in self.typestore.fielddefs:
            definition = fields.get_string("message_definition")
            _register(self.typestore, lambda: get_types_from_msg(definition, msgtype))
        self._connections[conn] = (topic, msgtype)
        self.stats.setdefault(topic, _TopicStats(topic, msgtype))

    def messages(self, topics: set[str]) -> Messages:
        for topic, msgtype, time_ns, data in self._scan(lambda _: None):
            if topic in topics:
                try:
                    message = self.typestore.deserialize_ros1(data, msgtype)
                except (SerdeError, KeyError, ValueError, IndexError) as exc:
                    raise _ReadStopped(f"a {msgtype} message does not decode ({exc})") from None
                yield topic, time_ns, message


# --- opening -------------------------------------------------------------------------------------


def _rosbag2_storage(folder: Path) -> tuple[str, list[Path]]:
    """The storage plugin and storage files a rosbag2 folder's metadata.yaml names."""
    metadata = folder / "metadata.yaml"
    try:
        info = yaml.safe_load(metadata.read_text(errors="replace"))["rosbag2_bagfile_information"]
        storage = str(info["storage_identifier"])
        files = [folder / str(name) for name in info["relative_file_paths"]]
    except yaml.YAMLError as exc:
        raise InputError(metadata, f"not valid YAML: {str(exc).splitlines()[0]}") from None
    except (KeyError, TypeError):
        raise InputError(
            metadata,
            "not a rosbag2 metadata.yaml (needs rosbag2_bagfile_information with "
            "storage_identifier and relative_file_paths)",
        ) from None
    if storage not in FORMAT_NAMES:
        raise InputError(folder, f"unsupported rosbag2 storage {storage!r} (expected mcap or sqlite3)")
    if missing := [f.name for f in files if not f.is_file()]:
        raise InputError(folder, f"storage file {', '.join(missing)} named in metadata.yaml is missing")
    if not files:
        raise InputError(metadata, "metadata.yaml names no storage files")
    return storage, files


def _open_source(path: Path) -> _Source:
    if path.is_dir():
        storage, files = _rosbag2_storage(path)
        try:
            return _AnyReaderSource([path], FORMAT_NAMES[storage], ros1=False)
        except (AnyReaderError, *DAMAGE) as exc:
            if storage != "mcap":
                raise InputError(
                    path, f"cannot read the {storage} storage (damaged or cut short?): {exc}"
                ) from None
            return _McapScanSource(files)
    try:
        return _AnyReaderSource([path], "ROS 1 bag", ros1=True)
    except (AnyReaderError, *DAMAGE):
        return _Ros1ScanSource(path)


def _duration_s(stats: Iterable[_TopicStats]) -> float | None:
    spans = [(s.first_ns, s.last_ns) for s in stats if s.first_ns is not None and s.last_ns is not None]
    return (max(e for _, e in spans) - min(f for f, _ in spans)) / 1e9 if spans else None


def _stamp_ns(message: Any, fallback: int) -> int:
    """header.stamp in ns (rosbags gives ROS 1 and ROS 2 times as sec / nanosec), else bag time."""
    stamp = getattr(getattr(message, "header", None), "stamp", None)
    ns = int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec) if stamp is not None else 0
    return ns or fallback


def _namespace_depth(image_topic: str, info_topic: str) -> int:
    """How deep the CameraInfo's namespace (its topic's parent) is an ancestor of the image topic,
    -1 when it is not one: /cam/camera_info serves /cam/image_raw and /cam/image_raw/compressed."""
    namespace = info_topic.rsplit("/", 1)[0] + "/"
    return namespace.count("/") if image_topic.startswith(namespace) else -1


class RosbagRecording:
    """A drive stored as a rosbag2 folder or a ROS 1 bag: one camera topic replayed, its camera
    model from the CameraInfo beside it."""

    def __init__(
        self, path: str | Path, camera_file: str | Path | None = None, topic: str | None = None
    ) -> None:
        self.path = Path(path)
        self.name = self.path.name if self.path.is_dir() else self.path.stem
        self.has_ground_truth = False
        self.problems = ReadProblems()
        try:
            self._source = _open_source(self.path)
        except (AnyReaderError, *DAMAGE) as exc:
            raise InputError(self.path, f"cannot read the bag: {exc}") from None
        self.format_name = self._source.format_name
        stats = self._source.stats
        self.topics = [stats[name].info() for name in sorted(stats)]
        damage = self._source.damage
        if damage is not None and not any(t.message_count for t in self.topics if t.schema in IMAGE_TYPES):
            raise InputError(self.path, f"{damage}; no complete frame before it")
        self.image_topic: str | None = self._choose_topic(topic)
        image = stats[self.image_topic]
        self._image_type = image.msgtype
        self.frame_count: int | None = image.count
        self.fps = image.info().rate_hz or 30.0
        self.duration_s = _duration_s(stats.values())
        if damage is not None:
            self._report_cut(damage, image.count)
        first = next(self.frames(0, 1), None)
        if first is None:
            raise InputError(self.path, f"image topic {self.image_topic} has no readable messages")
        embedded, source = self._embedded_camera()
        height, width = first.image.shape[:2]
        self.camera, self.camera_source = choose_camera(
            self.path, camera_file, embedded, source, width, height
        )

    def _report_cut(self, damage: str, frames: int) -> None:
        if not frames:
            raise InputError(self.path, f"{damage}; no complete frame on {self.image_topic} before it")
        self._report(f"{damage}; replaying the {frames} frame{'s' if frames != 1 else ''} before it")

    def _report(self, problem: str) -> None:
        self.problems.add(problem)
        print(f"replay: warning: {self.path}: {problem}", file=sys.stderr)

    def _choose_topic(self, wanted: str | None) -> str:
        images = [t.topic for t in self.topics if t.schema in IMAGE_TYPES]
        if not images:
            found = ", ".join(f"{t.topic} ({t.schema})" for t in self.topics) or "none"
            raise InputError(
                self.path, f"no image topic (sensor_msgs Image or CompressedImage); topics: {found}"
            )
        if wanted is not None:
            if wanted not in images:
                raise InputError(
                    self.path, f"--topic {wanted}: not an image topic here; image topics: {', '.join(images)}"
                )
            return wanted
        if len(images) > 1:
            print(
                f"replay: {self.path}: replaying {images[0]} "
                f"(also: {', '.join(images[1:])}; pick with --topic)",
                file=sys.stderr,
            )
        return images[0]

    def _camera_info_topic(self) -> str | None:
        """The CameraInfo in the image topic's namespace (the deepest one), else the only one."""
        infos = [t.topic for t in self.topics if t.schema == CAMERA_INFO_TYPE and t.message_count]
        assert self.image_topic is not None
        ranked = sorted((_namespace_depth(self.image_topic, info), info) for info in infos)
        if ranked and ranked[-1][0] >= 0:
            return ranked[-1][1]
        images = [t for t in self.topics if t.schema in IMAGE_TYPES]
        return infos[0] if len(infos) == 1 and len(images) == 1 else None

    def _embedded_camera(self) -> tuple[CameraModel | None, str]:
        topic = self._camera_info_topic()
        if topic is None:
            return None, ""
        _, _, info = next(self._source.messages({topic}), (None, None, None))
        if info is None:
            return None, ""
        # ROS 1 spells the fields K / D, ROS 2 k / d.
        k = getattr(info, "k", None)
        k = getattr(info, "K", None) if k is None else k
        d = getattr(info, "d", None)
        d = getattr(info, "D", None) if d is None else d
        if k is None or not any(k):
            return None, ""  # an uncalibrated driver publishes an all-zero K
        source = f"CameraInfo on {topic}"
        camera = camera_from_intrinsics(
            info.width, info.height, k, d, info.distortion_model or "plumb_bob", f"{self.path} ({source})"
        )
        return camera, source

    def frames(self, start: int = 0, stop: int | None = None) -> Iterator[Frame]:
        assert self.image_topic is not None
        index = -1
        try:
            for _, time_ns, message in self._source.messages({self.image_topic}):
                index += 1
                if stop is not None and index >= stop:
                    return
                if index >= start:
                    try:
                        yield self._frame(index, time_ns, message)
                    except DamagedFrame as exc:
                        self._report(str(exc))  # one damaged frame costs that frame, not the drive
        except _ReadStopped as exc:
            problem = f"reading stopped after {index + 1} frames: {exc}"
            if problem not in self.problems.messages:
                self._report(problem)

    def _frame(self, index: int, time_ns: int, message: Any) -> Frame:
        try:
            image, jpeg = decode_image_message(message, self._image_type == COMPRESSED_TYPE)
        except ValueError as exc:
            raise DamagedFrame(f"frame {index} on {self.image_topic} skipped: {exc}") from None
        except (AttributeError, TypeError) as exc:
            # A cut bag is decoded with the definitions it carries: a damaged one can name the
            # Image fields differently, so the message lacks (or mistypes) what a frame needs.
            raise InputError(
                self.path, f"frame {index} on {self.image_topic}: not a {self._image_type} message ({exc})"
            ) from None
        return Frame(index=index, timestamp_ns=_stamp_ns(message, time_ns), image=image, jpeg=jpeg)
