"""The main job's shape, ``replay run`` with two variants side by side, end to end (reading,
decoding, stages, logging, writing the .rrd), with the stages one frame ahead on a worker thread
(while the main thread logs) and decoding ahead on a reader thread, against the same run done in
turn on one thread, in one process.

    python bench/bench_ab.py [RECORDING] [--frames 150] [--variant original --variant improved]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def main() -> int:
    from replay.readers import open_recording
    from replay.runner import run_recording
    from replay.variants import load_variant

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument(
        "recording", nargs="?", default=str(ROOT / "recordings" / "udacity_vehdet_test_video.mcap")
    )
    parser.add_argument("--frames", type=int, default=150)
    parser.add_argument("--variant", action="append", dest="variants")
    args = parser.parse_args()
    variants = [load_variant(v) for v in args.variants or ["original", "improved"]]
    recording = open_recording(args.recording)
    size = f"{recording.camera.width}x{recording.camera.height}"
    print(f"{recording.name} {size}, {', '.join(v.name for v in variants)}")
    print(f"{'how':40} {'ms/frame':>9} {'fps':>7} {'speedup':>8}")
    with tempfile.TemporaryDirectory() as tmp:
        base = None
        for parallel in (False, True):
            summary = run_recording(
                recording, variants, Path(tmp) / f"{parallel}.rrd", stop=args.frames, parallel=parallel
            )
            ms = summary.seconds / summary.frames * 1e3
            base = base or ms
            how = "stages a frame ahead on a thread" if parallel else "one thread, in turn (baseline)"
            print(f"{how:40} {ms:9.1f} {summary.fps:7.1f} {base / ms:8.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
