"""Per-stage milliseconds and frames per second of each variant on a drive, side by side.

    python bench/bench_pipeline.py [RECORDING] [--variant original --variant improved] [--frames N]

The first variant is the baseline the others are compared with. Times are medians over frames
(after two warm-up frames), measured in one process on the same decoded frames.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections import defaultdict
from pathlib import Path

import rerun as rr

from replay.pipeline import FrameContext, Pipeline
from replay.readers import open_recording
from replay.rerun_log import log_camera, log_result, set_frame_time
from replay.variants import load_variant

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("recording", nargs="?", default=str(ROOT / "recordings" / "synth_shaky.mcap"))
    parser.add_argument("--variant", action="append", dest="variants")
    parser.add_argument("--frames", type=int, default=200)
    args = parser.parse_args()
    bench(args.recording, args.variants or ["original", "improved"], args.frames)


def bench(recording_path: str | Path, variant_names: list[str], frame_count: int) -> dict[str, float]:
    """Runs and prints the table; returns each variant's total ms per frame (stages + logging)."""
    recording = open_recording(recording_path)
    variants = [load_variant(v) for v in variant_names]
    pipelines = [Pipeline(v, recording.camera) for v in variants]
    rec = rr.RecordingStream("adas_replay_bench")
    memory = rec.memory_recording()  # real logging and encoding, no disk I/O in the numbers
    times: dict[str, dict[str, list[float]]] = defaultdict(lambda: defaultdict(list))
    decode: list[float] = []
    log_camera_ms: list[float] = []

    frames = recording.frames(0, frame_count)
    n = 0
    while True:
        began = time.perf_counter()
        frame = next(frames, None)
        if frame is None:
            break
        decode.append((time.perf_counter() - began) * 1e3)
        set_frame_time(rec, frame)
        began = time.perf_counter()
        log_camera(rec, frame)
        log_camera_ms.append((time.perf_counter() - began) * 1e3)
        for pipeline in pipelines:
            ctx = FrameContext(frame, recording.camera)
            for stage, run in pipeline.stages:
                began = time.perf_counter()
                ctx.results[stage] = run(ctx)
                times[pipeline.variant.name][stage].append((time.perf_counter() - began) * 1e3)
                began = time.perf_counter()
                log_result(ctx.results[stage], rec, f"/{pipeline.variant.name}/{stage}")
                times[pipeline.variant.name][f"log {stage}"].append((time.perf_counter() - began) * 1e3)
        n += 1
        if n % 50 == 0:
            memory.drain_as_bytes()

    def median(values: list[float]) -> float:
        return statistics.median(values[2:] or values)

    size = f"{recording.camera.width}x{recording.camera.height}"
    print(f"{recording.path.name}: {n} frames, {size}; median ms/frame (baseline: {variants[0].name})")
    print(f"  {'read + decode':<28}{median(decode):8.2f}")
    print(f"  {'log camera (JPEG)':<28}{median(log_camera_ms):8.2f}")
    names = [v.name for v in variants]
    header = "".join(f"{name:>14}" for name in names)
    print(f"  {'stage':<28}{header}")
    stages = list(dict.fromkeys(s for v in names for s in times[v]))
    for stage in stages:
        cells = "".join(
            f"{median(times[v][stage]):14.3f}" if times[v][stage] else f"{'-':>14}" for v in names
        )
        print(f"  {stage:<28}{cells}")
    totals = {v: sum(median(t) for t in times[v].values() if t) for v in names}
    print(f"  {'all stages + their logging':<28}" + "".join(f"{totals[v]:14.3f}" for v in names))
    print(f"  {'stages fps':<28}" + "".join(f"{1e3 / max(totals[v], 1e-9):14.1f}" for v in names))
    base = totals[names[0]]
    print(f"  {'vs baseline':<28}" + "".join(f"{totals[v] / max(base, 1e-9):13.2f}x" for v in names))
    # What the machine gives at all: reading and decoding alone, the ceiling of any stack here.
    whole = {v: totals[v] + median(decode) + median(log_camera_ms) for v in names}
    print(f"  {'fps with read + log camera':<28}" + "".join(f"{1e3 / whole[v]:14.1f}" for v in names))
    print(
        f"  {'time vs read + decode alone':<28}"
        + "".join(f"{whole[v] / max(median(decode), 1e-9):13.1f}x" for v in names)
    )
    return totals


if __name__ == "__main__":
    main()
