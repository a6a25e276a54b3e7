"""Target speed and tracking (paper formulas 14-15, Fig. 5), and the cues of its collision warning.

The stage is the tracking of "Improved Drosophila Visual Neural Network Application in Vehicle
Target Tracking and Collision Warning". Its input is one frame's synthesised target boxes
(``stages.targets.synthesize_regions``), x0, y0, x1, y1 in pixels; each box's centre is
c = ((x0 + x1) / 2, (y0 + y1) / 2) (formula 13).

* formula 14, speed: v(t) = (c(t) - c(t')) / (t - t'), where t' is the last frame the track was
  seen in, in pixels per frame (x right, y down). Per frame because the tracker steps by frames
  and knows no clock; multiply by the frame rate for pixels per second.
* formula 15, prediction: a track last seen at t' is expected at c^(t) = c(t') + v(t') (t - t').
* Fig. 5, tracking: detections are assigned to predictions by the Hungarian algorithm
  (``scipy.optimize.linear_sum_assignment``) on the Euclidean distance |c^ - c|, and a pair
  farther apart than ``match_distance`` is never matched. An unmatched detection starts a track
  with a new id; a track unmatched for more than ``max_missed`` frames in a row, or whose
  predicted centre has left the image, is dropped.

Each track keeps its motion curve: the centres, box widths and heights, and frame numbers of the
frames it was seen in, the last ``history`` frames of them. From the observations of the last
``fit_window`` frames (at least three) the least-squares slopes of the box's left and right edges,
x0' and x1' in pixels per frame, give the two cues of the paper's collision warning (Fig. 6:
warn when |direction| > 0.75 and |slope| > 0.5):

* ``slope`` = x1' - x0', the growth of the box width in pixels per frame: > 0 growing
  (approaching), < 0 shrinking (receding), ~0 constant distance.
* ``direction`` = (x1' - x0') / (|x0'| + |x1'|), in [-1, 1] (0 when neither edge moves): the
  horizontal direction the box's edges move in. +1: the edges move apart, i.e. the box expands
  about a point inside itself; -1: they move together about a point inside; 0: both move the same
  way at the same speed (rigid sideways motion, a passing target); in between: the box expands or
  shrinks about a point outside itself. With the camera driving straight ahead and a target at a
  constant lateral offset X (its centre from the camera's line of travel, width W), the image
  expands about the image centre, so direction = 1 while the box straddles the image centre
  (|X| < W/2) and W / (2|X|) beyond: |direction| > 0.75 means |X| < 2W/3, the target overlaps
  the ego vehicle's path. It is a ratio, so when the box barely changes it is noise: read it
  together with ``slope``.

Where the paper is vague we chose:
- speed is the raw displacement of formula 14, not smoothed; a track's first frame has speed 0,
  so its second detection must fall within ``match_distance`` of its first.
- Hungarian rather than greedy nearest matching: two targets close together get the assignment
  with the least total distance instead of whichever pair is looked at first. Pairs beyond
  ``match_distance`` get a prohibitive cost, so the assignment first maximises the number of
  matches allowed and then minimises their total distance.
- while a track is unmatched ("coasting") its reported box and centre are the prediction of
  formula 15 (the last box moved by v (t - t')); its motion curve holds observations only, so the
  slopes are not fitted to its own predictions.
- a track leaves the image when its predicted centre does: a box clipped at the border keeps its
  centre inside, so a detection could still come while more than half of the target is in view.
  Without ``image_size`` only ``max_missed`` drops tracks.
- ids start at 1 for each tracker and again after ``reset``, so replaying a sequence gives the
  same ids.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from stages.looming.units import scaled_to_width

_MIN_FIT_POINTS = 3  # two points are a single displacement, which box jitter dominates


@dataclass(frozen=True)
class TrackerParams:
    # Pixels. Half the ~75 px centre-to-centre spacing of two cars in adjacent lanes (3.66 m) at
    # 40 m on the 960x540 clip (f ~ 830 px): a detection can then be within reach of only one of
    # them, while a 75 px box's centre may jump by ~20 % of its width when a fragment comes or goes
    # (15 px) and still match. Scale it with the image width for other sizes.
    match_distance: float = 40.0
    # Frames. Frame differencing loses a target for a few frames whenever it stops moving against
    # the background, or the morphology splits it; 5 frames (1/6 s at 30 fps) bridges that, and a
    # constant-speed prediction stays within match_distance over 6 frames unless the target
    # accelerates by more than ~2 px/frame^2 in the image.
    max_missed: int = 5
    # Frames of motion curve kept per track: 1 s at 30 fps, enough to draw the curve.
    history: int = 30
    # Frames the slopes are fitted over. With box-edge jitter s px (per frame, independent) the
    # least-squares slope over N frames has noise s sqrt(12 / (N (N^2 - 1))): 0.11 s for N = 10,
    # so 1-2 px of jitter stays well under the warning's 0.5 px/frame; and 1/3 s at 30 fps is short
    # next to the ~2 s of warning an approach needs, so the fit follows the approach's speed-up.
    fit_window: int = 10
    # Seconds (ours; 0 = use ``fit_window`` frames). The same 1/3 s at any frame rate: at 60 fps
    # ten frames are 1/6 s, and the width trend of a slowly closing car drowns in box jitter.
    fit_window_s: float = 0.0
    # Pixels of ``match_distance`` are meant at this image width (ours; 0 = pixels as given). The
    # distances above were set on 960 px wide frames; a 1920 px frame needs twice them.
    reference_width: float = 0.0

    def __post_init__(self) -> None:
        if self.match_distance <= 0:
            raise ValueError(f"match_distance must be positive, got {self.match_distance}")
        if self.max_missed < 0:
            raise ValueError(f"max_missed must be >= 0, got {self.max_missed}")
        if self.fit_window < _MIN_FIT_POINTS:
            raise ValueError(f"fit_window must be >= {_MIN_FIT_POINTS}, got {self.fit_window}")
        if self.history < self.fit_window:
            raise ValueError(f"history ({self.history}) must be >= fit_window ({self.fit_window})")
        if self.fit_window_s < 0 or self.reference_width < 0:
            raise ValueError(
                f"fit_window_s and reference_width must be >= 0, got {self.fit_window_s}, "
                f"{self.reference_width}"
            )

    def at_width(self, width: int) -> TrackerParams:
        """These parameters for frames ``width`` px wide (pixel lengths scaled from reference_width)."""
        return scaled_to_width(self, width, lengths=("match_distance",))


@dataclass(frozen=True)
class Track:
    """One target after an update. Arrays are read-only copies."""

    track_id: int
    box: tuple[float, float, float, float]  # x0, y0, x1, y1: observed, or predicted while coasting
    centre: tuple[float, float]  # centre of ``box`` (formula 13, or formula 15 while coasting)
    velocity: tuple[float, float]  # formula 14, pixels per frame
    age: int  # frames since the track started, 1 on its first frame
    missed: int  # consecutive frames unmatched, 0 when matched in this one
    history: np.ndarray  # (k, 2) observed centres, oldest first (the motion curve)
    sizes: np.ndarray  # (k, 2) observed box width, height
    frames: np.ndarray  # (k,) int64, the frame number of each observation
    direction: float  # horizontal direction of the edges' motion in [-1, 1] (module docstring)
    slope: float  # growth of the box width, pixels per frame (module docstring)
    # Growth of the box width relative to the width, per second (ours): 1 / TTC for a rigid target
    # closing at a constant speed, whatever the resolution and frame rate. 0 without times.
    expansion_rate: float = 0.0
    times: np.ndarray | None = None  # (k,) seconds of each observation, when the caller gave them


@dataclass(frozen=True)
class TrackingResult:
    frame: int  # frame number of this update, 0 for the first after construction or reset
    tracks: tuple[Track, ...]  # live tracks, by id
    new_ids: tuple[int, ...]  # tracks started in this frame
    dropped_ids: tuple[int, ...]  # tracks ended in this frame (not in ``tracks``)


@dataclass
class _TrackState:
    track_id: int
    first_frame: int
    last_frame: int  # frame of the last observation
    box: np.ndarray  # last observed box
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(2))
    observations: deque[tuple[int, float, float, float, float, float]] = field(default_factory=deque)

    def centre(self) -> np.ndarray:
        return np.array([(self.box[0] + self.box[2]) / 2, (self.box[1] + self.box[3]) / 2])

    def predicted_centre(self, frame: int) -> np.ndarray:
        """Formula 15."""
        return self.centre() + self.velocity * (frame - self.last_frame)


def _centres(boxes: np.ndarray) -> np.ndarray:
    return np.stack([(boxes[:, 0] + boxes[:, 2]) / 2, (boxes[:, 1] + boxes[:, 3]) / 2], axis=1)


def _ls_slope(t: np.ndarray, y: np.ndarray) -> float:
    # The centred t sums to zero, so dot(dt, y) is dot(dt, y - mean(y)): one mean fewer. Sums,
    # not np.mean: for the ten-odd points of a track its overhead was most of the cost.
    dt = t - t.sum() / t.size
    return float(np.dot(dt, y) / np.dot(dt, dt))


def edge_cues(frames: np.ndarray, centres: np.ndarray, sizes: np.ndarray) -> tuple[float, float]:
    """(direction, slope) from observations (module docstring); (0, 0) with under three of them."""
    if len(frames) < _MIN_FIT_POINTS:
        return 0.0, 0.0
    t = frames.astype(np.float64)
    left = _ls_slope(t, centres[:, 0] - sizes[:, 0] / 2)
    right = _ls_slope(t, centres[:, 0] + sizes[:, 0] / 2)
    slope = right - left
    speed = abs(left) + abs(right)
    # Exactly still edges: no direction. Anything else is a ratio in [-1, 1].
    direction = slope / speed if speed > 0 else 0.0
    return float(direction), float(slope)


def expansion_rate(times: np.ndarray, widths: np.ndarray) -> float:
    """Least-squares growth of the width per second over the mean width (1/s); 0 under three points."""
    if len(times) < _MIN_FIT_POINTS or np.ptp(times) <= 0:
        return 0.0
    mean_width = float(np.mean(widths))
    return _ls_slope(times.astype(np.float64), widths) / mean_width if mean_width > 0 else 0.0


def _read_only(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array


class TargetTracker:
    """Stateful over a drive: feed it each frame's target boxes through ``update``."""

    def __init__(
        self, params: TrackerParams | None = None, image_size: tuple[int, int] | None = None
    ) -> None:
        """``image_size`` is (width, height) in pixels; without it tracks never leave the image."""
        self.params = params or TrackerParams()
        if image_size is not None and (image_size[0] <= 0 or image_size[1] <= 0):
            raise ValueError(f"image_size must be positive (width, height), got {image_size}")
        self.image_size = image_size
        self.reset()

    def reset(self) -> None:
        """Forget all tracks and restart ids at 1 and frames at 0, as a new tracker."""
        self._tracks: list[_TrackState] = []
        self._next_id = 1
        self._frame = -1
        self._time = 0.0
        self._timed = False

    def _inside(self, point: np.ndarray) -> bool:
        if self.image_size is None:
            return True
        width, height = self.image_size
        return bool(0.0 <= point[0] <= width and 0.0 <= point[1] <= height)

    def _match(self, predicted: np.ndarray, detected: np.ndarray) -> list[tuple[int, int]]:
        """(track index, detection index) pairs, Hungarian on distance, gated at match_distance."""
        if len(predicted) == 0 or len(detected) == 0:
            return []
        # Imported here: scipy.optimize costs ~0.35 s to import, which the first frame need not wait for.
        from scipy.optimize import linear_sum_assignment

        distance = np.linalg.norm(predicted[:, None, :] - detected[None, :, :], axis=2)
        allowed = distance <= self.params.match_distance
        # Larger than any sum of allowed distances, so one more allowed match always wins.
        prohibitive = self.params.match_distance * (min(distance.shape) + 1)
        rows, cols = linear_sum_assignment(np.where(allowed, distance, prohibitive))
        return [(int(r), int(c)) for r, c in zip(rows, cols, strict=True) if allowed[r, c]]

    def update(self, boxes: np.ndarray, time_s: float | None = None) -> TrackingResult:
        """Advance one frame with this frame's target boxes (n, 4) x0, y0, x1, y1; ``time_s``, the
        frame's time in seconds, gives the tracks their expansion rates (per second)."""
        boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 4)
        p = self.params
        self._frame += 1
        frame = self._frame
        self._time = float(frame) if time_s is None else float(time_s)
        self._timed = time_s is not None

        predicted = np.array([t.predicted_centre(frame) for t in self._tracks]).reshape(-1, 2)
        matches = self._match(predicted, _centres(boxes))
        matched_tracks = {r for r, _ in matches}
        matched_boxes = {c for _, c in matches}

        for r, c in matches:
            track = self._tracks[r]
            box = boxes[c]
            new_centre = _centres(box[None, :])[0]
            # Formula 14 over the frames since the track was last seen.
            track.velocity = (new_centre - track.centre()) / (frame - track.last_frame)
            track.box = box.copy()
            track.last_frame = frame
            self._observe(track)

        kept: list[_TrackState] = []
        dropped: list[int] = []
        for index, track in enumerate(self._tracks):
            if index not in matched_tracks and (
                frame - track.last_frame > p.max_missed or not self._inside(predicted[index])
            ):
                dropped.append(track.track_id)
            else:
                kept.append(track)

        new_ids: list[int] = []
        for c in range(len(boxes)):
            if c in matched_boxes:
                continue
            track = _TrackState(self._next_id, first_frame=frame, last_frame=frame, box=boxes[c].copy())
            self._next_id += 1
            self._observe(track)
            kept.append(track)
            new_ids.append(track.track_id)

        self._tracks = kept
        return TrackingResult(
            frame=frame,
            tracks=tuple(self._snapshot(t) for t in sorted(kept, key=lambda t: t.track_id)),
            new_ids=tuple(new_ids),
            dropped_ids=tuple(sorted(dropped)),
        )

    def _observe(self, track: _TrackState) -> None:
        x0, y0, x1, y1 = (float(v) for v in track.box)
        track.observations.append(
            (track.last_frame, (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0, y1 - y0, self._time)
        )
        # Keep the observations of the last ``history`` frames (frame numbers, not entries: a
        # coasting gap uses up history).
        while track.observations[0][0] <= track.last_frame - self.params.history:
            track.observations.popleft()

    def _snapshot(self, track: _TrackState) -> Track:
        frame = self._frame
        obs = np.array(track.observations, dtype=np.float64).reshape(-1, 6)
        frames = obs[:, 0].astype(np.int64)
        centres, sizes, times = obs[:, 1:3], obs[:, 3:5], obs[:, 5]
        if self.params.fit_window_s > 0 and self._timed:
            recent = times > self._time - self.params.fit_window_s
        else:
            recent = frames > frame - self.params.fit_window
        direction, slope = edge_cues(frames[recent], centres[recent], sizes[recent])
        rate = expansion_rate(times[recent], sizes[recent, 0]) if self._timed else 0.0
        shift = track.velocity * (frame - track.last_frame)  # zero when matched in this frame
        box = track.box + np.concatenate([shift, shift])
        return Track(
            track_id=track.track_id,
            box=(float(box[0]), float(box[1]), float(box[2]), float(box[3])),
            centre=((float(box[0]) + float(box[2])) / 2, (float(box[1]) + float(box[3])) / 2),
            velocity=(float(track.velocity[0]), float(track.velocity[1])),
            age=frame - track.first_frame + 1,
            missed=frame - track.last_frame,
            # Views of ``obs``, which is built for this snapshot alone: read-only, no copies.
            history=_read_only(centres),
            sizes=_read_only(sizes),
            frames=_read_only(frames),
            direction=direction,
            slope=slope,
            expansion_rate=rate,
            times=_read_only(times) if self._timed else None,
        )
