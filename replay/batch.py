"""``replay batch``: many drives through the same variants on Ray, one .rrd per drive and one
aggregate table of every ``replay eval`` metric across drives and variants.

Ray does the scheduling: a local cluster of ``--workers`` CPUs by default, an existing cluster
when given ``--address``. One task per drive, retried once when its worker dies; its result is a
small dict (the eval rows, or the drive's one-line error), and its .rrd is written by the worker
into the output folder, which on a cluster must be storage every node sees.

A finished drive leaves ``<drive>-<key>.json`` beside its .rrd; the key hashes the drive's bytes,
the variants' text, the frame range and the package version, so a re-run skips what is done and
redoes what changed.
"""

from __future__ import annotations

import csv
import hashlib
import json
import os
import sys
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from replay import __version__
from replay.errors import InputError

RECORDING_SUFFIXES = {".mcap", ".bag", ".mp4", ".avi", ".mov", ".mkv", ".webm", ".m4v"}
# The columns a summary compares between variants, and how much a difference weighs.
HEADLINE = ("alarm_frames", "false_alarms", "in_time", "missed", "lead_time_s", "early", "late")
INSTALL_HINT = "replay batch needs Ray: pip install -e '.[fleet]'"
# Fault injection for the tests: a worker that finds this variable set, and the file it names
# absent, creates the file and dies (as a worker killed by the system would), once.
KILL_ONCE_ENV = "REPLAY_BATCH_KILL_ONCE"


@dataclass(frozen=True)
class Drive:
    path: Path
    key: str  # content hash of drive + variants + frames + package version

    @property
    def stem(self) -> str:
        return f"{self.path.stem if self.path.is_file() else self.path.name}-{self.key[:12]}"


@dataclass
class BatchResult:
    rows: list[dict[str, Any]] = field(default_factory=list)
    done: int = 0
    skipped: int = 0
    failed: int = 0
    interrupted: bool = False
    seconds: float = 0.0


def find_drives(inputs: Iterable[Path]) -> list[Path]:
    """Recordings named, and those inside folders (a rosbag2 folder counts as one drive; an image
    folder given directly is one drive), in name order, each once."""
    found: list[Path] = []
    for path in inputs:
        if not path.exists():
            found.append(path)  # reported as that drive's error, not a crash of the batch
        elif path.is_file() or (path / "metadata.yaml").is_file():
            found.append(path)
        else:
            inside = sorted(
                p
                for p in path.iterdir()
                if (p.is_file() and p.suffix.lower() in RECORDING_SUFFIXES) or (p / "metadata.yaml").is_file()
            )
            found += inside if inside else [path]
    return list(dict.fromkeys(p.resolve() if p.exists() else p for p in found))


def _hash_path(digest: Any, path: Path) -> None:
    files = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
    for file in files:
        digest.update(file.name.encode())
        with open(file, "rb") as stream:
            while block := stream.read(1 << 20):
                digest.update(block)


def drive_key(path: Path, variant_texts: list[str], frames: tuple[int, int | None], labels: str) -> str:
    digest = hashlib.sha256()
    if path.exists():
        _hash_path(digest, path)
    else:
        digest.update(str(path).encode())
    for text in variant_texts:
        digest.update(text.encode())
    digest.update(f"{frames}|{labels}|{__version__}".encode())
    return digest.hexdigest()


def replay_drive(
    path: str, variants: list[str], output: str, frames: tuple[int, int | None], labels: list[str]
) -> dict[str, Any]:
    """One drive: replay into ``output`` and score it; what a Ray worker runs. Never raises for
    bad input: the error is the result."""
    from replay.evaluate import evaluate
    from replay.labels import load_labels
    from replay.readers import open_recording
    from replay.runner import run_recording
    from replay.variants import load_variant

    marker = os.environ.get(KILL_ONCE_ENV)
    if marker and not Path(marker).exists():
        Path(marker).write_text(path)
        os._exit(1)
    began = time.perf_counter()
    try:
        loaded = [load_variant(v) for v in variants]
        recording = open_recording(path)
        summary = run_recording(recording, loaded, Path(output), start=frames[0], stop=frames[1])
        evaluation = evaluate([Path(output)], load_labels([Path(p) for p in labels]))
        rows = [{"drive": Path(path).name, **row, "error": ""} for row in evaluation.table]
        for row in rows:
            row.update(frames=summary.frames, seconds=round(summary.seconds, 2), rrd=Path(output).name)
        return {"rows": rows, "seconds": time.perf_counter() - began, "final": True}
    except InputError as exc:
        # Bad input is a property of the drive's bytes: final, kept like a result.
        return {"rows": [{"drive": Path(path).name, "variant": "", "error": str(exc)}], "final": True}


def run_batch(
    inputs: list[Path],
    output: Path,
    variants: list[str],
    labels: list[Path] | None = None,
    workers: int | None = None,
    address: str | None = None,
    frames: tuple[int, int | None] = (0, None),
    progress: Callable[[int, int], None] | None = None,
) -> BatchResult:
    """Replay every drive on Ray; returns the rows of every drive (done now or before)."""
    try:
        import ray
    except ImportError:
        raise InputError("replay batch", INSTALL_HINT) from None
    from replay.variants import load_variant

    texts = [load_variant(v).source.read_text() for v in variants]  # bad variants fail before Ray starts
    label_text = "|".join(p.read_text() for p in labels or [])
    output.mkdir(parents=True, exist_ok=True)
    drives = [Drive(p, drive_key(p, texts, frames, label_text)) for p in find_drives(inputs)]
    result = BatchResult()
    began = time.perf_counter()
    pending = []
    for drive in drives:
        done = output / f"{drive.stem}.json"
        if done.is_file():
            result.rows += json.loads(done.read_text())["rows"]
            result.skipped += 1
        else:
            pending.append(drive)
    if pending:
        _run_on_ray(ray, pending, output, variants, labels or [], workers, address, frames, result, progress)
    result.seconds = time.perf_counter() - began
    write_tables(result.rows, output)
    return result


def _run_on_ray(  # noqa: PLR0913 - the batch's settings, passed through once
    ray: Any,
    drives: list[Drive],
    output: Path,
    variants: list[str],
    labels: list[Path],
    workers: int | None,
    address: str | None,
    frames: tuple[int, int | None],
    result: BatchResult,
    progress: Callable[[int, int], None] | None,
) -> None:
    started_here = not ray.is_initialized()
    if started_here:
        options: dict[str, Any] = {
            "include_dashboard": False,
            "log_to_driver": False,
            "logging_level": "ERROR",
        }
        if address:
            ray.init(address=address, **options)
        else:
            ray.init(num_cpus=workers, **options)
    # One CPU per drive; a worker that dies (killed, out of memory) is retried once by Ray.
    task = ray.remote(num_cpus=1, max_retries=1)(replay_drive)
    refs = {
        task.remote(str(d.path), variants, str(output / f"{d.stem}.rrd"), frames, [str(p) for p in labels]): d
        for d in drives
    }
    from replay.runner import StopRequest

    # Ctrl-C and SIGTERM set a flag, read between short waits: a KeyboardInterrupt raised by
    # Python's own handler could land inside a Ray call, which took it as its own (the batch then
    # ran to the end under a loaded machine, tests/test_batch.py).
    stop = StopRequest()
    try:
        remaining = list(refs)
        with stop.installed():
            while remaining and not stop.requested:
                ready, remaining = ray.wait(remaining, num_returns=1, timeout=0.25)
                if ready:
                    _collect(ray, ready[0], refs[ready[0]], output, result, progress, len(refs))
        if stop.requested:
            raise KeyboardInterrupt
    except KeyboardInterrupt:
        result.interrupted = True
        for ref in remaining:
            ray.cancel(ref, force=True)
    finally:
        if started_here:
            ray.shutdown()


def _collect(  # noqa: PLR0913 - the batch's state, passed through
    ray: Any,
    ref: Any,
    drive: Drive,
    output: Path,
    result: BatchResult,
    progress: Callable[[int, int], None] | None,
    total: int,
) -> None:
    """One finished drive's rows into ``result`` (and its .json, when final)."""
    try:
        answer = ray.get(ref)
    except Exception as exc:  # the task died twice, or raised: that drive's error, not the batch's
        text = str(exc).strip().splitlines()[-1] if str(exc).strip() else type(exc).__name__
        answer = {"rows": [{"drive": drive.path.name, "variant": "", "error": f"worker failed: {text}"}]}
    failed = any(row.get("error") for row in answer["rows"])
    result.failed += failed
    result.done += not failed
    if answer.get("final"):  # a worker that died is tried again on the next run
        (output / f"{drive.stem}.json").write_text(json.dumps(answer, default=str))
    result.rows += answer["rows"]
    if progress is not None:
        progress(result.done + result.failed, total)


def write_tables(rows: list[dict[str, Any]], output: Path) -> None:
    """``batch.csv``, ``batch.parquet`` and ``summary.md`` in ``output``."""
    import pandas as pd

    rows = sorted(rows, key=lambda r: (str(r.get("drive")), str(r.get("variant"))))
    columns = list(dict.fromkeys(["drive", "variant", "error", *[k for r in rows for k in r]]))
    with open(output / "batch.csv", "w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)
    frame = pd.DataFrame(rows, columns=columns)
    for column in frame.columns:
        if frame[column].dtype == object:
            frame[column] = frame[column].map(lambda v: None if v is None else str(v))
    frame.to_parquet(output / "batch.parquet", index=False)
    (output / "summary.md").write_text(summary_markdown(rows))


def _differences(rows: list[dict[str, Any]]) -> list[tuple[float, str, str]]:
    """(size, drive, what differs) for each drive whose variants disagree on a headline metric."""
    by_drive: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        if not row.get("error"):
            by_drive.setdefault(str(row["drive"]), []).append(row)
    found = []
    for drive, mine in by_drive.items():
        parts, size = [], 0.0
        for metric in HEADLINE:
            values = {
                str(r["variant"]): r.get(metric) for r in mine if isinstance(r.get(metric), (int, float))
            }
            if len(values) > 1 and max(values.values()) != min(values.values()):
                spread = float(max(values.values()) - min(values.values()))
                size += spread
                parts.append(f"{metric}: " + ", ".join(f"{v} {x:g}" for v, x in values.items()))
        if parts:
            found.append((size, drive, "; ".join(parts)))
    return sorted(found, key=lambda item: (-item[0], item[1]))


def summary_markdown(rows: list[dict[str, Any]]) -> str:
    drives = sorted({str(r["drive"]) for r in rows})
    errors = [r for r in rows if r.get("error")]
    lines = [
        "# Batch summary",
        "",
        f"{len(drives)} drives, {len({str(r['variant']) for r in rows if r.get('variant')})} variants, "
        f"{len(errors)} drives with errors.",
        "",
        "## Drives to open first (largest differences between variants)",
        "",
    ]
    differences = _differences(rows)
    lines += [f"{i}. **{drive}**: {text}" for i, (_, drive, text) in enumerate(differences[:20], start=1)]
    if not differences:
        lines.append("No drive where the variants differ on " + ", ".join(HEADLINE) + ".")
    if errors:
        lines += ["", "## Errors", ""] + [f"- {r['drive']}: {r['error']}" for r in errors]
    return "\n".join(lines) + "\n"


def main_text(result: BatchResult, output: Path) -> str:
    state = "interrupted: " if result.interrupted else ""
    return (
        f"{state}{result.done} drives replayed, {result.skipped} already done, {result.failed} failed "
        f"in {result.seconds:.1f} s\n  wrote {output / 'batch.csv'}, {output / 'batch.parquet'}, "
        f"{output / 'summary.md'}"
    )


if __name__ == "__main__":  # pragma: no cover
    sys.exit("use: replay batch")
