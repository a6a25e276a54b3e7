"""Every stack's speed in one run, in the shape of seed 001's Table 4, each figure beside its
baseline and the target of issue 12.

    python bench/bench_perf.py [--frames 76] [--sizes 1280x720 640x480] [--stacks looming blindspot cascade]

Frames: the real Udacity clip with two cars ahead (recordings/udacity_vehdet_test_video.mcap,
38 frames at 1280x720), played forward then backward (no scene cut) to ``--frames``, and resized
for each size. Every variant sees the same decoded frames, in one process, after two warm-up
frames. Per variant: each stage's median and p95 ms, its logging's median (real rerun-sdk into a
memory sink, drained as it goes: encoding and chunking, no disk), the stages' total, the fps of
stages alone and with logging (decode and the camera's JPEG included), and the RSS peak above
the process's start. Baselines measured on the same frames in the same run:

- decode alone: reading and JPEG-decoding the recording (the ceiling of any stack);
- vidstab (GFTT + smoothing window, the usual Python stabiliser) beside seed 000's
  global motion + stabilisation;
- a SORT-style tracker (bench/sort_baseline.py) on seed 001's detections beside its tracker;
- OpenCV's own Haar cascade (haarcascade_frontalface_default.xml, 24x24, 25 stages) with the
  same detectMultiScale settings beside seed 002's cascades;
- a naive logger (one ``rr.log`` per item: every box, point and scalar its own call, images
  raw) beside each stack's logging.
"""

from __future__ import annotations

import argparse
import dataclasses
import io
import re
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import psutil
import rerun as rr

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from sort_baseline import SortTracker  # noqa: E402

from replay.frames import Frame  # noqa: E402
from replay.pipeline import Pipeline  # noqa: E402
from replay.readers import open_recording  # noqa: E402
from replay.rerun_log import (  # noqa: E402
    CAMERA_ENTITY,
    ImageStreams,
    ResultLogger,
    ScalarColumns,
    set_frame_time,
)
from replay.stacks.base import FrameContext  # noqa: E402
from replay.variants import load_variant  # noqa: E402

CLIP = ROOT / "recordings" / "udacity_vehdet_test_video.mcap"
STACKS = {
    "looming": ("seed 000", ["original", "improved", "improved_ttc"]),
    "blindspot": ("seed 001", ["bsd_baseline", "bsd_proposed"]),
    "cascade": ("seed 002", ["vj_passive", "vj_active"]),
}
# Issue 12's stage-level targets on this machine (2 cores), per variant: (text, check) where check
# takes the variant's {stage: median ms} and its logging ms. The end-to-end targets (seed 001 >= 60
# fps, the A/B run >= 45 fps, startup) are checked by the ``replay run`` section at the end.
TARGETS = {
    ("looming", "1280x720"): (
        "stages <= 6 ms, logging <= 3 ms",
        lambda stages, logging: sum(stages.values()) <= 6.0 and logging <= 3.0,
        lambda stages, logging: f"stages {sum(stages.values()):.1f} ms, logging {logging:.1f} ms",
    ),
    ("blindspot", "1280x720"): (
        "lanes <= 3 ms",
        lambda stages, logging: stages["lanes"] <= 3.0,
        lambda stages, logging: f"lanes {stages['lanes']:.2f} ms",
    ),
    ("cascade", "640x480"): (
        "cascade + LK >= 60 fps",
        lambda stages, logging: 1e3 / (stages["cascade"] + stages["tracking"]) >= 60.0,
        lambda stages, logging: f"{1e3 / (stages['cascade'] + stages['tracking']):.1f} fps",
    ),
}
WARM_UP = 2


def frames_at(size: tuple[int, int], count: int) -> tuple[list[Frame], Any, list[float]]:
    """The clip's frames forward then backward to ``count``, at ``size``; and decode ms per frame."""
    recording = open_recording(CLIP)
    decode: list[float] = []
    source: list[Frame] = []
    reader = recording.frames()
    while True:
        began = time.perf_counter()
        frame = next(reader, None)
        if frame is None:
            break
        decode.append((time.perf_counter() - began) * 1e3)
        source.append(frame)
    order = source + source[-2:0:-1]
    width, height = size
    period = round(1e9 / (recording.fps or 30.0))
    frames = []
    for i in range(count):
        image = order[i % len(order)].image
        if image.shape[1] != width or image.shape[0] != height:
            image = cv2.resize(image, size, interpolation=cv2.INTER_AREA)
        frames.append(Frame(i, i * period, image))
    return frames, recording.camera.with_size(width, height), decode


def median(values: list[float]) -> float:
    return statistics.median(values[WARM_UP:] or values)


def p95(values: list[float]) -> float:
    kept = values[WARM_UP:] or values
    return float(np.percentile(kept, 95))


class NaiveLogger:
    """The baseline logger: one ``rr.log`` per item (box, point, scalar), images raw."""

    def __init__(self, rec: rr.RecordingStream) -> None:
        self.rec = rec

    def log(self, path: str, value: Any) -> None:
        if dataclasses.is_dataclass(value) and not isinstance(value, type):
            for field in dataclasses.fields(value):
                self.log(f"{path}/{field.name}", getattr(value, field.name))
        elif isinstance(value, np.ndarray):
            if value.ndim >= 2 and value.shape[0] > 16 and value.shape[1] > 16:  # an image or mask
                image = value.astype(np.uint8) * 255 if value.dtype == bool else value
                if image.dtype != np.uint8:
                    image = np.clip(image, 0, 255).astype(np.uint8)
                self.rec.log(path, rr.Image(image))
            elif value.ndim == 2 and value.shape[1] == 4:
                for i, box in enumerate(value):
                    self.rec.log(f"{path}/{i}", rr.Boxes2D(array=[box], array_format=rr.Box2DFormat.XYXY))
            elif value.ndim == 2 and value.shape[1] == 2:
                for i, point in enumerate(value):
                    self.rec.log(f"{path}/{i}", rr.Points2D([point]))
            elif value.ndim == 1 and value.size <= 64 and np.issubdtype(value.dtype, np.number):
                for i, number in enumerate(value):
                    self.rec.log(f"{path}/{i}", rr.Scalars(float(number)))
        elif isinstance(value, (list, tuple)):
            if len(value) == 4 and all(isinstance(v, (int, float)) for v in value):
                self.rec.log(path, rr.Boxes2D(array=[value], array_format=rr.Box2DFormat.XYXY))
            else:
                for i, item in enumerate(value[:64]):
                    self.log(f"{path}/{i}", item)
        elif isinstance(value, dict):
            for key, item in list(value.items())[:64]:
                self.log(f"{path}/{key}", item)
        elif isinstance(value, (bool, int, float, np.floating, np.integer)) and np.isfinite(float(value)):
            self.rec.log(path, rr.Scalars(float(value)))


def time_variant(name: str, frames: list[Frame], camera: Any) -> dict[str, Any]:
    pipeline = Pipeline(load_variant(name), camera)
    rec = rr.RecordingStream("adas_replay_bench_perf")
    memory = rec.memory_recording()
    scalars = ScalarColumns(rec)  # as replay run logs into a file: scalars as columns per flush
    images = ImageStreams(rec)
    logger = ResultLogger(scalars, images)  # type: ignore[arg-type]
    naive_rec = rr.RecordingStream("adas_replay_bench_naive")
    naive_memory = naive_rec.memory_recording()
    naive = NaiveLogger(naive_rec)
    stage_ms: dict[str, list[float]] = defaultdict(list)
    log_ms: dict[str, list[float]] = defaultdict(list)
    camera_ms: list[float] = []
    naive_ms: list[float] = []
    process = psutil.Process()
    start_rss = peak_rss = process.memory_info().rss
    for frame in frames:
        ctx = FrameContext(frame, camera)
        for stage, run in pipeline.stages:
            began = time.perf_counter()
            ctx.results[stage] = run(ctx)
            stage_ms[stage].append((time.perf_counter() - began) * 1e3)
        set_frame_time(rec, frame)
        scalars.set_frame(frame)
        began = time.perf_counter()
        images.log(CAMERA_ENTITY, frame.image)
        camera_ms.append((time.perf_counter() - began) * 1e3)
        for stage, result in ctx.results.items():
            began = time.perf_counter()
            logger.log(f"/{name}/{stage}", result)
            log_ms[stage].append((time.perf_counter() - began) * 1e3)
        set_frame_time(naive_rec, frame)
        began = time.perf_counter()
        naive_rec.log("/camera", rr.Image(frame.image, color_model="BGR"))
        for stage, result in ctx.results.items():
            naive.log(f"/{name}/{stage}", result)
        naive_ms.append((time.perf_counter() - began) * 1e3)
        if frame.index % 10 == 0:
            began = time.perf_counter()
            scalars.flush()  # its cost shared out over the frames since the last flush
            log_ms["(scalar columns, per frame)"].append((time.perf_counter() - began) * 1e3 / 10)
            memory.drain_as_bytes()
            naive_memory.drain_as_bytes()
        peak_rss = max(peak_rss, process.memory_info().rss)
    memory.drain_as_bytes()
    naive_memory.drain_as_bytes()
    return {
        "stage_ms": stage_ms,
        "log_ms": log_ms,
        "camera_ms": camera_ms,
        "naive_ms": naive_ms,
        "peak_rss_mb": (peak_rss - start_rss) / 2**20,
        "pipeline": pipeline,
    }


def vidstab_ms(frames: list[Frame]) -> float | None:
    try:
        from vidstab import VidStab
    except ImportError:
        return None
    stabilizer = VidStab(kp_method="GFTT")
    times = []
    for frame in frames:
        began = time.perf_counter()
        stabilizer.stabilize_frame(input_frame=frame.image, smoothing_window=5, border_type="black")
        times.append((time.perf_counter() - began) * 1e3)
    return median(times)


def sort_ms(frames: list[Frame], camera: Any) -> float:
    """SORT on the detections of bsd_baseline's detector (run first, outside the time)."""
    pipeline = Pipeline(load_variant("bsd_baseline"), camera)
    detector = dict(pipeline.stages)["detector"]
    detections = [detector(FrameContext(frame, camera)).boxes for frame in frames]
    tracker = SortTracker()
    times = []
    for boxes in detections:
        began = time.perf_counter()
        tracker.update(np.asarray(boxes, np.float64).reshape(-1, 4))
        times.append((time.perf_counter() - began) * 1e3)
    return median(times)


def opencv_haar_ms(frames: list[Frame]) -> float:
    classifier = cv2.CascadeClassifier(
        str(Path(cv2.data.haarcascades) / "haarcascade_frontalface_default.xml")
    )
    times = []
    for frame in frames:
        began = time.perf_counter()
        gray = cv2.cvtColor(frame.image, cv2.COLOR_BGR2GRAY)
        classifier.detectMultiScale(gray, scaleFactor=1.1, minNeighbors=3, minSize=(20, 20))
        times.append((time.perf_counter() - began) * 1e3)
    return median(times)


def verdict(ok: bool) -> str:
    return "met" if ok else "NOT met"


def report(stack: str, size: str, decode: float, timings: dict[str, dict[str, Any]], baselines: dict) -> None:
    names = list(timings)
    label, _ = STACKS[stack]
    print(f"\n{label} ({stack}) at {size}: ms per frame, median (p95); baseline: {names[0]}")
    print(f"  {'step':<30}" + "".join(f"{n:>22}" for n in names))
    stages = list(dict.fromkeys(s for n in names for s in timings[n]["stage_ms"]))
    for stage in stages:
        cells = []
        for n in names:
            values = timings[n]["stage_ms"].get(stage)
            cells.append(f"{median(values):9.2f} ({p95(values):7.2f})" if values else f"{'-':>22}")
        print(f"  {stage:<30}" + "".join(f"{c:>22}" for c in cells))
    rows: dict[str, list[float]] = defaultdict(list)
    for n in names:
        t = timings[n]
        stages_total = sum(median(v) for v in t["stage_ms"].values())
        logging_total = sum(median(v) for v in t["log_ms"].values())
        camera = median(t["camera_ms"])
        rows["stages total"].append(stages_total)
        rows["logging its results"].append(logging_total)
        rows["logging the camera (JPEG)"].append(camera)
        rows["naive logger, same results"].append(median(t["naive_ms"]))
        rows["fps, stages + decode"].append(1e3 / (stages_total + decode))
        rows["fps, with logging"].append(1e3 / (stages_total + decode + logging_total + camera))
        rows["peak RSS above start (MB)"].append(t["peak_rss_mb"])
    for row, values in rows.items():
        print(f"  {row:<30}" + "".join(f"{v:>22.2f}" for v in values))
    print(f"  {'decode alone (baseline)':<30}{decode:>22.2f}   ({1e3 / decode:.0f} fps)")
    for row, value in baselines.items():
        if value is not None:
            print(f"  {row:<30}{value:>22.2f}")
    target = TARGETS.get((stack, size))
    if target is None:
        return
    text, check, describe = target
    for n in names:
        t = timings[n]
        stages = {stage: median(v) for stage, v in t["stage_ms"].items()}
        logging_total = sum(median(v) for v in t["log_ms"].values())
        ok = verdict(check(stages, logging_total))
        print(f"  target {text}: {n} {describe(stages, logging_total)}: {ok}")


STARTUP_CHILD = """
import sys, time
from pathlib import Path
from replay.readers import open_recording
from replay.runner import run_recording
from replay.variants import load_variant
asked = float(sys.argv[1])
def first(count):
    if count == 1:
        print(f"{time.time() - asked:.3f}", flush=True)
run_recording(open_recording(sys.argv[2]), [load_variant("original"), load_variant("improved")],
              Path(sys.argv[3]), stop=1, progress=first)
"""


# The end-to-end runs (``replay run`` into an .rrd on disk): (what, size, variants, fps target).
END_TO_END = [
    ("seed 000, the main job: original + improved", "1280x720", ["original", "improved"], 45.0),
    ("seed 000 original", "1280x720", ["original"], None),
    ("seed 000 improved", "1280x720", ["improved"], None),
    ("seed 001 bsd_baseline", "1280x720", ["bsd_baseline"], 60.0),
    ("seed 001 bsd_proposed", "1280x720", ["bsd_proposed"], 60.0),
    ("seed 002 vj_passive", "640x480", ["vj_passive"], None),
    ("seed 002 vj_active", "640x480", ["vj_active"], None),
]
END_TO_END_FRAMES = 150


def drive_at(size_text: str, folder: Path, count: int = END_TO_END_FRAMES) -> Path:
    """The clip's frames (forward, back, forward...) at ``size_text`` as an MCAP of JPEG frames,
    as a recording would hold them: the run decodes each frame as it would any drive's."""
    from replay.mcap_writer import DriveWriter

    width, height = (int(v) for v in size_text.split("x"))
    frames, camera, _ = frames_at((width, height), count)
    path = folder / f"clip_{size_text}.mcap"
    with DriveWriter(path, camera, fps=25.0, source=CLIP.name) as writer:
        for frame in frames:
            writer.write_frame(frame.timestamp_ns, frame.image)
    return path


def end_to_end() -> None:
    """``replay run`` end to end (reading, decoding, stages, logging, writing the .rrd), each
    stack's shape beside the same run on one thread (no pipelining), and the startup time."""
    import subprocess
    import tempfile

    from replay.runner import run_recording

    print(f"\nreplay run end to end, {END_TO_END_FRAMES} frames written to disk; fps, one thread = baseline:")
    print(f"  {'what':<46}{'size':>10}{'one thread':>12}{'pipelined':>11}{'speedup':>9}  target")
    with tempfile.TemporaryDirectory() as tmp:
        drives = {size: drive_at(size, Path(tmp)) for size in {size for _, size, _, _ in END_TO_END}}
        for what, size, names, target in END_TO_END:
            recording = open_recording(drives[size])
            variants = [load_variant(n) for n in names]
            fps = {}
            for parallel in (False, True):
                out = Path(tmp) / f"{'-'.join(names)}-{parallel}.rrd"
                fps[parallel] = run_recording(recording, variants, out, parallel=parallel).fps
            goal = f">= {target:.0f} fps: {verdict(fps[True] >= target)}" if target else ""
            print(
                f"  {what:<46}{size:>10}{fps[False]:12.1f}{fps[True]:11.1f}"
                f"{fps[True] / fps[False]:8.2f}x  {goal}"
            )
        began = time.time()
        child = subprocess.run(
            [sys.executable, "-c", STARTUP_CHILD, str(began), str(CLIP), str(Path(tmp) / "startup.rrd")],
            capture_output=True,
            text=True,
            cwd=ROOT,
            check=True,
        )
        startup = float(child.stdout.strip().splitlines()[-1])
        print(
            f"  startup to the first frame done (a new process, imports included): {startup:.2f} s;"
            f" target <= 1.5 s: {verdict(startup <= 1.5)}"
        )


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--frames", type=int, default=76)
    parser.add_argument("--sizes", nargs="+", default=["1280x720", "640x480"])
    parser.add_argument("--stacks", nargs="+", default=list(STACKS), choices=list(STACKS))
    parser.add_argument("--no-end-to-end", action="store_true", help="skip the replay run part")
    parser.add_argument(
        "--readme",
        action="store_true",
        help="write this run's output into README.md (between <!-- perf:begin/end -->) and "
        "docs/results/perf.md: the figures there are this bench's, never typed",
    )
    args = parser.parse_args()
    if args.readme:
        captured = io.StringIO()
        sys.stdout = _Tee(sys.__stdout__, captured)
        try:
            return _run(args)
        finally:
            sys.stdout = sys.__stdout__
            _write_figures(captured.getvalue(), " ".join(sys.argv[1:]))
    return _run(args)


class _Tee(io.TextIOBase):
    """Writes to the terminal and to a buffer."""

    def __init__(self, *streams: Any) -> None:
        self.streams = streams

    def write(self, text: str) -> int:
        for stream in self.streams:
            stream.write(text)
        return len(text)

    def flush(self) -> None:
        for stream in self.streams:
            stream.flush()


def _write_figures(output: str, arguments: str) -> None:
    """This run's output, verbatim, into docs/results/perf.md and the README's perf block."""
    command = f".venv/bin/python bench/bench_perf.py {arguments}".strip()
    block = f"Written by `{command}` ({time.strftime('%Y-%m-%d')}):\n\n```text\n{output.strip()}\n```"
    (ROOT / "docs" / "results" / "perf.md").write_text(f"# Speed: bench/bench_perf.py\n\n{block}\n")
    readme = ROOT / "README.md"
    text = readme.read_text()
    if "<!-- perf:begin -->" in text:
        text = re.sub(
            r"<!-- perf:begin -->.*?<!-- perf:end -->",
            lambda _: f"<!-- perf:begin -->\n{block}\n<!-- perf:end -->",
            text,
            flags=re.S,
        )
        readme.write_text(text)


def _run(args: argparse.Namespace) -> int:
    print(f"{CLIP.name}, {args.frames} frames (forward then backward), {psutil.cpu_count()} cores")
    for size_text in args.sizes:
        width, height = (int(v) for v in size_text.split("x"))
        frames, camera, decode_times = frames_at((width, height), args.frames)
        decode = median(decode_times)
        for stack in args.stacks:
            timings = {name: time_variant(name, frames, camera) for name in STACKS[stack][1]}
            baselines: dict[str, float | None] = {}
            if stack == "looming":
                baselines["vidstab (stabilisation)"] = vidstab_ms(frames)
            elif stack == "blindspot":
                baselines["SORT tracker (tracking)"] = sort_ms(frames, camera)
            else:
                baselines["OpenCV Haar cascade (cascade)"] = opencv_haar_ms(frames)
            report(stack, size_text, decode, timings, baselines)
    if not args.no_end_to_end:
        end_to_end()
    return 0


if __name__ == "__main__":
    sys.exit(main())
