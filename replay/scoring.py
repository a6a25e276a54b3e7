"""Scoring a run against the truth: alarms, detections and where variants disagree.

Pure functions over per-frame signals (read from an .rrd by ``replay.signals``); the markers a run
logs (``replay.markers``), ``replay eval`` and ``replay sweep`` all use these, so the viewer, the
tables and the sweeps never disagree.

Definitions (the same for every stack):

* an **alarm** is a frame whose warning level is at or above the stack's ``alarm_level``;
* on a drive that ends in a collision at frame C, an alarm is **in time** when its first frame
  lies from ``before_s`` (3.5 s) before C to ``after_s`` (1 s) after it: the window of the seed-000
  issue, wide enough for labels made by eye (about +-0.5 s); the **lead time** is t(C) minus the
  time of that first alarm; it is **late** when the lead time is under ``late_lead_s`` (2.0 s, the
  lowest alert TTC of NHTSA's FCW confirmation test, 2.0-2.4 s); alarms that start before the
  window are **early**; no alarm in the window is **missed**;
* on a drive without a collision every alarm episode is a **false alarm**;
* where a stack logs a per-frame true level (seed 001's W_C from the scene's exact ranges), alarms
  are scored frame by frame instead: an alarm episode that starts where the truth is silent is a
  false alarm, a true episode the variant never alarms in is missed, and one it alarms in more
  than ``late_frames`` after the truth started is late;
* a **detection** is true when it overlaps a true box with IoU >= 0.5 (one to one, Hungarian; the
  PASCAL VOC / MOTChallenge criterion), false otherwise; a true box at least ``min_box_px`` tall
  that no detection matches is **missed** (smaller ones are beyond the detectors' minimum window,
  20 px in the Viola-Jones thesis, and are not counted either way).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class ScoringParams:
    before_s: float = 3.5  # an alarm up to this long before the collision is in time, s
    after_s: float = 1.0  # ... and up to this long after it (labels by eye are +-0.5 s), s
    late_lead_s: float = 2.0  # a lead time under this is late (NHTSA FCW: alert by TTC 2.0-2.4 s), s
    late_frames: int = 3  # frame-level scoring: an alarm this many frames after the truth is late
    min_iou: float = 0.5
    min_box_px: float = 20.0  # true boxes shorter than this are not counted as missed, px


def episodes(active: np.ndarray) -> list[tuple[int, int]]:
    """(start, stop) index ranges, stop exclusive, of the runs of True in a boolean array."""
    padded = np.concatenate([[False], np.asarray(active, bool), [False]])
    edges = np.flatnonzero(padded[1:] != padded[:-1])
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2], strict=True)]


@dataclass(frozen=True)
class AlarmScore:
    """One variant's alarms on one drive."""

    collision_frame: int | None  # None: a drive without a collision
    alarm_frames: int  # frames at or above the alarm level
    first_alarm_frame: int | None  # the first alarm in the window (collision drives)
    lead_time_s: float | None
    in_time: bool
    late: bool
    missed: bool
    early_frames: tuple[int, ...] = ()  # first frames of the alarm episodes before the window
    false_alarm_frames: tuple[int, ...] = ()  # first frames of false alarm episodes
    missed_frames: tuple[int, ...] = ()  # where a missed alarm is marked (collision or true episode)
    late_frames: tuple[int, ...] = ()  # where a late alarm is marked: its first alarm frame
    agreement: float | None = None  # frame-level scoring: share of frames alarm == truth

    @property
    def false_alarms(self) -> int:
        return len(self.false_alarm_frames)


def score_collision(
    frames: np.ndarray,
    times_s: np.ndarray,
    alarm: np.ndarray,
    collision_frame: int | None,
    params: ScoringParams = ScoringParams(),
) -> AlarmScore:
    """Alarms against one collision frame (or none), frames in order with their times in seconds."""
    frames = np.asarray(frames)
    alarm = np.asarray(alarm, bool)
    starts = [frames[a] for a, _ in episodes(alarm)]
    count = int(alarm.sum())
    if collision_frame is None:
        return AlarmScore(
            None, count, None, None, False, False, False, false_alarm_frames=tuple(int(f) for f in starts)
        )
    t_collision = _time_of(frames, times_s, collision_frame)
    t = np.asarray(times_s, np.float64)
    in_window = (
        alarm & (t >= t_collision - params.before_s - 1e-9) & (t <= t_collision + params.after_s + 1e-9)
    )
    early = [int(frames[a]) for a, _ in episodes(alarm) if t[a] < t_collision - params.before_s - 1e-9]
    if not in_window.any():
        return AlarmScore(
            collision_frame, count, None, None, False, False, True, tuple(early), (), (collision_frame,)
        )
    first = int(np.flatnonzero(in_window)[0])
    lead = float(t_collision - t[first])
    late = lead < params.late_lead_s
    return AlarmScore(
        collision_frame,
        count,
        int(frames[first]),
        lead,
        True,
        late,
        False,
        tuple(early),
        late_frames=(int(frames[first]),) if late else (),
    )


def score_levels(
    frames: np.ndarray, alarm: np.ndarray, true_alarm: np.ndarray, params: ScoringParams = ScoringParams()
) -> AlarmScore:
    """Alarms frame by frame against a true alarm series (same frames)."""
    frames = np.asarray(frames)
    alarm = np.asarray(alarm, bool)
    truth = np.asarray(true_alarm, bool)
    false_starts = [int(frames[a]) for a, b in episodes(alarm) if not truth[a]]
    missed, late = [], []
    for a, b in episodes(truth):
        hits = np.flatnonzero(alarm[a:b])
        if hits.size == 0:
            missed.append(int(frames[a]))
        elif hits[0] > params.late_frames:
            late.append(int(frames[a + hits[0]]))
    agreement = float(np.mean(alarm == truth)) if alarm.size else None
    return AlarmScore(
        None,
        int(alarm.sum()),
        None,
        None,
        False,
        bool(late),
        bool(missed),
        false_alarm_frames=tuple(false_starts),
        missed_frames=tuple(missed),
        late_frames=tuple(late),
        agreement=agreement,
    )


def _time_of(frames: np.ndarray, times_s: np.ndarray, frame: int) -> float:
    """The time of ``frame``, extrapolated at the median frame interval when it lies outside."""
    frames = np.asarray(frames, np.float64)
    times = np.asarray(times_s, np.float64)
    if frames.size == 1:
        return float(times[0])
    step = float(np.median(np.diff(times) / np.diff(frames)))
    if frame < frames[0]:
        return float(times[0] + (frame - frames[0]) * step)
    if frame > frames[-1]:
        return float(times[-1] + (frame - frames[-1]) * step)
    return float(np.interp(frame, frames, times))


def _iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU of every box in a (N, 4 xyxy) with every box in b (M, 4)."""
    x1 = np.maximum(a[:, None, 0], b[None, :, 0])
    y1 = np.maximum(a[:, None, 1], b[None, :, 1])
    x2 = np.minimum(a[:, None, 2], b[None, :, 2])
    y2 = np.minimum(a[:, None, 3], b[None, :, 3])
    inter = np.clip(x2 - x1, 0, None) * np.clip(y2 - y1, 0, None)
    area_a = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1])
    area_b = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    union = area_a[:, None] + area_b[None, :] - inter
    return np.where(union > 0, inter / np.maximum(union, 1e-12), 0.0)


@dataclass(frozen=True)
class FrameDetections:
    true_positives: int
    false_positives: int
    missed: int


def match_frame(
    detections: np.ndarray, truth: np.ndarray, params: ScoringParams = ScoringParams()
) -> FrameDetections:
    """One frame's detections (N, 4 xyxy) against its true boxes (M, 4 xyxy)."""
    detections = np.asarray(detections, np.float64).reshape(-1, 4)
    truth = np.asarray(truth, np.float64).reshape(-1, 4)
    matched_truth: set[int] = set()
    tp = 0
    if len(detections) and len(truth):
        # Imported here: scipy.optimize costs ~0.35 s, which a run's first frame need not wait for.
        from scipy.optimize import linear_sum_assignment

        iou = _iou(detections, truth)
        rows, cols = linear_sum_assignment(-iou)
        for r, c in zip(rows, cols, strict=True):
            if iou[r, c] >= params.min_iou:
                tp += 1
                matched_truth.add(int(c))
    counted = truth[:, 3] - truth[:, 1] >= params.min_box_px
    missed = sum(1 for j in range(len(truth)) if counted[j] and j not in matched_truth)
    return FrameDetections(tp, len(detections) - tp, missed)


@dataclass(frozen=True)
class DetectionScore:
    """A variant's detections over a drive, with the per-frame counts the markers show."""

    frames: tuple[int, ...]
    per_frame: tuple[FrameDetections, ...]
    true_positives: int = 0
    false_positives: int = 0
    missed: int = 0

    @property
    def precision(self) -> float | None:
        n = self.true_positives + self.false_positives
        return self.true_positives / n if n else None

    @property
    def recall(self) -> float | None:
        n = self.true_positives + self.missed
        return self.true_positives / n if n else None


def score_detections(
    detections: Mapping[int, np.ndarray],
    truth: Mapping[int, np.ndarray],
    frames: Sequence[int],
    params: ScoringParams = ScoringParams(),
) -> DetectionScore:
    """Every frame in ``frames``: a frame absent from a mapping has no boxes there."""
    empty = np.zeros((0, 4))
    per_frame = tuple(match_frame(detections.get(f, empty), truth.get(f, empty), params) for f in frames)
    return DetectionScore(
        tuple(int(f) for f in frames),
        per_frame,
        sum(p.true_positives for p in per_frame),
        sum(p.false_positives for p in per_frame),
        sum(p.missed for p in per_frame),
    )


@dataclass(frozen=True)
class Disagreement:
    """Frames where two variants of one stack alarm differently: (start, stop) frame ranges."""

    variants: tuple[str, str]
    ranges: tuple[tuple[int, int], ...]
    frames: tuple[int, ...] = field(default=())


def disagreements(frames: np.ndarray, alarms: Mapping[str, np.ndarray]) -> list[Disagreement]:
    """Each pair of variants (in the given order): where one alarms and the other does not."""
    frames = np.asarray(frames)
    names = list(alarms)
    out = []
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            differ = np.asarray(alarms[a], bool) != np.asarray(alarms[b], bool)
            ranges = tuple((int(frames[s]), int(frames[e - 1]) + 1) for s, e in episodes(differ))
            out.append(Disagreement((a, b), ranges, tuple(int(f) for f in frames[differ])))
    return out
