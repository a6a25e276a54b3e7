"""Detector cadence (seed 001): the network on every n-th frame, the Kalman tracker between.

    python bench/bench_cadence.py [--every 1 2 3 5] [--frames 120] [--seeds 1 2] [--variant bsd_baseline]

Rendered drives (``bsd_highway`` and ``fcw_pitching``, seeds not bundled; their ground truth has
every vehicle's visible box) go through the variant with ``detect_every`` = n. Per n: ms per frame
of all stages (median), the fps that gives, and the tracks' recall and precision against the true
boxes of vehicles at least 20 px high (a track box is right at IoU >= 0.5 with a true box, the
COCO rule), each beside n = 1, the paper's every-frame detector, measured in the same run.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from replay.frames import Frame  # noqa: E402
from replay.pipeline import Pipeline  # noqa: E402
from replay.synth import make_scenario, synthesize  # noqa: E402
from replay.variants import load_variant  # noqa: E402
from stages.blindspot.box_tracking import iou_matrix  # noqa: E402

MIN_HEIGHT_PX = 20.0
IOU = 0.5


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--every", type=int, nargs="+", default=[1, 2, 3, 5])
    parser.add_argument("--frames", type=int, default=120)
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--variant", default="bsd_baseline")
    args = parser.parse_args()
    base = load_variant(args.variant)
    counts = {n: [0, 0, 0, 0] for n in args.every}  # found, true, right, track boxes
    times: dict[int, list[float]] = {n: [] for n in args.every}
    drives = [("bsd_highway", s) for s in args.seeds] + [("fcw_pitching", s) for s in args.seeds]
    size = ""
    for name, seed in drives:
        scenario = make_scenario(name, seed=seed, n_frames=args.frames)
        frames = [
            Frame(s.index, s.timestamp_ns, s.image, ground_truth=s.ground_truth) for s in synthesize(scenario)
        ]
        size = f"{scenario.camera.width}x{scenario.camera.height}"
        for n in args.every:
            stages = tuple(
                (stage, {**table, "detect_every": n} if stage == "detector" else table)
                for stage, table in base.stages
            )
            pipeline = Pipeline(replace(base, stages=stages), scenario.camera)
            for frame in frames:
                began = time.perf_counter()
                tracks = pipeline.process(frame)["tracking"].tracks
                times[n].append((time.perf_counter() - began) * 1e3)
                truth = [o for o in frame.ground_truth.objects if o.visible]
                gt = np.array([o.box_xyxy for o in truth], np.float64).reshape(-1, 4)
                gt = gt[(gt[:, 3] - gt[:, 1]) >= MIN_HEIGHT_PX]
                boxes = np.array([t.box for t in tracks], np.float64).reshape(-1, 4)
                iou = iou_matrix(gt, boxes) if len(gt) and len(boxes) else np.zeros((len(gt), len(boxes)))
                counts[n][0] += int((iou.max(axis=1) >= IOU).sum()) if iou.shape[1] else 0
                counts[n][1] += len(gt)
                counts[n][2] += int((iou.max(axis=0) >= IOU).sum()) if iou.shape[0] else 0
                counts[n][3] += len(boxes)
        print(f"  {name} seed {seed}: {len(frames)} frames", flush=True)
    first = args.every[0]
    print(f"\n{args.variant}, {size}, {len(drives)} rendered drives; tracks vs true vehicles >= 20 px high")
    print(f"  {'detect_every':<14}{'ms/frame':>10}{'fps':>8}{'speed-up':>10}{'recall':>10}{'precision':>11}")
    for n in args.every:
        ms = statistics.median(times[n])
        found, true, right, total = counts[n]
        print(
            f"  {n:<14}{ms:>10.2f}{1e3 / ms:>8.1f}{statistics.median(times[first]) / ms:>9.2f}x"
            f"{found / max(true, 1):>10.1%}{right / max(total, 1):>11.1%}"
        )


if __name__ == "__main__":
    main()
