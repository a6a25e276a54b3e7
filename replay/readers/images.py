"""Decoding image messages (Foxglove, ROS 2 and ROS 1) into BGR pixels."""

from __future__ import annotations

from typing import Any

import cv2
import numpy as np

# Raw encodings we understand -> (channels, bytes per channel, OpenCV conversion to BGR or None).
# OpenCV names a Bayer pattern after the 2x2 block starting at the second row and column, so
# ROS's bayer_rggb8 is OpenCV's BayerBG (the mapping cv_bridge uses).
_RAW = {
    "bgr8": (3, 1, None),
    "rgb8": (3, 1, cv2.COLOR_RGB2BGR),
    "bgra8": (4, 1, cv2.COLOR_BGRA2BGR),
    "rgba8": (4, 1, cv2.COLOR_RGBA2BGR),
    "mono8": (1, 1, cv2.COLOR_GRAY2BGR),
    "8uc1": (1, 1, cv2.COLOR_GRAY2BGR),
    "8uc3": (3, 1, None),
    "mono16": (1, 2, cv2.COLOR_GRAY2BGR),
    "16uc1": (1, 2, cv2.COLOR_GRAY2BGR),
    "bayer_rggb8": (1, 1, cv2.COLOR_BayerBG2BGR),
    "bayer_bggr8": (1, 1, cv2.COLOR_BayerRG2BGR),
    "bayer_gbrg8": (1, 1, cv2.COLOR_BayerGR2BGR),
    "bayer_grbg8": (1, 1, cv2.COLOR_BayerGB2BGR),
    "bayer_rggb16": (1, 2, cv2.COLOR_BayerBG2BGR),
    "bayer_bggr16": (1, 2, cv2.COLOR_BayerRG2BGR),
    "bayer_gbrg16": (1, 2, cv2.COLOR_BayerGR2BGR),
    "bayer_grbg16": (1, 2, cv2.COLOR_BayerGB2BGR),
}


def decode_compressed(data: bytes) -> np.ndarray | None:
    """JPEG/PNG bytes to BGR pixels, or None when they do not decode."""
    image = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_COLOR)
    return image


def _to_8bit(rows: np.ndarray, is_bigendian: bool) -> np.ndarray:
    """16-bit samples to 8 bits by keeping the top byte (v >> 8, so v * 257 maps back to v).

    A fixed scale rather than each frame's own min / max: stretching per frame makes the
    brightness flicker as the scene changes and gives different pixels for the same sample in
    two frames, which the stages would read as motion. Data using fewer than 16 bits (12-bit
    sensors) comes out dark but stable."""
    samples = rows.view(">u2" if is_bigendian else "<u2")
    return (samples >> 8).astype(np.uint8)


def decode_raw(
    data: bytes, width: int, height: int, step: int, encoding: str, *, is_bigendian: bool = False
) -> np.ndarray:
    """Raw pixel buffer (foxglove.RawImage / sensor_msgs/Image) to BGR pixels."""
    key = encoding.lower()
    if key not in _RAW:
        raise ValueError(f"unsupported raw image encoding {encoding!r} (supported: {', '.join(_RAW)})")
    channels, depth, conversion = _RAW[key]
    row_bytes = width * channels * depth
    step = step or row_bytes
    buf = np.frombuffer(data, dtype=np.uint8)
    if buf.size < step * height:
        raise ValueError(f"raw image buffer has {buf.size} bytes, needs {step * height}")
    rows = np.ascontiguousarray(buf[: step * height].reshape(height, step)[:, :row_bytes])
    if depth == 2:
        rows = _to_8bit(rows, is_bigendian)
    image = rows.reshape(height, width, channels) if channels > 1 else rows.reshape(height, width)
    return np.ascontiguousarray(image) if conversion is None else cv2.cvtColor(image, conversion)


def decode_image_message(message: Any, compressed: bool) -> tuple[np.ndarray, bytes | None]:
    """BGR pixels of a CompressedImage or a raw Image message (Foxglove or ROS, any decoder's
    objects with the schema's field names), and its own JPEG bytes when it carries them.
    Raises ValueError when the pixels do not decode."""
    if compressed:
        data = bytes(message.data)
        image = decode_compressed(data)
        if image is None:
            raise ValueError(f"image data does not decode (format {message.format!r})")
        return image, data if data[:2] == b"\xff\xd8" else None
    image = decode_raw(
        bytes(message.data),
        int(message.width),
        int(message.height),
        int(message.step),
        message.encoding,
        is_bigendian=bool(getattr(message, "is_bigendian", False)),
    )
    return image, None
