"""Seed 001's own stage metrics against a synthetic drive's truth (read back from the .rrd).

Lanes are scored by the TuSimple rule against the true boundaries; the truth draws every boundary
in view, the stack tracks four (the ego lane's and the adjacent ones), so the truth is narrowed to
the two nearest the image centre on each side at the bottom of the image.
"""

from __future__ import annotations

import numpy as np

from replay.signals import RunData
from stages.blindspot.lane_accuracy import sample_polyline_at_rows, tusimple_accuracy


def _strips(run: RunData, entity: str) -> dict[int, list[np.ndarray]]:
    frame = run.store.reader(index="frame", contents=[entity]).to_pandas()
    column = f"{entity}:LineStrips2D:strips"
    out: dict[int, list[np.ndarray]] = {}
    if column not in frame.columns:
        return out
    for f, cell in zip(frame["frame"], frame[column], strict=True):
        if cell is None or isinstance(cell, float):
            continue
        out[int(f)] = [np.stack(list(s)).astype(np.float64) for s in cell if len(s)]
    return out


def nearest_boundaries(lanes: list[np.ndarray], width: float) -> list[np.ndarray]:
    """The two boundaries nearest the image centre on each side, by their x at their lowest point."""
    if not lanes:
        return []
    centre = width / 2.0
    bottoms = [lane[np.argmax(lane[:, 1]), 0] - centre for lane in lanes]
    left = sorted((b, i) for i, b in enumerate(bottoms) if b < 0)[-2:]
    right = sorted((b, i) for i, b in enumerate(bottoms) if b >= 0)[:2]
    return [lanes[i] for _, i in left + right]


def lane_accuracy(
    predicted: dict[int, list[np.ndarray]],
    truth: dict[int, list[np.ndarray]],
    width: float,
    rows: np.ndarray | None = None,
) -> float | None:
    """Mean TuSimple accuracy over the frames with true lanes (rows: every 10 px of the truth)."""
    scores = []
    for frame, lanes in truth.items():
        if not lanes:
            continue
        h = rows
        if h is None:
            top = min(lane[:, 1].min() for lane in lanes)
            bottom = max(lane[:, 1].max() for lane in lanes)
            h = np.arange(bottom, top, -10.0)[::-1]
        gts = [sample_polyline_at_rows(lane, h) for lane in lanes]
        preds = [sample_polyline_at_rows(p, h) for p in predicted.get(frame, [])]
        accuracy = tusimple_accuracy(preds, gts, h, int(width)).accuracy
        if np.isfinite(accuracy):
            scores.append(accuracy)
    return float(np.mean(scores)) if scores else None


def stage_metrics(run: RunData, variant: str) -> dict[str, float | None]:
    """TuSimple lane accuracy, pitch RMS error (deg) and W_C agreement with the true level."""
    out: dict[str, float | None] = {}
    prefix = f"/{variant}"
    width = float(run.manifest.extra.get("width", 0)) or None
    if run.manifest.has_ground_truth and width and run.has_entity(f"{prefix}/lanes/lines"):
        truth = {
            f: nearest_boundaries(lanes, width) for f, lanes in _strips(run, "/ground_truth/lanes").items()
        }
        out["lanes_tusimple"] = lane_accuracy(_strips(run, f"{prefix}/lanes/lines"), truth, width)
    if run.manifest.has_ground_truth and run.has_entity(f"{prefix}/vanishing/pitch_deg"):
        pitch = run.scalars(f"{prefix}/vanishing/pitch_deg")
        truth_pitch = run.scalars("/ground_truth/pitch_deg")
        ok = np.isfinite(pitch) & np.isfinite(truth_pitch)
        out["pitch_rms_deg"] = (
            float(np.sqrt(np.mean((pitch[ok] - truth_pitch[ok]) ** 2))) if ok.any() else None
        )
    return out
