"""Seed 000 over many clips without writing an .rrd: its warnings scored, and why each threat
raised nothing (the failure analysis of issue 31).

``replay eval`` is the tables' source: it runs every stage with its logging into an .rrd and scores
what was logged. This module runs the same ``Pipeline`` with no logging (a quarter of the time),
scores the levels with the same ``replay.scoring`` functions, and keeps per frame the threat the
variant came closest to warning on: for a user, the answer to "why did it stay silent here".
"""

from __future__ import annotations

import multiprocessing
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from replay.labels import load_labels
from replay.pipeline import Pipeline
from replay.readers import open_recording
from replay.scoring import AlarmScore, ScoringParams, score_collision
from replay.variants import load_variant
from stages.looming.proposals import DETECTION_ID_OFFSET
from stages.looming.warning import TEST_ORDER, CollisionWarning, TargetAssessment


@dataclass(frozen=True)
class FrameRecord:
    frame: int
    time_s: float
    level: int
    threat: str  # the rule that found the closest threat dangerous, else the test it failed, or "none"
    ttc_s: float | None  # the in-path TTC the warning stage reports (None: nothing closing)


@dataclass
class ClipProbe:
    clip: str
    collision_frame: int | None
    fps: float
    records: list[FrameRecord] = field(default_factory=list)
    score: AlarmScore | None = None

    def window(self, params: ScoringParams | None = None) -> list[FrameRecord]:
        """The frames of the scoring window: 3.5 s before the collision to 1 s after."""
        params = params or ScoringParams()
        if self.collision_frame is None:
            return self.records
        t_hit = next((r.time_s for r in self.records if r.frame == self.collision_frame), None)
        if t_hit is None:
            t_hit = self.records[-1].time_s
        return [r for r in self.records if t_hit - params.before_s <= r.time_s <= t_hit + params.after_s]

    def losses(self) -> Counter[str]:
        """In the window, how often each test was the furthest the closest threat got."""
        return Counter(r.threat for r in self.window() if r.level < 2)


def _progress(target: TargetAssessment, ttc_rule: bool) -> int:
    """How far a target got through its rule's tests (``TEST_ORDER``): a dangerous one furthest."""
    if target.reason is not None:
        return 100
    rule = "ttc" if ttc_rule else ("scale" if target.track_id >= DETECTION_ID_OFFSET else "motion")
    order = TEST_ORDER[rule]
    return order.index(target.failed) if target.failed in order else -1


def closest_threat(warning: CollisionWarning) -> str:
    """The rule or failed test of the target that got furthest (ties: the larger box)."""
    if not warning.targets:
        return "none"
    ttc_rule = warning.ttc_threshold_s is not None
    best = max(
        warning.targets,
        key=lambda t: (_progress(t, ttc_rule), (t.box[2] - t.box[0]) * (t.box[3] - t.box[1])),
    )
    return best.reason or best.failed or "none"


def probe_clip(clip: Path, variant: str, labels: list[Path]) -> ClipProbe:
    """``variant`` (a bundled name or a TOML path) over ``clip``, every frame recorded."""
    recording = open_recording(clip)
    collision = load_labels(labels).collision_for(recording.name) if labels else "truth"
    pipeline = Pipeline(load_variant(variant), recording.camera)
    probe = ClipProbe(str(clip), None, recording.fps)
    truth_collision = None
    for frame in recording.frames():
        results = pipeline.process(frame)
        warning = results["collision_warning"]
        if frame.ground_truth is not None:
            truth_collision = frame.ground_truth.collision_frame
        probe.records.append(
            FrameRecord(
                frame.index, frame.timestamp_ns * 1e-9, warning.level, closest_threat(warning), warning.ttc_s
            )
        )
    probe.collision_frame = truth_collision if collision == "truth" else collision
    frames = np.array([r.frame for r in probe.records])
    times = np.array([r.time_s for r in probe.records])
    alarm = np.array([r.level >= 2 for r in probe.records])
    probe.score = score_collision(frames, times, alarm, probe.collision_frame)
    return probe


def _probe(job: tuple[Path, str, list[Path]]) -> ClipProbe:
    return probe_clip(*job)


def probe_clips(clips: list[Path], variant: str, labels: list[Path], workers: int = 2) -> list[ClipProbe]:
    """``probe_clip`` over ``clips``, ``workers`` at a time, in the clips' order."""
    jobs = [(clip, variant, labels) for clip in clips]
    if workers <= 1:
        return [_probe(job) for job in jobs]
    with multiprocessing.get_context("spawn").Pool(workers) as pool:
        return pool.map(_probe, jobs, chunksize=1)


def outcome(probe: ClipProbe) -> str:
    """ "in time, 2.10 s", "late, 0.70 s", "missed", "silent" or "N false alarms" (plus early ones)."""
    s = probe.score
    assert s is not None
    if s.collision_frame is None:
        return "silent" if not s.false_alarms else f"{s.false_alarms} false alarm(s), {s.alarm_frames} frames"
    text = "missed" if s.missed else f"{'late' if s.late else 'in time'}, {s.lead_time_s:.2f} s"
    return text + (f" (early alarm at {s.early_frames[0]})" if s.early_frames else "")


def summary(probes: list[ClipProbe]) -> dict[str, object]:
    """The counts a table reports: in time, late, early, missed, median lead, safe drives silent."""
    crashes = [p for p in probes if p.collision_frame is not None]
    safe = [p for p in probes if p.collision_frame is None]
    leads = [p.score.lead_time_s for p in crashes if p.score and p.score.in_time]
    return {
        "crashes": len(crashes),
        "in_time": sum(1 for p in crashes if p.score and p.score.in_time),
        "late": sum(1 for p in crashes if p.score and p.score.late),
        "early": sum(1 for p in crashes if p.score and p.score.early_frames),
        "missed": sum(1 for p in crashes if p.score and p.score.missed),
        "median_lead_s": float(np.median(leads)) if leads else None,
        "safe": len(safe),
        "safe_silent": sum(1 for p in safe if p.score and not p.score.false_alarms),
    }
