"""The pitch step from the band above the horizon (stages/blindspot/horizon_shift.py) and the
``registration`` pitch filter that uses it (stages/blindspot/vanishing.py, ``bsd_registration``).

The filter's two noises were chosen on seeds 1-2 of the rear and front drives; the drive tests
here use the bundled seed 0 and seed 3 at other frame rates and sizes.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from replay.pipeline import Pipeline
from replay.readers import open_recording
from replay.rrd_read import RunReader
from replay.synth import make_scenario, synthesize
from replay.variants import Variant, load_variant
from stages.blindspot.horizon_shift import HorizonShift, HorizonShiftParams, horizon_rate
from stages.blindspot.vanishing import VanishingParams, ground_distance
from stages.camera import CameraModel
from tests.conftest import RECORDINGS, read_rrd, run_cli


def _camera(width: int, height: int) -> CameraModel:
    f = 0.866 * width
    return CameraModel(width, height, f, f, (width - 1) / 2, (height - 1) / 2, pitch_rad=0.03)


def _skyline(width: int, height: int, dy: float, seed: int = 0) -> np.ndarray:
    """Hills, buildings and trees against the sky, drawn moved down by dy px: each pixel is as much
    ground as the skyline covers of it (exact anti-aliasing, so a shift is exact, not resampled)."""
    rng = np.random.default_rng(seed)
    x = np.arange(width) + 0.5
    hills = 0.38 * height + 0.02 * height * np.sin(x / width * 7 + 1) + 0.01 * height * np.sin(x / width * 23)
    edges = np.sort(rng.uniform(0, width, width // 12))
    heights = rng.uniform(0.01, 0.08, edges.size) * height
    block = np.minimum(np.searchsorted(edges, x), edges.size - 1)
    top = hills - np.where(block % 3 == 0, heights[block], 0.0) + dy
    cover = np.clip(np.arange(height)[:, None] + 1 - top[None, :], 0, 1)
    ground = 60.0 + 20 * np.sin(x / 9.0)[None, :]
    return 200.0 * (1 - cover) + ground * cover


@pytest.mark.parametrize("size", [(640, 360), (1280, 720)])
@pytest.mark.parametrize("dy", [0.37, -1.2, 2.6])
def test_a_sub_pixel_shift_and_the_pitch_step_it_means(size: tuple[int, int], dy: float) -> None:
    """A skyline moved down by dy px reads dy within 0.1 px at both sizes (0.02-0.05 px RMS over
    random shifts; on the drives the step's error std is 0.05-0.09 px); moving down means the
    camera pitched up, by dy / (d horizon row / d pitch)."""
    camera = _camera(*size)
    shift = HorizonShift(camera)
    assert shift.update(_skyline(*size, 0.0)).shift_px is None  # nothing to compare the first frame with
    step = shift.update(_skyline(*size, dy))
    assert step.shift_px is not None and step.pitch_step_rad is not None
    assert abs(step.shift_px - dy) < 0.1
    assert step.blocks_used == HorizonShiftParams().blocks
    # A pinhole's horizon row is cy - fy tan(pitch): d row / d pitch = -fy / cos^2(pitch).
    rate = -camera.fy / np.cos(camera.pitch_rad) ** 2
    assert horizon_rate(camera, camera.pitch_rad) == pytest.approx(rate, rel=1e-6)
    assert step.pitch_step_rad == pytest.approx(step.shift_px / rate, rel=1e-6)
    assert np.sign(step.pitch_step_rad) == -np.sign(dy)


def test_a_block_moving_on_its_own_is_left_out() -> None:
    """A vehicle's roof in one block moves by its own speed (3 px while the scene moves 0.5): that
    block is left out and the step is the other blocks' (within 0.1 px); one whole band is pulled
    off by it."""
    camera = _camera(640, 360)
    shift = HorizonShift(camera)
    x0, y0, x1, y1 = shift.band
    edge = x0 + (x1 - x0) // 4

    def scene(dy: float, own: float) -> np.ndarray:
        image = _skyline(640, 360, dy)
        image[:, x0:edge] = _skyline(640, 360, own, seed=1)[:, x0:edge]
        return image

    shift.update(scene(0.0, 0.0))
    step = shift.update(scene(0.5, 3.0))
    assert step.blocks_used == 3
    assert step.shift_px is not None and abs(step.shift_px - 0.5) < 0.1
    whole = HorizonShift(camera, HorizonShiftParams(blocks=1))
    whole.update(scene(0.0, 0.0))
    one = whole.update(scene(0.5, 3.0)).shift_px
    assert one is None or abs(one - 0.5) > 0.2


def test_a_featureless_band_gives_no_step() -> None:
    """A flat grey sky has nothing to correlate: no step (the filter then widens its spread)."""
    camera = _camera(640, 360)
    flat = np.full((360, 640), 128, np.uint8)
    shift = HorizonShift(camera)
    shift.update(flat)
    assert shift.update(flat).pitch_step_rad is None


def _pitch_only(variant: str) -> Variant:
    """A variant's lanes and vanishing stages alone (the pitch needs nothing else)."""
    full = load_variant(variant)
    stages = tuple((name, table) for name, table in full.stages if name in ("lanes", "vanishing"))
    return replace(full, stages=stages)


def _pitch_errors(frames: object, camera: CameraModel, variant: str) -> tuple[np.ndarray, np.ndarray]:
    """Per frame the pitch error (rad), and per visible vehicle up to 30 m the distance error (m)
    at its true contact point with that pitch."""
    pipeline = Pipeline(_pitch_only(variant), camera)
    pitch, distance = [], []
    for frame in frames:  # type: ignore[attr-defined]
        estimate = pipeline.process(frame)["vanishing"].pitch_rad
        truth = frame.ground_truth
        pitch.append(estimate - truth.pitch_rad)
        for obj in truth.objects:
            if obj.visible and obj.bottom_centre_xy is not None and 3.0 <= obj.distance_m <= 30.0:
                distance.append(ground_distance(camera, obj.bottom_centre_xy, estimate)[0] - obj.distance_m)
    return np.array(pitch), np.array(distance)


def _rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean(x**2)))


def test_registration_follows_the_rear_bumps_between_vanishing_points() -> None:
    """The bundled rear drive (seed 0, not used for choosing): the paper's hold leaves the pitch
    4.11 mrad RMS off (the VP is lost ~1 frame in 4, in the dash gaps), registration 1.61 mrad
    (static 8.66); the distance error std to vehicles 3-30 m at their true contact points goes
    from 1.86 to 0.33 m (static 4.16). Asserted: less than hold, and at most half the static
    pitch's distance error (the issue's bound for the pitch fix)."""
    recording = open_recording(RECORDINGS / "synth_bsd_highway.mcap")
    camera = recording.camera
    assert camera is not None
    hold = _pitch_errors(recording.frames(), camera, "bsd_proposed")
    registration = _pitch_errors(recording.frames(), camera, "bsd_registration")
    static = _pitch_errors(recording.frames(), camera, "bsd_baseline")
    print(
        f"rear seed 0: pitch RMS hold {_rms(hold[0]) * 1e3:.2f}, "
        f"registration {_rms(registration[0]) * 1e3:.2f}, "
        f"static {_rms(static[0]) * 1e3:.2f} mrad; distance std hold {np.std(hold[1]):.3f}, registration "
        f"{np.std(registration[1]):.3f}, static {np.std(static[1]):.3f} m over {registration[1].size}"
    )
    assert _rms(registration[0]) < _rms(hold[0])
    assert np.std(registration[1]) < np.std(hold[1])
    assert np.std(registration[1]) <= 0.5 * np.std(static[1])


@pytest.mark.parametrize(
    ("fps", "size", "n_frames"),
    [(60.0, (640, 360), 90), (30.0, (1280, 720), 45)],
    ids=["60fps", "1280x720"],
)
def test_registration_at_other_frame_rates_and_sizes(
    fps: float, size: tuple[int, int], n_frames: int
) -> None:
    """Rear fisheye drive, seed 3, at 60 fps and at 1280x720 (chosen at 30 fps, 640x360): the band
    is in fractions of the image and the noises in radians, so registration still beats hold.
    Measured (1.5 s of drive each): pitch RMS hold 6.24 / 6.48, registration 2.41 / 2.42, static
    11.5 / 11.5 mrad; distance std hold 3.76 / 3.85, registration 0.87 / 0.52, static 14.1 / 14.3 m."""
    scenario = make_scenario("bsd_highway", seed=3, n_frames=n_frames, fps=fps)
    scenario = replace(scenario, camera=scenario.camera.with_size(*size))
    frames = list(synthesize(scenario))  # rendered once (~0.4 s a frame), scored three ways
    hold = _pitch_errors(frames, scenario.camera, "bsd_proposed")
    registration = _pitch_errors(frames, scenario.camera, "bsd_registration")
    static = _pitch_errors(frames, scenario.camera, "bsd_baseline")
    print(
        f"{fps:.0f} fps {size}: pitch RMS hold {_rms(hold[0]) * 1e3:.2f}, registration "
        f"{_rms(registration[0]) * 1e3:.2f}, static {_rms(static[0]) * 1e3:.2f} mrad; distance std hold "
        f"{np.std(hold[1]):.3f}, registration {np.std(registration[1]):.3f}, static {np.std(static[1]):.3f} m"
    )
    assert _rms(registration[0]) < _rms(hold[0])
    assert np.std(registration[1]) <= 0.5 * np.std(static[1])


def test_registration_params_are_checked() -> None:
    with pytest.raises(ValueError, match="pitch_filter"):
        VanishingParams(pitch_filter="smooth")
    with pytest.raises(ValueError, match="band_below"):
        VanishingParams(band_above=0.01, band_below=0.02)
    with pytest.raises(ValueError, match="blocks"):
        VanishingParams(blocks=0)


def test_the_band_and_its_shift_are_logged(tmp_path: Path) -> None:
    """A bsd_registration run logs the band as a box and its shift as a series, every frame."""
    out = tmp_path / "reg.rrd"
    done = run_cli(
        "run", str(RECORDINGS / "synth_bsd_highway.mcap"), "--variant", "bsd_registration",
        "--frames", "0:12", "--output", str(out),
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    shifts = RunReader(out).scalars("/bsd_registration/vanishing/horizon_shift_px")
    assert sorted(shifts) == list(range(1, 12))  # none on the first frame
    assert all(abs(v) < 5 for v in shifts.values())
    band = read_rrd(out, "/bsd_registration/vanishing/horizon_band")
    assert len(band.dropna(axis=1, how="all")) == 12
