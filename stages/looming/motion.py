"""Global motion vector by grayscale projection (seed-000 paper, formulas 1-2).

Formula 1: each cell's row and column projection curves (mean grey level of each row / column)
are matched against the previous frame's; the shift w minimising the mean squared difference
over a fixed window is the cell's motion along that axis.
Formula 2: the global motion vector is the mean of the cell vectors; cells whose deviation
max(|e_x|, |e_y|) from that mean exceeds ``sigma_h`` are dropped and the rest averaged again.

The "improved" variant splits the lower 75 % of the frame into ``r`` equal cells and skips the
middle region (where the vehicle ahead moves on its own). The "original" variant is the same code
with one cell over the whole frame (``r = 1``, ``region_top = 0``) and no rejection.

Vectors are the displacement of image content from the previous frame to this one, in pixels
(x right, y down). Where the paper is vague we chose:
- projections are mean-removed so a global brightness change does not look like motion;
- the matching window is fixed ([m, N - m) of the previous curve, m = ``search_range``) so every
  candidate shift is scored on the same number of samples;
- the integer minimum is refined to sub-pixel by a parabola through its neighbours, because the
  shake we must measure is often below one pixel per frame;
- a cell whose best shift lies at the end of the search range has no minimum (the road right in
  front of the car moves faster than the range) and does not vote;
- formula 2's first centre: the paper takes the mean of all cells. Under forward motion the
  road and a close vehicle below the horizon move coherently and wrongly in most cells, the mean
  sits between the groups and the rejection keeps the wrong one. ``consensus = "mode"`` (the
  default) starts instead from the cell vector with the most others within sigma_h, then
  averages as formula 2 does. On rendered drives (tests/test_motion.py) the 95th-percentile error
  drops from 2.5-3 px to 0.1 px; the paper's rule stays available as ``consensus = "mean"``.
- sigma_h = 1 px: the cells that see the same rigid motion agree to ~0.1 px; 1 px keeps them
  and drops cells whose motion differs by a visible amount.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import cv2
import numpy as np
from numpy.lib.stride_tricks import sliding_window_view


@dataclass(frozen=True)
class GlobalMotionParams:
    r: int = 9  # number of sub-grid cells, a sqrt(r) x sqrt(r) grid
    region_top: float = 0.25  # fraction of the frame height above the cells (left out)
    skip_middle: bool = True  # leave out the cells of the middle region
    search_range: int = 12  # m: largest shift tried, pixels
    sigma_h: float = 1.0  # outlier threshold on max(|e_x|, |e_y|), pixels; inf = keep all
    consensus: str = "mode"  # formula 2's first centre: "mean" (the paper) or "mode" (ours, see docs)
    exclude_targets: bool = False  # leave out cells the last frame's tracked targets cover (ours)
    # Formula 2 needs a consensus: with fewer inlier cells than this the frame's motion is unknown
    # (invalid, and the stabiliser holds) rather than one cell's say (ours; 1 = the paper).
    min_support: int = 1
    # search_range and sigma_h are meant at this image width (ours; 0 = pixels as given): a shake
    # of a given angle is twice the pixels at twice the width, and so is what the cells disagree by
    # (``at_width``: wider frames only).
    reference_width: float = 0.0

    def at_width(self, width: int) -> GlobalMotionParams:
        """These parameters for frames ``width`` px wide."""
        if not self.reference_width:
            return self
        # Both grow with wider frames and never shrink below what is given: sigma_h's 1 px is the
        # cells' own noise (compression blocks, the sub-pixel fit), which does not shrink with the
        # image, and real footage at 432 px steps by more than the scaled range (8 px) where it
        # repeats frames (a 10 fps clip in a 30 fps file moves three frames' worth at once): c29 and
        # the crossing-car clip lost their alarms with it.
        k = max(1.0, width / self.reference_width)
        return replace(
            self, search_range=round(self.search_range * k), sigma_h=self.sigma_h * k, reference_width=0.0
        )

    def __post_init__(self) -> None:
        side = math.isqrt(self.r)
        if self.r < 1 or side * side != self.r:
            raise ValueError(f"r must be a perfect square (1, 4, 9, 16, ...), got {self.r}")
        if not 0.0 <= self.region_top < 1.0:
            raise ValueError(f"region_top must be in [0, 1), got {self.region_top}")
        if self.consensus not in ("mean", "mode"):
            raise ValueError(f"consensus must be 'mean' or 'mode', got {self.consensus!r}")
        if self.search_range < 1:
            raise ValueError(f"search_range must be >= 1, got {self.search_range}")


@dataclass(frozen=True)
class GlobalMotion:
    """One frame's result. On the first frame there is nothing to match: ``valid`` is False."""

    cells: np.ndarray  # (n, 4) cell rectangles x0, y0, x1, y1 in pixels
    cell_vectors: np.ndarray  # (n, 2) each cell's motion (formula 1)
    inliers: np.ndarray  # (n,) bool, cells kept by the sigma_h test
    mean_vector: tuple[float, float]  # plain mean of all cells (formula 2, first pass)
    vector: tuple[float, float]  # global motion vector after outlier rejection (formula 2)
    valid: bool


def cell_grid(width: int, height: int, params: GlobalMotionParams) -> np.ndarray:
    """Cell rectangles (n, 4) as x0, y0, x1, y1 for a frame of the given size."""
    side = math.isqrt(params.r)
    top = int(round(height * params.region_top))
    xs = np.linspace(0, width, side + 1).round().astype(int)
    ys = np.linspace(top, height, side + 1).round().astype(int)
    cells = []
    for row in range(side):
        for col in range(side):
            cx, cy = (col + 0.5) / side, (row + 0.5) / side
            # The middle region: cells whose centre is in the central third of the grid.
            if params.skip_middle and side > 1 and 1 / 3 <= cx <= 2 / 3 and 1 / 3 <= cy <= 2 / 3:
                continue
            cells.append((xs[col], ys[row], xs[col + 1], ys[row + 1]))
    return np.array(cells, dtype=np.int64)


def match_projection(previous: np.ndarray, current: np.ndarray, search_range: int) -> tuple[float, bool]:
    """Shift w (sub-pixel) with current[i + w] ~ previous[i] (formula 1), and whether it is valid.

    A best shift at the end of the search range is no minimum at all (the true motion is larger
    than the range, or the curve is flat), so it is reported as invalid.
    """
    n = previous.shape[0]
    m = min(search_range, (n - 1) // 3)
    if m < 1:
        return 0.0, False
    reference = previous[m : n - m]
    candidates = sliding_window_view(current, n - 2 * m)  # row k is current[k : k + n - 2m], shift k - m
    errors = np.mean((candidates - reference) ** 2, axis=1)
    k = int(np.argmin(errors))
    shift = float(k - m)
    if not 0 < k < errors.shape[0] - 1:
        return shift, False
    left, centre, right = errors[k - 1], errors[k], errors[k + 1]
    curvature = left - 2.0 * centre + right
    if curvature > 1e-12:
        shift += 0.5 * (left - right) / curvature
    return shift, True


def _projections(gray: np.ndarray, cells: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """Each cell's row and column means (formula 1), less their own mean."""
    curves = []
    # A uint8 frame is averaged by cv2.reduce straight into float32 (no float copy of the frame,
    # half the time at 1280x720); any other type by numpy in float32, as before.
    as_bytes = gray.dtype == np.uint8
    image = gray if as_bytes else gray.astype(np.float32)
    for x0, y0, x1, y1 in cells:
        cell = image[y0:y1, x0:x1]
        if as_bytes:
            rows = cv2.reduce(cell, 1, cv2.REDUCE_AVG, dtype=cv2.CV_32F).reshape(-1)
            cols = cv2.reduce(cell, 0, cv2.REDUCE_AVG, dtype=cv2.CV_32F).reshape(-1)
        else:
            rows = cell.mean(axis=1)
            cols = cell.mean(axis=0)
        curves.append((rows - rows.mean(), cols - cols.mean()))
    return curves


def combine_cell_vectors(
    cell_vectors: np.ndarray, sigma_h: float, consensus: str = "mean", valid: np.ndarray | None = None
) -> tuple[tuple[float, float], tuple[float, float], np.ndarray]:
    """Formula 2: a centre of the cell vectors, drop cells deviating from it by more than sigma_h
    (max(|e_x|, |e_y|)), average the rest.

    consensus "mean": the centre is the mean of all cells, as the paper has it.
    consensus "mode": the centre is the cell vector with the most others within sigma_h of it
    (ties: the smaller spread). The mean fails when most cells are biased the same way, which is
    what the road below the horizon does under forward motion (tests/test_motion.py).
    Cells marked invalid (no minimum within the search range) never count.
    """
    usable = np.ones(len(cell_vectors), bool) if valid is None else np.asarray(valid, bool)
    if not usable.any():
        return (0.0, 0.0), (0.0, 0.0), usable
    candidates = cell_vectors[usable]
    mean = candidates.mean(axis=0)
    if consensus == "mode":
        chebyshev = np.max(np.abs(candidates[:, None, :] - candidates[None, :, :]), axis=2)
        support = (chebyshev <= sigma_h).sum(axis=1)
        spread = np.where(chebyshev <= sigma_h, chebyshev, 0.0).sum(axis=1)
        centre = candidates[np.lexsort((spread, -support))[0]]
    else:
        centre = mean
    deviation = np.max(np.abs(cell_vectors - centre), axis=1)
    inliers = usable & (deviation <= sigma_h)
    # With every cell rejected there is no consensus; the centre is the best we have.
    final = cell_vectors[inliers].mean(axis=0) if inliers.any() else centre
    return (float(mean[0]), float(mean[1])), (float(final[0]), float(final[1])), inliers


def covered_cells(cells: np.ndarray, boxes: np.ndarray, fraction: float = 0.25) -> np.ndarray:
    """(n,) bool: cells whose area is at least ``fraction`` covered by one of ``boxes``."""
    c = cells.astype(np.float64)[:, None, :]
    b = boxes[None, :, :]
    overlap = np.clip(np.minimum(c[..., 2], b[..., 2]) - np.maximum(c[..., 0], b[..., 0]), 0, None) * np.clip(
        np.minimum(c[..., 3], b[..., 3]) - np.maximum(c[..., 1], b[..., 1]), 0, None
    )
    area = (c[..., 2] - c[..., 0]) * (c[..., 3] - c[..., 1])
    return np.any(overlap >= fraction * area, axis=1)


class GlobalMotionEstimator:
    """Stateful over a drive: keeps the previous frame's projection curves."""

    def __init__(self, params: GlobalMotionParams | None = None) -> None:
        self.params = params or GlobalMotionParams()
        self._cells: np.ndarray | None = None
        self._previous: list[tuple[np.ndarray, np.ndarray]] | None = None

    def reset(self) -> None:
        self._previous = None

    def update(self, gray: np.ndarray, exclude: np.ndarray | None = None) -> GlobalMotion:
        """Motion of ``gray`` (HxW, any numeric type) relative to the previous call's frame.

        ``exclude``: boxes (n, 4) x0, y0, x1, y1 of objects that move on their own (the tracked
        targets); a cell a quarter or more covered by one does not vote (ours: a vehicle close
        enough to fill the cells drags formula 2's consensus with its looming, ~10 px per frame
        on the rendered approach drives in the last second)."""
        if gray.ndim != 2:
            raise ValueError(f"expected a single-channel image, got shape {gray.shape}")
        height, width = gray.shape
        if self._cells is None or self._shape != (height, width):
            self._cells = cell_grid(width, height, self.params)
            self._shape = (height, width)
            self._previous = None
        cells = self._cells
        current = _projections(gray, cells)
        previous, self._previous = self._previous, current
        n = len(cells)
        if previous is None:
            zeros = np.zeros((n, 2))
            return GlobalMotion(cells, zeros, np.ones(n, bool), (0.0, 0.0), (0.0, 0.0), valid=False)
        vectors = np.zeros((n, 2))
        valid = np.zeros(n, bool)
        for i, ((prev_rows, prev_cols), (cur_rows, cur_cols)) in enumerate(
            zip(previous, current, strict=True)
        ):
            vectors[i, 0], valid_x = match_projection(prev_cols, cur_cols, self.params.search_range)
            vectors[i, 1], valid_y = match_projection(prev_rows, cur_rows, self.params.search_range)
            valid[i] = valid_x and valid_y
        support = self.params.min_support
        mean, final, inliers = combine_cell_vectors(
            vectors, self.params.sigma_h, self.params.consensus, valid
        )
        if exclude is not None and len(exclude):
            # Without the targets' cells, if that still leaves a consensus (else without the cells
            # they cover mostly): the targets' boxes come from the frame difference and can cover
            # most of the frame on a rough road.
            boxes = np.asarray(exclude, dtype=np.float64).reshape(-1, 4)
            for fraction in (0.25, 0.75):
                free = valid & ~covered_cells(cells, boxes, fraction)
                found = combine_cell_vectors(vectors, self.params.sigma_h, self.params.consensus, free)
                if int(found[2].sum()) >= support:
                    mean, final, inliers = found
                    break
        if support > 1 and int(inliers.sum()) < support:
            return GlobalMotion(cells, vectors, inliers, mean, (0.0, 0.0), valid=False)
        return GlobalMotion(cells, vectors, inliers, mean, final, valid=True)
