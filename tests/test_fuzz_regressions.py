"""The inputs tests/test_fuzz.py found that broke the one-line-error rule, each as a plain test.

Every one of these escaped as a traceback (MemoryError, DecodeError, AssertionError, ...) or was
accepted when it should not have been, before its fix in the reader or loader named in the test.
"""

from __future__ import annotations

import struct
from pathlib import Path

import cv2
import numpy as np
import pytest
from mcap.well_known import MessageEncoding, SchemaEncoding
from mcap.writer import CompressionType
from mcap.writer import Writer as McapWriter

from replay.camera_files import load_camera_file
from replay.errors import InputError
from replay.labels import load_labels
from replay.mcap_writer import CompressedImage, _timestamp
from stages.camera import CameraModel
from tests.test_fuzz import (
    ROS_YAML,
    RecordEdit,
    _bags,
    _copy_bag,
    _drive_mcap,
    assert_input_error,
    edit_records,
    mcap_records,
    read_all,
    ros1_records,
)

CHUNK = 0x06


def _reads_or_one_line_error(path: Path) -> int | None:
    """The frames read, or None for an InputError that is one line naming ``path``."""
    try:
        return read_all(path)
    except InputError as exc:
        assert_input_error(exc, path, path.name)
        return None


def _first_chunk(data: bytes) -> int:
    return next(start for start, _, _ in mcap_records(data) if data[start] == CHUNK)


@pytest.fixture(scope="module")
def bags(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    return _bags(tmp_path_factory.mktemp("bags"))


# --- MCAP (replay/readers/mcap_reader.py) ----------------------------------------------------------


def test_mcap_chunk_with_a_huge_records_length_is_one_line_error(tmp_path: Path) -> None:
    # The chunk's own records_length (u64 after start, end, size, crc and the compression name)
    # said 2**62: the mcap package called read(2**62) and MemoryError escaped.
    data = bytearray(_drive_mcap(tmp_path / "drive.mcap", compressed=False).read_bytes())
    chunk = _first_chunk(bytes(data))
    (name_length,) = struct.unpack_from("<I", data, chunk + 9 + 28)
    struct.pack_into("<Q", data, chunk + 9 + 32 + name_length, 2**62)
    path = tmp_path / "huge.mcap"
    path.write_bytes(bytes(data))
    with pytest.raises(InputError, match="huge.mcap"):
        read_all(path)


def _mcap_with(path: Path, schema_data: bytes, frames: list[bytes]) -> Path:
    """An uncompressed MCAP of CompressedImage messages with the given bytes and schema."""
    with open(path, "wb") as file:
        writer = McapWriter(file, compression=CompressionType.NONE)
        writer.start(profile="", library="test")
        schema = writer.register_schema("foxglove.CompressedImage", SchemaEncoding.Protobuf, schema_data)
        channel = writer.register_channel("/camera/image", MessageEncoding.Protobuf, schema)
        for i, data in enumerate(frames):
            writer.add_message(channel, 1000 + i, data, 1000 + i, i)
        writer.finish()
    return path


def _jpeg_messages(count: int) -> list[bytes]:
    image = np.full((24, 32, 3), 128, np.uint8)
    jpeg = cv2.imencode(".jpg", image)[1].tobytes()
    return [
        CompressedImage(timestamp=_timestamp(1000 + i), data=jpeg, format="jpeg").SerializeToString()
        for i in range(count)
    ]


def _compressed_image_schema() -> bytes:
    from mcap_protobuf.schema import build_file_descriptor_set

    return build_file_descriptor_set(CompressedImage).SerializeToString()


def test_mcap_message_that_does_not_parse_is_skipped_with_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # Frame 1's bytes are not protobuf: the decoder's DecodeError escaped; now the frame is
    # skipped, said once, and the frames around it replayed with their numbers.
    messages = _jpeg_messages(3)
    messages[1] = b"\xff\xff\xff\xff"
    path = _mcap_with(tmp_path / "garbled.mcap", _compressed_image_schema(), messages)
    from replay.readers import open_recording

    recording = open_recording(path)
    assert [f.index for f in recording.frames()] == [0, 2]
    assert any("damaged message on /camera/image skipped" in m for m in recording.problems.messages)
    assert "damaged message" in capsys.readouterr().err


def test_mcap_with_a_schema_that_does_not_parse_is_one_line_error(tmp_path: Path) -> None:
    # The protobuf FileDescriptorSet of the image schema was garbage: DecodeError escaped.
    path = _mcap_with(tmp_path / "schema.mcap", b"\xff\xff\xff\xff", _jpeg_messages(2))
    with pytest.raises(InputError, match="schema of /camera/image does not parse") as info:
        read_all(path)
    assert_input_error(info.value, path, "schema")


def test_mcap_with_a_damaged_calibration_message_falls_back_to_an_estimate(tmp_path: Path) -> None:
    # A CameraCalibration message whose bytes do not parse: DecodeError escaped from the
    # camera lookup; now the camera is estimated as for a recording without calibration.
    path = tmp_path / "calibration.mcap"
    with open(path, "wb") as file:
        writer = McapWriter(file, compression=CompressionType.NONE)
        writer.start(profile="", library="test")
        image = writer.register_channel(
            "/camera/image",
            MessageEncoding.Protobuf,
            writer.register_schema(
                "foxglove.CompressedImage", SchemaEncoding.Protobuf, _compressed_image_schema()
            ),
        )
        from mcap_protobuf.schema import build_file_descriptor_set

        from replay.mcap_writer import CameraCalibration

        calibration = writer.register_channel(
            "/camera/calibration",
            MessageEncoding.Protobuf,
            writer.register_schema(
                "foxglove.CameraCalibration",
                SchemaEncoding.Protobuf,
                build_file_descriptor_set(CameraCalibration).SerializeToString(),
            ),
        )
        writer.add_message(calibration, 1000, b"\xff\xff\xff", 1000, 0)
        for i, data in enumerate(_jpeg_messages(2)):
            writer.add_message(image, 1000 + i, data, 1000 + i, i)
        writer.finish()
    from replay.readers import open_recording

    recording = open_recording(path)
    assert recording.camera_source.startswith("estimate")
    assert read_all(path) == 2


@pytest.mark.parametrize("height", ["nan", "abc"])
def test_mcap_with_bad_camera_mount_metadata_is_one_line_error(tmp_path: Path, height: str) -> None:
    # camera_mount's mounting_height_m is text: float("abc") raised ValueError outside any check
    # (and "nan" now fails CameraModel's finite check the same way).
    from replay.mcap_writer import DriveWriter
    from tests.test_fuzz import _camera, _pattern

    path = tmp_path / "mount.mcap"
    with DriveWriter(path, _camera(), fps=25.0) as writer:
        writer._writer.add_metadata("camera_mount", {"mounting_height_m": height, "pitch_rad": "0.0"})
        writer.write_frame(1000, _pattern(0))
    with pytest.raises(InputError, match="bad camera_mount metadata"):
        read_all(path)


# --- rosbag2 / ROS 1 (replay/readers/rosbag_reader.py) --------------------------------------------


def test_rosbag2_mcap_storage_with_a_huge_chunk_length_is_one_line_error(
    bags: dict[str, Path], tmp_path: Path
) -> None:
    # The chunk record's length said 2**63: rosbags' reader and then our own record scan both
    # called read() with it (MemoryError / OverflowError escaped).
    bag, storage = _copy_bag(bags["mcap"], tmp_path)
    data = bytearray(storage.read_bytes())
    struct.pack_into("<Q", data, _first_chunk(bytes(data)) + 1, 2**63)
    storage.write_bytes(bytes(data))
    _reads_or_one_line_error(bag)  # the summary's index still finds the messages


def test_rosbag2_mcap_storage_of_only_the_magic_is_one_line_error(
    bags: dict[str, Path], tmp_path: Path
) -> None:
    # Cut right after the 8 magic bytes: rosbags did ord(read(1)) of nothing (TypeError escaped).
    bag, storage = _copy_bag(bags["mcap"], tmp_path)
    storage.write_bytes(storage.read_bytes()[:8])
    assert _reads_or_one_line_error(bag) is None


def test_rosbag2_mcap_storage_with_a_bad_chunk_crc_reads_or_is_one_line_error(
    bags: dict[str, Path], tmp_path: Path
) -> None:
    # A flipped byte inside a chunk: rosbags' ReaderError("Chunk checksum mismatch") escaped.
    bag, storage = _copy_bag(bags["mcap"], tmp_path)
    data = bytearray(storage.read_bytes())
    start, end, _ = next(r for r in mcap_records(bytes(data)) if data[r[0]] == CHUNK)
    data[(start + end) // 2] ^= 0x10
    storage.write_bytes(bytes(data))
    _reads_or_one_line_error(bag)


def test_cut_rosbag2_mcap_whose_image_definition_is_damaged_is_one_line_error(
    bags: dict[str, Path], tmp_path: Path
) -> None:
    # Cut short (read with the definitions the file carries) and "string encoding" in the
    # Image definition flipped to "string encodinf": the decoded message had no .encoding and
    # AttributeError escaped from the frame.
    bag, storage = _copy_bag(bags["mcap"], tmp_path)
    data = storage.read_bytes()
    at = data.index(b"string encoding\n") + len(b"string encodin")
    damaged = data[:at] + b"f" + data[at + 1 :]
    storage.write_bytes(damaged[: len(damaged) // 2])
    with pytest.raises(InputError, match="not a sensor_msgs/msg/Image message") as info:
        read_all(bag)
    assert_input_error(info.value, bag, "damaged definition")


def test_cut_sqlite3_storage_is_one_line_error(bags: dict[str, Path], tmp_path: Path) -> None:
    # A .db3 cut inside its pages: apsw.CorruptError (rosbags reads SQLite through apsw) escaped.
    bag, storage = _copy_bag(bags["sqlite3"], tmp_path)
    data = storage.read_bytes()
    storage.write_bytes(data[: len(data) * 3 // 4])
    assert _reads_or_one_line_error(bag) is None


def test_sqlite3_error_quoting_a_multi_line_message_is_one_line(
    bags: dict[str, Path], tmp_path: Path
) -> None:
    # SQLite's message for a database with a damaged header spans lines; InputError keeps it on one.
    bag, storage = _copy_bag(bags["sqlite3"], tmp_path)
    data = bytearray(storage.read_bytes())
    data[16:100] = bytes(84)
    storage.write_bytes(bytes(data))
    assert _reads_or_one_line_error(bag) is None
    assert str(InputError(bag, "first\nsecond\r\n  third")) == f"{bag}: first second third"


def test_ros1_bag_with_a_longer_index_data_header_is_one_line_error(
    bags: dict[str, Path], tmp_path: Path
) -> None:
    # The third record (index data) with its header length one more: rosbags checks that size
    # with ``assert`` and AssertionError escaped.
    data = edit_records(bags["ros1"].read_bytes(), [RecordEdit("length", 2, 1)], ros1_records, 4)
    path = tmp_path / "drive.bag"
    path.write_bytes(data)
    _reads_or_one_line_error(path)


def test_ros1_lz4_bag_with_a_damaged_chunk_reads_or_is_one_line_error(
    bags: dict[str, Path], tmp_path: Path
) -> None:
    # Bytes overwritten inside an lz4 chunk: lz4's RuntimeError escaped.
    data = bytearray(bags["ros1_lz4"].read_bytes())
    start, end, _ = max(ros1_records(bytes(data)), key=lambda r: r[1] - r[0])
    data[(start + end) // 2 : (start + end) // 2 + 4] = b"7\\>O"
    path = tmp_path / "drive.bag"
    path.write_bytes(bytes(data))
    _reads_or_one_line_error(path)


# --- camera files (stages/camera.py, replay/camera_files.py) ---------------------------------------

CAMERA_TOML = """[camera]
width = 960
height = 540
fx = 831.38
fy = 831.38
cx = {cx}
cy = 269.5
distortion_model = {model}
"""


@pytest.mark.parametrize("cx", ["nan", "inf", "-inf", '"479.5"', "true"])
def test_camera_toml_with_a_non_finite_or_non_number_principal_point_is_one_line_error(
    tmp_path: Path, cx: str
) -> None:
    # cx = nan was accepted (NaN <= 0 is False) and reached the stages.
    path = tmp_path / "camera.toml"
    path.write_text(CAMERA_TOML.format(cx=cx, model='"none"'))
    with pytest.raises(
        InputError,
        match=r"camera.toml: (\[camera\] cx = .*: expected a number|bad camera model: cx must be a finite)",
    ):
        load_camera_file(path)
    # The model itself refuses them too, for cameras that come from a recording, not a file.
    with pytest.raises(ValueError, match="cx must be a finite number"):
        CameraModel(960, 540, 800.0, 800.0, float("nan"), 269.5)


def test_camera_toml_with_an_unknown_distortion_model_is_one_line_error(tmp_path: Path) -> None:
    # KeyError escaped from the table of coefficient counts.
    path = tmp_path / "camera.toml"
    path.write_text(CAMERA_TOML.format(cx=479.5, model='"pinhole"'))
    with pytest.raises(InputError, match="distortion_model = 'pinhole': expected one of"):
        load_camera_file(path)
    with pytest.raises(ValueError, match="distortion model must be one of"):
        CameraModel(960, 540, 800.0, 800.0, 479.5, 269.5, "pinhole")  # type: ignore[arg-type]


def test_camera_toml_with_a_fractional_width_is_one_line_error(tmp_path: Path) -> None:
    path = tmp_path / "camera.toml"
    path.write_text(CAMERA_TOML.format(cx=479.5, model='"none"').replace("960", "960.5"))
    with pytest.raises(InputError, match="width = 960.5: expected a whole number"):
        load_camera_file(path)
    with pytest.raises(ValueError, match="width must be a whole number"):
        CameraModel(960.5, 540, 800.0, 800.0, 479.5, 269.5)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("distortion_model: plumb_bob", "distortion_model: .nan"),  # AttributeError: float.lower
        ("data: [60.0, 0.0", 'data: ["x", 0.0'),  # ValueError: string to float
        ("image_width: 64", "image_width: .inf"),  # OverflowError: int(inf)
        ("image_width: 64", "image_width: .nan"),  # ValueError: int(nan)
        (
            "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [-0.1, 0.01, 0.0, 0.0, 0.0]\n",
            "distortion_coefficients: [1]\n",
        ),
    ],
)
def test_ros_camera_yaml_with_wrong_types_is_one_line_error(tmp_path: Path, old: str, new: str) -> None:
    assert old in ROS_YAML
    path = tmp_path / "camera.yaml"
    path.write_text(ROS_YAML.replace(old, new))
    with pytest.raises(InputError) as info:
        load_camera_file(path)
    assert_input_error(info.value, path, "ROS yaml")


@pytest.mark.parametrize(
    "text",
    [
        # rows 0 but 5 values: cv2.error (Assertion failed nelems == m.total()) escaped.
        "%YAML:1.0\n---\nimage_width: 64\nimage_height: 48\ncamera_matrix: !!opencv-matrix\n   rows: 3\n"
        "   cols: 3\n   dt: d\n   data: [ 60., 0., 31.5, 0., 61., 23.5, 0., 0., 1. ]\n"
        "distortion_coefficients: !!opencv-matrix\n   rows: 0\n   cols: 5\n   dt: d\n"
        "   data: [ 0., 0., 0., 0., 0. ]\n",
        # "%YAML;1.0": a SystemError wrapping the parse error escaped from cv2.FileStorage.
        "%YAML;1.0\n---\nimage_width: 64\n",
        # A plain YAML whose camera_matrix is not a table reaches FileStorage, which cannot parse it.
        "camera_matrix: .nan\nimage_width: 64\n",
    ],
)
def test_opencv_storage_that_opencv_refuses_is_one_line_error(tmp_path: Path, text: str) -> None:
    path = tmp_path / "calibration.yml"
    path.write_text(text)
    with pytest.raises(InputError) as info:
        load_camera_file(path)
    assert_input_error(info.value, path, "OpenCV yaml")


# --- labels (replay/labels.py) ---------------------------------------------------------------------


@pytest.mark.parametrize(
    "line",
    [
        '{"raw_file": "a/b/20.jpg", "h_samples": [240], "lanes": [[300]], "width": NaN}',  # int(nan)
        '{"raw_file": "a/b/20.jpg", "h_samples": [240], "lanes": [[300]], "frame": Infinity}',  # int(inf)
        '{"raw_file": "1.jpg", "h_samples": [240], "lanes": [[300]]}\n["not", "an", "object"]',  # list.get
        '{"raw_file": "a/b/20.jpg", "h_samples": [240, 250], "lanes": [[300]]}',  # was accepted
        '{"raw_file": "a/b/20.jpg", "h_samples": [240], "lanes": [[NaN]]}',  # was accepted
    ],
)
def test_tusimple_line_with_bad_values_is_one_line_error(tmp_path: Path, line: str) -> None:
    path = tmp_path / "lanes.json"
    path.write_text(line + "\n")
    with pytest.raises(InputError, match="line [12]: not a TuSimple lane label"):
        load_labels([path])


@pytest.mark.parametrize(
    "row", ["nan,1,10,20,30,40", "inf,1,10,20,30,40", "0.5,1,10,20,30,40", "1,1,nan,20,30,40"]
)
def test_mot_row_with_a_non_finite_frame_or_box_is_one_line_error(tmp_path: Path, row: str) -> None:
    # int(float("nan")) raised ValueError outside the parse's try.
    path = tmp_path / "clip.txt"
    path.write_text("1,1,10,20,30,40\n" + row + "\n")
    with pytest.raises(InputError, match="line 2"):
        load_labels([path])


def test_collision_csv_with_a_field_over_the_csv_limit_is_one_line_error(tmp_path: Path) -> None:
    # csv.Error ("field larger than field limit") escaped.
    path = tmp_path / "labels.csv"
    path.write_text('clip,collision_frame\n"' + "x" * 200_000 + '",1\n')
    with pytest.raises(InputError, match="not a readable CSV"):
        load_labels([path])
