"""Seed 002's own metrics (thesis formulas 5-1 to 5-5) over a run, from the per-frame counts its
metrics stage logs against the truth: TDR, FPR, ATF, AFF, AFV and precision."""

from __future__ import annotations

import numpy as np

from replay.signals import RunData
from stages.cascade.metrics import DetectionMetrics


def stage_metrics(run: RunData, variant: str) -> dict[str, float | None]:
    prefix = f"/{variant}/metrics"
    if not run.has_entity(f"{prefix}/true"):
        return {}
    true, false, missed = (run.scalars(f"{prefix}/{k}") for k in ("true", "false", "missed"))
    scored = np.isfinite(true) & np.isfinite(false) & np.isfinite(missed)
    if not scored.any():
        return {}
    t, f, m = (int(x[scored].sum()) for x in (true, false, missed))
    metrics = DetectionMetrics(int(scored.sum()), t + m, t, f).as_dict()
    return {k: _finite(metrics[k]) for k in ("TDR", "FPR", "ATF", "AFF", "AFV")}


def _finite(value: float | None) -> float | None:
    return float(value) if value is not None and np.isfinite(value) else None
