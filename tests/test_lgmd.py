"""The LGMD looming detector (stages/lgmd.py) on the classic looming stimuli.

A dark square approaching at constant speed (half-size l, speed v) subtends the angular half-size
theta(t) = atan(l / (v (t_c - t))); its response must peak before collision, warn before
collision, and peak earlier before collision the larger l/|v| is (a linear relation in the LGMD
literature). The same square receding (the approach played backwards) and the same square
translating must not warn, and whole-field motion must be held off by the FFI.

Parameters are the module's defaults (reference values); frames are rendered at 30 fps, the rate
the reference thresholds were set for. l/|v| runs over 40..160 ms, a car's half-width (~1 m) at
6..25 m/s: at 30 fps the 10-20 ms ratios of the insect literature expand from a few degrees to the
full image within about three frames, too few for N_ts = 5 consecutive spikes.

Known limits, measured and not tested: a recession slower than l/|v| ~ 240 ms at 30 fps warns
(its slowly shrinking edges look like a slow approach), and so can a slow pan (2 px/frame) over
sparse clutter, whose mean |P| settles just above T_ffi only after five spikes.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from stages.looming.lgmd import LGMD, LGMDParams, LGMDResult

FPS = 30.0
SIZE = 200  # square images, SIZE x SIZE pixels
FOV_DEG = 60.0  # horizontal field of view, about that of a forward ADAS camera
FOCAL_PX = (SIZE / 2) / np.tan(np.radians(FOV_DEG) / 2)
DURATION_S = 3.0  # the approach starts this long before collision
DARK, LIGHT = 50, 200  # square and background grey levels
L_OVER_V_MS = (40.0, 60.0, 80.0, 120.0, 160.0)
PARAMS = LGMDParams(time_interval=1000.0 / FPS)


def _coverage(lo: float, hi: float, n: int) -> np.ndarray:
    """Fraction of each of n unit pixels along one axis that lies inside [lo, hi]."""
    edges = np.arange(n + 1, dtype=np.float64)
    return np.clip(np.minimum(edges[1:], hi) - np.maximum(edges[:-1], lo), 0.0, None)


def _square_frame(half_px: float, cx: float = SIZE / 2, cy: float = SIZE / 2) -> np.ndarray:
    """Dark square of half-size half_px centred at (cx, cy), area-antialiased, on a light ground."""
    cover = np.outer(_coverage(cy - half_px, cy + half_px, SIZE), _coverage(cx - half_px, cx + half_px, SIZE))
    return np.rint(LIGHT + (DARK - LIGHT) * cover).astype(np.uint8)


def _approach(l_over_v_s: float) -> tuple[np.ndarray, np.ndarray, list[np.ndarray]]:
    """Looming square: time to collision, half-size in pixels and the frame of each time step."""
    n = int(round(DURATION_S * FPS))
    tau = (n - np.arange(n)) / FPS  # t_c - t, from DURATION_S down to one frame before collision
    theta = np.arctan(l_over_v_s / tau)  # angular half-size
    # Clip at the image size: beyond it the square covers the whole frame anyway.
    half_px = np.minimum(FOCAL_PX * np.tan(theta), SIZE)
    return tau, half_px, [_square_frame(h) for h in half_px]


def _run(frames: list[np.ndarray], params: LGMDParams = PARAMS) -> list[LGMDResult]:
    model = LGMD(params)
    return [model.step(f) for f in frames]


def _longest_spike_run(results: list[LGMDResult]) -> int:
    best = run = 0
    for r in results:
        run = run + 1 if r.spike else 0
        best = max(best, run)
    return best


@pytest.fixture(scope="module")
def approaches() -> dict[float, tuple[np.ndarray, np.ndarray, list[np.ndarray], list[LGMDResult]]]:
    out = {}
    for lv in L_OVER_V_MS:
        tau, half_px, frames = _approach(lv / 1000.0)
        out[lv] = (tau, half_px, frames, _run(frames))
    return out


@pytest.mark.parametrize("l_over_v_ms", L_OVER_V_MS)
def test_looming_peaks_and_warns_before_collision(approaches, l_over_v_ms: float) -> None:
    tau, _, _, res = approaches[l_over_v_ms]
    y = np.array([r.membrane_potential for r in res])
    peak = int(np.argmax(y))
    assert y[peak] >= PARAMS.T_sp
    # The response rises and falls again before collision, not at the last frame.
    assert peak < len(res) - 1 and y[-1] < PARAMS.T_sp
    warned = [i for i, r in enumerate(res) if r.warning]
    assert warned, "no warning before collision"
    assert tau[warned[0]] > 0.0
    # The warning comes out of the rising response, not after its peak.
    assert warned[0] <= peak


def test_peak_time_is_a_linear_function_of_l_over_v(approaches) -> None:
    lv = np.array(L_OVER_V_MS)
    peak_ms = np.array(
        [
            1000.0 * approaches[k][0][int(np.argmax([r.membrane_potential for r in approaches[k][3]]))]
            for k in L_OVER_V_MS
        ]
    )
    assert np.all(np.diff(peak_ms) > 0), peak_ms
    slope, _ = np.polyfit(lv, peak_ms, 1)
    r = np.corrcoef(lv, peak_ms)[0, 1]
    assert slope > 0 and r > 0.98, (peak_ms, slope, r)


@pytest.mark.parametrize("l_over_v_ms", L_OVER_V_MS)
def test_receding_square_does_not_warn(approaches, l_over_v_ms: float) -> None:
    _, _, frames, _ = approaches[l_over_v_ms]
    res = _run(frames[::-1])
    assert not any(r.warning for r in res)
    assert _longest_spike_run(res) < PARAMS.N_ts


@pytest.mark.parametrize("l_over_v_ms", L_OVER_V_MS)
def test_translating_square_stays_below_threshold(approaches, l_over_v_ms: float) -> None:
    # Same size and the same edge speed as the looming square when its response first reaches
    # T_sp: translation moves two edges where looming moves four, and does not accelerate.
    _, half_px, _, res = approaches[l_over_v_ms]
    first = next(i for i, r in enumerate(res) if r.spike)
    half, speed = half_px[first], half_px[first] - half_px[first - 1]
    xs = np.arange(-half, SIZE + half, speed)  # enters on the left, leaves on the right
    moved = _run([_square_frame(half, cx=x) for x in xs])
    assert max(r.membrane_potential for r in moved) < PARAMS.T_sp
    assert not any(r.spike or r.warning for r in moved)


def _clutter(shape: tuple[int, int], seed: int = 0) -> np.ndarray:
    """A cluttered scene: dark squares of 6..16 px, the looming square's contrast, over ~half of it."""
    rng = np.random.default_rng(seed)
    img = np.full(shape, LIGHT, dtype=np.uint8)
    for _ in range(int(200 * shape[0] * shape[1] / SIZE**2)):
        y, x = rng.integers(0, shape[0]), rng.integers(0, shape[1])
        h = rng.integers(3, 9)
        img[max(0, y - h) : y + h, max(0, x - h) : x + h] = DARK
    return img


def _panned(n: int, speed: int = 4) -> list[np.ndarray]:
    """The cluttered scene seen by a camera panning at speed pixels per frame."""
    scene = _clutter((SIZE, SIZE + speed * n))
    return [scene[:, speed * i : speed * i + SIZE] for i in range(n)]


def _shaken(n: int, max_shift: int = 4, seed: int = 1) -> list[np.ndarray]:
    """The cluttered scene seen by a camera that jitters by up to max_shift pixels per frame."""
    pad = max_shift * n
    scene = _clutter((SIZE + 2 * pad, SIZE + 2 * pad))
    rng = np.random.default_rng(seed)
    pos = np.cumsum(rng.integers(-max_shift, max_shift + 1, size=(n, 2)), axis=0)
    return [scene[pad + y : pad + y + SIZE, pad + x : pad + x + SIZE] for y, x in pos]


@pytest.mark.parametrize("motion", [_panned, _shaken])
def test_whole_field_motion_is_suppressed_by_ffi(motion) -> None:
    frames = motion(45)
    res = _run(frames)
    # The low-passed FFI (tau 90 ms) charges within three frames, then holds the output at 1/2.
    assert all(r.ffi_suppressed and r.membrane_potential == 0.5 for r in res[3:])
    assert not any(r.warning for r in res)
    assert _longest_spike_run(res) < PARAMS.N_ts
    # Without the FFI the same motion warns: it is the FFI that holds it off.
    unchecked = _run(frames, LGMDParams(time_interval=1000.0 / FPS, T_ffi=np.inf))
    assert sum(r.warning for r in unchecked) > len(frames) // 2


def test_mask_zeroes_photoreceptors_outside_foreground(approaches) -> None:
    _, half_px, frames, res = approaches[80.0]
    everything = np.ones((SIZE, SIZE), dtype=bool)
    model = LGMD(PARAMS)
    with_full_mask = [model.step(f, everything) for f in frames]
    assert [r.membrane_potential for r in with_full_mask] == [r.membrane_potential for r in res]
    # A foreground mask over the left eighth of the image, which the square has not reached yet
    # while its response already spikes: with the mask nothing may get through.
    left = np.zeros((SIZE, SIZE), dtype=bool)
    left[:, : SIZE // 8] = True
    n = int(np.argmax(half_px >= SIZE / 2 - SIZE // 8))  # first frame reaching into the mask
    assert any(r.spike for r in res[:n])
    model = LGMD(PARAMS)
    masked = [model.step(f, left) for f in frames[:n]]
    assert all(not r.photoreceptor[~left].any() for r in masked)
    assert all(r.membrane_potential == 0.5 and not r.spike for r in masked)


def test_first_frame_shapes_and_colour_input() -> None:
    model = LGMD(LGMDParams(downsample=2))
    bgr = cv2.cvtColor(_square_frame(30.0), cv2.COLOR_GRAY2BGR)
    first = model.step(bgr)
    assert first.photoreceptor.shape == (SIZE // 2, SIZE // 2)
    for layer in (first.photoreceptor, first.excitation, first.inhibition, first.summation):
        assert layer.dtype == np.float32
        assert not layer.any()
    assert first.membrane_potential == 0.5
    assert not (first.spike or first.warning or first.ffi_suppressed)
    assert first.threshold == LGMDParams().T_sp
    second = model.step(cv2.cvtColor(_square_frame(40.0), cv2.COLOR_GRAY2BGR))
    assert second.photoreceptor.any()
    with pytest.raises(ValueError):
        second.photoreceptor[0, 0] = 1.0  # the delayed state is not writable through the result


def test_reset_replays_identically(approaches) -> None:
    _, _, frames, res = approaches[40.0]
    model = LGMD(PARAMS)
    for f in frames[:30]:
        model.step(f)
    model.reset()
    again = [model.step(f) for f in frames]
    assert [r.membrane_potential for r in again] == [r.membrane_potential for r in res]
    assert [r.warning for r in again] == [r.warning for r in res]


def test_invalid_parameters() -> None:
    with pytest.raises(ValueError):
        LGMDParams(downsample=0)
    with pytest.raises(ValueError):
        LGMDParams(w_I=((0.0, 1.0), (1.0, 0.0)))
    with pytest.raises(ValueError):
        LGMDParams(w_f=1.0)
    with pytest.raises(ValueError):
        LGMD().step(np.zeros((4, 4, 4, 4), dtype=np.uint8))


def _first_spike_before_collision(fps: float, at_own_rate: bool) -> float | None:
    """The looming square (l/|v| = 80 ms) through seed 000's LGMD stage at ``fps``: seconds
    before collision of the first spike (None: none)."""
    from replay.frames import Frame
    from replay.stacks.base import FrameContext
    from replay.stacks.looming.wiring import STAGES, LGMDStageParams

    params = LGMDStageParams(time_interval=1000.0 / 30.0, at_own_rate=at_own_rate)
    run = STAGES["lgmd"].build(params, {})
    n = int(round(DURATION_S * fps))
    for i in range(n):
        tau = (n - i) / fps
        half = min(FOCAL_PX * 0.08 / tau, SIZE)
        frame = cv2.cvtColor(_square_frame(half), cv2.COLOR_GRAY2BGR)
        if run(FrameContext(Frame(i, round(i / fps * 1e9), frame))).spike:
            return tau
    return None


def test_the_network_steps_at_its_own_rate_on_faster_footage() -> None:
    """Its thresholds are grey-level changes per 1/30 s. At 60 fps, stepping on every frame halves
    each change and the first spike comes later; stepping 1/30 s apart (``at_own_rate``, the
    improved variant) it comes within one 30 fps frame of the 30 fps time."""
    at_30 = _first_spike_before_collision(30.0, at_own_rate=True)
    assert at_30 == _first_spike_before_collision(30.0, at_own_rate=False)
    own = _first_spike_before_collision(60.0, at_own_rate=True)
    every_frame = _first_spike_before_collision(60.0, at_own_rate=False)
    print(f"first spike: 30 fps {at_30:.3f} s; 60 fps {own:.3f} s at its own rate, {every_frame} every frame")
    assert at_30 is not None and own is not None
    assert abs(own - at_30) <= 1.0 / 30.0 + 1e-9
    assert every_frame is None or every_frame < own - 1.0 / 30.0
