"""H.264 / H.265 Annex B packets (foxglove.CompressedVideo) decoded with PyAV's FFmpeg.

Foxglove's schema puts exactly one frame per message and forbids B-frames, so every packet
should give one picture at once; the decoder still tags each packet with its message index
(as pts) and matches pictures by it, so a decoder that holds a picture back, or a packet that
gives none, cannot shift frames against their timestamps.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import av
import numpy as np

from replay.frames import VideoCodecName

FFMPEG_DECODERS = {"h264": "h264", "h265": "hevc"}
# AV_CODEC_FLAG_LOW_DELAY: output each picture as soon as it is decoded.
_LOW_DELAY = 1 << 19


def nal_unit_types(data: bytes, codec: VideoCodecName) -> list[int]:
    """NAL unit types of an Annex B byte stream (start codes 00 00 01 / 00 00 00 01)."""
    types = []
    start = data.find(b"\x00\x00\x01")
    while start != -1 and start + 3 < len(data):
        header = data[start + 3]
        types.append(header & 0x1F if codec == "h264" else (header >> 1) & 0x3F)
        start = data.find(b"\x00\x00\x01", start + 3)
    return types


def is_keyframe(data: bytes, codec: VideoCodecName) -> bool:
    """An IDR picture (H.264 type 5) or an IRAP picture (H.265 types 16-23): decoding can start here."""
    types = nal_unit_types(data, codec)
    if codec == "h264":
        return 5 in types
    return any(16 <= t <= 23 for t in types)


@dataclass(frozen=True)
class DecodedPicture:
    index: int  # the message index the packet was given
    image: np.ndarray  # BGR


class VideoDecoder:
    """Decodes one stream packet by packet; packets before the first keyframe are skipped (a
    decoder cannot start mid-GOP), and a packet FFmpeg refuses is skipped with its reason."""

    def __init__(self, codec: VideoCodecName) -> None:
        if codec not in FFMPEG_DECODERS:
            raise ValueError(f"unsupported video format {codec!r} (supported: h264, h265)")
        self.codec = codec
        self._context = av.CodecContext.create(FFMPEG_DECODERS[codec], "r")
        self._context.flags = self._context.flags | _LOW_DELAY
        self._started = False
        self.skipped_before_keyframe = 0

    def decode(self, index: int, data: bytes) -> tuple[list[DecodedPicture], str | None]:
        """Pictures out after feeding packet ``index``, and a problem to report (or None)."""
        if not self._started:
            if not is_keyframe(data, self.codec):
                self.skipped_before_keyframe += 1
                return [], None
            self._started = True
        packet = av.Packet(data)
        packet.pts = index
        try:
            frames = self._context.decode(packet)
        except av.FFmpegError as exc:
            return [], f"packet {index} does not decode ({exc})"
        return list(self._pictures(frames)), None

    def flush(self) -> list[DecodedPicture]:
        """Pictures still held by the decoder at the end of the stream."""
        if not self._started:
            return []
        try:
            return list(self._pictures(self._context.decode(None)))
        except av.FFmpegError:
            return []

    @staticmethod
    def _pictures(frames: list[av.VideoFrame]) -> Iterator[DecodedPicture]:
        for frame in frames:
            yield DecodedPicture(int(frame.pts), frame.to_ndarray(format="bgr24"))
