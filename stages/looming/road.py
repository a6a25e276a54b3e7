"""Road-plane compensation for frame differencing (ours, for the improved seed-000 stack).

Frame differencing on a moving car sees the road: its texture and markings stream past faster
than a vehicle ahead looms, so the foreground of the paper's two-frame difference is mostly road,
and region synthesis (formula 12) merges the car with it. A vehicle closing at TTC 2-3 s barely
changes from one frame to the next, while the road below it moves by pixels.

The road is a plane, so its motion between two frames is one homography: with the camera moved
forward by d metres, a road point at distance Z (image row y, y - y_h = f h / Z below the horizon
row y_h) is now at Z - d, and the earlier frame's pixel for the current (x, y) is

    y0 - y_h = (y - y_h) s,   x0 - c_x = (x - c_x) s,   s = 1 / (1 + q (y - y_h)),   q = d / (f h)

Warping the earlier frame by it cancels the road; what does not cancel stands off the road
(planar parallax, as in Mallot et al., "Inverse perspective mapping simplifies optical flow
computation and obstacle detection", Biol. Cybern. 1991). A vehicle ahead shows as a band under
its ground contact, exactly as wide as the vehicle, whose top is its ground contact row.

Only q, the advance over the camera height and focal length, is estimated (a 1-D search of the
mean absolute difference on a half-size image), so neither the speed nor f nor h need be
known: the camera's horizon row and principal point fix the warp, f and h only bound the search
(``max_speed_mps``).

On a curve the camera also turns. Driving d metres along an arc while turning by phi to the
right, the camera was d behind and d phi / 2 to the right, facing phi further left, so a road
point at a = (x - c_x) / f, y - y_h now was at

    x0 - c_x = f (a + phi + phi q (y - y_h) / 2) / D,   y0 - y_h = (y - y_h) / D,
    D = 1 + q (y - y_h) - phi a

(``turned_point``; phi = 0 is the straight warp above). Uncancelled, the turn slides the road's
markings sideways by ~f phi per frame, 1.4 px at 640 px wide on the rendered 250 m curve at
18 m/s, and they grew into warnings (``estimate_road_motion`` finds phi too). The first-order
form, a plain shift f phi added to x0, left the markings of the same curve seen from 1.7 m in
the foreground (its yaw rate read 0.04-0.115 rad/s from frame to frame, against 0.072).

Rows above the horizon (plus ``margin_rows``) are left out: the warp is not
defined there, and a vehicle's ground contact is always below it.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import cv2
import numpy as np

_SEARCH_DOWNSAMPLE = 2


@dataclass(frozen=True)
class RoadCompensation:
    warped: np.ndarray  # the earlier frame warped onto this one by the road homography (uint8)
    valid: np.ndarray  # (H, W) bool: below the horizon, where the warp is defined
    q: float  # advance over f h, 1/px (see the module docstring)


def turned_point(
    along: np.ndarray, below: np.ndarray, q: float | np.ndarray, u: float | np.ndarray, focal: float
) -> tuple[np.ndarray, np.ndarray]:
    """Where a road point at (x - c_x, y - y_h) = (``along``, ``below``) px was in the earlier
    frame, as the same offsets, the camera having driven q f h metres along an arc and turned by
    phi = u / f to the right since (module docstring). Arrays broadcast."""
    a = along / np.float32(focal)
    phi = u / np.float32(focal)
    advance = q * below  # d / Z
    denominator = 1.0 + advance - phi * a
    return focal * (a + phi + 0.5 * phi * advance) / denominator, below / denominator


def road_maps(
    shape: tuple[int, int],
    horizon_row: float,
    cx: float,
    q: float,
    scale: int = 1,
    shift: float = 0.0,
    focal: float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """cv2.remap maps (x, y of the earlier frame per current pixel) and the valid area, for an image
    of ``shape`` that is the full frame downsampled by ``scale``. Driving straight (``shift`` 0)
    the warp's scale s depends on the row alone, so the maps are outer products of a row and a
    column vector; a turn (``shift`` = f phi px, needs ``focal``) is the full ``turned_point``."""
    height, width = shape
    offset = (scale - 1) / 2.0  # pixel centres of a downsampled image in full-frame pixels
    ys = np.arange(height, dtype=np.float32) * scale + offset
    xs = np.arange(width, dtype=np.float32) * scale + offset
    below = ys - np.float32(horizon_row)
    valid_rows = below > 0
    if shift and focal:
        b = np.maximum(below, 0.0)[:, None]
        x_off, y_off = turned_point(
            (xs - np.float32(cx))[None, :], b, np.float32(q), np.float32(shift), focal
        )
        y_off = np.where(valid_rows[:, None], y_off, below[:, None])
        map_x = (cx + x_off - offset) / scale
        map_y = (horizon_row + y_off - offset) / scale
        valid = np.broadcast_to(valid_rows[:, None], (height, width)).copy()
        return map_x.astype(np.float32), np.ascontiguousarray(map_y, dtype=np.float32), valid
    s = np.where(valid_rows, 1.0 / (1.0 + q * np.maximum(below, 0.0)), 1.0).astype(np.float32)
    map_x = ((cx + (xs[None, :] - cx) * s[:, None]) - offset) / scale
    map_y = np.broadcast_to((((horizon_row + below * s) - offset) / scale)[:, None], (height, width))
    valid = np.broadcast_to(valid_rows[:, None], (height, width)).copy()
    return map_x.astype(np.float32), np.ascontiguousarray(map_y, dtype=np.float32), valid


def estimate_advance(
    previous: np.ndarray, current: np.ndarray, horizon_row: float, cx: float, q_max: float, steps: int = 24
) -> float:
    """q alone (the camera driving straight): ``estimate_road_motion`` with no yaw."""
    return estimate_road_motion(previous, current, horizon_row, cx, q_max, 0.0, steps)[0]


def estimate_road_motion(
    previous: np.ndarray,
    current: np.ndarray,
    horizon_row: float,
    cx: float,
    q_max: float,
    u_max: float,
    steps: int = 24,
    u_steps: int = 8,
    focal: float | None = None,
) -> tuple[float, float]:
    """q in [-q_max, q_max] that best cancels the road between two consecutive grey frames
    (coarse grid, then fine); negative when the camera moves away from what it sees (a rear
    camera). Consecutive frames, because over longer spans the road moves so far that its
    blotchy texture matches itself at wrong shifts too; advances over a span add up.

    The cost is the mean absolute difference over the textured pixels of the lower half of the
    road in view (the top fifth of the gradient magnitude there): there the road moves most, a
    vehicle covers it only when very close, and on a foggy or plain road most pixels are flat and
    agree for any q. Pixels the warp takes from outside the earlier frame do not count.

    With ``u_max`` > 0 (and ``focal``, f in px) the camera may also turn (a curve): a yaw of phi
    moves every pixel by ~f phi, and (q, u = f phi) are found in turn: q on its coarse grid at
    u = 0, u in [-u_max, u_max] at that q, then each fine at the other's best (``turned_point``
    is the warp). Returns (q, u); u > 0 when the camera turned right.
    """
    k = _SEARCH_DOWNSAMPLE
    size = (max(1, current.shape[1] // k), max(1, current.shape[0] // k))
    small_prev = cv2.resize(previous, size, interpolation=cv2.INTER_AREA).astype(np.float32)
    small_cur = cv2.resize(current, size, interpolation=cv2.INTER_AREA).astype(np.float32)
    first_row = int(np.ceil((horizon_row + 0.5 * (current.shape[0] - horizon_row)) / k))
    region = small_cur[first_row:]
    if region.size == 0 or q_max <= 0 or not np.any(region != small_prev[first_row:]):
        return 0.0, 0.0
    gradient = np.abs(cv2.Sobel(region, cv2.CV_32F, 1, 0)) + np.abs(cv2.Sobel(region, cv2.CV_32F, 0, 1))
    textured = gradient >= np.quantile(gradient, 0.8)
    # Rows that do not change between the frames are not road: the bonnet, the dashboard, a
    # caption burnt into the video. Their edges would pull q to 0.
    activity = np.mean(np.abs(small_prev[first_row:] - region), axis=1)
    textured &= (activity >= 0.25 * np.median(activity))[:, None]
    height, width = small_prev.shape
    # Only the textured pixels count, so the warp is evaluated at those alone, for every q of a
    # grid in one cv2.remap over an (n_q, n_points) map: the same bilinear samples as warping the
    # whole region once per q (58 remaps and maps per frame before), in half the time.
    rows, cols = np.nonzero(textured)
    offset = (k - 1) / 2.0  # pixel centres of the half-size image in full-frame pixels
    below = ((rows + first_row) * k + offset - horizon_row).astype(np.float32)  # > 0: under the horizon
    along = (cols * k + offset - cx).astype(np.float32)
    values = region[rows, cols]

    def costs(qs: np.ndarray, us: np.ndarray) -> np.ndarray:
        """Mean absolute difference over the textured samples, for each (q, u) pair."""
        q32 = qs.astype(np.float32)[:, None]
        if focal and np.any(us):
            x_off, y_off = turned_point(
                along[None, :], below[None, :], q32, us.astype(np.float32)[:, None], focal
            )
            map_x = (x_off + np.float32(cx - offset)) * np.float32(1.0 / k)
            map_y = (y_off + np.float32(horizon_row - offset)) * np.float32(1.0 / k)
            map_x, map_y = map_x.astype(np.float32), map_y.astype(np.float32)
        else:
            s = 1.0 / (1.0 + q32 * below[None, :])
            map_x = along * s
            map_x += np.float32(cx - offset)
            map_x *= np.float32(1.0 / k)
            map_y = below * s
            map_y += np.float32(horizon_row - offset)
            map_y *= np.float32(1.0 / k)
        warped = cv2.remap(small_prev, map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        inside = (map_x >= 0) & (map_x <= width - 1) & (map_y >= 0) & (map_y <= height - 1)
        error = np.abs(warped - values)
        error *= inside
        count = np.count_nonzero(inside, axis=1)
        enough = count >= 0.25 * map_x.shape[1]
        return np.where(enough, error.sum(axis=1) / np.maximum(count, 1), np.inf)

    # Coarse grid, then fine. (Sampling a quarter or half of the points for the coarse grid
    # changed q on 11 and 5 of 174 frame pairs, by up to half the range: not done.)
    grid = np.linspace(-q_max, q_max, 2 * steps + 1)
    best_q = float(grid[int(np.argmin(costs(grid, np.zeros_like(grid))))])
    step = grid[1] - grid[0]
    best_u = 0.0
    if u_max > 0 and focal:
        shifts = np.linspace(-u_max, u_max, 2 * u_steps + 1)
        best_u = float(shifts[int(np.argmin(costs(np.full_like(shifts, best_q), shifts)))])
    fine = np.linspace(best_q - step, best_q + step, 9)
    best_q = float(fine[int(np.argmin(costs(fine, np.full_like(fine, best_u))))])
    if u_max > 0 and focal:
        u_step = shifts[1] - shifts[0]
        # 17 points: a step of 0.14 px at 640 px and 30 fps, 0.008 rad/s of yaw rate.
        fine_u = np.linspace(best_u - u_step, best_u + u_step, 17)
        best_u = float(fine_u[int(np.argmin(costs(np.full_like(fine_u, best_q), fine_u)))])
    return best_q, best_u


def compensate_road(
    previous: np.ndarray,
    current: np.ndarray,
    horizon_row: float,
    cx: float,
    q: float,
    margin_rows: float = 0.0,
    shift: float = 0.0,
    focal: float | None = None,
) -> RoadCompensation:
    """Warp ``previous`` onto ``current`` by the road plane's advance q between them, and the
    turn of the camera by ``shift`` / ``focal`` rad to the right (``turned_point``)."""
    map_x, map_y, valid = road_maps(current.shape, horizon_row, cx, q, shift=shift, focal=focal)
    warped = cv2.remap(previous, map_x, map_y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    rows = np.arange(current.shape[0])[:, None]
    valid &= (rows > horizon_row + margin_rows) & (map_y >= 0) & (map_y <= current.shape[0] - 1)
    return RoadCompensation(warped=warped, valid=valid, q=q)


class RoadSpeedFilter:
    """The camera's speed from the per-frame speeds the road's advance gives: the median of the
    readings of the last ``window_s`` seconds that agree with it, within ``gate_mps`` plus what
    ``max_accel_mps2`` allows since the last reading that agreed.

    A car's speed changes by at most ~10 m/s per second (1 g), while the per-frame search jumps:
    on the rendered shaky drive in overcast light it read 15 m/s, then -22 to 0 m/s on up to
    seven frames in a row, and 10 of 16 frames in half a second, while the shake's pitch swung
    the road; the road's markings, no longer cancelled, grew like an approaching car and warned.
    A plain median over the window dipped to 7.6 m/s there. When no reading has agreed for a
    whole window, the filter starts again from the median of that window's readings.
    """

    def __init__(self, window_s: float, gate_mps: float = 3.0, max_accel_mps2: float = 10.0) -> None:
        if window_s <= 0 or gate_mps <= 0 or max_accel_mps2 < 0:
            raise ValueError(
                f"window_s and gate_mps must be positive and max_accel_mps2 >= 0, got {window_s}, "
                f"{gate_mps}, {max_accel_mps2}"
            )
        self.window_s = window_s
        self.gate_mps = gate_mps
        self.max_accel_mps2 = max_accel_mps2
        self._readings: deque[tuple[float, float]] = deque()
        self._agreed: deque[tuple[float, float]] = deque()
        self._speed: float | None = None

    def update(self, time_s: float, speed_mps: float) -> float:
        """Add this frame's reading (m/s); returns the filtered speed."""
        for recent in (self._readings, self._agreed):
            while recent and recent[0][0] < time_s - self.window_s:
                recent.popleft()
        self._readings.append((time_s, speed_mps))
        if self._speed is not None and self._agreed:
            since = time_s - self._agreed[-1][0]
            if abs(speed_mps - self._speed) <= self.gate_mps + self.max_accel_mps2 * since:
                self._agreed.append((time_s, speed_mps))
        else:
            # The start, or no reading agreed for a whole window: start from the window's median.
            start = float(np.median([v for _, v in self._readings]))
            self._agreed.extend(r for r in self._readings if abs(r[1] - start) <= self.gate_mps)
        self._speed = float(np.median([v for _, v in self._agreed])) if self._agreed else self._speed
        return self._speed if self._speed is not None else speed_mps
