"""The ``replay`` command: run, synth, import.

Bad input ends in one line on stderr naming the file and what is wrong, and exit code 2.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

from replay import cascade_cli
from replay.errors import InputError

BUNDLED_RECORDINGS = Path(__file__).resolve().parent.parent / "recordings"
DEFAULT_RECORDING = "synth_shaky.mcap"
DEFAULT_OUTPUT_DIR = Path("out")


def _frame_range(text: str) -> tuple[int, int | None]:
    """``A:B`` (either side may be empty) as a half-open range of frame indices."""
    try:
        first, _, last = text.partition(":")
        start = int(first) if first else 0
        stop = int(last) if last else None
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected A:B frame range, got {text!r}") from None
    if start < 0 or (stop is not None and stop <= start):
        raise argparse.ArgumentTypeError(f"empty or negative frame range {text!r}")
    return start, stop


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="replay", description="Replay ADAS camera drives into Rerun.")
    commands = parser.add_subparsers(dest="command")

    run = commands.add_parser("run", help="replay recordings through variants into an .rrd")
    run.add_argument(
        "recordings", nargs="*", help="MCAP, video file or image folder (default: a bundled drive)"
    )
    run.add_argument(
        "--variant",
        action="append",
        dest="variants",
        metavar="FILE",
        help="variant TOML file or bundled name (repeatable; default: 'default')",
    )
    run.add_argument(
        "-o",
        "--output",
        type=Path,
        help="output .rrd (one recording) or folder (several); default out/<drive>.rrd",
    )
    run.add_argument(
        "--frames",
        type=_frame_range,
        default=(0, None),
        metavar="A:B",
        help="only frames A (inclusive) to B (exclusive)",
    )
    run.add_argument("--camera", type=Path, help="camera TOML overriding the recording's calibration")
    live = run.add_mutually_exclusive_group()
    live.add_argument("--spawn", action="store_true", help="also stream to a native viewer it starts")
    live.add_argument("--serve-web", action="store_true", help="also serve a web viewer on localhost")
    live.add_argument("--connect", metavar="URL", help="also stream to a running viewer at URL")
    run.add_argument("--no-progress", action="store_true", help="no progress bar")

    synth = commands.add_parser("synth", help="render a synthetic drive with ground truth into MCAP")
    synth.add_argument("scenario", help="scenario name (see --list)", nargs="?")
    synth.add_argument("-o", "--output", type=Path, help="output .mcap (default <scenario>.mcap)")
    synth.add_argument("--seed", type=int, default=0)
    synth.add_argument(
        "--frames", type=int, dest="n_frames", help="number of frames (default: the scenario's)"
    )
    synth.add_argument("--weather", choices=["sunny", "overcast", "foggy"])
    synth.add_argument("--list", action="store_true", help="list the scenarios")

    imp = commands.add_parser("import", help="convert a video into MCAP with Foxglove schemas")
    imp.add_argument("video", type=Path)
    imp.add_argument("--camera", type=Path, help="camera TOML (default: sidecar or a 60 degree estimate)")
    imp.add_argument("-o", "--output", type=Path, required=True)
    imp.add_argument("--frames", type=_frame_range, default=(0, None), metavar="A:B")
    cascade_cli.add_commands(commands)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    command = args.command or "run"
    if args.command is None:
        args = parser.parse_args(["run", *(argv or [])])
    try:
        if command == "run":
            return _run(args)
        if command == "synth":
            return _synth(args)
        if command in cascade_cli.COMMANDS:
            return cascade_cli.run(args)
        return _import(args)
    except InputError as exc:
        print(f"replay: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("replay: interrupted", file=sys.stderr)
        return 130


def _run(args: argparse.Namespace) -> int:
    from replay.pipeline import Pipeline
    from replay.readers import open_recording
    from replay.runner import LiveSink, run_recording
    from replay.variants import load_variant

    paths = [Path(p) for p in args.recordings] or [BUNDLED_RECORDINGS / DEFAULT_RECORDING]
    variants = [load_variant(v) for v in (args.variants or ["improved"])]
    names = [v.name for v in variants]
    if len(set(names)) != len(names):
        raise InputError(variants[0].source, f"two variants share a name: {', '.join(names)}")
    for variant in variants:
        Pipeline(variant)  # checks every stage table: bad configuration fails before any output
    recordings = [open_recording(p, args.camera) for p in paths]  # so does bad input
    if args.output is not None and len(recordings) > 1 and args.output.suffix == ".rrd":
        raise InputError(args.output, "several recordings need an output folder, not one .rrd file")
    live = None
    if args.spawn:
        if sys.platform.startswith("linux") and not (
            os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
        ):
            print(
                "replay: error: --spawn needs a display (no DISPLAY or WAYLAND_DISPLAY); "
                "use --serve-web, or open the .rrd on a machine with one",
                file=sys.stderr,
            )
            return 2
        live = LiveSink("spawn")
    elif args.serve_web:
        live = LiveSink("serve-web")
    elif args.connect:
        live = LiveSink("connect", url=args.connect)
    status = 0
    for recording in recordings:
        if args.output is None:
            output = DEFAULT_OUTPUT_DIR / f"{recording.name}.rrd"
        elif args.output.suffix == ".rrd":
            output = args.output
        else:
            output = args.output / f"{recording.name}.rrd"
        start, stop = args.frames
        total = recording.frame_count
        if total is not None:
            total = max(0, min(total, stop if stop is not None else total) - start)
        with _progress_bar(total, recording.name, disabled=args.no_progress) as progress:
            summary = run_recording(
                recording, variants, output, start=start, stop=stop, live=live, progress=progress
            )
        if summary.frames == 0:
            print(
                f"replay: warning: {recording.path}: no frames in range {start}:{stop or ''}", file=sys.stderr
            )
        state = "interrupted after" if summary.interrupted else "replayed"
        print(
            f"{recording.name}: {state} {summary.frames} frames through {', '.join(names)} "
            f"in {summary.seconds:.1f} s ({summary.fps:.1f} fps)\n"
            f"  wrote {summary.output}\n  open it with: rerun {summary.output}"
            + (f"\n  live at: {summary.live_url}" if summary.live_url else ""),
            file=sys.stderr,
        )
        if summary.interrupted:
            status = 130
            break
    return status


@contextmanager
def _progress_bar(total: int | None, label: str, disabled: bool) -> Iterator[Callable[[int], None]]:
    """A tqdm bar on stderr (when it is a terminal), fed with the count of frames done."""
    from tqdm import tqdm

    with tqdm(
        total=total,
        desc=label,
        unit="frame",
        file=sys.stderr,
        disable=disabled or not sys.stderr.isatty(),
        leave=False,
    ) as bar:
        yield lambda count: bar.update(count - bar.n)


def _synth(args: argparse.Namespace) -> int:
    from replay.synth import SCENARIOS, make_scenario
    from replay.synth_io import write_synthetic_drive

    if args.list or not args.scenario:
        print("\n".join(sorted(SCENARIOS)))
        return 0 if args.list else 2
    if args.scenario not in SCENARIOS:
        print(
            f"replay: error: unknown scenario {args.scenario!r}; known: {', '.join(sorted(SCENARIOS))}",
            file=sys.stderr,
        )
        return 2
    overrides = {"weather": args.weather} if args.weather else {}
    scenario = make_scenario(args.scenario, seed=args.seed, n_frames=args.n_frames, **overrides)
    output = args.output or Path(f"{args.scenario}.mcap")
    frames = write_synthetic_drive(scenario, output)
    print(f"wrote {output}: {frames} frames of {args.scenario} (seed {args.seed})", file=sys.stderr)
    return 0


def _import(args: argparse.Namespace) -> int:
    from replay.importer import import_video

    start, stop = args.frames
    frames = import_video(args.video, args.output, camera_file=args.camera, start=start, stop=stop)
    print(f"wrote {args.output}: {frames} frames from {args.video}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
