"""Pinhole distance from the box size (Narayanan 2013, section 4.2, formulas 4-5 and 4-6).

    Z1 = s * f * W / w        (4-5: the vehicle's real width W, its box width w in pixels)
    Z2 = s * f * H / h        (4-6: the real height H, the box height h)
    Z  = (Z1 + Z2) / 2

``f`` is the focal length in pixels of the calibrated image (fx for Z1, fy for Z2) and ``s`` the
ratio of the processed image's size to the calibrated one (1 when the camera model is already at the
frame's size). W and H per class come from the variant file.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from stages.cascade.tracking import TrackedVehicle, TrackingResult


@dataclass(frozen=True)
class DistanceParams:
    """Real vehicle sizes per cascade class (m) and the image scale s."""

    W: dict[str, float] = field(default_factory=lambda: {"rear": 1.8, "side": 4.5})
    H: dict[str, float] = field(default_factory=lambda: {"rear": 1.5, "side": 1.5})
    s: float = 1.0


@dataclass(frozen=True)
class VehicleDistance:
    track_id: int
    state: str
    box: tuple[float, float, float, float]
    Z1: float
    Z2: float
    Z: float


@dataclass(frozen=True)
class DistanceResult:
    vehicles: list[VehicleDistance]


def pinhole_distance(
    box: tuple[float, float, float, float], W: float, H: float, fx: float, fy: float, s: float = 1.0
) -> tuple[float, float, float]:
    """(Z1, Z2, Z) of formulas 4-5 and 4-6 for one box (xyxy, pixels)."""
    w = max(box[2] - box[0], 1e-6)
    h = max(box[3] - box[1], 1e-6)
    Z1 = s * fx * W / w
    Z2 = s * fy * H / h
    return Z1, Z2, (Z1 + Z2) / 2


def distances(tracks: TrackingResult, params: DistanceParams, fx: float, fy: float) -> DistanceResult:
    """Distance of every track."""
    out = []
    for t in tracks.tracks:
        out.append(_one(t, params, fx, fy))
    return DistanceResult(out)


def _one(t: TrackedVehicle, p: DistanceParams, fx: float, fy: float) -> VehicleDistance:
    W = p.W.get(t.label, p.W.get("rear", 1.8))
    H = p.H.get(t.label, p.H.get("rear", 1.5))
    Z1, Z2, Z = pinhole_distance(t.box, W, H, fx, fy, p.s)
    return VehicleDistance(t.track_id, t.state, t.box, Z1, Z2, Z)
