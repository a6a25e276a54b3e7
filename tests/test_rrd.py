"""`replay run` writes a real .rrd; read it back with rerun's chunk reader and check what was logged."""

from __future__ import annotations

import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import cv2
import numpy as np
import pytest

from tests.conftest import ROOT, blueprint_views, column, read_rrd, run_cli, textured_image


@pytest.fixture(scope="module")
def drift_rrd(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 12-frame video whose content moves +2 px/frame horizontally, replayed through both variants."""
    folder = tmp_path_factory.mktemp("drift")
    video = folder / "drift.mp4"
    base = textured_image(1, 400, 200)
    writer = cv2.VideoWriter(str(video), cv2.VideoWriter_fourcc(*"mp4v"), 10.0, (320, 180))
    for i in range(12):
        writer.write(np.ascontiguousarray(base[10:190, 40 - 2 * i : 360 - 2 * i]))
    writer.release()
    mcap = folder / "drift.mcap"
    assert run_cli("import", str(video), "-o", str(mcap)).returncode == 0
    out = folder / "drift.rrd"
    result = run_cli("run", str(mcap), "--variant", "original", "--variant", "improved", "-o", str(out))
    assert result.returncode == 0, result.stderr
    assert "12 frames" in result.stderr and "rerun " in result.stderr  # summary says how to open it
    return out


def test_rerun_cli_verifies_the_file(drift_rrd: Path) -> None:
    rerun = shutil.which("rerun", path=str(Path(sys.executable).parent))
    assert rerun is not None
    verify = subprocess.run([rerun, "rrd", "verify", str(drift_rrd)], capture_output=True, text=True)
    assert verify.returncode == 0, verify.stderr


def test_camera_frames_are_jpeg_on_the_frame_timeline(drift_rrd: Path) -> None:
    frame = read_rrd(drift_rrd, "/camera")
    blobs = column(frame, "/camera", "blob")
    assert list(blobs.index) == list(range(12))
    image = cv2.imdecode(np.frombuffer(bytes(blobs.iloc[5][0]), np.uint8), cv2.IMREAD_COLOR)
    assert image.shape == (180, 320, 3)
    media = column(frame, "/camera", "media_type")
    assert media.iloc[0][0] == "image/jpeg"
    times = read_rrd(drift_rrd, "/camera")["time"]
    assert (np.diff(times.astype("int64")) == 100_000_000).all()  # sensor time: 10 fps


def test_motion_arrows_and_global_vector_match_the_true_drift(drift_rrd: Path) -> None:
    for variant, cells in (("original", 1), ("improved", 8)):
        frame = read_rrd(drift_rrd, f"/{variant}/global_motion/**")
        arrows = column(frame, f"/{variant}/global_motion/cell_vectors", "vectors")
        assert list(arrows.index) == list(range(1, 12))  # frame 0 has no previous frame
        assert all(len(a) == cells for a in arrows)
        dx = column(frame, f"/{variant}/global_motion/vector/dx", "scalars").map(lambda v: v[0])
        dy = column(frame, f"/{variant}/global_motion/vector/dy", "scalars").map(lambda v: v[0])
        assert list(dx.index) == list(range(1, 12))
        # The video's content moves +2 px per frame to the right, 0 vertically (mp4v + JPEG noise).
        assert np.median(np.abs(dx - 2.0)) < 0.25, dx.tolist()
        assert np.median(np.abs(dy)) < 0.25, dy.tolist()
        boxes = column(frame, f"/{variant}/global_motion/cells", "half_sizes")
        assert len(boxes.iloc[0]) == cells


def test_embedded_blueprint_shows_both_variants_side_by_side(drift_rrd: Path) -> None:
    views = blueprint_views(drift_rrd)
    assert "/camera" in views["original: camera"] and "/camera" in views["improved: camera"]
    assert "/improved/global_motion/cell_vectors" in views["improved: camera"]
    assert set(views["Global motion horizontal (px/frame)"]) >= {
        "/original/global_motion/vector/dx",
        "/improved/global_motion/vector/dx",
    }


def test_same_input_same_results(drift_rrd: Path, tmp_path: Path) -> None:
    again = tmp_path / "again.rrd"
    mcap = drift_rrd.with_suffix(".mcap")
    assert (
        run_cli(
            "run", str(mcap), "--variant", "original", "--variant", "improved", "-o", str(again)
        ).returncode
        == 0
    )
    # Everything but the run's manifest (/run/info, properties: the command names the output).
    contents = "/**\n-/run/**"
    first = read_rrd(drift_rrd, contents).drop(columns=["log_time"])
    second = read_rrd(again, contents).drop(columns=["log_time"])
    assert first.columns.tolist() == second.columns.tolist()
    assert first.astype(str).equals(second.astype(str))


def test_interrupted_run_leaves_a_readable_rrd(tmp_path: Path) -> None:
    """SIGINT and SIGTERM part-way: the .rrd holds the frames processed so far and verifies."""
    folder = tmp_path / "long"
    folder.mkdir()
    base = textured_image(2, 360, 200)
    for i in range(600):
        cv2.imwrite(str(folder / f"{i:05d}.jpg"), base[:, i % 40 : i % 40 + 320])
    for sig in (signal.SIGINT, signal.SIGTERM):
        out = tmp_path / f"{sig.name}.rrd"
        process = subprocess.Popen(
            [sys.executable, "-m", "replay", "run", str(folder), "-o", str(out), "--variant", "improved"],
            cwd=ROOT,
            stderr=subprocess.PIPE,
            text=True,
        )
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and (not out.exists() or out.stat().st_size < 200_000):
            time.sleep(0.05)
        process.send_signal(sig)
        _, stderr = process.communicate(timeout=60)
        assert process.returncode == 130, stderr
        assert f"interrupted by {sig.name} after" in stderr and "Traceback" not in stderr
        frames = column(read_rrd(out, "/camera"), "/camera", "blob")
        assert 0 < len(frames) < 600
        assert list(frames.index) == list(range(len(frames)))


def test_serve_web_streams_and_keeps_serving_until_ctrl_c(tmp_path: Path) -> None:
    import socket

    out = tmp_path / "served.rrd"
    drive = ROOT / "recordings" / "udacity_vehdet_test_video.mcap"
    process = subprocess.Popen(
        [sys.executable, "-m", "replay", "run", str(drive), "--serve-web", "-o", str(out)],
        cwd=ROOT,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert process.stderr is not None
    seen = []
    for line in process.stderr:  # the summary comes first, then the "serving" line
        seen.append(line)
        if line.startswith("serving"):
            break
    with socket.create_connection(("127.0.0.1", 9876), timeout=5):
        pass  # the gRPC server is up after the run finished
    process.send_signal(signal.SIGINT)
    process.communicate(timeout=60)
    assert process.returncode == 0, "".join(seen)
    assert len(column(read_rrd(out, "/camera"), "/camera", "blob")) == 38


def test_several_recordings_write_one_rrd_each_into_a_folder(tmp_path: Path) -> None:
    drives = [
        ROOT / "recordings" / "udacity_vehdet_test_video.mcap",
        ROOT / "recordings" / "synth_foggy.mcap",
    ]
    result = run_cli("run", *map(str, drives), "-o", str(tmp_path / "runs"), "--frames", "0:10")
    assert result.returncode == 0, result.stderr
    for drive in drives:
        rrd = tmp_path / "runs" / f"{drive.stem}.rrd"
        assert list(column(read_rrd(rrd, "/camera"), "/camera", "blob").index) == list(range(10))
    result = run_cli("run", *map(str, drives), "-o", str(tmp_path / "one.rrd"))
    assert result.returncode == 2 and "output folder" in result.stderr
