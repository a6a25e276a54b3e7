"""Tracking-based collision warning (seed-000 paper, Fig. 6).

For every tracked target the network's behaviour output is the LGMD membrane potential restricted
to the target's box (``target_potential``): the sigmoid of the summation layer S summed over the
box, normalised by the box's cells, as Y_lob is over the whole field (``stages.lgmd``).

Per target and frame (Fig. 6):
1. if its behaviour output exceeds the dynamic threshold sigma_A(t), the target is dangerous;
2. else if |direction| > ``direction_min`` and slope > ``slope_min`` (the edge cues of
   ``stages.tracking``: the box expands about a point inside itself, and fast), it is dangerous;
3. a target dangerous for ``T`` frames in a row (the warning frame count) raises the warning.
   "The same target" survives id changes: frame differencing splits and merges a close vehicle
   into new tracks exactly when it matters, so a track overlapping last frame's dangerous target
   (IoU >= ``inherit_iou``) continues its count (ours; the paper counts per target).

Level: 0 = safe, 1 = caution (a target is dangerous but not yet for T frames), 2 = warning.

Where the paper is vague or, we think, wrong:
- dynamic threshold: the paper names sigma_A dynamic without a rule we could recover. We raise it
  with the whole-field motion the network itself measures, sigma_A(t) = sigma_A + (1 - sigma_A)
  * kappa * min(1, FFI / T_ffi): when the whole image moves (ego motion, shake), every box gets
  excitation, so a box must stand out more to count.
- slope: the paper tests |slope| > 0.5. Our slope is the growth of the box width (px/frame), so
  |slope| would also fire on a target pulling away fast; we test slope > slope_min (growing only).
  tests/test_warning.py shows the receding case.
- targets younger than ``min_age`` frames are not judged by the motion rule: their edge slopes
  are fitted on too few observations to mean anything (road texture makes short-lived tracks
  whose boxes jump). The network rule needs no history and judges every target: a vehicle close
  enough to loom often changes track id as its fragments merge.
- ground-plane gating (ours): a vehicle on the road spans the horizon row. Its ground contact
  projects below the horizon at any distance, and its roof above it when the vehicle is taller
  than the camera is mounted (H > h). Frame-difference "targets" made of road texture lie
  wholly below the horizon; roadside trees, signs and bridges wholly above it. Targets whose box
  misses the horizon row by more than ``horizon_margin`` px are not judged. On the rendered
  drives this removes the motion-rule false alarms from road texture (tests/test_seed000_stack.py),
  on the real no-crash clip nc03 those from the passing hedge. It needs the camera's pitch, so
  without a camera model it is off; low vehicles (H < h) are missed by it until close.
- clipped boxes (ours): while a target's box touches the left or right image border (anywhere in
  its recent motion curve), one of its "edges" is the border, so the edge slopes measure how
  much of it has come into view, not how it moves: a car entering from the side looks like an
  expanding one (direction ~1). Such targets are judged by the network rule only.
- significant growth (ours): the edge slopes are only as good as the boxes, and boxes from frame
  differencing break up and re-merge from frame to frame; a fragment that jumps from a third of a
  car to the whole car "grows" by tens of px/frame. The motion rule also needs the width's
  least-squares trend over the last ``min_age`` frames to be ``significance`` (3) standard errors
  above zero: a trend, not jitter.
- sigma_A's base is the network's own spike threshold T_sp (0.78, from the reference).

The rules and units the variants choose between (``rules``, ``gate``, ``sigma_A_rule``, and the
per-second and metric forms of the thresholds):

- "field" (``original``, the paper's baseline): the whole field's membrane potential Y_lob
  against T_sp, T frames in a row; no targets, no direction ("cannot detect the motion
  direction", the paper says of it).
- "network" and "motion" (``improved``): Fig. 6's two branches per target.
- units: the paper's thresholds are pixels and frames, so at 1280x720 or 60 fps the same drive
  warns at other times (at 60 fps one rendered approach never warned). ``expansion_min`` is the
  slope test made scale-free, the width's growth over the width per second, which is 1 / TTC for
  a rigid target closing at a constant speed; ``T_seconds`` and ``min_age_s`` are the frame
  counts as times; ``reference_width`` scales the pixel margins.
- gate "ground" (``improved``): the box's bottom, its ground contact, must be below the horizon.
  The "horizon" gate above asks the roof to be above the horizon, which holds only for vehicles
  taller than the camera is high: with the camera at 1.7 m a 1.5 m car's roof is 22 px below the
  horizon at 5 m, and SUV, van and truck dashcams went silent.
- in-path (``path_half_width_m``, ``improved``): the box must overlap the ego vehicle's corridor at
  the road distance of its bottom row, in place of the direction ratio, which the boxes of road
  markings and of cars in the next lane pass as readily as a car ahead.
- impact point (``path_centre``, ``improved``: "both"): the corridor is centred on the camera's
  line of travel, the image's centre column, which an uncalibrated camera or a curving road puts
  elsewhere. A target point at column x passes the camera's plane at X = (Z / f)(x - x0), where
  x0 is the column the box expands about (``impact_column``), so the corridor centred on x0 asks
  whether the target itself will reach the ego vehicle. Both must hold: x0 comes from the
  edges' rates, which a fragment joining one side of a box moves as far as looming does (centred
  on x0 alone, two real crash clips alarmed seconds early on boxes in the next lane). Chosen on
  the real nc07 clip, whose oncoming van on a curve warned for 37 frames with the image centre
  alone (the van's box expands about a column 35 px right of the image centre: it passes 1.4 m
  to the left of the camera); no other real clip changed, and no rendered drive
  (tests/test_warning.py shows the geometry with a camera turned 4 degrees).
- closing (``contact_check``, ``improved``): the bottom row's distance from the horizon must grow at
  ``expansion_min`` too (d ln(bottom - horizon) / dt = 1 / TTC on a flat road), so a box whose
  width jumps when a fragment joins it does not count as closing.
- sigma_A "adaptive" (``improved``): the paper reports sigma_A settling near 0.6. Starting from T_sp
  it relaxes (time constant ``sigma_A_tau_s``) towards the whole field's membrane potential plus
  ``sigma_A_margin``, 1/2 + 0.1 on a quiet scene, and holds while any target is dangerous, so the
  approaching vehicle cannot raise its own threshold (the "ffi" rule raised it with the masked
  FFI, which the approaching target itself drives).
- "scale" (ours, ``improved``): targets a detector proposed (``stages.detector``, tracked like the
  foreground's) are judged by their image's scale change alone (``stages.scale``,
  Dagan et al. 2004): in the gate and the corridor, ln(s) / dt above ``expansion_min`` (1 / TTC
  over 1/3 s), the box's width growing and its bottom coming down over the last
  ``scale_trend_s`` (or all of a track younger than that, once ``scale_min_age_s`` old). The
  road-plane foreground sees a vehicle by the band its motion along the road
  uncovers, so a stopped car, which moves with the road, showed no pixel until ~0.4 s before
  the collision; its appearance shows it from 100 m. The network and motion rules are not asked
  of these targets: their boxes are the detector's, not the network's foreground.
- "ttc" (ours, ``improved_ttc``, issue 31; alone, in place of the three above): one TTC per
  threat with its uncertainty, fused from the cues (``stages.looming.threat``); a threat warns
  when P(TTC < ``ttc_max_s``) >= ``confidence`` for ``T_seconds``, and goes on counting while it is
  over 0.5. The gate and the straight-ahead corridor stay tests (where a box is now is well
  measured); its point of impact is a probability that scales the confidence (where it will be is
  not). Every target that raises nothing says which test it failed (``TargetAssessment.failed``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stages.looming.threat import (
    RateEstimate,
    TTCParams,
    belongs_to,
    box_cues,
    confidence_under,
    fuse,
    impact_probability,
    looming_evidence,
    scale_cue,
)
from stages.looming.tracking import Track
from stages.looming.units import scaled_to_width


@dataclass(frozen=True)
class CollisionWarningParams:
    sigma_A: float = 0.78  # base threshold on a target's behaviour output (in [0.5, 1)); T_sp
    kappa: float = 1.0  # how far whole-field motion raises sigma_A towards 1 (0 = fixed threshold)
    T: int = 3  # warning frame count: frames in a row a target must be dangerous
    direction_min: float = 0.75  # |direction| > 0.75 (the paper's value)
    slope_min: float = 0.5  # slope > 0.5 px/frame (the paper's value, growing boxes only)
    min_age: int = 10  # frames a track must be seen before the motion rule judges it (tracking's fit_window)
    significance: float = 3.0  # the width trend must exceed this many standard errors (motion rule)
    inherit_iou: float = 0.3  # a new track overlapping a dangerous one this much continues its count
    horizon_margin: float = 4.0  # px: targets missing the horizon row by more are not judged
    # Which rules judge a target (module docstring): "field" is the paper's baseline, the whole
    # field's LGMD spikes against T_sp with no targets and no direction; "network" and "motion"
    # are Fig. 6's two branches.
    rules: tuple[str, ...] = ("network", "motion")
    # The "scale" rule judges no box wider than this share of the image (ours; 0 = any width),
    # and asks the box's width to have grown significantly over the last ``scale_trend_s``.
    max_width: float = 0.5
    scale_trend_s: float = 1.0
    # How old a detector's track must be before the "scale" rule judges it (ours; 0 = the whole
    # ``scale_trend_s``). Younger than the trend window, its trends are tested over all it has: a
    # vehicle that turns or cuts in is seen ~1-1.5 s before impact, and a track must not spend it
    # all proving its trend (improved.toml says what chose 0.67 s).
    scale_min_age_s: float = 0.0
    # Where a target must be to be judged: "horizon" (its box spans the horizon row), "ground"
    # (it stands on the road and is at least ``min_height_m`` tall there), or "none".
    gate: str = "horizon"
    min_height_m: float = 0.5  # "ground" gate: the least height of an obstacle, metres
    # The same on frames where the road did not cancel (no advance found: a plain difference;
    # ours, 0 = min_height_m). A vehicle then shows its body, and a flat box is the road's own
    # texture coming closer (a manhole cover or a patch, whose growth is that of an obstacle).
    min_height_plain_m: float = 0.0
    # How sigma_A moves: "ffi" (raised by whole-field motion, kappa) or "adaptive" (relaxes from
    # sigma_A towards the quiet scene's membrane potential plus ``sigma_A_margin``, time constant
    # ``sigma_A_tau_s``, and holds while any target is dangerous).
    sigma_A_rule: str = "ffi"
    sigma_A_margin: float = 0.1
    sigma_A_tau_s: float = 2.0
    # Per-second forms of the frame counts (ours; 0 = use the frame counts): the same hold time
    # and the same judging age at any frame rate.
    T_seconds: float = 0.0
    min_age_s: float = 0.0
    # The scale-free form of slope_min (ours; 0 = use slope_min): the box width's growth relative
    # to the width, per second, which is 1 / TTC for a rigid target closing at a constant speed.
    expansion_min: float = 0.0
    # horizon_margin is meant at this image width (ours; 0 = pixels as given).
    reference_width: float = 0.0
    # Seconds a warning stays on after the last frame that raised it (ours; 0 = none). In the last
    # half second of an approach the car fills the view, its band leaves the image and the
    # warning lapsed just before the impact; FCW alerts are held for a minimum time for the same
    # reason (a driver needs the alert to last).
    hold_s: float = 0.0
    # In-path test (ours, replaces the direction test when > 0): the box must overlap the ego
    # vehicle's corridor, this many metres either side of the camera, at the road distance of its
    # ground contact. Needs the horizon and the camera height.
    path_half_width_m: float = 0.0
    # Where the corridor is centred (ours, module docstring): "image", the camera's line of travel
    # (the image's centre column); "impact", the column the target's box expands about, from which
    # its edges come to the camera's plane at (Z / f)(x - x0); "both", in both corridors.
    path_centre: str = "image"
    # Closing test (ours): the box bottom's own rate, d ln(bottom - horizon) / dt, must also
    # exceed expansion_min, so the box's width and its distance agree that it closes. For a box
    # standing on the road the rate is 1 / TTC; the band road-plane compensation leaves under a
    # vehicle (stages.looming.road) grows a little faster, so it errs towards warning.
    contact_check: bool = False
    # The "ttc" rule (ours, issue 31; stages.looming.threat): one TTC per threat with its error,
    # fused from the detector's scale change and the boxes' width and bottom; a threat warns when
    # P(TTC < ttc_max_s) >= confidence for T_seconds.
    ttc_max_s: float = 2.4
    confidence: float = 0.9
    cue_window_s: float = 1.0
    min_observations: int = 4
    edge_noise_px: float = 1.0
    lgmd_weight: float = 0.5
    scale_baseline_s: float = 0.33
    impact_window_s: float = 0.33

    def __post_init__(self) -> None:
        if not 0.5 <= self.sigma_A < 1.0:
            raise ValueError(f"sigma_A must be in [0.5, 1), got {self.sigma_A}")
        if self.T < 1:
            raise ValueError(f"T must be >= 1, got {self.T}")
        if not 0.0 <= self.kappa <= 1.0:
            raise ValueError(f"kappa must be in [0, 1], got {self.kappa}")
        unknown = set(self.rules) - {"field", "network", "motion", "scale", "ttc"}
        if unknown or not self.rules:
            raise ValueError(
                f"rules must be some of 'field', 'network', 'motion', 'scale', 'ttc', got {self.rules}"
            )
        if "ttc" in self.rules and len(self.rules) > 1:
            raise ValueError(f"the 'ttc' rule judges every target alone, got rules {self.rules}")
        self.ttc_params()  # checks them
        if self.gate not in ("horizon", "ground", "none"):
            raise ValueError(f"gate must be 'horizon', 'ground' or 'none', got {self.gate!r}")
        if self.path_centre not in ("image", "impact", "both"):
            raise ValueError(f"path_centre must be 'image', 'impact' or 'both', got {self.path_centre!r}")
        if self.sigma_A_rule not in ("ffi", "adaptive"):
            raise ValueError(f"sigma_A_rule must be 'ffi' or 'adaptive', got {self.sigma_A_rule!r}")
        if min(self.T_seconds, self.min_age_s, self.expansion_min, self.reference_width, self.hold_s) < 0:
            raise ValueError("T_seconds, min_age_s, expansion_min, reference_width and hold_s must be >= 0")
        if self.min_height_plain_m < 0:
            raise ValueError(f"min_height_plain_m must be >= 0, got {self.min_height_plain_m}")
        if self.scale_min_age_s < 0 or self.scale_trend_s <= 0:
            raise ValueError(
                "scale_min_age_s must be >= 0 and scale_trend_s > 0, "
                f"got {self.scale_min_age_s}, {self.scale_trend_s}"
            )
        if self.sigma_A_tau_s <= 0 or self.min_height_m <= 0:
            raise ValueError("sigma_A_tau_s and min_height_m must be positive")

    def at_width(self, width: int) -> CollisionWarningParams:
        """These parameters for frames ``width`` px wide."""
        return scaled_to_width(self, width, lengths=("horizon_margin", "edge_noise_px"))

    def ttc_params(self) -> TTCParams:
        return TTCParams(
            ttc_max_s=self.ttc_max_s,
            confidence=self.confidence,
            window_s=self.cue_window_s,
            min_observations=self.min_observations,
            edge_noise_px=self.edge_noise_px,
            lgmd_weight=self.lgmd_weight,
            scale_baseline_s=self.scale_baseline_s,
            impact_window_s=self.impact_window_s,
        )


# The tests a target can fail, in the order they are asked (``TargetAssessment.failed``).
FAILED_TESTS = (
    "unseen",  # its tracker did not see it this frame
    "gate",  # not on the road below the horizon, or too flat for an obstacle there
    "no reading",  # a detector's track with no scale reading yet
    "path",  # outside the ego corridor (or its impact column is outside it)
    "slow",  # closing slower than expansion_min (TTC over 1 / expansion_min)
    "clipped",  # its box touches the image's side
    "too wide",  # a detector's box wider than max_width of the image
    "young",  # tracked for less than min_age (scale_min_age_s for a detector's track)
    "trend",  # its width's growth is not significant
    "descent",  # its bottom does not come down (a detector's track)
    "closing",  # its bottom does not close as fast (contact_check)
    "no rule",  # none of the variant's rules judges it
    "fused",  # "ttc" rule: a foreground box under a detected vehicle, judged as part of its threat
    "uncertain",  # "ttc" rule: its TTC may be under ttc_max_s, but not with the confidence asked
)
# The order each rule asks them in (how far a target got: the failure analysis of issue 31).
TEST_ORDER = {
    "motion": ("unseen", "gate", "no rule", "young", "path", "slow", "closing", "clipped", "trend"),
    "scale": (
        "unseen",
        "gate",
        "no reading",
        "no rule",
        "path",
        "slow",
        "clipped",
        "too wide",
        "young",
        "trend",
        "descent",
    ),
    "ttc": ("unseen", "fused", "gate", "path", "no reading", "too wide", "slow", "uncertain"),
}


@dataclass(frozen=True)
class TargetAssessment:
    track_id: int
    box: tuple[float, float, float, float]
    behaviour: float  # the network's output for this target (box-restricted membrane potential)
    direction: float
    slope: float
    reason: str | None  # "network", "motion" or None
    dangerous_frames: int  # frames in a row this target has been dangerous
    # 1 / expansion rate: the target's time to collision from its growth, s (None: not closing)
    ttc_s: float | None = None
    in_path: bool = False  # in the gate and the ego corridor (or the direction test)
    # The first test this target failed, when it is not dangerous (``FAILED_TESTS``): what a user
    # reads to see why a vehicle raised nothing.
    failed: str | None = None
    # "ttc" rule: the TTC one standard error either side, the probability that it is under
    # ttc_max_s, and the cues fused ("scale", "width", "bottom").
    ttc_band_s: tuple[float, float] | None = None
    confidence: float | None = None
    cues: tuple[str, ...] = ()
    cue_rates: tuple[float, ...] = ()  # each cue's 1 / TTC, per second, in the order of ``cues``


@dataclass(frozen=True)
class CollisionWarning:
    level: int  # 0 safe, 1 caution, 2 warning
    sigma_A: float  # the dynamic threshold this frame
    targets: tuple[TargetAssessment, ...]
    warning_ids: tuple[int, ...]  # targets that raise the warning
    ttc_threshold_s: float | None = None  # "ttc" rule: a threat warns when its TTC is under this

    @property
    def warning(self) -> bool:
        return self.level == 2

    @property
    def most_urgent(self) -> TargetAssessment | None:
        """ "ttc" rule: the in-path threat most likely to be under the threshold (ties: the nearer)."""
        threats = [t for t in self.targets if t.in_path and t.confidence is not None and t.ttc_s is not None]
        return max(threats, key=lambda t: (t.confidence, -t.ttc_s)) if threats else None

    @property
    def ttc_s(self) -> float | None:
        """The shortest time to collision from growth among the targets in the ego path."""
        values = [t.ttc_s for t in self.targets if t.in_path and t.ttc_s is not None]
        return min(values) if values else None


def _first_failed(
    rule: str, checks: tuple[tuple[str, object], ...], in_path: bool
) -> tuple[str | None, str | None, bool]:
    """``rule`` when every check passes, else the name of the first that fails (a check is a bool
    or a callable, asked only when the ones before it passed: the trend fits cost the most)."""
    for name, check in checks:
        if not (check() if callable(check) else check):
            return None, name, in_path
    return rule, None, in_path


def _iou(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    inter = max(0.0, min(a[2], b[2]) - max(a[0], b[0])) * max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0


def impact_column(track: Track, observations: int) -> float | None:
    """The image column a growing box expands about, from its edges' least-squares rates over the
    last ``observations``: x0 = x_l - v_l (x_r - x_l) / (v_r - v_l). A target point at column x
    moves at (f V_x + x V_z) / Z, still at x0 = -f V_x / V_z, so it reaches the camera's plane
    (Z = 0) at X = (Z / f)(x - x0): the box's columns less x0 are where it will pass the camera.
    None while the box does not grow."""
    frames = np.asarray(track.frames[-observations:], dtype=np.float64)
    if len(frames) < 3 or np.ptp(frames) == 0:
        return None
    half = track.sizes[-observations:, 0] / 2
    centres = track.history[-observations:, 0]
    t = frames - frames.mean()
    denominator = float(np.dot(t, t))
    left_rate = float(np.dot(t, centres - half)) / denominator
    right_rate = float(np.dot(t, centres + half)) / denominator
    if right_rate - left_rate <= 0:
        return None
    left, right = track.box[0], track.box[2]
    return left - left_rate * (right - left) / (right_rate - left_rate)


def expansion_centre(track: Track, observations: int, rate: float) -> float | None:
    """``impact_column`` for a box whose size is a detector's jitter: the column x0 its image
    expands about, from the centre's least-squares velocity v (px/s, over the last
    ``observations``) and the scale-change rate r (1/s, ``stages.scale``): a point at x
    moves at r (x - x0), so x0 = x_c - v / r. None without times or growth.

    The "scale" rule fits v over the last 1 s (all of a younger track) and takes x_c at the
    current box. For a target that also moves sideways this is biased: its image speeds up as it
    nears, so the 1 s velocity is low. For the oncoming car of ``tests/test_warning.py`` (25 m/s,
    2.9 m to the left), x0 came 25 px towards the car at 30 m, which puts it more in the path,
    not less.

    The unbiased form takes v over the 1/3 s the rate is read over, and x_c at that window's
    middle; it came within 0.5 px there. On the real nc07 clip, though, it put the passing van in
    the corridor for 31 frames. Its near side passes 1.1-1.55 m from the camera's line, within
    the 1 m half-width plus the noise of a 1/3 s velocity, so it is not used."""
    if track.times is None or rate <= 0:
        return None
    times = np.asarray(track.times[-observations:], dtype=np.float64)
    if len(times) < 3 or np.ptp(times) <= 0:
        return None
    centres = track.history[-observations:, 0]
    t = times - times.mean()
    velocity = float(np.dot(t, centres - centres.mean()) / np.dot(t, t))
    return (track.box[0] + track.box[2]) / 2.0 - velocity / rate


def target_potential(
    summation: np.ndarray, box: tuple[float, float, float, float], scale: float, C_sig: float
) -> float:
    """The target's share of the membrane potential: sigmoid(sum(S in box) / (N_cell C_sig)).

    Normalised by all N_cell cells, as Y_lob is, so the targets' outputs add up to the network's:
    a looming vehicle, which holds most of the excitation, reaches Y_lob; a fragment of moving
    road texture stays near 1/2. (Normalising by the box's own cells instead makes every target
    look dangerous: the box is by construction where the excitation is.)
    ``scale`` maps image pixels to the S layer (1 / the LGMD's downsample factor).
    """
    h, w = summation.shape
    x0 = int(np.clip(np.floor(box[0] * scale), 0, w))
    y0 = int(np.clip(np.floor(box[1] * scale), 0, h))
    x1 = int(np.clip(np.ceil(box[2] * scale), 0, w))
    y1 = int(np.clip(np.ceil(box[3] * scale), 0, h))
    if x1 <= x0 or y1 <= y0:
        return 0.5
    k = float(summation[y0:y1, x0:x1].sum(dtype=np.float64))
    return float(1.0 / (1.0 + np.exp(-k / (summation.size * C_sig))))


class CollisionWarner:
    """Fig. 6 over a drive: counts, per track id, the frames in a row it has been dangerous."""

    def __init__(
        self,
        params: CollisionWarningParams | None = None,
        horizon_row: float | None = None,
        image_width: int | None = None,
        camera_height_m: float | None = None,
    ) -> None:
        """``horizon_row``: image row of the horizon in the frames the targets come from (None: no
        gating); ``image_width``: to know when a box is clipped by the image's side (None: never);
        ``camera_height_m``: the camera's height over the road, for the "ground" gate."""
        self.params = params or CollisionWarningParams()
        self.horizon_row = horizon_row
        self.image_width = image_width
        self.camera_height_m = camera_height_m
        self.reset()

    def reset(self) -> None:
        self._streak: dict[int, int] = {}
        self._boxes: dict[int, tuple[float, float, float, float]] = {}
        self._sigma_a = self.params.sigma_A
        self._last_time: float | None = None
        self._frame_interval: float | None = None
        self._field_streak = 0
        self._warned_at: float | None = None
        self._road_cancelled = True

    def _frames(self, seconds: float, frames: int) -> int:
        """``seconds`` as a frame count at the drive's frame rate, or ``frames`` when not given."""
        if seconds <= 0 or self._frame_interval is None:
            return frames
        return max(1, round(seconds / self._frame_interval))

    def _previous_streak(self, track: Track) -> int:
        """Frames in a row this target was dangerous up to the last frame. Its own count, or, when
        its fragments merged or split into a track with another id, the largest count of last
        frame's dangerous targets its box overlaps (IoU >= ``inherit_iou``)."""
        own = self._streak.get(track.track_id, 0)
        inherited = [
            count
            for track_id, count in self._streak.items()
            if count > 0 and _iou(self._boxes[track_id], track.box) >= self.params.inherit_iou
        ]
        return max([own, *inherited])

    def _growth_is_significant(self, track: Track, min_age: int | None = None) -> bool:
        """Is the box-width growth a trend rather than jitter? Over the last ``min_age``
        observations, the Theil-Sen slope of the width (the median of the pairwise slopes) has its
        confidence interval (``significance`` sigmas wide) above zero. Theil-Sen, not least
        squares: a box that merges with a fragment for one frame in ten is an outlier the median
        ignores, where it triples a least-squares standard error."""
        n = min_age or self.params.min_age
        return self._rises(track, np.asarray(track.sizes[-n:, 0], dtype=np.float64), n)

    def _bottom_descends(self, track: Track, observations: int) -> bool:
        """Does the box's bottom row, its ground contact, move down the image (come closer), by
        the same Theil-Sen test as the width? A box that grows about a fixed bottom is no vehicle
        closing: on the real nc07 clip a car tipping onto two wheels 15-20 m ahead."""
        bottoms = track.history[-observations:, 1] + track.sizes[-observations:, 1] / 2
        return self._rises(track, np.asarray(bottoms, dtype=np.float64), observations)

    def _rises(self, track: Track, values: np.ndarray, n: int) -> bool:
        """The Theil-Sen slope of ``values`` (the track's last ``n`` observations) has its
        ``significance``-sigma interval above zero."""
        frames = np.asarray(track.frames[-n:], dtype=np.float64)
        if len(frames) < 3 or np.ptp(frames) == 0:
            return False
        # Imported here: scipy.stats costs ~0.3 s to import, which the first frame need not wait for.
        from scipy import stats

        confidence = float(2.0 * stats.norm.cdf(self.params.significance) - 1.0)
        _, _, low, _ = stats.theilslopes(values, frames, alpha=confidence)
        return bool(low > 0.0)

    def _in_gate(self, track: Track) -> bool:
        """Could the box be a vehicle on the road?"""
        if self.horizon_row is None or self.params.gate == "none":
            return True
        margin = self.params.horizon_margin
        top, bottom = track.box[1], track.box[3]
        if self.params.gate == "horizon":
            # Its ground contact is below the horizon at any distance, and its roof above it when
            # the vehicle is taller than the camera is high.
            return top <= self.horizon_row + margin and bottom >= self.horizon_row - margin
        # "ground": the box bottom is its ground contact, so the road is at distance Z = f h /
        # (bottom - horizon), and an obstacle H tall there is (bottom - horizon) H / h px tall:
        # right for any camera height, where the horizon test is right only for H > h.
        if bottom < self.horizon_row + margin or not self.camera_height_m:
            return False
        below = bottom - self.horizon_row
        least = self.params.min_height_m
        if not self._road_cancelled and self.params.min_height_plain_m > 0:
            least = self.params.min_height_plain_m
        return bottom - top >= below * least / self.camera_height_m

    def _too_wide(self, track: Track) -> bool:
        """Is the box wider than ``max_width`` of the image? With a 60 degree lens a 1.8 m car that
        wide is within 3 m; a detector's box that wide is more often the whole scene."""
        if self.image_width is None or self.params.max_width <= 0:
            return False
        return track.box[2] - track.box[0] > self.params.max_width * self.image_width

    def _clipped(self, track: Track) -> bool:
        """Did the box touch the left or right image border in its motion curve?"""
        if self.image_width is None or len(track.history) == 0:
            return False
        left = track.history[:, 0] - track.sizes[:, 0] / 2
        right = track.history[:, 0] + track.sizes[:, 0] / 2
        return bool(left.min() <= 1.0 or right.max() >= self.image_width - 1.0)

    def _growing(self, track: Track) -> bool:
        """Fig. 6's slope test: px/frame as the paper, or the scale-free expansion rate."""
        if self.params.expansion_min > 0:
            return track.expansion_rate > self.params.expansion_min
        return track.slope > self.params.slope_min

    def _corridor_half_px(self, track: Track) -> float:
        """The ego corridor's half width in px at the road distance of the box's bottom row."""
        if self.horizon_row is None or not self.camera_height_m:
            return 0.0
        return (
            self.params.path_half_width_m * max(track.box[3] - self.horizon_row, 0.0) / self.camera_height_m
        )

    def _in_corridor(self, track: Track, centre: float | None) -> bool:
        """Does the box overlap the corridor about ``centre`` (None: no test)?"""
        if centre is None or self.params.path_half_width_m <= 0 or self.horizon_row is None:
            return True
        half = self._corridor_half_px(track)
        return track.box[0] < centre + half and track.box[2] > centre - half

    def _towards(
        self, track: Track, min_age: int = 0, scale_rate: float | None = None, trend: int = 0
    ) -> bool:
        """Fig. 6's direction test, or the corridor test when path_half_width_m is set. With
        ``scale_rate`` (a detector's box, whose edges' rates are jitter) the impact column is the
        ``expansion_centre`` from it."""
        p = self.params
        if p.path_half_width_m <= 0 or self.horizon_row is None or not self.camera_height_m:
            return abs(track.direction) > p.direction_min
        px_per_m = max(track.box[3] - self.horizon_row, 0.0) / self.camera_height_m
        half = p.path_half_width_m * px_per_m
        centres = []
        if p.path_centre in ("image", "both"):
            centres.append(self.image_width / 2 if self.image_width else (track.box[0] + track.box[2]) / 2)
        if p.path_centre in ("impact", "both"):
            observations = min_age or p.min_age
            if scale_rate is not None:
                impact = expansion_centre(track, trend or observations, scale_rate)
            else:
                impact = impact_column(track, observations)
            if impact is None:
                return False
            centres.append(impact)
        return all(track.box[0] < centre + half and track.box[2] > centre - half for centre in centres)

    def _closing(self, track: Track, min_age: int) -> bool:
        """The box bottom's rate d ln(bottom - horizon)/dt over the last ``min_age`` observations."""
        if not self.params.contact_check:
            return True
        if self.horizon_row is None or track.times is None:
            return False
        times = track.times[-min_age:]
        below = (track.history[-min_age:, 1] + track.sizes[-min_age:, 1] / 2) - self.horizon_row
        if len(times) < 3 or np.ptp(times) <= 0 or np.any(below <= 0):
            return False
        t = times - times.mean()
        rate = float(np.dot(t, np.log(below) - np.log(below).mean()) / np.dot(t, t))
        return rate > self.params.expansion_min

    def _judge(
        self,
        track: Track,
        output: float,
        sigma_a: float,
        proposed: bool,
        rate: float | None,
        min_age: int,
        scale_age: int,
        window: int,
    ) -> tuple[str | None, str | None, bool]:
        """Fig. 6 (and the "scale" rule) for one target: the rule that found it dangerous, else
        the first test it failed (``FAILED_TESTS``); and whether it is in the ego path."""
        p = self.params
        if track.missed != 0:
            return None, "unseen", False
        if not self._in_gate(track):
            return None, "gate", False
        if proposed:
            if rate is None:
                return None, "no reading", False
            in_path = self._towards(track, min_age, rate, window)
            if "scale" not in p.rules:
                return None, "no rule", in_path
            checks = (
                ("path", in_path),
                ("slow", rate > p.expansion_min),
                ("clipped", not self._clipped(track)),
                ("too wide", not self._too_wide(track)),
                ("young", track.age >= scale_age),
                ("trend", lambda: self._growth_is_significant(track, window)),
                ("descent", lambda: self._bottom_descends(track, window)),
            )
            return _first_failed("scale", checks, in_path)
        in_path = self._towards(track, min_age)
        if "network" in p.rules and output > sigma_a:
            return "network", None, in_path
        if "motion" not in p.rules:
            return None, "no rule", in_path
        checks = (
            ("young", track.age >= min_age),
            ("path", in_path),
            ("slow", lambda: self._growing(track)),
            ("closing", lambda: self._closing(track, min_age)),
            ("clipped", lambda: not self._clipped(track)),
            ("trend", lambda: self._growth_is_significant(track, min_age)),
        )
        return _first_failed("motion", checks, in_path)

    def _threats(
        self,
        tracks: tuple[Track, ...],
        behaviour: dict[int, float],
        sigma_a: float,
        scale_rates: dict[int, float | None],
        scale_spread: dict[int, tuple[float, int]],
        min_age: int,
    ) -> tuple[list[TargetAssessment], dict[int, int]]:
        """The "ttc" rule (``stages.looming.threat``): each detector's track with the foreground
        boxes under it is one threat, each other foreground track another; a threat is dangerous
        when P(TTC < ttc_max_s) >= confidence."""
        p = self.params
        ttc = p.ttc_params()
        # A detector's box wider than max_width of the image is more often the whole scene than a
        # vehicle (FastestDet on the real night-time clip: 0-415 of 426 px): it owns nothing.
        detected = [
            t for t in tracks if t.track_id in scale_rates and t.missed == 0 and not self._too_wide(t)
        ]
        owner: dict[int, int] = {}
        for track in tracks:
            if track.track_id in scale_rates or track.missed != 0:
                continue
            owners = [d for d in detected if belongs_to(track.box, d.box)]
            if owners:
                smallest = min(owners, key=lambda d: (d.box[2] - d.box[0]) * (d.box[3] - d.box[1]))
                owner[track.track_id] = smallest.track_id
        assessments = []
        streak: dict[int, int] = {}
        for track in tracks:
            output = behaviour.get(track.track_id, 0.5)
            if track.track_id in owner:
                failed = "fused"
                assessments.append(self._assessment(track, output, None, failed, 0, False, None))
                continue
            members = [t for t in tracks if owner.get(t.track_id) == track.track_id]
            reason, failed, estimate, in_path, confidence, cues = self._judge_threat(
                track, members, output, behaviour, sigma_a, scale_rates, scale_spread, min_age, ttc
            )
            previous = self._previous_streak(track)
            if reason is None and previous > 0 and in_path and confidence is not None and confidence >= 0.5:
                # Hysteresis: a threat counting towards the warning goes on counting while its TTC
                # is more likely than not under ttc_max_s (one frame at 0.89 no longer restarts it:
                # the rendered stopped lead warned at 1.3 s, not 1.9 s).
                reason, failed = "ttc", None
            count = previous + 1 if reason else 0
            streak[track.track_id] = count
            assessments.append(
                self._assessment(
                    track,
                    output,
                    reason,
                    failed,
                    count,
                    in_path,
                    estimate.ttc_s if estimate is not None else None,
                    estimate,
                    confidence,
                    cues,
                )
            )
        return assessments, streak

    def _judge_threat(
        self,
        track: Track,
        members: list[Track],
        output: float,
        behaviour: dict[int, float],
        sigma_a: float,
        scale_rates: dict[int, float | None],
        scale_spread: dict[int, tuple[float, int]],
        min_age: int,
        ttc: TTCParams,
    ) -> tuple[str | None, str | None, RateEstimate | None, bool, float | None, tuple[RateEstimate, ...]]:
        if track.missed != 0:
            return None, "unseen", None, False, None, ()
        if not self._in_gate(track):
            return None, "gate", None, False, None, ()
        # In the path: the box overlaps the straight-ahead corridor now (a hard test: where the box
        # is, is well measured; asked first, it spares the fits of every target beside the road),
        # and its point of impact is in the corridor with a probability (where it will be, from its
        # motion, is not), which scales the confidence.
        if not self._in_corridor(track, self.image_width / 2 if self.image_width else None):
            return None, "path", None, False, None, ()
        cues: list[RateEstimate] = []
        proposed = track.track_id in scale_rates
        rate = scale_rates.get(track.track_id)
        if proposed and rate is not None:
            found = scale_cue(rate, scale_spread.get(track.track_id), ttc)
            if found is not None:
                cues.append(found)
        # Widths only of a foreground box alone: a detector's box width jitters by 1-2 px at 50 m
        # (its scale change is read from the pixels instead, stages.scale), and the band under a
        # vehicle widens faster than the vehicle (on the rendered approach, band widths read a TTC
        # of 0.9-2 s at a true 2.4-3.3 s; their bottoms 2.1-3.1 s). A clipped box has no width.
        alone = not proposed and not members
        cues += box_cues(track, self.horizon_row, ttc, width_usable=alone and not self._clipped(track))
        for member in members:
            cues += box_cues(member, self.horizon_row, ttc, width_usable=False)
        estimate = fuse(cues)
        names = tuple(cues)
        if estimate is None:
            return None, "no reading", None, False, None, names
        evidence = looming_evidence(
            max([output] + [behaviour.get(m.track_id, 0.5) for m in members]), sigma_a
        )
        confidence = confidence_under(estimate, ttc.ttc_max_s, evidence, ttc.lgmd_weight)
        if self.params.path_centre in ("impact", "both"):
            confidence *= impact_probability(
                track,
                estimate,
                self._corridor_half_px(track),
                ttc.impact_window_s,
                ttc.confidence,
                self.image_width,
            )
        if proposed and self._too_wide(track):
            return None, "too wide", estimate, True, confidence, names
        if confidence >= ttc.confidence:
            return "ttc", None, estimate, True, confidence, names
        if estimate.rate <= 1.0 / ttc.ttc_max_s:
            return None, "slow", estimate, True, confidence, names
        return None, "uncertain", estimate, True, confidence, names

    @staticmethod
    def _assessment(
        track: Track,
        output: float,
        reason: str | None,
        failed: str | None,
        count: int,
        in_path: bool,
        ttc_s: float | None,
        estimate: RateEstimate | None = None,
        confidence: float | None = None,
        cues: tuple[RateEstimate, ...] = (),
    ) -> TargetAssessment:
        """One target's verdict; ``estimate``, ``confidence`` and ``cues`` from the "ttc" rule."""
        return TargetAssessment(
            track.track_id,
            track.box,
            output,
            track.direction,
            track.slope,
            reason,
            count,
            ttc_s,
            in_path,
            failed,
            estimate.ttc_band_s() if estimate is not None else None,
            confidence,
            tuple(c.cue for c in cues),
            tuple(c.rate for c in cues),
        )

    def update(
        self,
        tracks: tuple[Track, ...],
        behaviour: dict[int, float],
        ffi: float,
        T_ffi: float,
        time_s: float | None = None,
        membrane_potential: float = 0.5,
        field_spike: bool = False,
        road_cancelled: bool = True,
        scale_rates: dict[int, float | None] | None = None,
        scale_spread: dict[int, tuple[float, int]] | None = None,
    ) -> CollisionWarning:
        """``behaviour`` maps track id to its network output; ``ffi``/``T_ffi``, the whole field's
        ``membrane_potential`` and whether it spiked, from the LGMD; ``time_s`` the frame's time;
        ``road_cancelled``, whether the foreground cancelled the road (else a plain difference);
        ``scale_rates``, for the tracks a detector proposed, their scale-change rate ln(s) / dt
        (None while they have no reading): those are judged by the "scale" rule alone."""
        p = self.params
        self._road_cancelled = road_cancelled
        dt = None
        if time_s is not None and self._last_time is not None and time_s > self._last_time:
            dt = time_s - self._last_time
            # The frame interval as a slow median-like estimate, robust to one dropped frame.
            self._frame_interval = (
                dt if self._frame_interval is None else min(dt, self._frame_interval * 1.05)
            )
        self._last_time = time_s
        if p.sigma_A_rule == "ffi":
            sigma_a = p.sigma_A + (1.0 - p.sigma_A) * p.kappa * min(1.0, max(0.0, ffi / T_ffi))
        else:
            sigma_a = self._sigma_a
        min_age = self._frames(p.min_age_s, p.min_age)
        hold = self._frames(p.T_seconds, p.T)
        trend = self._frames(p.scale_trend_s, 30)
        scale_age = self._frames(p.scale_min_age_s, trend) if p.scale_min_age_s > 0 else trend
        streak: dict[int, int] = {}
        assessments = []
        scale_rates = scale_rates or {}
        if "ttc" in p.rules:
            assessments, streak = self._threats(
                tracks, behaviour, sigma_a, scale_rates, scale_spread or {}, min_age
            )
            tracks_judged: tuple[Track, ...] = ()
        else:
            tracks_judged = tracks
        for track in tracks_judged:
            output = behaviour.get(track.track_id, 0.5)
            proposed = track.track_id in scale_rates
            rate = scale_rates.get(track.track_id)
            # A detector's track is judged once scale_age old, its trends over up to ``trend``.
            window = min(trend, track.age)
            reason, failed, in_path = self._judge(
                track, output, sigma_a, proposed, rate, min_age, scale_age, window
            )
            count = self._previous_streak(track) + 1 if reason else 0
            streak[track.track_id] = count
            rate = scale_rates.get(track.track_id) if proposed else track.expansion_rate
            ttc = 1.0 / rate if rate is not None and rate > 0 else None
            assessments.append(self._assessment(track, output, reason, failed, count, in_path, ttc))
        self._streak = streak
        self._boxes = {t.track_id: t.box for t in tracks}
        warning_ids = tuple(a.track_id for a in assessments if a.dangerous_frames >= hold)
        dangerous = any(a.reason for a in assessments)
        # Caution: a target dangerous but not yet for long enough, or (the "ttc" rule) an in-path
        # threat whose TTC is more likely than not under ttc_max_s.
        caution = dangerous or any(
            a.in_path and a.confidence is not None and a.confidence >= 0.5 for a in assessments
        )
        level = 2 if warning_ids else (1 if caution else 0)
        if "field" in p.rules:
            # The paper's baseline: the network's whole-field output against its threshold.
            self._field_streak = self._field_streak + 1 if field_spike else 0
            field_level = 2 if self._field_streak >= hold else (1 if field_spike else 0)
            level = max(level, field_level)
            dangerous = dangerous or field_spike
        if p.hold_s > 0 and time_s is not None:
            if level == 2:
                self._warned_at = time_s
            elif self._warned_at is not None and time_s - self._warned_at <= p.hold_s:
                level = 2
        if p.sigma_A_rule == "adaptive" and not dangerous and dt is not None:
            # Relax towards the quiet scene's potential; a dangerous target holds it, so an
            # approaching vehicle cannot raise its own threshold.
            target = min(0.99, max(0.5, membrane_potential + p.sigma_A_margin))
            self._sigma_a += min(1.0, dt / p.sigma_A_tau_s) * (target - self._sigma_a)
        threshold = p.ttc_max_s if "ttc" in p.rules else None
        return CollisionWarning(level, sigma_a, tuple(assessments), warning_ids, threshold)
