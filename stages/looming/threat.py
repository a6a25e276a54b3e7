"""One time to collision per threat, with its uncertainty, fused from the cues the stack has
(ours, issue 31: the "ttc" rule of the ``improved_ttc`` variant).

A threat is a vehicle in the ego path: a detector's track and the foreground tracks under it (the
band the road-plane foreground leaves below a vehicle's ground contact, ``stages.looming.road``),
or a foreground track alone. Each cue gives the rate 1 / TTC with a standard error:

- **scale**: the median of the detector track's scale-change readings (``stages.scale``, Dagan et
  al. 2004), its error from their spread (``reading_error``). A reading is ln(s) / dt over
  ``scale_baseline_s``, the rate half a baseline back; it is brought to now under constant
  closing speed (1 / TTC_now = r / (1 - r lag)).
- **width** and **bottom**: a box's width, and its bottom row's distance below the horizon, are
  both proportional to 1 / Z for a vehicle on a flat road. Under a constant closing speed their
  inverse is then linear in time, y(t) = k (TTC_0 - t), so a straight-line fit of y over the last
  ``window_s`` gives the TTC now, -y(t_now) / y', with no lag (a fit of ln w, the old motion rule's,
  gives the rate at the window's middle: 0.5 s late over 1 s). The error is the fit's (the
  residuals, floored by ``edge_noise_px`` per edge), carried through the ratio, and widened by
  Student's t for few observations: a track seen 4 times is no evidence. A box touching the
  image's side gives no width (its edge is the border), only its bottom.

The cues are fused by inverse variance, and the fused error is widened by the Birge ratio when
they disagree beyond their errors: a fragment joining a box makes its width jump while its bottom
stays, and then nothing is confident.

The LGMD's response is evidence of looming, not a time: its box-restricted membrane potential above
the dynamic threshold sigma_A raises the confidence, below it lowers it, by at most
``lgmd_weight`` standard errors.

The confidence is P(TTC < ``ttc_max_s``) = Phi((r - 1 / ttc_max_s) / sigma + lgmd shift). NHTSA's
FCW confirmation test asks for an alert by TTC 2.0-2.4 s, so ``ttc_max_s`` = 2.4.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from stages.looming.tracking import Track


@dataclass(frozen=True)
class TTCParams:
    ttc_max_s: float = 2.4  # warn when the TTC is under this (NHTSA FCW: alert by TTC 2.0-2.4 s)
    confidence: float = 0.9  # ... with at least this probability
    window_s: float = 1.0  # the width and bottom fits use at most this much of a track
    min_observations: int = 4  # a cue needs this many (the t widening makes few of them weak anyway)
    edge_noise_px: float = 1.0  # least noise of a box edge, px at ``reference_width``
    lgmd_weight: float = 0.5  # the LGMD's evidence moves the confidence by at most this many sigmas
    scale_baseline_s: float = 0.33  # the detector's scale readings' baseline (its lag is half of it)
    impact_window_s: float = 0.33  # the impact column's velocity over this (impact_probability)
    reference_width: float = 640.0

    def __post_init__(self) -> None:
        if self.ttc_max_s <= 0 or not 0.5 <= self.confidence < 1.0:
            raise ValueError(
                f"ttc_max_s must be > 0 and confidence in [0.5, 1), got {self.ttc_max_s}, {self.confidence}"
            )
        if self.window_s <= 0 or self.min_observations < 3 or self.edge_noise_px <= 0:
            raise ValueError("window_s and edge_noise_px must be > 0 and min_observations >= 3")


@dataclass(frozen=True)
class RateEstimate:
    """One cue's 1 / TTC, per second, and its standard error."""

    cue: str  # "scale", "width", "bottom", or "fused"
    rate: float
    sigma: float
    observations: int

    @property
    def ttc_s(self) -> float | None:
        return 1.0 / self.rate if self.rate > 0 else None

    def ttc_band_s(self) -> tuple[float, float]:
        """The TTC one standard error either side (inf where the rate may be 0)."""
        low = 1.0 / (self.rate + self.sigma) if self.rate + self.sigma > 0 else math.inf
        high = 1.0 / (self.rate - self.sigma) if self.rate - self.sigma > 0 else math.inf
        return low, high


@functools.lru_cache(maxsize=256)
def _t_widening(observations: int, confidence: float) -> float:
    """Student's t quantile over the normal one at ``confidence``, for a line fitted to
    ``observations`` points (n - 2 degrees of freedom). Cached: scipy's quantile costs ~0.1 ms,
    and a frame asks it for every cue."""
    from scipy import stats  # scipy.stats costs ~0.3 s to import: not before the first frame needs it

    dof = max(observations - 2, 1)
    return float(stats.t.ppf(confidence, dof) / stats.norm.ppf(confidence))


def inverse_size_rate(
    times: np.ndarray, sizes: np.ndarray, noise_px: float, confidence: float
) -> RateEstimate | None:
    """1 / TTC now from ``sizes`` (px, each proportional to 1 / Z) at ``times``: a line through
    y = 1 / size, TTC = -y(t_now) / y'. None for fewer than 3 points or a non-positive size."""
    times = np.asarray(times, dtype=np.float64)
    sizes = np.asarray(sizes, dtype=np.float64)
    n = len(times)
    if n < 3 or np.ptp(times) <= 0 or np.any(sizes <= 0):
        return None
    # y scaled by the latest size: dimensionless, about 1 now.
    y = sizes[-1] / sizes
    t = times - times[-1]
    t_mean = t.mean()
    s_tt = float(np.dot(t - t_mean, t - t_mean))
    slope = float(np.dot(t - t_mean, y - y.mean()) / s_tt)
    intercept = float(y.mean() - slope * t_mean)  # y at now (t = 0)
    if intercept <= 0:
        return None
    residual = y - (intercept + slope * t)
    noise = noise_px * sizes[-1] / sizes**2  # d(1/size) = noise / size^2, scaled as y
    variance = max(float(np.dot(residual, residual)) / max(n - 2, 1), float(np.mean(noise**2)))
    var_slope = variance / s_tt
    var_now = variance * (1.0 / n + t_mean**2 / s_tt)
    cov = -variance * t_mean / s_tt
    rate = -slope / intercept
    # The delta method for -slope / intercept.
    var_rate = var_slope / intercept**2 + slope**2 * var_now / intercept**4 - 2.0 * slope * cov / intercept**3
    sigma = math.sqrt(max(var_rate, 0.0)) * _t_widening(n, confidence)
    return RateEstimate("", rate, sigma, n)


def box_cues(
    track: Track, horizon_row: float | None, params: TTCParams, width_usable: bool
) -> list[RateEstimate]:
    """The width and bottom cues of a track's last ``window_s``."""
    if track.times is None or len(track.times) < params.min_observations:
        return []
    times = np.asarray(track.times, dtype=np.float64)
    recent = times >= times[-1] - params.window_s - 1e-9
    if recent.sum() < params.min_observations:
        return []
    times = times[recent]
    cues = []
    if width_usable:
        # A width has two edges' noise.
        width = inverse_size_rate(
            times, track.sizes[recent, 0], math.sqrt(2.0) * params.edge_noise_px, params.confidence
        )
        if width is not None:
            cues.append(RateEstimate("width", width.rate, width.sigma, width.observations))
    if horizon_row is not None:
        below = track.history[recent, 1] + track.sizes[recent, 1] / 2.0 - horizon_row
        if np.all(below > 0):
            bottom = inverse_size_rate(times, below, params.edge_noise_px, params.confidence)
            if bottom is not None:
                cues.append(RateEstimate("bottom", bottom.rate, bottom.sigma, bottom.observations))
    return cues


def scale_cue(rate: float, spread: tuple[float, int] | None, params: TTCParams) -> RateEstimate | None:
    """The detector track's scale readings' median, brought from half a baseline back to now."""
    if spread is None:
        return None
    error, readings = spread
    lag = params.scale_baseline_s / 2.0
    # TTC_now = TTC_then - lag; a target already within the lag is held at a quarter of its TTC then.
    shrink = max(1.0 - rate * lag, 0.25)
    now = rate / shrink
    # The error is floored at the readings' resolution (0.005 in s over the baseline).
    sigma = max(error, 0.005 / params.scale_baseline_s) / shrink**2
    return RateEstimate("scale", now, sigma, readings)


def fuse(cues: list[RateEstimate]) -> RateEstimate | None:
    """Inverse-variance mean of the cues, its error widened by the Birge ratio sqrt(chi2 / (k - 1))
    when they disagree beyond their errors."""
    usable = [c for c in cues if c.sigma > 0 and math.isfinite(c.sigma) and math.isfinite(c.rate)]
    if not usable:
        return None
    weights = np.array([1.0 / c.sigma**2 for c in usable])
    rates = np.array([c.rate for c in usable])
    rate = float(np.dot(weights, rates) / weights.sum())
    sigma = float(1.0 / math.sqrt(weights.sum()))
    if len(usable) > 1:
        chi2 = float(np.dot(weights, (rates - rate) ** 2))
        sigma *= math.sqrt(max(1.0, chi2 / (len(usable) - 1)))
    return RateEstimate("fused", rate, sigma, sum(c.observations for c in usable))


def looming_evidence(behaviour: float, sigma_a: float) -> float:
    """The LGMD's response over the target's box against its threshold, in [-1, 1]: 1 at a
    membrane potential of 1, 0 at sigma_A, -1 at sigma_A's distance below it."""
    span = max(1.0 - sigma_a, 1e-6)
    return float(np.clip((behaviour - sigma_a) / span, -1.0, 1.0))


def confidence_under(estimate: RateEstimate, ttc_max_s: float, evidence: float, lgmd_weight: float) -> float:
    """P(TTC < ttc_max_s): Phi((rate - 1 / ttc_max_s) / sigma), shifted by the LGMD's evidence."""
    z = (estimate.rate - 1.0 / ttc_max_s) / max(estimate.sigma, 1e-9) + lgmd_weight * evidence
    return 0.5 * (1.0 + math.erf(z / math.sqrt(2.0)))


def belongs_to(band: tuple[float, float, float, float], vehicle: tuple[float, float, float, float]) -> bool:
    """Is a foreground box part of a detected vehicle: the vehicle itself, or the band its motion
    uncovers under its ground contact? Overlapping columns (half the narrower box), and a top
    between the vehicle's middle and half its height below its bottom."""
    overlap = min(band[2], vehicle[2]) - max(band[0], vehicle[0])
    narrower = min(band[2] - band[0], vehicle[2] - vehicle[0])
    if narrower <= 0 or overlap < 0.5 * narrower:
        return False
    height = vehicle[3] - vehicle[1]
    centre = (band[1] + band[3]) / 2.0
    return vehicle[1] <= centre <= vehicle[3] + 0.5 * height


def impact_probability(
    track: Track,
    estimate: RateEstimate,
    half_width_px: float,
    window_s: float,
    confidence: float,
    image_width: float | None = None,
) -> float:
    """P(the target passes within ``half_width_px`` of the camera's line), from the column its
    image expands about: points of the target move at r (x - x0), so its centre's velocity v over
    the last ``window_s`` (a fitted line, at the window's middle x_m) and the fused rate r give
    x0 = x_m - v / r, each with its error. A point of the box at column x reaches the camera's
    plane at (Z / f)(x - x0), so the target hits when x0 lies within the box (as it was at the
    window's middle) widened by the half width. With few observations or a rate barely above 0,
    x0 is uncertain and the probability is what the box covers of its spread, not a yes or no. A
    box cut by the image's side (``image_width``) is followed by its other edge: the cut one is
    the border (the rendered oncoming truck, its box cut at the left, read x0 in the path).

    The window is 1/3 s (``TTCParams.impact_window_s``), not the cues' 1 s: a vehicle passing
    beside the camera speeds up across the image, so a 1 s velocity is low and puts x0 in the
    path. On the rendered oncoming truck (seeds 0-5) 1 s warned on 2 seeds (89 frames), 1/3 s on
    1 (31 frames). On the tuning half of the real clips 1 s caught one crash more (the DAD scooter
    crossing, 1.95 s of lead); the rendered drives' truth decided, as false alarms are what users
    hate most."""
    if track.times is None or estimate.rate <= 0:
        return 0.0
    times = np.asarray(track.times, dtype=np.float64)
    recent = times >= times[-1] - window_s - 1e-9
    times = times[recent]
    centres = np.asarray(track.history[recent, 0], dtype=np.float64)
    half_sizes = np.asarray(track.sizes[recent, 0], dtype=np.float64) / 2.0
    x_now = (track.box[0] + track.box[2]) / 2.0
    cut_left = bool(np.any(centres - half_sizes <= 1.0))
    cut_right = image_width is not None and bool(np.any(centres + half_sizes >= image_width - 1.0))
    if cut_left != cut_right:  # follow the edge in view
        centres = centres - half_sizes if cut_right else centres + half_sizes
        x_now = track.box[0] if cut_right else track.box[2]
    n = len(times)
    if n < 3 or np.ptp(times) <= 0:
        x_left, x_right = track.box[0] - half_width_px, track.box[2] + half_width_px
        return 1.0 if x_left <= x_now <= x_right else 0.0
    t = times - times.mean()
    s_tt = float(np.dot(t, t))
    x_middle = float(centres.mean())
    velocity = float(np.dot(t, centres - x_middle) / s_tt)
    residual = centres - x_middle - velocity * t
    var_velocity = float(np.dot(residual, residual)) / max(n - 2, 1) / s_tt
    var_velocity *= _t_widening(n, confidence) ** 2
    x0 = x_middle - velocity / estimate.rate
    shift = x_middle - x_now
    x_left, x_right = track.box[0] + shift - half_width_px, track.box[2] + shift + half_width_px
    sigma = math.sqrt(var_velocity / estimate.rate**2 + velocity**2 * estimate.sigma**2 / estimate.rate**4)
    if sigma <= 1e-9:
        return 1.0 if x_left <= x0 <= x_right else 0.0

    def below(x: float) -> float:
        return 0.5 * (1.0 + math.erf((x - x0) / (sigma * math.sqrt(2.0))))

    return max(0.0, below(x_right) - below(x_left))
