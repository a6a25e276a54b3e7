"""``replay tune``: from a save of the variant file to the first re-run frame in the recording,
and to the whole slice done, for 150 frames at 640x360 and at 1280x720 (seed 000 improved).

    python bench/bench_tune.py [--frames 150] [--saves 3]

The drive is the rendered approach at each size; each save changes T_sp. Times include the
200 ms poll that notices the save, loading and checking the file, building the stages, the
stages and the logging.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import threading
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def main() -> int:
    from replay.readers import open_recording
    from replay.synth import make_scenario
    from replay.synth_io import write_synthetic_drive
    from replay.tune import Tuner, watch

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--frames", type=int, default=150)
    parser.add_argument("--saves", type=int, default=3)
    args = parser.parse_args()
    print(f"{'size':10} {'save to first frame (s)':>24} {'save to slice done (s)':>23} {'frames':>7}")
    for width, height in ((640, 360), (1280, 720)):
        with tempfile.TemporaryDirectory() as tmp:
            scenario = make_scenario("approach", seed=0, n_frames=args.frames)
            scenario = replace(scenario, camera=scenario.camera.with_size(width, height))
            drive = Path(tmp) / "drive.mcap"
            write_synthetic_drive(scenario, drive)
            variant = Path(tmp) / "mine.toml"
            text = (ROOT / "replay" / "variants" / "improved.toml").read_text()
            variant.write_text(text)
            tuner = Tuner(
                open_recording(drive), variant, Path(tmp) / "tune.rrd", 0, args.frames, say=lambda t: None
            )
            tuner.first_run()
            done = threading.Event()
            thread = threading.Thread(target=watch, args=(tuner,), kwargs={"stop": done.is_set})
            thread.start()
            for i in range(args.saves):
                count = len(tuner.runs)
                variant.write_text(text.replace("T_sp = 0.78", f"T_sp = {0.70 - 0.02 * i:.2f}"))
                while len(tuner.runs) == count:
                    time.sleep(0.05)
            done.set()
            thread.join()
            tuner.close()
            runs = tuner.runs[1:]
            first = statistics.median(r.first_frame_s for r in runs)
            whole = statistics.median(r.done_s for r in runs)
            print(f"{f'{width}x{height}':10} {first:24.2f} {whole:23.2f} {len(tuner.frames):7d}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
