"""Named scenarios: factories ``(seed, n_frames) -> Scenario``, randomised in small ways by the seed."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import numpy as np

from replay.synth.spec import LaneChange, Scenario, ShakeSpec, SpeedChange, VehicleSpec, default_camera
from replay.synth.world import collision_frame
from stages.camera import CameraModel

# A rear-view fisheye (OpenCV fisheye model): 140 deg across the image width, ~160 deg diagonal.
REAR_FISHEYE_K = (0.05, -0.01, 0.0, 0.0)
REAR_FISHEYE_HFOV_DEG = 140.0

_CAR_COLOURS = (
    (40, 40, 170),  # red
    (150, 80, 30),  # blue
    (195, 195, 200),  # silver
    (38, 38, 40),  # black
    (232, 232, 234),  # white
    (60, 110, 60),  # green
    (30, 150, 215),  # yellow-orange
    (110, 110, 112),  # grey
)
_TRUCK_COLOURS = ((225, 225, 228), (200, 205, 210), (60, 60, 150), (140, 90, 40))


def car(rng: np.random.Generator, track_id: int, **fields: object) -> VehicleSpec:
    """A car with a seeded colour and size; ``fields`` set the rest of the VehicleSpec."""
    colour = np.asarray(_CAR_COLOURS[int(rng.integers(len(_CAR_COLOURS)))]) * rng.uniform(0.9, 1.08)
    size = (rng.uniform(1.75, 1.9), rng.uniform(1.42, 1.6), rng.uniform(4.2, 4.8))
    return VehicleSpec(
        track_id=track_id,
        label="car",
        size_m=tuple(float(x) for x in size),  # type: ignore[arg-type]
        colour_bgr=tuple(int(c) for c in np.clip(colour, 0, 255)),  # type: ignore[arg-type]
        **fields,  # type: ignore[arg-type]
    )


def truck(rng: np.random.Generator, track_id: int, **fields: object) -> VehicleSpec:
    """A box truck with a seeded colour and size."""
    colour = np.asarray(_TRUCK_COLOURS[int(rng.integers(len(_TRUCK_COLOURS)))]) * rng.uniform(0.92, 1.05)
    size = (2.5, rng.uniform(3.3, 3.8), rng.uniform(8.5, 11.0))
    return VehicleSpec(
        track_id=track_id,
        label="truck",
        size_m=tuple(float(x) for x in size),  # type: ignore[arg-type]
        colour_bgr=tuple(int(c) for c in np.clip(colour, 0, 255)),  # type: ignore[arg-type]
        **fields,  # type: ignore[arg-type]
    )


def _frames(n_frames: int | None, default: int) -> int:
    return default if n_frames is None else n_frames


def _until_collision(scenario: Scenario, n_frames: int | None) -> Scenario:
    """``scenario`` with ``n_frames``, or by default up to its collision frame (300 without one)."""
    if n_frames is None:
        hit = collision_frame(scenario)
        n_frames = 300 if hit is None else hit + 1
    return replace(scenario, n_frames=n_frames)


def approach(seed: int, n_frames: int | None) -> Scenario:
    """Lead car in the ego lane closing at a constant speed; by default the drive ends at the collision."""
    rng = np.random.default_rng(seed)
    lead = car(rng, 1, gap_m=float(rng.uniform(37.0, 43.0)), rel_speed_mps=-float(rng.uniform(7.0, 9.0)))
    other = car(rng, 2, gap_m=float(rng.uniform(50.0, 65.0)), rel_speed_mps=1.0, lateral_m=-3.5)
    scenario = Scenario("approach", seed=seed, n_frames=10_000, ego_speed_mps=20.0, vehicles=(lead, other))
    return _until_collision(scenario, n_frames)


def stopped_lead(seed: int, n_frames: int | None) -> Scenario:
    """NHTSA's first FCW confirmation test: a car stopped in the ego lane 100 m (5 s) ahead of the
    ego at 20 m/s; a car in the left lane. By default the drive ends at the collision."""
    scenario = approach(seed, None)
    lead = replace(scenario.vehicles[0], rel_speed_mps=-20.0, gap_m=100.0)
    scenario = replace(
        scenario, name="stopped_lead", vehicles=(lead, *scenario.vehicles[1:]), n_frames=10_000
    )
    return _until_collision(scenario, n_frames)


def receding(seed: int, n_frames: int | None) -> Scenario:
    """Lead car pulling away; a truck in the right lane slowly closing."""
    rng = np.random.default_rng(seed)
    lead = car(rng, 1, gap_m=float(rng.uniform(10.0, 14.0)), rel_speed_mps=float(rng.uniform(2.5, 3.5)))
    slow = truck(rng, 2, gap_m=float(rng.uniform(38.0, 48.0)), rel_speed_mps=-1.5, lateral_m=3.5)
    return Scenario(
        "receding", seed=seed, n_frames=_frames(n_frames, 150), ego_speed_mps=22.0, vehicles=(lead, slow)
    )


def cut_in(seed: int, n_frames: int | None) -> Scenario:
    """A car from the right lane cuts in ahead at a safe, growing gap; a lead car farther ahead."""
    rng = np.random.default_rng(seed)
    start = float(rng.uniform(0.8, 1.4))
    cutter = car(
        rng,
        1,
        gap_m=float(rng.uniform(13.0, 16.0)),
        rel_speed_mps=float(rng.uniform(0.5, 1.0)),
        lateral_m=3.5,
        lane_change=LaneChange(start_s=start, duration_s=float(rng.uniform(2.2, 2.8)), target_lateral_m=0.0),
    )
    lead = car(rng, 2, gap_m=float(rng.uniform(42.0, 50.0)), rel_speed_mps=0.5)
    return Scenario(
        "cut_in", seed=seed, n_frames=_frames(n_frames, 150), ego_speed_mps=20.0, vehicles=(cutter, lead)
    )


def overtaking(seed: int, n_frames: int | None) -> Scenario:
    """A car in the left lane comes from behind the camera, passes and pulls ahead."""
    rng = np.random.default_rng(seed)
    passer = car(
        rng,
        1,
        gap_m=-float(rng.uniform(10.0, 13.0)),
        rel_speed_mps=float(rng.uniform(4.5, 5.5)),
        lateral_m=-3.5,
    )
    lead = car(rng, 2, gap_m=float(rng.uniform(28.0, 34.0)), rel_speed_mps=0.0)
    return Scenario(
        "overtaking", seed=seed, n_frames=_frames(n_frames, 180), ego_speed_mps=22.0, vehicles=(passer, lead)
    )


def shaky(seed: int, n_frames: int | None) -> Scenario:
    """Safe following at a constant gap with camera shake."""
    rng = np.random.default_rng(seed)
    lead = car(rng, 1, gap_m=float(rng.uniform(18.0, 22.0)), rel_speed_mps=0.0)
    shake = ShakeSpec(
        shift_amplitude_px=(float(rng.uniform(1.0, 2.0)), float(rng.uniform(1.5, 2.5))),
        shift_frequency_hz=float(rng.uniform(1.8, 2.4)),
        pitch_amplitude_rad=float(rng.uniform(0.003, 0.005)),
        pitch_frequency_hz=float(rng.uniform(1.1, 1.5)),
        jitter_px=0.4,
    )
    return Scenario(
        "shaky", seed=seed, n_frames=_frames(n_frames, 150), ego_speed_mps=15.0, vehicles=(lead,), shake=shake
    )


def foggy(seed: int, n_frames: int | None) -> Scenario:
    """Safe following in fog, a truck slowly closing in the right lane."""
    rng = np.random.default_rng(seed)
    lead = car(rng, 1, gap_m=float(rng.uniform(22.0, 28.0)), rel_speed_mps=0.0)
    slow = truck(rng, 2, gap_m=float(rng.uniform(40.0, 50.0)), rel_speed_mps=-1.0, lateral_m=3.5)
    return Scenario(
        "foggy",
        seed=seed,
        n_frames=_frames(n_frames, 150),
        ego_speed_mps=18.0,
        vehicles=(lead, slow),
        weather="foggy",
    )


def rear_view(seed: int, n_frames: int | None) -> Scenario:
    """Rear camera: cars in both adjacent lanes come up from behind and pass; one follows at a safe gap."""
    rng = np.random.default_rng(seed)
    camera = replace(default_camera(), facing="rear")
    left = car(
        rng,
        1,
        gap_m=float(rng.uniform(26.0, 32.0)),
        rel_speed_mps=-float(rng.uniform(5.5, 6.5)),
        lateral_m=-3.5,
    )
    right = car(
        rng,
        2,
        gap_m=float(rng.uniform(44.0, 52.0)),
        rel_speed_mps=-float(rng.uniform(7.0, 8.5)),
        lateral_m=3.5,
    )
    follower = car(rng, 3, gap_m=float(rng.uniform(14.0, 18.0)), rel_speed_mps=0.0)
    return Scenario(
        "rear_view",
        seed=seed,
        n_frames=_frames(n_frames, 210),
        camera=camera,
        ego_speed_mps=20.0,
        vehicles=(left, right, follower),
    )


def curved(seed: int, n_frames: int | None) -> Scenario:
    """A right-hand curve with a lead car slowly closing and a car in the left lane."""
    rng = np.random.default_rng(seed)
    curvature = float(rng.uniform(1 / 280, 1 / 220))
    lead = car(rng, 1, gap_m=float(rng.uniform(20.0, 24.0)), rel_speed_mps=-0.3)
    other = car(rng, 2, gap_m=float(rng.uniform(35.0, 45.0)), rel_speed_mps=1.0, lateral_m=-3.5)
    return Scenario(
        "curved",
        seed=seed,
        n_frames=_frames(n_frames, 150),
        curvature=curvature,
        ego_speed_mps=18.0,
        vehicles=(lead, other),
    )


def dots(seed: int, n_frames: int | None) -> Scenario:
    """A US highway whose lane lines are raised pavement markers (Botts' dots, no paint) between
    solid edge lines, 12 ft (3.66 m) lanes, a gentle curve by the seed, traffic ahead: the lane
    stage's case of markings that are not paint stripes."""
    rng = np.random.default_rng(seed)
    curvature = float(rng.choice([-1.0, 0.0, 1.0]) * rng.uniform(1 / 1500, 1 / 800))
    lead = car(rng, 1, gap_m=float(rng.uniform(35.0, 45.0)), rel_speed_mps=float(rng.uniform(-0.3, 0.3)))
    other = car(
        rng,
        2,
        gap_m=float(rng.uniform(20.0, 30.0)),
        rel_speed_mps=float(rng.uniform(0.5, 1.5)),
        lateral_m=3.66,
    )
    return Scenario(
        "dots",
        seed=seed,
        n_frames=_frames(n_frames, 150),
        curvature=curvature,
        lane_width_m=3.66,
        marking_styles=("solid", "dots", "dots", "solid"),
        ego_speed_mps=float(rng.uniform(24.0, 30.0)),
        vehicles=(lead, other),
    )


def oncoming(seed: int, n_frames: int | None) -> Scenario:
    """A car in the next lane to the left comes towards the ego vehicle on a curve and passes
    beside it; a lead car keeps its gap ahead. Safe: on the curve the oncoming car crosses the
    camera's straight-ahead view (the real nc07 clip's van)."""
    rng = np.random.default_rng(seed)
    curvature = float(rng.choice([-1.0, 1.0]) * rng.uniform(1 / 220, 1 / 150))
    ego_speed = float(rng.uniform(12.0, 16.0))
    van = truck(
        rng,
        1,
        gap_m=float(rng.uniform(75.0, 90.0)),
        rel_speed_mps=-(ego_speed + float(rng.uniform(10.0, 14.0))),
        lateral_m=-3.5,
    )
    lead = car(rng, 2, gap_m=float(rng.uniform(30.0, 40.0)), rel_speed_mps=0.3)
    return Scenario(
        "oncoming",
        seed=seed,
        n_frames=_frames(n_frames, 120),
        curvature=curvature,
        ego_speed_mps=ego_speed,
        vehicles=(van, lead),
    )


def rear_fisheye_camera(rng: np.random.Generator) -> CameraModel:
    """640x360 rear fisheye about 1 m up, pitched down ~0.3 rad as rear cameras are (seeded mounting)."""
    k = REAR_FISHEYE_K
    theta = math.radians(REAR_FISHEYE_HFOV_DEG / 2.0)
    theta_d = theta * (1.0 + sum(kk * theta ** (2 * (i + 1)) for i, kk in enumerate(k)))
    f = 320.0 / theta_d  # the image edge (half a pixel beyond the last centre) at half the FOV
    return CameraModel(
        640,
        360,
        f,
        f,
        319.5,
        179.5,
        distortion_model="fisheye",
        distortion=k,
        mounting_height_m=float(rng.uniform(0.95, 1.05)),
        pitch_rad=float(rng.uniform(0.27, 0.33)),
        facing="rear",
    )


def _bsd_traffic(rng: np.random.Generator) -> tuple[VehicleSpec, ...]:
    """Overtakers from behind in both adjacent lanes, a slower one later, a small car far behind."""
    left = car(
        rng,
        1,
        gap_m=float(rng.uniform(38.0, 46.0)),
        rel_speed_mps=-float(rng.uniform(6.5, 8.0)),
        lateral_m=-3.5,
    )
    right = car(
        rng,
        2,
        gap_m=float(rng.uniform(50.0, 58.0)),
        rel_speed_mps=-float(rng.uniform(7.0, 8.0)),
        lateral_m=3.5,
    )
    later = car(
        rng,
        3,
        gap_m=float(rng.uniform(58.0, 66.0)),
        rel_speed_mps=-float(rng.uniform(3.0, 4.0)),
        lateral_m=-3.5,
    )
    far = car(rng, 4, gap_m=float(rng.uniform(72.0, 85.0)), rel_speed_mps=float(rng.uniform(-0.3, 0.5)))
    return (left, right, later, far)


def _bsd(name: str, seed: int, n_frames: int | None, **fields: object) -> Scenario:
    """A blind-spot drive: rear fisheye in the middle of three lanes, road bumps, the rear bumper in view."""
    rng = np.random.default_rng(seed)
    camera = rear_fisheye_camera(rng)
    bumps = ShakeSpec.bumps(float(rng.uniform(0.012, 0.018)), float(rng.uniform(1.2, 1.8)))
    base = Scenario(
        name,
        seed=seed,
        n_frames=_frames(n_frames, 240),
        camera=camera,
        ego_speed_mps=25.0,
        vehicles=_bsd_traffic(rng),
        shake=bumps,
        hood_fraction=0.06,
        lane_truth_near_m=1.0,
    )
    return replace(base, **fields)  # type: ignore[arg-type]


def bsd_highway(seed: int, n_frames: int | None) -> Scenario:
    """Rear fisheye on a straight highway: cars overtake in both adjacent lanes, one small car far behind."""
    return _bsd("bsd_highway", seed, n_frames)


def bsd_curve(seed: int, n_frames: int | None) -> Scenario:
    """As bsd_highway on a curve of 300-500 m radius, to the left or right by the seed."""
    rng = np.random.default_rng([seed, 1])  # its own stream: the traffic stays that of bsd_highway
    curvature = float(rng.choice([-1.0, 1.0]) * rng.uniform(1 / 500, 1 / 300))
    return _bsd("bsd_curve", seed, n_frames, curvature=curvature)


def bsd_lane_change(seed: int, n_frames: int | None) -> Scenario:
    """The ego vehicle moves into the left lane while a car closes in that lane from behind.

    The lane-change assist case: the closing car is ~17 m behind and ~4 s away when the ego vehicle
    crosses the line; the drive ends with it a few metres behind, in the ego vehicle's new lane.
    """
    rng = np.random.default_rng(seed)
    camera = rear_fisheye_camera(rng)
    manoeuvre = LaneChange(
        start_s=float(rng.uniform(0.8, 1.2)), duration_s=float(rng.uniform(2.8, 3.2)), target_lateral_m=-3.5
    )
    closing = car(
        rng,
        1,
        gap_m=float(rng.uniform(26.0, 30.0)),
        rel_speed_mps=-float(rng.uniform(4.0, 4.5)),
        lateral_m=-3.5,
    )
    right = car(
        rng,
        2,
        gap_m=float(rng.uniform(16.0, 22.0)),
        rel_speed_mps=-float(rng.uniform(0.5, 1.5)),
        lateral_m=3.5,
    )
    far = car(rng, 3, gap_m=float(rng.uniform(72.0, 85.0)), rel_speed_mps=float(rng.uniform(0.0, 0.5)))
    return Scenario(
        "bsd_lane_change",
        seed=seed,
        n_frames=_frames(n_frames, 150),
        camera=camera,
        ego_speed_mps=25.0,
        ego_lane_change=manoeuvre,
        vehicles=(closing, right, far),
        shake=ShakeSpec.bumps(float(rng.uniform(0.005, 0.009)), float(rng.uniform(1.0, 1.6))),
        hood_fraction=0.06,
        lane_truth_near_m=1.0,
    )


def bsd_alongside(seed: int, n_frames: int | None) -> Scenario:
    """A car closes in the left lane, slows to the ego's speed 2-3 m behind the camera (inside ISO
    17387's blind-spot zone, which reaches 3 m behind the subject vehicle) and holds there for
    3.5-4 s; a van (2.0-2.2 m wide, wider than the ranging's 1.8 m prior) overtakes on the right.

    The case of a vehicle in the blind spot at a steady gap: no closing speed, so only the zone's
    presence rule warns for it.
    """
    rng = np.random.default_rng([seed, 2])  # its own stream: _bsd draws the camera from the seed
    hold_gap = float(rng.uniform(2.0, 3.0))
    closing = float(rng.uniform(4.5, 5.5))
    arrive = float(rng.uniform(3.4, 3.8))  # s: when the slowing starts (first seen ~25 m back)
    slow_s = 1.2
    # Start so that, closing at `closing` and then slowing over slow_s (covering closing * slow_s / 2),
    # the car is hold_gap behind the camera at the end of the slowing.
    start_gap = hold_gap + closing * arrive + closing * slow_s / 2.0
    alongside = car(
        rng,
        1,
        gap_m=start_gap,
        rel_speed_mps=-closing,
        lateral_m=-3.5,
        speed_change=SpeedChange(arrive, slow_s, 0.0),
    )
    van = VehicleSpec(
        track_id=2,
        label="car",
        size_m=(float(rng.uniform(2.0, 2.2)), float(rng.uniform(1.9, 2.1)), float(rng.uniform(5.0, 5.6))),
        colour_bgr=(200, 200, 205),
        gap_m=float(rng.uniform(40.0, 46.0)),
        rel_speed_mps=-float(rng.uniform(6.5, 7.5)),
        lateral_m=3.5,
    )
    return _bsd("bsd_alongside", seed, _frames(n_frames, 270), vehicles=(alongside, van))


def bsd_receding(seed: int, n_frames: int | None) -> Scenario:
    """The ego vehicle overtakes: cars in both adjacent lanes start beside or just behind the camera
    and drop back at 2.5-5 m/s. The paper gives no warning for a receding object."""
    rng = np.random.default_rng([seed, 3])  # its own stream: _bsd draws the camera from the seed
    left = car(
        rng, 1, gap_m=float(rng.uniform(0.5, 2.0)), rel_speed_mps=float(rng.uniform(2.5, 3.5)), lateral_m=-3.5
    )
    right = car(
        rng, 2, gap_m=float(rng.uniform(3.0, 6.0)), rel_speed_mps=float(rng.uniform(4.0, 5.0)), lateral_m=3.5
    )
    return _bsd("bsd_receding", seed, _frames(n_frames, 150), vehicles=(left, right))


def bsd_overtake(seed: int, n_frames: int | None) -> Scenario:
    """One car overtakes in the left lane at 3-4 m/s, from about 24 m behind until it leaves the view
    alongside: a slow overtake, seen from far to beside."""
    rng = np.random.default_rng([seed, 4])  # its own stream: _bsd draws the camera from the seed
    overtaker = car(
        rng,
        1,
        gap_m=float(rng.uniform(22.0, 26.0)),
        rel_speed_mps=-float(rng.uniform(3.0, 4.0)),
        lateral_m=-3.5,
    )
    return _bsd("bsd_overtake", seed, _frames(n_frames, 240), vehicles=(overtaker,))


def fcw_pitching(seed: int, n_frames: int | None) -> Scenario:
    """Front camera pitching on bumps (~0.01 rad): a lead car slowly closing from 30 m, cars beside.

    At 30 m a pitch error of 0.01 rad makes a ground-plane distance 24 or 40 m: the case for pitch
    correction. 120 frames (4 s, several bump periods) keep the sample recording small.
    """
    rng = np.random.default_rng(seed)
    lead = car(rng, 1, gap_m=float(rng.uniform(29.0, 31.0)), rel_speed_mps=-float(rng.uniform(1.2, 1.8)))
    left = car(
        rng,
        2,
        gap_m=float(rng.uniform(12.0, 18.0)),
        rel_speed_mps=float(rng.uniform(0.2, 0.6)),
        lateral_m=-3.5,
    )
    right = car(
        rng,
        3,
        gap_m=float(rng.uniform(40.0, 50.0)),
        rel_speed_mps=-float(rng.uniform(0.5, 1.0)),
        lateral_m=3.5,
    )
    return Scenario(
        "fcw_pitching",
        seed=seed,
        n_frames=_frames(n_frames, 120),
        ego_speed_mps=25.0,
        vehicles=(lead, left, right),
        shake=ShakeSpec.bumps(float(rng.uniform(0.008, 0.012)), float(rng.uniform(1.2, 1.8))),
    )


def stop_and_go(seed: int, n_frames: int | None) -> Scenario:
    """Slow stop-and-go traffic close behind a box truck (the DAD stop-and-go drive, rendered): the
    ego vehicle creeps at 3-4 m/s; the truck 7-9 m ahead brakes (the gap closes at up to 1.2 m/s),
    then pulls away; a car creeps alongside in the left lane. The true TTC stays over 4 s."""
    rng = np.random.default_rng(seed)
    ahead = truck(
        rng,
        1,
        gap_m=float(rng.uniform(7.0, 9.0)),
        rel_speed_mps=-float(rng.uniform(0.9, 1.2)),
        speed_change=SpeedChange(
            start_s=float(rng.uniform(1.2, 1.8)),
            duration_s=1.5,
            target_rel_speed_mps=float(rng.uniform(1.0, 1.5)),
        ),
    )
    beside = car(rng, 2, gap_m=float(rng.uniform(4.0, 6.0)), rel_speed_mps=0.3, lateral_m=-3.5)
    return Scenario(
        "stop_and_go",
        seed=seed,
        n_frames=_frames(n_frames, 150),
        ego_speed_mps=float(rng.uniform(3.0, 4.0)),
        vehicles=(ahead, beside),
    )


def cut_out(seed: int, n_frames: int | None) -> Scenario:
    """The lead car 15-18 m ahead moves into the right lane (a cut-out) and shows a slower car 40-50 m
    ahead, closing at 2-3 m/s (a true TTC over 13 s)."""
    rng = np.random.default_rng(seed)
    lead = car(
        rng,
        1,
        gap_m=float(rng.uniform(15.0, 18.0)),
        rel_speed_mps=0.0,
        lane_change=LaneChange(start_s=float(rng.uniform(1.0, 1.5)), duration_s=2.5, target_lateral_m=3.5),
    )
    slower = car(rng, 2, gap_m=float(rng.uniform(40.0, 50.0)), rel_speed_mps=-float(rng.uniform(2.0, 3.0)))
    return Scenario(
        "cut_out", seed=seed, n_frames=_frames(n_frames, 150), ego_speed_mps=22.0, vehicles=(lead, slower)
    )


def highway_traffic(seed: int, n_frames: int | None) -> Scenario:
    """Highway traffic at a steady gap: the lead car 22-28 m ahead at the ego's speed, a car in the
    right lane that the ego vehicle passes, and one overtaking from behind in the left lane."""
    rng = np.random.default_rng(seed)
    lead = car(rng, 1, gap_m=float(rng.uniform(22.0, 28.0)), rel_speed_mps=0.0)
    passed = car(
        rng,
        2,
        gap_m=float(rng.uniform(12.0, 16.0)),
        rel_speed_mps=-float(rng.uniform(2.5, 3.5)),
        lateral_m=3.5,
    )
    passing = car(
        rng,
        3,
        gap_m=-float(rng.uniform(8.0, 12.0)),
        rel_speed_mps=float(rng.uniform(3.0, 4.0)),
        lateral_m=-3.5,
    )
    return Scenario(
        "highway_traffic",
        seed=seed,
        n_frames=_frames(n_frames, 180),
        ego_speed_mps=27.0,
        vehicles=(lead, passed, passing),
    )


def dusk(seed: int, n_frames: int | None) -> Scenario:
    """Following at a steady gap at dusk (``replay.synth.lighting``): the lead car 18-24 m ahead at
    the ego's speed, a truck in the right lane being passed; the sensor's gain doubles its noise."""
    rng = np.random.default_rng(seed)
    lead = car(rng, 1, gap_m=float(rng.uniform(18.0, 24.0)), rel_speed_mps=0.0)
    slow = truck(rng, 2, gap_m=float(rng.uniform(30.0, 40.0)), rel_speed_mps=-1.5, lateral_m=3.5)
    return Scenario(
        "dusk",
        seed=seed,
        n_frames=_frames(n_frames, 150),
        ego_speed_mps=20.0,
        vehicles=(lead, slow),
        lighting="dusk",
        noise_sigma=4.0,
    )


def glare(seed: int, n_frames: int | None) -> Scenario:
    """Following at a steady gap into a low sun that flickers through roadside trees
    (``replay.synth.lighting``): the lead car 20-26 m ahead, a car overtaking slowly on the left."""
    rng = np.random.default_rng(seed)
    lead = car(rng, 1, gap_m=float(rng.uniform(20.0, 26.0)), rel_speed_mps=0.0)
    passing = car(rng, 2, gap_m=-float(rng.uniform(6.0, 9.0)), rel_speed_mps=2.0, lateral_m=-3.5)
    return Scenario(
        "glare",
        seed=seed,
        n_frames=_frames(n_frames, 150),
        ego_speed_mps=20.0,
        vehicles=(lead, passing),
        lighting="glare",
    )


SCENARIOS: dict[str, Callable[[int, int | None], Scenario]] = {
    "approach": approach,
    "stopped_lead": stopped_lead,
    "receding": receding,
    "cut_in": cut_in,
    "overtaking": overtaking,
    "shaky": shaky,
    "foggy": foggy,
    "rear_view": rear_view,
    "curved": curved,
    "oncoming": oncoming,
    "dots": dots,
    "bsd_highway": bsd_highway,
    "bsd_curve": bsd_curve,
    "bsd_lane_change": bsd_lane_change,
    "bsd_alongside": bsd_alongside,
    "bsd_receding": bsd_receding,
    "bsd_overtake": bsd_overtake,
    "fcw_pitching": fcw_pitching,
    "stop_and_go": stop_and_go,
    "cut_out": cut_out,
    "highway_traffic": highway_traffic,
    "dusk": dusk,
    "glare": glare,
}


def make_scenario(name: str, seed: int = 0, n_frames: int | None = None, **overrides: object) -> Scenario:
    """The scenario ``name`` for ``seed``; ``overrides`` replace Scenario fields (dataclasses.replace).

    ``n_frames=None`` keeps the scenario's own length (for ``approach``: up to the collision frame,
    computed before the overrides are applied).
    """
    if name not in SCENARIOS:
        raise ValueError(f"unknown scenario {name!r}; known: {', '.join(sorted(SCENARIOS))}")
    scenario = SCENARIOS[name](seed, n_frames)
    return replace(scenario, **overrides) if overrides else scenario  # type: ignore[arg-type]
