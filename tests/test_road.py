"""Road-plane compensation (stages/looming/road.py) on rendered drives: the road cancels, what
stands on it remains, and the road's advance gives the speed."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from replay.synth import make_scenario, synthesize
from stages.looming.road import compensate_road, estimate_advance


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
