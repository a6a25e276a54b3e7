"""Query by misclassification (Narayanan 2013, sections 3.3.2 and 3.4): mine a cascade's mistakes.

The passive cascade runs over frames whose vehicles are known (ground truth of a synthetic drive,
labelled crops, or a stronger teacher detector's boxes: the thesis' automatic-annotation idea); its
false positives become negatives and the vehicles it missed become positives for the retrained,
active cascade. Crops are written as PNG with a JSON manifest by ``replay mine``.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from stages.cascade.detect import detect_one
from stages.cascade.metrics import iou_matrix, match_frame


@dataclass
class Mined:
    """False positives and missed vehicles as window-sized grey crops, with where they came from."""

    false_positives: list[np.ndarray] = field(default_factory=list)
    missed: list[np.ndarray] = field(default_factory=list)
    records: list[dict] = field(default_factory=list)
    n_frames: int = 0

    def extend(self, other: Mined) -> None:
        self.false_positives += other.false_positives
        self.missed += other.missed
        self.records += other.records
        self.n_frames += other.n_frames


def crop_to_window(gray: np.ndarray, box: tuple[float, float, float, float], window: tuple[int, int]):
    """The box's pixels resized to the window, or None when the box is degenerate."""
    h, w = gray.shape
    x0, y0, x1, y1 = (int(round(v)) for v in box)
    x0, y0, x1, y1 = max(0, x0), max(0, y0), min(w, x1), min(h, y1)
    if x1 - x0 < 4 or y1 - y0 < 4:
        return None
    return cv2.resize(gray[y0:y1, x0:x1], window, interpolation=cv2.INTER_AREA)


def mine_frames(
    classifier: cv2.CascadeClassifier,
    window: tuple[int, int],
    frames: Iterable[tuple[np.ndarray, list, list]],
    scaleFactor: float = 1.1,
    minNeighbors: int = 3,
    source: str = "",
    max_fp_per_frame: int = 20,
) -> Mined:
    """Run the cascade over ``(gray, truth_boxes, ignore_boxes)`` frames and collect its mistakes.

    A detection matching a truth box at IoU >= 0.5 is true; one overlapping an ignore box (a vehicle of
    the other cascade's view, or one too small to count) at IoU >= 0.2 is neither; the rest are false
    positives. Truth boxes no detection matched are missed.
    """
    out = Mined()
    for k, (gray, truth, ignore) in enumerate(frames):
        out.n_frames += 1
        boxes, _ = detect_one(classifier, gray, window, scaleFactor, minNeighbors)
        dets = [tuple(b) for b in boxes]
        counts = match_frame(dets, truth)
        matched_d = {d for d, _ in counts.matched}
        matched_t = {t for _, t in counts.matched}
        others = [truth[t] for t in range(len(truth))] + list(ignore)
        n_fp = 0
        for d, b in enumerate(dets):
            if d in matched_d:
                continue
            if others and iou_matrix(np.asarray([b]), np.asarray(others)).max() >= 0.2:
                continue
            if n_fp >= max_fp_per_frame:
                break
            c = crop_to_window(gray, b, window)
            if c is not None:
                out.false_positives.append(c)
                out.records.append({"kind": "false_positive", "source": source, "frame": k, "box": list(b)})
                n_fp += 1
        for t, b in enumerate(truth):
            if t in matched_t:
                continue
            c = crop_to_window(gray, b, window)
            if c is not None:
                out.missed.append(c)
                out.records.append({"kind": "missed", "source": source, "frame": k, "box": list(b)})
    return out


def write_mined(
    mined: Mined, out_dir: str | Path, window: tuple[int, int], extra: dict | None = None
) -> Path:
    """Crops under ``out_dir/{false_positives,missed}/`` and ``out_dir/manifest.json``."""
    out = Path(out_dir)
    (out / "false_positives").mkdir(parents=True, exist_ok=True)
    (out / "missed").mkdir(parents=True, exist_ok=True)
    i_fp = i_m = 0
    for rec, _ in zip(mined.records, range(len(mined.records)), strict=True):
        if rec["kind"] == "false_positive":
            name = f"false_positives/{i_fp:05d}.png"
            cv2.imwrite(str(out / name), mined.false_positives[i_fp])
            i_fp += 1
        else:
            name = f"missed/{i_m:05d}.png"
            cv2.imwrite(str(out / name), mined.missed[i_m])
            i_m += 1
        rec["file"] = name
    manifest = {
        "window": list(window),
        "n_frames": mined.n_frames,
        "n_false_positives": len(mined.false_positives),
        "n_missed": len(mined.missed),
        **(extra or {}),
        "crops": mined.records,
    }
    path = out / "manifest.json"
    path.write_text(json.dumps(manifest, indent=1))
    return path


def read_crops(folder: str | Path, window: tuple[int, int]) -> np.ndarray:
    """Every image under ``folder`` (recursively, sorted), grey, resized to the window: (N, H, W)."""
    paths = sorted(p for p in Path(folder).rglob("*") if p.suffix.lower() in {".png", ".pgm", ".ppm", ".jpg"})
    out = []
    for p in paths:
        img = cv2.imread(str(p), cv2.IMREAD_GRAYSCALE)
        if img is not None:
            out.append(cv2.resize(img, window, interpolation=cv2.INTER_AREA))
    W, H = window
    return np.stack(out) if out else np.zeros((0, H, W), np.uint8)
