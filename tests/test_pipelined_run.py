"""The runner's pipelining (issue 12): the stages of frame n + 1 on a worker thread while frame n
is logged. It must change only the speed: the .rrd holds the same values, images and boxes as the
same run done in turn on one thread, frame for frame."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from replay.readers import open_recording
from replay.runner import run_recording
from replay.variants import load_variant
from tests.conftest import RECORDINGS, read_rrd


def _bytes(value: object) -> bytes:
    """A cell's contents as bytes, nested lists (line strips, labels) included."""
    if isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.dtype == object):
        return b"[" + b"|".join(_bytes(item) for item in value) + b"]"
    return np.asarray(value).tobytes()


def _cells(path: Path) -> dict[str, dict[int, bytes]]:
    """Every frame-indexed component of the run: column -> {frame: the cell's bytes}."""
    frame = read_rrd(path, "/**")
    out: dict[str, dict[int, bytes]] = {}
    for name in frame.columns:
        if name in ("frame", "time", "log_tick", "log_time"):
            continue
        cells = frame[["frame", name]].dropna()
        out[name] = {int(f): _bytes(list(cell)) for f, cell in zip(cells["frame"], cells[name], strict=True)}
    return out


def test_pipelined_run_logs_what_the_sequential_run_logs(tmp_path: Path) -> None:
    recording = open_recording(RECORDINGS / "synth_shaky.mcap")
    variants = [load_variant("original"), load_variant("improved")]
    runs = {}
    for parallel in (False, True):
        out = tmp_path / f"{parallel}.rrd"
        summary = run_recording(recording, variants, out, stop=40, parallel=parallel)
        assert summary.frames == 40 and not summary.interrupted
        runs[parallel] = _cells(out)
    sequential, pipelined = runs[False], runs[True]
    assert sequential.keys() == pipelined.keys()
    # The images, the stages' boxes and series, the warning: all there and all equal.
    for needed in (
        "/camera:",
        "/improved/stabilization/frame:",
        "/original/lgmd/layers/photoreceptor:",
        "/improved/tracking/boxes:",
        "/improved/collision_warning/level:",
    ):
        assert any(name.startswith(needed) for name in sequential), needed
    for name, cells in sequential.items():
        assert pipelined[name] == cells, name
    assert len(sequential["/camera:EncodedImage:blob"]) == 40
