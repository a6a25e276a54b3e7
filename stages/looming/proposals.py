"""Vehicle proposals for the improved seed-000 stack (ours): a detector's boxes, tracked like the
foreground's targets, each with the scale-change rate of its image (``stages.scale``).

The road-plane foreground sees a vehicle by the band its own motion along the road uncovers; a
stopped car moves with the road and showed no pixel until ~0.4 s before the collision on the
rendered stopped-lead drives. Its appearance shows it from 100 m, and the scale change of the
pixels inside its box gives its time to contact (``stages.looming.warning``, the "scale" rule).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field, replace

import numpy as np

from stages.detector import Detections, class_aware_nms
from stages.looming.tracking import TrackingResult
from stages.scale import scale_change

# Tracks of detector boxes get ids from here on, apart from the foreground's (the warner counts
# each target's frames in a row by id).
DETECTION_ID_OFFSET = 1_000_000


@dataclass(frozen=True)
class DetectedTargets:
    detections: Detections  # boxes in the stabilised frame's pixels
    tracking: TrackingResult  # their tracks (formulas 14-15, as the foreground's), ids offset
    # Per live track id: the median scale-change rate ln(s) / dt of its last readings, per second
    # (1 / TTC), or None while it has too few.
    scale_rates: dict[int, float | None] = field(default_factory=dict)
    # Per track with a rate: how far that median may be off, per second, and the readings it is
    # the median of (``ScaleRates.spread``, ``reading_error``).
    scale_spread: dict[int, tuple[float, int]] = field(default_factory=dict)


def one_box_per_vehicle(found: Detections, iou_threshold: float) -> Detections:
    """The detections after class-agnostic NMS: the detector's NMS is per class, so one vehicle
    can keep a "car" and a "truck" box, and two boxes on one car make two tracks that trade it."""
    if len(found) < 2:
        return found
    keep = class_aware_nms(found.boxes, found.scores, np.zeros(len(found), np.int64), iou_threshold)
    return replace(
        found,
        boxes=found.boxes[keep],
        scores=found.scores[keep],
        class_ids=found.class_ids[keep],
        class_names=tuple(found.class_names[i] for i in keep),
        source=found.source[keep],
    )


def offset_ids(result: TrackingResult, offset: int = DETECTION_ID_OFFSET) -> TrackingResult:
    """The same tracks with their ids moved by ``offset``."""
    return TrackingResult(
        frame=result.frame,
        tracks=tuple(replace(t, track_id=t.track_id + offset) for t in result.tracks),
        new_ids=tuple(i + offset for i in result.new_ids),
        dropped_ids=tuple(i + offset for i in result.dropped_ids),
    )


def reading_error(values: np.ndarray) -> float:
    """How far the median of a track's readings may be off: their spread, 1.4826 times the median
    absolute deviation (one wild reading does not widen it), not divided by sqrt(n). Successive
    readings are a frame apart over the same 1/3 s baseline, so five of them are about one
    independent measurement (on the rendered stopped lead, an error divided by sqrt(5) left the
    truth outside one standard error on 20 of 40 frames)."""
    values = np.asarray(values, dtype=np.float64)
    if len(values) < 2:
        return float("inf")
    return 1.4826 * float(np.median(np.abs(values - np.median(values))))


class ScaleRates:
    """Each track's scale-change rate: its current box's pixels against the frame ``baseline_s``
    back (the newest at least that old), the median of its last ``readings`` readings once it has
    ``min_readings``. One reading is noisy (+-10 % from 50 m on the rendered drives, single
    readings up to +45 %); the median of five is not swayed by one. Readings older than
    ``max_age_s`` are dropped: a box whose match fails frame after frame (out of the scales
    searched, or too small) would otherwise keep its last rate for as long as it lives."""

    def __init__(
        self,
        baseline_s: float = 0.33,
        readings: int = 5,
        min_readings: int = 3,
        inset: float = 0.0,
        max_age_s: float = 0.0,
    ) -> None:
        if baseline_s <= 0 or not 1 <= min_readings <= readings or max_age_s < 0:
            raise ValueError(
                f"baseline_s must be > 0, 1 <= min_readings <= readings and max_age_s >= 0, got "
                f"{baseline_s}, {min_readings}, {readings}, {max_age_s}"
            )
        self.max_age_s = max_age_s  # 0: readings never expire
        self.baseline_s = baseline_s
        self.readings = readings
        self.min_readings = min_readings
        # The patch is the box less this share of its size on each side: a detector's box is
        # looser than the vehicle, and the road beside and under it flows outwards faster than the
        # vehicle grows (on the real nc03 clip a receding car's whole box read a TTC of 1 s).
        self.inset = inset
        self._recent: deque[tuple[float, np.ndarray]] = deque()
        self._history: dict[int, deque[tuple[float, float]]] = {}  # (time, rate) per track
        # Per track with a rate after the last update: (``reading_error``, readings).
        self.spread: dict[int, tuple[float, int]] = {}

    def update(
        self,
        time_s: float,
        gray: np.ndarray,
        tracking: TrackingResult,
        columns: tuple[float, float] | None = None,
        horizon_row: float | None = None,
    ) -> dict[int, float | None]:
        """This frame (grey, the tracks' pixels) and its tracks; returns {track id: rate or None}.
        Only boxes overlapping ``columns`` (x0, x1 px) with their bottom below ``horizon_row`` are
        read (each reading costs ~1.5 ms): the ego corridor lies in the middle half of the image
        at any distance, and a vehicle stands on the road."""
        while len(self._recent) > 1 and self._recent[1][0] <= time_s - self.baseline_s:
            self._recent.popleft()
        before = None
        if self._recent and time_s - self._recent[0][0] >= 0.5 * self.baseline_s:
            before = self._recent[0] if self._recent[0][1].shape == gray.shape else None
        rates: dict[int, float | None] = {}
        self.spread = {}
        for track in tracking.tracks:
            history = self._history.setdefault(track.track_id, deque(maxlen=self.readings))
            x0, _, x1, bottom = track.box
            wanted = (columns is None or (x1 > columns[0] and x0 < columns[1])) and (
                horizon_row is None or bottom > horizon_row
            )
            if track.missed == 0 and before is not None and wanted:
                x0, y0, x1, y1 = track.box
                dx, dy = self.inset * (x1 - x0), self.inset * (y1 - y0)
                inner = (x0 + dx, y0 + dy, x1 - dx, y1 - dy)
                change = scale_change(before[1], gray, inner, time_s - before[0])
                if change is not None:
                    history.append((time_s, change.expansion_rate))
            while self.max_age_s > 0 and history and history[0][0] < time_s - self.max_age_s:
                history.popleft()
            values = np.array([rate for _, rate in history])
            rates[track.track_id] = float(np.median(values)) if len(history) >= self.min_readings else None
            if rates[track.track_id] is not None:
                self.spread[track.track_id] = (reading_error(values), len(values))
        for track_id in tracking.dropped_ids:
            self._history.pop(track_id, None)
        self._recent.append((time_s, gray))
        return rates
