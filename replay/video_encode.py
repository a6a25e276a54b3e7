"""Frames encoded to H.264 Annex B with PyAV (libx264), one packet per frame, for Rerun's
VideoStream: no B-frames (the viewer cannot take them), zero latency (a packet per frame, at
once), headers repeated on every keyframe (the viewer can start at any keyframe)."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import av
import numpy as np

# Two seconds between keyframes: seeking in the viewer decodes at most that much.
KEYFRAME_INTERVAL_S = 2.0
# x264's constant rate factor: 23 is its default, visually close to the JPEG q85 it replaces.
CRF = 23


@dataclass(frozen=True)
class EncodedPacket:
    data: bytes
    is_keyframe: bool


class H264Encoder:
    """Encodes BGR frames of one size; odd sizes are padded by a pixel (yuv420p needs even)."""

    def __init__(self, width: int, height: int, fps: float, crf: int = CRF) -> None:
        self.width, self.height = width, height
        self._context = av.CodecContext.create("libx264", "w")
        self._context.width = width + width % 2
        self._context.height = height + height % 2
        self._context.pix_fmt = "yuv420p"
        self._context.time_base = Fraction(1, 1000)
        self._context.framerate = Fraction(round(fps * 1000), 1000) if fps > 0 else Fraction(30)
        self._context.max_b_frames = 0
        self._context.gop_size = max(1, round(KEYFRAME_INTERVAL_S * (fps or 30.0)))
        self._context.options = {"preset": "veryfast", "tune": "zerolatency", "crf": str(crf)}
        self._count = 0

    def encode(self, image: np.ndarray) -> list[EncodedPacket]:
        if image.shape[:2] != (self.height, self.width):
            raise ValueError(
                f"frame is {image.shape[1]}x{image.shape[0]}, the stream {self.width}x{self.height}"
            )
        if image.ndim == 2:
            image = np.repeat(image[:, :, None], 3, axis=2)
        pad_y, pad_x = self._context.height - self.height, self._context.width - self.width
        if pad_x or pad_y:
            image = np.pad(image, ((0, pad_y), (0, pad_x), (0, 0)), mode="edge")
        frame = av.VideoFrame.from_ndarray(np.ascontiguousarray(image), format="bgr24")
        frame.pts = self._count
        self._count += 1
        return [EncodedPacket(bytes(p), bool(p.is_keyframe)) for p in self._context.encode(frame)]

    def flush(self) -> list[EncodedPacket]:
        return [EncodedPacket(bytes(p), bool(p.is_keyframe)) for p in self._context.encode(None)]
