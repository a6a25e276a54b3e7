"""The seed-001 box tracker: Kalman accuracy against its noise, life cycle, association, ids, edge cases."""

from __future__ import annotations

import numpy as np
import pytest

from stages.blindspot.box_tracking import (
    BoxTracker,
    BoxTrackerParams,
    BoxTrackingResult,
    KalmanBoxFilter,
    associate,
    iou_matrix,
)


def xyxy(cx: float, cy: float, w: float, h: float) -> np.ndarray:
    return np.array([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2])


def step(tracker: BoxTracker, boxes: list[np.ndarray], names: list[str] | None = None) -> BoxTrackingResult:
    names = names or ["car"] * len(boxes)
    b = np.array(boxes, dtype=float).reshape(-1, 4)
    return tracker.update(b, np.full(len(b), 0.9), np.full(len(b), 2), names)


def centre(box: tuple[float, ...]) -> np.ndarray:
    return np.array([(box[0] + box[2]) / 2, (box[1] + box[3]) / 2])


@pytest.mark.parametrize("seed", range(4))
def test_constant_velocity_error_below_measurement_noise(seed: int) -> None:
    sigma, velocity = 3.0, np.array([2.0, -0.5])  # noise of cx, cy, w, h of a 60 x 40 box
    params = BoxTrackerParams(size_scaled_noise=False, measurement_noise_px=sigma)
    tracker = BoxTracker(params)
    rng = np.random.default_rng(seed)
    errors, vel_errors, predicted_std = [], [], []
    for t in range(300):
        truth = np.array([100.0, 200.0]) + velocity * t
        z = np.array([*truth, 60.0, 40.0]) + rng.normal(0.0, sigma, 4)
        result = step(tracker, [xyxy(*z)])
        assert [track.track_id for track in result.tracks] == ([1] if t >= 2 else [])
        if t >= 50:  # converged
            (track,) = result.tracks
            errors.append(centre(track.box) - truth)
            vel_errors.append(np.array(track.velocity[:2]) - velocity)
            predicted_std.append(np.sqrt(tracker._states[0].kf.kf.P[0, 0]))
    rms = float(np.sqrt(np.mean(np.square(errors))))
    # The filter averages measurements: in steady state its centre std is 0.62 sigma at these noises
    # (the Riccati solution), and the truth, with no process noise at all, does better still.
    assert rms < 0.7 * sigma
    assert rms < 1.1 * float(np.mean(predicted_std))  # the filter is never overconfident
    vel_rms = float(np.sqrt(np.mean(np.square(vel_errors))))
    assert vel_rms < 0.35  # px/frame, against a true 2 px/frame
    assert np.linalg.norm(np.mean(vel_errors, axis=0)) < 0.1  # no bias


@pytest.mark.parametrize("min_hits", [1, 3, 5])
def test_birth_exactly_at_min_hits(min_hits: int) -> None:
    tracker = BoxTracker(BoxTrackerParams(min_hits=min_hits))
    for t in range(min_hits + 2):
        result = step(tracker, [xyxy(100 + 3 * t, 100, 50, 40)])
        born = t == min_hits - 1
        assert result.births == ((1,) if born else ())
        assert len(result.tracks) == (1 if t >= min_hits - 1 else 0)
    assert result.tracks[0].hits == min_hits + 2 and result.tracks[0].age == min_hits + 2


def test_low_scores_update_tracks_but_start_none() -> None:
    tracker = BoxTracker()  # min_birth_score 0.5
    box = xyxy(100, 100, 50, 40)
    births = []
    for score in [0.35] * 5 + [0.9] * 3 + [0.35] * 3:
        result = tracker.update(box[None], np.array([score]), np.array([2]), ["car"])
        births.append(result.births)
    # Born when the mean score of its detections reaches 0.5: (5 x 0.35 + 2 x 0.9) / 7 = 0.507.
    assert births.index((1,)) == 6
    # ... then weak detections keep it updated.
    assert [(t.track_id, t.misses, t.score) for t in result.tracks] == [(1, 0, 0.35)]


def test_tentative_track_dies_at_first_miss() -> None:
    tracker = BoxTracker()  # min_hits 3
    for t, seen in enumerate([True, True, False, True, True, True]):
        result = step(tracker, [xyxy(100 + 2 * t, 100, 50, 40)] if seen else [])
        assert result.deaths == ()  # a tentative track was never shown: no death to report
    assert result.births == (1,) and result.tracks[0].hits == 3


def test_death_after_max_misses_and_coasting_on_prediction() -> None:
    tracker = BoxTracker(BoxTrackerParams(max_misses=5))
    for t in range(10):
        step(tracker, [xyxy(100 + 4 * t, 100, 50, 40)])
    for miss in range(1, 5):  # still reported, moving on its prediction
        result = step(tracker, [])
        (track,) = result.tracks
        assert track.misses == miss and track.detection_index is None and result.deaths == ()
        assert centre(track.box)[0] == pytest.approx(100 + 4 * (9 + miss), abs=1.0)
        assert track.box == track.predicted_box
    result = step(tracker, [])
    assert result.tracks == () and result.deaths == (1,)
    # The id is not reused after a death.
    for _ in range(3):
        result = step(tracker, [xyxy(300, 100, 50, 40)])
    assert result.births == (2,)


def test_crossing_targets_keep_their_ids() -> None:
    tracker = BoxTracker()
    rng = np.random.default_rng(1)
    ids_a, ids_b = set(), set()
    max_overlap = 0.0
    for t in range(60):
        a = xyxy(100 + 4 * t, 100, 50, 40) + rng.normal(0, 1.0, 4)  # left to right
        b = xyxy(340 - 4 * t, 108, 50, 40) + rng.normal(0, 1.0, 4)  # right to left, a little lower
        max_overlap = max(max_overlap, float(iou_matrix(a[None], b[None])[0, 0]))
        result = step(tracker, [a, b] if t % 2 else [b, a])  # detection order must not matter
        truth_a, truth_b = np.array([100 + 4 * t, 100]), np.array([340 - 4 * t, 108])
        for track in result.tracks:
            c = centre(track.box)
            nearer_a = np.linalg.norm(c - truth_a) < np.linalg.norm(c - truth_b)
            (ids_a if nearer_a else ids_b).add(track.track_id)
    assert max_overlap > 0.6  # they really do cross
    assert ids_a == {1} or ids_a == {2}
    assert len(ids_b) == 1 and ids_a != ids_b


def test_ids_are_per_instance() -> None:
    first, second = BoxTracker(), BoxTracker()
    for t in range(3):
        r1 = step(first, [xyxy(100 + t, 100, 50, 40), xyxy(300, 100, 50, 40)])
        r2 = step(second, [xyxy(200, 200 + t, 30, 30)])
    assert [t.track_id for t in r1.tracks] == [1, 2]
    assert [t.track_id for t in r2.tracks] == [1]


def test_empty_and_invalid_inputs() -> None:
    tracker = BoxTracker()
    empty = tracker.update(np.zeros((0, 4)), np.zeros(0), np.zeros(0, int), [])
    assert empty == BoxTrackingResult(tracks=(), births=(), deaths=())
    nan_box, flat_box, good = [np.nan, 0, 10, 10], [10, 10, 10, 30], xyxy(100, 100, 50, 40)
    for _ in range(3):
        result = step(tracker, [np.array(nan_box), np.array(flat_box), good])
    (track,) = result.tracks
    assert track.detection_index == 2  # indices refer to the input, invalid rows skipped
    assert np.isfinite(track.box).all()
    with pytest.raises(ValueError, match="one entry per detection"):
        tracker.update(np.zeros((2, 4)), np.zeros(1), np.zeros(2, int), ["car", "car"])


def test_shrinking_box_is_clamped() -> None:
    params = BoxTrackerParams(max_misses=30)
    tracker = BoxTracker(params)
    for t in range(8):
        result = step(tracker, [xyxy(100, 100, 40 - 4 * t, 30 - 3 * t)])
    for _ in range(20):  # coasting on a negative dw, dh would turn the box inside out
        result = step(tracker, [])
        (track,) = result.tracks
        x0, y0, x1, y1 = track.box
        assert x1 - x0 >= 1.0 - 1e-9 and y1 - y0 >= 1.0 - 1e-9 and np.isfinite(track.velocity).all()


def test_growing_box_rates_tracked() -> None:
    tracker = BoxTracker()
    rng = np.random.default_rng(2)
    for t in range(80):  # constant growth: the rates are the model's own
        result = step(tracker, [xyxy(200 + t, 150, 40 + 1.5 * t, 30 + 1.0 * t) + rng.normal(0, 1.0, 4)])
    dcx, _, dw, dh = result.tracks[0].velocity
    assert dcx == pytest.approx(1.0, abs=0.15)
    assert dw == pytest.approx(1.5, abs=0.15) and dh == pytest.approx(1.0, abs=0.15)


def test_approaching_car_tracked() -> None:
    # A car 1.8 m wide closing from 40 m to 8 m at 8 m/s, 30 frames/s, focal length 554 px: w = f W / d,
    # 25 px growing to 125 px, its growth rate accelerating from 0.2 to 4 px/frame.
    f, fps = 554.0, 30.0
    tracker = BoxTracker()
    rng = np.random.default_rng(2)
    d = 40.0 - 8.0 * np.arange(121) / fps
    w, h = f * 1.8 / d, f * 1.5 / d
    rates = []
    for t in range(len(d)):
        truth = xyxy(320, 200 + h[t] / 4, w[t], h[t])
        result = step(tracker, [truth + rng.normal(0, 0.02 * w[t], 4)])  # 2 % corner jitter
        if t >= 10:
            (track,) = result.tracks
            assert track.misses == 0
            assert iou_matrix(np.array(track.box)[None], truth[None])[0, 0] > 0.85
            assert track.velocity[2] > 0 and track.velocity[3] > 0
            rates.append(track.velocity[2:] / np.array([w[t] - w[t - 1], h[t] - h[t - 1]]))
    # A constant-velocity model trails an accelerating growth, but by little: over the last second
    # the rates are 65-105 % of the true ones.
    ratio = np.mean(rates[-30:], axis=0)
    assert np.all((ratio > 0.65) & (ratio < 1.05)), ratio


def test_class_flips_within_vehicles_but_not_across() -> None:
    tracker = BoxTracker()
    box = xyxy(100, 100, 50, 40)
    for name in ["car", "car", "car", "truck", "car"]:
        result = step(tracker, [box], [name])
    (track,) = result.tracks
    assert track.hits == 5 and track.class_name == "car"  # the summed score decides, not the last one
    result = step(tracker, [box], ["person"])
    assert [t.track_id for t in result.tracks] == [1] and result.tracks[0].misses == 1


def test_second_box_on_a_vehicle_starts_no_track() -> None:
    # Per-class NMS keeps a car box and a truck box on one vehicle; a neighbour (IoU 0.1) is a vehicle.
    tracker = BoxTracker()
    car, truck, neighbour = xyxy(100, 100, 50, 40), xyxy(103, 98, 56, 44), xyxy(145, 100, 50, 40)
    assert iou_matrix(car[None], truck[None])[0, 0] > 0.7
    assert iou_matrix(car[None], neighbour[None])[0, 0] < 0.15
    for _ in range(6):
        result = step(tracker, [car, truck, neighbour], ["car", "truck", "car"])
    assert [t.track_id for t in result.tracks] == [1, 2]
    assert {t.detection_index for t in result.tracks} in ({0, 2}, {1, 2})


def test_iou_matrix_and_associate() -> None:
    a = np.array([[0, 0, 10, 10], [100, 100, 110, 110]], dtype=float)
    b = np.array([[0, 0, 10, 10], [5, 0, 15, 10], [200, 200, 210, 210]], dtype=float)
    iou = iou_matrix(a, b)
    assert iou.shape == (2, 3)
    np.testing.assert_allclose(iou[0], [1.0, 50 / 150, 0.0])
    assert iou_matrix(np.zeros((0, 4)), b).shape == (0, 3)
    matches, unmatched_tracks, unmatched_dets = associate(a, b, 0.3)
    assert matches.tolist() == [[0, 0]]
    assert unmatched_tracks.tolist() == [1] and unmatched_dets.tolist() == [1, 2]
    # A forbidden pair goes to the next best detection above the threshold.
    allowed = np.array([[False, True, True], [True, True, True]])
    matches, _, _ = associate(a, b, 0.3, allowed)
    assert matches.tolist() == [[0, 1]]
    matches, unmatched_tracks, unmatched_dets = associate(np.zeros((0, 4)), np.zeros((0, 4)), 0.3)
    assert matches.shape == (0, 2) and unmatched_tracks.size == 0 and unmatched_dets.size == 0


def test_kalman_filter_matrices() -> None:
    kf = KalmanBoxFilter(xyxy(100, 50, 40, 20), BoxTrackerParams()).kf
    assert kf.F.shape == (8, 8) and kf.H.shape == (4, 8)
    np.testing.assert_array_equal(kf.F[:4, 4:], np.eye(4))  # dt = 1 frame
    np.testing.assert_array_equal(kf.x[:, 0], [100, 50, 40, 20, 0, 0, 0, 0])


def test_deterministic() -> None:
    def run() -> list[BoxTrackingResult]:
        rng = np.random.default_rng(3)
        tracker = BoxTracker()
        return [
            step(tracker, [xyxy(100 + 3 * t, 100, 50, 40) + rng.normal(0, 2, 4), xyxy(300, 150, 30, 30)])
            for t in range(20)
        ]

    assert run() == run()


@pytest.mark.parametrize(
    "fields",
    [{"min_hits": 0}, {"max_misses": 0}, {"iou_threshold": 0.0}, {"measurement_noise_px": -1.0}],
)
def test_params_are_validated(fields: dict) -> None:
    with pytest.raises(ValueError):
        BoxTrackerParams(**fields)


def test_coasting_between_detections_keeps_tracks_and_their_motion() -> None:
    """detect_every > 1: frames without a detector run move tracks on their prediction and count
    no miss, so a track outlives max_misses skipped frames and is where the car is when the next
    detection comes (within 1 px for a constant-velocity car)."""
    params = BoxTrackerParams(size_scaled_noise=False, measurement_noise_px=1.0, max_misses=2)
    tracker = BoxTracker(params)
    velocity = np.array([3.0, 1.0])
    every = 4  # more skipped frames in a row than max_misses
    for t in range(60):
        truth = np.array([100.0, 150.0]) + velocity * t
        if t % every:
            result = tracker.coast()
            assert result.births == () and result.deaths == ()
        else:
            result = step(tracker, [xyxy(*truth, 60.0, 40.0)])
        if t >= 3 * every:
            (track,) = result.tracks
            assert track.track_id == 1
            assert track.misses == 0  # a skipped frame is not a miss
            if t % every == every - 1 and t >= 40:  # the last coasted frame before a detection
                assert np.linalg.norm(centre(track.box) - truth) < 1.0


def test_detect_every_is_checked_and_skips_the_network() -> None:
    from dataclasses import replace

    from replay.frames import Frame
    from replay.pipeline import Pipeline
    from replay.stacks.blindspot.wiring import DetectorStageParams
    from replay.synth import make_scenario, synthesize
    from replay.variants import build_params, load_variant

    with pytest.raises(Exception, match="detect_every"):
        build_params(DetectorStageParams, {"detect_every": 0}, "test.toml", "detector")
    base = load_variant("bsd_baseline")
    stages = tuple((s, {**v, "detect_every": 3} if s == "detector" else v) for s, v in base.stages)
    scenario = make_scenario("bsd_highway", seed=3, n_frames=9)
    pipeline = Pipeline(replace(base, stages=stages), scenario.camera)
    skipped = []
    for synth in synthesize(scenario):
        results = pipeline.process(Frame(synth.index, synth.timestamp_ns, synth.image))
        skipped.append(results["detector"].skipped)
    assert skipped == [False, True, True] * 3
