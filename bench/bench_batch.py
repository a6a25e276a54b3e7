"""``replay batch`` on a local Ray cluster against one process replaying the same drives one
after another, on this machine's cores.

    python bench/bench_batch.py [--workers 2] [--frames 90] [--variant original --variant improved]

Drives: the bundled recordings (``recordings/*.mcap``), the first ``--frames`` of each. The
single-process baseline calls the same per-drive function (replay, then score) in a loop; the
batch time includes starting Ray and its workers' imports, as a user pays them.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def main() -> int:
    from replay.batch import find_drives, replay_drive, run_batch

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--frames", type=int, default=90)
    parser.add_argument("--variant", action="append", dest="variants")
    args = parser.parse_args()
    variants = args.variants or ["original", "improved"]
    drives = find_drives([ROOT / "recordings"])
    frames = (0, args.frames)
    with tempfile.TemporaryDirectory() as tmp:
        began = time.perf_counter()
        for drive in drives:
            replay_drive(str(drive), variants, str(Path(tmp) / f"{drive.stem}.rrd"), frames, [])
        single = time.perf_counter() - began
        began = time.perf_counter()
        result = run_batch(drives, Path(tmp) / "batch", variants, workers=args.workers, frames=frames)
        batch = time.perf_counter() - began
    total = sum(r.get("frames", 0) or 0 for r in result.rows)
    print(f"{len(drives)} drives x {args.frames} frames, variants {', '.join(variants)}")
    print(f"{'how':34} {'seconds':>8} {'frames/s':>9} {'speedup':>8}")
    print(f"{'one process, drives in turn':34} {single:8.1f} {total / single:9.1f} {1.0:8.2f}")
    label = f"replay batch, Ray, {args.workers} workers"
    print(f"{label:34} {batch:8.1f} {total / batch:9.1f} {single / batch:8.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
