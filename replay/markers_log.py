"""The markers of a run drawn into its recording, and the views that show them.

Entities: ``/markers/log`` (a text line per marker, at its frame: click one to jump there),
``/markers/summary`` (the table, markdown), ``/markers/disagreement/<a>-vs-<b>`` (1 on the frames
where two variants of one stack alarm differently, 0 elsewhere), ``/markers/<variant>/<kind>`` for
kind in false_alarm, missed_alarm, late_alarm, early_alarm (a point on each marked frame, at the
height 4, 3, 2, 1 so kinds never overlap), and ``/markers/<variant>/false_detections`` /
``missed_detections`` (counts per frame, where boxes have truth).
"""

from __future__ import annotations

import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from replay.markers import RunScore, marker_lines, summary_markdown

LOG = "/markers/log"
SUMMARY = "/markers/summary"
KIND_HEIGHT = {"false_alarm": 4.0, "missed_alarm": 3.0, "late_alarm": 2.0, "early_alarm": 1.0}
KIND_COLOUR = {
    "false_alarm": (255, 40, 40),
    "missed_alarm": (200, 0, 255),
    "late_alarm": (255, 160, 0),
    "early_alarm": (0, 200, 255),
}
LEVELS = {"INFO": rr.TextLogLevel.INFO, "WARN": rr.TextLogLevel.WARN, "ERROR": rr.TextLogLevel.ERROR}


def _columns(
    rec: rr.RecordingStream, path: str, frames: np.ndarray, time_ns: np.ndarray, values: np.ndarray
) -> None:
    if len(frames) == 0:
        return
    rec.send_columns(
        path,
        indexes=[
            rr.TimeColumn("frame", sequence=np.asarray(frames, np.int64)),
            rr.TimeColumn("time", timestamp=np.asarray(time_ns, np.int64).astype("datetime64[ns]")),
        ],
        columns=rr.Scalars.columns(scalars=np.asarray(values, np.float64)),
    )


def log_markers(rec: rr.RecordingStream, score: RunScore, time_ns: np.ndarray) -> None:
    """Log every marker of ``score`` (frames and their sensor times from the run itself)."""
    frames = np.asarray(score.frames, np.int64)
    time_ns = np.asarray(time_ns, np.int64)
    at = {int(f): i for i, f in enumerate(frames)}

    def times_of(marked: list[int]) -> tuple[np.ndarray, np.ndarray]:
        marked = [f for f in marked if f in at]
        return np.array(marked, np.int64), time_ns[[at[f] for f in marked]]

    for d in score.disagreements:
        path = f"/markers/disagreement/{d.variants[0]}-vs-{d.variants[1]}"
        rec.log(
            path,
            rr.SeriesLines(names=f"{d.variants[0]} vs {d.variants[1]} disagree", widths=2.0),
            static=True,
        )
        differ = np.isin(frames, np.array(d.frames, np.int64)).astype(np.float64)
        _columns(rec, path, frames, time_ns, differ)
    for v in score.variants:
        if v.alarms is not None:
            a = v.alarms
            kinds = {
                "false_alarm": list(a.false_alarm_frames),
                "missed_alarm": list(a.missed_frames),
                "late_alarm": list(a.late_frames),
                "early_alarm": list(a.early_frames),
            }
            for kind, marked in kinds.items():
                path = f"/markers/{v.name}/{kind}"
                rec.log(
                    path,
                    rr.SeriesPoints(
                        names=f"{v.name} {kind.replace('_', ' ')}",
                        colors=KIND_COLOUR[kind],
                        markers="diamond",
                        marker_sizes=6.0,
                    ),
                    static=True,
                )
                f, t = times_of(marked)
                _columns(rec, path, f, t, np.full(len(f), KIND_HEIGHT[kind]))
        if v.detections is not None:
            d = v.detections
            f, t = times_of(list(d.frames))
            for kind, values in (
                ("false_detections", [p.false_positives for p in d.per_frame]),
                ("missed_detections", [p.missed for p in d.per_frame]),
            ):
                path = f"/markers/{v.name}/{kind}"
                rec.log(path, rr.SeriesLines(names=f"{v.name} {kind.replace('_', ' ')}"), static=True)
                _columns(rec, path, f, t, np.asarray(values, np.float64)[: len(f)])
    for frame, text, level in marker_lines(score):
        if frame not in at:
            continue
        rec.set_time("frame", sequence=frame)
        rec.set_time("time", timestamp=np.datetime64(int(time_ns[at[frame]]), "ns"))
        rec.log(LOG, rr.TextLog(f"frame {frame}: {text}", level=LEVELS[level]))
    rec.log(SUMMARY, rr.TextDocument(summary_markdown(score), media_type=rr.MediaType.MARKDOWN), static=True)


def marker_views(variants: list[str], with_detections: list[str]) -> list[rrb.View]:
    """The markers' views: alarm errors and disagreements, detection errors, the log."""
    views: list[rrb.View] = [
        rrb.TimeSeriesView(
            name="Markers: false 4, missed 3, late 2, early 1; disagreement 0/1",
            contents=["/markers/disagreement/**"]
            + [f"/markers/{v}/{kind}" for v in variants for kind in KIND_HEIGHT],
        )
    ]
    if with_detections:
        views.append(
            rrb.TimeSeriesView(
                name="Markers: false and missed detections per frame",
                contents=[
                    f"/markers/{v}/{k}"
                    for v in with_detections
                    for k in ("false_detections", "missed_detections")
                ],
            )
        )
    views.append(rrb.TextLogView(name="Markers log", contents=[LOG]))
    return views
