"""Seed 001: what limits distance, TTC and the warning level. The same formulas 6 and 11-13
(``stages/blindspot/warning.py``, its range filter and zones) are fed four ways on each drive:

- boxes: the stack's tracked detector boxes, or the drive's true vehicle boxes (ids from the truth);
- pitch: the stack's own theta_n (``bsd_proposed``), or the drive's true pitch.

Per drive and way it prints the issue's three quantities: ranges within 5 % of the truth (true
distance <= 30 m), t_C within 10 % where the true TTC < 4 s, and frames whose W_C equals the true
level. The first way ("detector, estimated") is what ships; the others say which error keeps it
from the bounds (90 % / 90 % / 95 %).

    python bench/bench_ranging.py                     # the bundled drives (seed 0)
    python bench/bench_ranging.py --seeds 1 2         # also drives rendered here (about 1 min each)
    python bench/bench_ranging.py --model PATH --format yolox   # another detector (e.g. YOLOX-Nano)
    python bench/bench_ranging.py --variant FILE --drives A.mcap B.mcap   # another variant, other drives
    python bench/bench_ranging.py --bottoms           # also each vehicle's box-bottom error
    python bench/bench_ranging.py --scale-ttc         # also t_C from the true boxes' scale change

``--bottoms`` prints, per true vehicle within 30 m, the tracked detector box's bottom row minus
the true one (px): its mean, median, spread and lag-1 autocorrelation over consecutive frames. A
bias that changes sign from vehicle to vehicle, and errors that persist from frame to frame, are
what neither a filter over time nor one calibration can take out.

``--scale-ttc`` asks whether t_C could come from the scale change of a vehicle's pixels instead
(seed 000's ``stages.looming.scale``, no range needed): each true box against the frame 1/3 s
back, the median of its last five readings as 1 / t_C, scored like the stack's t_C.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from replay.pipeline import Pipeline  # noqa: E402
from replay.readers import open_recording  # noqa: E402
from replay.stacks.blindspot.evaluate import (  # noqa: E402
    match_objects,
    relative_distance_errors,
    relative_ttc_errors,
)
from replay.stacks.blindspot.wiring import boundaries_at  # noqa: E402
from replay.synth import make_scenario  # noqa: E402
from replay.synth_io import write_synthetic_drive  # noqa: E402
from replay.variants import Variant, load_variant  # noqa: E402
from stages.blindspot.vanishing import ground_distance  # noqa: E402
from stages.blindspot.warning import RiskEstimator, WarningParams  # noqa: E402

BUNDLED = ("synth_fcw_pitching.mcap", "synth_bsd_highway.mcap")
SCENARIOS = ("fcw_pitching", "bsd_highway")
WAYS = (("detector", "estimated"), ("detector", "true"), ("true", "estimated"), ("true", "true"))


@dataclass(frozen=True)
class TrueTrack:
    """A true vehicle shaped as a track for RiskEstimator."""

    track_id: int
    box: tuple[float, float, float, float]
    class_name: str


def _with_detector(variant: Variant, model: str, fmt: str) -> Variant:
    extra: dict[str, Any] = {"model": model, "format": fmt}
    if fmt == "yolox":  # YOLOX-Nano's input, as replay/stacks/cascade/teacher.py runs it
        extra |= {"input_width": 416, "input_height": 416, "pixel_scale": 1.0, "pad_value": 114.0}
    stages = tuple((n, {**v, **extra} if n == "detector" else v) for n, v in variant.stages)
    return replace(variant, stages=stages)


def bottom_errors(matches: list, max_distance_m: float = 30.0) -> dict[int, np.ndarray]:  # type: ignore[type-arg]
    """Per true vehicle id: rows of (frame, true distance, box bottom error px, true box height px)."""
    rows: dict[int, list[tuple[float, float, float, float]]] = {}
    for m in matches:
        if 0 < m.truth.distance_m <= max_distance_m:
            x0, y0, x1, y1 = m.truth.box_xyxy
            rows.setdefault(m.truth.track_id, []).append(
                (m.frame, m.truth.distance_m, m.estimate.box[3] - y1, y1 - y0)
            )
    return {k: np.array(sorted(v)) for k, v in rows.items()}


def print_bottoms(label: str, errors: dict[int, np.ndarray]) -> None:
    for vehicle, rows in sorted(errors.items()):
        if len(rows) < 5:
            continue
        frames, distance, error, height = rows.T
        follows = np.diff(frames) == 1
        lag1 = float("nan")
        if follows.sum() > 3:
            lag1 = float(np.corrcoef(error[:-1][follows], error[1:][follows])[0, 1])
        spread = f"{error.mean():+.2f} | {np.median(error):+.2f} | {error.std():.2f} | {lag1:.2f}"
        print(
            f"| {label} | {vehicle} | {distance.min():.0f}-{distance.max():.0f} m "
            f"| {np.median(height):.0f} px | {spread} | {len(rows)} |"
        )


def scale_ttc(path: Path) -> tuple[float, int]:
    """Share of readings within 10 % of the true TTC (< 4 s) from the scale change of the true
    boxes' pixels, the median of each vehicle's last five; and their number."""
    import cv2

    from stages.looming.scale import scale_change

    recent: list[tuple[float, np.ndarray]] = []
    history: dict[int, list[float]] = {}
    within = []
    for frame in open_recording(path).frames():
        grey = cv2.cvtColor(frame.image, cv2.COLOR_BGR2GRAY) if frame.image.ndim == 3 else frame.image
        now = frame.timestamp_ns / 1e9
        recent = [(t, g) for t, g in recent if t >= now - 0.34] + [(now, grey)]
        then, earlier = recent[0]
        truth = frame.ground_truth
        if truth is None or now - then < 0.3:
            continue
        for vehicle in truth.objects:
            x0, _, x1, _ = vehicle.box_xyxy
            if not vehicle.visible or vehicle.ttc_s is None or not 0 < vehicle.ttc_s < 4.0:
                continue
            if x0 <= 1 or x1 >= grey.shape[1] - 1:
                continue  # cut by the image's side
            change = scale_change(earlier, grey, vehicle.box_xyxy, now - then)
            if change is None:
                continue
            readings = history.setdefault(vehicle.track_id, [])
            readings.append(change.expansion_rate)
            if len(readings) >= 3:
                rate = float(np.median(readings[-5:]))
                ttc = 1.0 / rate if rate > 0 else np.inf
                within.append(abs(ttc - vehicle.ttc_s) / vehicle.ttc_s <= 0.10)
    return (float(np.mean(within)) if within else float("nan")), len(within)


def measure(
    path: Path, variant: Variant, bottoms: dict[str, dict[int, np.ndarray]] | None = None
) -> dict[tuple[str, str], tuple[float, float, float, int]]:
    recording = open_recording(path)
    camera = recording.camera
    assert camera is not None, f"{path}: a synthetic drive carries its camera"
    pipeline = Pipeline(variant, camera)
    params = WarningParams(**dict(dict(variant.stages)["collision"]))
    principal = None if camera.distortion_model == "none" else (camera.cx, camera.cy)
    estimators = {way: RiskEstimator(params, camera.facing, principal, camera.width) for way in WAYS}
    matches: dict[tuple[str, str], list] = {way: [] for way in WAYS}  # type: ignore[type-arg]
    agree: dict[tuple[str, str], list[bool]] = {way: [] for way in WAYS}
    for frame in recording.frames():
        results = pipeline.process(frame)
        truth = frame.ground_truth
        assert truth is not None and truth.pitch_rad is not None
        true_level = results["collision"].true_level
        lookup = boundaries_at(results.get("lanes"))
        true_tracks = [TrueTrack(o.track_id, o.box_xyxy, o.label) for o in truth.objects if o.visible]
        for boxes, pitch_source in WAYS:
            pitch = results["vanishing"].pitch_rad if pitch_source == "estimated" else truth.pitch_rad
            tracks = results["tracking"].tracks if boxes == "detector" else true_tracks

            def project(pixel: tuple[float, float], pitch: float = pitch) -> tuple[float, float] | None:
                distance, lateral = ground_distance(camera, pixel, pitch)
                return (distance, lateral) if np.isfinite(distance) else None

            risk = estimators[(boxes, pitch_source)].update(
                tracks, project, lookup, pitch, frame.timestamp_ns
            )
            matches[(boxes, pitch_source)] += match_objects(risk, truth)
            agree[(boxes, pitch_source)].append(risk.level == true_level)
    if bottoms is not None:
        bottoms[str(path)] = bottom_errors(matches[("detector", "true")])
    out = {}
    for way in WAYS:
        distance = relative_distance_errors(matches[way])
        ttc = relative_ttc_errors(matches[way])
        out[way] = (
            float(np.mean(distance <= 0.05)) if len(distance) else float("nan"),
            float(np.mean(ttc <= 0.10)) if len(ttc) else float("nan"),
            float(np.mean(agree[way])),
            len(distance),
        )
    return out


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--seeds", type=int, nargs="*", default=[], help="also render these seeds")
    parser.add_argument("--model", default=None, help="detector model (default: the variant's FastestDet)")
    parser.add_argument("--format", default="fastestdet", help="the model's output format")
    parser.add_argument("--variant", default="bsd_proposed", help="a bundled variant name or a file")
    parser.add_argument(
        "--drives", nargs="*", default=None, help="synthetic drives (.mcap) instead of the bundled"
    )
    parser.add_argument("--bottoms", action="store_true", help="also each vehicle's box-bottom error")
    parser.add_argument("--scale-ttc", action="store_true", help="also t_C from the true boxes' scale change")
    args = parser.parse_args()
    variant = load_variant(args.variant)
    if args.model:
        variant = _with_detector(variant, args.model, args.format)
    drives = [
        (f"{name} seed 0", ROOT / "recordings" / file) for name, file in zip(SCENARIOS, BUNDLED, strict=True)
    ]
    if args.drives is not None:
        drives = [(Path(d).stem, Path(d)) for d in args.drives]
    with tempfile.TemporaryDirectory() as tmp:
        for seed in args.seeds:
            for name in SCENARIOS:
                path = Path(tmp) / f"{name}_{seed}.mcap"
                write_synthetic_drive(make_scenario(name, seed), path)
                drives.append((f"{name} seed {seed}", path))
        model = args.model or "fastestdet (bundled)"
        print(f"{variant.name}'s formulas 6, 11-13 fed four ways; detector {model}")
        print(
            "| drive | boxes | pitch | distance within 5 % (<= 30 m) "
            "| t_C within 10 % (TTC < 4 s) | W_C = truth | ranges |"
        )
        print("|---|---|---|---|---|---|---|")
        bottoms: dict[str, dict[int, np.ndarray]] = {}
        for label, path in drives:
            for (boxes, pitch), (d5, t10, level, n) in measure(path, variant, bottoms).items():
                ttc = "-" if np.isnan(t10) else f"{t10:.0%}"
                print(f"| {label} | {boxes} | {pitch} | {d5:.0%} | {ttc} | {level:.1%} | {n} |")
        if args.bottoms:
            print("\nthe tracked detector box's bottom minus the true bottom, px, vehicles within 30 m")
            print("| drive | vehicle | distances | box height | mean | median | std | lag-1 | frames |")
            print("|---|---|---|---|---|---|---|---|---|")
            for label, path in drives:
                print_bottoms(label, bottoms[str(path)])
        if args.scale_ttc:
            print("\nt_C from the scale change of the true boxes' pixels (1/3 s, median of five)")
            print("| drive | t_C within 10 % (TTC < 4 s) | readings |")
            print("|---|---|---|")
            for label, path in drives:
                share, count = scale_ttc(path)
                print(f"| {label} | {'-' if np.isnan(share) else f'{share:.0%}'} | {count} |")
    print("bounds: 90 % / 90 % / 95 % (the issue)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
