"""Collision warning (seed 000, Fig. 6) on tracks whose motion we construct."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from stages.looming.tracking import Track, edge_cues, expansion_rate
from stages.looming.warning import CollisionWarner, CollisionWarningParams, impact_column, target_potential

WIDTH = 640
HORIZON = 160.0


def track(
    track_id: int, widths: list[float], centre_x: float = 320.0, top: float = 150.0, age: int | None = None
) -> Track:
    """A track observed over len(widths) frames with the given box widths (square-ish boxes)."""
    frames = np.arange(len(widths))
    w = np.asarray(widths, dtype=np.float64)
    centres = np.column_stack([np.full(len(w), centre_x), top + w / 2])
    sizes = np.column_stack([w, w])
    direction, slope = edge_cues(frames[-10:], centres[-10:], sizes[-10:])
    box = (centre_x - w[-1] / 2, top, centre_x + w[-1] / 2, top + w[-1])
    return Track(
        track_id,
        box,
        (centre_x, top + w[-1] / 2),
        (0.0, 0.0),
        age or len(w),
        0,
        centres,
        sizes,
        frames,
        direction,
        slope,
    )


def warner(**overrides: object) -> CollisionWarner:
    return CollisionWarner(CollisionWarningParams(**overrides), horizon_row=HORIZON, image_width=WIDTH)


def run(w: CollisionWarner, tracks_per_frame: list[tuple[Track, ...]]) -> list[int]:
    return [w.update(tracks, {}, ffi=0.0, T_ffi=10.0).level for tracks in tracks_per_frame]


def growing(n: int, rate: float, start: float = 40.0) -> list[list[float]]:
    """Width histories of one target over n frames, growing by ``rate`` px/frame."""
    return [[start + rate * k for k in range(i + 1)] for i in range(n)]


def test_an_approaching_target_warns_after_T_frames() -> None:
    histories = growing(16, 2.0)
    levels = run(warner(T=3), [(track(1, h),) for h in histories])
    # Judged from min_age = 10 observations on: caution for T - 1 frames, then warning.
    assert levels[:9] == [0] * 9
    assert levels[9:11] == [1, 1]
    assert levels[11:] == [2] * 5


def test_a_receding_target_never_warns_though_its_slope_is_large() -> None:
    """The paper's |slope| > 0.5 would fire here (slope -2 px/frame, |direction| 1)."""
    histories = [[120.0 - 2.0 * k for k in range(i + 1)] for i in range(16)]
    final = track(1, histories[-1])
    assert abs(final.direction) > 0.75 and abs(final.slope) > 0.5
    assert set(run(warner(), [(track(1, h),) for h in histories])) == {0}


def test_passing_jittering_road_and_clipped_targets_are_not_judged_by_motion() -> None:
    passing = [track(1, [60.0] * (i + 1), centre_x=200.0 + 6 * i) for i in range(16)]  # rigid sideways
    assert set(run(warner(), [(t,) for t in passing])) == {0}
    rng = np.random.default_rng(0)
    # Fragments joining and leaving: the width jumps by +-15 px around a slow 0.8 px/frame trend.
    noise = rng.normal(0, 15, 16)
    jitter = [[50.0 + noise[k] + 0.8 * k for k in range(i + 1)] for i in range(16)]
    assert 2 not in run(warner(), [(track(1, h),) for h in jitter])  # growth not significant
    road = [track(1, h, top=HORIZON + 40) for h in growing(16, 2.0)]  # wholly below the horizon
    assert set(run(warner(), [(t,) for t in road])) == {0}
    tree = [track(1, h, top=0.0) for h in growing(16, 2.0)]  # roadside tree: wholly above the horizon
    assert max(t.box[3] for t in tree) < HORIZON - 4
    assert set(run(warner(), [(t,) for t in tree])) == {0}
    entering = [track(1, h, centre_x=h[-1] / 2) for h in growing(16, 3.0)]  # left edge at the border
    assert set(run(warner(), [(t,) for t in entering])) == {0}


def test_network_rule_and_dynamic_threshold() -> None:
    still = track(7, [80.0] * 3)
    w = warner(T=2, sigma_A=0.8, kappa=1.0)
    assert w.update((still,), {7: 0.85}, ffi=0.0, T_ffi=10.0).level == 1
    result = w.update((still,), {7: 0.85}, ffi=0.0, T_ffi=10.0)
    assert result.level == 2 and result.warning_ids == (7,) and result.targets[0].reason == "network"
    # Whole-field motion at half of T_ffi raises sigma_A halfway to 1: 0.85 no longer counts.
    result = w.update((still,), {7: 0.85}, ffi=5.0, T_ffi=10.0)
    assert result.sigma_A == pytest.approx(0.9) and result.level == 0


def test_target_potential_is_the_targets_share_of_the_membrane_potential() -> None:
    summation = np.zeros((90, 160), np.float32)
    summation[10:20, 10:30] = 40.0  # 200 cells of S = 40
    whole = 1 / (1 + np.exp(-summation.sum() / summation.size))
    # In the S layer's pixels, then in image pixels with the layer at half resolution.
    assert target_potential(summation, (10, 10, 30, 20), 1.0, 1.0) == pytest.approx(whole)
    assert target_potential(summation, (20, 20, 60, 40), 0.5, 1.0) == pytest.approx(whole)
    assert target_potential(summation, (100, 50, 150, 80), 1.0, 1.0) == pytest.approx(0.5)


def test_the_count_follows_a_target_whose_track_id_changes() -> None:
    """A close vehicle's fragments merge into a new track: the new id continues the count."""
    w = warner(T=3, sigma_A=0.8, kappa=0.0)
    first = track(1, [100.0] * 3)
    assert w.update((first,), {1: 0.9}, ffi=0.0, T_ffi=10.0).level == 1
    assert w.update((first,), {1: 0.9}, ffi=0.0, T_ffi=10.0).level == 1
    merged = track(2, [110.0] * 3)  # new id, overlapping box
    result = w.update((merged,), {2: 0.9}, ffi=0.0, T_ffi=10.0)
    assert result.level == 2 and result.warning_ids == (2,)
    elsewhere = track(3, [40.0] * 3, centre_x=560.0)  # a new target elsewhere starts from zero
    assert w.update((elsewhere,), {3: 0.9}, ffi=0.0, T_ffi=10.0).level == 1


def timed_track(track_id: int, box_at, times: np.ndarray) -> Track:
    """A track whose box at time t is ``box_at(t)`` (x0, y0, x1, y1), observed at ``times``."""
    boxes = np.array([box_at(t) for t in times], dtype=np.float64)
    centres = np.column_stack([(boxes[:, 0] + boxes[:, 2]) / 2, (boxes[:, 1] + boxes[:, 3]) / 2])
    sizes = np.column_stack([boxes[:, 2] - boxes[:, 0], boxes[:, 3] - boxes[:, 1]])
    frames = np.arange(len(times))
    direction, slope = edge_cues(frames[-10:], centres[-10:], sizes[-10:])
    recent = times > times[-1] - 0.33
    rate = expansion_rate(times[recent], sizes[recent, 0])
    return Track(
        track_id,
        tuple(boxes[-1]),
        tuple(centres[-1]),
        (0.0, 0.0),
        len(times),
        0,
        centres,
        sizes,
        frames,
        direction,
        slope,
        rate,
        times,
    )


def car_box(
    distance_m: float,
    lateral_m: float = 0.0,
    camera_height: float = 1.2,
    focal: float = 554.0,
    horizon: float = HORIZON,
    width_m: float = 1.8,
    height_m: float = 1.5,
) -> tuple[float, ...]:
    """The image box of a car (its rear face) standing on a flat road."""
    bottom = horizon + focal * camera_height / distance_m
    top = horizon + focal * (camera_height - height_m) / distance_m
    centre = WIDTH / 2 + focal * lateral_m / distance_m
    half = focal * width_m / 2 / distance_m
    return (centre - half, top, centre + half, bottom)


def test_the_ground_gate_is_right_for_any_camera_height() -> None:
    """A 1.5 m car 5 m ahead of a camera 1.7 m up has its roof 22 px below the horizon: the
    horizon test drops it, the ground test (it stands on the road, whatever its height) keeps it;
    a box wholly above the horizon (a sign) is dropped by both."""
    box = car_box(5.0, camera_height=1.7)
    assert box[1] > HORIZON + 20
    target = timed_track(1, lambda t: box, np.arange(3) / 30)
    horizon_gate = CollisionWarner(CollisionWarningParams(), HORIZON, WIDTH, camera_height_m=1.7)
    ground_gate = CollisionWarner(CollisionWarningParams(gate="ground"), HORIZON, WIDTH, camera_height_m=1.7)
    assert not horizon_gate._in_gate(target) and ground_gate._in_gate(target)
    sign = timed_track(2, lambda t: (300.0, 40.0, 340.0, 100.0), np.arange(3) / 30)
    assert not ground_gate._in_gate(sign)


# The scale-free motion rule as the improved variant sets it.
SCALE_FREE = CollisionWarningParams(
    gate="ground",
    expansion_min=1 / 3,
    contact_check=True,
    path_half_width_m=1.0,
    T_seconds=0.2,
    min_age_s=0.33,
    significance=2.0,
)


@pytest.mark.parametrize("fps", [30.0, 60.0])
@pytest.mark.parametrize("camera_height", [1.2, 1.7])
def test_scale_free_motion_rule_warns_by_ttc_at_any_rate_and_height(fps: float, camera_height: float) -> None:
    """A car closing at 10 m/s from 40 m: the scale-free rule (growth over width per second
    > 1/3 s, the bottom closing as fast, the box in the ego corridor) warns once the TTC is under
    3 s plus the 1/3 s fit and the 0.2 s hold, at 30 and 60 fps and either camera height; the same
    car 3.5 m to the side (the next lane) never."""
    params = SCALE_FREE
    for lateral, should_warn in ((0.0, True), (3.5, False)):
        w = CollisionWarner(params, HORIZON, WIDTH, camera_height_m=camera_height)
        first = None
        for i in range(int(3.6 * fps)):
            times = np.arange(i + 1) / fps
            box_at = lambda t, lat=lateral: car_box(40.0 - 10.0 * t, lat, camera_height)  # noqa: E731
            target = timed_track(1, box_at, times[-int(fps) :])
            if w.update((target,), {}, ffi=0.0, T_ffi=10.0, time_s=times[-1]).level == 2 and first is None:
                first = times[-1]
        if should_warn:
            assert first is not None
            ttc = (40.0 - 10.0 * first) / 10.0
            assert 2.3 <= ttc <= 3.0, ttc
        else:
            assert first is None


def _first_warning_distance(
    params: CollisionWarningParams, box_at, speed: float, start: float
) -> float | None:
    """The true distance at the first warning of a target whose box is ``box_at(distance)``,
    closing at ``speed`` m/s from ``start`` m, 30 fps; None if it never warns."""
    w = CollisionWarner(params, HORIZON, WIDTH, camera_height_m=1.2)
    fps = 30.0
    for i in range(int((start - 4.0) / speed * fps)):
        times = np.arange(i + 1) / fps
        target = timed_track(1, lambda t: box_at(start - speed * t), times[-int(fps) :])
        if w.update((target,), {}, ffi=0.0, T_ffi=10.0, time_s=times[-1]).level == 2:
            return start - speed * times[-1]
    return None


def test_a_vehicle_passing_beside_the_camera_is_not_in_path_wherever_the_camera_points() -> None:
    """An oncoming car 2.9 m to the left (its near side 1.1 m clear of a 1.8 m wide ego vehicle),
    closing at 25 m/s, seen by a camera turned 4 degrees off the line of travel (an uncalibrated
    dashcam, or the road curving): every point is 40 px right of where a straight camera sees it,
    so the car's box enters the straight-ahead corridor and the image-centred test warns. Its box
    expands about the column of the line of travel, beside itself (``impact_column``): its near
    side passes the camera 2.0 m to the left at any distance, and with the
    corridor centred there too (``path_centre = "both"``) it never warns. A car ahead in the ego
    lane, the camera straight, warns at the same distance with either."""
    params = SCALE_FREE
    turned = 554.0 * np.tan(np.radians(4.0))

    def oncoming(distance: float) -> tuple[float, ...]:
        x0, y0, x1, y1 = car_box(distance, -2.9)
        return (x0 + turned, y0, x1 + turned, y1)

    assert _first_warning_distance(params, oncoming, 25.0, 60.0) is not None
    both = replace(params, path_centre="both")
    assert _first_warning_distance(both, oncoming, 25.0, 60.0) is None
    # Where the car's near side passes the camera: (Z / f)(x - x0), at 20 m.
    w = CollisionWarner(both, HORIZON, WIDTH, camera_height_m=1.2)
    times = np.arange(10) / 30.0
    target = timed_track(1, lambda t: oncoming(20.0 - 25.0 * (t - times[-1])), times)
    impact = impact_column(target, 10)
    assert impact == pytest.approx(WIDTH / 2 + turned, abs=0.5)
    near_side_m = (target.box[2] - impact) * 20.0 / 554.0
    assert near_side_m == pytest.approx(-(2.9 - 1.8 / 2), abs=0.05)
    assert w._towards(target, 10) is False
    ahead = lambda d: car_box(d, 0.0)  # noqa: E731
    assert _first_warning_distance(both, ahead, 10.0, 40.0) == _first_warning_distance(
        params, ahead, 10.0, 40.0
    )
    assert _first_warning_distance(both, ahead, 10.0, 40.0) is not None


def test_field_rule_is_the_networks_output_alone() -> None:
    """The paper's baseline: T frames in a row of whole-field spikes warn, with or without targets."""
    w = warner(rules=("field",), T=3)
    levels = [w.update((), {}, ffi=0.0, T_ffi=10.0, field_spike=s).level for s in (1, 1, 1, 1, 0, 1)]
    assert levels == [1, 1, 2, 2, 0, 1]


def test_adaptive_sigma_A_settles_near_the_papers_value_and_holds_while_dangerous() -> None:
    """From T_sp (0.78) towards the quiet membrane potential (1/2) plus 0.1: 0.6 after a few time
    constants, as the paper reports sigma_A settling near 0.6; a dangerous target holds it."""
    w = warner(sigma_A_rule="adaptive", sigma_A_tau_s=1.0)
    for i in range(300):
        result = w.update((), {}, ffi=0.0, T_ffi=10.0, time_s=i / 30, membrane_potential=0.5)
    assert result.sigma_A == pytest.approx(0.6, abs=0.01)
    still = track(7, [80.0] * 3)
    held = [
        w.update((still,), {7: 0.9}, 0.0, 10.0, time_s=10 + i / 30, membrane_potential=0.9).sigma_A
        for i in range(30)
    ]
    assert max(held) == pytest.approx(min(held))


def test_a_warning_is_held_for_hold_s() -> None:
    """Once raised, the warning stays on hold_s after the last frame that raised it, then drops."""
    w = warner(rules=("field",), T=1, hold_s=0.5)
    spikes = [1] * 3 + [0] * 30
    levels = [w.update((), {}, 0.0, 10.0, time_s=i / 30, field_spike=s).level for i, s in enumerate(spikes)]
    # Last raised at frame 2 (t = 1/15 s): on through t = 0.5 + 1/15 s, frame 17; off from 18.
    assert levels[:18] == [2] * 18 and set(levels[18:]) == {0}


def test_where_the_road_did_not_cancel_a_flat_box_is_road_texture() -> None:
    """A 0.12 m tall patch on the road 8 m ahead (a manhole cover's box, as on the real head-on
    clip: 31 x 7 px) passes the ground gate while the road cancelled (the band under a vehicle is
    as flat), and is left out of a plain difference, where a car's body (1.5 m) is kept."""
    params = CollisionWarningParams(gate="ground", min_height_m=0.01, min_height_plain_m=0.3)
    w = CollisionWarner(params, HORIZON, WIDTH, camera_height_m=1.2)
    patch = timed_track(1, lambda t: car_box(8.0, height_m=0.12), np.arange(3) / 30)
    car = timed_track(2, lambda t: car_box(8.0), np.arange(3) / 30)
    top, bottom = patch.box[1], patch.box[3]
    assert (bottom - top) * 1.2 / (bottom - HORIZON) == pytest.approx(0.12)
    w.update((), {}, ffi=0.0, T_ffi=10.0, road_cancelled=True)
    assert w._in_gate(patch) and w._in_gate(car)
    w.update((), {}, ffi=0.0, T_ffi=10.0, road_cancelled=False)
    assert not w._in_gate(patch) and w._in_gate(car)


def _scale_warning(
    box_at, rate_at, fps: float = 30.0, seconds: float = 1.6, **overrides: object
) -> int | None:
    """The first frame at warning level 2 of a detector's target (its id in ``scale_rates``) whose
    box at time t is ``box_at(t)`` and whose scale-change rate is ``rate_at(t)``; None if none."""
    params = replace(SCALE_FREE, rules=("network", "motion", "scale"), path_centre="both", **overrides)
    w = CollisionWarner(params, HORIZON, WIDTH, camera_height_m=1.2)
    for i in range(int(seconds * fps)):
        times = np.arange(i + 1) / fps
        target = timed_track(7, box_at, times[-30:])
        level = w.update(
            (target,), {7: 0.99}, ffi=0.0, T_ffi=10.0, time_s=times[-1], scale_rates={7: rate_at(times[-1])}
        )
        if level.level == 2:
            return i
    return None


def test_a_detectors_target_is_judged_by_its_scale_change_alone() -> None:
    """A car stopped 55 m ahead, the ego at 20 m/s: its true scale-change rate (1 / TTC) is over
    1/3 from the start, and the rule warns once the track has a second of growth behind it and
    has counted 0.2 s. The network's output (0.99 here) is not asked of a detector's box. Not
    judged: a rate under 1/3 (TTC over 3 s); a box that grows about a fixed bottom (the real
    nc07 clip's car tipping onto two wheels 15-20 m ahead read a TTC of 0.9 s); a box over half
    the image wide; a car in the next lane; and a rate with no reading yet."""
    approaching = lambda t: car_box(55.0 - 20.0 * t)  # noqa: E731
    rate = lambda t: 20.0 / (55.0 - 20.0 * t)  # noqa: E731
    # Frame 29 is the track's 30th (1 s of growth at 30 fps); counted from there, the sixth frame
    # in a row (T_seconds 0.2 s) warns: frame 34.
    assert _scale_warning(approaching, rate) == 29 + 5
    assert _scale_warning(approaching, lambda t: 0.3) is None

    def tipping(t: float) -> tuple[float, ...]:
        x0, y0, x1, y1 = car_box(18.0)
        grow = 1.0 + 0.5 * t
        return (x0 - 10 * t, y1 - (y1 - y0) * grow, x1 + 10 * t, y1)  # taller and wider, bottom fixed

    assert _scale_warning(tipping, lambda t: 1.0 / 0.9) is None
    wide = lambda t: (WIDTH * 0.2 - t, HORIZON - 40.0, WIDTH * 0.75 + t, HORIZON + 60.0 + 5 * t)  # noqa: E731
    assert _scale_warning(wide, rate) is None
    assert _scale_warning(lambda t: car_box(55.0 - 20.0 * t, 3.5), rate) is None
    assert _scale_warning(approaching, lambda t: None) is None


def test_a_vehicle_seen_late_is_judged_after_scale_min_age_s() -> None:
    """A vehicle first seen 40 m ahead closing at 20 m/s (TTC 2 s at first sight: one that turns
    or cuts in). With the whole 1 s trend asked before judging, the warning comes at a TTC of
    0.87 s; with ``scale_min_age_s`` 0.67 s (improved.toml) the track is judged from its 20th
    frame over all it has, and the warning comes at 1.2 s. The growth and bottom tests still hold
    on the younger track: a box growing about a fixed bottom is not judged."""
    late = lambda t: car_box(40.0 - 20.0 * t)  # noqa: E731
    rate = lambda t: 20.0 / (40.0 - 20.0 * t)  # noqa: E731
    whole = _scale_warning(late, rate)
    young = _scale_warning(late, rate, scale_min_age_s=0.67)
    assert whole is not None and young is not None
    ttc_whole, ttc_young = 2.0 - whole / 30.0, 2.0 - young / 30.0
    assert ttc_whole == pytest.approx(0.867, abs=0.02)
    # Frame 19 is the track's 20th (0.67 s at 30 fps); the sixth frame in a row warns: frame 24.
    assert young == 19 + 5 and ttc_young == pytest.approx(1.2, abs=0.02)

    def tipping(t: float) -> tuple[float, ...]:
        x0, y0, x1, y1 = car_box(18.0)
        grow = 1.0 + 0.5 * t
        return (x0 - 10 * t, y1 - (y1 - y0) * grow, x1 + 10 * t, y1)

    assert _scale_warning(tipping, lambda t: 1.0 / 0.9, scale_min_age_s=0.67) is None
