"""Haar cascade detection stage (Narayanan 2013, section 3.2 and 4.1): cv2.CascadeClassifier on grey frames.

Each named cascade (``rear``: vehicles ahead, ``side``: vehicles beside and crossing) runs
``detectMultiScale`` with the scale factor, the minimum number of neighbours and its own minimum size
(the thesis: a 20x20 window for rear views; the side cascade's window is 40x16, the UIUC aspect). The
detections of all cascades are merged: of two boxes from different cascades overlapping at
IoU >= 0.5 the one with more neighbours is kept.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from stages.cascade.metrics import iou_matrix


@dataclass(frozen=True)
class CascadeDetections:
    """Raw detections of one frame: boxes xyxy, which cascade found each, its neighbour count."""

    boxes: np.ndarray  # (N, 4) float64 xyxy
    cascade: tuple[str, ...]
    neighbours: np.ndarray  # (N,) int


@dataclass(frozen=True)
class CascadeParams:
    """detectMultiScale parameters (names as OpenCV's)."""

    scaleFactor: float = 1.1
    minNeighbors: int = 3
    merge_iou: float = 0.5


def detect_one(
    classifier: cv2.CascadeClassifier,
    gray: np.ndarray,
    window: tuple[int, int],
    scaleFactor: float,
    minNeighbors: int,
) -> tuple[np.ndarray, np.ndarray]:
    """One cascade over one grey frame: (boxes xyxy (N, 4), neighbours (N,))."""
    rects, neigh = classifier.detectMultiScale2(
        gray, scaleFactor=scaleFactor, minNeighbors=minNeighbors, minSize=tuple(window)
    )
    rects = np.asarray(rects, np.float64).reshape(-1, 4)
    neigh = np.asarray(neigh, np.int64).reshape(-1)
    # cv2 scans in parallel threads: the order of its boxes varies from run to run; sort it.
    order = np.lexsort((neigh, rects[:, 3], rects[:, 2], rects[:, 0], rects[:, 1])) if len(rects) else []
    rects, neigh = rects[order], neigh[order]
    boxes = np.column_stack([rects[:, 0], rects[:, 1], rects[:, 0] + rects[:, 2], rects[:, 1] + rects[:, 3]])
    return boxes.reshape(-1, 4), neigh


class CascadeDetector:
    """Several cascades over each frame, their detections merged."""

    def __init__(
        self, classifiers: dict[str, tuple[cv2.CascadeClassifier, tuple[int, int]]], params: CascadeParams
    ) -> None:
        self.classifiers = classifiers
        self.params = params

    def __call__(self, gray: np.ndarray) -> CascadeDetections:
        p = self.params
        boxes, names, neigh = [], [], []
        for name, (clf, window) in self.classifiers.items():
            b, n = detect_one(clf, gray, window, p.scaleFactor, p.minNeighbors)
            boxes.append(b)
            neigh.append(n)
            names += [name] * len(b)
        if not names:
            return CascadeDetections(np.zeros((0, 4)), (), np.zeros(0, np.int64))
        B = np.concatenate(boxes)
        N = np.concatenate(neigh)
        keep = merge(B, np.asarray(names), N, p.merge_iou)
        return CascadeDetections(B[keep], tuple(names[i] for i in keep), N[keep])


def merge(boxes: np.ndarray, names: np.ndarray, neighbours: np.ndarray, iou: float) -> list[int]:
    """Indices kept: across cascades, of two boxes at IoU >= ``iou`` the one with more neighbours."""
    order = np.argsort(-neighbours, kind="stable")
    clash = (iou_matrix(boxes, boxes) >= iou) & (names[:, None] != names[None, :])
    kept = np.zeros(len(boxes), bool)
    for i in order:
        if not (clash[i] & kept).any():
            kept[i] = True
    return [int(i) for i in np.flatnonzero(kept)]
