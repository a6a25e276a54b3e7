"""The camera logged as JPEG per frame (the default) against H.264 VideoStream (``replay run
--video``): .rrd size per minute of 720p and the cost in ms per frame, side by side in one run.

    python bench/bench_video.py [--seconds 10]

Clips: the real 1280x720 Udacity vehicle clip (38 frames, looped), the real 960x540 lane clip
scaled to 1280x720, and a rendered 720p shaky drive. Each frame is encoded and logged to its
own .rrd holding only the camera, so the numbers are the camera's alone; the time is encoding
plus logging (decoding the source is common to both and left out).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
SHARED_VIDEO = ROOT.parent / "shared" / "data" / "video"


def _clip(path: Path, frames: int) -> tuple[list[np.ndarray], float]:
    capture = cv2.VideoCapture(str(path))
    fps = capture.get(cv2.CAP_PROP_FPS) or 25.0
    source = []
    while True:
        ok, image = capture.read()
        if not ok:
            break
        source.append(cv2.resize(image, (1280, 720), interpolation=cv2.INTER_LINEAR))
    capture.release()
    return [source[i % len(source)] for i in range(frames)], fps


def _rendered(frames: int) -> tuple[list[np.ndarray], float]:
    from replay.synth import make_scenario
    from replay.synth.render import synthesize

    scenario = make_scenario("shaky", seed=1, n_frames=frames)
    scenario = replace(scenario, camera=scenario.camera.with_size(1280, 720))
    return [frame.image for frame in synthesize(scenario)], scenario.fps


def _log(images: list[np.ndarray], fps: float, video: bool, output: Path) -> float:
    """Seconds spent encoding and logging ``images`` into ``output``."""
    import rerun as rr

    from replay.frames import Frame
    from replay.rerun_log import ImageStreams, set_frame_time

    rec = rr.RecordingStream("bench_video", recording_id="bench")
    rec.save(str(output))
    streams = ImageStreams(rec, video=video, fps=fps)
    began = time.perf_counter()
    for index, image in enumerate(images):
        set_frame_time(rec, Frame(index, round(index * 1e9 / fps), image))
        streams.log("/camera", image)
    streams.close()
    rec.flush()
    seconds = time.perf_counter() - began
    rec.disconnect()
    return seconds


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seconds", type=float, default=10.0)
    args = parser.parse_args()
    clips = {}
    for name in ("udacity_vehdet_test_video", "udacity_solidWhiteRight"):
        path = SHARED_VIDEO / f"{name}.mp4"
        if path.is_file():
            fps = cv2.VideoCapture(str(path)).get(cv2.CAP_PROP_FPS) or 25.0
            clips[f"{name} (real, 720p)"] = _clip(path, round(args.seconds * fps))
    clips["synth shaky (rendered, 720p)"] = _rendered(round(args.seconds * 30))
    print(f"{'clip':36} {'camera as':10} {'ms/frame':>9} {'fps':>7} {'MiB/min':>8} {'ratio':>6}")
    with tempfile.TemporaryDirectory() as tmp:
        for name, (images, fps) in clips.items():
            sizes = {}
            for video in (False, True):
                output = Path(tmp) / f"{video}.rrd"
                seconds = _log(images, fps, video, output)
                minutes = len(images) / fps / 60
                sizes[video] = output.stat().st_size / 2**20 / minutes
                label = "H.264" if video else "JPEG q85"
                ratio = f"{sizes[False] / sizes[True]:.1f}x" if video else ""
                print(
                    f"{name:36} {label:10} {seconds / len(images) * 1e3:9.2f} {len(images) / seconds:7.1f} "
                    f"{sizes[video]:8.1f} {ratio:>6}"
                )
    return 0


if __name__ == "__main__":
    sys.exit(main())
