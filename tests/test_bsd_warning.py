"""Seed 001, formulas 11-13: range filter, v_rel, t_C and W_C on exact and noisy ranges."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pytest

from replay.ground_truth import GroundTruth, GroundTruthObject
from replay.stacks.blindspot.truth import true_level
from replay.synth.scenarios import rear_fisheye_camera
from stages.blindspot.vanishing import ground_distance
from stages.blindspot.warning import (
    CollisionRisk,
    RiskEstimator,
    WarningParams,
    contact_pixel,
    warning_level,
    zone_from_boundaries,
    zone_from_lateral,
)
from stages.camera import CameraModel


@dataclass(frozen=True)
class _Track:
    track_id: int
    box: tuple[float, float, float, float]
    class_name: str = "car"


def test_formula_13_levels() -> None:
    p = WarningParams()
    assert warning_level(40.0, 1.0, p) == 3  # t_C < Tt1
    assert warning_level(40.0, 2.0, p) == 2
    assert warning_level(40.0, 3.0, p) == 1
    assert warning_level(40.0, 5.0, p) == 0
    assert warning_level(4.0, 10.0, p) == 3  # d < Td1 alone
    assert warning_level(12.0, None, p) == 1


def test_thresholds_must_be_ordered() -> None:
    with pytest.raises(ValueError):
        WarningParams(Tt1=3.0, Tt2=2.0)
    with pytest.raises(ValueError):
        WarningParams(zones=("ego", "behind"))


def test_zones_rear_camera_mirrors() -> None:
    bounds = {"ego_left": 300.0, "ego_right": 340.0}
    assert zone_from_boundaries(320, bounds, "front") == "ego"
    assert zone_from_boundaries(280, bounds, "front") == "left"
    assert zone_from_boundaries(280, bounds, "rear") == "right"  # the image's left is the ego's right
    assert zone_from_boundaries(200, bounds, "front") is None  # beyond one lane width
    assert zone_from_lateral(3.4, 3.5, "front") == "right"
    assert zone_from_lateral(3.4, 3.5, "rear") == "left"
    assert zone_from_lateral(0.5, 3.5, "rear") == "ego"


@pytest.mark.parametrize("fps", [15.0, 30.0, 60.0])
def test_ttc_of_a_noisy_constant_approach(fps: float) -> None:
    """A car closing at 6 m/s from 40 m, ranges with 2 % noise (about 1 px of box bottom at 20 m on
    a 640 px front camera): once the filter has settled (2 s), t_C is within 10 % of the truth (the
    issue's bound, where the true t_C < 4 s) on at least 90 % of frames, and the median v_rel error
    is under 0.6 m/s (10 %), at several frame rates."""
    rng = np.random.default_rng(0)
    params = WarningParams(zones=("ego",))
    risk = RiskEstimator(params, facing="front")
    closing = 6.0
    errors, speed_errors = [], []
    for i in range(int(6.0 * fps)):
        t = i / fps
        truth = 40.0 - closing * t
        measured = truth * (1 + 0.02 * rng.standard_normal())
        result = risk.update(
            [_Track(1, (300, 200, 340, 230))],
            lambda px, d=measured: (d, 0.0),
            None,
            0.0,
            round(t * 1e9),
        )
        obj = result.objects[0]
        if t > 2.0 and truth / closing < 4.0:
            errors.append(abs(obj.ttc_s - truth / closing) / (truth / closing))
            speed_errors.append(abs(obj.v_rel_mps + closing))
    errors = np.array(errors)
    within = np.mean(errors <= 0.1)
    print(f"{fps} fps: t_C within 10 % on {within:.0%} of frames, p95 {np.percentile(errors, 95):.1%}")
    assert np.mean(errors <= 0.10) >= 0.9
    assert np.median(speed_errors) < 0.6


def test_receding_and_out_of_zone_objects_do_not_warn() -> None:
    params = WarningParams()  # rear camera: the adjacent lanes only
    risk = RiskEstimator(params, facing="rear")
    for i in range(60):
        d = 8.0 + 0.2 * i  # pulling away
        result = risk.update(
            [_Track(1, (0, 0, 10, 10)), _Track(2, (20, 0, 30, 10))],
            lambda px, d=d: (d, 3.5 if px[0] < 10 else 0.0),
            None,
            0.0,
            round(i / 30 * 1e9),
        )
        assert result.level == 0
    # Track 2 approaches in the ego lane behind: no blind-spot warning either.
    assert result.objects[1].zone == "ego"


def _gt_object(lane: int, distance: float, closing: float) -> GroundTruthObject:
    return GroundTruthObject(
        track_id=1,
        label="car",
        box_xyxy=(0, 0, 10, 10),
        distance_m=distance,
        ttc_s=distance / closing if closing > 0 else None,
        lateral_m=3.5 * lane,
        lane=lane,
        closing_mps=closing,
    )


def test_true_level_from_the_scene() -> None:
    params = WarningParams()
    truth = GroundTruth(0, 0, objects=[_gt_object(1, 12.0, 6.0)])  # t_C 2 s in an adjacent lane
    assert true_level(truth, params, "rear") == 2
    assert true_level(truth, params, "front") == 0  # a front camera warns about the ego lane only
    truth = GroundTruth(0, 0, objects=[_gt_object(0, 12.0, 6.0)])
    assert true_level(truth, params, "front") == 2
    assert true_level(GroundTruth(0, 0, objects=[_gt_object(1, 12.0, -2.0)]), params, "rear") == 0


def _face_box(camera: CameraModel, distance: float, lateral: float) -> tuple[float, float, float, float]:
    """The image box of a 1.8 x 4.5 x 1.5 m vehicle whose near face is ``distance`` m from the
    camera along the road, centred ``lateral`` m to the image's right: its 8 corners (and points
    along its edges, which a lens bends) through the camera, as a detector would box it."""
    half = 0.9
    xs = np.linspace(lateral - half, lateral + half, 9)
    zs = np.linspace(distance, distance + 4.5, 9)
    ys = (camera.mounting_height_m, camera.mounting_height_m - 1.5)  # level frame, y down
    points = np.array(
        [(x, y, z) for y in ys for x in xs for z in (distance, distance + 4.5)]
        + [(x, y, z) for y in ys for x in (lateral - half, lateral + half) for z in zs]
    )
    in_camera = points @ camera.rotation_level_to_camera().T
    px = camera.project(in_camera)
    return (px[:, 0].min(), px[:, 1].min(), px[:, 0].max(), px[:, 1].max())


@pytest.mark.parametrize(("pitch", "height"), [(0.27, 1.0), (0.33, 1.0), (0.30, 1.5)])
def test_contact_pixel_ranges_a_fisheye_box_at_its_near_face(pitch: float, height: float) -> None:
    """The rendered drives' 140-degree rear fisheye (two mounting pitches, and an SUV's 1.5 m
    mounting height, which the drives do not have): a vehicle in the next lane, boxed exactly. From
    10 m on the bottom centre reads its range short by 1.3-5.5 % (the lens bends the row); the
    face's outer end is within 1.5 % of the truth from 3 to 30 m (at most 1.1 %), in the next lanes
    and behind. Through a pinhole the two agree."""
    fisheye = replace(
        rear_fisheye_camera(np.random.default_rng(0)), pitch_rad=pitch, mounting_height_m=height
    )
    pinhole = CameraModel.from_fov(640, 360, 90.0)
    for camera in (fisheye, pinhole):
        principal = (camera.cx, camera.cy) if camera.distortion_model != "none" else None
        for distance in (3.0, 5.0, 10.0, 20.0, 30.0):
            for lateral in (-3.5, 0.0, 3.5):
                box = _face_box(camera, distance, lateral)
                centre, _ = ground_distance(camera, ((box[0] + box[2]) / 2, box[3]), camera.pitch_rad)
                contact, _ = ground_distance(camera, contact_pixel(box, principal), camera.pitch_rad)
                assert abs(contact - distance) / distance < 0.015, (
                    camera.distortion_model,
                    distance,
                    lateral,
                )
                if camera is pinhole:
                    assert contact == pytest.approx(centre, rel=1e-9)
                elif distance >= 10.0 and lateral != 0.0:
                    assert (distance - centre) / distance > 0.01  # what the centre would have said


def _overtake(
    risk: RiskEstimator,
    whole: tuple[float, float, float, float],
    cut_box: tuple[float, float, float, float],
    lateral: float,
    lanes: object,
) -> list[tuple[float, bool, CollisionRisk]]:
    """A car closing at 7 m/s from 12 m behind a rear camera for 3 s: its box is ``whole`` until it
    is 1.5 m away, then ``cut_box`` (run out of the image's side), where the measured range sticks
    at 1 m. Per frame: the true range, whether the box was cut, and the frame's result."""
    steps = []
    for i in range(90):
        t = i / 30
        truth = 12.0 - 7.0 * t
        cut = truth < 1.5
        measured = 1.0 if cut else max(truth, 1.0)  # the cut box's bottom: a stuck range
        result = risk.update(
            [_Track(1, cut_box if cut else whole)],
            lambda px, d=measured: (d, lateral),
            lanes,  # type: ignore[arg-type]
            0.0,
            round(t * 1e9),
        )
        steps.append((truth, cut, result))
    return steps


def test_a_vehicle_drawing_alongside_stays_warned() -> None:
    """A car overtaking in the next lane behind a rear camera at 7 m/s: once its box runs out of
    the image's side, its bottom row no longer shows its near face (the range measured there sticks
    near 1 m). The range coasts on the filter through 0 instead, and the warning stays at level 3
    while the car is alongside; a car only ever seen cut (coming into view) is measured as it is."""
    params = WarningParams()
    risk = RiskEstimator(params, facing="rear", image_width=640)
    steps = _overtake(risk, (150.0, 100.0, 300.0, 200.0), (0.0, 100.0, 200.0, 300.0), 3.5, None)
    levels = [result.level for _, _, result in steps]
    ranges = [result.objects[0].distance_m for _, _, result in steps]
    for truth, cut, result in steps:
        if cut:
            assert result.objects[0].distance_m == pytest.approx(truth, abs=0.6)
    assert all(level == 3 for level, d in zip(levels, ranges, strict=True) if d < 5.0)
    assert min(ranges) < -3.0  # it went on past the camera
    entering = RiskEstimator(params, facing="rear", image_width=640)
    for i, d in enumerate((9.0, 8.5, 8.0)):  # cut from its first frame: measured, not coasted
        result = entering.update(
            [_Track(2, (0.0, 100.0, 80.0, 200.0))], lambda px, d=d: (d, 3.5), None, 0.0, i * 33_333_333
        )
    assert result.objects[0].distance_m == pytest.approx(8.0, abs=0.5)


def test_a_vehicle_alongside_keeps_its_lane_when_its_box_is_cut() -> None:
    """The same overtaking car with the tracked lanes giving the zones. Through a rear fisheye the
    ego boundaries run outside the image near its bottom, so the cut box's bottom centre reads as
    inside the ego lane there. The car keeps the zone it had while seen whole (its left, the
    image's right), and the warning stays at 3 to the end; before, it read "ego" and dropped to 0
    (on seed 1's rear drive fed the true boxes and pitch, W_C 90.8 % of frames -> 100 %)."""

    def lanes(row: float) -> dict[str, float]:
        if row > 250:  # the near rows: the ego boundaries are outside the 640 px image
            return {"ego_left": -40.0, "ego_right": 680.0}
        return {"adjacent_left": 20.0, "ego_left": 250.0, "ego_right": 390.0, "adjacent_right": 620.0}

    risk = RiskEstimator(WarningParams(), facing="rear", image_width=640)
    steps = _overtake(risk, (430.0, 100.0, 520.0, 200.0), (440.0, 100.0, 640.0, 300.0), -3.5, lanes)
    zones = [result.objects[0].zone for _, _, result in steps]
    levels = [(result.level, result.objects[0].distance_m) for _, _, result in steps]
    assert set(zones) == {"left"}
    assert all(level == 3 for level, d in levels if d is not None and d < 5.0)
    assert sum(d is not None and d < 0 for _, d in levels) > 20  # alongside and past the camera


def test_a_young_range_filter_gives_no_ttc() -> None:
    """A car 25 m ahead at the same speed, its ranges jittering by +-1 m (1 px of box bottom there
    on a 640 px front camera). Without ``min_track_s`` the young filter's rate is that jitter: a
    t_C under 4 s within 0.1 s for a car that is not closing at all. With 0.5 s no t_C comes before
    the filter is half a second old, and after it the rate has settled: no warning."""
    ranges = 25.0 + np.random.default_rng(0).uniform(-1.0, 1.0, 60)
    first_ttc = {}
    for min_track_s in (0.0, 0.5):
        risk = RiskEstimator(WarningParams(zones=("ego",), min_track_s=min_track_s), facing="front")
        levels, early = [], []
        for i, measured in enumerate(ranges):
            t = i / 30
            box = (300, 200, 340, 230)
            result = risk.update([_Track(1, box)], lambda px, d=measured: (d, 0.0), None, 0.0, round(t * 1e9))
            levels.append(result.level)
            if t < 0.5 and result.objects[0].ttc_s is not None:
                early.append(result.objects[0].ttc_s)
        first_ttc[min_track_s] = min(early, default=None)
        if min_track_s > 0:
            assert not early and max(levels) == 0
    assert first_ttc[0.0] is not None and first_ttc[0.0] < 4.0  # what the gate holds back
    with pytest.raises(ValueError):
        WarningParams(min_track_s=-1.0)
