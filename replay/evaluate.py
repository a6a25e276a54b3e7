"""``replay eval``: score runs (or recordings, run first) with every stage's metric, against the
synthetic truth built into a drive or against labels for real clips; per-clip rows and totals.
"""

from __future__ import annotations

import csv
import json
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from replay.errors import InputError
from replay.labels import Labels
from replay.markers import RunScore, format_table, rows, score_run
from replay.scoring import ScoringParams
from replay.signals import RunData, read_run


@dataclass
class Evaluation:
    runs: list[tuple[RunData, RunScore]]
    table: list[dict[str, object]]  # one row per clip and variant

    def totals(self) -> list[dict[str, object]]:
        return totals(self.table)


def run_into_rrd(recording: Path, variants: list[str], output: Path, camera: Path | None = None) -> Path:
    """Replay a recording into ``output`` (how ``replay eval`` scores a recording it is given)."""
    from replay.readers import open_recording
    from replay.runner import run_recording
    from replay.variants import load_variant

    loaded = [load_variant(v) for v in variants]
    run_recording(open_recording(recording, camera), loaded, output)
    return output


def evaluate(
    inputs: list[Path],
    labels: Labels | None = None,
    variants: list[str] | None = None,
    params: ScoringParams | None = None,
    workdir: Path | None = None,
    on_run: Callable[[Path], None] | None = None,
) -> Evaluation:
    """Score every input: .rrd files as they are, recordings after running ``variants`` on them."""
    labels = labels or Labels()
    params = params or ScoringParams()
    table: list[dict[str, object]] = []
    runs = []
    with tempfile.TemporaryDirectory(prefix="replay-eval-") as tmp:
        for path in inputs:
            if on_run is not None:
                on_run(path)
            if path.suffix == ".rrd":
                rrd = path
            else:
                rrd = (workdir or Path(tmp)) / f"{path.stem}.rrd"
                rrd.parent.mkdir(parents=True, exist_ok=True)
                run_into_rrd(path, variants or ["original", "improved"], rrd)
            run = read_run(rrd)
            clip = run.manifest.recording_name
            score = score_run(
                run,
                collision_frame=labels.collision_for(clip),
                truth_boxes=labels.boxes.get(clip),
                params=params,
            )
            clip_rows = rows(score)
            if clip in labels.lanes:
                for row in clip_rows:
                    row["lanes_tusimple_labels"] = _labelled_lanes(run, str(row["variant"]), labels, clip)
            table += clip_rows
            runs.append((run, score))
    return Evaluation(runs, table)


def _labelled_lanes(run: RunData, variant: str, labels: Labels, clip: str) -> float | None:
    from replay.stacks.blindspot.scoring import _strips
    from stages.blindspot.lane_accuracy import sample_polyline_at_rows, tusimple_accuracy

    lines = _strips(run, f"/{variant}/lanes/lines")
    if not lines:
        return None
    width = int(run.manifest.extra.get("width", 1280))
    scores = []
    for label in labels.lanes[clip]:
        preds = [sample_polyline_at_rows(p, label.rows) for p in lines.get(label.frame, [])]
        accuracy = tusimple_accuracy(preds, label.lanes, label.rows, label.width or width).accuracy
        if np.isfinite(accuracy):
            scores.append(accuracy)
    return round(float(np.mean(scores)), 4) if scores else None


def totals(table: list[dict[str, object]]) -> list[dict[str, object]]:
    """Per variant over all clips: alarmed in time, late, early, missed, false alarms, lead time."""
    out = []
    for variant in dict.fromkeys(str(r["variant"]) for r in table):
        mine = [r for r in table if r["variant"] == variant]
        crash = [r for r in mine if r.get("collision_frame") is not None]
        safe = [r for r in mine if "false_alarms" in r and r.get("collision_frame") is None]
        leads = [float(r["lead_time_s"]) for r in crash if r.get("lead_time_s") is not None]
        row: dict[str, object] = {"variant": variant, "clips": len(mine)}
        if crash:
            row.update(
                crash_clips=len(crash),
                in_time=sum(int(r.get("in_time", 0)) for r in crash),
                late=sum(int(r.get("late", 0)) for r in crash),
                early_clips=sum(1 for r in crash if int(r.get("early", 0)) > 0),
                missed=sum(int(r.get("missed", 0)) for r in crash),
                lead_time_median_s=round(float(np.median(leads)), 3) if leads else None,
            )
        if safe:
            row.update(
                safe_clips=len(safe),
                false_alarm_clips=sum(1 for r in safe if int(r["false_alarms"]) > 0),  # type: ignore[call-overload]
                false_alarms=sum(int(r["false_alarms"]) for r in safe),  # type: ignore[call-overload]
            )
        for key in ("true_detections", "false_detections", "missed_detections"):
            values = [int(r[key]) for r in mine if r.get(key) is not None]  # type: ignore[call-overload]
            if values:
                row[key] = sum(values)
        if "true_detections" in row:
            tp, fp, fn = (int(row[k]) for k in ("true_detections", "false_detections", "missed_detections"))  # type: ignore[call-overload]
            row["precision"] = round(tp / (tp + fp), 4) if tp + fp else None
            row["recall"] = round(tp / (tp + fn), 4) if tp + fn else None
        out.append(row)
    return out


def print_tables(evaluation: Evaluation) -> str:
    """One table per variant (its clips as rows), then the totals."""
    parts = []
    for variant in dict.fromkeys(str(r["variant"]) for r in evaluation.table):
        mine = [
            {k: v for k, v in r.items() if k != "variant"}
            for r in evaluation.table
            if r["variant"] == variant
        ]
        parts += [f"== {variant}", format_table(mine), ""]
    if len(evaluation.runs) > 1 or any("collision_frame" in r for r in evaluation.table):
        parts += ["== totals", format_table(evaluation.totals())]
    return "\n".join(parts)


def write_csv(table: list[dict[str, object]], path: Path) -> None:
    columns: list[str] = []
    for row in table:
        columns += [k for k in row if k not in columns]
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        writer.writerows(table)


def write_json(evaluation: Evaluation, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"clips": evaluation.table, "totals": evaluation.totals()}, indent=2))


def write_plots(evaluation: Evaluation, directory: Path) -> list[Path]:
    """Per run: the alarm timeline against the truth, TTC against the truth, LGMD potential with its
    threshold (each where the run has it). PNGs named <recording>_<plot>.png."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise InputError(directory, "--plot needs matplotlib (pip install matplotlib)") from None
    from replay.stacks import get_stack

    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for run, score in evaluation.runs:
        name = run.manifest.recording_name
        t = run.times_s
        fig, ax = plt.subplots(figsize=(9, 3.2))
        for info in run.variants:
            scoring = get_stack(info.stack).scoring
            if scoring.warning is None:
                continue
            ax.step(
                t, run.scalars(f"/{info.name}/{scoring.warning}"), where="post", label=f"{info.name} level"
            )
            if scoring.true_level is not None and run.has_entity(f"/{info.name}/{scoring.true_level}"):
                ax.step(
                    t,
                    run.scalars(f"/{info.name}/{scoring.true_level}"),
                    "k--",
                    where="post",
                    label="true level",
                )
        if score.collision_frame is not None:
            tc = float(np.interp(score.collision_frame, run.frames, t))
            params = ScoringParams()
            ax.axvspan(
                tc - params.before_s,
                tc + params.after_s,
                color="tab:green",
                alpha=0.12,
                label="in-time window",
            )
            ax.axvline(tc, color="red", label="collision")
        path = directory / f"{name}_alarms.png"
        written.append(_save(fig, ax, "warning level", f"{name}: alarms against the truth", path, plt))
        ttc = [i for i in run.variants if run.has_entity(f"/{i.name}/collision/ttc")]
        if ttc:
            fig, ax = plt.subplots(figsize=(9, 3.2))
            for info in ttc:
                ax.plot(t, run.scalars(f"/{info.name}/collision/ttc"), label=f"{info.name} t_C")
            for track in _truth_tracks(run, "ttc"):
                ax.plot(t, run.scalars(f"/ground_truth/ttc/{track}"), "k:", label=f"true TTC #{track}")
            ax.set_ylim(0, 10)
            path = directory / f"{name}_ttc.png"
            written.append(
                _save(fig, ax, "TTC (s)", f"{name}: TTC against the truth", path, plt, "upper right")
            )
        lgmd = [i for i in run.variants if run.has_entity(f"/{i.name}/lgmd/membrane_potential")]
        if lgmd:
            fig, ax = plt.subplots(figsize=(9, 3.2))
            for info in lgmd:
                line = ax.plot(
                    t, run.scalars(f"/{info.name}/lgmd/membrane_potential"), label=f"{info.name} Y_lob"
                )
                ax.plot(
                    t,
                    run.scalars(f"/{info.name}/lgmd/threshold"),
                    "--",
                    color=line[0].get_color(),
                    label=f"{info.name} T_sp",
                )
            if score.collision_frame is not None:
                ax.axvline(
                    float(np.interp(score.collision_frame, run.frames, t)), color="red", label="collision"
                )
            path = directory / f"{name}_lgmd.png"
            title = f"{name}: LGMD membrane potential and threshold"
            written.append(_save(fig, ax, "membrane potential", title, path, plt))
    return written


def _truth_tracks(run: RunData, kind: str) -> list[str]:
    frame = run.store.reader(index="frame", contents=[f"/ground_truth/{kind}/**"]).to_pandas()
    prefix = f"/ground_truth/{kind}/"
    return sorted({c[len(prefix) :].split(":")[0] for c in frame.columns if c.startswith(prefix)})


def _save(
    fig: object, ax: object, ylabel: str, title: str, path: Path, plt: object, legend: str = "upper left"
) -> Path:
    """Label a plot over time, give it its legend, and write it."""
    ax.set_xlabel("time (s)")  # type: ignore[attr-defined]
    ax.set_ylabel(ylabel)  # type: ignore[attr-defined]
    ax.set_title(title)  # type: ignore[attr-defined]
    ax.legend(loc=legend, fontsize=8)  # type: ignore[attr-defined]
    fig.tight_layout()  # type: ignore[attr-defined]
    fig.savefig(path, dpi=100)  # type: ignore[attr-defined]
    plt.close(fig)  # type: ignore[attr-defined]
    return path
