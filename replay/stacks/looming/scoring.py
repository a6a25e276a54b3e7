"""Seed 000's own stage metrics against a synthetic drive's truth (read back from the .rrd)."""

from __future__ import annotations

import numpy as np

from replay.signals import RunData


def stage_metrics(run: RunData, variant: str) -> dict[str, float | None]:
    """Global motion error against the true shake (median and 95th percentile, px per frame),
    stabilisation PSNR to the previous frame (mean, dB), LGMD spike frames, and the share of
    frames on which the road-plane warp cancelled the road (``road_plane`` variants): where it
    did not, the foreground is a plain difference and the targets are whole moving scenes."""
    out: dict[str, float | None] = {}
    prefix = f"/{variant}"
    if run.manifest.has_ground_truth and run.has_entity(f"{prefix}/global_motion/vector/dx"):
        errors = []
        for axis in ("dx", "dy"):
            estimate = run.scalars(f"{prefix}/global_motion/vector/{axis}")
            truth = run.scalars(f"/ground_truth/shake_motion/{axis}")
            ok = np.isfinite(estimate) & np.isfinite(truth)
            errors.append(np.abs(estimate[ok] - truth[ok]))
        error = np.hypot(*[e[: min(map(len, errors))] for e in errors])
        out["motion_error_median_px"] = float(np.median(error)) if error.size else None
        out["motion_error_p95_px"] = float(np.percentile(error, 95)) if error.size else None
    if run.has_entity(f"{prefix}/stabilization/psnr"):
        psnr = run.scalars(f"{prefix}/stabilization/psnr")
        psnr = psnr[np.isfinite(psnr)]
        out["psnr_db"] = float(psnr.mean()) if psnr.size else None
    if run.has_entity(f"{prefix}/foreground/road_cancelled"):
        cancelled = run.scalars(f"{prefix}/foreground/road_cancelled")
        cancelled = cancelled[np.isfinite(cancelled)]
        out["road_cancelled_share"] = float(cancelled.mean()) if cancelled.size else None
    if run.has_entity(f"{prefix}/lgmd/spike"):
        spikes = run.scalars(f"{prefix}/lgmd/spike")
        out["lgmd_spike_frames"] = float(np.nansum(spikes))
    return out
