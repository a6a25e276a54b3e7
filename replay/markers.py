"""Scoring a whole run: every variant's alarms and detections against the truth, each stage's own
metric, and where the variants of one stack disagree. One ``RunScore`` feeds the markers logged
into the recording, the run summary, ``replay eval`` and ``replay sweep``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from replay.scoring import (
    AlarmScore,
    DetectionScore,
    Disagreement,
    ScoringParams,
    disagreements,
    score_collision,
    score_detections,
    score_levels,
)
from replay.signals import RunData
from replay.stacks import get_stack

UNSCORED = "no truth"


@dataclass(frozen=True)
class VariantScore:
    name: str
    stack: str
    alarm: np.ndarray | None  # per frame, True where the variant alarms
    alarms: AlarmScore | None  # None: no warning output, or nothing to score it against
    detections: DetectionScore | None
    metrics: dict[str, float | None] = field(default_factory=dict)


@dataclass(frozen=True)
class RunScore:
    recording: str
    frames: np.ndarray
    times_s: np.ndarray
    collision_frame: int | None
    scored: bool  # truth or labels were there to score against
    variants: list[VariantScore]
    disagreements: list[Disagreement]


def score_run(
    run: RunData,
    *,
    collision_frame: int | None | str = "truth",
    truth_boxes: dict[int, np.ndarray] | None = None,
    params: ScoringParams | None = None,
) -> RunScore:
    """Score ``run``. ``collision_frame`` from labels overrides the drive's own truth ("truth":
    use the drive's; None: the drive has no collision); ``truth_boxes`` likewise (e.g. MOT labels)."""
    params = params or ScoringParams()
    labelled = collision_frame != "truth"
    collision = run.collision_frame if not labelled else collision_frame
    scored = run.manifest.has_ground_truth or labelled
    boxes = truth_boxes if truth_boxes is not None else run.truth_boxes
    variants = []
    by_stack: dict[str, dict[str, np.ndarray]] = {}
    for info in run.variants:
        scoring = get_stack(info.stack).scoring
        alarm = alarms = detections = None
        if scoring.warning is not None and info.stages and scoring.warning.split("/")[0] in info.stages:
            levels = run.scalars(f"/{info.name}/{scoring.warning}")
            alarm = np.nan_to_num(levels, nan=0.0) >= scoring.alarm_level
            by_stack.setdefault(info.stack, {})[info.name] = alarm
            if scored:
                true_levels = (
                    run.scalars(f"/{info.name}/{scoring.true_level}")
                    if scoring.true_level is not None and not labelled
                    else None
                )
                if true_levels is not None and np.isfinite(true_levels).any():
                    true_alarm = np.nan_to_num(true_levels, nan=0.0) >= scoring.alarm_level
                    alarms = score_levels(run.frames, alarm, true_alarm, params)
                else:
                    alarms = score_collision(
                        run.frames,
                        run.times_s,
                        alarm,
                        collision if isinstance(collision, int) else None,
                        params,
                    )
        if (
            scoring.detections is not None
            and boxes is not None
            and scoring.detections.split("/")[0] in info.stages
        ):
            found = run.boxes(f"/{info.name}/{scoring.detections}")
            detections = score_detections(found, boxes, run.frames.tolist(), params)
        metrics = scoring.stage_metrics(run, info.name) if scoring.stage_metrics is not None else {}
        variants.append(VariantScore(info.name, info.stack, alarm, alarms, detections, metrics))
    pairs = [d for members in by_stack.values() for d in disagreements(run.frames, members)]
    return RunScore(
        run.manifest.recording_name,
        run.frames,
        run.times_s,
        collision if isinstance(collision, int) else None,
        scored,
        variants,
        pairs,
    )


def variant_row(score: VariantScore, run: RunScore) -> dict[str, object]:
    """The numbers of one variant as a flat row (for tables, CSV, JSON and sweeps)."""
    row: dict[str, object] = {"recording": run.recording, "variant": score.name, "stack": score.stack}
    a = score.alarms
    if score.alarm is not None:
        row["alarm_frames"] = int(score.alarm.sum())
    if a is not None:
        if a.agreement is not None:  # frame-level truth
            row.update(
                false_alarms=a.false_alarms,
                missed=len(a.missed_frames),
                late=len(a.late_frames),
                agreement=round(a.agreement, 4),
            )
        elif a.collision_frame is not None:
            row.update(
                collision_frame=a.collision_frame,
                in_time=int(a.in_time),
                late=int(a.late),
                early=len(a.early_frames),
                missed=int(a.missed),
                lead_time_s=None if a.lead_time_s is None else round(a.lead_time_s, 3),
                first_alarm_frame=a.first_alarm_frame,
            )
        else:
            row.update(false_alarms=a.false_alarms)
    d = score.detections
    if d is not None:
        row.update(
            true_detections=d.true_positives,
            false_detections=d.false_positives,
            missed_detections=d.missed,
            precision=None if d.precision is None else round(d.precision, 4),
            recall=None if d.recall is None else round(d.recall, 4),
        )
    for name, value in score.metrics.items():
        row[name] = None if value is None else round(float(value), 4)
    disagree = sum(len(x.frames) for x in run.disagreements if score.name in x.variants)
    if any(score.name in x.variants for x in run.disagreements):
        row["disagree_frames"] = disagree
    return row


def rows(run: RunScore) -> list[dict[str, object]]:
    return [variant_row(v, run) for v in run.variants]


def format_table(table: list[dict[str, object]], markdown: bool = False) -> str:
    """Rows as an aligned text table (or a markdown one), columns in first-seen order."""
    if not table:
        return "(nothing to score)"
    columns: list[str] = []
    for row in table:
        columns += [k for k in row if k not in columns]
    cells = [[_cell(row.get(c)) for c in columns] for row in table]
    if markdown:
        lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
        lines += ["| " + " | ".join(r) + " |" for r in cells]
        return "\n".join(lines)
    widths = [max(len(c), *(len(r[i]) for r in cells)) for i, c in enumerate(columns)]
    lines = ["  ".join(c.ljust(w) for c, w in zip(columns, widths, strict=True))]
    lines += ["  ".join(v.ljust(w) for v, w in zip(r, widths, strict=True)) for r in cells]
    return "\n".join(lines)


def _cell(value: object) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.3f}".rstrip("0").rstrip(".") if value == value else "nan"
    return str(value)


def summary_markdown(run: RunScore) -> str:
    """The run's markers as a markdown document: the table, then where each marker sits."""
    lines = [f"# Markers: {run.recording}", ""]
    if not run.scored:
        lines += ["No ground truth or labels: alarms are not scored, only the variants compared.", ""]
    elif run.collision_frame is not None:
        lines += [f"True collision at frame {run.collision_frame}.", ""]
    lines += [format_table(rows(run), markdown=True), ""]
    for line in marker_lines(run):
        lines.append(f"- frame {line[0]}: {line[1]}")
    return "\n".join(lines)


def marker_lines(run: RunScore) -> list[tuple[int, str, str]]:
    """(frame, text, level) of every marker, in frame order: what the text log shows."""
    out: list[tuple[int, str, str]] = []
    for v in run.variants:
        a = v.alarms
        if a is not None:
            for f in a.false_alarm_frames:
                out.append((f, f"{v.name}: false alarm", "ERROR"))
            for f in a.missed_frames:
                out.append((f, f"{v.name}: missed alarm", "ERROR"))
            for f in a.early_frames:
                out.append((f, f"{v.name}: early alarm (more than the window before the collision)", "WARN"))
            if a.in_time and a.first_alarm_frame is not None:
                kind = "late alarm" if a.late else "alarm in time"
                level = "WARN" if a.late else "INFO"
                out.append((a.first_alarm_frame, f"{v.name}: {kind}, lead time {a.lead_time_s:.2f} s", level))
            elif a.agreement is not None:
                for f in a.late_frames:
                    out.append((f, f"{v.name}: late alarm", "WARN"))
    for d in run.disagreements:
        a_name, b_name = d.variants
        alarm = {v.name: v.alarm for v in run.variants}
        index = {int(f): i for i, f in enumerate(run.frames)}
        for start, stop in d.ranges:
            i = index[start]
            who = a_name if alarm[a_name][i] else b_name
            out.append(
                (
                    start,
                    f"{a_name} and {b_name} disagree on frames {start}-{stop - 1}: only {who} alarms",
                    "WARN",
                )
            )
    return sorted(out, key=lambda x: (x[0], x[1]))
