"""Memory on a long drive: a drive of ``--minutes`` (default 30 min at 30 fps, 54,000 frames)
written to one MCAP, its first minute rendered and then looped with time running on (rendering
costs 40 ms a frame; the reader, the stages and the writer see 54,000 distinct frames of one
file), then replayed by ``replay run`` in a child process whose RSS is sampled
every few seconds. Flat RSS means the reader streams, the runner keeps no per-frame state and
the .rrd writer holds nothing per chunk beyond its index.

    python bench/bench_soak.py [--minutes 30] [--variant original] [--keep DIR]

Prints RSS at the first sample after start-up, at 10 %, 50 % and the end, and the fitted slope
in MB per 10,000 frames.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import psutil

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def _loop_drive(source: Path, output: Path, frames: int) -> None:
    """``source`` repeated until ``frames``, its JPEGs copied as they are, time running on."""
    from dataclasses import replace

    from replay.mcap_writer import DriveWriter
    from replay.readers import open_recording

    recording = open_recording(source)
    period_ns = round(1e9 / recording.fps)
    with DriveWriter(output, recording.camera, fps=recording.fps, source="soak") as writer:
        count = 0
        while count < frames:
            for frame in recording.frames():
                if count == frames:
                    break
                truth = frame.ground_truth
                if truth is not None:
                    truth = replace(truth, frame_index=count)
                writer.write_frame(count * period_ns, jpeg=frame.jpeg, ground_truth=truth)
                count += 1


def main() -> int:
    from replay.synth import make_scenario
    from replay.synth_io import write_synthetic_drive

    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--minutes", type=float, default=30.0)
    parser.add_argument("--variant", default="original")
    parser.add_argument("--keep", type=Path, help="write the drive and the .rrd here (default: a temp dir)")
    parser.add_argument("--every", type=float, default=5.0, help="seconds between RSS samples")
    args = parser.parse_args()
    frames = round(args.minutes * 60 * 30)
    with tempfile.TemporaryDirectory() as tmp:
        folder = args.keep or Path(tmp)
        folder.mkdir(parents=True, exist_ok=True)
        drive, rrd = folder / "soak.mcap", folder / "soak.rrd"
        began = time.perf_counter()
        if not (args.keep and drive.is_file()):  # --keep: a drive rendered before is reused
            loop = drive.with_name("loop.mcap")
            write_synthetic_drive(make_scenario("shaky", seed=7, n_frames=min(frames, 1800)), loop)
            _loop_drive(loop, drive, frames)
        print(
            f"rendered {frames} frames ({drive.stat().st_size / 2**20:.0f} MiB) "
            f"in {time.perf_counter() - began:.0f} s"
        )
        command = [
            sys.executable,
            "-m",
            "replay",
            "run",
            str(drive),
            "--variant",
            args.variant,
            "-o",
            str(rrd),
            "--no-progress",
        ]
        # The child's output goes to a file: a pipe nobody reads while it runs would fill and block it.
        log_path = folder / "soak.log"
        log = open(log_path, "w")  # noqa: SIM115 - closed below, after the child ends
        child = subprocess.Popen(command, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT, text=True)
        process = psutil.Process(child.pid)
        samples: list[tuple[float, float]] = []  # (seconds, RSS MB)
        began = time.perf_counter()
        while child.poll() is None:
            try:
                samples.append((time.perf_counter() - began, process.memory_info().rss / 2**20))
            except psutil.NoSuchProcess:
                break
            time.sleep(args.every)
        child.wait()
        log.close()
        seconds = time.perf_counter() - began
        output_lines = log_path.read_text().splitlines()
        if child.returncode != 0:
            print("\n".join(output_lines[-20:]), file=sys.stderr)
            return child.returncode
        print(
            f"  the run printed {len(output_lines)} lines; "
            f"the last: {output_lines[-1] if output_lines else ''}"
        )
        fps = frames / seconds
        print(
            f"replayed {frames} frames through {args.variant} in {seconds:.0f} s ({fps:.1f} fps), "
            f".rrd {rrd.stat().st_size / 2**30:.2f} GiB"
        )
        samples = [s for s in samples if s[1] > 0]  # a last sample of the exited child reads 0
        t = np.array([s[0] for s in samples])
        rss = np.array([s[1] for s in samples])
        # Past start-up (imports, first chunks) and before the end, where the run reads its own
        # scalars back to score its markers (memory in proportion to the drive's scalars, not images).
        steady = (t > 10.0) & (t < 0.95 * t[-1])
        frame_at = t * fps
        slope = np.polyfit(frame_at[steady], rss[steady], 1)[0] * 10_000 if steady.sum() > 2 else float("nan")
        # The runner's flushes space out over its first 7 minutes (replay/runner.py,
        # flush_interval_s); from then on what waits in memory for a flush no longer grows.
        settled = (t > min(420.0, 0.25 * t[-1])) & (t < 0.95 * t[-1])
        late = (
            np.polyfit(frame_at[settled], rss[settled], 1)[0] * 10_000 if settled.sum() > 2 else float("nan")
        )
        for label, fraction in (("start", 0.0), ("10 %", 0.1), ("25 %", 0.25), ("50 %", 0.5), ("95 %", 0.95)):
            i = min(len(rss) - 1, int(np.searchsorted(t, 10.0 + fraction * (t[-1] - 10.0))))
            print(f"  RSS at {label:5} (frame ~{frame_at[i]:6.0f}): {rss[i]:7.1f} MB")
        print(f"  slope from start-up to 95 %: {slope:+.1f} MB per 10,000 frames; peak {rss.max():.1f} MB")
        print(f"  slope once the flush interval has settled, to 95 %: {late:+.1f} MB per 10,000 frames")
        print("  (the last 5 %: the run reads its own .rrd back to score its markers)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
