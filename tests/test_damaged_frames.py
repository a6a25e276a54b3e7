"""One damaged frame costs that frame, not the drive: a camera message whose pixels do not decode
(MCAP, ROS bag) or a broken file in an image folder is skipped with one warning and counted; the
frames around it replay with their own numbers."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest
from foxglove.channels import CompressedImageChannel
from foxglove.messages import CompressedImage

from replay.readers import open_recording
from tests.conftest import run_cli
from tests.test_mcap_formats import FRAMES, foxglove_file, pattern, stamp, timestamp
from tests.test_rosbag_reader import BAG_T0, ROS1, ROS2, STAMP_T0, compressed_msg, write_bag

BROKEN = 5
GARBAGE = b"\xff\xd8\xff\xe0 not really a jpeg"


def _expect(path: Path, expected_message: str) -> None:
    recording = open_recording(path)
    frames = list(recording.frames())
    assert [f.index for f in frames] == [i for i in range(FRAMES) if i != BROKEN]
    (problem,) = recording.problems.messages
    assert expected_message in problem
    result = run_cli(
        "run", str(path), "--variant", "original", "-o", str(path.with_suffix(".rrd")), "--no-progress"
    )
    assert result.returncode == 0 and "Traceback" not in result.stderr
    warnings = [
        line for line in result.stderr.splitlines() if "skipped" in line and line.startswith("replay: warn")
    ]
    assert len(warnings) == 1, result.stderr


def test_mcap_frame_that_does_not_decode(tmp_path: Path) -> None:
    path = tmp_path / "one_bad.mcap"
    with foxglove_file(path) as context:
        channel = CompressedImageChannel("/cam", context=context)
        for i in range(FRAMES):
            data = GARBAGE if i == BROKEN else cv2.imencode(".jpg", pattern(i))[1].tobytes()
            channel.log(
                CompressedImage(timestamp=timestamp(stamp(i)), data=data, format="jpeg"), log_time=stamp(i)
            )
    _expect(path, f"frame {BROKEN} on /cam skipped")


@pytest.mark.parametrize("kind", ["mcap", "ros1"])
def test_bag_frame_that_does_not_decode(tmp_path: Path, kind: str) -> None:
    ts: Any = ROS1 if kind == "ros1" else ROS2
    messages = []
    for i in range(FRAMES):
        data = GARBAGE if i == BROKEN else cv2.imencode(".jpg", pattern(i))[1].tobytes()
        message = compressed_msg(ts, STAMP_T0 + i * 40_000_000, data, "jpeg")
        messages.append(
            ("/cam/compressed", "sensor_msgs/msg/CompressedImage", BAG_T0 + i * 40_000_000, message)
        )
    path = write_bag(tmp_path / "bag", kind, messages)
    _expect(path, f"frame {BROKEN} on /cam/compressed skipped")


def test_image_folder_with_a_broken_file(tmp_path: Path) -> None:
    folder = tmp_path / "frames"
    folder.mkdir()
    for i in range(FRAMES):
        file = folder / f"{i:04d}.png"
        if i == BROKEN:
            file.write_bytes(b"\x89PNG broken")
        else:
            cv2.imwrite(str(file), pattern(i))
    recording = open_recording(folder)
    frames = list(recording.frames())
    assert [f.index for f in frames] == [i for i in range(FRAMES) if i != BROKEN]
    assert all(np.array_equal(f.image, pattern(f.index)) for f in frames)
    (problem,) = recording.problems.messages
    assert problem == f"frame {BROKEN} ({BROKEN:04d}.png) skipped: unreadable image"
