"""Open any supported recording by path: MCAP, rosbag2 folder, ROS 1 bag, video file or image folder."""

from __future__ import annotations

from pathlib import Path

from replay.errors import InputError
from replay.frames import Recording
from replay.readers.mcap_reader import McapRecording
from replay.readers.video_reader import ImageFolderRecording, VideoRecording

VIDEO_SUFFIXES = {".mp4", ".avi", ".mov", ".mkv", ".webm", ".m4v"}
MCAP_MAGIC = b"\x89MCAP"


def open_recording(
    path: str | Path, camera_file: str | Path | None = None, topic: str | None = None
) -> Recording:
    """The recording at ``path``, replaying ``topic`` (default: the first image topic); raises
    InputError naming the file when it cannot be read."""
    path = Path(path)
    if not path.exists():
        raise InputError(path, "file not found")
    if path.is_dir():
        if (path / "metadata.yaml").is_file():
            from replay.readers.rosbag_reader import RosbagRecording

            return RosbagRecording(path, camera_file, topic)
        _no_topics(path, topic)
        return ImageFolderRecording(path, camera_file)
    suffix = path.suffix.lower()
    if suffix == ".mcap":
        with open(path, "rb") as f:
            if f.read(5) != MCAP_MAGIC:
                raise InputError(path, "not an MCAP file (bad magic bytes)")
        return McapRecording(path, camera_file, topic)
    if suffix == ".bag":
        from replay.readers.rosbag_reader import RosbagRecording

        return RosbagRecording(path, camera_file, topic)
    if suffix in VIDEO_SUFFIXES:
        _no_topics(path, topic)
        return VideoRecording(path, camera_file)
    raise InputError(
        path,
        f"unknown recording type {suffix!r} (expected .mcap, .bag, a rosbag2 folder, a video file "
        "or an image folder)",
    )


def _no_topics(path: Path, topic: str | None) -> None:
    if topic is not None:
        raise InputError(path, f"--topic {topic}: this recording has no topics (one camera only)")


__all__ = ["open_recording", "McapRecording", "VideoRecording", "ImageFolderRecording"]
