"""Seed 002 (Narayanan 2013) benchmark: cascade detection fps at 640x480 beside the thesis' 15.6 fps
(Intel i5), and the training time per stage of the shipped cascades.

    python bench/bench_cascade.py [--frames 38] [--repeat 2]

Frames: the real Udacity clip (recordings/udacity_vehdet_test_video.mcap) resized to 640x480, grey.
detectMultiScale with the variants' scale factor 1.1, min-neighbours 3 and each cascade's window as
the minimum size; rear alone, side alone, and both (what a vj_* variant runs per frame). Training
times come from replay/cascades/training.json (written by scripts/train_cascades.py).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from replay.readers import open_recording  # noqa: E402
from replay.stacks.cascade.wiring import BUNDLED_CASCADES, load_cascade  # noqa: E402
from stages.cascade.detect import detect_one  # noqa: E402

THESIS_FPS = 15.6


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=38)
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args(argv)
    rec = open_recording(ROOT / "recordings" / "udacity_vehdet_test_video.mcap")
    frames = [
        cv2.resize(cv2.cvtColor(f.image, cv2.COLOR_BGR2GRAY), (640, 480), interpolation=cv2.INTER_AREA)
        for f in rec.frames(0, args.frames)
    ]
    print(
        f"cascade fps at 640x480, {len(frames)} real frames x {args.repeat}, "
        f"{cv2.getNumThreads()} cv2 threads"
    )
    for mode in ("passive", "active"):
        clfs = {k: load_cascade(BUNDLED_CASCADES / f"{k}_{mode}.xml") for k in ("rear", "side")}
        for which in (["rear"], ["side"], ["rear", "side"]):
            n_det, t0 = 0, time.perf_counter()
            for _ in range(args.repeat):
                for g in frames:
                    for k in which:
                        clf, window = clfs[k]
                        n_det += len(detect_one(clf, g, window, 1.1, 3)[0])
            dt = time.perf_counter() - t0
            fps = args.repeat * len(frames) / dt
            print(
                f"  {mode:7s} {'+'.join(which):9s}: {fps:6.1f} fps ({1000 / fps:6.1f} ms/frame), "
                f"{n_det / (args.repeat * len(frames)):.1f} detections/frame; thesis {THESIS_FPS} fps (i5)"
            )
    report = BUNDLED_CASCADES / "training.json"
    if report.is_file():
        data = json.loads(report.read_text())
        print("training time per stage (scripts/train_cascades.py, this machine):")
        for kind, res in data["cascades"].items():
            for mode in ("passive", "active"):
                st = res[mode]["stages"]
                secs = np.array([s["seconds"] for s in st])
                print(
                    f"  {kind} {mode}: {len(st)} stages, {secs.mean():.1f} s/stage (min {secs.min():.1f}, "
                    f"max {secs.max():.1f}), {res[mode]['seconds']:.0f} s in all; {res[mode]['stop']}"
                )
        print(f"  whole script: {data['total_seconds']:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
