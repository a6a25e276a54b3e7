"""Road-plane compensation (stages/looming/road.py) on rendered drives: the road cancels, what
stands on it remains, and the road's advance gives the speed."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from replay.synth import make_scenario, synthesize
from stages.looming.road import RoadSpeedFilter, compensate_road, estimate_advance, estimate_road_motion


def grey_frames(name: str, seed: int, n_frames: int) -> tuple[list[np.ndarray], object]:
    scenario = make_scenario(name, seed=seed, n_frames=n_frames)
    frames = list(synthesize(scenario))
    return [cv2.cvtColor(f.image, cv2.COLOR_BGR2GRAY) for f in frames], scenario, frames


@pytest.mark.parametrize(("name", "speed"), [("approach", 20.0), ("rear_view", -20.0)])
def test_advance_between_consecutive_frames_is_the_speed(name: str, speed: float) -> None:
    grey, scenario, _ = grey_frames(name, 3, 40)
    camera = scenario.camera
    metres_per_q = camera.fy * camera.mounting_height_m
    q_max = 50.0 / scenario.fps / metres_per_q
    speeds = [
        estimate_advance(grey[i - 1], grey[i], camera.horizon_row(), camera.cx, q_max)
        * metres_per_q
        * scenario.fps
        for i in range(1, 40, 3)
    ]
    assert np.median(speeds) == pytest.approx(speed, rel=0.03)


def test_the_road_cancels_and_the_lead_car_remains() -> None:
    """Frames 0.2 s apart on an approach, thresholded at 25 grey levels and eroded 3x3 as the
    foreground stage does: off the lead car the road leaves under a tenth of what the plain
    difference leaves (what is left is the solid lane lines' edges), while the band under the
    lead car stays."""
    grey, scenario, frames = grey_frames("approach", 3, 80)
    camera = scenario.camera
    metres_per_q = camera.fy * camera.mounting_height_m
    q_max = 50.0 / scenario.fps / metres_per_q
    now, before = 75, 69
    advance = sum(
        estimate_advance(grey[i - 1], grey[i], camera.horizon_row(), camera.cx, q_max)
        for i in range(before + 1, now + 1)
    )
    road = compensate_road(grey[before], grey[now], camera.horizon_row(), camera.cx, advance)
    lead = next(o for o in frames[now].ground_truth.objects if o.lane == 0)
    x0, _, x1, y1 = (int(v) for v in lead.box_xyxy)
    off_car = road.valid.copy()
    off_car[:, x0 - 10 : x1 + 10] = False
    kernel = np.ones((3, 3), np.uint8)

    def eroded(difference: np.ndarray) -> np.ndarray:
        return cv2.erode((difference > 25).astype(np.uint8), kernel) > 0

    plain = eroded(cv2.absdiff(grey[before], grey[now]))
    compensated = eroded(cv2.absdiff(road.warped, grey[now]))
    print(
        f"road pixels left: plain {plain[off_car].mean():.4f}, compensated {compensated[off_car].mean():.4f}"
    )
    assert compensated[off_car].mean() < 0.1 * plain[off_car].mean()
    under_car = compensated[y1 - 2 : y1 + 6, x0:x1]
    assert under_car.mean() > 0.2


@pytest.mark.parametrize(("curvature", "camera_height"), [(1 / 250, 1.2), (-1 / 150, 1.7)])
def test_on_a_curve_the_turn_is_found_and_the_road_cancels(curvature: float, camera_height: float) -> None:
    """On curves both ways, the camera at 1.2 and 1.7 m: the turn between consecutive frames is
    the true yaw rate (speed times curvature) within 10 % on most frames, and with it the road
    off the vehicles leaves under half what the straight warp leaves, 0.2 s apart (the markings
    no longer slide sideways into the foreground)."""
    from dataclasses import replace

    base = make_scenario("curved", seed=3, n_frames=40)
    camera = replace(base.camera, mounting_height_m=camera_height)
    scenario = replace(base, curvature=curvature, camera=camera)
    frames = list(synthesize(scenario))
    grey = [cv2.cvtColor(f.image, cv2.COLOR_BGR2GRAY) for f in frames]
    metres_per_q = camera.fy * camera.mounting_height_m
    q_max, u_max = 50.0 / scenario.fps / metres_per_q, 0.5 / scenario.fps * camera.fx
    motion = [
        estimate_road_motion(
            grey[i - 1], grey[i], camera.horizon_row(), camera.cx, q_max, u_max, focal=camera.fx
        )
        for i in range(1, 40)
    ]
    true_yaw = scenario.ego_speed_mps * curvature
    yaw = np.array([u for _, u in motion]) / camera.fx * scenario.fps
    print(f"curvature {curvature:.4f}: yaw rate median {np.median(yaw):.4f} rad/s, true {true_yaw:.4f}")
    assert np.mean(np.abs(yaw / true_yaw - 1.0) <= 0.1) >= 0.8
    now, before = 36, 30
    advance = sum(q for q, _ in motion[before:now])
    turn = sum(u for _, u in motion[before:now])
    horizon = camera.horizon_row()
    turned = compensate_road(
        grey[before], grey[now], horizon, camera.cx, advance, shift=turn, focal=camera.fx
    )
    straight = compensate_road(grey[before], grey[now], horizon, camera.cx, advance)
    off_cars = turned.valid & straight.valid
    for o in frames[now].ground_truth.objects:
        if o.visible:
            x0, _, x1, _ = (int(v) for v in o.box_xyxy)
            off_cars[:, max(0, x0 - 10) : x1 + 10] = False
    kernel = np.ones((3, 3), np.uint8)
    left = {
        name: (cv2.erode((cv2.absdiff(road.warped, grey[now]) > 25).astype(np.uint8), kernel) > 0)[
            off_cars
        ].mean()
        for name, road in (("turned", turned), ("straight", straight))
    }
    print(f"road pixels left: straight warp {left['straight']:.4f}, with the turn {left['turned']:.4f}")
    assert left["turned"] < 0.5 * left["straight"]


def test_the_speed_filter_ignores_failed_searches_follows_braking_and_recovers() -> None:
    """The readings of the shaky drive in overcast light (15 m/s, with failed searches at -22 to
    0 m/s on up to 7 frames in a row, 10 of 16 in half a second) move the speed no further than
    the good readings among them (15.6 m/s);
    a 1 g stop (10 m/s^2) is followed within the half window's lag, 0.25 s x 10 m/s^2 = 2.5 m/s;
    and after a start on wrong readings the filter finds the true speed within a second."""
    fps = 30.0
    failed = [
        -2.1,
        0.0,
        0.0,
        -0.5,
        0.0,
        0.0,
        -0.5,
        15.6,
        -22.4,
        15.1,
        15.1,
        15.6,
        -22.4,
        -20.8,
        -0.5,
        15.6,
        0.0,
    ]
    readings = [15.0] * 30 + failed + [15.0] * 30
    speed_filter = RoadSpeedFilter(window_s=0.5)
    filtered = [speed_filter.update(i / fps, v) for i, v in enumerate(readings)]
    assert max(abs(v - 15.0) for v in filtered) <= 0.6 + 1e-9

    braking = RoadSpeedFilter(window_s=0.5)
    true = [max(0.0, 15.0 - 10.0 * i / fps) for i in range(60)]
    lagged = [braking.update(i / fps, v) for i, v in enumerate(true)]
    assert max(abs(a - b) for a, b in zip(lagged, true, strict=True)) <= 2.5 + 1e-9

    recovering = RoadSpeedFilter(window_s=0.5)
    outputs = [recovering.update(i / fps, 0.0 if i < 10 else 20.0) for i in range(60)]
    assert all(abs(v - 20.0) < 1e-9 for v in outputs[10 + round(fps) :])
    with pytest.raises(ValueError, match="window_s"):
        RoadSpeedFilter(window_s=0.0)
