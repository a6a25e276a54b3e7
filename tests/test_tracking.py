"""Target speed and tracking (stages/tracking.py, paper formulas 14-15, Fig. 5) and its warning cues.

Boxes are made from known motions (constant velocity, constant growth, a pinhole camera closing on
a target at a fixed lateral offset), so ids, speeds, drop frames and the direction / slope cues
are known from the construction. The last test runs the whole chain, frame difference to tracker,
on drawn frames.
"""

from __future__ import annotations

import numpy as np
import pytest

from stages.looming.targets import extract_foreground, synthesize_regions
from stages.looming.tracking import TargetTracker, Track, TrackerParams, TrackingResult

IMAGE = (960, 540)  # width, height
PARAMS = TrackerParams()


def _box(cx: float, cy: float, w: float, h: float) -> list[float]:
    return [cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2]


def _by_id(result: TrackingResult) -> dict[int, Track]:
    return {t.track_id: t for t in result.tracks}


def _warns(track: Track) -> bool:
    """The paper's Fig. 6 rule, as the collision-warning stage applies it."""
    return abs(track.direction) > 0.75 and abs(track.slope) > 0.5


def test_two_moving_boxes_keep_their_ids() -> None:
    tracker = TargetTracker(PARAMS, IMAGE)
    va, vb = np.array([6.0, 1.0]), np.array([-4.0, 2.0])
    a0, b0 = np.array([200.0, 200.0]), np.array([700.0, 300.0])
    for t in range(30):
        a, b = a0 + va * t, b0 + vb * t
        # Detections in either order: the tracker must not rely on it.
        boxes = [_box(*a, 40, 30), _box(*b, 60, 40)][:: 1 if t % 2 else -1]
        result = tracker.update(np.array(boxes))
        assert result.frame == t
        tracks = _by_id(result)
        assert set(tracks) == {1, 2}
        assert result.new_ids == ((1, 2) if t == 0 else ())
        assert result.dropped_ids == ()
        first, second = tracks[2], tracks[1]  # frame 0 listed b first: b has id 1, a id 2
        np.testing.assert_allclose(first.centre, a)
        np.testing.assert_allclose(second.centre, b)
        if t > 0:
            # Formula 14: displacement per frame.
            np.testing.assert_allclose(first.velocity, va)
            np.testing.assert_allclose(second.velocity, vb)
        assert first.age == t + 1 and first.missed == 0
    assert len(first.history) == PARAMS.history  # the last 30 frames' centres
    np.testing.assert_allclose(first.history[-1], a)
    np.testing.assert_allclose(first.sizes[-1], [40, 30])


def test_new_box_gets_a_new_id() -> None:
    tracker = TargetTracker(PARAMS, IMAGE)
    for t in range(20):
        boxes = [_box(100 + 5 * t, 200, 40, 30)]
        if t >= 10:
            boxes.append(_box(600, 300 - 3 * (t - 10), 50, 40))
        result = tracker.update(np.array(boxes))
        assert result.new_ids == ((1,) if t == 0 else (2,) if t == 10 else ())
        assert sorted(_by_id(result)) == ([1] if t < 10 else [1, 2])
    assert _by_id(result)[2].age == 10


def test_box_that_leaves_the_image_is_dropped_at_once() -> None:
    tracker = TargetTracker(PARAMS, IMAGE)
    width = IMAGE[0]
    last_seen = None
    for t in range(40):
        x0, x1 = 800 + 12 * t, 860 + 12 * t
        clipped = [min(x0, width), 250, min(x1, width), 290]  # what a detector sees of it
        boxes = np.array([clipped]) if clipped[2] > clipped[0] else np.zeros((0, 4))
        if len(boxes):
            last_seen = t
        result = tracker.update(boxes)
        if result.dropped_ids:
            break
    assert result.dropped_ids == (1,) and result.tracks == ()
    # The clipped box's centre moves at 6 px/frame at the end, last at 958 px: the prediction
    # crosses the border the frame after the last detection, long before max_missed frames.
    assert t == last_seen + 1


def test_box_that_vanishes_is_dropped_after_max_missed() -> None:
    params = TrackerParams(max_missed=4)
    tracker = TargetTracker(params, IMAGE)
    for t in range(5):
        tracker.update(np.array([_box(300 + 3 * t, 200, 40, 40)]))
    for k in range(1, params.max_missed + 1):
        result = tracker.update(np.zeros((0, 4)))
        (track,) = result.tracks
        assert track.missed == k and result.dropped_ids == ()
        # While coasting, the reported box is the prediction (formula 15).
        np.testing.assert_allclose(track.centre, (312 + 3 * k, 200))
        assert len(track.history) == 5  # observations only
    result = tracker.update(np.zeros((0, 4)))
    assert result.dropped_ids == (1,) and result.tracks == ()


def test_coasting_track_is_picked_up_again_with_its_speed() -> None:
    tracker = TargetTracker(PARAMS, IMAGE)
    centre = lambda t: (300.0 + 8 * t, 250.0)  # noqa: E731
    for t in range(5):
        tracker.update(np.array([_box(*centre(t), 40, 40)]))
    for _ in range(3):  # frames 5-7 without a detection
        tracker.update(np.zeros((0, 4)))
    result = tracker.update(np.array([_box(*centre(8), 40, 40)]))
    (track,) = result.tracks
    assert track.track_id == 1 and track.missed == 0 and result.new_ids == ()
    # Formula 14 over the four frames since it was last seen.
    np.testing.assert_allclose(track.velocity, (8.0, 0.0))
    np.testing.assert_array_equal(track.frames, [0, 1, 2, 3, 4, 8])


def test_prediction_keeps_fast_neighbours_apart() -> None:
    """Two boxes passing each other in neighbouring rows, 30 px/frame each way, 20 px apart.

    A moves right along y = 100, B left along y = 120. Between frames 10 and 11 the old centres are
    30 px apart horizontally, so each one's new centre is 20 px from the other's old centre but
    30 px from its own: matched to old positions (no prediction), the ids would swap.
    """
    v, dy = 30.0, 20.0
    a = lambda t: (100.0 + v * t, 100.0)  # noqa: E731
    b = lambda t: (730.0 - v * t, 100.0 + dy)  # noqa: E731
    t_swap = 10
    own = np.hypot(*np.subtract(a(t_swap + 1), a(t_swap)))
    crossed = np.hypot(*np.subtract(b(t_swap + 1), a(t_swap)))
    assert crossed < own <= PARAMS.match_distance  # the trap is real
    tracker = TargetTracker(PARAMS, IMAGE)
    for t in range(21):
        result = tracker.update(np.array([_box(*a(t), 20, 16), _box(*b(t), 20, 16)]))
        tracks = _by_id(result)
        assert set(tracks) == {1, 2}
        np.testing.assert_allclose(tracks[1].centre, a(t))
        np.testing.assert_allclose(tracks[2].centre, b(t))


def test_approaching_box_warns_and_passing_box_does_not() -> None:
    tracker = TargetTracker(PARAMS, IMAGE)
    cx, cy = IMAGE[0] / 2, IMAGE[1] / 2
    for t in range(15):
        approaching = _box(cx, cy + 40, 40 + 4 * t, 30 + 3 * t)  # centred, each side out 2 px/frame
        passing = _box(150 + 6 * t, 300, 60, 40)  # sideways at constant size
        tracks = _by_id(tracker.update(np.array([approaching, passing])))
    near, side = tracks[1], tracks[2]
    # Edges x0' = -2, x1' = +2 px/frame: direction 4 / 4, slope 4 px/frame.
    assert near.direction == pytest.approx(1.0)
    assert near.slope == pytest.approx(4.0)
    # Both edges at +6 px/frame: direction 0, slope 0.
    assert side.direction == pytest.approx(0.0, abs=1e-9)
    assert side.slope == pytest.approx(0.0, abs=1e-9)
    assert _warns(near) and not _warns(side)


@pytest.mark.parametrize(
    ("lateral_m", "direction"),
    [
        (0.0, 1.0),  # dead ahead
        (0.45, 1.0),  # straddles the line of travel (|X| < W/2): edges move apart
        (1.8, 0.5),  # one width off: W / (2 |X|)
        (-3.6, 0.25),  # two widths off to the left: both edges move left, the left one faster
    ],
)
def test_direction_of_a_target_closing_at_a_fixed_lateral_offset(lateral_m: float, direction: float) -> None:
    """A pinhole camera (f = 830 px) closes on a 1.8 m wide target from 40 m at 1 m per frame.

    Edge x = c_x + f X_edge / Z(t): both edges scale by the same f / Z(t), so the fitted edge
    slopes keep the ratio of X_edge and direction = (X1 - X0) / (|X0| + |X1|) exactly.
    """
    f, width_m = 830.0, 1.8
    x0_m, x1_m = lateral_m - width_m / 2, lateral_m + width_m / 2
    assert (x1_m - x0_m) / (abs(x0_m) + abs(x1_m)) == pytest.approx(direction)
    tracker = TargetTracker(PARAMS, IMAGE)
    for t in range(15):
        z = 40.0 - t
        box = [480 + f * x0_m / z, 300 - f * 0.7 / z, 480 + f * x1_m / z, 300 + f * 0.7 / z]
        (track,) = tracker.update(np.array([box])).tracks
    assert track.direction == pytest.approx(direction)
    assert track.slope > 0.5  # closing: the box grows
    assert _warns(track) == (direction > 0.75)


def test_receding_box_has_negative_direction_and_slope() -> None:
    tracker = TargetTracker(PARAMS, IMAGE)
    for t in range(12):
        (track,) = tracker.update(np.array([_box(480, 300, 100 - 4 * t, 80 - 3 * t)])).tracks
    assert track.direction == pytest.approx(-1.0)
    assert track.slope == pytest.approx(-4.0)


def test_ids_are_per_tracker_and_restart_on_reset() -> None:
    first, second = TargetTracker(PARAMS, IMAGE), TargetTracker(PARAMS, IMAGE)
    assert first.update(np.array([_box(100, 100, 20, 20), _box(400, 100, 20, 20)])).new_ids == (1, 2)
    assert second.update(np.array([_box(100, 100, 20, 20)])).new_ids == (1,)
    assert first.update(np.array([_box(800, 400, 20, 20)])).new_ids == (3,)
    first.reset()
    result = first.update(np.array([_box(800, 400, 20, 20)]))
    assert result.new_ids == (1,) and result.frame == 0


def test_track_arrays_are_read_only_and_params_checked() -> None:
    tracker = TargetTracker()
    (track,) = tracker.update(np.array([_box(100, 100, 20, 20)])).tracks
    with pytest.raises(ValueError):
        track.history[0, 0] = 5.0
    assert tracker.update(np.zeros((0, 4))).tracks[0].direction == 0.0  # too few points to fit
    with pytest.raises(ValueError):
        TrackerParams(match_distance=0)
    with pytest.raises(ValueError):
        TrackerParams(history=5, fit_window=10)


def test_chain_from_frames_to_tracks_on_an_approaching_object() -> None:
    """Frame difference, synthesis and tracking on a drawn dark square growing at the image centre."""
    width, height = 320, 180
    rng = np.random.default_rng(2)
    background = rng.integers(150, 230, (height // 6, width // 6)).astype(np.uint8).repeat(6, 0).repeat(6, 1)
    frames = []
    for t in range(25):
        half = 10 + 3 * t  # each edge moves 3 px/frame: the ring of change survives the 3 x 3 erosion
        frame = background.copy()
        frame[90 - half : 90 + half, 160 - half : 160 + half] = 40
        frames.append(frame)
    tracker = TargetTracker(image_size=(width, height))
    seen: set[int] = set()
    for previous, current in zip(frames, frames[1:], strict=False):
        regions = synthesize_regions(extract_foreground(previous, current).boxes)
        result = tracker.update(regions.boxes)
        seen.update(t.track_id for t in result.tracks)
    assert seen == {1}
    (track,) = result.tracks
    # The changed ring's box is the new square grown by 1 px per side: edges move 3 px/frame apart.
    assert track.direction == pytest.approx(1.0)
    assert track.slope == pytest.approx(6.0)
    assert _warns(track)


@pytest.mark.parametrize("fps", [30.0, 60.0])
def test_expansion_rate_is_one_over_ttc(fps: float) -> None:
    """A 1.8 m wide target closing at 8 m/s from 30 m (f = 554 px): its width grows as 1/Z, so
    growth over width per second is 1/TTC; the same whatever the frame rate."""
    tracker = TargetTracker(TrackerParams(fit_window_s=0.33))
    for i in range(int(fps)):
        t = i / fps
        distance = 30.0 - 8.0 * t
        half = 554.0 * 0.9 / distance
        result = tracker.update(np.array([[320 - half, 150.0, 320 + half, 150.0 + half]]), time_s=t)
    ttc_mid_window = (30.0 - 8.0 * (1.0 - 0.33 / 2)) / 8.0
    assert result.tracks[0].expansion_rate == pytest.approx(1 / ttc_mid_window, rel=0.05)


def test_pixel_parameters_scale_with_the_image_width() -> None:
    params = TrackerParams(match_distance=40.0, reference_width=640)
    assert params.at_width(1280).match_distance == pytest.approx(80.0)
    assert TrackerParams(match_distance=40.0).at_width(1280).match_distance == 40.0
