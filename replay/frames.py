"""What a reader yields: one camera frame with its timestamp and optional ground truth, and what
``replay info`` says of a recording."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal, Protocol

import numpy as np

from replay.ground_truth import GroundTruth
from stages.camera import CameraModel

VideoCodecName = Literal["h264", "h265"]


@dataclass(frozen=True)
class VideoSample:
    """One frame's packet of an H.264/H.265 Annex B stream, as the recording stored it, so the
    camera can be logged to Rerun as a VideoStream without re-encoding."""

    codec: VideoCodecName
    data: bytes
    is_keyframe: bool


@dataclass(frozen=True)
class Frame:
    index: int
    timestamp_ns: int
    image: np.ndarray  # HxWx3 uint8, BGR
    # The source's own JPEG bytes when it had them, so logging need not re-encode.
    jpeg: bytes | None = None
    ground_truth: GroundTruth | None = None
    # The source's own video packet when it was a compressed video stream.
    video: VideoSample | None = None


@dataclass(frozen=True)
class TopicInfo:
    """One channel / topic of a recording, as ``mcap info`` or ``ros2 bag info`` lists it."""

    topic: str
    schema: str
    message_count: int | None
    rate_hz: float | None = None


@dataclass
class ReadProblems:
    """Damage met while reading (truncation, corrupt chunks, undecodable packets): counted so the
    run can say what it skipped instead of failing."""

    messages: list[str] = field(default_factory=list)

    def add(self, message: str) -> None:
        if message not in self.messages:  # one damage, one entry, however often it is read past
            self.messages.append(message)

    def __len__(self) -> int:
        return len(self.messages)


class Recording(Protocol):
    """A drive: a camera model and a stream of frames, read lazily.

    ``format_name`` (e.g. "MCAP", "rosbag2 (sqlite3)"), ``topics`` (every channel, empty for a
    plain video), ``image_topic`` (the camera replayed, None without topics) and
    ``camera_source`` (where the camera model came from) feed ``replay info``.
    """

    path: Path
    name: str
    camera: CameraModel
    fps: float
    frame_count: int | None
    has_ground_truth: bool
    format_name: str
    topics: list[TopicInfo]
    image_topic: str | None
    camera_source: str
    duration_s: float | None
    problems: ReadProblems

    def frames(self, start: int = 0, stop: int | None = None) -> Iterator[Frame]: ...
