"""Box tracking quality (MOTA, IDF1, ...) and cost (ms/frame): our tracker beside SORT, same detections.

    python bench/bench_tracking.py [--detections auto|detector|noisy-truth] [--scenarios NAME ...]
                                   [--seeds 0 1 2] [--frames 150]

Columns, both trackers fed the same detections of every frame:
  ours       stages.blindspot.box_tracking.BoxTracker at its default BoxTrackerParams (seed 001,
             formula 10), every track it reports: coasting ones (missed, not yet dead) included
  ours-seen  the same run, only the tracks updated by a detection in that frame (as SORT reports)
  sort       bench/sort_baseline.py, a minimal SORT (Bewley et al. 2016) at the paper's defaults
ms/frame is the tracker's own time (ours and ours-seen are one run), detection and metrics excluded.
Detections:
  detector     the blindspot stack's detector (replay.models.load_detector(DetectorParams())) on the
               rendered frames
  noisy-truth  the visible ground-truth boxes, each corner jittered by 4 % of the box size (seeded),
               10 % dropped, about one false positive every five frames, one car in ten called a
               truck; scores uniform in 0.4-0.95
  auto         the detector when it can be imported, else noisy-truth (the default)
Ground truth: the visible ground-truth boxes of each synthetic drive with their track ids. Matching for
the metrics (motmetrics): IoU distance 1 - IoU, no match under IoU 0.5. MOTP is given as mean IoU.
The IoU distances are computed here, not by motmetrics.distances.iou_matrix, which calls np.asfarray
(removed in numpy 2).
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import motmetrics as mm
import numpy as np
from sort_baseline import SortTracker  # beside this script, which Python puts first on sys.path

from replay.synth import make_scenario, synthesize
from stages.blindspot.box_tracking import BoxTracker, iou_matrix

SCENARIOS = ("rear_view", "overtaking", "approach")
METRICS = [
    "mota",
    "idf1",
    "num_switches",
    "num_fragmentations",
    "num_false_positives",
    "num_misses",
    "precision",
    "recall",
    "mostly_tracked",
    "num_unique_objects",
    "motp",
]
LABELS = {
    "mota": "MOTA",
    "idf1": "IDF1",
    "num_switches": "ID switches",
    "num_fragmentations": "fragmentations",
    "num_false_positives": "false positives",
    "num_misses": "misses",
    "precision": "precision",
    "recall": "recall",
    "mostly_tracked": "mostly tracked",
    "num_unique_objects": "GT objects",
    "motp": "mean IoU (1 - MOTP)",
}
COCO_IDS = {"car": 2, "bus": 5, "truck": 7}
MAX_DISTANCE = 0.5  # 1 - IoU


@dataclass(frozen=True)
class Detections:
    """One frame's detections, one entry per box."""

    boxes: np.ndarray  # (N, 4) xyxy
    scores: np.ndarray
    class_ids: np.ndarray
    class_names: tuple[str, ...]


Source = Callable[[np.ndarray, list, np.random.Generator], Detections]
Output = tuple[np.ndarray, np.ndarray]  # reported track ids (K,), boxes (K, 4) xyxy
Step = Callable[[Detections], dict[str, Output]]  # one output per table column


def noisy_truth(image: np.ndarray, truth: list, rng: np.random.Generator) -> Detections:
    """Ground-truth boxes jittered, 10 % dropped, a few false positives, some cars called trucks."""
    height, width = image.shape[:2]
    boxes, names = [], []
    for obj in truth:
        if rng.random() < 0.1:
            continue
        x0, y0, x1, y1 = obj.box_xyxy
        w, h = x1 - x0, y1 - y0
        jitter = rng.normal(0.0, 1.0, 4) * (0.04 * np.array([w, h, w, h]) + 0.5)
        boxes.append(np.array([x0, y0, x1, y1]) + jitter)
        names.append("truck" if obj.label == "car" and rng.random() < 0.1 else obj.label)
    for _ in range(rng.poisson(0.2)):
        w = rng.uniform(15, 80)
        h = w * rng.uniform(0.6, 1.2)
        x, y = rng.uniform(0, width - w), rng.uniform(height * 0.3, height - h)
        boxes.append(np.array([x, y, x + w, y + h]))
        names.append("car")
    b = np.array(boxes, dtype=float).reshape(-1, 4)
    b[:, [0, 2]] = b[:, [0, 2]].clip(0, width - 1)
    b[:, [1, 3]] = b[:, [1, 3]].clip(0, height - 1)
    ok = (b[:, 2] - b[:, 0] >= 1) & (b[:, 3] - b[:, 1] >= 1)
    names = [n for n, k in zip(names, ok, strict=True) if k]
    return Detections(
        boxes=b[ok],
        scores=rng.uniform(0.4, 0.95, len(names)),
        class_ids=np.array([COCO_IDS[n] for n in names], dtype=int),
        class_names=tuple(names),
    )


def detector_source() -> Source | None:
    """The blindspot stack's detector as a Source, or None when it cannot be imported."""
    try:
        from replay.models import load_detector
        from stages.detector import DetectorParams
    except ImportError:
        return None
    detector = load_detector(DetectorParams())

    def detect(image: np.ndarray, truth: list, rng: np.random.Generator) -> Detections:
        d = detector.detect(image)
        boxes = np.asarray(d.boxes, dtype=float).reshape(-1, 4)
        ids = np.asarray(d.class_ids, dtype=int).reshape(-1)
        names = list(d.class_names)
        if len(names) != len(boxes):  # a vocabulary indexed by class id rather than a name per box
            names = [names[i] for i in ids]
        return Detections(boxes, np.asarray(d.scores, dtype=float).reshape(-1), ids, tuple(names))

    return detect


def ours() -> Step:
    tracker = BoxTracker()

    def step(d: Detections) -> dict[str, Output]:
        result = tracker.update(d.boxes, d.scores, d.class_ids, d.class_names)
        out = {}
        for column, tracks in (
            ("ours", result.tracks),
            ("ours-seen", [t for t in result.tracks if t.misses == 0]),
        ):
            ids = np.array([t.track_id for t in tracks], dtype=int)
            out[column] = ids, np.array([t.box for t in tracks], dtype=float).reshape(-1, 4)
        return out

    return step


def sort() -> Step:
    tracker = SortTracker()
    return lambda d: {"sort": tracker.update(d.boxes)}


TRACKERS: dict[str, Callable[[], Step]] = {"ours": ours, "sort": sort}
COLUMNS = ("ours", "ours-seen", "sort")


def drive_frames(name: str, seed: int, n_frames: int) -> Iterator[tuple[np.ndarray, list]]:
    for frame in synthesize(make_scenario(name, seed=seed, n_frames=n_frames)):
        yield frame.image, [o for o in frame.ground_truth.objects if o.visible]


def run_drive(
    name: str, seed: int, n_frames: int, source: Source
) -> tuple[dict[str, mm.MOTAccumulator], dict[str, float], int]:
    """Accumulators and per-frame ms of every tracker on one drive, and its number of detections."""
    rng = np.random.default_rng([seed, SCENARIOS.index(name) if name in SCENARIOS else 99])
    steps = {k: make() for k, make in TRACKERS.items()}
    accs = {c: mm.MOTAccumulator(auto_id=True) for c in COLUMNS}
    seconds = dict.fromkeys(COLUMNS, 0.0)
    frames = n_detections = 0
    for image, truth in drive_frames(name, seed, n_frames):
        dets = source(image, truth, rng)
        n_detections += len(dets.boxes)
        gt_ids = [o.track_id for o in truth]
        gt_boxes = np.array([o.box_xyxy for o in truth], dtype=float).reshape(-1, 4)
        for step in steps.values():
            t0 = time.perf_counter()
            outputs = step(dets)
            elapsed = time.perf_counter() - t0
            for column, (ids, boxes) in outputs.items():
                seconds[column] += elapsed
                distance = 1.0 - iou_matrix(gt_boxes, boxes)
                distance[distance > MAX_DISTANCE] = np.nan
                accs[column].update(gt_ids, ids.tolist(), distance)
        frames += 1
    return accs, {c: 1e3 * s / max(frames, 1) for c, s in seconds.items()}, n_detections


def table(title: str, summaries: dict[str, dict[str, float]], ms: dict[str, float]) -> str:
    names = list(summaries)
    lines = [title, f"  {'metric':<22}" + "".join(f"{n:>10}" for n in names)]
    for metric in METRICS:
        cells = []
        for n in names:
            value = summaries[n][metric]
            if metric == "motp":
                value = 1.0 - value
            is_int = metric.startswith("num_") or metric == "mostly_tracked"
            cells.append(f"{int(value):>10d}" if is_int else f"{value:>10.3f}")
        lines.append(f"  {LABELS[metric]:<22}" + "".join(cells))
    lines.append(f"  {'ms/frame':<22}" + "".join(f"{ms[n]:>10.3f}" for n in names))
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--detections", choices=("auto", "detector", "noisy-truth"), default="auto")
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS))
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--frames", type=int, default=150)
    args = parser.parse_args()

    source: Source | None = noisy_truth
    mode = "noisy-truth"
    if args.detections in ("auto", "detector"):
        found = detector_source()
        if found is not None:
            source, mode = found, "detector"
        elif args.detections == "detector":
            parser.error("the detector (replay.models, stages.detector) is not importable")
    print(f"detections: {mode}; {args.frames} frames per drive; metrics at IoU >= {1 - MAX_DISTANCE:g}\n")

    metrics_host = mm.metrics.create()
    all_accs: dict[str, list[mm.MOTAccumulator]] = {c: [] for c in COLUMNS}
    all_names: list[str] = []
    total_ms = dict.fromkeys(COLUMNS, 0.0)
    for name in args.scenarios:
        for seed in args.seeds:
            accs, ms, n_det = run_drive(name, seed, args.frames, source)
            summaries = {
                k: metrics_host.compute(acc, metrics=METRICS, name=k).iloc[0].to_dict()
                for k, acc in accs.items()
            }
            print(table(f"{name} seed {seed} ({n_det} detections)", summaries, ms), end="\n\n")
            for c in COLUMNS:
                all_accs[c].append(accs[c])
                total_ms[c] += ms[c]
            all_names.append(f"{name}/{seed}")
    overall = {}
    for k, accs in all_accs.items():
        frame = metrics_host.compute_many(accs, metrics=METRICS, names=all_names, generate_overall=True)
        overall[k] = frame.loc["OVERALL"].to_dict()
    mean_ms = {k: v / max(len(all_names), 1) for k, v in total_ms.items()}
    print(table(f"total ({len(all_names)} drives, detections: {mode})", overall, mean_ms))


if __name__ == "__main__":
    main()
