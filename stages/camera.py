"""Camera model shared by readers, the synthetic renderer and the geometric stages.

Conventions (OpenCV): camera axes x right, y down, z forward. The road is the plane
y = mounting_height_m in a level camera frame; ``pitch_rad`` > 0 tilts the optical axis
down towards the road. Pixel coordinates have their origin at the top-left pixel's centre.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field, replace
from typing import Literal

import cv2
import numpy as np

DistortionModel = Literal["none", "radial", "fisheye"]
Facing = Literal["front", "rear"]


_DISTORTION_COUNTS: dict[str, tuple[int, ...]] = {"none": (0,), "radial": (1, 2, 3), "fisheye": (4,)}


def _check_finite(name: str, value: object) -> None:
    if not isinstance(value, numbers.Real) or isinstance(value, bool) or not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number, got {value!r}")


@dataclass(frozen=True)
class CameraModel:
    """Intrinsics, lens distortion and mounting of one camera."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    distortion_model: DistortionModel = "none"
    # radial: (k1, k2, k3); fisheye: (k1, k2, k3, k4) as in OpenCV's fisheye model.
    distortion: tuple[float, ...] = ()
    mounting_height_m: float = 1.2
    pitch_rad: float = 0.0
    facing: Facing = "front"
    # Names of the fields above that are estimates rather than calibrated values.
    estimated: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        # Checked here, once, because camera files are hand-edited: a NaN or a string would
        # otherwise pass the comparisons below (NaN <= 0 is False) and fail on the first frame.
        for name in ("width", "height"):
            value = getattr(self, name)
            if not isinstance(value, numbers.Integral) or isinstance(value, bool):
                raise ValueError(f"{name} must be a whole number of pixels, got {value!r}")
        if self.width <= 0 or self.height <= 0:
            raise ValueError(f"image size must be positive, got {self.width}x{self.height}")
        for name in ("fx", "fy", "cx", "cy", "mounting_height_m", "pitch_rad"):
            _check_finite(name, getattr(self, name))
        if self.fx <= 0 or self.fy <= 0:
            raise ValueError(f"focal lengths must be positive, got fx={self.fx}, fy={self.fy}")
        if self.mounting_height_m <= 0:
            raise ValueError(f"mounting_height_m must be positive, got {self.mounting_height_m}")
        if self.distortion_model not in _DISTORTION_COUNTS:
            raise ValueError(
                f"distortion model must be one of {', '.join(_DISTORTION_COUNTS)}, "
                f"got {self.distortion_model!r}"
            )
        for i, k in enumerate(self.distortion):
            _check_finite(f"distortion[{i}]", k)
        if not all(isinstance(name, str) for name in self.estimated):
            raise ValueError(f"estimated must list field names, got {self.estimated!r}")
        expected = _DISTORTION_COUNTS[self.distortion_model]
        if len(self.distortion) not in expected and not (
            self.distortion_model == "none" and all(k == 0 for k in self.distortion)
        ):
            raise ValueError(
                f"distortion model {self.distortion_model!r} takes {expected} coefficients, "
                f"got {len(self.distortion)}"
            )
        if self.facing not in ("front", "rear"):
            raise ValueError(f"facing must be 'front' or 'rear', got {self.facing!r}")

    @classmethod
    def from_fov(
        cls, width: int, height: int, horizontal_fov_deg: float = 60.0, **kwargs: object
    ) -> CameraModel:
        """A pinhole camera with square pixels and the principal point at the image centre."""
        fx = (width / 2.0) / np.tan(np.radians(horizontal_fov_deg) / 2.0)
        return cls(width, height, fx, fx, (width - 1) / 2.0, (height - 1) / 2.0, **kwargs)  # type: ignore[arg-type]

    @property
    def K(self) -> np.ndarray:  # noqa: N802 - the textbook name of the intrinsic matrix
        """3x3 intrinsic matrix."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def with_size(self, width: int, height: int) -> CameraModel:
        """The same camera for an image resized to width x height."""
        sx, sy = width / self.width, height / self.height
        return replace(
            self,
            width=width,
            height=height,
            fx=self.fx * sx,
            fy=self.fy * sy,
            cx=(self.cx + 0.5) * sx - 0.5,
            cy=(self.cy + 0.5) * sy - 0.5,
        )

    def rotation_level_to_camera(self, extra_pitch_rad: float = 0.0) -> np.ndarray:
        """Rotation taking level-frame vectors (y down, z forward along the road) to camera axes."""
        p = self.pitch_rad + extra_pitch_rad
        c, s = np.cos(p), np.sin(p)
        # Pitching down by p rotates the camera about its x axis.
        return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])

    def horizon_row(self) -> float:
        """Image row of the horizon (the road's vanishing line) for a distortion-free camera."""
        return self.cy - self.fy * np.tan(self.pitch_rad)

    def distort_normalized(self, xy: np.ndarray) -> np.ndarray:
        """Apply lens distortion to normalised image coordinates (N, 2)."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        if self.distortion_model == "none" or not any(self.distortion):
            return xy
        if self.distortion_model == "radial":
            k1, k2, k3 = (list(self.distortion) + [0.0, 0.0, 0.0])[:3]
            r2 = np.sum(xy * xy, axis=1, keepdims=True)
            return xy * (1.0 + k1 * r2 + k2 * r2**2 + k3 * r2**3)
        pts = xy.reshape(-1, 1, 2)
        out = cv2.fisheye.distortPoints(pts, np.eye(3), np.asarray(self.distortion, dtype=np.float64))
        return out.reshape(-1, 2)

    def project(self, points_camera: np.ndarray) -> np.ndarray:
        """Project camera-frame points (N, 3) with z > 0 to pixels (N, 2), applying distortion."""
        pts = np.asarray(points_camera, dtype=np.float64).reshape(-1, 3)
        xy = pts[:, :2] / pts[:, 2:3]
        xy = self.distort_normalized(xy)
        return np.column_stack([self.fx * xy[:, 0] + self.cx, self.fy * xy[:, 1] + self.cy])

    def undistort_pixels(self, pixels: np.ndarray) -> np.ndarray:
        """Normalised, distortion-free image coordinates (N, 2) of distorted pixels (N, 2)."""
        px = np.asarray(pixels, dtype=np.float64).reshape(-1, 1, 2)
        if self.distortion_model == "none" or not any(self.distortion):
            xy = (px.reshape(-1, 2) - [self.cx, self.cy]) / [self.fx, self.fy]
            return xy
        d = np.asarray(self.distortion, dtype=np.float64)
        if self.distortion_model == "radial":
            dist = np.array([d[0], d[1], 0.0, 0.0, d[2] if len(d) > 2 else 0.0])
            return cv2.undistortPoints(px, self.K, dist).reshape(-1, 2)
        return cv2.fisheye.undistortPoints(px, self.K, d).reshape(-1, 2)
