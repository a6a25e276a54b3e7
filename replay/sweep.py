"""``replay sweep``: a grid of one variant's parameters over recordings, ranked by an eval metric.

Each grid point is the variant with ``stage.param`` values replaced (checked by the pipeline
before anything runs), replayed over every recording into a temporary .rrd and scored by the same
code as ``replay eval``. Runs go to a pool of processes, one per core by default ("spawn": a
forked child breaks Rerun's recording streams).
"""

from __future__ import annotations

import dataclasses
import itertools
import multiprocessing
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

from replay.errors import InputError
from replay.variants import Variant

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

# Metrics where less is better; every other metric ranks highest first.
LOWER_IS_BETTER = ("missed", "false", "late", "early", "error", "rms", "disagree")


def parse_setting(text: str, source: Path) -> tuple[str, str, list[Any]]:
    """``stage.param=v1,v2,...`` -> (stage, param, values); values are TOML (numbers, true, "x")."""
    key, sep, values = text.partition("=")
    stage, dot, param = key.strip().partition(".")
    if not sep or not dot or not stage or not param or not values.strip():
        raise InputError(source, f"--set needs stage.param=v1,v2,...; got {text!r}")
    parsed = []
    for raw in values.split(","):
        try:
            parsed.append(tomllib.loads(f"v = {raw.strip()}")["v"])
        except tomllib.TOMLDecodeError:
            parsed.append(raw.strip())  # a bare word: a string
    return stage, param, parsed


def grid(
    variant: Variant, settings: list[tuple[str, str, list[Any]]]
) -> list[tuple[dict[str, Any], Variant]]:
    """Every combination of the settings, as (the values set, the variant with them)."""
    stages = dict(variant.stages)
    for stage, _, _ in settings:
        if stage not in stages:
            raise InputError(variant.source, f"--set names stage [{stage}], which the variant does not have")
    points = []
    for combo in itertools.product(*[values for _, _, values in settings]):
        point = {f"{s}.{p}": v for (s, p, _), v in zip(settings, combo, strict=True)}
        new_stages = []
        for stage, values in variant.stages:
            values = dict(values)
            for (s, p, _), v in zip(settings, combo, strict=True):
                if s == stage:
                    values[p] = v
            new_stages.append((stage, values))
        points.append((point, dataclasses.replace(variant, stages=tuple(new_stages))))
    return points


def _run_point(
    job: tuple[int, dict[str, Any], Variant, Path, str, tuple[int, int | None]],
) -> list[dict[str, object]]:
    """One grid point on one recording (runs in a worker process)."""
    index, point, variant, recording_path, tmp, (start, stop) = job
    from replay.markers import rows, score_run
    from replay.readers import open_recording
    from replay.runner import run_recording
    from replay.signals import read_run

    output = Path(tmp) / f"point{index}_{recording_path.stem}.rrd"
    run_recording(open_recording(recording_path), [variant], output, start=start, stop=stop)
    result = []
    for row in rows(score_run(read_run(output))):
        result.append({"point": index, **point, **row})
    output.unlink(missing_ok=True)
    return result


def aggregate(table: list[dict[str, object]], keys: list[str]) -> list[dict[str, object]]:
    """One row per grid point over its recordings: counts summed, other numbers averaged."""
    out = []
    for point in dict.fromkeys(int(r["point"]) for r in table):  # type: ignore[call-overload]
        mine = [r for r in table if r["point"] == point]
        row: dict[str, object] = {k: mine[0][k] for k in keys}
        row["recordings"] = len(mine)
        skip = (*keys, "point", "recording", "variant", "stack", "collision_frame", "first_alarm_frame")
        numeric = [k for k in mine[0] if k not in skip]
        for k in numeric:
            values = [r.get(k) for r in mine if isinstance(r.get(k), int | float)]
            if not values:
                continue
            counts = all(isinstance(v, int) for v in values)
            row[k] = sum(values) if counts else round(sum(values) / len(values), 4)  # type: ignore[arg-type]
        out.append(row)
    return out


def rank(table: list[dict[str, object]], metric: str) -> list[dict[str, object]]:
    if not any(metric in r for r in table):
        known = sorted({k for r in table for k in r if isinstance(r[k], int | float)})
        raise InputError(Path(metric), f"no such metric in the results; known: {', '.join(known)}")
    lower = any(word in metric for word in LOWER_IS_BETTER)

    def key(row: dict[str, object]) -> tuple[int, float]:
        value = row.get(metric)
        if not isinstance(value, int | float):
            return (1, 0.0)
        return (0, float(value) if lower else -float(value))

    return sorted(table, key=key)


def sweep(
    recordings: list[Path],
    variant: Variant,
    settings: list[tuple[str, str, list[Any]]],
    workers: int | None = None,
    frames: tuple[int, int | None] = (0, None),
) -> tuple[list[dict[str, object]], list[str]]:
    """Run the grid on frames A:B of each recording; returns the rows and the setting columns."""
    from replay.pipeline import Pipeline

    points = grid(variant, settings)
    for _, v in points:
        Pipeline(v)  # a bad value fails here, before any run
    keys = [f"{s}.{p}" for s, p, _ in settings]
    workers = workers or min(os.cpu_count() or 1, len(points) * len(recordings))
    with tempfile.TemporaryDirectory(prefix="replay-sweep-") as tmp:
        jobs = [(i, point, v, r, tmp, frames) for i, (point, v) in enumerate(points) for r in recordings]
        if workers <= 1:
            results = [_run_point(job) for job in jobs]
        else:
            with multiprocessing.get_context("spawn").Pool(workers) as pool:
                results = pool.map(_run_point, jobs)
    return [row for rows_ in results for row in rows_], keys
