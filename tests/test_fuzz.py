"""Fuzzing every reader and every input file the replay accepts (issue 11).

The rule under test: bad input is an ``InputError`` whose message is one line naming the file,
never another exception and never a hang; a file that still reads gives well-formed frames.
Inputs: random bytes under each suffix, and valid seed files (written here, small) mutated by bit
flips, byte overwrites, truncations, duplicated / dropped byte ranges and records, and edited
record lengths (MCAP and ROS 1 bags); text inputs (camera, variant, labels) also get their keys,
values and types changed.

Profiles (hypothesis settings, chosen by the ``FUZZ`` environment variable):

* ``FUZZ`` unset: "ci", a few dozen examples per test, derandomized so CI is deterministic;
  the whole file runs in well under a minute on 2 cores.
* ``FUZZ=long``: 2000 examples per test (``FUZZ_EXAMPLES=N`` changes it), random seeds; for a
  local bug hunt, e.g. ``FUZZ=long python -m pytest tests/test_fuzz.py -n 2
  --hypothesis-show-statistics``.
"""

from __future__ import annotations

import math
import os
import shutil
import signal
import struct
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest
import tomli_w
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from replay.camera_files import load_camera_file
from replay.errors import InputError
from replay.labels import load_labels
from replay.readers import open_recording

ROOT = Path(__file__).resolve().parent.parent
VARIANTS = sorted((ROOT / "replay" / "variants").glob("*.toml"))
CASCADES = sorted((ROOT / "replay" / "cascades").glob("*.xml"))
MODEL = ROOT / "replay" / "models" / "fastestdet.onnx"

settings.register_profile(
    "ci",
    max_examples=30,
    deadline=None,  # our own per-example bound (TIME_LIMIT_S) catches hangs
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
settings.register_profile(
    "long",
    max_examples=int(os.environ.get("FUZZ_EXAMPLES", "2000")),
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
PROFILE = "long" if os.environ.get("FUZZ") == "long" else "ci"
settings.load_profile(PROFILE)
TIME_LIMIT_S = 20.0  # one open-and-read of a small seed takes well under a second


class Hang(Exception):
    """Raised by the alarm when one example runs past TIME_LIMIT_S."""


@contextmanager
def time_bound(what: str, limit: float = TIME_LIMIT_S) -> Iterator[None]:
    """Fail (rather than hang CI) when the body runs longer than ``limit`` seconds."""

    def _alarm(signum: int, frame: Any) -> None:
        raise Hang(f"{what}: still running after {limit} s")

    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.setitimer(signal.ITIMER_REAL, limit)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


# --- the properties -------------------------------------------------------------------------------


def assert_input_error(exc: InputError, path: Path, what: str, refers: bool = False) -> None:
    """One line, naming the input (or a file inside / beside it, e.g. an image of a folder);
    ``refers``: the input names other files (a variant its cascades), which the error may name."""
    text = str(exc)
    assert "\n" not in text and "\r" not in text, f"{what}: multi-line error {text!r}"
    named = Path(exc.path)
    assert refers or named == path or path in named.parents or named.parent == path.parent, (
        f"{what}: error names {exc.path!r}, not {path}"
    )
    assert text.startswith(exc.path), f"{what}: {text!r}"


def check_loader(load: Callable[[Path], Any], path: Path, what: str, refers: bool = False) -> Any:
    """``load(path)`` gives a value or an InputError; anything else fails with the input's repr."""
    try:
        with time_bound(what):
            return load(path)
    except InputError as exc:
        assert_input_error(exc, path, what, refers)
        return None
    except Hang:
        raise
    except Exception as exc:  # noqa: BLE001 - any other escape is the bug being fuzzed for
        pytest.fail(f"{what}: {type(exc).__name__}: {exc}")


def read_all(path: Path) -> int:
    """Open the recording and iterate every frame, checking each; the number of frames."""
    recording = open_recording(path)
    last = -1
    count = 0
    for frame in recording.frames():
        image = frame.image
        assert isinstance(image, np.ndarray) and image.dtype == np.uint8, type(image)
        assert image.ndim == 3 and image.shape[2] == 3 and image.shape[0] > 0 and image.shape[1] > 0
        assert isinstance(frame.index, int) and frame.index > last, (frame.index, last)
        assert isinstance(frame.timestamp_ns, int), type(frame.timestamp_ns)
        last = frame.index
        count += 1
    return count


def check_recording(path: Path, what: str) -> None:
    check_loader(read_all, path, what)


# --- byte mutations -------------------------------------------------------------------------------

Span = tuple[int, int]  # [start, end) of one record, and where its length field starts


@dataclass(frozen=True)
class Mutation:
    kind: str
    a: int
    b: int
    data: bytes


MUTATION_KINDS = ("flip", "overwrite", "truncate", "duplicate", "drop", "insert")
mutations = st.lists(
    st.builds(
        Mutation,
        st.sampled_from(MUTATION_KINDS),
        st.integers(0, 2**31),
        st.integers(0, 2**31),
        st.binary(min_size=1, max_size=16),
    ),
    min_size=1,
    max_size=4,
)


def apply(data: bytes, mutation: Mutation) -> bytes:
    """One byte-level edit; offsets are taken modulo the length so every draw hits the file."""
    if not data:
        return mutation.data
    n = len(data)
    a, b = mutation.a % n, mutation.b % n
    lo, hi = min(a, b), max(a, b) + 1
    hi = min(hi, lo + 4096)  # ranges of up to a page: whole records, not most of the file
    if mutation.kind == "flip":
        return data[:a] + bytes([data[a] ^ (1 << (mutation.b % 8))]) + data[a + 1 :]
    if mutation.kind == "overwrite":
        return data[:a] + mutation.data + data[a + len(mutation.data) :]
    if mutation.kind == "truncate":
        return data[:a]
    if mutation.kind == "duplicate":
        return data[:hi] + data[lo:hi] + data[hi:]
    if mutation.kind == "drop":
        return data[:lo] + data[hi:]
    return data[:a] + mutation.data + data[a:]  # insert


def mutate(data: bytes, edits: list[Mutation]) -> bytes:
    for edit in edits:
        data = apply(data, edit)
    return data


def mcap_records(data: bytes) -> list[tuple[int, int, int]]:
    """(start, end, offset of the u64 length) of each top-level MCAP record after the magic."""
    records, pos = [], 8
    while pos + 9 <= len(data):
        (length,) = struct.unpack_from("<Q", data, pos + 1)
        end = pos + 9 + length
        if end > len(data):
            break
        records.append((pos, end, pos + 1))
        pos = end
    return records


def ros1_records(data: bytes) -> list[tuple[int, int, int]]:
    """(start, end, offset of the u32 header length) of each top-level ROS 1 bag record; the data
    length follows the header, so both lengths can be edited."""
    records, pos = [], len(b"#ROSBAG V2.0\n")
    while pos + 8 <= len(data):
        (header_len,) = struct.unpack_from("<I", data, pos)
        data_at = pos + 4 + header_len
        if data_at + 4 > len(data):
            break
        (data_len,) = struct.unpack_from("<I", data, data_at)
        end = data_at + 4 + data_len
        if end > len(data):
            break
        records.append((pos, end, pos))
        pos = end
    return records


@dataclass(frozen=True)
class RecordEdit:
    kind: str  # "length", "drop", "duplicate", "swap"
    record: int
    value: int


record_edits = st.lists(
    st.builds(
        RecordEdit,
        st.sampled_from(("length", "drop", "duplicate", "swap")),
        st.integers(0, 10_000),
        st.one_of(
            st.integers(-64, 64),  # off by a little: the usual logger bug
            st.sampled_from([0, 1, 2**31 - 1, 2**32 - 1, 2**63 - 1, 2**64 - 1]),
            st.integers(0, 2**64 - 1),
        ),
    ),
    min_size=1,
    max_size=3,
)


def edit_records(
    data: bytes, edits: list[RecordEdit], records: Callable[[bytes], list[tuple[int, int, int]]], width: int
) -> bytes:
    """Record-level edits: a length field changed (``width`` bytes, LE), a record dropped,
    duplicated, or swapped with the next."""
    for edit in edits:
        spans = records(data)
        if not spans:
            return data
        start, end, at = spans[edit.record % len(spans)]
        if edit.kind == "length":
            fmt = "<Q" if width == 8 else "<I"
            (old,) = struct.unpack_from(fmt, data, at)
            value = old + edit.value if -64 <= edit.value <= 64 else edit.value
            value %= 2 ** (8 * width)
            data = data[:at] + struct.pack(fmt, value) + data[at + width :]
        elif edit.kind == "drop":
            data = data[:start] + data[end:]
        elif edit.kind == "duplicate":
            data = data[:end] + data[start:end] + data[end:]
        else:
            following = [s for s in spans if s[0] == end]
            if following:
                _, end2, _ = following[0]
                data = data[:start] + data[end:end2] + data[start:end] + data[end2:]
    return data


# --- seed files (small, written once per session) --------------------------------------------------

W, H = 48, 32


def _pattern(i: int) -> np.ndarray:
    y, x = np.mgrid[0:H, 0:W]
    image = np.empty((H, W, 3), np.uint8)
    image[..., 0] = (x * 5 + i * 9) % 256
    image[..., 1] = (y * 7) % 256
    image[..., 2] = 100 + 10 * i
    return image


def _camera() -> Any:
    from stages.camera import CameraModel

    return CameraModel.from_fov(W, H, 60.0)


def _drive_mcap(path: Path, compressed: bool) -> Path:
    """Our own MCAP (CompressedImage JPEG + CameraCalibration), zstd chunks or none."""
    from mcap.well_known import MessageEncoding
    from mcap.writer import CompressionType
    from mcap.writer import Writer as McapWriter
    from mcap_protobuf.schema import register_schema

    from replay.mcap_writer import CompressedImage, _timestamp, calibration_message

    with open(path, "wb") as file:
        writer = McapWriter(
            file,
            compression=CompressionType.ZSTD if compressed else CompressionType.NONE,
            chunk_size=4096,  # several chunks, so chunk-level damage leaves others readable
        )
        writer.start(profile="", library="fuzz")
        image = writer.register_channel(
            "/camera/image", MessageEncoding.Protobuf, register_schema(writer, CompressedImage)
        )
        calibration = writer.register_channel(
            "/camera/calibration",
            MessageEncoding.Protobuf,
            register_schema(writer, type(calibration_message(_camera(), 0))),
        )
        t0 = 1_000_000_000
        writer.add_message(calibration, t0, calibration_message(_camera(), t0).SerializeToString(), t0, 0)
        for i in range(6):
            jpeg = cv2.imencode(".jpg", _pattern(i), [cv2.IMWRITE_JPEG_QUALITY, 60])[1].tobytes()
            ns = t0 + i * 40_000_000
            message = CompressedImage(timestamp=_timestamp(ns), frame_id="camera", data=jpeg, format="jpeg")
            writer.add_message(image, ns, message.SerializeToString(), ns, i)
        writer.finish()
    return path


def _foxglove_video_and_raw(folder: Path) -> list[Path]:
    """foxglove-sdk files: H.264 CompressedVideo and RawImage (rgb8), as other tools write them."""
    from foxglove.channels import CompressedVideoChannel, RawImageChannel
    from foxglove.messages import CompressedVideo, RawImage

    from tests.test_mcap_formats import encode_stream, foxglove_file, pattern, stamp, timestamp

    video, raw = folder / "h264.mcap", folder / "raw.mcap"
    with foxglove_file(video) as context:
        channel = CompressedVideoChannel("/cam/video", context=context)
        for i, packet in enumerate(encode_stream("libx264")[:12]):
            channel.log(
                CompressedVideo(timestamp=timestamp(stamp(i)), data=packet, format="h264"), log_time=stamp(i)
            )
    with foxglove_file(raw) as context:
        channel = RawImageChannel("/cam/raw", context=context)
        for i in range(4):
            rgb = np.ascontiguousarray(pattern(i)[:16, :24, ::-1])
            message = RawImage(
                timestamp=timestamp(stamp(i)),
                width=24,
                height=16,
                encoding="rgb8",
                step=72,
                data=rgb.tobytes(),
            )
            channel.log(message, log_time=stamp(i))
    return [video, raw]


def _bags(folder: Path) -> dict[str, Path]:
    from tests.test_rosbag_reader import ROS1, ROS2, camera_messages, write_bag

    bags = {}
    for kind in ("mcap", "sqlite3", "ros1"):
        ts = ROS1 if kind == "ros1" else ROS2
        bags[kind] = write_bag(folder / f"bag_{kind}", kind, camera_messages(ts, frames=4))
    bags["ros1_lz4"] = write_bag(folder / "bag_lz4", "ros1", camera_messages(ROS1, frames=4), compress=True)
    return bags


def _videos(folder: Path) -> list[Path]:
    out = []
    for name, fourcc in (("clip.mp4", "mp4v"), ("clip.avi", "MJPG")):
        path = folder / name
        writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*fourcc), 10.0, (W, H))
        for i in range(6):
            writer.write(_pattern(i))
        writer.release()
        out.append(path)
    return out


@dataclass(frozen=True)
class Seeds:
    folder: Path
    mcaps: list[Path]
    bags: dict[str, Path]
    videos: list[Path]
    images: list[Path]


@pytest.fixture(scope="session")
def seeds(tmp_path_factory: pytest.TempPathFactory) -> Seeds:
    folder = tmp_path_factory.mktemp("fuzz_seeds")
    mcaps = [_drive_mcap(folder / "drive_zstd.mcap", True), _drive_mcap(folder / "drive_plain.mcap", False)]
    mcaps += _foxglove_video_and_raw(folder)
    images = []
    for i, suffix in enumerate((".png", ".jpg")):
        path = folder / f"frame{i}{suffix}"
        cv2.imwrite(str(path), _pattern(i))
        images.append(path)
    return Seeds(folder, mcaps, _bags(folder), _videos(folder), images)


@contextmanager
def scratch() -> Iterator[Path]:
    """A fresh folder per example (hypothesis examples cannot use pytest's function fixtures)."""
    folder = Path(tempfile.mkdtemp(prefix="fuzz_"))
    try:
        yield folder
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _write(folder: Path, name: str, data: bytes) -> Path:
    path = folder / name
    path.write_bytes(data)
    return path


# --- recordings -------------------------------------------------------------------------------------

RECORDING_SUFFIXES = (".mcap", ".bag", ".mp4", ".avi", ".mkv", ".mov", ".webm")


@given(suffix=st.sampled_from(RECORDING_SUFFIXES), data=st.binary(max_size=2048), magic=st.booleans())
def test_random_bytes_under_every_recording_suffix(suffix: str, data: bytes, magic: bool) -> None:
    # With the right magic the bytes get past the first check and into the format's parser.
    prefix = {".mcap": b"\x89MCAP0\r\n", ".bag": b"#ROSBAG V2.0\n"}.get(suffix, b"") if magic else b""
    with scratch() as folder:
        path = _write(folder, f"random{suffix}", prefix + data)
        check_recording(path, f"random {suffix} {prefix + data!r}"[:400])


@given(seed=st.integers(0, 3), edits=mutations)
def test_mutated_mcap(seeds: Seeds, seed: int, edits: list[Mutation]) -> None:
    source = seeds.mcaps[seed]
    with scratch() as folder:
        path = _write(folder, source.name, mutate(source.read_bytes(), edits))
        check_recording(path, f"{source.name} with {edits}")


@given(seed=st.integers(0, 3), edits=record_edits)
def test_mcap_with_edited_records(seeds: Seeds, seed: int, edits: list[RecordEdit]) -> None:
    source = seeds.mcaps[seed]
    with scratch() as folder:
        path = _write(folder, source.name, edit_records(source.read_bytes(), edits, mcap_records, 8))
        check_recording(path, f"{source.name} with {edits}")


@given(kind=st.sampled_from(("ros1", "ros1_lz4")), edits=mutations)
def test_mutated_ros1_bag(seeds: Seeds, kind: str, edits: list[Mutation]) -> None:
    source = seeds.bags[kind]
    with scratch() as folder:
        path = _write(folder, "drive.bag", mutate(source.read_bytes(), edits))
        check_recording(path, f"{kind} bag with {edits}")


@given(kind=st.sampled_from(("ros1", "ros1_lz4")), edits=record_edits)
def test_ros1_bag_with_edited_records(seeds: Seeds, kind: str, edits: list[RecordEdit]) -> None:
    source = seeds.bags[kind]
    with scratch() as folder:
        path = _write(folder, "drive.bag", edit_records(source.read_bytes(), edits, ros1_records, 4))
        check_recording(path, f"{kind} bag with {edits}")


def _copy_bag(source: Path, folder: Path) -> tuple[Path, Path]:
    """A copy of a rosbag2 folder and its one storage file."""
    copy = folder / source.name
    shutil.copytree(source, copy)
    (storage,) = [p for p in copy.iterdir() if p.suffix in (".mcap", ".db3")]
    return copy, storage


@given(kind=st.sampled_from(("mcap", "sqlite3")), edits=mutations, lengths=st.none() | record_edits)
def test_mutated_rosbag2_storage(seeds: Seeds, kind: str, edits: list[Mutation], lengths: Any) -> None:
    with scratch() as folder:
        bag, storage = _copy_bag(seeds.bags[kind], folder)
        data = storage.read_bytes()
        if lengths is not None and kind == "mcap":
            data = edit_records(data, lengths, mcap_records, 8)
        storage.write_bytes(mutate(data, edits))
        check_recording(bag, f"rosbag2 {kind} storage with {edits} {lengths}")


@given(kind=st.sampled_from(("mcap", "sqlite3")), edits=mutations)
def test_mutated_rosbag2_metadata(seeds: Seeds, kind: str, edits: list[Mutation]) -> None:
    with scratch() as folder:
        bag, _ = _copy_bag(seeds.bags[kind], folder)
        metadata = bag / "metadata.yaml"
        metadata.write_bytes(mutate(metadata.read_bytes(), edits))
        check_recording(bag, f"rosbag2 {kind} metadata with {edits}")


@given(seed=st.integers(0, 1), edits=mutations)
def test_mutated_video(seeds: Seeds, seed: int, edits: list[Mutation]) -> None:
    source = seeds.videos[seed]
    with scratch() as folder:
        path = _write(folder, source.name, mutate(source.read_bytes(), edits))
        check_recording(path, f"{source.name} with {edits}")


@given(seed=st.integers(0, 1), edits=mutations, which=st.integers(0, 2), random=st.binary(max_size=256))
def test_image_folder_with_a_damaged_image(
    seeds: Seeds, seed: int, edits: list[Mutation], which: int, random: bytes
) -> None:
    source = seeds.images[seed]
    with scratch() as folder:
        clip = folder / "clip"
        clip.mkdir()
        for i in range(3):
            shutil.copy(source, clip / f"{i:03d}{source.suffix}")
        damaged = mutate(source.read_bytes(), edits) if random == b"" else random
        (clip / f"{which:03d}{source.suffix}").write_bytes(damaged)
        check_recording(clip, f"image folder, image {which} {source.suffix} with {edits or random!r}")


# --- camera files -----------------------------------------------------------------------------------

CAMERA = {
    "width": 960,
    "height": 540,
    "fx": 831.38,
    "fy": 831.38,
    "cx": 479.5,
    "cy": 269.5,
    "distortion_model": "radial",
    "distortion": [-0.1, 0.01, 0.0],
    "mounting_height_m": 1.18,
    "pitch_rad": -0.0463,
    "facing": "front",
    "estimated": ["mounting_height_m"],
}
ROS_YAML = """image_width: 64
image_height: 48
camera_name: cam
camera_matrix:
  rows: 3
  cols: 3
  data: [60.0, 0.0, 31.5, 0.0, 61.0, 23.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.1, 0.01, 0.0, 0.0, 0.0]
"""


def _opencv_storage(suffix: str) -> str:
    """An OpenCV FileStorage calibration (what a cv2.calibrateCamera script saves)."""
    with scratch() as folder:
        path = folder / f"calib{suffix}"
        fs = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
        fs.write("image_width", 64)
        fs.write("image_height", 48)
        fs.write("camera_matrix", np.array([[60.0, 0, 31.5], [0, 61.0, 23.5], [0, 0, 1]]))
        fs.write("distortion_coefficients", np.array([[-0.1, 0.01, 0.0, 0.0, 0.0]]))
        fs.release()
        return path.read_text()


# Values of the wrong kind or out of range, which a hand-edited file can hold.
WEIRD_VALUES = st.one_of(
    st.sampled_from(
        [math.nan, math.inf, -math.inf, 0, -1, 0.0, -0.0, 1e308, -1e308, 2**63 - 1, -(2**63), 10**30]
    ),
    st.sampled_from(["", "x", "1.5", "nan", "none", "radial", "fisheye", True, False]),
    st.integers(),
    st.floats(),
    st.text(max_size=8),
    st.lists(st.one_of(st.floats(), st.integers(), st.text(max_size=3)), max_size=10),
    st.dictionaries(st.text(max_size=4), st.integers(), max_size=2),
)


@dataclass(frozen=True)
class KeyEdit:
    kind: str  # "set", "delete", "add"
    key: int
    value: Any
    name: str


key_edits = st.lists(
    st.builds(
        KeyEdit,
        st.sampled_from(("set", "set", "delete", "add")),
        st.integers(0, 1000),
        WEIRD_VALUES,
        st.text(alphabet="abcdefghijklmnopqrstuvwxyz_", min_size=1, max_size=10),
    ),
    min_size=1,
    max_size=3,
)


def edit_table(table: dict[str, Any], edit: KeyEdit) -> None:
    """Change one key of a (nested) table in place: a new value, deleted, or an unknown key added."""
    if edit.kind == "add" or not table:
        table[edit.name] = edit.value
        return
    key = sorted(table)[edit.key % len(table)]
    if isinstance(table[key], dict) and table[key] and edit.key % 3:
        edit_table(table[key], KeyEdit(edit.kind, edit.key // 3, edit.value, edit.name))
    elif edit.kind == "delete":
        del table[key]
    else:
        table[key] = edit.value


def toml_text(data: dict[str, Any]) -> str:
    """TOML for ``data``; NaN and inf are written as TOML's nan / inf (tomli_w does so)."""
    return tomli_w.dumps(data)


def _edited_toml(data: dict[str, Any], edits: list[KeyEdit]) -> str | None:
    import copy

    data = copy.deepcopy(data)
    for edit in edits:
        edit_table(data, edit)
    try:
        return toml_text(data)
    except (TypeError, ValueError):
        return None  # a value TOML cannot hold (e.g. a mixed list in old TOML): nothing to test


def _check_camera(path: Path, what: str) -> None:
    camera = check_loader(load_camera_file, path, what)
    if camera is not None:
        # A camera model that loads is one the stages can use.
        assert camera.width > 0 and camera.height > 0, (what, camera)
        assert all(math.isfinite(v) and v > 0 for v in (camera.fx, camera.fy)), (what, camera)
        assert math.isfinite(camera.cx) and math.isfinite(camera.cy), (what, camera)


@given(edits=key_edits)
def test_camera_toml_with_edited_keys(edits: list[KeyEdit]) -> None:
    text = _edited_toml({"camera": CAMERA}, edits)
    if text is None:
        return
    with scratch() as folder:
        _check_camera(_write(folder, "camera.toml", text.encode()), f"camera.toml {text!r}")


@given(
    kind=st.sampled_from(("toml", "ros", "yaml", "xml")),
    edits=mutations,
    random=st.none() | st.binary(max_size=512),
)
def test_camera_file_bytes(kind: str, edits: list[Mutation], random: bytes | None) -> None:
    seeds = {
        "toml": toml_text({"camera": CAMERA}),
        "ros": ROS_YAML,
        "yaml": _OPENCV["yaml"],
        "xml": _OPENCV["xml"],
    }
    suffix = {"toml": ".toml", "ros": ".yaml", "yaml": ".yml", "xml": ".xml"}[kind]
    data = random if random is not None else mutate(seeds[kind].encode(), edits)
    with scratch() as folder:
        _check_camera(_write(folder, f"camera{suffix}", data), f"{kind} camera {data!r}")


@given(edits=key_edits)
def test_ros_camera_yaml_with_edited_keys(edits: list[KeyEdit]) -> None:
    import yaml

    data = yaml.safe_load(ROS_YAML)
    for edit in edits:
        edit_table(data, edit)
    text = yaml.safe_dump(data)
    with scratch() as folder:
        _check_camera(_write(folder, "camera.yaml", text.encode()), f"ROS camera {text!r}")


_OPENCV = {"yaml": _opencv_storage(".yml"), "xml": _opencv_storage(".xml")}


# --- variants ---------------------------------------------------------------------------------------


def _load_and_build(path: Path) -> Any:
    from replay.pipeline import Pipeline
    from replay.variants import load_variant

    return Pipeline(load_variant(path))


def _variant_seeds() -> list[dict[str, Any]]:
    import tomllib

    return [tomllib.loads(p.read_text()) for p in VARIANTS]


VARIANT_SEEDS = _variant_seeds()


@given(seed=st.integers(0, len(VARIANT_SEEDS) - 1), edits=key_edits)
def test_variant_with_edited_keys(seed: int, edits: list[KeyEdit]) -> None:
    text = _edited_toml(VARIANT_SEEDS[seed], edits)
    if text is None:
        return
    with scratch() as folder:
        check_loader(
            _load_and_build, _write(folder, "fuzzed.toml", text.encode()), f"variant {text!r}", refers=True
        )


@given(seed=st.integers(0, len(VARIANTS) - 1), edits=mutations)
def test_variant_bytes(seed: int, edits: list[Mutation]) -> None:
    data = mutate(VARIANTS[seed].read_bytes(), edits)
    with scratch() as folder:
        check_loader(_load_and_build, _write(folder, "fuzzed.toml", data), f"variant {data!r}", refers=True)


# --- labels -----------------------------------------------------------------------------------------

LABEL_SEEDS = {
    "collisions.csv": "clip,collision_frame,notes\ncrash.mp4,42,x\nsafe.mp4,,\n",
    "lanes.json": (
        '{"raw_file": "clips/a/b/20.jpg", "h_samples": [240, 250], "lanes": [[-2, 300], [400, 410]]}\n'
        '{"clip": "c", "frame": 3, "width": 960, "h_samples": [240], "lanes": [[5]]}\n'
    ),
    "clip.txt": "1,1,10,20,30,40,1,-1,-1,-1\n2,1,12,20,30,40,0.9,-1,-1,-1\n",
}
# Text made of the labels' own characters and words, so it gets past the format sniffing.
LABEL_TEXT = st.lists(
    st.sampled_from(
        list('0123456789,.-+e{}[]":naif \n\t') + ["clip", "collision_frame", "lanes", "nan", "inf"]
    ),
    max_size=80,
).map("".join)


def _check_labels(path: Path, what: str) -> None:
    check_loader(lambda p: load_labels([p]), path, what)


@given(name=st.sampled_from(sorted(LABEL_SEEDS)), edits=mutations)
def test_mutated_label_files(name: str, edits: list[Mutation]) -> None:
    data = mutate(LABEL_SEEDS[name].encode(), edits)
    with scratch() as folder:
        _check_labels(_write(folder, name, data), f"{name} {data!r}")


@given(name=st.sampled_from(sorted(LABEL_SEEDS)), text=LABEL_TEXT, keep_header=st.booleans())
def test_label_files_of_random_text(name: str, text: str, keep_header: bool) -> None:
    # Keeping the seed's first line steers the text into that format's parser.
    header = LABEL_SEEDS[name].splitlines(keepends=True)[0] if keep_header else ""
    with scratch() as folder:
        _check_labels(_write(folder, name, (header + text).encode()), f"{name} {header + text!r}")


@given(
    edits=st.lists(
        st.tuples(
            st.sampled_from(("raw_file", "h_samples", "lanes", "frame", "clip", "width")), WEIRD_VALUES
        ),
        min_size=1,
        max_size=3,
    )
)
def test_tusimple_with_edited_values(edits: list[tuple[str, Any]]) -> None:
    import json

    item: dict[str, Any] = {"raw_file": "clips/a/b/20.jpg", "h_samples": [240, 250], "lanes": [[-2, 300]]}
    for key, value in edits:
        item[key] = value
    text = json.dumps(item) + "\n"
    with scratch() as folder:
        _check_labels(_write(folder, "lanes.json", text.encode()), f"lanes {text!r}")


# --- models, cascades, .rrd -------------------------------------------------------------------------


def _open_model(path: Path) -> Any:
    from replay.models import open_session

    return open_session(path)


def _load_cascade(path: Path) -> Any:
    from replay.stacks.cascade.wiring import load_cascade

    return load_cascade(path)


def _must_refuse(load: Callable[[Path], Any], path: Path, what: str) -> None:
    assert check_loader(load, path, what) is None, f"{what}: loaded"


@given(cut=st.floats(0.0, 0.999), random=st.none() | st.binary(max_size=512))
def test_truncated_or_random_onnx_is_refused(cut: float, random: bytes | None) -> None:
    data = random if random is not None else MODEL.read_bytes()[: int(cut * MODEL.stat().st_size)]
    with scratch() as folder:
        _must_refuse(_open_model, _write(folder, "model.onnx", data), f"onnx {len(data)} bytes")


@given(
    seed=st.integers(0, len(CASCADES) - 1),
    cut=st.floats(0.0, 0.98),
    random=st.none() | st.binary(max_size=512),
)
def test_truncated_or_random_cascade_is_refused(seed: int, cut: float, random: bytes | None) -> None:
    source = CASCADES[seed].read_bytes()
    data = random if random is not None else source[: int(cut * len(source))]
    with scratch() as folder:
        _must_refuse(_load_cascade, _write(folder, "cascade.xml", data), f"cascade {data[-80:]!r}")


@given(seed=st.integers(0, len(CASCADES) - 1), edits=mutations)
def test_mutated_cascade(seed: int, edits: list[Mutation]) -> None:
    # A mutated cascade may still load (a changed threshold is still a cascade): only no escapes.
    data = mutate(CASCADES[seed].read_bytes(), edits)
    with scratch() as folder:
        check_loader(_load_cascade, _write(folder, "cascade.xml", data), f"cascade with {edits}")


@pytest.fixture(scope="session")
def small_rrd(tmp_path_factory: pytest.TempPathFactory, seeds: Seeds) -> Path:
    """A real run of `replay run` on the 6-frame seed MCAP."""
    from replay.cli import main as replay_main

    out = tmp_path_factory.mktemp("fuzz_rrd") / "run.rrd"
    assert (
        replay_main(["run", str(seeds.mcaps[0]), "--variant", "original", "-o", str(out), "--no-progress"])
        == 0
    )
    return out


def _eval(path: Path) -> Any:
    from replay.signals import read_run

    return read_run(path)


def _export(path: Path) -> Any:
    from replay.export import export_run

    return export_run(path, path.with_name("out.mcap"))


def rerun_reader_survives(path: Path) -> bool:
    """Does rerun-sdk's own reader get through ``path`` without killing the process? On some
    damaged files rr.chunk.RrdReader(...).stream().collect() aborts (a native abort in rerun-sdk
    0.41, not an exception: no Python code can turn it into an error; seen once in a few hundred
    examples). Read once in a forked child: where rerun itself dies, there is nothing of ours to
    test, and the example is left out."""
    pid = os.fork()
    if pid == 0:  # the child: read, then leave without running any of pytest's exit handlers
        try:
            import warnings

            import rerun as rr

            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                rr.chunk.RrdReader(str(path)).stream().collect()
        except BaseException:  # noqa: BLE001 - a Python error is ours to test, in the parent
            pass
        os._exit(0)
    _, status = os.waitpid(pid, 0)
    return not os.WIFSIGNALED(status)


@given(edits=mutations, random=st.none() | st.binary(max_size=512), export=st.booleans())
def test_damaged_rrd_for_eval_and_export(
    small_rrd: Path, edits: list[Mutation], random: bytes | None, export: bool
) -> None:
    data = random if random is not None else mutate(small_rrd.read_bytes(), edits)
    with scratch() as folder:
        path = _write(folder, "run.rrd", data)
        assume(rerun_reader_survives(path))
        check_loader(_export if export else _eval, path, f"rrd ({'export' if export else 'eval'}) {edits}")
