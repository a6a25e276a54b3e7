"""Determinism: the same recording through the same variants logs the same values, and a run that
starts later in the drive logs the same stage values once its stages have settled.

`rerun rrd compare` is no help here: it ignores log_time but compares chunk by chunk, and chunk
boundaries follow wall-clock flushes, so two identical runs "differ" there. The values are compared
instead, entity by entity and frame by frame (``replay.report.diff_runs``: every entity but the
run's manifest, whose command names the output file; log_time excluded).
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from replay.report import diff_runs, settle_frames
from replay.signals import _load_store
from replay.stacks import get_stack
from replay.variants import load_variant
from tests.conftest import ROOT

# The three papers' runs (tests/test_viewer.py RUNS): drive and its variants.
RUNS = [
    ("seed000", "synth_shaky.mcap", ("original", "improved")),
    ("seed001", "synth_bsd_highway.mcap", ("bsd_baseline", "bsd_proposed")),
    ("seed002", "synth_approach.mcap", ("vj_passive", "vj_active")),
]
IDS = [r[0] for r in RUNS]
FPS = 30.0  # every synthetic drive
LATE_START = 20  # the second slice starts here
COMPARED = 5  # frames compared after the settle (a few: the runs are slow on 2 cores)


def _command(out: Path, drive: str, variants: tuple[str, ...], frames: str) -> list[str]:
    command = [sys.executable, "-m", "replay", "run", str(ROOT / "recordings" / drive), "--frames", frames]
    for variant in variants:
        command += ["--variant", variant]
    return [*command, "-o", str(out), "--no-progress"]


def _run_both(tmp_path: Path, drive: str, variants: tuple[str, ...], a: str, b: str) -> tuple[Path, Path]:
    """Two runs side by side (a core each): frames ``a`` into a.rrd, frames ``b`` into b.rrd."""
    outs = (tmp_path / "a.rrd", tmp_path / "b.rrd")
    processes = [
        subprocess.Popen(_command(out, drive, variants, frames), cwd=ROOT, stderr=subprocess.PIPE, text=True)
        for out, frames in zip(outs, (a, b), strict=True)
    ]
    for process in processes:
        _, stderr = process.communicate(timeout=600)
        assert process.returncode == 0, stderr
    return outs


@pytest.mark.parametrize(("name", "drive", "variants"), RUNS, ids=IDS)
def test_two_runs_log_identical_values(
    tmp_path: Path, name: str, drive: str, variants: tuple[str, ...]
) -> None:
    first, second = _run_both(tmp_path, drive, variants, "0:20", "0:20")
    difference = diff_runs(first, second)
    assert difference is None, difference


def _stage_frames(path: Path) -> Any:
    """Per frame, every stage result and the camera (not the markers, which score the whole
    slice, nor the manifest); the static data the reader repeats on every row dropped."""
    contents = ["/**", "-/run/**", "-/__properties/**", "-/markers/**"]
    store = _load_store(path, contents, keep_images=True)
    static = set(store.reader(index=None, contents=contents).to_pandas().columns)
    frame = store.reader(index="frame", contents=contents).to_pandas()
    drop = [c for c in frame.columns if (c in static and c != "frame") or c in ("log_time", "time")]
    return frame.drop(columns=drop).set_index("frame")


def _missing(value: Any) -> bool:
    return value is None or (isinstance(value, float) and math.isnan(value))


def _difference(a: Any, b: Any) -> float:
    """0 when equal; the largest absolute difference of numeric cells; inf when not comparable."""
    if _missing(a) or _missing(b):
        return 0.0 if _missing(a) and _missing(b) else math.inf
    if isinstance(a, bytes | str) or isinstance(b, bytes | str):
        return 0.0 if a == b else math.inf
    try:
        xa, xb = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    except (TypeError, ValueError):  # lists of strings, lists of lists of points
        return 0.0 if str(a) == str(b) else math.inf
    if xa.shape != xb.shape:
        return math.inf
    return float(np.max(np.abs(xa - xb), initial=0.0))


def slice_differences(whole: Path, late: Path, first: int) -> dict[str, tuple[int, float]]:
    """{column: (last frame it differs on, largest difference)} over frames >= ``first``."""
    a, b = _stage_frames(whole), _stage_frames(late)
    found: dict[str, tuple[int, float]] = {}
    for frame in [f for f in b.index if f >= first]:
        for column in sorted(set(a.columns) | set(b.columns)):
            va = a.at[frame, column] if column in a.columns and frame in a.index else None
            vb = b.at[frame, column] if column in b.columns else None
            d = _difference(va, vb)
            if d:
                found[column] = (int(frame), max(d, found.get(column, (0, 0.0))[1]))
    return found


# Where a slice that starts LATE_START frames later still differs after its stacks' settle_s,
# measured on these drives (frames 20 + settle to + 30): state that never forgets where the run
# began. Everything else must be identical; the scalars named in TOLERANCES must stay within them.
DIVERGING = {
    "seed000": (
        # The stabiliser's cumulative offset integrates every frame's correction since the start
        # (0.73 px / 2.30 px apart at frame 94), so the stabilised frame and everything drawn from
        # it (foreground, regions, LGMD, tracks, warning) differ for the whole run.
        "/improved/stabilization/",
        "/improved/foreground/",
        "/improved/regions/",
        "/improved/lgmd/",
        "/improved/tracking/",
        "/improved/collision_warning/",
        # The detector's boxes are moved into the stabilised frame by the same offset, and its
        # track ids count from the start of the run.
        "/improved/detections/",
        # Track ids count from the start of the run (here 45 apart); the boxes and curves agree.
        "/original/tracking/boxes:Boxes2D:class_ids",
        "/original/tracking/boxes:Boxes2D:labels",
        "/original/tracking/curves:LineStrips2D:class_ids",
        "/original/lgmd/ffi:",  # a running mean of the whole run
    ),
    "seed001": (
        # The vanishing point is estimated from every frame so far (S_d 0.22, theta_n 0.047 deg
        # apart); the lanes follow it, and "proposed" centres its detector ROI on it, so its
        # detections, tracks, distances and warnings follow too.
        "/bsd_baseline/vanishing/",
        "/bsd_baseline/lanes/",
        "/bsd_proposed/",
    ),
    "seed002": (
        # TDR, FPR and AFF are totals since the start of the run, by design; track colours and
        # radii show how long a track has lived.
        "/vj_active/metrics/",
        "/vj_passive/metrics/",
        "/vj_active/tracking/boxes:",
        "/vj_passive/tracking/boxes:",
        "/vj_active/tracking/flow:",
        "/vj_passive/tracking/flow:",
        "/vj_active/distance/boxes:",
        "/vj_passive/distance/boxes:",
    ),
}
TOLERANCES = {  # column -> largest difference allowed (about twice the one measured)
    "seed000": {
        "/improved/stabilization/cumulative_offset/dx:Scalars:scalars": 2.0,  # px, measured 0.73
        "/improved/stabilization/cumulative_offset/dy:Scalars:scalars": 5.0,  # px, measured 2.30
        "/improved/lgmd/membrane_potential:Scalars:scalars": 0.05,  # measured 0.020
    },
    "seed001": {
        "/bsd_baseline/vanishing/theta_n_deg:Scalars:scalars": 0.1,  # degrees, measured 0.047
        "/bsd_proposed/vanishing/pitch_deg:Scalars:scalars": 0.1,  # degrees, measured 0.047
        "/bsd_baseline/vanishing/S_d:Scalars:scalars": 0.5,  # measured 0.22
    },
    "seed002": {},
}


@pytest.mark.parametrize(("name", "drive", "variants"), RUNS, ids=IDS)
def test_late_slice_matches_after_settling(
    tmp_path: Path, name: str, drive: str, variants: tuple[str, ...]
) -> None:
    """Frames 0:E and 20:E: identical stage values from 20 + the stacks' settle onwards, except
    the state listed in DIVERGING, whose named scalars stay within TOLERANCES."""
    stacks = {load_variant(v).stack for v in variants}
    first = LATE_START + settle_frames([get_stack(s).settle_s for s in stacks if s], FPS)
    end = first + COMPARED
    whole, late = _run_both(tmp_path, drive, variants, f"0:{end}", f"{LATE_START}:{end}")
    differences = slice_differences(whole, late, first)
    unexpected = {c: d for c, d in differences.items() if not c.startswith(DIVERGING[name])}
    assert not unexpected, f"differ after frame {first}: {unexpected}"
    for column, tolerance in TOLERANCES[name].items():
        _, largest = differences.get(column, (0, 0.0))
        assert largest <= tolerance, f"{column}: {largest} > {tolerance}"
