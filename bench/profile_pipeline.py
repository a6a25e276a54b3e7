"""Where a variant's time goes: cProfile over its stages (and, with --log, their logging).

    python bench/profile_pipeline.py [RECORDING] --variant improved [--frames 100] [--log] [--top 25]

Prints the functions with the most time of their own (tottime) and the stages' cumulative times,
the profile issue 12 asks for beside each missed target. Profiling slows Python code more than
OpenCV and numpy calls, so read shares, and take absolute times from bench_perf.py.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import sys
from pathlib import Path

import rerun as rr

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from replay.pipeline import Pipeline  # noqa: E402
from replay.readers import open_recording  # noqa: E402
from replay.rerun_log import CAMERA_ENTITY, ImageStreams, ResultLogger, set_frame_time  # noqa: E402
from replay.variants import load_variant  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("recording", nargs="?", default=str(ROOT / "recordings" / "synth_shaky.mcap"))
    parser.add_argument("--variant", default="improved")
    parser.add_argument("--frames", type=int, default=100)
    parser.add_argument("--log", action="store_true", help="profile the logging as well")
    parser.add_argument("--top", type=int, default=25)
    args = parser.parse_args()
    recording = open_recording(args.recording)
    pipeline = Pipeline(load_variant(args.variant), recording.camera)
    frames = list(recording.frames(0, args.frames))
    rec = rr.RecordingStream("adas_replay_profile")
    memory = rec.memory_recording()
    images = ImageStreams(rec)
    logger = ResultLogger(rec, images)
    profile = cProfile.Profile()
    for frame in frames:
        profile.enable()
        results = pipeline.process(frame)
        if args.log:
            set_frame_time(rec, frame)
            images.log(CAMERA_ENTITY, frame.image, frame.jpeg, frame.video)
            for stage, result in results.items():
                logger.log(f"/{args.variant}/{stage}", result)
        profile.disable()
        memory.drain_as_bytes()
    stats = pstats.Stats(profile)
    per_frame = 1e3 / len(frames)
    print(f"{Path(args.recording).name}, {args.variant}, {len(frames)} frames; ms per frame")
    print(f"{'own':>8} {'cumul':>8}  function")
    rows = sorted(stats.stats.items(), key=lambda kv: kv[1][2], reverse=True)[: args.top]  # type: ignore[attr-defined]
    for (path, line, name), (_, _, own, cumulative, _) in rows:
        where = Path(path).name if path != "~" else ""
        print(f"{own * per_frame:8.2f} {cumulative * per_frame:8.2f}  {where}:{line} {name}")


if __name__ == "__main__":
    main()
