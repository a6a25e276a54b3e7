"""``replay batch`` on a real local Ray cluster of 2 workers: every bundled drive plus a broken
file, one table holding them all (the broken one with its error), a re-run that skips them all, a
worker killed mid-batch retried, and without Ray one line saying how to get it."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from replay.batch import KILL_ONCE_ENV, find_drives, run_batch
from tests.conftest import RECORDINGS, ROOT, read_rrd

ray = pytest.importorskip("ray", reason="Ray is the optional 'fleet' extra")

FRAMES = (0, 12)  # a short slice of each drive: the batch machinery is what is tested


@pytest.fixture(scope="module")
def drives(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("drives")
    for recording in sorted(RECORDINGS.glob("*.mcap")):
        (folder / recording.name).symlink_to(recording)
    (folder / "broken.mcap").write_bytes(b"\x89MCAP0\r\n" + b"\x00" * 40)  # MCAP magic, then nothing
    return folder


@pytest.fixture(scope="module")
def batch(drives: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, object]:
    output = tmp_path_factory.mktemp("batch")
    result = run_batch([drives], output, ["original"], workers=2, frames=FRAMES)
    return output, result


def test_the_table_holds_every_drive_and_the_broken_ones_error(
    drives: Path, batch: tuple[Path, object]
) -> None:
    output, result = batch
    names = sorted(p.name for p in find_drives([drives]))
    with open(output / "batch.csv") as stream:
        rows = list(csv.DictReader(stream))
    assert sorted(r["drive"] for r in rows) == names
    broken = next(r for r in rows if r["drive"] == "broken.mcap")
    assert "broken.mcap" in broken["error"] and "\n" not in broken["error"]
    good = [r for r in rows if r["drive"] != "broken.mcap"]
    assert all(r["error"] == "" and r["variant"] == "original" and r["frames"] == "12" for r in good)
    assert result.done == len(good) and result.failed == 1  # type: ignore[attr-defined]
    # The same rows in Parquet, and each drive's .rrd holds its frames.
    table = pd.read_parquet(output / "batch.parquet")
    assert sorted(table["drive"]) == names
    for row in good:
        assert len(read_rrd(output / row["rrd"], "/camera")) == 12
    summary = (output / "summary.md").read_text()
    assert "broken.mcap" in summary and f"{len(names)} drives" in summary


def test_a_rerun_skips_every_drive(drives: Path, batch: tuple[Path, object]) -> None:
    output, _ = batch
    before = (output / "batch.csv").read_text()
    again = run_batch([drives], output, ["original"], workers=2, frames=FRAMES)
    assert again.skipped == len(find_drives([drives])) and again.done == again.failed == 0
    assert (output / "batch.csv").read_text() == before
    # Another variant set is another job: nothing is skipped.
    from replay.batch import Drive, drive_key

    key = drive_key(RECORDINGS / "synth_shaky.mcap", ["x"], FRAMES, "")
    assert Drive(RECORDINGS / "synth_shaky.mcap", key).stem not in {p.stem for p in output.glob("*.json")}


def test_a_killed_worker_is_retried_once(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    marker = tmp_path / "killed"
    monkeypatch.setenv(KILL_ONCE_ENV, str(marker))
    output = tmp_path / "out"
    result = run_batch([RECORDINGS / "synth_shaky.mcap"], output, ["original"], workers=1, frames=(0, 5))
    assert marker.is_file()  # the first try died
    assert result.done == 1 and result.failed == 0  # the retry finished it
    assert len(read_rrd(next(output.glob("*.rrd")), "/camera")) == 5


def test_without_ray_one_line_says_so(tmp_path: Path) -> None:
    code = (
        "import sys\nsys.modules['ray'] = None\nfrom replay.cli import main\n"
        f"sys.exit(main(['batch', {str(RECORDINGS / 'synth_shaky.mcap')!r}, '-o', {str(tmp_path)!r}]))\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2 and len(lines) == 1
    assert "replay batch needs Ray: pip install -e '.[fleet]'" in lines[0]


def test_ctrl_c_keeps_what_finished(tmp_path: Path) -> None:
    """SIGINT mid-batch: exit 130, the finished drives in the table and skipped by the next run."""
    import signal
    import time

    output = tmp_path / "out"
    command = [
        sys.executable,
        "-m",
        "replay",
        "batch",
        str(RECORDINGS),
        "-o",
        str(output),
        "--workers",
        "1",
        # Long enough a slice that the signal lands mid-batch: at 20 frames a drive took ~1 s
        # once the runner pipelined, and the whole batch could end before the signal came.
        "--frames",
        "0:90",
        "--variant",
        "original",
        "--no-progress",
    ]
    child = subprocess.Popen(command, cwd=ROOT, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 180
    while not list(output.glob("*.json")) and time.monotonic() < deadline and child.poll() is None:
        time.sleep(0.2)
    assert child.poll() is None, "the batch ended before it could be interrupted"
    child.send_signal(signal.SIGINT)
    _, stderr = child.communicate(timeout=120)
    assert child.returncode == 130, stderr
    assert "interrupted" in stderr and "Traceback" not in stderr
    finished = {p.stem for p in output.glob("*.json")}
    with open(output / "batch.csv") as stream:
        rows = list(csv.DictReader(stream))
    assert 0 < len(rows) == len(finished) < len(find_drives([RECORDINGS]))
    again = run_batch(
        [RECORDINGS / f"{stem.rsplit('-', 1)[0]}.mcap" for stem in finished],
        output,
        ["original"],
        workers=1,
        frames=(0, 90),
    )
    assert again.skipped == len(finished) and again.done == 0
