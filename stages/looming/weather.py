"""Weather recognition from image statistics (seed-000 paper, formulas 4-9).

Features of the grey image L (levels z = 0..255), the paper's symbols:

* B, brightness (formula 4): mean grey level / 255.
* A, sharpness (formula 5): mean gradient magnitude / 255 (central differences).
* p_r, neighbourhood proportion (formula 6): the share of horizontally and vertically adjacent
  pixel pairs whose grey levels differ by r, r = 0..255.
* C, contrast (formula 6): sum_r r^2 p_r / 255^2, the grey-level co-occurrence contrast of
  neighbouring pixels computed from p_r (it equals the GLCM contrast without building the matrix).
* sigma, standard deviation (formula 7) of z / 255.
* R, smoothness (formula 8): 1 / (1 + sigma^2), as the issue states it (Gonzalez & Woods write
  1 - 1/(1 + sigma^2); the two differ by a constant and a sign, which the fitted weights absorb).
* e, entropy (formula 9): -sum_z p(z) log2 p(z) / 8 of the grey-level histogram.

Scores: w_k = a_k0 + sum_j a_kj x_j for k = sunny, cloudy, foggy, where x are the features
standardised with the fitted means and spreads; the label is the highest score. The paper gives
the form but not the weights a_ij: we fit them (multinomial logistic regression) on rendered scenes
(``scripts/fit_weather.py``) and keep them in the variant file, so a variant can carry its own.
"""

from __future__ import annotations

from collections import Counter, deque
from dataclasses import dataclass

import cv2
import numpy as np

FEATURES = ("B", "A", "C", "sigma", "R", "e")
# The paper says cloudy; the ground truth (and the renderer) call it overcast.
LABELS = ("sunny", "overcast", "foggy")


@dataclass(frozen=True)
class WeatherParams:
    # a_ij: one row per label (sunny, cloudy, foggy), [a_k0, a_k1 .. a_k6] over FEATURES.
    a: tuple[tuple[float, ...], ...] = ()
    feature_mean: tuple[float, ...] = ()  # standardisation fitted with a
    feature_std: tuple[float, ...] = ()
    downsample: int = 2  # features are computed on a 1/downsample image (statistics barely change)
    # Pixels (ours, issue 12; 0 = use downsample). The features are computed on the frame resized
    # to this width instead: sharpness and contrast are differences of neighbouring pixels, so
    # they depend on the resolution, and the weights hold where they were fitted (320 px: the
    # 640x360 drives at downsample 2, scripts/fit_weather.py). At 1280x720 it is also 4x cheaper.
    working_width: int = 0

    def __post_init__(self) -> None:
        n = len(FEATURES)
        if self.a and (len(self.a) != len(LABELS) or any(len(row) != n + 1 for row in self.a)):
            raise ValueError(
                f"a must be {len(LABELS)} rows of {n + 1} weights (bias + {', '.join(FEATURES)})"
            )
        if self.a and (len(self.feature_mean) != n or len(self.feature_std) != n):
            raise ValueError(f"feature_mean and feature_std need {n} values each")
        if self.downsample < 1:
            raise ValueError(f"downsample must be >= 1, got {self.downsample}")
        if self.working_width < 0:
            raise ValueError(f"working_width must be >= 0 (0 = use downsample), got {self.working_width}")


@dataclass(frozen=True)
class WeatherFeatures:
    B: float
    A: float
    C: float
    sigma: float
    R: float
    e: float

    def vector(self) -> np.ndarray:
        return np.array([getattr(self, name) for name in FEATURES])


@dataclass(frozen=True)
class Weather:
    features: WeatherFeatures
    scores: tuple[float, float, float]  # w1 (sunny), w2 (cloudy = overcast), w3 (foggy)
    label: str


def weather_features(gray: np.ndarray, downsample: int = 1, width: int = 0) -> WeatherFeatures:
    """Formulas 4-9 on a grey uint8 image, shrunk to ``width`` px wide when it is wider (else,
    with no ``width``, by ``downsample``)."""
    if gray.ndim != 2 or gray.dtype != np.uint8:
        raise ValueError(f"expected a grey uint8 image, got {gray.dtype} {gray.shape}")
    if width > 0:
        if gray.shape[1] > width:
            height = max(1, round(gray.shape[0] * width / gray.shape[1]))
            gray = cv2.resize(gray, (width, height), interpolation=cv2.INTER_AREA)
    elif downsample > 1:
        gray = cv2.resize(
            gray, (gray.shape[1] // downsample, gray.shape[0] // downsample), interpolation=cv2.INTER_AREA
        )
    z = gray.astype(np.float32)
    brightness = float(z.mean()) / 255.0
    gx = (z[1:-1, 2:] - z[1:-1, :-2]) / 2.0
    gy = (z[2:, 1:-1] - z[:-2, 1:-1]) / 2.0
    sharpness = float(np.mean(np.sqrt(gx * gx + gy * gy))) / 255.0
    differences = np.concatenate(
        [
            np.abs(np.diff(gray.astype(np.int16), axis=1)).ravel(),
            np.abs(np.diff(gray.astype(np.int16), axis=0)).ravel(),
        ]
    )
    p_r = np.bincount(differences, minlength=256) / differences.size
    r = np.arange(p_r.size, dtype=np.float64)
    contrast = float(np.sum(r * r * p_r)) / 255.0**2
    sigma = float(z.std()) / 255.0
    smoothness = 1.0 / (1.0 + sigma * sigma)
    histogram = np.bincount(gray.ravel(), minlength=256) / gray.size
    nonzero = histogram[histogram > 0]
    entropy = float(-np.sum(nonzero * np.log2(nonzero))) / 8.0
    return WeatherFeatures(brightness, sharpness, contrast, sigma, smoothness, entropy)


def fit_weather_weights(
    features: np.ndarray, labels: list[str], ridge: float = 1e-2
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """a_ij (3 x 7) by multinomial logistic regression on standardised features.

    Returns (a, feature_mean, feature_std). The scores stay linear in the features, as the paper
    has them; softmax fitting rather than least squares on one-hot targets because least squares
    "masks" a class whose features lie between the other two (overcast, between sunny and foggy
    in brightness and contrast), which then never wins. A small L2 penalty (``ridge``) keeps the
    weights finite when the classes separate perfectly.
    """
    from scipy.optimize import minimize

    x = np.asarray(features, dtype=np.float64)
    mean = x.mean(axis=0)
    std = x.std(axis=0)
    std[std == 0] = 1.0
    design = np.column_stack([np.ones(len(x)), (x - mean) / std])
    targets = np.array([[1.0 if label == name else 0.0 for name in LABELS] for label in labels])
    shape = (len(LABELS), design.shape[1])

    def loss(flat: np.ndarray) -> tuple[float, np.ndarray]:
        a = flat.reshape(shape)
        scores = design @ a.T
        scores -= scores.max(axis=1, keepdims=True)
        probabilities = np.exp(scores)
        probabilities /= probabilities.sum(axis=1, keepdims=True)
        penalty = ridge * np.sum(a[:, 1:] ** 2)
        value = -np.sum(targets * np.log(probabilities + 1e-300)) / len(x) + penalty
        gradient = (probabilities - targets).T @ design / len(x)
        gradient[:, 1:] += 2 * ridge * a[:, 1:]
        return float(value), gradient.ravel()

    result = minimize(loss, np.zeros(np.prod(shape)), jac=True, method="L-BFGS-B")
    return result.x.reshape(shape), mean, std


class WeatherClassifier:
    def __init__(self, params: WeatherParams) -> None:
        if not params.a:
            raise ValueError("weather weights a are missing: fit them with scripts/fit_weather.py")
        self.params = params
        self._a = np.asarray(params.a, dtype=np.float64)
        self._mean = np.asarray(params.feature_mean, dtype=np.float64)
        self._std = np.asarray(params.feature_std, dtype=np.float64)

    def classify(self, gray: np.ndarray) -> Weather:
        features = weather_features(gray, self.params.downsample, self.params.working_width)
        x = (features.vector() - self._mean) / self._std
        scores = self._a[:, 0] + self._a[:, 1:] @ x
        label = LABELS[int(np.argmax(scores))]
        return Weather(features, (float(scores[0]), float(scores[1]), float(scores[2])), label)


class PrevailingWeather:
    """The label most frequent over the last ``window_s`` seconds (ties: the latest of them).

    Weather changes over minutes, while the per-frame label flickers where two scores are close
    (c29: 10 frames of 242 read overcast, 6 of them just before its collision); what the weather adapts must
    not switch from frame to frame.
    """

    def __init__(self, window_s: float = 1.0) -> None:
        if window_s < 0:
            raise ValueError(f"window_s must be >= 0, got {window_s}")
        self.window_s = window_s
        self._recent: deque[tuple[float, str]] = deque()

    def update(self, time_s: float, label: str) -> str:
        """Add this frame's label; returns the prevailing one."""
        self._recent.append((time_s, label))
        while self._recent[0][0] < time_s - self.window_s:
            self._recent.popleft()
        counts = Counter(name for _, name in self._recent)
        most = max(counts.values())
        return next(name for _, name in reversed(self._recent) if counts[name] == most)
