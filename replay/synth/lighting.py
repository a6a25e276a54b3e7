"""Light that is not weather: dusk and a low sun's glare, applied to a rendered frame (issue 31's safe
drives). The ground truth is unchanged; only what the camera sees is.

- **dusk**: the scene at a third of its daylight exposure, bluer, its shadows crushed (gamma 1.4);
  the sensor's gain raises its noise (the scenario's ``noise_sigma``).
- **glare**: a low sun just above the horizon ahead: a veiling glare (light scattered in the lens
  and the windscreen) that falls off with the angle from the sun, a streak along the horizon, both
  added to the image and clipped, and flickering by up to 15 % at 2-4 Hz as trees beside the road
  cut the sun. The sun's column and the flicker's phase come from the seed.
"""

from __future__ import annotations

import math

import numpy as np

LIGHTINGS: tuple[str, ...] = ("day", "dusk", "glare")
_GLARE_STREAM = 9


class Lighting:
    """Applies one drive's lighting frame by frame (its glare pattern is computed once)."""

    def __init__(
        self, lighting: str, width: int, height: int, horizon_row: float, seed: int, fps: float
    ) -> None:
        if lighting not in LIGHTINGS:
            raise ValueError(f"lighting must be one of {LIGHTINGS}, got {lighting!r}")
        self.lighting = lighting
        self.fps = fps
        rng = np.random.default_rng([seed, _GLARE_STREAM])
        self._flicker_hz = float(rng.uniform(2.0, 4.0))
        self._phase = float(rng.uniform(0.0, 2.0 * math.pi))
        self._glare: np.ndarray | None = None
        if lighting == "glare":
            sun_x = float(rng.uniform(0.35, 0.65)) * width
            sun_y = horizon_row - 0.06 * height
            ys, xs = np.mgrid[0:height, 0:width].astype(np.float32)
            distance = np.hypot(xs - sun_x, ys - sun_y) / width
            veil = 200.0 / (1.0 + (distance / 0.08) ** 2)  # falls off as the inverse square of the angle
            streak = (
                90.0
                * np.exp(-(((ys - sun_y) / (0.012 * height)) ** 2))
                * np.exp(-np.abs(xs - sun_x) / (0.5 * width))
            )
            # Warm light: more in red and green than in blue (BGR).
            self._glare = (veil + streak)[..., None] * np.array([0.85, 0.97, 1.0], np.float32)

    def apply(self, image: np.ndarray, index: int) -> np.ndarray:
        if self.lighting == "day":
            return image
        if self.lighting == "dusk":
            scaled = (
                255.0 * (image.astype(np.float32) / 255.0) ** 1.4 * np.array([0.42, 0.33, 0.3], np.float32)
            )
            return np.clip(scaled + 0.5, 0, 255).astype(np.uint8)
        assert self._glare is not None
        t = index / self.fps
        gain = 1.0 + 0.15 * math.sin(2.0 * math.pi * self._flicker_hz * t + self._phase)
        return np.clip(image.astype(np.float32) + gain * self._glare + 0.5, 0, 255).astype(np.uint8)
