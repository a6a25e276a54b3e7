"""Write video clips resized by a factor, to check a stack at other resolutions on the same footage.

    python scripts/resize_clips.py ../shared/data/dev-only/*.mp4 --scale 2 -o out/x2
    .venv/bin/replay eval out/x2/*.mp4 --labels ../shared/data/dev-only/collision_labels.csv ...

Each frame is resized (bicubic when enlarging, area averaging when shrinking) and written as
MPEG-4 at the clip's own frame rate, under the clip's own file name, so the labels still match.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import cv2


def resize_clip(source: Path, target: Path, scale: float) -> int:
    """Writes ``source`` resized by ``scale`` to ``target``; returns the frames written."""
    capture = cv2.VideoCapture(str(source))
    if not capture.isOpened():
        raise ValueError(f"{source}: not a readable video")
    fps = capture.get(cv2.CAP_PROP_FPS) or 30.0
    writer = None
    count = 0
    interpolation = cv2.INTER_CUBIC if scale > 1 else cv2.INTER_AREA
    while True:
        ok, image = capture.read()
        if not ok:
            break
        size = (max(1, round(image.shape[1] * scale)), max(1, round(image.shape[0] * scale)))
        if writer is None:
            writer = cv2.VideoWriter(str(target), cv2.VideoWriter_fourcc(*"mp4v"), fps, size)
        writer.write(cv2.resize(image, size, interpolation=interpolation))
        count += 1
    if writer is not None:
        writer.release()
    return count


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("clips", type=Path, nargs="+")
    parser.add_argument("--scale", type=float, default=2.0)
    parser.add_argument("-o", "--output", type=Path, required=True)
    args = parser.parse_args()
    if args.scale <= 0:
        print("resize_clips: --scale must be positive", file=sys.stderr)
        return 2
    args.output.mkdir(parents=True, exist_ok=True)
    for clip in args.clips:
        try:
            frames = resize_clip(clip, args.output / clip.name, args.scale)
        except ValueError as exc:
            print(f"resize_clips: {exc}", file=sys.stderr)
            return 2
        print(f"{args.output / clip.name}: {frames} frames")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
