"""Detection metrics of Narayanan 2013, chapter 5 (formulas 5-1 to 5-5), plus precision and recall.

Detections are matched one to one with the true vehicles of the same frame at IoU >= 0.5 (greedy, the
best-overlapping pair first). Per frame that gives true detections (matched), false detections
(unmatched detections) and missed vehicles (unmatched truth). Over ``n_frames`` frames:

- TDR = true / actual                     (5-1, true detection rate)
- FPR = false / (actual + false)          (5-2, false positive rate)
- ATF = true / n_frames                   (5-3, average true detections per frame)
- AFF = false / n_frames                  (5-4, average false detections per frame)
- AFV = false / actual                    (5-5, average false detections per vehicle)
- precision = true / (true + false), recall = true / actual (= TDR).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

IOU_MATCH = 0.5

Box = tuple[float, float, float, float]  # xyxy


def iou_matrix(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU of every box in ``a`` (N, 4) with every box in ``b`` (M, 4), xyxy."""
    a = np.asarray(a, np.float64).reshape(-1, 4)
    b = np.asarray(b, np.float64).reshape(-1, 4)
    ix = np.clip(np.minimum(a[:, None, 2], b[None, :, 2]) - np.maximum(a[:, None, 0], b[None, :, 0]), 0, None)
    iy = np.clip(np.minimum(a[:, None, 3], b[None, :, 3]) - np.maximum(a[:, None, 1], b[None, :, 1]), 0, None)
    inter = ix * iy
    area_a = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1])
    area_b = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    union = area_a[:, None] + area_b[None, :] - inter
    return np.where(union > 0, inter / np.where(union > 0, union, 1), 0.0)


@dataclass(frozen=True)
class FrameCounts:
    """One frame against its truth."""

    true: int
    false: int
    missed: int
    matched: tuple[tuple[int, int], ...] = ()  # (detection index, truth index)

    @property
    def actual(self) -> int:
        return self.true + self.missed


def match_frame(detections: Sequence[Box], truth: Sequence[Box], iou: float = IOU_MATCH) -> FrameCounts:
    """Greedy one-to-one matching at IoU >= ``iou``."""
    if len(detections) == 0 or len(truth) == 0:
        return FrameCounts(0, len(detections), len(truth))
    m = iou_matrix(np.asarray(detections), np.asarray(truth))
    pairs = []
    used_d, used_t = set(), set()
    for flat in np.argsort(-m, axis=None, kind="stable"):
        d, t = divmod(int(flat), m.shape[1])
        if m[d, t] < iou:
            break
        if d in used_d or t in used_t:
            continue
        used_d.add(d)
        used_t.add(t)
        pairs.append((d, t))
    return FrameCounts(len(pairs), len(detections) - len(pairs), len(truth) - len(pairs), tuple(pairs))


@dataclass(frozen=True)
class DetectionMetrics:
    """Formulas 5-1 to 5-5 over a run."""

    n_frames: int
    actual: int
    true: int
    false: int

    @property
    def TDR(self) -> float:
        return self.true / self.actual if self.actual else float("nan")

    @property
    def FPR(self) -> float:
        d = self.actual + self.false
        return self.false / d if d else float("nan")

    @property
    def ATF(self) -> float:
        return self.true / self.n_frames if self.n_frames else float("nan")

    @property
    def AFF(self) -> float:
        return self.false / self.n_frames if self.n_frames else float("nan")

    @property
    def AFV(self) -> float:
        return self.false / self.actual if self.actual else float("nan")

    @property
    def precision(self) -> float:
        d = self.true + self.false
        return self.true / d if d else float("nan")

    @property
    def recall(self) -> float:
        return self.TDR

    def as_dict(self) -> dict[str, float]:
        return {
            "n_frames": self.n_frames,
            "actual": self.actual,
            "true": self.true,
            "false": self.false,
            "TDR": self.TDR,
            "FPR": self.FPR,
            "ATF": self.ATF,
            "AFF": self.AFF,
            "AFV": self.AFV,
            "precision": self.precision,
            "recall": self.recall,
        }


def summarise(frames: Sequence[FrameCounts]) -> DetectionMetrics:
    """The run's metrics from its per-frame counts."""
    return DetectionMetrics(
        len(frames),
        sum(f.actual for f in frames),
        sum(f.true for f in frames),
        sum(f.false for f in frames),
    )
