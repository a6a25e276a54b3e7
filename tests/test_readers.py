"""Readers and writers on real files: MCAP (Foxglove protobuf and ROS 2 CDR), video, image folders."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest
from foxglove_schemas_protobuf.RawImage_pb2 import RawImage
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoderFactory
from mcap_protobuf.writer import Writer as ProtobufWriter
from mcap_ros2.writer import Writer as Ros2Writer

from replay.camera_toml import load_camera_toml, save_camera_toml
from replay.errors import InputError
from replay.importer import import_video
from replay.mcap_writer import DriveWriter
from replay.readers import open_recording
from stages.camera import CameraModel
from tests.conftest import textured_image

# The definitions every message below depends on (ROS 2 msgdef text, as rosbag2 stores it).
ROS2_HEADER = """================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
"""
ROS2_COMPRESSED = (
    """std_msgs/Header header
string format
uint8[] data
"""
    + ROS2_HEADER
)
ROS2_IMAGE = (
    """std_msgs/Header header
uint32 height
uint32 width
string encoding
uint8 is_bigendian
uint32 step
uint8[] data
"""
    + ROS2_HEADER
)


ROS2_CAMERA_INFO = (
    """std_msgs/Header header
uint32 height
uint32 width
string distortion_model
float64[] d
float64[9] k
float64[9] r
float64[12] p
uint32 binning_x
uint32 binning_y
sensor_msgs/RegionOfInterest roi
"""
    + ROS2_HEADER
    + """================================================================================
MSG: sensor_msgs/RegionOfInterest
uint32 x_offset
uint32 y_offset
uint32 height
uint32 width
bool do_rectify
"""
)


def _header(ns: int) -> dict:
    return {"stamp": {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}, "frame_id": "cam"}


def test_import_writes_foxglove_mcap_that_the_mcap_package_reads(small_video: Path, tmp_path: Path) -> None:
    camera = CameraModel.from_fov(320, 180, 70.0, mounting_height_m=1.4, pitch_rad=0.03, facing="rear")
    save_camera_toml(camera, tmp_path / "cam.toml")
    out = tmp_path / "drift.mcap"
    assert import_video(small_video, out, camera_file=tmp_path / "cam.toml") == 12

    with open(out, "rb") as f:
        reader = make_reader(f, decoder_factories=[ProtobufDecoderFactory()])
        schemas = {s.name for s in reader.get_summary().schemas.values()}
        messages = list(reader.iter_decoded_messages(topics=["/camera/image"]))
        metadata = {m.name: m.metadata for m in reader.iter_metadata()}
    assert {"foxglove.CompressedImage", "foxglove.CameraCalibration"} <= schemas
    assert len(messages) == 12
    assert messages[0].decoded_message.format == "jpeg"
    assert metadata["camera_mount"]["facing"] == "rear"

    recording = open_recording(out)
    assert recording.camera == camera  # calibration + mount metadata round-trip exactly
    assert recording.frame_count == 12
    assert recording.fps == pytest.approx(10.0)
    frames = list(recording.frames())
    assert [f.index for f in frames] == list(range(12))
    assert frames[1].timestamp_ns - frames[0].timestamp_ns == 100_000_000
    assert frames[0].jpeg is not None and frames[0].image.shape == (180, 320, 3)


def test_frame_range_reads_only_the_asked_frames(small_video: Path, tmp_path: Path) -> None:
    out = tmp_path / "drift.mcap"
    import_video(small_video, out)
    recording = open_recording(out)
    assert [f.index for f in recording.frames(3, 7)] == [3, 4, 5, 6]
    assert [f.index for f in open_recording(small_video).frames(10)] == [10, 11]


def test_ros2_compressed_and_raw_images(tmp_path: Path) -> None:
    image = textured_image(3, 64, 48)
    path = tmp_path / "ros2.mcap"
    with open(path, "wb") as f:
        writer = Ros2Writer(f)
        compressed = writer.register_msgdef("sensor_msgs/msg/CompressedImage", ROS2_COMPRESSED)
        for i in range(3):
            ns = 1_700_000_000_000_000_000 + i * 50_000_000
            jpeg = cv2.imencode(".jpg", image)[1].tobytes()
            writer.write_message(
                "/cam/compressed",
                compressed,
                {"header": _header(ns), "format": "jpeg", "data": jpeg},
                log_time=ns,
                publish_time=ns,
            )
        writer.finish()
    recording = open_recording(path)
    frames = list(recording.frames())
    assert len(frames) == 3 and recording.fps == pytest.approx(20.0)
    assert "fx" in recording.camera.estimated  # no CameraInfo in this file
    assert frames[2].timestamp_ns == 1_700_000_000_100_000_000
    assert np.abs(frames[0].image.astype(int) - image).mean() < 3  # JPEG round trip

    raw_path = tmp_path / "ros2_raw.mcap"
    rgb = cv2.cvtColor(image, cv2.COLOR_BGR2RGB)
    with open(raw_path, "wb") as f:
        writer = Ros2Writer(f)
        schema = writer.register_msgdef("sensor_msgs/msg/Image", ROS2_IMAGE)
        msg = {
            "header": _header(5),
            "height": 48,
            "width": 64,
            "encoding": "rgb8",
            "is_bigendian": 0,
            "step": 64 * 3,
            "data": rgb.tobytes(),
        }
        writer.write_message("/cam/raw", schema, msg, log_time=5, publish_time=5)
        writer.finish()
    (frame,) = open_recording(raw_path).frames()
    assert np.array_equal(frame.image, image)  # raw pixels are exact, RGB converted to BGR
    assert frame.jpeg is None


def test_foxglove_raw_image(tmp_path: Path) -> None:
    image = textured_image(4, 40, 30)
    path = tmp_path / "raw.mcap"
    with ProtobufWriter(str(path)) as writer:
        padded = np.zeros((30, 40 * 3 + 8), np.uint8)  # rows with padding: step > width * 3
        padded[:, : 40 * 3] = image.reshape(30, -1)
        msg = RawImage(width=40, height=30, encoding="bgr8", step=40 * 3 + 8, data=padded.tobytes())
        msg.timestamp.FromNanoseconds(42)
        writer.write_message("/front/raw", msg, log_time=42, publish_time=42)
    recording = open_recording(path)
    (frame,) = recording.frames()
    assert np.array_equal(frame.image, image) and frame.timestamp_ns == 42
    assert "fx" in recording.camera.estimated  # no calibration: estimated, and says so


def test_ground_truth_round_trips_through_mcap(tmp_path: Path) -> None:
    from replay.ground_truth import GroundTruth, GroundTruthObject

    camera = CameraModel.from_fov(64, 48)
    truths = [
        GroundTruth(
            frame_index=i,
            timestamp_ns=i * 1000,
            objects=[GroundTruthObject(7, "car", (1.0, 2.0, 30.5, 40.0), 12.5 - i, 2.0 - 0.1 * i, 0.2, 0)],
            lanes=[[(0.0, 47.0), (30.0, 20.0)]],
            vanishing_point=(31.5, 20.0),
            shake_offset=(0.5 * i, -0.25),
            weather="foggy",
            collision_frame=None,
        )
        for i in range(4)
    ]
    path = tmp_path / "gt.mcap"
    with DriveWriter(path, camera, fps=30.0) as writer:
        for truth in truths:
            writer.write_frame(
                truth.timestamp_ns, textured_image(truth.frame_index, 64, 48), ground_truth=truth
            )
    recording = open_recording(path)
    assert recording.has_ground_truth
    assert [f.ground_truth for f in recording.frames()] == truths
    assert [f.ground_truth for f in recording.frames(2, 3)] == truths[2:3]


def test_image_folder_and_sidecar_camera(tmp_path: Path) -> None:
    folder = tmp_path / "drive"
    folder.mkdir()
    for i in range(3):
        cv2.imwrite(str(folder / f"{i:04d}.png"), textured_image(i, 48, 32))
    camera = CameraModel.from_fov(48, 32, 50.0)
    save_camera_toml(camera, folder / "camera.toml")
    recording = open_recording(folder)
    assert recording.camera == camera
    assert [f.index for f in recording.frames()] == [0, 1, 2]

    wrong = CameraModel.from_fov(64, 48)
    save_camera_toml(wrong, tmp_path / "wrong.toml")
    with pytest.raises(InputError, match="64x48 but the images are 48x32"):
        open_recording(folder, tmp_path / "wrong.toml")


def test_camera_toml_round_trip_with_distortion(tmp_path: Path) -> None:
    camera = CameraModel(640, 360, 300.0, 300.0, 320.0, 180.0, "fisheye", (0.1, -0.02, 0.003, 0.0), 1.3, 0.05)
    save_camera_toml(camera, tmp_path / "c.toml", comment="test")
    assert load_camera_toml(tmp_path / "c.toml") == camera
    (tmp_path / "bad.toml").write_text("[camera]\nwidth = 10\nfocal = 3\n")
    with pytest.raises(InputError, match="unknown key .focal."):
        load_camera_toml(tmp_path / "bad.toml")


def test_bundled_udacity_recordings_read() -> None:
    from tests.conftest import RECORDINGS

    for name, size in (("udacity_solidWhiteRight", (960, 540)), ("udacity_vehdet_test_video", (1280, 720))):
        recording = open_recording(RECORDINGS / f"{name}.mcap")
        assert (recording.camera.width, recording.camera.height) == size
        assert "pitch_rad" in recording.camera.estimated
        first = next(iter(recording.frames()))
        assert first.image.shape == (size[1], size[0], 3)


def test_ros2_camera_info_gives_the_camera_model(tmp_path: Path) -> None:
    image = textured_image(6, 64, 48)
    path = tmp_path / "ros2_info.mcap"
    with open(path, "wb") as f:
        writer = Ros2Writer(f)
        info = writer.register_msgdef("sensor_msgs/msg/CameraInfo", ROS2_CAMERA_INFO)
        compressed = writer.register_msgdef("sensor_msgs/msg/CompressedImage", ROS2_COMPRESSED)
        roi = {"x_offset": 0, "y_offset": 0, "height": 0, "width": 0, "do_rectify": False}
        msg = {
            "header": _header(1),
            "height": 48,
            "width": 64,
            "distortion_model": "plumb_bob",
            "d": [-0.1, 0.01, 0.0, 0.0, 0.002],
            "k": [50.0, 0, 31.5, 0, 51.0, 23.5, 0, 0, 1],
            "r": [1.0, 0, 0, 0, 1, 0, 0, 0, 1],
            "p": [50.0, 0, 31.5, 0, 0, 51.0, 23.5, 0, 0, 0, 1, 0],
            "binning_x": 0,
            "binning_y": 0,
            "roi": roi,
        }
        writer.write_message("/cam/info", info, msg, log_time=1, publish_time=1)
        jpeg = cv2.imencode(".jpg", image)[1].tobytes()
        writer.write_message(
            "/cam/compressed",
            compressed,
            {"header": _header(2), "format": "jpeg", "data": jpeg},
            log_time=2,
            publish_time=2,
        )
        writer.finish()
    camera = open_recording(path).camera
    assert (camera.width, camera.height, camera.fx, camera.fy, camera.cx, camera.cy) == (
        64,
        48,
        50.0,
        51.0,
        31.5,
        23.5,
    )
    assert camera.distortion_model == "radial" and camera.distortion == (-0.1, 0.01, 0.002)
    assert camera.estimated == ("mounting_height_m", "pitch_rad")  # CameraInfo has no mounting
