"""``replay info`` on every format a user brings, and ``--camera`` with the calibration files users
have (ROS camera_info YAML, OpenCV FileStorage YAML and XML from calibrateCamera / fisheye)."""

from __future__ import annotations

import re
import shutil
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest
from foxglove.channels import CompressedVideoChannel
from foxglove.messages import CompressedVideo

from replay.camera_files import load_camera_file
from replay.errors import InputError
from replay.readers import open_recording
from tests.conftest import RECORDINGS, run_cli
from tests.test_mcap_formats import encode_stream, foxglove_file, stamp, timestamp
from tests.test_rosbag_reader import (
    BAG_T0,
    ROS1,
    ROS2,
    Message,
    camera_info_msg,
    camera_messages,
    write_bag,
)


def _field(text: str, name: str) -> str:
    match = re.search(rf"^{re.escape(name)}:\s+(.*)$", text, re.MULTILINE)
    assert match is not None, f"no {name!r} line in:\n{text}"
    return match.group(1)


def _topic_row(text: str, topic: str) -> list[str]:
    (row,) = [line.split() for line in text.splitlines() if line.strip().startswith(topic + " ")]
    return row


def _info(*args: str) -> str:
    result = run_cli("info", *args)
    assert result.returncode == 0, result.stderr
    assert "Traceback" not in result.stderr
    return result.stdout


@pytest.mark.parametrize(
    ("kind", "name"), [("mcap", "rosbag2 (mcap)"), ("sqlite3", "rosbag2 (sqlite3)"), ("ros1", "ROS 1 bag")]
)
def test_info_on_ros_bags(tmp_path: Path, kind: str, name: str) -> None:
    def build(ts: Any) -> list[Message]:
        info = (
            "/cam/camera_info",
            "sensor_msgs/msg/CameraInfo",
            BAG_T0,
            camera_info_msg(ts, 50.0, 31.5, [-0.1, 0.01, 0.0, 0.0, 0.0], "plumb_bob"),
        )
        return [info, *camera_messages(ts, "/cam/image_raw")]

    path = write_bag(tmp_path / "drive", kind, build(ROS1 if kind == "ros1" else ROS2))
    text = _info(str(path))
    assert _field(text, "format") == name
    assert _field(text, "camera topic") == "/cam/image_raw"
    assert _field(text, "frames") == "12 at 10.00 fps"
    assert _field(text, "frame size") == "64x48"
    assert _field(text, "camera from") == "CameraInfo on /cam/camera_info"
    assert _field(text, "camera model").startswith("fx 50.0, fy 51.0, cx 31.5, cy 23.5; distortion radial")
    assert _field(text, "duration") == "1.100 s"
    assert _topic_row(text, "/cam/image_raw") == [
        "/cam/image_raw",
        "sensor_msgs/msg/Image",
        "12",
        "10.00",
        "Hz",
    ]
    assert _topic_row(text, "/cam/camera_info")[:3] == ["/cam/camera_info", "sensor_msgs/msg/CameraInfo", "1"]


def test_info_on_mcap_video_and_folders(tmp_path: Path, small_video: Path) -> None:
    text = _info(str(RECORDINGS / "synth_shaky.mcap"))
    assert _field(text, "format") == "MCAP"
    assert _field(text, "frames") == "150 at 30.00 fps" and _field(text, "frame size") == "640x360"
    assert _field(text, "ground truth") == "yes (/ground_truth)"
    assert _field(text, "camera from") == "foxglove.CameraCalibration on /camera/calibration"
    assert _topic_row(text, "/camera/image")[1:4] == ["foxglove.CompressedImage", "150", "30.00"]

    video = tmp_path / "video.mcap"
    with foxglove_file(video) as context:
        channel = CompressedVideoChannel("/cam/h264", context=context)
        for i, packet in enumerate(encode_stream("libx264")):
            channel.log(
                CompressedVideo(timestamp=timestamp(stamp(i)), data=packet, format="h264"), log_time=stamp(i)
            )
    text = _info(str(video))
    assert _topic_row(text, "/cam/h264")[1:4] == ["foxglove.CompressedVideo", "24", "25.00"]
    assert _field(text, "frame size") == "96x64"
    assert _field(text, "camera from").startswith("estimate")

    cut = tmp_path / "cut.mcap"
    data = (RECORDINGS / "synth_shaky.mcap").read_bytes()
    cut.write_bytes(data[: len(data) // 2])
    text = _info(str(cut))
    assert _field(text, "damage").startswith(f"truncated at byte {len(data) // 2}")
    assert int(_field(text, "frames").split()[0]) == int(_topic_row(text, "/camera/image")[2]) > 0

    text = _info(str(small_video))
    assert _field(text, "format") == "video (mp4)" and _field(text, "frames") == "12 at 10.00 fps"
    assert _field(text, "frame size") == "320x180" and "topics" not in text

    folder = tmp_path / "frames"
    folder.mkdir()
    for i in range(3):
        cv2.imwrite(str(folder / f"{i:04d}.png"), np.full((40, 60, 3), 60 * i, np.uint8))
    text = _info(str(folder))
    assert _field(text, "format") == "image folder" and _field(text, "frames") == "3 at 30.00 fps"


def test_info_bad_input_is_one_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(b"not an mcap at all")
    result = run_cli("info", str(bad))
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2 and len(lines) == 1 and str(bad) in lines[0]


# -- calibration files -------------------------------------------------------------------------
ROS_YAML = """\
image_width: 640
image_height: 360
camera_name: front
camera_matrix:
  rows: 3
  cols: 3
  data: [500.0, 0.0, 320.5, 0.0, 502.0, 180.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.2, 0.05, 0.0, 0.0, 0.001]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [500.0, 0.0, 320.5, 0.0, 0.0, 502.0, 180.5, 0.0, 0.0, 0.0, 1.0, 0.0]
"""


def _opencv_calibration(path: Path, fisheye: bool) -> tuple[np.ndarray, np.ndarray]:
    """A real calibration: cv2.calibrateCamera / cv2.fisheye.calibrate on a chessboard seen from
    several poses through a known camera, saved the way OpenCV's samples save it."""
    k_true = np.array([[500.0, 0, 320.0], [0, 500.0, 180.0], [0, 0, 1]])
    d_true = np.array([0.05, -0.01, 0.002, -0.001]) if fisheye else np.array([-0.2, 0.05, 0, 0, 0.0])
    board = np.array([[x * 0.05, y * 0.05, 0.0] for y in range(6) for x in range(9)], np.float64)
    objects, images = [], []
    rng = np.random.default_rng(0)
    for _ in range(12):
        rvec = rng.uniform(-0.4, 0.4, 3)
        tvec = np.array([-0.2, -0.12, 0.0]) + rng.uniform(-0.05, 0.05, 3) + [0, 0, 0.8]
        if fisheye:
            pts, _ = cv2.fisheye.projectPoints(board.reshape(-1, 1, 3), rvec, tvec, k_true, d_true)
        else:
            pts, _ = cv2.projectPoints(board, rvec, tvec, k_true, d_true)
        objects.append(board.reshape(-1, 1, 3).astype(np.float64 if fisheye else np.float32))
        images.append(pts.reshape(-1, 1, 2).astype(np.float64 if fisheye else np.float32))
    if fisheye:
        flags = cv2.fisheye.CALIB_RECOMPUTE_EXTRINSIC | cv2.fisheye.CALIB_FIX_SKEW
        _, k, d, _, _ = cv2.fisheye.calibrate(objects, images, (640, 360), None, None, flags=flags)
    else:
        flags = cv2.CALIB_ZERO_TANGENT_DIST
        _, k, d, _, _ = cv2.calibrateCamera(objects, images, (640, 360), None, None, flags=flags)
    storage = cv2.FileStorage(str(path), cv2.FILE_STORAGE_WRITE)
    storage.write("image_width", 640)
    storage.write("image_height", 360)
    storage.write("camera_matrix", k)
    storage.write("distortion_coefficients", d)
    storage.release()
    return k, d.ravel()


def test_ros_camera_info_yaml(tmp_path: Path) -> None:
    path = tmp_path / "front.yaml"
    path.write_text(ROS_YAML)
    camera = load_camera_file(path)
    assert (camera.width, camera.height, camera.fx, camera.fy, camera.cx, camera.cy) == (
        640,
        360,
        500.0,
        502.0,
        320.5,
        180.5,
    )
    assert camera.distortion_model == "radial" and camera.distortion == (-0.2, 0.05, 0.001)
    assert set(camera.estimated) == {"mounting_height_m", "pitch_rad"}  # not in a ROS file
    # Tangential terms are refused, not silently dropped.
    path.write_text(ROS_YAML.replace("[-0.2, 0.05, 0.0, 0.0, 0.001]", "[-0.2, 0.05, 0.01, 0.0, 0.001]"))
    with pytest.raises(InputError, match="tangential"):
        load_camera_file(path)


@pytest.mark.parametrize("suffix", [".yaml", ".xml"])
@pytest.mark.parametrize("fisheye", [False, True], ids=["pinhole", "fisheye"])
def test_opencv_calibration_files(tmp_path: Path, suffix: str, fisheye: bool) -> None:
    path = tmp_path / f"calibration{suffix}"
    k, d = _opencv_calibration(path, fisheye)
    camera = load_camera_file(path)
    assert camera.K == pytest.approx(k)
    if fisheye:
        assert camera.distortion_model == "fisheye" and camera.distortion == pytest.approx(tuple(d))
    else:
        assert camera.distortion_model == "radial"
        assert camera.distortion == pytest.approx((d[0], d[1], d[4]))
    # The calibration is right (the board was seen through fx = 500): within 0.5 %.
    assert camera.fx == pytest.approx(500.0, rel=5e-3)


def test_camera_file_drives_a_run_and_info(tmp_path: Path) -> None:
    recording = tmp_path / "drive.mcap"
    shutil.copy(RECORDINGS / "synth_shaky.mcap", recording)
    calibration = tmp_path / "front.yaml"
    calibration.write_text(ROS_YAML)
    opened = open_recording(recording, calibration)
    assert opened.camera.fx == 500.0 and opened.camera_source == f"--camera {calibration}"
    text = _info(str(recording), "--camera", str(calibration))
    assert _field(text, "camera from") == f"--camera {calibration}"
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text(ROS_YAML.replace("image_width: 640", "image_width: 1280"))
    result = run_cli("run", str(recording), "--camera", str(wrong), "-o", str(tmp_path / "x.rrd"))
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2 and len(lines) == 1
    assert "camera model is 1280x360 but the images are 640x360" in lines[0]
