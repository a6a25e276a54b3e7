"""The size of a bug report: a 10 s slice of a 1280x720 drive at 30 fps, both seed-000 variants.

    python bench/bench_report_size.py [--seconds 10]

Renders a 720p shaky drive (the slice plus the 2 s seed 000 needs to settle), writes a report of
the last ``--seconds`` and prints its size, split by what takes the room.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def main() -> int:
    import rerun as rr

    from replay.cli import main as replay_main
    from replay.synth import make_scenario
    from replay.synth_io import write_synthetic_drive

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seconds", type=float, default=10.0)
    args = parser.parse_args()
    fps = 30
    settle = 60  # seed 000's settle_s = 2 s
    frames = int(args.seconds * fps)
    with tempfile.TemporaryDirectory() as tmp:
        scenario = make_scenario("shaky", seed=1, n_frames=settle + frames)
        scenario = replace(scenario, camera=scenario.camera.with_size(1280, 720))
        drive = Path(tmp) / "shaky720.mcap"
        write_synthetic_drive(scenario, drive)
        report = Path(tmp) / "bug.rrd"
        began = time.perf_counter()
        code = replay_main(
            ["report", str(drive), "--frames", f"{settle}:{settle + frames}", "-o", str(report)]
        )
        seconds = time.perf_counter() - began
        if code != 0:
            return code
        size = report.stat().st_size
        print(
            f"report of {args.seconds:.0f} s at 1280x720 ({frames} frames + {settle} to settle), "
            f"2 variants: {size / 2**20:.1f} MiB, written in {seconds:.1f} s"
        )
        import warnings

        warnings.simplefilter("ignore")
        sizes: dict[str, int] = {}
        for chunk in rr.chunk.RrdReader(str(report)).stream():
            path = str(chunk.entity_path)
            key = "/".join(path.split("/")[:4]) if not path.startswith("/camera") else "/camera"
            sizes[key] = sizes.get(key, 0) + chunk.to_record_batch().nbytes
        total = sum(sizes.values())
        for key, n in sorted(sizes.items(), key=lambda x: -x[1])[:8]:
            print(f"  {key:45s} {n / 2**20:7.1f} MiB ({100 * n / total:4.1f} %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
