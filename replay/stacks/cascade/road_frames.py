"""Real road frames for negative bootstrapping, their vehicles found by a teacher detector.

The thesis bootstraps its negatives from real road frames without vehicles (3.2). Real dashcam
frames always hold vehicles, so the ONNX teacher (YOLOX-Nano, the seed-001 decoders) marks them and
the trainer never takes a window overlapping one: the thesis' own automatic-annotation idea (its
future work), used here for the backgrounds as ``replay mine --teacher`` uses it for mining.

The clips are dev-only (``../shared/data/dev-only``, never committed) except the MIT Udacity ones;
which clips train and which are held out is in ``scripts/train_cascades.py``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from replay.stacks.cascade.data import data_root
from replay.stacks.cascade.teacher import MASKED_CLASSES, teacher_boxes

Box = tuple[float, float, float, float]


def dev_clips_root() -> Path:
    """``../shared/data/dev-only`` (the vehicle crops' parent)."""
    return data_root().parent


@dataclass(frozen=True)
class RoadFrame:
    gray: np.ndarray
    masked: list[Box]  # the teacher's boxes (grown by ``grow``), never taken as background
    source: str  # clip and frame index


def road_frames(
    clips: Sequence[Path],
    teacher,  # type: ignore[no-untyped-def]
    every: int = 5,
    score: float = 0.2,
    grow: float = 0.15,
) -> list[RoadFrame]:
    """Every ``every``-th frame of each recording (any format ``replay run`` reads), grey, with the
    teacher's boxes grown by ``grow`` a side.

    A low ``score`` masks generously: a vehicle the teacher half-sees must not become a negative;
    a masked patch of road only costs a few background windows.
    """
    from replay.readers import open_recording

    out = []
    for clip in clips:
        for frame in open_recording(clip).frames():
            if frame.index % every:
                continue
            bgr = frame.image
            h, w = bgr.shape[:2]
            boxes = []
            for x0, y0, x1, y1 in teacher_boxes(teacher, bgr, score, MASKED_CLASSES):
                gx, gy = grow * (x1 - x0), grow * (y1 - y0)
                boxes.append((max(0.0, x0 - gx), max(0.0, y0 - gy), min(w, x1 + gx), min(h, y1 + gy)))
            out.append(
                RoadFrame(cv2.cvtColor(bgr, cv2.COLOR_BGR2GRAY), boxes, f"{Path(clip).name}#{frame.index}")
            )
    return out
