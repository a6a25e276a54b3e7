"""Moving-target extraction on stabilised frames, and target region synthesis (paper formulas 11-13).

The stage is the target extraction of "Improved Drosophila Visual Neural Network Application in
Vehicle Target Tracking and Collision Warning". Per frame ``t``, on two consecutive stabilised grey
frames L(t-1), L(t) (uint8, same size):

* foreground: the frame difference D = |L(t) - L(t-1)| is thresholded (D > ``threshold``), eroded
  (``erode_size`` x ``erode_size``) to remove noise and the thin lines left at strong edges by the
  stabilisation's residual error, then dilated (``dilate_size`` x ``dilate_size``) to restore the
  outline and bridge small cracks inside one object. Connected components (8-connected) smaller
  than ``min_area`` pixels are dropped; each kept component gives one bounding box.
* formula 11, the gap between two rectangles a, b:

      g_x = max(0, b.x0 - a.x1, a.x0 - b.x1),   g_y = max(0, b.y0 - a.y1, a.y0 - b.y1)
      d(a, b) = sqrt(g_x^2 + g_y^2)

  0 when they overlap or touch.
* formula 12: two rectangles with d <= ``sigma`` are replaced by their union bounding box
  (min of the x0, y0, max of the x1, y1); repeated until no pair is within ``sigma``.
* formula 13: each synthesised region's centre is its box centre ((x0 + x1) / 2, (y0 + y1) / 2).

Boxes are x0, y0, x1, y1 in pixels with exclusive ends, as the cells of ``stages.motion``: a
component covering columns x .. x + w - 1 has x0 = x, x1 = x + w, so two components in adjacent
pixel columns touch (gap 0) and the gap between two boxes is the number of background pixels
between them.

Where the paper is vague we chose:
- the gap of formula 11 is the Euclidean distance between the rectangles' closest points, rather
  than the larger of the horizontal and vertical gaps: it is the distance between the rectangles
  in the plain geometric sense, and it does not depend on how the pair is oriented to the image
  axes. For side-by-side or stacked fragments (the usual case: the left and right edges of a
  vehicle, its roof and bumper) the two agree.
- merging is run to its fixed point, and the result does not depend on the order pairs are
  merged in: a union box is never farther from a third box than its parts were, so a pair within
  ``sigma`` stays within it after any other merge. Each pass merges every connected group of the
  "gap <= sigma" graph at once.
- the threshold is strict (D > threshold), as OpenCV's THRESH_BINARY.
- an optional validity mask (e.g. leaving out the sky, the bonnet, or the border a stabilising warp
  fills in) zeroes the thresholded difference before the morphology, so nothing outside it becomes
  foreground. For a warped frame pass the pixels valid in both frames: the moving edge of the
  filled-in border is itself a frame difference.
- the returned mask holds only the kept components (after ``min_area``), so it shows what the boxes
  were made from.

A known limit of the method: the erosion removes any change thinner than ``erode_size``, so an
edge moving less than 3 px per frame (defaults) against a plain background is not seen at all, and a
uniform object translating sideways shows only its leading and trailing strips, one box each,
``width - shift`` apart; only a ``sigma`` that large joins them. On the rendered approach drives
the two-frame difference covers none of the lead car's box while its TTC is 1.4 s or more, so the
"improved" variant differences against the frame ``baseline_s`` back instead, warped by the road
plane's motion (``road_plane``; ``stages.looming.road``), which the wiring does before calling
``extract_foreground``.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from stages.looming.units import scaled_to_width


@dataclass(frozen=True)
class ForegroundParams:
    # Grey levels. Between consecutive frames of the project's dashcam clips (solidWhiteRight and
    # the 432x240 crash clips), even before stabilisation, the median difference is 0-1 and the
    # 90th percentile 7-11 levels, while a vehicle's edges against the road differ by several tens:
    # 25 is well clear of the first and well under the second.
    threshold: int = 25
    # 3 x 3: removes isolated noise pixels and the 1-2 px lines that sub-pixel stabilisation error
    # leaves along strong edges; anything at least 3 px thick survives.
    erode_size: int = 3
    # 5 x 5: restores what the erosion shaved off plus 1 px per side, which closes cracks of up to
    # 2 px within one object so fewer fragments reach the synthesis (formula 12).
    dilate_size: int = 5
    # Pixels. A speck that survives the erosion as a pixel or two comes out of the 5 x 5 dilation
    # as 25-35 px; 50 drops it while keeping a 20 px wide, 3 px tall edge fragment, which is what a
    # car (1.8 m) at 75 m is on the 960x540 clip (f ~ 830 px).
    min_area: int = 50
    # Seconds between the two frames differenced (ours; 0 = consecutive frames, as the paper). A
    # car closing at TTC 2 s moves its edges by under 0.5 px per frame at 640 px and 30 fps, which
    # the erosion removes whole; differencing against the frame ~0.2 s back moves them by 3-4 px
    # (the variant file says how it was chosen).
    baseline_s: float = 0.0
    # The pixel sizes above are meant at this image width (ours; 0 = pixels as given): kernels
    # scale with the width, min_area with its square, so a 1280 px frame is judged as a 640 px one.
    reference_width: float = 0.0
    # Difference against the earlier frame warped by the road plane's motion (ours, see
    # ``stages.looming.road``), so the road cancels and what stands on it remains.
    road_plane: bool = False
    max_speed_mps: float = 50.0  # bounds the search of the road's advance between the two frames
    # The road's advance from the camera's speed over this many seconds (ours; 0 = each frame's
    # own search): the median of the per-frame speeds (``stages.looming.road.RoadSpeedFilter``).
    speed_window_s: float = 0.0
    # The camera may turn between the frames, up to this yaw rate (ours; 0 = it drives straight):
    # on a curve the road's markings slide sideways by f phi per frame, which the advance alone
    # does not cancel (``stages.looming.road.estimate_road_motion``).
    max_yaw_rate_rps: float = 0.0
    # Frames wider than this are differenced shrunk to this width (ours, issue 12; 0 = as given).
    # The boxes come back in the frame's pixels, the mask stays at the working size. A 1280 px
    # frame costs a quarter of the pixels, and reference_width = working_width judges it exactly
    # as a frame that size: at 1280x720 the foreground of ``improved`` took 20 ms, at 640 px 5 ms
    # (bench/bench_perf.py).
    working_width: int = 0
    # The weather adapts the foreground (ours; the paper recognises the weather without saying
    # what it changes): under these labels of ``stages.looming.weather`` both frames are
    # contrast-equalised (CLAHE, ``equalize_clip_limit``, ``equalize_tiles`` per side) before
    # they are differenced. Fog takes contrast away with distance, so a car's edges differ by less
    # than the threshold until it is near; equalising restores them where lowering the threshold
    # let the road's noise through (the variant file gives the numbers).
    equalize_weather: tuple[str, ...] = ()
    equalize_clip_limit: float = 2.0
    equalize_tiles: int = 8

    def at_width(self, width: int) -> ForegroundParams:
        """These parameters for frames ``width`` px wide."""
        return scaled_to_width(self, width, areas=("min_area",), kernels=("erode_size", "dilate_size"))

    def __post_init__(self) -> None:
        if not 0 <= self.threshold <= 255:
            raise ValueError(f"threshold must be in 0..255, got {self.threshold}")
        if self.erode_size < 0 or self.dilate_size < 0:
            raise ValueError(f"kernel sizes must be >= 0, got {self.erode_size}, {self.dilate_size}")
        if self.min_area < 0:
            raise ValueError(f"min_area must be >= 0, got {self.min_area}")
        if self.max_yaw_rate_rps < 0:
            raise ValueError(f"max_yaw_rate_rps must be >= 0, got {self.max_yaw_rate_rps}")
        if self.working_width < 0:
            raise ValueError(f"working_width must be >= 0 (0 = the frame's own), got {self.working_width}")
        from stages.looming.weather import LABELS

        if not set(self.equalize_weather) <= set(LABELS):
            raise ValueError(
                f"equalize_weather must be some of {list(LABELS)}, got {list(self.equalize_weather)}"
            )
        if self.equalize_clip_limit <= 0 or self.equalize_tiles < 1:
            raise ValueError(
                f"equalize_clip_limit must be > 0 and equalize_tiles >= 1, got {self.equalize_clip_limit}, "
                f"{self.equalize_tiles}"
            )
        if self.speed_window_s < 0:
            raise ValueError(f"speed_window_s must be >= 0 (0 = per frame), got {self.speed_window_s}")
        if self.baseline_s < 0 or self.reference_width < 0:
            raise ValueError(
                f"baseline_s and reference_width must be >= 0, got {self.baseline_s}, {self.reference_width}"
            )


@dataclass(frozen=True)
class Foreground:
    """One frame's moving foreground."""

    difference: np.ndarray  # (H, W) uint8, |L(t) - L(t-1)| before thresholding
    mask: np.ndarray  # (H, W) bool, the kept components after erosion and dilation
    boxes: np.ndarray  # (n, 4) float64, x0, y0, x1, y1 of each kept component (exclusive ends)
    areas: np.ndarray  # (n,) int64, pixel count of each component (not its box area)
    # With road-plane compensation: the camera's speed the road's advance implies (m/s).
    road_speed_mps: float | None = None
    # And the camera's yaw rate the road's sideways shift implies (rad/s, > 0 turning right).
    road_yaw_rate_rps: float | None = None
    # Frame pixels per pixel of ``difference`` and ``mask``, x and y (> 1 when found at a working
    # width; ``boxes`` and ``areas`` are in frame pixels either way).
    scale: tuple[float, float] = (1.0, 1.0)
    equalized: bool = False  # the frames were contrast-equalised for the weather
    # The road-plane warp moved the image's bottom row by at least a pixel: the road cancelled, and
    # a vehicle shows as the band under it. False: a plain difference (no advance found, or none).
    road_cancelled: bool = False


def equalize_contrast(gray: np.ndarray, clip_limit: float, tiles: int) -> np.ndarray:
    """Contrast-limited adaptive histogram equalisation (CLAHE) of a grey frame: each of
    ``tiles`` x ``tiles`` regions is stretched to its own range, the stretch limited by
    ``clip_limit`` so that a flat region's noise is not blown up."""
    return cv2.createCLAHE(clipLimit=clip_limit, tileGridSize=(tiles, tiles)).apply(gray)


def _kernel(size: int) -> np.ndarray | None:
    return cv2.getStructuringElement(cv2.MORPH_RECT, (size, size)) if size > 1 else None


def extract_foreground(
    previous: np.ndarray,
    current: np.ndarray,
    params: ForegroundParams | None = None,
    valid: np.ndarray | None = None,
) -> Foreground:
    """Moving regions between two stabilised grey frames; ``valid`` (HxW bool) limits where to look."""
    params = params or ForegroundParams()
    if previous.ndim != 2 or previous.shape != current.shape:
        raise ValueError(f"expected two grey frames of one size, got {previous.shape} and {current.shape}")
    if previous.dtype != np.uint8 or current.dtype != np.uint8:
        raise ValueError(f"expected uint8 frames, got {previous.dtype} and {current.dtype}")
    if valid is not None and np.asarray(valid).shape != current.shape:
        raise ValueError(f"valid mask shape {np.asarray(valid).shape} does not match frame {current.shape}")

    difference = cv2.absdiff(previous, current)
    _, binary = cv2.threshold(difference, params.threshold, 255, cv2.THRESH_BINARY)
    if valid is not None:  # a multiply by the 0/1 bytes: boolean indexing costs 3 ms at 720p
        np.multiply(binary, np.asarray(valid, dtype=bool).view(np.uint8), out=binary)
    # cv2's default border for erosion is the maximum value, so the image border itself does not
    # eat into an object touching it.
    erode = _kernel(params.erode_size)
    if erode is not None:
        binary = cv2.erode(binary, erode)
    dilate = _kernel(params.dilate_size)
    if dilate is not None:
        binary = cv2.dilate(binary, dilate)

    _, labels, stats, _ = cv2.connectedComponentsWithStats(binary, connectivity=8)
    # Row 0 of stats is the background.
    keep = np.flatnonzero(stats[1:, cv2.CC_STAT_AREA] >= max(params.min_area, 1)) + 1
    x = stats[keep, cv2.CC_STAT_LEFT].astype(np.float64)
    y = stats[keep, cv2.CC_STAT_TOP].astype(np.float64)
    boxes = np.stack(
        [x, y, x + stats[keep, cv2.CC_STAT_WIDTH], y + stats[keep, cv2.CC_STAT_HEIGHT]], axis=1
    ).reshape(-1, 4)
    if len(keep) == stats.shape[0] - 1:  # nothing too small: the mask is the binary image itself
        mask = binary > 0
    else:
        kept = np.zeros(stats.shape[0], dtype=bool)
        kept[keep] = True
        mask = kept[labels]
    return Foreground(
        difference=difference,
        mask=mask,
        boxes=boxes,
        areas=stats[keep, cv2.CC_STAT_AREA].astype(np.int64),
    )


def _gap_axes(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Formula 11's horizontal and vertical gaps for every pair of rows of a (n, 4) and b (m, 4)."""
    a = a[:, None, :]
    b = b[None, :, :]
    gx = np.maximum(0.0, np.maximum(b[..., 0] - a[..., 2], a[..., 0] - b[..., 2]))
    gy = np.maximum(0.0, np.maximum(b[..., 1] - a[..., 3], a[..., 1] - b[..., 3]))
    return gx, gy


def _pairwise_gaps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Formula 11 for every pair of rows of a (n, 4) and b (m, 4): an (n, m) array."""
    return np.hypot(*_gap_axes(a, b))


def _within(boxes: np.ndarray, sigma: float) -> np.ndarray:
    """(n, n) bool: is the formula-11 gap of each pair of boxes at most ``sigma``? Squared
    distances against sigma squared: ``_pairwise_gaps`` without the roots."""
    gx, gy = _gap_axes(boxes, boxes)
    return gx * gx + gy * gy <= sigma * sigma


def _connected_groups(near: np.ndarray) -> tuple[int, np.ndarray]:
    """The connected components of a symmetric (n, n) adjacency: their count and each node's
    component, numbered by smallest member. Each node takes the smallest label among its
    neighbours, then its label's label (pointer jumping), until nothing changes. For the tens to
    hundreds of boxes of a frame this is ~4x faster than scipy.sparse.csgraph, whose sparse
    matrix construction costs more than the search (1.2 ms a frame at 1280x720)."""
    count = len(near)
    labels = np.arange(count)
    while True:
        smallest = np.where(near, labels[None, :], count).min(axis=1)
        smallest = smallest[smallest]
        if np.array_equal(smallest, labels):
            break
        labels = smallest
    roots, group = np.unique(labels, return_inverse=True)
    return len(roots), group.reshape(-1)


def rectangle_gap(a: np.ndarray | tuple[float, ...], b: np.ndarray | tuple[float, ...]) -> float:
    """Formula 11: Euclidean distance between two x0, y0, x1, y1 rectangles; 0 if they overlap or touch."""
    ra = np.asarray(a, dtype=np.float64).reshape(1, 4)
    rb = np.asarray(b, dtype=np.float64).reshape(1, 4)
    return float(_pairwise_gaps(ra, rb)[0, 0])


@dataclass(frozen=True)
class RegionSynthesisParams:
    # Pixels. The rear of one vehicle falls apart into pieces (tail lights, plate, window edges) a
    # few to ~15 px apart at 20-40 m on the 960x540 clip; two cars in adjacent lanes are ~1.9 m
    # apart side to side (3.66 m lane, 1.8 m cars), ~20 px at 80 m. 15 px joins the first and
    # keeps the second apart out to about 100 m. Scale it with the image width for other sizes.
    sigma: float = 15.0
    reference_width: float = 0.0  # sigma is meant at this image width (ours; 0 = pixels as given)

    def __post_init__(self) -> None:
        if self.sigma < 0 or self.reference_width < 0:
            raise ValueError(
                f"sigma and reference_width must be >= 0, got {self.sigma}, {self.reference_width}"
            )

    def at_width(self, width: int) -> RegionSynthesisParams:
        """These parameters for frames ``width`` px wide."""
        return scaled_to_width(self, width, lengths=("sigma",))


@dataclass(frozen=True)
class Regions:
    """Synthesised target regions, ordered by their smallest member index."""

    boxes: np.ndarray  # (n, 4) float64, union boxes x0, y0, x1, y1 (formula 12)
    centres: np.ndarray  # (n, 2) float64, box centres x, y (formula 13)
    members: tuple[tuple[int, ...], ...]  # indices of the input boxes merged into each region, sorted


def synthesize_regions(boxes: np.ndarray, params: RegionSynthesisParams | None = None) -> Regions:
    """Formulas 12-13: merge boxes within ``sigma`` of each other until none are, then centre them."""
    params = params or RegionSynthesisParams()
    boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 4)
    if np.any(boxes[:, 2] < boxes[:, 0]) or np.any(boxes[:, 3] < boxes[:, 1]):
        raise ValueError("boxes must have x1 >= x0 and y1 >= y0")
    current = boxes.copy()
    members: list[list[int]] = [[i] for i in range(len(boxes))]
    while len(current) > 1:
        near = _within(current, params.sigma)
        n_groups, group = _connected_groups(near)
        if n_groups == len(current):
            break
        merged = np.empty((n_groups, 4))
        merged[:, :2] = np.inf
        merged[:, 2:] = -np.inf
        np.minimum.at(merged[:, 0], group, current[:, 0])
        np.minimum.at(merged[:, 1], group, current[:, 1])
        np.maximum.at(merged[:, 2], group, current[:, 2])
        np.maximum.at(merged[:, 3], group, current[:, 3])
        grouped: list[list[int]] = [[] for _ in range(n_groups)]
        for index, g in enumerate(group):
            grouped[g].extend(members[index])
        current, members = merged, grouped
    members_sorted = [tuple(sorted(m)) for m in members]
    order = sorted(range(len(members_sorted)), key=lambda i: members_sorted[i][0])
    current = current[order].reshape(-1, 4)
    centres = np.stack([(current[:, 0] + current[:, 2]) / 2, (current[:, 1] + current[:, 3]) / 2], axis=1)
    return Regions(boxes=current, centres=centres, members=tuple(members_sorted[i] for i in order))
