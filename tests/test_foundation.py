"""The foundation's acceptance on synthetic drives: shake measured against ground truth, synthetic
MCAP read back by the mcap package and by `replay run`, the bundled main job, streaming memory."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoderFactory

from replay.readers import open_recording
from replay.synth import make_scenario
from replay.synth_io import write_synthetic_drive
from stages.looming.motion import GlobalMotionEstimator, GlobalMotionParams
from tests.conftest import RECORDINGS, ROOT, blueprint_views, column, read_rrd, run_cli


def shake_errors(
    scenario_name: str,
    seed: int,
    n_frames: int,
    params: GlobalMotionParams | None = None,
    **overrides: object,
) -> np.ndarray:
    """|estimated global motion - true inter-frame shake| per frame, both axes."""
    import cv2

    from replay.synth import synthesize

    scenario = make_scenario(scenario_name, seed=seed, n_frames=n_frames, **overrides)
    # Default: the bundled improved (default) variant's parameters.
    estimator = GlobalMotionEstimator(params or GlobalMotionParams())
    previous = None
    errors = []
    for frame in synthesize(scenario):
        motion = estimator.update(cv2.cvtColor(frame.image, cv2.COLOR_BGR2GRAY))
        shake = np.array(frame.ground_truth.shake_offset)
        if previous is not None:
            errors.append(np.abs(np.array(motion.vector) - (shake - previous)))
        previous = shake
    return np.array(errors)


@pytest.mark.parametrize(
    ("seed", "overrides"),
    [(0, {}), (1, {}), (2, {"weather": "overcast"}), (3, {"hood_fraction": 0.14})],
)
def test_global_motion_matches_true_shake_within_a_pixel(seed: int, overrides: dict) -> None:
    errors = shake_errors("shaky", seed, 90, **overrides)
    assert np.median(errors[:, 0]) < 1.0 and np.median(errors[:, 1]) < 1.0, np.median(errors, axis=0)


def test_the_hood_is_fixed_to_the_camera() -> None:
    """The bonnet does not move with shake: its rows are the same in every frame (but for noise)."""
    from replay.synth import synthesize

    frames = [f.image for f in synthesize(make_scenario("shaky", seed=0, n_frames=6, hood_fraction=0.14))]
    bottom = np.array([f[-20:].astype(np.float32) for f in frames])
    assert np.abs(bottom - bottom.mean(axis=0)).mean() < 3.0  # sensor noise only (sigma 2)
    assert np.abs(frames[0][100:200].astype(np.float32) - frames[3][100:200]).mean() > 3.0  # the scene moves


def test_synthetic_mcap_reads_back_with_the_mcap_package(tmp_path: Path) -> None:
    out = tmp_path / "approach.mcap"
    result = run_cli("synth", "approach", "-o", str(out), "--frames", "20", "--seed", "3")
    assert result.returncode == 0, result.stderr
    with open(out, "rb") as f:
        reader = make_reader(f, decoder_factories=[ProtobufDecoderFactory()])
        summary = reader.get_summary()
        topics = {c.topic: summary.schemas[c.schema_id].name for c in summary.channels.values()}
        truth = [json.loads(m.data) for _, _, m in reader.iter_messages(topics=["/ground_truth"])]
    assert topics["/camera/image"] == "foxglove.CompressedImage"
    assert topics["/camera/calibration"] == "foxglove.CameraCalibration"
    assert len(truth) == 20 and truth[0]["weather"] in ("sunny", "overcast", "foggy")
    recording = open_recording(out)
    frames = list(recording.frames())
    assert len(frames) == 20 and all(f.ground_truth is not None for f in frames)
    assert recording.camera == make_scenario("approach", seed=3, n_frames=20).camera

    rrd = tmp_path / "approach.rrd"
    result = run_cli("run", str(out), "-o", str(rrd))
    assert result.returncode == 0, result.stderr
    boxes = column(read_rrd(rrd, "/ground_truth/**"), "/ground_truth/boxes", "half_sizes")
    assert len(boxes) > 0
    assert "/ground_truth/boxes" in blueprint_views(rrd)["improved: camera"]


def test_main_job_replays_the_bundled_drive(tmp_path: Path) -> None:
    """The README's first command (after install): `replay run` with no arguments."""
    result = subprocess.run(
        [sys.executable, "-m", "replay", "run"], capture_output=True, text=True, cwd=tmp_path, timeout=600
    )
    assert result.returncode == 0, result.stderr
    rrd = tmp_path / "out" / "synth_shaky.rrd"
    assert rrd.is_file()
    n = open_recording(RECORDINGS / "synth_shaky.mcap").frame_count
    assert len(column(read_rrd(rrd, "/camera"), "/camera", "blob")) == n
    dx = column(read_rrd(rrd, "/improved/global_motion/**"), "/improved/global_motion/vector/dx", "scalars")
    assert len(dx) == n - 1


def test_2000_frame_drive_streams_in_bounded_memory(tmp_path: Path) -> None:
    """Peak RSS of `replay run` on 2000 frames minus its peak on 50 frames of the same drive < 200 MB.
    One variant (the cheaper): the memory at stake is the reader's, the runner's and the logging's."""
    drive = tmp_path / "long.mcap"
    scenario = make_scenario("shaky", seed=5, n_frames=2000)
    assert write_synthetic_drive(scenario, drive) == 2000

    def peak_rss_mb(frames: str) -> float:
        code = (
            "import resource, sys\n"
            "from replay.cli import main\n"
            f"args = ['run', {str(drive)!r}, '-o', {str(tmp_path / 'x.rrd')!r}, '--frames', {frames!r},"
            " '--variant', 'original']\n"
            "status = main(args)\n"
            "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)\n"
            "sys.exit(status)\n"
        )
        result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
        assert result.returncode == 0, result.stderr
        return int(result.stdout.strip().splitlines()[-1]) / 1024  # ru_maxrss is in KiB on Linux

    short = peak_rss_mb("0:50")
    full = peak_rss_mb("0:2000")
    print(f"peak RSS: {short:.0f} MB on 50 frames, {full:.0f} MB on 2000 frames")
    assert full - short < 200, (short, full)
