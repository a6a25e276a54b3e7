"""The real Rerun viewer, headless: each stack's bundled A/B run opens in it with every view of the
embedded blueprint visible and reporting nothing, and the camera views are drawn, not black.

The viewer renders with Vulkan; on a machine without a GPU that is Mesa's software rasteriser
lavapipe (Debian: ``apt-get install mesa-vulkan-drivers``, which ``.ci/run`` does). Without it, or
without the ``rerun`` binary, the tests skip and say which is missing.
"""

from __future__ import annotations

import glob
import os
import shutil
import socket
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import cv2
import numpy as np
import pytest

from replay.cli import main as replay_main
from tests.conftest import RECORDINGS, blueprint_views

VENV_BIN = str(Path(sys.executable).parent)
LAVAPIPE = [
    "/usr/share/vulkan/icd.d/lvp_icd*.json",
    "/etc/vulkan/icd.d/lvp_icd*.json",
    "/usr/lib/*/libvulkan_lvp.so",
    "/usr/lib64/libvulkan_lvp.so",
]
# The screenshot's left two thirds hold the variants' columns (column_shares 2:1 in
# replay/blueprint.py); the top of each column is a view of the camera. The viewer's own
# background is a flat dark grey, a camera frame is not.
TOP_BAR_PX = 40
CAMERA_ROWS = (TOP_BAR_PX, 330)
MIN_STD = 25.0
LOAD_TIMEOUT_S = 30.0
DRAW_TIMEOUT_S = 20.0


def _missing() -> str | None:
    """Why the viewer cannot run here, or None."""
    if not os.environ.get("VK_ICD_FILENAMES") and not any(glob.glob(p) for p in LAVAPIPE):
        return (
            "no Vulkan software driver (lavapipe: no lvp_icd*.json in /usr/share/vulkan/icd.d, no "
            "libvulkan_lvp.so); install mesa-vulkan-drivers to run the real viewer headless"
        )
    if shutil.which("rerun", path=os.pathsep.join([VENV_BIN, os.environ.get("PATH", "")])) is None:
        return "no `rerun` binary beside the Python interpreter or on PATH (pip install rerun-sdk)"
    return None


pytestmark = pytest.mark.skipif(_missing() is not None, reason=str(_missing()))

# (id, drive, variants, frames replayed, frame to look at): a short slice of each stack's bundled
# A/B run; the frame is one where every stage has drawn (tracks and warnings have had time).
RUNS = [
    ("seed000", "synth_shaky.mcap", ("original", "improved"), "0:40", 35),
    ("seed001", "synth_bsd_highway.mcap", ("bsd_baseline", "bsd_proposed"), "0:40", 35),
    ("seed002", "synth_approach.mcap", ("vj_passive", "vj_active"), "0:40", 35),
]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture()
def viewer() -> Iterator[object]:
    """A fresh headless viewer (starting one costs under a second). One per test: a viewer keeps
    the blueprint of the first recording of an application id for the next one it opens."""
    os.environ["PATH"] = os.pathsep.join([VENV_BIN, os.environ.get("PATH", "")])
    from rerun.experimental import ViewerClient

    client = ViewerClient.spawn(headless=True, port=_free_port(), hide_welcome_screen=True)
    try:
        yield client
    finally:
        client.quit()


def _camera_regions(screenshot: np.ndarray, columns: int) -> list[np.ndarray]:
    """The top of each variant column: where its camera view is drawn."""
    width = screenshot.shape[1] * 2 // 3
    return [
        screenshot[CAMERA_ROWS[0] : CAMERA_ROWS[1], c * width // columns : (c + 1) * width // columns]
        for c in range(columns)
    ]


def _reports_of_every_tab(viewer) -> dict[str, list[str]]:  # type: ignore[no-untyped-def]
    """The reports of every view with the tabs laid out as grids and painted: a view in a tab
    behind another is never drawn, so until then it cannot report anything. (One paint for all
    tabs; bringing each to the front in turn costs a second per tab on lavapipe.)"""
    blueprint = viewer.get_blueprint(of="recording").blueprint
    for archetypes in blueprint.values():
        container = archetypes.get("ContainerBlueprint", {})
        if container.get("container_kind") == "Tabs":
            container["container_kind"] = "Grid"
    viewer.set_blueprint(blueprint, of="recording")
    viewer.take_screenshot()  # returns once the viewer has painted it
    state = viewer.get_state()
    assert all(v.visible for v in state.views)
    return {v.name: [f"{r.severity}: {r.summary}" for r in v.reports] for v in state.views if v.reports}


@pytest.mark.parametrize(("name", "drive", "variants", "frames", "frame"), RUNS, ids=[r[0] for r in RUNS])
def test_real_viewer_shows_every_view(
    viewer,  # type: ignore[no-untyped-def]
    tmp_path: Path,
    name: str,
    drive: str,
    variants: tuple[str, ...],
    frames: str,
    frame: int,
) -> None:
    _check_run(viewer, tmp_path, name, drive, variants, frames, frame)


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="the native viewer decodes H.264 with ffmpeg")
def test_real_viewer_decodes_the_video_camera(viewer, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """``replay run --video``: the camera and stabilised frames as H.264 VideoStream, drawn by
    the real viewer (which needs an ``ffmpeg`` executable for H.264; .ci/run installs it)."""
    _check_run(
        viewer, tmp_path, "video", "synth_shaky.mcap", ("original", "improved"), "0:40", 35, ["--video"]
    )


def _check_run(  # type: ignore[no-untyped-def]
    viewer,
    tmp_path: Path,
    name: str,
    drive: str,
    variants: tuple[str, ...],
    frames: str,
    frame: int,
    extra: list[str] | None = None,
) -> None:
    rrd = tmp_path / f"{name}.rrd"
    argv = [
        "run",
        str(RECORDINGS / drive),
        "--frames",
        frames,
        "-o",
        str(rrd),
        "--no-progress",
        *(extra or []),
    ]
    for variant in variants:
        argv += ["--variant", variant]
    assert replay_main(argv) == 0
    expected = set(blueprint_views(rrd))

    log_start = max((e.sequence for e in viewer.get_logs()), default=-1)
    viewer.open(str(rrd.resolve()))
    deadline = time.monotonic() + LOAD_TIMEOUT_S
    state = viewer.get_state()
    while (state.loading or {v.name for v in state.views} != expected) and time.monotonic() < deadline:
        time.sleep(0.2)
        state = viewer.get_state()
    assert not state.loading, f"still loading after {LOAD_TIMEOUT_S} s: {state.loading}"
    # The viewer shows the blueprint saved in the .rrd, not one of its own making.
    assert {v.name for v in state.views} == expected

    viewer.set_time("frame", sequence=frame, play_state="paused")
    # Images decode and views fill in over a few painted frames: look until drawn or out of time.
    deadline = time.monotonic() + DRAW_TIMEOUT_S
    while True:
        png = viewer.take_screenshot()
        shot = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)
        spread = [float(region.std()) for region in _camera_regions(shot, len(variants))]
        state = viewer.get_state()
        healthy = all(v.visible and not v.reports for v in state.views)
        if (healthy and min(spread) > MIN_STD) or time.monotonic() > deadline:
            break
        time.sleep(0.5)
    print(f"{name}: grey-level std of the camera views {[round(x, 1) for x in spread]}")
    problems = {v.name: [f"{r.severity}: {r.summary}" for r in v.reports] for v in state.views if v.reports}
    assert not problems, problems
    assert all(v.visible for v in state.views), [v.name for v in state.views if not v.visible]
    assert shot.shape[:2] == (1080, 1920)
    assert min(spread) > MIN_STD, f"camera views look empty (grey-level std per column {spread})"
    tabs = _reports_of_every_tab(viewer)
    assert not tabs, tabs
    errors = [e.message for e in viewer.get_logs(after_sequence=log_start) if e.level == "ERROR"]
    assert not errors, errors


def _wait_for_views(viewer, names: set[str]):  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + LOAD_TIMEOUT_S
    state = viewer.get_state()
    while (state.loading or not names <= {v.name for v in state.views}) and time.monotonic() < deadline:
        time.sleep(0.2)
        state = viewer.get_state()
    return state


def test_markers_and_summary_tabs(viewer, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """build_blueprint's hooks for run markers: the views passed as extra_series and the summary
    document show in the real viewer, healthy, beside a stack's views."""
    import rerun as rr
    import rerun.blueprint as rrb

    from replay.blueprint import build_blueprint
    from replay.pipeline import Pipeline
    from replay.variants import load_variant

    pipeline = Pipeline(load_variant("improved"), None)
    markers = [
        rrb.TimeSeriesView(name="Disagreements", contents=["/markers/**"]),
        rrb.TextLogView(name="Markers log", contents=["/markers/log"]),
    ]
    blueprint = build_blueprint(
        {"improved": (pipeline.stack, pipeline.stage_names)},
        with_ground_truth=False,
        extra_series=markers,
        summary="/markers/summary",
    )
    rrd = tmp_path / "markers.rrd"
    rec = rr.RecordingStream("adas_replay_markers_test", recording_id="markers")
    rec.save(str(rrd), default_blueprint=blueprint)
    rec.log(
        "/markers/summary",
        rr.TextDocument(
            "| variant | false alarms |\n|---|---|\n| improved | 0 |", media_type=rr.MediaType.MARKDOWN
        ),
        static=True,
    )
    for i in range(10):
        rec.set_time("frame", sequence=i)
        rec.log("/markers/disagree", rr.Scalars(float(i % 3 == 0)))
        if i % 3 == 0:
            rec.log("/markers/log", rr.TextLog(f"variants disagree at frame {i}"))
    rec.disconnect()

    viewer.open(str(rrd.resolve()))
    state = _wait_for_views(viewer, {"Disagreements", "Markers log", "Summary"})
    viewer.set_time("frame", sequence=6, play_state="paused")
    viewer.take_screenshot()  # one painted frame, so that every view has been shown once
    state = viewer.get_state()
    names = {v.name for v in state.views}
    assert {"Disagreements", "Markers log", "Summary", "Events"} <= names
    assert all(v.visible for v in state.views)
    problems = _reports_of_every_tab(viewer)
    assert not problems, problems
