"""The seed-000 stack, original vs improved: every intermediate in the .rrd, and the warnings on
rendered drives scored against their ground truth (collision frame)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from replay.frames import Frame
from replay.pipeline import Pipeline
from replay.synth import make_scenario, synthesize
from replay.variants import BUNDLED, load_variant
from tests.conftest import RECORDINGS, blueprint_views, column, read_rrd, run_cli

# Every intermediate each variant must log: (stage, output entity, a component it has).
INTERMEDIATES = [
    ("global_motion", "cell_vectors", "vectors"),
    ("global_motion", "vector/dy", "scalars"),
    ("stabilization", "frame", "blob"),
    ("stabilization", "compensation/dx", "scalars"),
    ("stabilization", "cumulative_offset/dy", "scalars"),
    ("stabilization", "psnr", "scalars"),
    ("weather", "score/foggy", "scalars"),
    ("weather", "label", "text"),
    ("foreground", "mask", "blob"),
    ("foreground", "boxes", "half_sizes"),
    ("regions", "boxes", "half_sizes"),
    ("tracking", "boxes", "class_ids"),
    ("tracking", "curves", "strips"),
    ("lgmd", "layers/photoreceptor", "blob"),
    ("lgmd", "layers/excitation", "blob"),
    ("lgmd", "layers/inhibition", "blob"),
    ("lgmd", "layers/summation", "blob"),
    ("lgmd", "membrane_potential", "scalars"),
    ("lgmd", "threshold", "scalars"),
    ("detections", "boxes", "half_sizes"),
    ("detections", "tracks", "class_ids"),
    ("collision_warning", "level", "scalars"),
    ("collision_warning", "sigma_A", "scalars"),
    ("collision_warning", "max_behaviour", "scalars"),
    ("collision_warning", "events", "text"),
]


@pytest.fixture(scope="module")
def approach_rrd(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("stack") / "approach.rrd"
    drive = RECORDINGS / "synth_approach.mcap"
    result = run_cli("run", str(drive), "--variant", "original", "--variant", "improved", "-o", str(out))
    assert result.returncode == 0, result.stderr
    return out


@pytest.mark.parametrize("variant", ["original", "improved"])
def test_every_intermediate_is_logged(approach_rrd: Path, variant: str) -> None:
    frame = read_rrd(approach_rrd, f"/{variant}/**")
    stages = {name for name, _ in load_variant(variant).stages}
    for stage, output, component in INTERMEDIATES:
        if stage not in stages:  # the original has no stabilisation and no weather stage
            continue
        cells = column(frame, f"/{variant}/{stage}/{output}", component)
        assert len(cells) > 0, f"/{variant}/{stage}/{output}"
    levels = column(frame, f"/{variant}/collision_warning/level", "scalars").map(lambda v: v[0])
    assert set(levels) <= {0.0, 1.0, 2.0}
    thresholds = column(frame, f"/{variant}/lgmd/threshold", "scalars").map(lambda v: v[0])
    assert set(thresholds) == {0.78}
    if variant == "improved":  # the road plane's motion: the approach drive is straight at 20 m/s
        speeds = column(frame, f"/{variant}/foreground/road_speed", "scalars").map(lambda v: v[0])
        yaw_rates = column(frame, f"/{variant}/foreground/road_yaw_rate", "scalars").map(lambda v: v[0])
        assert np.median(speeds) == pytest.approx(20.0, rel=0.03)
        assert np.percentile(np.abs(yaw_rates), 90) < 0.5  # deg/s
        # The road moves on every frame (20 m/s over a textured road): it must cancel on all but
        # the first frames, whose span is too short for the bottom row to move 1 px.
        cancelled = column(frame, f"/{variant}/foreground/road_cancelled", "scalars").map(lambda v: v[0])
        assert np.mean(cancelled) >= 0.95, np.mean(cancelled)
        # ... and the eval's column reads the same share back from the .rrd.
        from replay.signals import read_run
        from replay.stacks.looming.scoring import stage_metrics

        share = stage_metrics(read_run(approach_rrd), variant)["road_cancelled_share"]
        assert share == pytest.approx(np.mean(cancelled))


def test_warning_text_line_when_the_state_changes(approach_rrd: Path) -> None:
    frame = read_rrd(approach_rrd, "/improved/collision_warning/**")
    events = column(frame, "/improved/collision_warning/events", "text").map(lambda v: v[0])
    assert events.iloc[0] == "safe"
    assert any(text.startswith("WARNING") for text in events)
    states = column(frame, "/improved/collision_warning/level", "scalars").map(lambda v: v[0])
    changes = [i for i in range(1, len(states)) if states.iloc[i] != states.iloc[i - 1]]
    assert len(events) == len(changes) + 1


def test_blueprint_puts_the_stacks_side_by_side(approach_rrd: Path) -> None:
    views = blueprint_views(approach_rrd)
    # The original has no stabilised frame: its targets are drawn over the camera image.
    assert "/original/tracking/boxes" in views["original: camera"]
    assert "/improved/tracking/boxes" in views["improved: stabilised + targets"]
    for variant in ("original", "improved"):
        assert f"{variant}: LGMD summation" in views
    assert set(views["LGMD membrane potential Y_lob and T_sp"]) >= {
        "/original/lgmd/membrane_potential",
        "/improved/lgmd/membrane_potential",
    }


# The configurations the acceptance asks for: (width, height, fps, camera height m). The variant's
# parameters were chosen on the first (the tuning split, seeds 0-2 of ``approach`` and seed 0 of the
# safe drives); the others, and seed 1 of the safe drives, were not looked at until they were set,
# except that the hold time T_seconds was raised from 0.1 to 0.2 s after single-frame false
# warnings on the shaky drive at 60 fps, 1280 px and 1.7 m.
DEFAULT_CONFIG = (640, 360, 30.0, 1.2)
OTHER_CONFIGS = [(1280, 720, 30.0, 1.2), (640, 360, 60.0, 1.2), (640, 360, 30.0, 1.7)]
# NHTSA's FCW confirmation test asks for the alert by a TTC of 2.0-2.4 s; the issue asks >= 1.5 s.
MIN_WARNING_TTC_S = 1.5
# Warnings above this TTC would come more than 3.5 s ahead: "early" in replay.scoring's terms.
MAX_WARNING_TTC_S = 3.5


def configured(name: str, seed: int, config: tuple[int, int, float, float], n_frames: int | None = None):
    """The scenario rendered at ``config`` (same world, same seed; the camera keeps its 60 deg FOV
    and pitch); approach drives end at their collision frame."""
    from dataclasses import replace

    from replay.synth.world import collision_frame

    width, height, fps, camera_height = config
    base = make_scenario(name, seed=seed)
    k = width / base.camera.width
    camera = replace(
        base.camera,
        width=width,
        height=height,
        fx=base.camera.fx * k,
        fy=base.camera.fy * k,
        cx=base.camera.cx * k,
        cy=base.camera.cy * k,
        mounting_height_m=camera_height,
    )
    scenario = replace(base, camera=camera, fps=fps, n_frames=10_000)
    hit = collision_frame(scenario)
    if n_frames is None:
        n_frames = hit + 1 if hit is not None else round(base.n_frames * fps / base.fps)
    return replace(scenario, n_frames=n_frames)


def warning_run(scenario, variant: str) -> dict:
    """Frames at warning level 2, the collision frame, the lead's true TTC at the first warning,
    and the global motion's error against the true shake per frame."""
    pipeline = Pipeline(load_variant(variant), scenario.camera)
    warned, motion_errors, speeds = [], [], []
    collision, first_ttc, previous_shake = None, None, None
    for synth in synthesize(scenario):
        truth = synth.ground_truth
        results = pipeline.process(Frame(synth.index, synth.timestamp_ns, synth.image, ground_truth=truth))
        collision = truth.collision_frame
        if results["collision_warning"].level == 2:
            if not warned:
                ttcs = [o.ttc_s for o in truth.objects if o.lane == 0 and o.ttc_s is not None]
                first_ttc = min(ttcs) if ttcs else None
            warned.append(synth.index)
        shake = truth.shake_offset
        if previous_shake is not None:
            vector = results["global_motion"].vector
            motion_errors.append(
                max(
                    abs(vector[0] - (shake[0] - previous_shake[0])),
                    abs(vector[1] - (shake[1] - previous_shake[1])),
                )
            )
        previous_shake = shake
        foreground = results.get("foreground")
        speeds.append(foreground.road_speed_mps if foreground is not None else None)
    return {
        "warned": warned,
        "collision": collision,
        "first_ttc": first_ttc,
        "fps": scenario.fps,
        "motion_errors": np.array(motion_errors),
        "road_speeds": speeds,
    }


_APPROACH_RUNS: dict[int, dict] = {}


def approach_run(seed: int) -> dict:
    """The improved variant on ``approach`` at the default configuration, run once per session."""
    if seed not in _APPROACH_RUNS:
        _APPROACH_RUNS[seed] = warning_run(configured("approach", seed, DEFAULT_CONFIG), "improved")
    return _APPROACH_RUNS[seed]


def warning_frames(scenario_name: str, seed: int, variant: str) -> tuple[list[int], int | None, float]:
    """Frames at warning level 2, the drive's true collision frame, and its frame rate."""
    run = warning_run(make_scenario(scenario_name, seed=seed), variant)
    return run["warned"], run["collision"], run["fps"]


def assert_early_warning(run: dict, label: str) -> None:
    collision = run["collision"]
    assert collision is not None
    before = [f for f in run["warned"] if f < collision]
    assert before, f"{label}: no warning before collision frame {collision}"
    lead = (collision - before[0]) / run["fps"]
    # A driver needs the alert to last: the share of frames from the first warning to the impact
    # that warn.
    on = len(before) / (collision - before[0])
    print(f"{label}: first warning at true TTC {run['first_ttc']:.2f} s, lead time {lead:.2f} s, on {on:.0%}")
    assert MIN_WARNING_TTC_S <= run["first_ttc"] <= MAX_WARNING_TTC_S, label
    assert on >= 0.9, label


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_improved_warns_early_on_every_approach(seed: int) -> None:
    """The first warning comes at a true TTC of 1.5-3.5 s (tuning split: these drives)."""
    assert_early_warning(approach_run(seed), f"seed {seed}")


@pytest.mark.parametrize("config", OTHER_CONFIGS, ids=["1280x720", "60fps", "camera1.7m"])
def test_improved_warns_early_at_other_resolutions_rates_and_heights(config: tuple) -> None:
    """The same at 1280x720, at 60 fps and with the camera at 1.7 m (held out): the thresholds are
    in seconds, metres and fractions of the image, so nothing was retuned for these."""
    run = warning_run(configured("approach", 1, config), "improved")
    assert_early_warning(run, f"approach seed 1 at {config}")


def test_global_motion_within_a_pixel_of_the_shake_up_to_the_collision() -> None:
    """Approach drives (no shake: the true motion is 0) to the collision frame, where the lead car
    fills the view in the last frames; the improved variant leaves out the cells of the tracked
    targets and reports no motion rather than two cells' chance agreement."""
    for seed in (0, 1, 2):
        errors = approach_run(seed)["motion_errors"]
        print(f"approach seed {seed}: global motion error max {errors.max():.2f} px")
        assert errors.max() <= 1.0


@pytest.mark.parametrize(
    ("scenario", "expected_speed"), [("foggy", 18.0), ("rear_view", -20.0), ("shaky", 15.0)]
)
def test_road_speed_from_the_road_plane(scenario: str, expected_speed: float) -> None:
    """The road's advance that cancels it, as a speed: within 3 % of the true ego speed on most
    frames (negative for a rear camera, which moves away from what it sees)."""
    speeds = np.array(
        [s for s in warning_run(make_scenario(scenario, seed=1), "improved")["road_speeds"][1:]]
    )
    errors = np.abs(speeds.astype(float) / expected_speed - 1.0)
    print(
        f"{scenario}: road speed median {np.median(speeds):.2f} m/s, "
        f"90th pct error {np.percentile(errors, 90):.3f}"
    )
    assert np.median(errors) < 0.03
    assert np.percentile(errors, 90) < 0.05


@pytest.mark.parametrize(
    "scenario", ["receding", "overtaking", "shaky", "cut_in", "rear_view", "foggy", "stop_and_go", "cut_out"]
)
@pytest.mark.parametrize("seed", [0, 1])
def test_improved_stays_silent_on_safe_drives(scenario: str, seed: int) -> None:
    warned, collision, _ = warning_frames(scenario, seed, "improved")
    assert collision is None
    assert warned == [], f"false alarm frames {warned}"


# Issue 31's safe drives, rendered after the variants were set (held out): stop-and-go close behind
# a truck (true TTC over 5 s), a cut-out showing a slower car far ahead (over 12 s), and highway
# traffic at a steady gap with cars passing on both sides.
NEW_SAFE_DRIVES = ["stop_and_go", "cut_out", "highway_traffic"]


@pytest.mark.parametrize("seed", [0, 1])
@pytest.mark.parametrize("variant", ["improved", "improved_ttc"])
def test_highway_traffic_at_a_steady_gap_stays_silent(
    variant: str, seed: int, request: pytest.FixtureRequest
) -> None:
    """The lead car 22-28 m ahead at the ego's speed while a car is passed on the right and another
    overtakes on the left, both 4-5 m from the camera. improved's motion rule warns on seed 1
    (31 frames: the lead's foreground box grows as the passing cars' bands join it); the one TTC
    per threat of improved_ttc reads no closing."""
    if variant == "improved" and seed == 1:
        request.applymarker(pytest.mark.xfail(strict=True, reason="improved false-alarms here (issue 31)"))
    warned, collision, _ = warning_frames("highway_traffic", seed, variant)
    assert collision is None
    assert warned == [], f"false alarm frames {warned}"


@pytest.mark.parametrize("variant", ["improved", "improved_ttc"])
@pytest.mark.parametrize("scenario", ["dusk", "glare"])
def test_dusk_and_a_low_sun_stay_silent(scenario: str, variant: str) -> None:
    """Following at a steady gap at dusk (a third of daylight's exposure, twice the sensor noise)
    and into a low sun flickering through trees (replay/synth/lighting.py; rendered after the
    variants were set)."""
    warned, collision, _ = warning_frames(scenario, 0, variant)
    assert collision is None
    assert warned == [], f"false alarm frames {warned}"


@pytest.mark.parametrize("variant", ["improved", "improved_ttc"])
@pytest.mark.parametrize("lighting", ["dusk", "glare"])
def test_the_approach_warns_early_at_dusk_and_into_a_low_sun(
    lighting: str, variant: str, request: pytest.FixtureRequest
) -> None:
    """The same light over the approach (seed 1): the warning still comes at a true TTC of
    1.5-3.5 s. At dusk improved_ttc warns at 0.94 s: FastestDet loses the car for 0.5 s from a
    TTC of 1.8 s, its new track needs 0.43 s for scale readings, and the bands' bottoms read 0.3 s
    slow; improved's motion rule sees the band and warns at 2.5 s."""
    from dataclasses import replace

    if variant == "improved_ttc" and lighting == "dusk":
        request.applymarker(
            pytest.mark.xfail(strict=True, reason="improved_ttc warns late at dusk (issue 31)")
        )
    scenario = configured("approach", 1, DEFAULT_CONFIG)
    scenario = replace(
        scenario, lighting=lighting, noise_sigma=4.0 if lighting == "dusk" else scenario.noise_sigma
    )
    assert_early_warning(warning_run(scenario, variant), f"{variant}, approach seed 1, {lighting}")


@pytest.mark.parametrize("scenario", ["shaky", "cut_in", *NEW_SAFE_DRIVES[:2]])
def test_improved_ttc_stays_silent_on_safe_drives(scenario: str) -> None:
    warned, collision, _ = warning_frames(scenario, 1, "improved_ttc")
    assert collision is None
    assert warned == [], f"false alarm frames {warned}"


@pytest.mark.parametrize(
    "config", [DEFAULT_CONFIG, *OTHER_CONFIGS], ids=["640x360", "1280x720", "60fps", "camera1.7m"]
)
def test_improved_ttc_warns_early_at_every_resolution_rate_and_height(config: tuple) -> None:
    """improved_ttc's first warning at a true TTC of 1.5-3.5 s (measured 1.8-2.2 s) on the approach
    (seed 1) at 640x360 and 1280x720, 30 and 60 fps, the camera at 1.2 and 1.7 m."""
    run = warning_run(configured("approach", 1, config), "improved_ttc")
    assert_early_warning(run, f"improved_ttc, approach seed 1 at {config}")


CURVES = [
    (0, None, DEFAULT_CONFIG),
    (1, None, DEFAULT_CONFIG),
    (3, -1 / 200, DEFAULT_CONFIG),
    (2, None, OTHER_CONFIGS[2]),
]


@pytest.mark.parametrize(
    ("seed", "curvature", "config"), CURVES, ids=["right", "right-seed1", "left", "right-camera1.7m"]
)
def test_improved_stays_silent_on_curves(seed: int, curvature: float | None, config: tuple) -> None:
    """On a curve the camera turns and the road's markings slide sideways; the road-plane warp
    turns with it (``max_yaw_rate_rps``, stages/looming/road.py). Before, these drives warned on
    88-134 of their 150 frames: the rendered curves of 220-280 m radius at 18 m/s, a left one of
    200 m, and the camera at 1.7 m (held out: found on seeds 0-2 at 1.2 m)."""
    from dataclasses import replace

    scenario = configured("curved", seed, config, n_frames=150)
    if curvature is not None:
        scenario = replace(scenario, curvature=curvature)
    run = warning_run(scenario, "improved")
    assert run["collision"] is None
    assert run["warned"] == [], f"false alarm frames {run['warned']}"


def test_an_oncoming_vehicle_on_a_curve_is_judged_by_its_point_of_impact(tmp_path: Path) -> None:
    """A truck in the next lane comes towards the ego vehicle on a 150-220 m curve and passes
    beside it (rendered after ``path_centre`` was chosen on the real nc07 clip: held out). On the
    curve it crosses the straight-ahead corridor, which warns on every seed (6 of 6, 217 frames);
    centred on its point of impact too, the corridor warns on 2 (53 frames: a left curve where the
    truck's box merges with the lead car's, and a truck so close that it covers the road the turn
    is measured on)."""
    text = (BUNDLED / "improved.toml").read_text()
    image_centred = tmp_path / "image_centred.toml"
    image_centred.write_text(
        text.replace('name = "improved"', 'name = "image_centred"').replace(
            'path_centre = "both"', 'path_centre = "image"'
        )
    )
    warned = {"improved": [], "image_centred": []}
    for seed in range(6):
        scenario = make_scenario("oncoming", seed=seed)
        for name, variant in (("improved", "improved"), ("image_centred", str(image_centred))):
            run = warning_run(scenario, variant)
            assert run["collision"] is None
            warned[name].append(len(run["warned"]))
    print(f"oncoming seeds 0-5, warning frames: {warned}")
    assert sum(n > 0 for n in warned["image_centred"]) == 6
    assert sum(n > 0 for n in warned["improved"]) <= 3
    assert sum(warned["improved"]) <= 0.5 * sum(warned["image_centred"])


# The road-plane foreground sees a vehicle by the band its own motion along the road uncovers; a
# vehicle stopped ahead moves with the road, and its edges move under the 3x3 erosion until ~0.4 s
# before the collision (the first warnings came at a TTC of 0.33-0.43 s, lead stopped or at 4 m/s,
# seeds 0-2). The detector's targets, judged by their image's scale change (the "scale" rule), see
# it from 100 m. Chosen on seeds 0-2 at 640x360, 30 fps, 1.2 m (the lead stopped, at 4, 8 and 12
# m/s); the other rows are held out.
STOPPED_LEAD_CASES = [
    ("640x360", 0, 0.0),
    ("640x360", 2, 4.0),
    ("1280x720", 1, 0.0),
    ("60fps", 0, 8.0),
    ("1.7m", 1, 0.0),
]
STOPPED_LEAD_CONFIGS = {
    "640x360": DEFAULT_CONFIG,
    "1280x720": (1280, 720, 30.0, 1.2),
    "60fps": (640, 360, 60.0, 1.2),
    "1.7m": (640, 360, 30.0, 1.7),
}


@pytest.mark.parametrize(("config", "seed", "lead_speed"), STOPPED_LEAD_CASES)
def test_improved_warns_early_on_a_stopped_or_slow_lead_vehicle(
    config: str, seed: int, lead_speed: float
) -> None:
    """NHTSA's first FCW confirmation test: a lead vehicle stopped ahead of a car at 45 mph
    (20 m/s), the alert by a TTC of 2.0-2.4 s. Here the ego drives at 20 m/s towards a car stopped
    (or slow) 5 s ahead; the first warning must come at a true TTC >= 1.5 s (the issue's bound)
    and not before 3.5 s (the eval's window: earlier counts as an early alarm)."""
    from dataclasses import replace

    scenario = configured("approach", seed, STOPPED_LEAD_CONFIGS[config])
    closing = 20.0 - lead_speed
    lead = replace(scenario.vehicles[0], rel_speed_mps=-closing, gap_m=5.0 * closing)
    frames = int(5.0 * scenario.fps) + 1
    run = warning_run(replace(scenario, vehicles=(lead, *scenario.vehicles[1:]), n_frames=frames), "improved")
    assert run["first_ttc"] is not None
    assert MIN_WARNING_TTC_S <= run["first_ttc"] <= 3.5, run["first_ttc"]


@pytest.mark.parametrize(("seed", "curvature"), [(1, 1 / 250), (2, -1 / 250)], ids=["right", "left"])
def test_improved_warns_early_on_a_curve(seed: int, curvature: float) -> None:
    """An approach on a 250 m curve either way: the first warning at a true TTC of 1.5-3.5 s, as on
    the straight (2.27 and 2.41 s; without the turn 2.70 and 3.08 s, from the road's markings)."""
    from dataclasses import replace

    run = warning_run(replace(configured("approach", seed, DEFAULT_CONFIG), curvature=curvature), "improved")
    assert_early_warning(run, f"approach seed {seed} on a curve of {curvature:.4f} 1/m")


@pytest.mark.parametrize(
    ("seed", "config"), [(4, DEFAULT_CONFIG), (1, OTHER_CONFIGS[1])], ids=["seed4", "seed1-60fps"]
)
def test_in_fog_the_weather_equalises_the_foreground_and_the_warning_comes_in_time(
    seed: int, config: tuple
) -> None:
    """The weather stage's label adapts the foreground: in fog both frames are contrast-equalised.
    Held out (chosen on seeds 0-2 at 30 fps), the first warning comes at a true TTC of at least
    2.0 s, NHTSA's FCW test's lower end (without the equalisation: 1.88 s on seed 4, 1.87 s on
    seed 1 at 60 fps)."""
    from dataclasses import replace

    scenario = replace(configured("approach", seed, config), weather="foggy")
    pipeline = Pipeline(load_variant("improved"), scenario.camera)
    first_ttc, equalized = None, []
    for synth in synthesize(scenario):
        results = pipeline.process(Frame(synth.index, synth.timestamp_ns, synth.image))
        equalized.append(results["foreground"].equalized)
        if first_ttc is None and results["collision_warning"].level == 2:
            ttcs = [o.ttc_s for o in synth.ground_truth.objects if o.lane == 0 and o.ttc_s is not None]
            first_ttc = min(ttcs)
    print(f"approach seed {seed} at {config} in fog: first warning at true TTC {first_ttc:.2f} s")
    assert np.mean(equalized[round(scenario.fps) :]) > 0.95  # after the first second's weather
    assert first_ttc is not None and 2.0 <= first_ttc <= MAX_WARNING_TTC_S


@pytest.mark.parametrize("weather", ["overcast", "foggy"])
def test_improved_stays_silent_on_the_shaky_drive_in_dull_light(weather: str) -> None:
    """Less contrast, so the shake's pitch swings the road's advance search off for frames in a
    row (per frame: 0.4-3 m/s on six frames of 15): the median speed over 0.5 s still cancels the
    road, and its markings do not grow into a warning (31 and 32 frames without the median)."""
    from dataclasses import replace

    run = warning_run(replace(make_scenario("shaky", seed=0), weather=weather), "improved")
    speeds = np.array(run["road_speeds"][1:], dtype=float)
    errors = np.abs(speeds / 15.0 - 1.0)
    print(f"shaky in {weather}: road speed 90th pct error {np.percentile(errors, 90):.3f}")
    assert run["warned"] == [], f"false alarm frames {run['warned']}"
    assert np.percentile(errors, 90) < 0.05


@pytest.mark.parametrize("config", OTHER_CONFIGS, ids=["1280x720", "60fps", "camera1.7m"])
@pytest.mark.parametrize("scenario", ["shaky", "cut_in", "rear_view"])
def test_improved_stays_silent_at_other_resolutions_rates_and_heights(scenario: str, config: tuple) -> None:
    # The first 3 s at 1280x720 and 4 s at 60 fps (the slowest to render and run), all otherwise;
    # the whole drives run at the default configuration above.
    n_frames = {1280: 90}.get(config[0], 240 if config[2] == 60.0 else None)
    run = warning_run(configured(scenario, 0, config, n_frames=n_frames), "improved")
    assert run["collision"] is None
    assert run["warned"] == [], f"false alarm frames {run['warned']}"


def test_original_is_the_papers_baseline() -> None:
    """The original warns on the network's output alone: every warning frame ends T frames in a
    row of whole-field LGMD spikes (Y_lob >= T_sp), whatever the targets do. On the approach
    drives that comes in the last half second (the paper's baseline warns late); recorded here."""
    variant = load_variant("original")
    params = dict(variant.stages)
    assert params["collision_warning"]["rules"] == ["field"]
    assert "stabilization" not in params and "weather" not in params
    scenario = configured("approach", 0, DEFAULT_CONFIG)
    pipeline = Pipeline(variant, scenario.camera)
    spikes, warned = [], []
    for synth in synthesize(scenario):
        results = pipeline.process(Frame(synth.index, synth.timestamp_ns, synth.image))
        spikes.append(results["lgmd"].spike)
        if results["collision_warning"].level == 2:
            warned.append(synth.index)
    T = params["collision_warning"]["T"]
    assert warned
    for frame in warned:
        assert all(spikes[frame - T + 1 : frame + 1]), frame
    print(
        f"original on approach seed 0: lead time {(scenario.n_frames - 1 - warned[0]) / scenario.fps:.2f} s"
    )


def test_original_vs_improved_on_shaky_drives() -> None:
    """The paper reports false alarms of the original stack on shaky drives. On our shaky drives
    (mild: the bundled shake; heavy: 5 px shift + 0.012 rad pitch at 5 Hz) neither stack raises
    the warning: the reference network's feed-forward inhibition already suppresses whole-field
    shake on the original's raw frames (its LGMD spikes a few times, never N_ts in a row). The
    numbers are printed for the record; the improved stack must stay silent."""
    from dataclasses import replace

    counts = {}
    for label, shake_overrides in (
        ("mild", {}),
        (
            "heavy",
            {"shift_amplitude_px": (5.0, 5.0), "pitch_amplitude_rad": 0.012, "shift_frequency_hz": 5.0},
        ),
    ):
        base = make_scenario("shaky", seed=0)
        scenario = replace(base, shake=replace(base.shake, **shake_overrides))
        pipelines = {v: Pipeline(load_variant(v), scenario.camera) for v in ("original", "improved")}
        warnings = dict.fromkeys(pipelines, 0)
        spikes = dict.fromkeys(pipelines, 0)
        for synth in synthesize(scenario):
            frame = Frame(synth.index, synth.timestamp_ns, synth.image, ground_truth=synth.ground_truth)
            for name, pipeline in pipelines.items():
                results = pipeline.process(frame)
                warnings[name] += results["collision_warning"].level == 2
                spikes[name] += results["lgmd"].spike
        counts[label] = (warnings, spikes)
        print(f"shaky ({label}): warning frames {warnings}, LGMD spikes {spikes}")
    assert counts["mild"][0]["improved"] == 0 and counts["heavy"][0]["improved"] == 0


def test_a_stabiliser_reset_does_not_turn_the_frame_into_foreground() -> None:
    """Each reset (|M| >= T1) moves the stabilised frame by the whole offset; the foreground moves
    the frames it keeps by the same jump. On the shaky drive with T1 = 4 px (13 resets), the
    foreground of the reset frames and the 0.2 s after them is no larger than the other frames'
    90th percentile (without the move: 0.036 on the reset frames and 0.043 in the 0.2 s after them,
    against a median of 0.008 on the others)."""
    from replay.overrides import apply_settings, parse_setting

    scenario = make_scenario("shaky", seed=0)
    variant = apply_settings([load_variant("improved")], [parse_setting("stabilization.T1=4")])[0]
    pipeline = Pipeline(variant, scenario.camera)
    covered, resets = [], []
    for synth in synthesize(scenario):
        results = pipeline.process(Frame(synth.index, synth.timestamp_ns, synth.image))
        covered.append(float(results["foreground"].mask.mean()))
        if results["stabilization"].reset:
            resets.append(synth.index)
    covered_arr = np.array(covered)
    after = sorted({i + k for i in resets for k in range(7) if i + k < len(covered)})
    others = np.delete(covered_arr, after)
    print(
        f"{len(resets)} resets: foreground {covered_arr[resets].mean():.3f} on them, "
        f"{covered_arr[after].mean():.3f} up to 0.2 s after, others median {np.median(others):.3f}"
    )
    assert len(resets) >= 5
    assert covered_arr[after].mean() <= np.percentile(others, 90)
