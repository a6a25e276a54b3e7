"""Interactive tuning: ``--set`` overrides, and ``replay tune`` driven as a user drives it (a real
child process, real saves of the variant file, a real .rrd read back)."""

from __future__ import annotations

import queue
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import rerun as rr

from replay.signals import read_run
from tests.conftest import RECORDINGS, ROOT, column, read_rrd, run_cli

IMPROVED = ROOT / "replay" / "variants" / "improved.toml"


def blueprints_views(path: Path) -> list[set[str]]:
    """The view names of each blueprint the run sent (one per accepted run)."""
    reader = rr.chunk.RrdReader(str(path))
    out = []
    for entry in reader.blueprints():
        frame = (
            reader.stream(store=entry).collect().reader(index="blueprint", contents=["/view/**"]).to_pandas()
        )
        out.append(
            {
                str(frame[c].dropna().iloc[0][0])
                for c in frame.columns
                if c.endswith(":ViewBlueprint:display_name")
            }
        )
    return out


def _threshold(rrd: Path, variant: str) -> np.ndarray:
    frame = read_rrd(rrd, f"/{variant}/lgmd/threshold")
    return np.array([c[0] for c in column(frame, f"/{variant}/lgmd/threshold", "scalars") if c is not None])


def test_set_changes_a_parameter_for_one_run_and_the_manifest_says_so(tmp_path: Path) -> None:
    rrd = tmp_path / "set.rrd"
    result = run_cli(
        "run",
        str(RECORDINGS / "synth_shaky.mcap"),
        "--frames",
        "0:20",
        "-o",
        str(rrd),
        "--no-progress",
        "--set",
        "improved:lgmd.T_sp=0.61",
    )
    assert result.returncode == 0, result.stderr
    # The improved variant's sigma_A rule starts from T_sp: the logged threshold moved, original's not.
    assert _threshold(rrd, "improved")[0] == pytest.approx(0.61, abs=1e-6)
    assert _threshold(rrd, "original")[0] == pytest.approx(0.78, abs=1e-6)
    configs = {v.name: v.config_toml for v in read_run(rrd).manifest.variants}
    assert "T_sp = 0.61" in configs["improved"] and "T_sp = 0.61" not in configs["original"]


@pytest.mark.parametrize(
    ("setting", "message"),
    [
        ("lgmd.T_sp=-1", "[lgmd] T_sp = -1: must not be negative (with --set lgmd.T_sp=-1)"),
        ("lgmd.T_Sp=1", "unknown key 'T_Sp' (did you mean 'T_sp'?)"),
        ("nope.x=1", "nope.x=1: no variant (original, improved) has that stage or name"),
        ("improved:nope.x=1", "variant 'improved' has no [nope] stage"),
        ("T_sp=1", "expected [VARIANT:]STAGE.PARAM=VALUE"),
    ],
)
def test_a_bad_setting_is_one_line(tmp_path: Path, setting: str, message: str) -> None:
    output = tmp_path / "x.rrd"
    result = run_cli("run", str(RECORDINGS / "synth_shaky.mcap"), "-o", str(output), "--set", setting)
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2 and len(lines) == 1 and message in lines[0], result.stderr
    assert not output.exists()


class Child:
    """``replay tune`` in a child process, its stderr read line by line on a thread."""

    def __init__(self, *args: str) -> None:
        self.process = subprocess.Popen(
            [sys.executable, "-m", "replay", "tune", *args],
            cwd=ROOT,
            stderr=subprocess.PIPE,
            stdout=subprocess.DEVNULL,
            text=True,
        )
        self.lines: queue.Queue[str] = queue.Queue()
        self.seen: list[str] = []
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        assert self.process.stderr is not None
        for line in self.process.stderr:
            self.lines.put(line.rstrip())

    def wait_for(self, text: str, timeout: float = 120.0) -> str:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                line = self.lines.get(timeout=0.5)
            except queue.Empty:
                assert self.process.poll() is None, f"tune exited: {self.seen}"
                continue
            self.seen.append(line)
            if text in line:
                return line
        raise AssertionError(f"no {text!r} in {self.seen}")


def _save(path: Path, text: str) -> None:
    time.sleep(0.05)  # a new modification time, as an editor's save gives
    path.write_text(text)


def test_tune_reruns_each_save_beside_the_first_and_ignores_a_broken_one(tmp_path: Path) -> None:
    variant = tmp_path / "mine.toml"
    original = IMPROVED.read_text().replace('name = "improved"', 'name = "mine"')
    assert "T_sp = 0.78" in original
    variant.write_text(original)
    rrd = tmp_path / "tune.rrd"
    child = Child(
        str(RECORDINGS / "synth_shaky.mcap"), "--variant", str(variant), "--frames", "0:30", "-o", str(rrd)
    )
    try:
        child.wait_for("watching")
        _save(variant, original.replace("T_sp = 0.78", "T_sp = 0.65"))
        child.wait_for("run 2 (mine-2): lgmd.T_sp: 0.78 -> 0.65")
        timing = child.wait_for("first frame")
        first_frame_s = float(timing.split("first frame ")[1].split(" s")[0])
        _save(variant, original.replace("T_sp = 0.78", "T_sp = oops"))
        child.wait_for("nothing re-run")
        _save(variant, original.replace("T_sp = 0.78", "T_sp = -2.0"))
        child.wait_for("must not be negative")
    finally:
        child.process.send_signal(signal.SIGINT)
        child.process.wait(timeout=60)
    assert child.process.returncode == 0
    assert np.allclose(_threshold(rrd, "mine")[:1], 0.78) and np.allclose(_threshold(rrd, "mine-2")[:1], 0.65)
    assert len(_threshold(rrd, "mine-2")) == len(_threshold(rrd, "mine")) > 0
    # The broken saves added nothing: two runs in the recording and in its blueprint.
    assert [v.name for v in read_run(rrd).manifest.variants] == ["mine", "mine-2"]
    assert read_rrd(rrd, "/mine-3/**").empty
    layouts = blueprints_views(rrd)
    assert len(layouts) == 2  # one per run, the newest with both columns
    assert any({"mine: camera", "mine-2: camera"} <= views for views in layouts)
    assert not any(name.startswith("mine-3") for views in layouts for name in views)
    assert first_frame_s < 2.0  # the save is seen within 0.2 s; the first frame follows at once
