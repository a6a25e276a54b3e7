"""Stabilisation (seed 000, Fig. 2 / formula 3) on sequences whose true shake and pan we construct."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest

from stages.looming.motion import GlobalMotionEstimator, GlobalMotionParams
from stages.looming.stabilization import ITF, StabilizationParams, Stabilizer, psnr
from tests.conftest import textured_image

PAN_X = 0.8  # intended camera motion, px/frame


def true_offset(t: int) -> tuple[float, float]:
    """Where frame t's content sits: a steady pan plus an oscillating shake (px)."""
    shake = (2.5 * math.sin(2 * math.pi * t / 7), 2.0 * math.sin(2 * math.pi * t / 5 + 1.0))
    return PAN_X * t + shake[0], shake[1]


def shaky_sequence(n: int) -> list[np.ndarray]:
    world = textured_image(11, 520, 260)
    frames = []
    for t in range(n):
        dx, dy = true_offset(t)
        matrix = np.float32([[1, 0, dx - 60], [0, 1, dy - 40]])
        frames.append(cv2.warpAffine(world, matrix, (320, 180), flags=cv2.INTER_LINEAR))
    return frames


def run(frames: list[np.ndarray], params: StabilizationParams):  # type: ignore[no-untyped-def]
    motion = GlobalMotionEstimator(GlobalMotionParams(r=9, region_top=0.0, skip_middle=False, sigma_h=1.5))
    stabilizer = Stabilizer(params)
    out = []
    for frame in frames:
        gmv = motion.update(cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY))
        out.append(stabilizer.update(frame, gmv.vector, valid=gmv.valid))
    return out


def test_psnr_known_values() -> None:
    a = np.full((20, 20), 100, np.uint8)
    assert psnr(a, a) == math.inf
    assert psnr(a, a + 4) == pytest.approx(10 * math.log10(255**2 / 16))
    b = a.copy()
    b[:2] = 0  # only the border differs
    assert psnr(a, b, border=2) == math.inf


def test_improved_removes_shake_and_keeps_the_pan() -> None:
    frames = shaky_sequence(60)
    results = run(frames, StabilizationParams(L=14, T1=40.0))
    # After the memory fills, the content of stabilised frame t sits at the true position minus the
    # compensation; removing the shake leaves only the smooth pan: the residual offset, true
    # position + compensation, should follow a straight line with slope PAN_X.
    t = np.arange(20, 60)
    residual = np.array([np.add(true_offset(i), results[i].compensation) for i in t])
    assert not any(results[i].reset for i in t)
    detrended_x = residual[:, 0] - np.polyval(np.polyfit(t, residual[:, 0], 1), t)
    detrended_y = residual[:, 1] - np.polyval(np.polyfit(t, residual[:, 1], 1), t)
    raw_shake = np.array([true_offset(i) for i in t]) - np.column_stack([PAN_X * t, 0 * t])
    assert np.std(detrended_x) < 0.15 * np.std(raw_shake[:, 0])
    assert np.std(detrended_y) < 0.15 * np.std(raw_shake[:, 1])
    assert np.median([r.intended_motion[0] for r in results[20:]]) == pytest.approx(PAN_X, abs=0.2)


def test_a_single_jolt_is_compensated_in_full() -> None:
    """Formula 3's U(t) is the mean of the L frames before t: a 6 px jolt after still frames is
    all shake (with the jolt's own frame in the mean, 1/L of it was taken for intended motion)."""
    stabilizer = Stabilizer(StabilizationParams(L=15, T1=30.0))
    image = np.zeros((80, 80), np.uint8)
    for _ in range(20):
        stabilizer.update(image, (0.0, 0.0))
    jolt = stabilizer.update(image, (6.0, -3.0))
    assert jolt.intended_motion == (0.0, 0.0)
    assert jolt.shake == (6.0, -3.0)
    assert jolt.compensation == (-6.0, 3.0)


def test_stabilised_frames_have_higher_itf_than_the_input() -> None:
    frames = shaky_sequence(60)
    border = 40
    raw = ITF(border)
    for frame in frames[20:]:
        raw.add(cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY))
    improved = ITF(border)
    for r in run(frames, StabilizationParams(L=14, T1=40.0))[20:]:
        improved.add(cv2.cvtColor(r.frame, cv2.COLOR_BGR2GRAY))
    assert improved.value > raw.value + 5.0, (raw.value, improved.value)


def test_original_compensates_the_pan_too_and_resets_at_t1() -> None:
    frames = shaky_sequence(60)
    results = run(frames, StabilizationParams(L=0, T1=10.0))
    assert all(r.intended_motion == (0.0, 0.0) for r in results)
    resets = [i for i, r in enumerate(results) if r.reset]
    # The pan adds PAN_X px/frame to M, so |M| reaches T1 = 10 every ~10/PAN_X frames (the shake
    # moves each crossing by a few frames).
    assert len(resets) >= 3
    assert all(abs(r.cumulative_offset[0]) < 10.0 for r in results)
    gaps = np.diff(resets)
    assert np.median(gaps) == pytest.approx(10.0 / PAN_X, rel=0.4)


def test_invalid_parameters() -> None:
    with pytest.raises(ValueError):
        StabilizationParams(L=-1)
    with pytest.raises(ValueError):
        StabilizationParams(T1=0.0)


def test_the_maximum_offset_is_meant_at_the_reference_width() -> None:
    assert StabilizationParams(T1=30.0, reference_width=640).at_width(1280).T1 == 60.0
    assert StabilizationParams(T1=30.0, reference_width=640).at_width(432).T1 == pytest.approx(20.25)
    assert StabilizationParams(T1=30.0).at_width(1280).T1 == 30.0
