"""``replay export``: a run's .rrd as MCAP with Foxglove schemas (``replay/export.py``).

    replay export RUN.rrd -o results.mcap

Wired into ``replay.cli`` like ``cascade_cli``: ``add_commands(commands)`` in the parser and
``run(args)`` for a command in ``COMMANDS``. Bad input raises ``InputError``, which the CLI turns
into one line on stderr and exit code 2.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from replay.export import ExportSummary, export_run

COMMANDS = ("export",)
ANNOTATIONS_SUFFIX = "/annotations"


def add_commands(commands: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    export = commands.add_parser(
        "export", help="write a run's .rrd as MCAP with Foxglove schemas, to open in Foxglove"
    )
    export.add_argument("run", type=Path, help="the .rrd written by `replay run`")
    export.add_argument("-o", "--output", type=Path, help="output .mcap (default: RUN with .mcap)")


def run(args: argparse.Namespace) -> int:
    output = args.output if args.output is not None else args.run.with_suffix(".mcap")
    print(summary_lines(export_run(args.run, output)))
    return 0


def _mib(path: Path) -> str:
    return f"{path.stat().st_size / 2**20:.1f} MiB"


def summary_lines(summary: ExportSummary) -> str:
    """A few lines: the file, the camera, the annotation topics, and the series and logs in numbers."""
    topics = summary.messages
    annotations = summary.topics(ANNOTATIONS_SUFFIX)
    series = [t for t in topics if t != "/camera" and t not in annotations]
    lines = [
        f"wrote {summary.output} ({_mib(summary.output)}; {summary.source.name} is {_mib(summary.source)}):"
        f" {summary.frames} frames, {summary.total_messages} messages on {len(topics)} topics",
        f"  /camera: {topics.get('/camera', 0)} {summary.camera_format} frames",
        "  annotations: " + (", ".join(f"{t} {topics[t]}" for t in annotations) or "none"),
        f"  scalars and logs: {len(series)} topics, {sum(topics[t] for t in series)} messages",
    ]
    return "\n".join(lines)
