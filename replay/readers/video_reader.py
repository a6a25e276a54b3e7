"""Video files (mp4, avi, ...) through OpenCV, and folders of images."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

import cv2

from replay.camera_files import choose_camera
from replay.errors import InputError
from replay.frames import Frame, ReadProblems, TopicInfo

IMAGE_SUFFIXES = {".jpg", ".jpeg", ".png", ".bmp"}


class VideoRecording:
    """A video file decoded frame by frame with OpenCV (timestamps from the container)."""

    def __init__(self, path: str | Path, camera_file: str | Path | None = None) -> None:
        self.path = Path(path)
        self.name = self.path.stem
        capture = self._open()
        ok, image = capture.read()
        if not ok or image is None:
            raise InputError(self.path, "unreadable video (no frame decodes)")
        self.fps = capture.get(cv2.CAP_PROP_FPS) or 30.0
        count = int(capture.get(cv2.CAP_PROP_FRAME_COUNT))
        self.frame_count: int | None = count if count > 0 else None
        self.has_ground_truth = False
        capture.release()
        self.format_name = f"video ({self.path.suffix.lstrip('.').lower()})"
        self.topics: list[TopicInfo] = []
        self.image_topic: str | None = None
        self.duration_s = self.frame_count / self.fps if self.frame_count else None
        self.problems = ReadProblems()
        self.camera, self.camera_source = choose_camera(
            self.path, camera_file, None, "", image.shape[1], image.shape[0]
        )

    def _open(self) -> cv2.VideoCapture:
        if not self.path.is_file():
            raise InputError(self.path, "file not found")
        capture = cv2.VideoCapture(str(self.path))
        if not capture.isOpened():
            raise InputError(self.path, "unreadable video (OpenCV cannot open it)")
        return capture

    def frames(self, start: int = 0, stop: int | None = None) -> Iterator[Frame]:
        capture = self._open()
        try:
            index = 0
            while stop is None or index < stop:
                ok, image = capture.read()
                if not ok:
                    break
                if index >= start:
                    # Frame times from the frame rate: CAP_PROP_POS_MSEC is unreliable across backends.
                    stamp = round(index * 1e9 / self.fps)
                    yield Frame(index=index, timestamp_ns=stamp, image=image)
                index += 1
        finally:
            capture.release()


class ImageFolderRecording:
    """A folder of images in name order; frame rate from a sidecar ``camera.toml`` [drive] table or 30."""

    def __init__(self, path: str | Path, camera_file: str | Path | None = None, fps: float = 30.0) -> None:
        self.path = Path(path)
        self.name = self.path.name
        self._files = sorted(p for p in self.path.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
        if not self._files:
            raise InputError(self.path, f"folder has no images ({', '.join(sorted(IMAGE_SUFFIXES))})")
        first = cv2.imread(str(self._files[0]), cv2.IMREAD_COLOR)
        if first is None:
            raise InputError(self._files[0], "unreadable image")
        self.fps = fps
        self.frame_count: int | None = len(self._files)
        self.has_ground_truth = False
        self.format_name = "image folder"
        self.topics: list[TopicInfo] = []
        self.image_topic: str | None = None
        self.duration_s = len(self._files) / fps
        self.problems = ReadProblems()
        self.camera, self.camera_source = choose_camera(
            self.path, camera_file, None, "", first.shape[1], first.shape[0]
        )

    def frames(self, start: int = 0, stop: int | None = None) -> Iterator[Frame]:
        for index, file in enumerate(self._files[start:stop], start=start):
            image = cv2.imread(str(file), cv2.IMREAD_COLOR)
            if image is None or image.shape[:2] != (self.camera.height, self.camera.width):
                # One broken file costs that frame, not the drive; it is said once and counted.
                what = "unreadable image" if image is None else f"image is {image.shape[1]}x{image.shape[0]}"
                problem = f"frame {index} ({file.name}) skipped: {what}"
                if problem not in self.problems.messages:
                    print(f"replay: warning: {self.path}: {problem}", file=sys.stderr)
                    self.problems.add(problem)
                continue
            jpeg = file.read_bytes() if file.suffix.lower() in (".jpg", ".jpeg") else None
            yield Frame(index=index, timestamp_ns=round(index * 1e9 / self.fps), image=image, jpeg=jpeg)
