"""Rebuild the shipped cascades from scratch: rear and side, passive and active (Narayanan 2013, 3.2-3.4).

    PYTHONPATH=. python scripts/train_cascades.py [-o replay/cascades]

Needs the dev-only vehicle crops (../shared/data/dev-only/vehicles/, see replay/stacks/cascade/data.py
for the splits). Fixed seed; writes ``{rear,side}_{passive,active}.xml`` and ``training.json`` (the
per-stage reports, the mining counts, the held-out numbers and how long it took).

Training data (the test data below is never used for training, mining or choosing parameters):

- rear: GTI_Far + GTI_MiddleClose + GTI_Right and CBCL 1-412, mirrored; backgrounds GTI non-vehicles
  1-3100, UIUC negatives 0-399, synthetic front-camera drives (seeds 100, 101) with the vehicles
  masked out, and real road frames (every 4th frame of the dev-only dashcam clips in
  ``TRAIN_CLIPS`` and of the MIT Udacity solidWhiteRight clip) with the teacher's boxes masked out.
- side: UIUC pos-0..439, mirrored; the same backgrounds.
- active (query by misclassification): the passive cascade runs over the training images (positives
  padded, backgrounds), the training drives and the real road frames; its false positives are added
  as negatives, the vehicles it missed (in labelled material only: the teacher's boxes say where a
  vehicle is, not which view it shows) as positives, and it is retrained with the stricter targets
  0.96 / 5e-5.

Held out: GTI_Left, CBCL 413-516, GTI non-vehicles 3101-3900 (rear); UIUC pos-440..549 and neg-400..499
(side); synthetic drives seed 0 (both); the real clips in ``HELD_OUT_CLIPS`` and the whole Udacity
vehdet clip (whose hand-labelled frames tests/test_cascade_heldout.py scores).

Chosen on training data only: 20 stages of at most 50 stumps and 1,500 negatives per stage. The
thesis' 23 stages with 4,660 negatives per stage (and the same 50-stump cap) left the rear passive
cascade accepting 3.7e-3 of its training backgrounds before its last stage, against 1.9e-3 here:
a stage of 50 stumps rejects less of a larger, more varied negative set (its last stages passed 85 %
of their negatives, against a target of 72 %).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import asdict, replace
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from replay.stacks.cascade import data  # noqa: E402
from replay.stacks.cascade.evaluate import evaluate, padded  # noqa: E402
from replay.stacks.cascade.mining import Mined, mine_frames  # noqa: E402
from replay.stacks.cascade.road_frames import dev_clips_root, road_frames  # noqa: E402
from replay.stacks.cascade.synth_frames import synth_frames  # noqa: E402
from replay.stacks.cascade.teacher import teacher_detector  # noqa: E402
from stages.cascade.train import Background, TrainParams, train_cascade  # noqa: E402
from stages.cascade.xml import write_cascade  # noqa: E402

TRAIN_DRIVES = ("approach", "cut_in", "receding", "curved")
TRAIN_SEEDS = (100, 101)
# Real dashcam clips whose frames (vehicles masked by the teacher) are backgrounds and mining
# material; split by clip, never by frame. Held out: c02 and nc03 (one crash, one safe drive, both
# from the LGMD-Plus set) and the Udacity vehdet clip.
TRAIN_CLIPS = (
    "c29.mp4",
    "nc07.mp4",
    "crossing_car_collision_in_strong_light.mp4",
    "head-on_collision_with_a_balloon.mp4",
    "night-time_rear-end_collision.mp4",
    "serial_vehicle_collision.mp4",
    "sudden_turning-around_vehicle.mp4",
    "vehicle_following_crash.mp4",
)
HELD_OUT_CLIPS = ("c02.mp4", "nc03.mp4")
UDACITY_TRAIN_CLIP = (
    Path(__file__).resolve().parents[2] / "shared" / "data" / "video" / "udacity_solidWhiteRight.mp4"
)
TEACHER = "yolox_nano.onnx"
CLIP_EVERY = 4
WINDOWS = {"rear": (20, 20), "side": (40, 16)}
PASSIVE = {"minHitRate": 0.92, "maxFalseAlarmRate": 5e-4}  # thesis Table 3-1
ACTIVE = {"minHitRate": 0.96, "maxFalseAlarmRate": 5e-5}  # thesis 3.4
BASE = {
    "rear": TrainParams(
        window=(20, 20),
        numStages=20,
        numPos=1500,
        numNeg=1500,
        n_features=3000,
        maxWeakCount=50,
        max_windows_per_stage=300_000_000,
        bootstrap_with_cv2=True,
        seed=2,
    ),
    "side": TrainParams(
        window=(40, 16),
        numStages=20,
        numPos=800,
        numNeg=1500,
        n_features=3000,
        maxWeakCount=50,
        max_windows_per_stage=300_000_000,
        bootstrap_with_cv2=True,
        feature_step=2,
        seed=2,
    ),
}


def training_sets(kind: str) -> tuple[list[data.CropSet], list[data.CropSet]]:
    """(positive crop sets, background crop sets) used to train ``kind``."""
    if kind == "rear":
        pos = [data.gti_positives(data.GTI_TRAIN_FOLDERS), data.cbcl_positives(True)]
    else:
        pos = [data.uiuc(True, True)]
    return pos, [data.gti_negatives(True), data.uiuc(False, True)]


def test_sets(kind: str) -> list[data.CropSet]:
    if kind == "rear":
        return [
            data.gti_positives(data.GTI_TEST_FOLDERS),
            data.cbcl_positives(False),
            data.gti_negatives(False),
        ]
    return [data.uiuc(True, False), data.uiuc(False, False)]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--out", default="replay/cascades")
    ap.add_argument("--kinds", nargs="+", default=["rear", "side"])
    ap.add_argument("--quick", action="store_true", help="a few small stages, to check the script runs")
    ap.add_argument(
        "--no-road-frames",
        action="store_true",
        help="without the real road frames (the ablation in the README)",
    )
    args = ap.parse_args(argv)
    base = dict(BASE)
    if args.quick:
        base = {
            k: replace(v, numStages=3, n_features=300, numPos=300, numNeg=300, maxWeakCount=10)
            for k, v in BASE.items()
        }
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t_all = time.perf_counter()
    drives = list(synth_frames(TRAIN_DRIVES, TRAIN_SEEDS[:1] if args.quick else TRAIN_SEEDS, every=15))
    teacher = teacher_detector(dev_clips_root() / TEACHER)
    clips = [dev_clips_root() / c for c in TRAIN_CLIPS] + [UDACITY_TRAIN_CLIP]
    roads = (
        []
        if args.no_road_frames
        else road_frames(clips[:1] if args.quick else clips, teacher, every=CLIP_EVERY)
    )
    print(
        f"{len(roads)} real road frames, {sum(len(r.masked) for r in roads)} teacher boxes masked", flush=True
    )
    report: dict = {"seed": BASE["rear"].seed, "cascades": {}}
    for kind in args.kinds:
        window = WINDOWS[kind]
        pos_sets, bg_sets = training_sets(kind)
        positives = np.concatenate([data.windows_from(s, window) for s in pos_sets])
        backgrounds = [data_bg for s in bg_sets for data_bg in (Background(im) for im in s.images)]
        backgrounds += [Background(g, avoid=list(t) + list(ig)) for g, t, ig in drives]
        backgrounds += [Background(r.gray, avoid=r.masked) for r in roads]
        results = {}
        # passive
        p_passive = replace(base[kind], **PASSIVE)
        print(f"== {kind} passive: {len(positives)} positives, {len(backgrounds)} backgrounds", flush=True)
        r = train_cascade(positives, backgrounds, p_passive, log=lambda s: print("  " + s, flush=True))
        write_cascade(r.cascade, out / f"{kind}_passive.xml")
        results["passive"] = {
            "params": asdict(p_passive),
            "stop": r.stop_reason,
            "seconds": r.seconds,
            "stages": [asdict(s) for s in r.stages],
        }
        # query by misclassification over the training material
        clf = cv2.CascadeClassifier(str(out / f"{kind}_passive.xml"))
        mined = Mined()
        for s in pos_sets:
            frames = []
            for im, box in zip(s.images, s.boxes, strict=True):
                img, truth = padded(im, box)
                frames.append((img, truth, []))
            mined.extend(mine_frames(clf, window, frames, source=s.source))
        for s in bg_sets:
            mined.extend(mine_frames(clf, window, ((im, [], []) for im in s.images), source=s.source))
        if kind == "rear":
            mined.extend(mine_frames(clf, window, drives, source="synthetic drives"))
        else:  # rear views of the drives are not side views: no missed side vehicles there
            mined.extend(
                mine_frames(clf, window, ((g, [], t + ig) for g, t, ig in drives), source="synthetic")
            )
        mined.extend(mine_frames(clf, window, ((r.gray, [], r.masked) for r in roads), source="real road"))
        print(
            f"  mined: {len(mined.false_positives)} false positives, {len(mined.missed)} missed", flush=True
        )
        pos_active = np.concatenate([positives, np.stack(mined.missed)]) if mined.missed else positives
        neg_active = np.stack(mined.false_positives) if mined.false_positives else None
        p_active = replace(base[kind], **ACTIVE)
        print(f"== {kind} active: {len(pos_active)} positives", flush=True)
        r2 = train_cascade(
            pos_active,
            backgrounds,
            p_active,
            extra_negatives=neg_active,
            log=lambda s: print("  " + s, flush=True),
        )
        write_cascade(r2.cascade, out / f"{kind}_active.xml")
        results["active"] = {
            "params": asdict(p_active),
            "stop": r2.stop_reason,
            "seconds": r2.seconds,
            "stages": [asdict(s) for s in r2.stages],
            "mined_false_positives": len(mined.false_positives),
            "mined_missed": len(mined.missed),
        }
        # held-out numbers
        tests = test_sets(kind)
        for mode in ("passive", "active"):
            c = cv2.CascadeClassifier(str(out / f"{kind}_{mode}.xml"))
            m = evaluate(c, window, tests)
            results[mode]["held_out"] = {"sets": [t.source for t in tests], **m.as_dict()}
            print(f"  {kind} {mode} held out: TDR {m.TDR:.3f} FPR {m.FPR:.3f} AFF {m.AFF:.3f}", flush=True)
        # held-out real clips, whole frames: detections the teacher does not back, per frame
        held = road_frames([dev_clips_root() / c for c in HELD_OUT_CLIPS], teacher, every=CLIP_EVERY)
        for mode in ("passive", "active"):
            c = cv2.CascadeClassifier(str(out / f"{kind}_{mode}.xml"))
            unbacked = mine_frames(c, window, ((r.gray, [], r.masked) for r in held), max_fp_per_frame=10**6)
            per_frame = len(unbacked.false_positives) / max(1, len(held))
            results[mode]["held_out_clips"] = {
                "clips": list(HELD_OUT_CLIPS),
                "frames": len(held),
                "unbacked_per_frame": per_frame,
            }
            print(
                f"  {kind} {mode} held-out clips: {per_frame:.2f} unbacked detections per frame", flush=True
            )
        report["cascades"][kind] = results
        (out / "training.json").write_text(json.dumps(report, indent=1, default=float))  # so far
    report["total_seconds"] = time.perf_counter() - t_all
    (out / "training.json").write_text(json.dumps(report, indent=1, default=float))
    print(f"total {report['total_seconds']:.0f} s", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
