"""Image stabilisation from the global motion vector (seed-000 paper, Fig. 2 and formula 3).

Per frame t, with v(t) the global motion vector (formulas 1-2, ``stages.motion``):

* memory scale: U(t) = mean of v over the ``L`` frames before t, the motion the driver intends
  (a pan, a slow pitch on a hill); what is left, v(t) - U(t), is shake;
* cumulative offset (formula 3): M(t) = M(t-1) + v(t) - U(t), where the frame now sits relative to
  where it would be without the shake;
* compensation: the frame is shifted by -M(t), the opposite way;
* maximum offset: when |M| reaches ``T1`` (either axis) M is reset to 0. The paper resets M when
  M >= T1; we compare each axis' magnitude, since a negative offset runs off the frame just the same.
* M is a signed sum per axis, where the paper's M grows by the shake's magnitude. A magnitude
  cannot say which way to shift the frame, and it grows under any shake, even one that comes back:
  on the rendered shaky drive (seed 0, 5 s) a magnitude M reaches T1 = 30 px 4 times, each reset a
  jump of the whole frame; the signed offset never does (it stays within the shake's amplitude).
* U(t) leaves out frame t: with it, a jolt of s px was compensated by (1 - 1/L) s only
  (tests/test_stabilization.py). After a reset, the foreground stage moves the frames it keeps
  by the same jump (replay/stacks/looming/wiring.py).

The "original" variant compensates the raw global motion: ``L = 0`` means no memory, U = 0, so
every motion, intended or not, accumulates into M (and the frame snaps back at every T1 reset).

Quality: ITF (interframe transformation fidelity) = mean PSNR between consecutive stabilised
frames, computed on uint8 frames with MAX = 255 and a ``border`` margin excluded (the shifted-in
black edges). The paper reports 54-82 dB; for uint8 frames that needs MSE < 0.41, i.e. consecutive
frames identical to within rounding, which no moving camera gives: real values are 20-40 dB.
We report what the formula gives.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import cv2
import numpy as np

from stages.looming.units import scaled_to_width


@dataclass(frozen=True)
class StabilizationParams:
    L: int = 15  # memory scale, frames (0 = no memory: compensate the raw motion, the "original")
    T1: float = 30.0  # maximum offset, pixels: |M| >= T1 resets M
    reference_width: float = 0.0  # T1 is meant at this image width (ours; 0 = pixels as given)

    def at_width(self, width: int) -> StabilizationParams:
        """These parameters for frames ``width`` px wide."""
        return scaled_to_width(self, width, lengths=("T1",))

    def __post_init__(self) -> None:
        if self.L < 0:
            raise ValueError(f"L must be >= 0, got {self.L}")
        if self.T1 <= 0:
            raise ValueError(f"T1 must be positive, got {self.T1}")


@dataclass(frozen=True)
class Stabilized:
    """One stabilised frame and the quantities of Fig. 2."""

    frame: np.ndarray  # the input shifted by ``compensation`` (same shape and dtype)
    intended_motion: tuple[float, float]  # U(t)
    shake: tuple[float, float]  # v(t) - U(t)
    cumulative_offset: tuple[float, float]  # M(t), after any reset
    compensation: tuple[float, float]  # the shift applied to the frame, -M(t)
    reset: bool  # M reached T1 on this frame and was reset
    psnr_to_previous: float | None  # PSNR (dB) to the previous stabilised frame, T1 border excluded


def shift_image(image: np.ndarray, shift: tuple[float, float]) -> np.ndarray:
    """Translate by (dx, dy) pixels, sub-pixel, black where nothing was."""
    dx, dy = shift
    if dx == 0.0 and dy == 0.0:
        return image
    matrix = np.float32([[1.0, 0.0, dx], [0.0, 1.0, dy]])
    return cv2.warpAffine(
        image,
        matrix,
        (image.shape[1], image.shape[0]),
        flags=cv2.INTER_LINEAR,
        borderMode=cv2.BORDER_CONSTANT,
    )


class Stabilizer:
    """Fig. 2 as a small state machine over the drive."""

    def __init__(self, params: StabilizationParams | None = None) -> None:
        self.params = params or StabilizationParams()
        self.reset()

    def reset(self) -> None:
        self._recent: deque[np.ndarray] = deque(maxlen=max(self.params.L, 1))
        self._offset = np.zeros(2)
        self._itf = ITF(border=math.ceil(self.params.T1))

    def update(self, image: np.ndarray, motion: tuple[float, float], valid: bool = True) -> Stabilized:
        """Stabilise ``image`` given its global motion vector relative to the previous frame."""
        v = np.asarray(motion, dtype=np.float64) if valid else np.zeros(2)
        # U(t) is the mean of the L frames before this one (formula 3): with this frame's own
        # motion in the mean, a jolt of s px was compensated by only (1 - 1/L) s.
        intended = np.mean(self._recent, axis=0) if self.params.L > 0 and self._recent else np.zeros(2)
        if self.params.L > 0:
            self._recent.append(v)
        shake = v - intended
        self._offset = self._offset + shake
        reset = bool(np.any(np.abs(self._offset) >= self.params.T1))
        if reset:
            self._offset = np.zeros(2)
        compensation = -self._offset
        frame = shift_image(image, (float(compensation[0]), float(compensation[1])))
        fidelity = self._itf.add(cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY) if frame.ndim == 3 else frame)
        return Stabilized(
            frame=frame,
            intended_motion=(float(intended[0]), float(intended[1])),
            shake=(float(shake[0]), float(shake[1])),
            cumulative_offset=(float(self._offset[0]), float(self._offset[1])),
            compensation=(float(compensation[0]), float(compensation[1])),
            reset=reset,
            psnr_to_previous=fidelity,
        )


def psnr(a: np.ndarray, b: np.ndarray, border: int = 0, max_value: float = 255.0) -> float:
    """PSNR in dB of two uint8 images over their interior (``border`` pixels dropped each side)."""
    if a.shape != b.shape:
        raise ValueError(f"shapes differ: {a.shape} vs {b.shape}")
    if border:
        a = a[border:-border, border:-border]
        b = b[border:-border, border:-border]
    if a.size == 0:  # a frame no wider than twice the border has no interior to compare
        return math.nan
    # cv2.norm sums the squares in double precision without float64 copies of the frames.
    mse = cv2.norm(a, b, cv2.NORM_L2SQR) / a.size
    return math.inf if mse == 0.0 else 10.0 * math.log10(max_value**2 / mse)


class ITF:
    """Running interframe transformation fidelity: mean PSNR of consecutive frames."""

    def __init__(self, border: int) -> None:
        self.border = border
        self._previous: np.ndarray | None = None
        self._total = 0.0
        self.count = 0

    def add(self, frame: np.ndarray) -> float | None:
        """Add the next frame; returns this pair's PSNR (None for the first frame)."""
        value = None
        if self._previous is not None:
            value = psnr(self._previous, frame, self.border)
            self._total += value
            self.count += 1
        self._previous = frame
        return value

    @property
    def value(self) -> float:
        return self._total / self.count if self.count else math.nan
