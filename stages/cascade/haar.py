"""Haar-like features on integral images and a boosted cascade of stumps, evaluated as OpenCV does.

Narayanan 2013, section 3.2 (after Viola & Jones 2001): a window is described by two-, three- and
four-rectangle features, each the weighted sum of pixel sums over rectangles, read from the integral
image in four lookups per rectangle. A cascade is a chain of stages; a stage sums the leaf values of
its decision stumps (one feature, one threshold) and passes the window on when the sum reaches the
stage threshold.

The evaluation here is OpenCV's own (``cv2.CascadeClassifier``, HAAR/BOOST, ``cascadedetect.cpp``),
so that a cascade trained here behaves the same when cv2 runs it from the XML (``tests/test_cascade_
trainer.py`` checks that both accept the same windows):

- features are written as OpenCV's rectangle lists: a two-rectangle feature is the whole area with
  weight -1 plus one half with weight 2, a three-rectangle one the whole with -1 plus the middle third
  with 3, the four-rectangle (checkerboard) one the whole with -1 plus two diagonal quarters with 2;
- each feature value is divided by the window's normalisation factor ``nf = sqrt(A*S2 - S1^2)`` over
  the window shrunk by one pixel on each side (area A, pixel sum S1, squared sum S2); a window whose
  standard deviation there is 10 grey levels or less (``A / nf >= 0.1``) is rejected outright;
- a stump goes left when ``value < threshold``; a stage passes when its sum is at least the stage
  threshold minus 1e-5 (OpenCV's THRESHOLD_EPS); arithmetic in float32 as OpenCV's.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# OpenCV subtracts this from every stage threshold it reads (cascadedetect.cpp, THRESHOLD_EPS).
THRESHOLD_EPS = 1e-5
# Windows with an inner standard deviation of at most 10 grey levels are rejected (HaarEvaluator).
MIN_WINDOW_STD = 10.0


@dataclass(frozen=True)
class HaarFeatures:
    """A pool of Haar-like features of one window size, as OpenCV rectangle lists.

    ``rects[i, j] = (x, y, w, h)`` and ``weights[i, j]`` for rectangle j of feature i (at most three;
    an unused third rectangle has weight 0). ``kind`` names the Viola-Jones type: x2, y2, x3, y3, x2y2.
    """

    window: tuple[int, int]  # (width, height)
    rects: np.ndarray  # (F, 3, 4) int32
    weights: np.ndarray  # (F, 3) float32
    kind: np.ndarray  # (F,) str

    def __len__(self) -> int:
        return len(self.rects)

    def subset(self, idx: np.ndarray) -> HaarFeatures:
        return HaarFeatures(self.window, self.rects[idx], self.weights[idx], self.kind[idx])


def enumerate_features(window: tuple[int, int], step: int = 1, min_size: int = 1) -> HaarFeatures:
    """Every two-, three- and four-rectangle feature of ``window`` (width, height), Viola & Jones' set.

    ``step`` is the position and size stride in pixels (1: the full set).
    """
    W, H = window
    rects: list[tuple[tuple[int, int, int, int], ...]] = []
    weights: list[tuple[float, ...]] = []
    kinds: list[str] = []
    # (kind, cells across, cells down)
    for kind, nx, ny in (("x2", 2, 1), ("y2", 1, 2), ("x3", 3, 1), ("y3", 1, 3), ("x2y2", 2, 2)):
        for cw in range(min_size, W // nx + 1, step):
            for ch in range(min_size, H // ny + 1, step):
                fw, fh = cw * nx, ch * ny
                for y in range(0, H - fh + 1, step):
                    for x in range(0, W - fw + 1, step):
                        whole = (x, y, fw, fh)
                        if kind == "x2":
                            r = (whole, (x + cw, y, cw, ch), (0, 0, 0, 0))
                            wt = (-1.0, 2.0, 0.0)
                        elif kind == "y2":
                            r = (whole, (x, y + ch, cw, ch), (0, 0, 0, 0))
                            wt = (-1.0, 2.0, 0.0)
                        elif kind == "x3":
                            r = (whole, (x + cw, y, cw, ch), (0, 0, 0, 0))
                            wt = (-1.0, 3.0, 0.0)
                        elif kind == "y3":
                            r = (whole, (x, y + ch, cw, ch), (0, 0, 0, 0))
                            wt = (-1.0, 3.0, 0.0)
                        else:
                            r = (whole, (x + cw, y, cw, ch), (x, y + ch, cw, ch))
                            wt = (-1.0, 2.0, 2.0)
                        rects.append(r)
                        weights.append(wt)
                        kinds.append(kind)
    return HaarFeatures(
        (W, H),
        np.asarray(rects, dtype=np.int32),
        np.asarray(weights, dtype=np.float32),
        np.asarray(kinds),
    )


def integral_images(windows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Integral and squared integral images of a stack of grey images (N, h, w) -> (N, h+1, w+1)."""
    x = windows.astype(np.int64)
    n, h, w = x.shape
    ii = np.zeros((n, h + 1, w + 1), np.int64)
    sq = np.zeros((n, h + 1, w + 1), np.int64)
    ii[:, 1:, 1:] = x.cumsum(1).cumsum(2)
    sq[:, 1:, 1:] = (x * x).cumsum(1).cumsum(2)
    return ii, sq


def _rect_sum(flat: np.ndarray, base: np.ndarray, stride: int, x: int, y: int, w: int, h: int) -> np.ndarray:
    """Pixel sum of rectangle (x, y, w, h) at each window origin ``base`` of a flattened integral image."""
    a = base + y * stride + x
    return flat[a + h * stride + w] - flat[a + w] - flat[a + h * stride] + flat[a]


@dataclass
class IntegralWindows:
    """Windows to evaluate: origins in flattened integral images (one stack or one pyramid level)."""

    ii: np.ndarray  # flattened int64 integral image(s)
    sq: np.ndarray  # flattened squared integral image(s)
    base: np.ndarray  # (M,) int64 offset of each window's top-left corner
    stride: int  # row length of the integral image
    window: tuple[int, int]

    @classmethod
    def from_crops(cls, windows: np.ndarray) -> IntegralWindows:
        """Each (h, w) crop of a (N, h, w) stack is one window."""
        ii, sq = integral_images(windows)
        n, h1, w1 = ii.shape
        base = np.arange(n, dtype=np.int64) * (h1 * w1)
        return cls(ii.ravel(), sq.ravel(), base, w1, (w1 - 1, h1 - 1))

    @classmethod
    def from_image(cls, gray: np.ndarray, window: tuple[int, int], step: int = 1) -> IntegralWindows:
        """Every window position of one grey image with the given step (x, y in ``positions``)."""
        ii, sq = integral_images(gray[None])
        _, h1, w1 = ii.shape
        W, H = window
        ys, xs = np.mgrid[0 : h1 - 1 - H + 1 : step, 0 : w1 - 1 - W + 1 : step]
        base = (ys.ravel() * w1 + xs.ravel()).astype(np.int64)
        return cls(ii.ravel(), sq.ravel(), base, w1, window)

    def subset(self, keep: np.ndarray) -> IntegralWindows:
        return IntegralWindows(self.ii, self.sq, self.base[keep], self.stride, self.window)

    def inv_norm(self) -> tuple[np.ndarray, np.ndarray]:
        """(1/nf as float32, window usable) per window, nf over the window shrunk by one pixel."""
        W, H = self.window
        s1 = _rect_sum(self.ii, self.base, self.stride, 1, 1, W - 2, H - 2).astype(np.float64)
        s2 = _rect_sum(self.sq, self.base, self.stride, 1, 1, W - 2, H - 2).astype(np.float64)
        area = float((W - 2) * (H - 2))
        nf = area * s2 - s1 * s1
        ok = nf > 0
        nf = np.sqrt(np.where(ok, nf, 1.0))
        inv = (1.0 / nf).astype(np.float32)
        inv[~ok] = 1.0
        ok &= area * inv.astype(np.float64) < 1.0 / MIN_WINDOW_STD
        return inv, ok

    def feature_values(self, feats: HaarFeatures, inv: np.ndarray | None = None) -> np.ndarray:
        """Normalised feature values (M, F) float32: sum_j weight_j * rectsum_j, times 1/nf."""
        if inv is None:
            inv, _ = self.inv_norm()
        out = np.empty((len(self.base), len(feats)), np.float32)
        for i in range(len(feats)):
            out[:, i] = self.one_feature(feats.rects[i], feats.weights[i], inv)
        return out

    def one_feature(self, rects: np.ndarray, weights: np.ndarray, inv: np.ndarray) -> np.ndarray:
        """One feature's normalised value per window, in float32 as OpenCV computes it."""
        val = np.zeros(len(self.base), np.float32)
        for j in range(3):
            wt = np.float32(weights[j])
            if wt == 0:
                continue
            x, y, w, h = (int(v) for v in rects[j])
            s = _rect_sum(self.ii, self.base, self.stride, x, y, w, h).astype(np.float32)
            val = val + wt * s
        return val * inv


def effective_stage_threshold(threshold: float) -> float:
    """The stage threshold as cv2 holds it: read as float32, minus THRESHOLD_EPS, stored as float32."""
    return float(np.float32(float(np.float32(threshold)) - THRESHOLD_EPS))


@dataclass
class Stage:
    """One boosted stage: stumps on ``feature`` (indices into the cascade's features)."""

    feature: np.ndarray  # (T,) int
    threshold: np.ndarray  # (T,) float32, go left when value < threshold
    left: np.ndarray  # (T,) float32 leaf values
    right: np.ndarray  # (T,) float32
    stage_threshold: float

    def sums(self, values: np.ndarray) -> np.ndarray:
        """Stage sum per window from the stage's feature values (M, T), in float64 as OpenCV's."""
        lv = np.where(values < self.threshold[None, :], self.left[None, :], self.right[None, :])
        return lv.astype(np.float64).sum(axis=1)


@dataclass
class Cascade:
    """A trained cascade: window size, the features its stumps use, its stages."""

    window: tuple[int, int]
    features: HaarFeatures
    stages: list[Stage] = field(default_factory=list)
    # Training parameters recorded into the XML's stageParams.
    min_hit_rate: float = 0.995
    max_false_alarm: float = 0.5

    def accept(self, wins: IntegralWindows, n_stages: int | None = None) -> np.ndarray:
        """Whether each window passes every stage (or the first ``n_stages``), as cv2 decides."""
        inv, ok = wins.inv_norm()
        alive = np.flatnonzero(ok)
        for stage in self.stages[: len(self.stages) if n_stages is None else n_stages]:
            if len(alive) == 0:
                break
            sub = wins.subset(alive)
            inv_a = inv[alive]
            total = np.zeros(len(alive), np.float64)
            for k, fi in enumerate(stage.feature):
                v = sub.one_feature(self.features.rects[fi], self.features.weights[fi], inv_a)
                total += np.where(v < stage.threshold[k], stage.left[k], stage.right[k]).astype(np.float64)
            alive = alive[total >= effective_stage_threshold(stage.stage_threshold)]
        out = np.zeros(len(wins.base), bool)
        out[alive] = True
        return out
