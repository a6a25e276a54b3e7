"""The pitch step between two frames, from how far the band just above the horizon moved.

Ours, not the paper's: Lee & Park's pitch fix (``vanishing.py``) measures the pitch only on frames
where both ego-lane boundaries give a vanishing point. On a highway with dashed lines both
boundaries are in a gap near the vehicle together, ~4 frames in every ~14 on the rear drives,
and the held pitch is then 7-9 mrad off while the bumps move it; on the frames it is measured its
noise is 1.5-2.5 mrad. Distant content above the horizon (hills, trees, buildings, sky edges)
moves in the image by the pitch change alone, so its vertical shift between consecutive frames
measures the pitch *step* far more finely: phase correlation of that band gives it within
0.05-0.09 px (std; 0.1-0.4 mrad) on the synthetic drives (seeds 1-2, where the band and the
blocks were chosen). Real clips will differ: a band of bare sky has nothing to correlate (no
step, the filter then leans on the VPs), and a roadside close by moves with the vehicle's
speed (the blocks that disagree are left out, not a whole band of them). Summed steps
drift, so ``vanishing.py`` fuses them with the vanishing point's absolute pitch in a Kalman
filter (``pitch_filter = "registration"``).

The band spans ``band_above`` to ``band_below`` of the image height above the calibrated horizon
row, over the central ``band_width`` of the columns: fractions, so it holds at any resolution.
Rows below the horizon are left out: the road there flows with the vehicle's own speed. The band
is cut into ``blocks`` side by side, each phase-correlated on its own; the step is the mean of
the blocks within ``block_agreement`` (a fraction of the image height) of their median. A vehicle
close behind raises its roof into the band and moves with its own speed: as one whole band, seed
2's rear drive read +0.2 px a frame too much for 2.5 s and the pitch drifted 5 mrad; by blocks its
mean error is 0.005 px (4 blocks; 6 and 8 were noisier). A block with a low correlation peak
(``min_response``) or no texture (``min_texture``, a flat sky) takes no part; with none left, no
step. cv2.phaseCorrelate's sub-pixel peak is biased towards whole pixels (0.2 px RMS per block on
a test texture): shifting the block back by the estimate and correlating again (``refinements``)
halves the step's error on the drives (std 0.11 -> 0.05 px on the rear, 0.17 -> 0.09 on the front,
seeds 1-2) and the pitch RMS after the first 15 frames (rear 1.4 / 0.9 -> 0.9 / 0.6 mrad, front
1.2 / 0.7 -> 0.7 / 0.4); a second pass did not help. Cost: ~1 ms a frame more at 640x360.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import pairwise

import cv2
import numpy as np

from stages.blindspot.lens import distort_points_px
from stages.camera import CameraModel


@dataclass(frozen=True)
class HorizonShiftParams:
    band_above: float = 0.17  # top of the band above the horizon, fraction of the image height
    band_below: float = 0.014  # bottom of the band above the horizon, fraction of the image height
    band_width: float = 0.6  # central fraction of the columns
    min_response: float = 0.05  # blocks whose phase-correlation peak is below this take no part
    blocks: int = 4  # the band is cut into this many blocks side by side
    block_agreement: float = 0.0007  # blocks this far from the median shift (fraction of height) are left out
    refinements: int = 1  # re-correlations after shifting the block back by the estimate
    min_texture: float = 2.0  # blocks whose grey levels vary less than this (std) take no part

    def __post_init__(self) -> None:
        if not 0 <= self.band_below < self.band_above <= 1:
            raise ValueError(
                f"need 0 <= band_below < band_above <= 1, got {self.band_below}, {self.band_above}"
            )
        if not 0 < self.band_width <= 1:
            raise ValueError(f"band_width must be in (0, 1], got {self.band_width}")
        if not 0 <= self.min_response < 1:
            raise ValueError(f"min_response must be in [0, 1), got {self.min_response}")
        if self.blocks < 1:
            raise ValueError(f"blocks must be >= 1, got {self.blocks}")
        if self.refinements < 0:
            raise ValueError(f"refinements must be >= 0, got {self.refinements}")
        if self.min_texture < 0:
            raise ValueError(f"min_texture must be >= 0, got {self.min_texture}")
        if self.block_agreement <= 0:
            raise ValueError(f"block_agreement must be positive, got {self.block_agreement}")


@dataclass(frozen=True)
class HorizonStep:
    """The band's motion since the last frame."""

    shift_px: float | None  # vertical shift of the band, input px (down > 0); None: not measured
    response: float  # the best block's phase-correlation peak (about 0..1)
    blocks_used: int  # blocks that agreed on the step
    pitch_step_rad: float | None  # the pitch change it implies (pitch > 0 looks down)
    band: tuple[int, int, int, int]  # x0, y0, x1, y1 of the band, input px


def _block_shift(
    last: np.ndarray, block: np.ndarray, window: np.ndarray, refinements: int
) -> tuple[float, float]:
    """Vertical shift of ``block`` against ``last`` and the correlation peak."""
    (dx, dy), response = cv2.phaseCorrelate(last, block, window)
    for _ in range(refinements):
        back = cv2.warpAffine(
            block,
            np.array([[1.0, 0.0, -dx], [0.0, 1.0, -dy]]),
            (block.shape[1], block.shape[0]),
            flags=cv2.INTER_CUBIC,
            borderMode=cv2.BORDER_REFLECT,
        )
        (ex, ey), response = cv2.phaseCorrelate(last, back, window)
        dx, dy = dx + ex, dy + ey
    return float(dy), float(response)


def horizon_rate(camera: CameraModel, pitch_rad: float, eps: float = 1e-4) -> float:
    """d(input-frame row of the horizon at the centre column) / d(pitch), px/rad (negative: a
    camera pitching down sees the horizon rise). Through the lens, so a fisheye's is its own."""
    rows = []
    for p in (pitch_rad - eps, pitch_rad + eps):
        undistorted = np.array([[camera.cx, camera.cy - camera.fy * np.tan(p)]])
        rows.append(float(distort_points_px(camera, undistorted)[0, 1]))
    return (rows[1] - rows[0]) / (2 * eps)


class HorizonShift:
    """Vertical motion of the band above the horizon between consecutive frames."""

    def __init__(self, camera: CameraModel, params: HorizonShiftParams = HorizonShiftParams()) -> None:  # noqa: B008
        self.params = params
        horizon = float(distort_points_px(camera, np.array([[camera.cx, camera.horizon_row()]]))[0, 1])
        h, w = camera.height, camera.width
        y0 = int(np.clip(round(horizon - params.band_above * h), 0, h - 1))
        y1 = int(np.clip(round(horizon - params.band_below * h), 0, h))
        x0 = int(round(w * (1 - params.band_width) / 2))
        x1 = int(round(w - x0))
        self.band = (x0, y0, x1, y1)
        self._rate = horizon_rate(camera, camera.pitch_rad)
        self._edges = np.linspace(x0, x1, params.blocks + 1).round().astype(int)
        self._agreement_px = params.block_agreement * h
        # Phase correlation needs a few rows and columns; a horizon at the image's top gives no band.
        self._usable = y1 - y0 >= 8 and int(np.diff(self._edges).min()) >= 8
        self._windows = (
            [cv2.createHanningWindow((int(b - a), y1 - y0), cv2.CV_64F) for a, b in pairwise(self._edges)]
            if self._usable
            else []
        )
        self._last: np.ndarray | None = None

    def reset(self) -> None:
        self._last = None

    def update(self, image: np.ndarray) -> HorizonStep:
        """The band's shift since the last frame (``image`` grey HxW or BGR HxWx3)."""
        x0, y0, x1, y1 = self.band
        if not self._usable:
            return HorizonStep(None, 0.0, 0, None, self.band)
        crop = image[y0:y1, x0:x1]
        if crop.ndim == 3:
            crop = cv2.cvtColor(crop, cv2.COLOR_BGR2GRAY)
        band = crop.astype(np.float64)
        last, self._last = self._last, band
        if last is None:
            return HorizonStep(None, 0.0, 0, None, self.band)
        shifts, best = [], 0.0
        for (a, b), window in zip(pairwise(self._edges - x0), self._windows, strict=True):
            if float(band[:, a:b].std()) < self.params.min_texture:
                continue  # a flat sky: the correlation peak means nothing
            dy, response = _block_shift(last[:, a:b], band[:, a:b], window, self.params.refinements)
            best = max(best, float(response))
            if response >= self.params.min_response:
                shifts.append(dy)
        if not shifts:
            return HorizonStep(None, best, 0, None, self.band)
        values = np.asarray(shifts)
        agree = values[np.abs(values - np.median(values)) <= self._agreement_px]
        if not agree.size:  # an even count split in two groups: the blocks do not agree
            return HorizonStep(None, best, 0, None, self.band)
        dy = float(agree.mean())
        return HorizonStep(dy, best, int(agree.size), dy / self._rate, self.band)
