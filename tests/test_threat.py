"""One TTC per threat with its uncertainty (stages/looming/threat.py, issue 31): each cue unbiased
under constant closing speed, its error honest, the fusion wary of disagreement, and the fused
estimate within the NHTSA window's half width of the truth on a rendered approach."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from replay.frames import Frame
from replay.pipeline import Pipeline
from replay.synth import synthesize
from replay.variants import load_variant
from stages.looming.threat import (
    RateEstimate,
    confidence_under,
    fuse,
    impact_probability,
    inverse_size_rate,
    looming_evidence,
)
from stages.looming.tracking import Track
from tests.conftest import RECORDINGS, column, read_rrd, run_cli
from tests.test_seed000_stack import DEFAULT_CONFIG, configured

FPS = 30.0


def approach_sizes(ttc_now: float, seconds: float, size_now: float = 40.0) -> tuple[np.ndarray, np.ndarray]:
    """A box size over the last ``seconds`` of a constant-speed approach with ``ttc_now`` left."""
    times = np.arange(-seconds, 1e-9, 1.0 / FPS)
    return times, size_now * ttc_now / (ttc_now - times)


def test_the_inverse_size_fit_has_no_lag_where_a_log_fit_lags_half_its_window() -> None:
    times, sizes = approach_sizes(2.4, 1.0)
    found = inverse_size_rate(times, sizes, noise_px=0.01, confidence=0.9)
    assert found is not None and found.ttc_s is not None
    assert abs(found.ttc_s - 2.4) < 0.01
    # The old motion rule's growth rate, d ln w / dt fitted over the same second, is the rate at
    # the window's middle: about half the window late.
    log_rate = np.polyfit(times, np.log(sizes), 1)[0]
    assert 1.0 / log_rate - 2.4 > 0.4


def test_the_error_of_a_size_fit_covers_the_truth_as_often_as_it_says() -> None:
    """1-px edge noise on a 40 px box over 1/3 s: the truth within one standard error on about 68 %
    of draws (Student's t widening makes it a little more), and never a sure miss."""
    rng = np.random.default_rng(0)
    times, sizes = approach_sizes(2.0, 1.0 / 3.0)
    inside = []
    for _ in range(400):
        noisy = sizes + rng.normal(0.0, 1.0, size=sizes.shape)
        found = inverse_size_rate(times, noisy, noise_px=1.0, confidence=0.9)
        assert found is not None
        inside.append(abs(found.rate - 0.5) <= found.sigma)
    assert 0.6 <= np.mean(inside) <= 0.95


def test_few_observations_are_weak_evidence() -> None:
    rng = np.random.default_rng(1)
    times, sizes = approach_sizes(2.0, 1.0)
    noisy = sizes + rng.normal(0.0, 1.0, size=sizes.shape)
    short = inverse_size_rate(times[-4:], noisy[-4:], 1.0, 0.9)
    long = inverse_size_rate(times, noisy, 1.0, 0.9)
    assert short is not None and long is not None
    assert short.sigma > 5 * long.sigma


def test_agreeing_cues_narrow_and_disagreeing_cues_widen() -> None:
    a = RateEstimate("scale", 0.5, 0.1, 5)
    b = RateEstimate("bottom", 0.52, 0.1, 10)
    agreed = fuse([a, b])
    assert agreed is not None and agreed.sigma < 0.1
    # A fragment joining a box: its width jumps (rate 2 / s) while its bottom holds (0.1 / s).
    jump = fuse([RateEstimate("width", 2.0, 0.1, 10), RateEstimate("bottom", 0.1, 0.1, 10)])
    assert jump is not None and jump.sigma > 0.5


def test_confidence_is_even_at_the_threshold_and_the_lgmd_moves_it_boundedly() -> None:
    at = RateEstimate("fused", 1.0 / 2.4, 0.05, 10)
    assert confidence_under(at, 2.4, 0.0, 0.5) == pytest.approx(0.5)
    assert confidence_under(at, 2.4, 1.0, 0.5) == pytest.approx(0.6915, abs=1e-3)  # Phi(0.5)
    assert confidence_under(at, 2.4, -1.0, 0.5) == pytest.approx(0.3085, abs=1e-3)
    assert looming_evidence(0.78, 0.78) == 0.0 and looming_evidence(1.0, 0.6) == 1.0


def _track(times: np.ndarray, lefts: np.ndarray, rights: np.ndarray, bottom: float = 300.0) -> Track:
    centres = (lefts + rights) / 2
    widths = rights - lefts
    history = np.stack([centres, np.full_like(centres, bottom - 20.0)], axis=1)
    sizes = np.stack([widths, np.full_like(widths, 40.0)], axis=1)
    return Track(
        track_id=1,
        box=(float(lefts[-1]), bottom - 40.0, float(rights[-1]), bottom),
        centre=(float(centres[-1]), bottom - 20.0),
        velocity=(0.0, 0.0),
        age=len(times),
        missed=0,
        history=history,
        sizes=sizes,
        frames=np.arange(len(times)),
        direction=0.0,
        slope=0.0,
        times=times,
    )


def _pinhole_box(times: np.ndarray, x_m: float, z_now: float, speed: float, lateral: float, f: float = 554.0):
    """Image columns of a 1.8 m wide vehicle at lateral offset x_m (m), closing at ``speed`` and
    moving sideways at ``lateral`` m/s, in a 640 px image."""
    z = z_now - speed * times
    x = x_m + lateral * times
    return 320 + f * (x - 0.9) / z, 320 + f * (x + 0.9) / z


def test_impact_probability_tells_a_car_heading_at_the_camera_from_one_passing_beside() -> None:
    times = np.arange(-1.0 / 3.0, 1e-9, 1.0 / FPS)
    estimate = RateEstimate("fused", 0.5, 0.03, 10)  # 20 m at 10 m/s
    half = 30.0  # px: the corridor's 1 m at 20 m with f = 554 is 28 px
    hitting = _track(times, *_pinhole_box(times, 0.0, 20.0, 10.0, 0.0))
    # Crossing from 2 m left at 1 m/s: at the camera's plane 2 s on it is dead ahead.
    crossing = _track(times, *_pinhole_box(times, -2.0, 20.0, 10.0, 1.0))
    passing = _track(times, *_pinhole_box(times, -3.5, 20.0, 10.0, 0.0))
    assert impact_probability(hitting, estimate, half, 1.0 / 3.0, 0.9) > 0.99
    assert impact_probability(crossing, estimate, half, 1.0 / 3.0, 0.9) > 0.9
    assert impact_probability(passing, estimate, half, 1.0 / 3.0, 0.9) < 0.05


def test_the_fused_ttc_is_within_the_fcw_windows_half_width_of_the_truth() -> None:
    """On the rendered approach (seed 1, held out of nothing here: a measurement), the most urgent
    threat's TTC against the lead's true TTC from 3 s down to 1.5 s: median error under 0.2 s, the
    half width of NHTSA's alert window (2.0-2.4 s), so an alert meant for 2.4 s comes inside it."""
    scenario = configured("approach", 1, DEFAULT_CONFIG)
    pipeline = Pipeline(load_variant("improved_ttc"), scenario.camera)
    errors = []
    for synth in synthesize(scenario):
        results = pipeline.process(
            Frame(synth.index, synth.timestamp_ns, synth.image, ground_truth=synth.ground_truth)
        )
        truth = [o.ttc_s for o in synth.ground_truth.objects if o.lane == 0 and o.ttc_s is not None]
        urgent = results["collision_warning"].most_urgent
        if truth and 1.5 <= min(truth) <= 3.0 and urgent is not None and urgent.ttc_s is not None:
            errors.append(abs(urgent.ttc_s - min(truth)))
    median, p90 = np.median(errors), np.percentile(errors, 90)
    print(f"fused TTC error, {len(errors)} frames: median {median:.3f} s, p90 {p90:.3f} s")
    assert len(errors) >= 30
    assert np.median(errors) < 0.2


def test_the_viewer_gets_each_threats_ttc_its_band_the_threshold_and_why(tmp_path: Path) -> None:
    """A real ``replay run`` of the bundled approach with improved_ttc, read back: the most urgent
    threat's TTC inside its band, the 2.4 s threshold, the confidence, and labelled threat boxes;
    the first warning comes while the logged TTC is under the threshold."""
    out = tmp_path / "ttc.rrd"
    result = run_cli(
        "run", str(RECORDINGS / "synth_approach.mcap"), "--variant", "improved_ttc", "-o", str(out)
    )
    assert result.returncode == 0, result.stderr
    frame = read_rrd(out, "/improved_ttc/collision_warning/**")
    prefix = "/improved_ttc/collision_warning"

    def scalars(name: str):  # type: ignore[no-untyped-def]
        return column(frame, f"{prefix}/{name}", "scalars").map(lambda v: v[0])

    ttc, low, high = scalars("threat/ttc"), scalars("threat/ttc_low"), scalars("threat/ttc_high")
    assert len(ttc) > 30
    assert (low <= ttc + 1e-6).all() and (ttc <= high + 1e-6).all()
    assert set(scalars("ttc_threshold")) == {2.4}
    confidence = scalars("threat/confidence")
    assert ((confidence >= 0) & (confidence <= 1)).all()
    levels = scalars("level")
    first = levels[levels == 2].index.min()
    assert ttc.loc[:first].iloc[-1] < 2.4
    labels = column(frame, f"{prefix}/boxes", "labels").explode().dropna()
    assert any("TTC" in str(label) and " p " in str(label) for label in labels)
