"""Lane markings: vertical edges, positive/negative edge pairs and the inner edge of each boundary.

Lee & Park, "Rearview Camera-Based Blind-Spot Detection and Lane Change Assistance System for
Autonomous Vehicles", Appl. Sci. 15 (2025) 419, lane detection:

* formula 1, the horizontal gradient of the grey image, ``cv2.Sobel(dx=1)``: a dark to bright
  transition going right is a positive edge, bright to dark a negative one. ``edge_strength`` is
  |gradient|, the grey-level step of a sharp edge.
* edge pairs: on one row, a positive edge followed to the right, within [w_min, w_max] pixels, by a
  negative edge is a marking candidate (a bright stripe on darker asphalt).
* the inner edge of an ego-lane marking is the point used for fitting: the negative (right) edge of
  the left marking and the positive (left) edge of the right one. The adjacent boundaries use the
  edge of the same polarity as the ego boundary on their side (the edge facing the adjacent lane).
* formula 2, the search region around a tracked boundary's prediction, per row:
  W_d = (d_c + d_Kp) + C_d, the window's half-width. We read d_c as the last measured frame's
  miss, |prediction - measurement| at that row (how wrong the tracker was; beyond the rows the
  measurement had points, its value at the nearest such row), d_Kp as the change the Kalman
  filter predicts for this frame, |x_pred(t) - x_est(t-1)| at that row (how far the lane is
  expected to move), and C_d as a constant margin. Without a tracked boundary the whole lower
  image is searched (``search_windows["seed"]``).

Choices where the paper is vague or, on our data, wrong:

* the kernel is Sobel's ``ksize=1`` [-1, 0, 1] (applied with ``cv2.filter2D``, the same values
  three times faster on the gathered rows), not the 3x3 Sobel: the 3x3 kernel also averages the
  rows above and below, and a slanted marking (an adjacent boundary runs at ~4 px per row in a
  640 px frame) came out as three ghost stripes 4 px apart, each a pair; the fits picked ghosts
  and the adjacent boundaries were 3-4 px off (now < 1 px). Markings stand 50-150 grey levels
  above the asphalt, so the 3x3 kernel's extra noise suppression is not needed.
* [w_min, w_max] per row, not one pixel range: a marking's image width shrinks towards the horizon
  (perspective), from ~25 px at the bottom to ~2 px at 35 m in a 640x360 frame, so one range is
  either blind far away or full of texture pairs near. The range is marking_width_min_m ..
  marking_width_max_m on the road (0.10-0.30 m) at the row's distance, from the camera and its
  calibrated pitch, the road width of one pixel taken at 17 columns so a fisheye's compression
  towards the edges is covered, with a floor of ``w_floor_px`` (the [-1, 0, 1] kernel puts the
  two edges of a 1 px line 2 px apart) and a pixel of slack either side. The same parameters run
  at 640x360, 960x540 and 1280x720 (tests/test_lanes.py).
* C_d is in metres on the road, not pixels, for the same reason, converted where the boundary is
  predicted (row and column: a fisheye's road is compressed towards the image sides); a boundary
  just found, or only predicted from the ego lane, gets the wider ``C_d_seed`` (its prediction has
  not been checked against a measurement yet); W_d is capped at ``W_d_max_m``.
* edge threshold: max(edge_floor, edge_factor x the edge_percentile-th percentile of
  edge_strength over the searched rows), one value per frame. Markings cover a few percent of a
  row, so the percentile follows the asphalt texture and the sensor noise (contrast, blur, fog),
  and the floor stops a flat image from turning noise into edges.
* only every ``row_step``-th row is searched: 2 for a 360-row image, and the step grows with the
  height (4 at 720 rows) so the same road rows are searched at every resolution and the cost
  grows with the width only (bench/bench_bsd.py times the stage; ~3.2 ms per 1280x720 frame, all
  of LaneTracker.update, on the project's 2-core machine).
* rows: from the row ``far_distance_m`` (35 m) ahead to the bottom; beyond it a marking is under
  2 px wide and the pairs are mostly noise.
* edges are located to sub-pixel precision (the parabola through the gradient peak and its two
  neighbours): the TuSimple threshold is 10 px at 640 px width.
* seeding (nothing tracked): every pair centre is projected onto the road, and the road model
  X(Z) = X0 + psi Z + kappa Z^2 / 2 shared by all boundaries (lanes are parallel) is found by a
  grid search over the camera pitch (calibrated +- 2 ``seed_sigma_pitch``), heading psi and
  curvature kappa that makes the histogram of X0 most concentrated, then refined by weighted,
  robust least squares with a heading prior; the ego boundaries are the strongest peaks either
  side of the camera a lane width apart, the adjacent ones the peaks a lane width further out
  (``RoadSeed``). A histogram of the near pairs alone (the first version) put a curve's
  boundaries on straight lines, 20-50 px off far away for the first ~10 frames; without the
  pitch search a rear fisheye 0.014 rad off its calibrated pitch was seeded with its ego
  boundaries at -1.36 and +2.64 m instead of +-1.75 m. ``lane_tracking`` then re-searches the
  seed frame ``seed_passes`` times with windows around the new fits.
* a pair inside two windows (they overlap towards the horizon) goes to the nearer prediction, in
  units of each window's half-width, so two boundaries never share a point.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import cv2
import numpy as np

from stages.blindspot.lens import undistort_normalized
from stages.camera import CameraModel

Role = str  # one of ROLES
ROLES: tuple[str, ...] = ("adjacent_left", "ego_left", "ego_right", "adjacent_right")
LEFT_ROLES = frozenset({"adjacent_left", "ego_left"})
_GEOMETRY_COLUMNS = 17
_SEED_GRID = 17  # headings x curvatures tried when seeding
_SOBEL_DX = np.array([[-1.0, 0.0, 1.0]], np.float32)  # cv2.Sobel's dx = 1, ksize = 1 kernel


@dataclass(frozen=True)
class MarkingParams:
    """Edge-pair search parameters (formula 1 and 2 of Lee & Park 2025); distances on the road."""

    marking_width_min_m: float = 0.10  # narrowest marking, m
    marking_width_max_m: float = 0.30  # widest marking, m
    w_floor_px: float = 2.0  # w_min never below this (a 1 px line's two edges are 2 px apart)
    edge_percentile: float = 90.0  # percentile of edge_strength the threshold follows
    edge_factor: float = 2.5  # threshold = edge_factor x that percentile ...
    edge_floor: float = 10.0  # ... but never below this step, grey levels
    row_step: int = 2  # search every row_step-th row of a 360-row image (scaled with the height)
    far_distance_m: float = 35.0  # rows up to this distance ahead are searched and fitted
    C_d: float = 0.25  # formula 2 constant margin, m on the road (converted per row)
    C_d_min_px: float = 3.0  # the margin is never narrower than this
    C_d_seed: float = 0.6  # margin around a just-found or ego-predicted boundary, m
    W_d_max_m: float = 1.5  # half-width cap of a search window, m on the road
    seed_bin_m: float = 0.2  # lateral histogram bin for seeding, m
    seed_min_fraction: float = 0.03  # a seed peak needs pairs on this fraction of the searched rows
    seed_heading_max: float = 0.1  # seeding tries road headings within +-this, rad
    seed_curvature_max: float = 1.0 / 150.0  # and curvatures within +-this, 1/m
    seed_tolerance: float = 0.012  # a pair belongs to a seeded boundary within this x its distance, m/m
    seed_heading_sigma: float = 0.01  # prior std of the road heading when seeding, rad
    seed_sigma_pitch: float = 0.01  # the camera's pitch may be this far off the calibrated one, rad
    lane_width_min_m: float = 2.4  # plausible lane widths (centre to centre), m
    lane_width_max_m: float = 5.0
    seed_passes: int = 3  # after seeding, re-search the same frame around the new fits this often

    def __post_init__(self) -> None:
        if not 0 < self.marking_width_min_m < self.marking_width_max_m:
            raise ValueError(
                f"need 0 < marking_width_min_m < marking_width_max_m, got "
                f"{self.marking_width_min_m}, {self.marking_width_max_m}"
            )
        if self.w_floor_px < 1:
            raise ValueError(f"w_floor_px must be >= 1, got {self.w_floor_px}")
        if not 0 < self.edge_percentile < 100:
            raise ValueError(f"edge_percentile must be in (0, 100), got {self.edge_percentile}")
        if self.edge_factor <= 0 or self.edge_floor < 0:
            raise ValueError(
                f"need edge_factor > 0, edge_floor >= 0, got {self.edge_factor}, {self.edge_floor}"
            )
        if self.row_step < 1:
            raise ValueError(f"row_step must be >= 1, got {self.row_step}")
        if self.far_distance_m <= 0:
            raise ValueError(f"far_distance_m must be positive, got {self.far_distance_m}")
        if self.seed_heading_max < 0 or self.seed_curvature_max < 0 or self.seed_tolerance < 0:
            raise ValueError("seed_heading_max, seed_curvature_max and seed_tolerance must be >= 0")
        if self.seed_heading_sigma <= 0 or self.seed_sigma_pitch < 0:
            raise ValueError("seed_heading_sigma must be positive and seed_sigma_pitch >= 0")
        if self.C_d < 0 or self.C_d_seed < 0 or self.C_d_min_px < 0 or self.W_d_max_m <= 0:
            raise ValueError("C_d, C_d_seed and C_d_min_px must be >= 0 and W_d_max_m > 0")
        if self.seed_bin_m <= 0 or not 0 < self.seed_min_fraction < 1:
            raise ValueError(
                f"need seed_bin_m > 0 and 0 < seed_min_fraction < 1, got {self.seed_bin_m}, "
                f"{self.seed_min_fraction}"
            )
        if self.seed_passes < 0:
            raise ValueError(f"seed_passes must be >= 0, got {self.seed_passes}")
        if not 0 < self.lane_width_min_m < self.lane_width_max_m:
            raise ValueError(
                f"need 0 < lane_width_min_m < lane_width_max_m, got {self.lane_width_min_m}, "
                f"{self.lane_width_max_m}"
            )


def ground_hits(camera: CameraModel, px: np.ndarray, pitch_rad: float) -> tuple[np.ndarray, np.ndarray]:
    """(longitudinal, lateral) road coordinates, m, of input pixels (N, 2) in the camera-level frame.

    NaN where the ray misses the road (at or above the horizon). Formula 6 of the paper; the public
    entry point is ``vanishing.ground_distance``, the search tables and seeding use it from here.
    """
    xy = undistort_normalized(camera, px)
    c, s = np.cos(pitch_rad), np.sin(pitch_rad)
    # The ray (x, y, 1) turned from camera to level axes by R(pitch)^T (R as
    # CameraModel.rotation_level_to_camera); it meets the road y = h at scale h / y_level.
    down = c * xy[:, 1] + s
    forward = -s * xy[:, 1] + c
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.where(down > 1e-9, camera.mounting_height_m / down, np.nan)
    return scale * forward, scale * xy[:, 0]


class MarkingGeometry:
    """Per-row search tables that depend only on the camera and its calibrated pitch."""

    def __init__(self, camera: CameraModel, params: MarkingParams) -> None:
        self.camera = camera
        h, w = camera.height, camera.width
        rows = np.arange(h, dtype=np.float64)
        cols = np.linspace(0.0, w - 2.0, _GEOMETRY_COLUMNS)
        uu, vv = np.meshgrid(cols, rows)
        px = np.column_stack([uu.ravel(), vv.ravel()])
        z0, x0 = ground_hits(camera, px, camera.pitch_rad)
        _, x1 = ground_hits(camera, px + [1.0, 0.0], camera.pitch_rad)
        with np.errstate(divide="ignore", invalid="ignore"):
            # Pixels per metre across the road along each row: how many columns a 1 m wide
            # stripe parallel to the viewing direction covers.
            per_m = (1.0 / np.abs(x1 - x0)).reshape(h, _GEOMETRY_COLUMNS)
        z_centre, _ = ground_hits(camera, np.column_stack([np.full(h, camera.cx), rows]), camera.pitch_rad)
        ok = np.isfinite(z_centre) & (z_centre > 0) & (z_centre <= params.far_distance_m)
        ok &= np.isfinite(per_m).any(axis=1)
        first = int(np.argmax(ok)) if ok.any() else h
        first = max(first, 1)
        # Sampled rows, bottom row always included so the near field is never skipped.
        # The step is given for a 360-row image and grows with the height: the same rows of the
        # road are searched at every resolution, and the cost grows with the width only.
        self.row_step = max(1, round(params.row_step * h / 360.0))
        self.rows = np.arange(h - 1, first - 1, -self.row_step)[::-1].astype(np.int64)
        self.first_row = int(self.rows[0]) if self.rows.size else h
        # For the display image: the searched row nearest to each image row from first_row down.
        below = np.arange(self.first_row, h)
        self.display_index = np.clip(
            np.round((below - self.first_row) / self.row_step), 0, self.rows.size - 1
        )
        self.display_index = self.display_index.astype(np.int64)
        per_m = per_m[self.rows]
        lo = np.nanmin(np.where(np.isfinite(per_m), per_m, np.nan), axis=1)
        hi = np.nanmax(np.where(np.isfinite(per_m), per_m, np.nan), axis=1)
        self.px_per_m = per_m[:, _GEOMETRY_COLUMNS // 2]
        self.px_per_m = np.where(np.isfinite(self.px_per_m), self.px_per_m, lo)
        # Per row and sampled column (a fisheye compresses the road towards the image sides).
        self._per_m_columns = np.where(np.isfinite(per_m), per_m, lo[:, None])
        self._column_step = (w - 2.0) / (_GEOMETRY_COLUMNS - 1)
        self._row_index = np.arange(self.rows.size)
        # One pixel of slack either side: anti-aliasing and the kernel blur the edges.
        self.w_min = np.maximum(params.w_floor_px, lo * params.marking_width_min_m - 1.0)
        self.w_max = np.maximum(params.w_floor_px + 1.0, hi * params.marking_width_max_m + 1.0)
        self.distance = z_centre[self.rows]

    def px_per_m_at(self, x: np.ndarray) -> np.ndarray:
        """Pixels per metre across the road on the searched rows at columns x, (R,) or (K, R); NaN at NaN."""
        x = np.asarray(x, dtype=np.float64)
        # Linear interpolation between the sampled columns (NaN rows look at column 0, then NaN out).
        f = np.minimum(
            np.maximum(np.where(np.isnan(x), 0.0, x) / self._column_step, 0.0), _GEOMETRY_COLUMNS - 1.0
        )
        i = np.minimum(f.astype(np.int64), _GEOMETRY_COLUMNS - 2)
        w = f - i
        per_m = (
            self._per_m_columns[self._row_index, i] * (1.0 - w)
            + self._per_m_columns[self._row_index, i + 1] * w
        )
        return np.where(np.isnan(x), np.nan, per_m)


@dataclass(frozen=True)
class SearchWindow:
    """Where one boundary is looked for: centre and half-width (W_d) on each searched row, input px.

    Arrays are aligned with ``MarkingGeometry.rows``; NaN where the boundary is not searched.
    """

    rows: np.ndarray  # (R,) the searched rows
    x_centre: np.ndarray  # (R,) predicted x, NaN off the prediction
    half_width: np.ndarray  # (R,) W_d of formula 2, NaN off the prediction

    def as_array(self) -> np.ndarray:
        """(K, 3): row, x_lo, x_hi of the rows it covers, for drawing."""
        on = np.isfinite(self.x_centre)
        x, w = self.x_centre[on], self.half_width[on]
        return np.column_stack([self.rows[on], x - w, x + w])


def window_half_width(d_c: np.ndarray, d_Kp: np.ndarray, C_d: np.ndarray) -> np.ndarray:  # noqa: N803
    """Formula 2: W_d = (d_c + d_Kp) + C_d, all in pixels on each row."""
    return (np.abs(d_c) + np.abs(d_Kp)) + C_d


@dataclass(frozen=True)
class LaneMarkings:
    """What the marking search found in one frame (input-frame pixels), everything a viewer draws."""

    edge_strength: np.ndarray  # (H, W) uint8 |horizontal gradient|: each searched row over its step, 0 above
    edge_threshold: float  # on the edge_strength scale
    pairs: np.ndarray  # (N, 4) float32: row, x_positive, x_negative, strength
    inner_points: Mapping[str, np.ndarray]  # role -> (M, 2) x, y of the inner edges used for fitting
    outer_points: Mapping[str, np.ndarray]  # role -> (M, 2) the other edge of the same pairs
    search_windows: Mapping[str, np.ndarray]  # role (or "seed": whole lower image) -> (K, 3) row, x_lo, x_hi
    seeded: bool = False  # nothing was tracked: the whole lower image was searched
    seed: RoadSeed | None = None  # the road model the boundaries were seeded from


def _edges(
    gx: np.ndarray, strength: np.ndarray, thr: float
) -> tuple[tuple[np.ndarray, ...], tuple[np.ndarray, ...]]:
    """Positive and negative edges of the sampled rows: (row index, sub-pixel column, |strength|) each.

    An edge is a local extremum of gx along the row with |gx| above thr, located to sub-pixel
    precision by the parabola through it and its two neighbours.
    """
    # flatnonzero on the whole (contiguous) array is several times faster than a 2-D nonzero.
    r, c = np.divmod(np.flatnonzero(strength > thr), strength.shape[1])
    inner = (c > 0) & (c < strength.shape[1] - 1)
    r, c = r[inner], c[inner]
    g = gx[r, c].astype(np.float32)
    # Both polarities at once: an edge is a local maximum of |gx| along the row with its sign kept.
    sign = np.sign(g)
    v, lv, rv = sign * g, sign * gx[r, c - 1], sign * gx[r, c + 1]
    keep = (v >= lv) & (v > rv)
    r, c, sign, v, lv, rv = r[keep], c[keep], sign[keep], v[keep], lv[keep], rv[keep]
    denom = lv - 2.0 * v + rv
    with np.errstate(divide="ignore", invalid="ignore"):
        offset = np.where(denom < 0, 0.5 * (lv - rv) / denom, 0.0)
    x = c + np.clip(offset, -0.5, 0.5)
    pos = sign > 0
    neg = ~pos
    return (r[pos], x[pos], v[pos]), (r[neg], x[neg], v[neg])


def find_pairs(
    gx: np.ndarray, strength: np.ndarray, thr: float, w_min: np.ndarray, w_max: np.ndarray
) -> np.ndarray:
    """Edge pairs on the sampled rows of gx (R, W): (N, 4) row index, x_pos, x_neg, strength (grey levels).

    ``strength`` is |gx| as uint8 (saturated), used to find the candidates quickly.
    """
    (rp, xp, sp), (rn, xn, sn) = _edges(gx, strength, thr)
    if rp.size == 0 or rn.size == 0:
        return np.zeros((0, 4))
    span = float(gx.shape[1] + w_max.max() + 8.0)
    # Row-major keys: one sorted array holds every row's negative edges in order.
    key_n = rn * span + xn
    lo = rp * span + xp + w_min[rp]
    hi = rp * span + xp + w_max[rp]
    j = np.searchsorted(key_n, lo, side="left")
    ok = j < key_n.size
    j = np.where(ok, j, 0)
    ok &= key_n[j] <= hi
    p_idx, n_idx = np.flatnonzero(ok), j[ok]
    if p_idx.size == 0:
        return np.zeros((0, 4))
    # A negative edge pairs with at most one positive edge: the nearest one to its left.
    order = np.lexsort((-xp[p_idx], n_idx))
    p_idx, n_idx = p_idx[order], n_idx[order]
    first = np.concatenate([[True], n_idx[1:] != n_idx[:-1]])
    p_idx, n_idx = p_idx[first], n_idx[first]
    strength = np.minimum(sp[p_idx], sn[n_idx])
    return np.column_stack([rp[p_idx], xp[p_idx], xn[n_idx], strength])


def _threshold(strength_rows: np.ndarray, params: MarkingParams) -> float:
    """max(edge_floor, edge_factor x percentile) of the uint8 edge strength, from its histogram."""
    # Every other row and fourth column of the searched rows is plenty for a percentile.
    hist = cv2.calcHist([np.ascontiguousarray(strength_rows[::2, ::4])], [0], None, [256], [0, 256])[:, 0]
    cdf = np.cumsum(hist)
    level = float(np.searchsorted(cdf, cdf[-1] * params.edge_percentile / 100.0))
    return max(params.edge_floor, params.edge_factor * level)


def _assign_to_windows(pairs: np.ndarray, windows: Mapping[str, SearchWindow]) -> dict[str, np.ndarray]:
    """Pair indices per role: inside the role's window, nearest to its prediction, one per row."""
    roles = list(windows)
    n = pairs.shape[0]
    if n == 0 or not roles:
        return {role: np.zeros(0, np.int64) for role in roles}
    row_idx = pairs[:, 0].astype(np.int64)
    centre = np.stack([windows[r].x_centre for r in roles])[:, row_idx]
    half = np.stack([windows[r].half_width for r in roles])[:, row_idx]
    left = np.array([r in LEFT_ROLES for r in roles])
    inner = np.where(left[:, None], pairs[None, :, 2], pairs[None, :, 1])
    with np.errstate(invalid="ignore"):
        cost = np.abs(inner - centre) / half
    cost = np.where(cost <= 1.0, cost, np.inf)
    best = np.argmin(cost, axis=0)
    best_cost = cost[best, np.arange(n)]
    idx = np.flatnonzero(np.isfinite(best_cost))
    # One pair per role and row: the cheapest.
    key = best[idx] * (int(row_idx.max()) + 1) + row_idx[idx]
    idx = idx[np.lexsort((best_cost[idx], key))]
    key = best[idx] * (int(row_idx.max()) + 1) + row_idx[idx]
    first = np.ones(idx.size, bool)
    first[1:] = key[1:] != key[:-1]
    idx = idx[first]
    return {role: idx[best[idx] == k] for k, role in enumerate(roles)}


@dataclass(frozen=True)
class RoadSeed:
    """The road found by seeding: marking centres at X(Z) = X0_k + psi Z + kappa Z^2 / 2 on the road."""

    heading: float  # psi, rad: the road's direction relative to the camera's, > 0 towards the image right
    curvature: float  # kappa, 1/m, > 0 bending towards the image right
    offsets_m: Mapping[str, float]  # role -> X0, the marking centre's lateral offset at the camera, m
    pitch_sigma: float  # how far the camera's pitch may still be from ``pitch_rad``, rad
    pitch_rad: float  # the camera pitch the road model was found at (its projection onto the road)

    def lateral(self, role: str, z: np.ndarray) -> np.ndarray:
        """X of a boundary's marking centre at road distances z."""
        z = np.asarray(z, dtype=np.float64)
        return self.offsets_m[role] + self.heading * z + 0.5 * self.curvature * z * z


def _peaks(hist: np.ndarray, centres: np.ndarray, minimum: float) -> tuple[np.ndarray, np.ndarray]:
    """Positions and heights of the local maxima of a (smoothed) histogram at or above ``minimum``."""
    is_peak = (hist >= np.roll(hist, 1)) & (hist > np.roll(hist, -1)) & (hist >= minimum)
    return centres[is_peak], hist[is_peak]


def _choose_boundaries(peaks: np.ndarray, score: np.ndarray, params: MarkingParams) -> dict[str, float]:
    """The ego pair (strongest two peaks either side of the camera a lane width apart) and the
    adjacent boundaries (the peaks about a lane width further out)."""
    best = None
    for i in np.flatnonzero(peaks < 0):
        for j in np.flatnonzero(peaks > 0):
            width = peaks[j] - peaks[i]
            if params.lane_width_min_m <= width <= params.lane_width_max_m:
                total = score[i] + score[j]
                if best is None or total > best[0]:
                    best = (total, float(peaks[i]), float(peaks[j]))
    if best is None:
        return {}
    _, left, right = best
    found = {"ego_left": left, "ego_right": right}
    width = right - left
    for role, origin, sign in (("adjacent_left", left, -1.0), ("adjacent_right", right, 1.0)):
        gap = sign * (peaks - origin)
        cand = np.flatnonzero((gap >= params.lane_width_min_m) & (gap <= params.lane_width_max_m))
        if cand.size:
            found[role] = float(peaks[cand[np.argmin(np.abs(gap[cand] - width))]])
    return found


def _lateral_histograms(
    z: np.ndarray, x: np.ndarray, grid_psi: np.ndarray, grid_kappa: np.ndarray, params: MarkingParams
) -> np.ndarray:
    """Per (psi, kappa) grid point, the 3-bin smoothed histogram of X0 = X - psi Z - kappa Z^2 / 2."""
    reach = 1.5 * params.lane_width_max_m
    n_bins = int(np.ceil(2.0 * reach / params.seed_bin_m))
    x0 = x[None, :] - grid_psi[:, None] * z[None, :] - 0.5 * grid_kappa[:, None] * (z * z)[None, :]
    b = np.floor((x0 + reach) / params.seed_bin_m).astype(np.int64)
    inside = (b >= 0) & (b < n_bins)
    combo = np.broadcast_to(np.arange(grid_psi.size)[:, None], b.shape)
    hist = np.bincount((combo * n_bins + b)[inside], minlength=grid_psi.size * n_bins).reshape(-1, n_bins)
    hist = hist.astype(np.float64)
    smooth = hist.copy()
    smooth[:, 1:] += hist[:, :-1]
    smooth[:, :-1] += hist[:, 1:]
    return smooth


def _seed(
    pairs: np.ndarray, geometry: MarkingGeometry, params: MarkingParams
) -> tuple[dict[str, np.ndarray], RoadSeed | None]:
    """Pair indices per role from a road model fitted to every pair of the lower image.

    The pair centres are projected onto the road; for each camera pitch (the calibrated one
    +- 2 ``seed_sigma_pitch``), heading psi and curvature kappa on a grid, X0 = X - psi Z -
    kappa Z^2 / 2 is histogrammed and the grid point with the most concentrated histogram (largest
    sum of squares) is the road; its peaks are the boundaries, all sharing psi and kappa (lanes are
    parallel). The pitch is searched because a vibrating low camera's far pairs land metres off on
    the road: on a rear fisheye 0.014 rad off the calibrated pitch, the seed put the ego boundaries
    at -1.36 and +2.64 m instead of +-1.75 m.
    """
    camera = geometry.camera
    rows = geometry.rows[pairs[:, 0].astype(np.int64)].astype(np.float64)
    centre = np.column_stack([0.5 * (pairs[:, 1] + pairs[:, 2]), rows])
    psi = np.linspace(-params.seed_heading_max, params.seed_heading_max, _SEED_GRID)
    kappa = np.linspace(-params.seed_curvature_max, params.seed_curvature_max, _SEED_GRID)
    grid_psi, grid_kappa = (g.ravel() for g in np.meshgrid(psi, kappa, indexing="ij"))
    step = params.seed_sigma_pitch
    # Coarse pitches, then finer ones around the best.
    coarse = [k * step for k in (-2, -1, 0, 1, 2)] if step > 0 else [0.0]
    best: tuple[float, float, int, np.ndarray] | None = None
    for deltas in (coarse, [0.5 * step, -0.5 * step, 0.25 * step, -0.25 * step] if step > 0 else []):
        base = 0.0 if best is None else best[1]
        for delta in deltas:
            z, x = ground_hits(camera, centre, camera.pitch_rad + base + delta)
            ok = np.isfinite(z) & (z > 0)
            if not ok.any():
                continue
            smooth = _lateral_histograms(z[ok], x[ok], grid_psi, grid_kappa, params)
            scores = np.sum(smooth * smooth, axis=1)
            k = int(np.argmax(scores))
            if best is None or scores[k] > best[0]:
                best = (float(scores[k]), base + delta, k, smooth[k])
    if best is None:
        return {}, None
    _, delta, k, hist = best
    reach = 1.5 * params.lane_width_max_m
    centres = -reach + (np.arange(hist.size) + 0.5) * params.seed_bin_m
    peaks, score = _peaks(hist, centres, max(3.0, params.seed_min_fraction * geometry.rows.size))
    found = _choose_boundaries(peaks, score, params)
    if not found:
        return {}, None
    pitch = camera.pitch_rad + delta
    z, x = ground_hits(camera, centre, pitch)
    use = np.flatnonzero(np.isfinite(z) & (z > 0))
    zu, xu = z[use], x[use]
    seed = RoadSeed(float(grid_psi[k]), float(grid_kappa[k]), found, 0.25 * step, pitch)
    # Far pairs land less precisely (a row spans metres there): the tolerance grows with distance.
    tol = np.maximum(max(2.0 * params.seed_bin_m, params.marking_width_max_m), params.seed_tolerance * zu)
    for _ in range(2):
        chosen = _seed_members(seed, zu, xu, pairs[use, 0], tol)
        seed = _refine_seed(seed, chosen, zu, xu, params, camera.mounting_height_m)
    chosen = _seed_members(seed, zu, xu, pairs[use, 0], tol)
    return {role: use[idx] for role, idx in chosen.items()}, seed


def _seed_members(
    seed: RoadSeed, z: np.ndarray, x: np.ndarray, row: np.ndarray, tol: np.ndarray
) -> dict[str, np.ndarray]:
    """Indices of the pairs within ``tol`` of each seeded boundary, the nearest one per row."""
    out: dict[str, np.ndarray] = {}
    for role in seed.offsets_m:
        dist = np.abs(x - seed.lateral(role, z))
        idx = np.flatnonzero(dist <= tol)
        idx = idx[np.lexsort((dist[idx], row[idx]))]
        keep = np.ones(idx.size, bool)
        keep[1:] = row[idx][1:] != row[idx][:-1]
        out[role] = idx[keep]
    return out


def _refine_seed(
    seed: RoadSeed,
    chosen: dict[str, np.ndarray],
    z: np.ndarray,
    x: np.ndarray,
    params: MarkingParams,
    mounting_height_m: float,
) -> RoadSeed:
    """Weighted least squares for every X0_k and the shared psi, kappa from the boundaries' pairs.

    A pair's lateral position is uncertain by ~3 cm plus 0.3 % of its distance (a row spans more
    road far away) plus what a pitch error of ``seed_sigma_pitch`` does to it (far points of a low
    camera move metres), reweighted (Cauchy) three times so a stray pair does not count, and the heading
    has a prior of 0 +- ``seed_heading_sigma`` (vehicles drive along their lane): without it, a
    frame whose near field has no marking trades heading against offset and curvature freely.
    """
    roles = [r for r in seed.offsets_m if chosen[r].size]
    idx = np.concatenate([chosen[r] for r in roles]) if roles else np.zeros(0, np.int64)
    if idx.size < len(roles) + 2:
        return seed
    n = len(roles)
    design = np.zeros((idx.size + 1, n + 2))
    target = np.zeros(idx.size + 1)
    start = 0
    for k, role in enumerate(roles):
        design[start : start + chosen[role].size, k] = 1.0
        start += chosen[role].size
    zi = z[idx]
    design[:-1, -2] = zi
    design[:-1, -1] = 0.5 * zi**2
    target[:-1] = x[idx]
    # A pitch error d scales a far point's road position by ~ Z d / h: |X| Z d / h across the road.
    sigma = 0.03 + 0.003 * zi + np.abs(x[idx]) * zi * params.seed_sigma_pitch / mounting_height_m
    weight = np.empty(idx.size + 1)
    weight[-1] = 1.0 / params.seed_heading_sigma
    design[-1, -2] = 1.0  # the heading prior: psi = 0
    robust = np.ones(idx.size)
    for _ in range(3):
        # Cauchy reweighting: one stray pair near the vehicle must not set the heading.
        weight[:-1] = robust / sigma
        sol = np.linalg.lstsq(design * weight[:, None], target * weight, rcond=None)[0]
        residual = (design[:-1] @ sol - target[:-1]) / sigma
        robust = 1.0 / (1.0 + (residual / 2.0) ** 2)
    offsets = dict(seed.offsets_m)
    offsets.update({role: float(sol[k]) for k, role in enumerate(roles)})
    return RoadSeed(float(sol[-2]), float(sol[-1]), offsets, seed.pitch_sigma, seed.pitch_rad)


def detect_markings(
    gray: np.ndarray,
    geometry: MarkingGeometry,
    params: MarkingParams,
    windows: Mapping[str, SearchWindow] | None,
) -> LaneMarkings:
    """Edge pairs on the sampled rows and the inner-edge points of each boundary. ``gray`` is the
    grey frame, or the BGR frame, of which only the sampled rows are converted (the same values).

    ``windows``: a search window per tracked (or predicted) boundary; None searches the whole lower
    image and seeds the boundaries from the lateral histogram.
    """
    if gray.ndim != 2 and not (gray.ndim == 3 and gray.shape[2] == 3):
        raise ValueError(f"gray must be a HxW grey or HxWx3 BGR image, got shape {gray.shape}")
    h, w = gray.shape[:2]
    if (w, h) != (geometry.camera.width, geometry.camera.height):
        raise ValueError(
            f"image {w}x{h} does not match the camera {geometry.camera.width}x{geometry.camera.height}"
        )
    rows = geometry.rows
    edge_strength = np.zeros((h, w), np.uint8)
    if rows.size == 0:
        empty = {role: np.zeros((0, 2)) for role in ROLES}
        return LaneMarkings(
            edge_strength, 0.0, np.zeros((0, 4), np.float32), empty, empty, {}, windows is None
        )
    # Formula 1 on the searched rows only: the 1x3 kernel has no vertical extent, so gathering the
    # rows first gives the same values as filtering the whole image.
    # cv2.Sobel(dx=1, ksize=1)'s kernel through filter2D: the same values, a third of the time here.
    sampled = gray[rows]
    if sampled.ndim == 3:  # BGR: only the searched rows converted, a fifth of the frame's cost
        sampled = cv2.cvtColor(sampled, cv2.COLOR_BGR2GRAY)
    gx = cv2.filter2D(sampled, cv2.CV_16S, _SOBEL_DX)
    strength = cv2.convertScaleAbs(gx)
    # For display each searched row stands for the rows around it.
    edge_strength[geometry.first_row :] = strength[geometry.display_index]
    thr = _threshold(strength, params)
    pairs = find_pairs(gx, strength, thr, geometry.w_min, geometry.w_max)

    seed = None
    if windows is None:
        chosen, seed = _seed(pairs, geometry, params)
        drawn = {"seed": np.column_stack([rows, np.zeros(rows.size), np.full(rows.size, w - 1.0)])}
    else:
        chosen = _assign_to_windows(pairs, windows)
        drawn = {role: win.as_array() for role, win in windows.items()}
    y = rows[pairs[:, 0].astype(np.int64)].astype(np.float64)
    inner: dict[str, np.ndarray] = {}
    outer: dict[str, np.ndarray] = {}
    for role in ROLES:
        idx = chosen.get(role, np.zeros(0, np.int64))
        # Left-side boundaries fit their marking's right (negative) edge, right-side ones the left.
        xi, xo = (pairs[idx, 2], pairs[idx, 1]) if role in LEFT_ROLES else (pairs[idx, 1], pairs[idx, 2])
        inner[role] = np.column_stack([xi, y[idx]])
        outer[role] = np.column_stack([xo, y[idx]])
    out_pairs = pairs.astype(np.float32)
    out_pairs[:, 0] = y
    return LaneMarkings(
        edge_strength=edge_strength,
        edge_threshold=float(thr),
        pairs=out_pairs,
        inner_points=inner,
        outer_points=outer,
        search_windows=drawn,
        seeded=windows is None,
        seed=seed,
    )
