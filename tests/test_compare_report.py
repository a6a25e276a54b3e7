"""Compare, evaluate and report (issue 8): markers, `replay eval`, `replay compare`, `replay report`
and `replay sweep`, each read back from the real .rrd files they write."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
import rerun as rr

from replay.manifest import make_manifest
from replay.report import diff_runs
from replay.runner import APPLICATION_ID, _log_manifest, _log_run_markers
from replay.signals import TRUTH_PROPERTY, read_manifest, read_run
from replay.variants import load_variant
from tests.conftest import RECORDINGS, SHARED, run_cli

FPS = 30.0
N_FRAMES = 200
COLLISION = 150
# Two seed-000 variants whose warning levels are written by hand, so every marker's frame is known:
#   a: an alarm at 40-44 (more than 3.5 s before the collision: early), then 120-160 (lead 1.0 s:
#      in time but late, under 2.0 s);
#   b: an alarm at 80-160 (lead 70 frames = 2.33 s: in time).
ALARMS = {"a": [(40, 45), (120, 161)], "b": [(80, 161)]}


def _constructed_run(path: Path, alarms: dict[str, list[tuple[int, int]]], collision: int | None) -> Path:
    """A run in a real .rrd: the manifest of two seed-000 variants, the truth's collision frame and
    each variant's warning level per frame; then the runner's own marker pass over it."""
    base = load_variant("improved")
    variants = [(dataclasses.replace(base, name=n), ["collision_warning"]) for n in alarms]
    rec = rr.RecordingStream(APPLICATION_ID, recording_id=f"constructed-{path.stem}")
    rec.save(str(path))
    manifest = make_manifest(
        Path("constructed.mcap"), "constructed", variants, start=0, stop=N_FRAMES, has_ground_truth=True
    )
    _log_manifest(rec, manifest)
    rec.send_property(TRUTH_PROPERTY, rr.AnyValues(json=json.dumps({"collision_frame": collision})))
    for frame in range(N_FRAMES):
        rec.set_time("frame", sequence=frame)
        rec.set_time("time", timestamp=np.datetime64(int(frame * 1e9 / FPS), "ns"))
        for name, ranges in alarms.items():
            level = 2.0 if any(a <= frame < b for a, b in ranges) else 0.0
            rec.log(f"/{name}/collision_warning/level", rr.Scalars(level))
    rec.flush()
    _log_run_markers(rec, path)
    rec.disconnect()
    return path


def _marked(run, entity: str) -> list[int]:  # type: ignore[no-untyped-def]
    values = run.scalars(entity)
    return [int(f) for f, v in zip(run.frames, values, strict=True) if np.isfinite(v)]


def test_markers_sit_on_exactly_the_known_frames(tmp_path: Path) -> None:
    run = read_run(_constructed_run(tmp_path / "run.rrd", ALARMS, COLLISION))
    assert _marked(run, "/markers/a/early_alarm") == [40]
    assert _marked(run, "/markers/a/late_alarm") == [120]
    assert _marked(run, "/markers/a/false_alarm") == []
    assert _marked(run, "/markers/a/missed_alarm") == []
    for kind in ("early_alarm", "late_alarm", "false_alarm", "missed_alarm"):
        assert _marked(run, f"/markers/b/{kind}") == []
    differ = run.scalars("/markers/disagreement/a-vs-b")
    expected = [f for f in range(N_FRAMES) if 40 <= f < 45 or 80 <= f < 120]
    assert [int(f) for f, v in zip(run.frames, differ, strict=True) if v == 1.0] == expected
    # The text log a user jumps from: a line per marker at its frame (the summary lists them all;
    # the dataframe reader keeps one row per frame).
    log = run.store.reader(index="frame", contents=["/markers/log"]).to_pandas()
    logged = {int(f) for f in log["frame"]}
    assert {40, 80, 120} <= logged
    summary = run.store.reader(index=None, contents=["/markers/summary"]).to_pandas()
    text = str(summary.iloc[0]["/markers/summary:TextDocument:text"][0])
    assert "| constructed | a | looming |" in text
    assert "- frame 40: a: early alarm" in text
    assert "- frame 120: a: late alarm, lead time 1.00 s" in text
    assert "- frame 80: a and b disagree on frames 80-119: only b alarms" in text
    assert "- frame 40: a and b disagree on frames 40-44: only a alarms" in text


def test_a_drive_without_collision_marks_false_alarms(tmp_path: Path) -> None:
    run = read_run(_constructed_run(tmp_path / "safe.rrd", {"a": [(10, 13), (60, 61)], "b": []}, None))
    assert _marked(run, "/markers/a/false_alarm") == [10, 60]
    assert _marked(run, "/markers/b/false_alarm") == []


def test_eval_equals_the_numbers_computed_by_hand(tmp_path: Path) -> None:
    rrd = _constructed_run(tmp_path / "run.rrd", ALARMS, COLLISION)
    out = tmp_path / "eval.json"
    result = run_cli("eval", str(rrd), "--json", str(out))
    assert result.returncode == 0, result.stderr
    rows = {r["variant"]: r for r in json.loads(out.read_text())["clips"]}
    # a: first alarm in [150 - 105, 150 + 30] is frame 120: lead (150 - 120) / 30 = 1.0 s, late.
    assert rows["a"]["lead_time_s"] == pytest.approx(1.0, abs=1e-6)
    assert (rows["a"]["in_time"], rows["a"]["late"], rows["a"]["early"], rows["a"]["missed"]) == (1, 1, 1, 0)
    assert rows["b"]["lead_time_s"] == pytest.approx(70 / FPS, abs=1e-3)
    assert (rows["b"]["in_time"], rows["b"]["late"], rows["b"]["early"], rows["b"]["missed"]) == (1, 0, 0, 0)
    assert rows["a"]["alarm_frames"] == 5 + 41 and rows["b"]["alarm_frames"] == 81
    assert rows["a"]["disagree_frames"] == 45
    # A label overrides the truth: collision at 130 puts frame 40 in the window (130 - 105 = 25).
    labels = tmp_path / "labels.csv"
    labels.write_text("clip,collision_frame\nconstructed.mcap,130\n")
    result = run_cli(
        "eval", str(rrd), "--labels", str(labels), "--json", str(out), "--csv", str(tmp_path / "e.csv")
    )
    assert result.returncode == 0, result.stderr
    rows = {r["variant"]: r for r in json.loads(out.read_text())["clips"]}
    assert rows["a"]["lead_time_s"] == pytest.approx(3.0, abs=1e-6) and rows["a"]["early"] == 0
    assert (tmp_path / "e.csv").read_text().startswith("recording,variant")
    # Labelled safe: every alarm episode is a false alarm.
    labels.write_text("clip,collision_frame\nconstructed,\n")
    result = run_cli("eval", str(rrd), "--labels", str(labels), "--json", str(out))
    rows = {r["variant"]: r for r in json.loads(out.read_text())["clips"]}
    assert rows["a"]["false_alarms"] == 2 and rows["b"]["false_alarms"] == 1


def test_eval_writes_the_plots(tmp_path: Path) -> None:
    rrd = tmp_path / "run.rrd"
    assert (
        run_cli(
            "run", str(RECORDINGS / "synth_approach.mcap"), "--frames", "100:164", "-o", str(rrd)
        ).returncode
        == 0
    )
    result = run_cli("eval", str(rrd), "--plot", str(tmp_path / "plots"))
    assert result.returncode == 0, result.stderr
    for name in ("alarms", "lgmd"):
        png = tmp_path / "plots" / f"synth_approach_{name}.png"
        assert png.stat().st_size > 10_000


def test_a_run_marks_where_its_variants_differ(tmp_path: Path) -> None:
    """The default run (both seed-000 variants) on the approach drive: its disagreement markers are
    the frames where the two logged warning levels differ, and its summary prints the table."""
    rrd = tmp_path / "approach.rrd"
    result = run_cli("run", str(RECORDINGS / "synth_approach.mcap"), "-o", str(rrd), "--no-progress")
    assert result.returncode == 0, result.stderr
    assert "markers" in result.stderr and "original" in result.stderr and "improved" in result.stderr
    run = read_run(rrd)
    original = run.scalars("/original/collision_warning/level") >= 2
    improved = run.scalars("/improved/collision_warning/level") >= 2
    differ = run.scalars("/markers/disagreement/original-vs-improved") == 1.0
    assert np.array_equal(differ, original != improved)
    assert differ.any()
    if not original.any():  # the original misses this collision: marked at the collision frame
        assert _marked(run, "/markers/original/missed_alarm") == [run.collision_frame]


def test_compare_puts_two_runs_on_one_timeline(tmp_path: Path) -> None:
    drive = RECORDINGS / "synth_approach.mcap"
    a, b, ab = tmp_path / "a.rrd", tmp_path / "b.rrd", tmp_path / "ab.rrd"
    for path, variant in ((a, "improved"), (b, "improved")):
        result = run_cli("run", str(drive), "--variant", variant, "--frames", "120:164", "-o", str(path))
        assert result.returncode == 0, result.stderr
    result = run_cli("compare", str(a), str(b), "-o", str(ab))
    assert result.returncode == 0, result.stderr
    run = read_run(ab)
    assert [v.name for v in run.variants] == ["improved-a", "improved-b"]
    level_a = run.scalars("/improved-a/collision_warning/level")
    level_b = run.scalars("/improved-b/collision_warning/level")
    assert run.frames.tolist() == list(range(120, 164))
    assert np.isfinite(level_a).all() and np.isfinite(level_b).all()
    assert np.array_equal(level_a, level_b)  # the same code on the same drive
    assert run.has_entity("/markers/disagreement/improved-a-vs-improved-b")
    assert run.collision_frame == 163
    # A run of another drive is refused with one line.
    other = tmp_path / "other.rrd"
    run_cli(
        "run",
        str(RECORDINGS / "synth_receding.mcap"),
        "--variant",
        "improved",
        "--frames",
        "0:5",
        "-o",
        str(other),
    )
    result = run_cli("compare", str(a), str(other), "-o", str(tmp_path / "x.rrd"))
    assert result.returncode == 2 and "not the same drive" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_bug_report_holds_its_config_and_reproduces(tmp_path: Path) -> None:
    bug = tmp_path / "bug.rrd"
    result = run_cli(
        "report",
        str(RECORDINGS / "synth_approach.mcap"),
        "--frames",
        "140:160",
        "--variant",
        "improved",
        "--note",
        "warns too late",
        "-o",
        str(bug),
    )
    assert result.returncode == 0, result.stderr
    manifest = read_manifest(bug)
    # Seed 000 settles in 2 s: 60 frames at 30 fps before the slice.
    assert (manifest.start, manifest.stop, manifest.report_frames) == (80, 160, (140, 160))
    assert manifest.note == "warns too late"
    assert "T_sp" in manifest.variants[0].config_toml and manifest.variants[0].stack == "looming"
    assert manifest.commit is None or len(manifest.commit) == 40
    assert manifest.packages["rerun-sdk"].startswith("0.41")
    assert manifest.command.startswith("replay report")
    info = read_run(bug).store.reader(index=None, contents=["/run/info"]).to_pandas()
    text = str(info.iloc[0]["/run/info:TextDocument:text"][0])
    assert "warns too late" in text and "rerun-sdk" in text and "[lgmd]" in text
    result = run_cli("report", "--reproduce", str(bug))
    assert result.returncode == 0 and result.stdout.startswith("identical"), result.stdout + result.stderr
    changed = tmp_path / "improved.toml"
    changed.write_text(manifest.variants[0].config_toml.replace("T_sp = 0.78", "T_sp = 0.5"))
    result = run_cli("report", "--reproduce", str(bug), "--variant", str(changed))
    assert result.returncode == 1
    assert result.stdout.startswith("differs: first at frame ") and "/improved/lgmd/" in result.stdout


def test_diff_runs_sees_identical_and_different_runs(tmp_path: Path) -> None:
    drive = RECORDINGS / "synth_approach.mcap"
    a, b, c = tmp_path / "a.rrd", tmp_path / "b.rrd", tmp_path / "c.rrd"
    for path, frames in ((a, "150:160"), (b, "150:160"), (c, "150:161")):
        assert (
            run_cli(
                "run", str(drive), "--variant", "improved", "--frames", frames, "-o", str(path)
            ).returncode
            == 0
        )
    assert diff_runs(a, b) is None
    difference = diff_runs(a, c)
    assert difference is not None and difference.frame == 160


def test_sweep_ranks_the_grid_and_writes_csv(tmp_path: Path) -> None:
    out = tmp_path / "sweep.csv"
    result = run_cli(
        "sweep",
        str(RECORDINGS / "synth_approach.mcap"),
        "--variant",
        "improved",
        "--set",
        "lgmd.T_sp=0.7,0.78",
        "--metric",
        "lead_time_s",
        "--frames",
        "100:164",
        "--csv",
        str(out),
    )
    assert result.returncode == 0, result.stderr
    lines = out.read_text().splitlines()
    assert lines[0].startswith("lgmd.T_sp,recordings")
    assert len(lines) == 3 and {ln.split(",")[0] for ln in lines[1:]} == {"0.7", "0.78"}
    result = run_cli(
        "sweep", str(RECORDINGS / "synth_approach.mcap"), "--variant", "improved", "--set", "lgmd.nope=1"
    )
    assert result.returncode == 2 and "nope" in result.stderr


DEV = SHARED / "dev-only"
HERE = Path(__file__).parent


@pytest.mark.skipif(not (DEV / "collision_labels.csv").is_file(), reason="dev-only clips absent (../shared)")
def test_eval_on_real_clips_prints_the_per_clip_table(tmp_path: Path) -> None:
    clips = [DEV / "serial_vehicle_collision.mp4", DEV / "nc07.mp4"]
    result = run_cli(
        "eval",
        *map(str, clips),
        "--labels",
        str(DEV / "collision_labels.csv"),
        "--json",
        str(tmp_path / "e.json"),
    )
    assert result.returncode == 0, result.stderr
    assert "== original" in result.stdout and "== improved" in result.stdout and "== totals" in result.stdout
    rows = json.loads((tmp_path / "e.json").read_text())["clips"]
    crash = {r["variant"]: r for r in rows if r["recording"] == "serial_vehicle_collision"}
    safe = {r["variant"]: r for r in rows if r["recording"] == "nc07"}
    assert all(r["collision_frame"] == 95 for r in crash.values())
    assert all("false_alarms" in r for r in safe.values())
    # nc07's oncoming van passes beside the camera on a curve: in the straight-ahead corridor of
    # the uncalibrated camera, but its box expands about a point beside itself (path_centre).
    assert safe["improved"]["false_alarms"] == 0
    assert crash["improved"]["in_time"] == 1
    # Where the road-plane warp engaged (README: on 0-30 % of the frames of the real crash clips).
    assert 0.0 <= crash["improved"]["road_cancelled_share"] <= 1.0
    assert crash["original"].get("road_cancelled_share") is None  # the original has no road plane


def test_seed001_run_marks_false_and_missed_detections(tmp_path: Path) -> None:
    """Where boxes have truth: the per-frame false and missed detection counts logged as markers
    equal those computed here from the run's own detections and true boxes (IoU >= 0.5, one to
    one; true boxes under 20 px tall are not counted as missed)."""
    from scipy.optimize import linear_sum_assignment

    rrd = tmp_path / "bsd.rrd"
    drive = RECORDINGS / "synth_bsd_highway.mcap"
    result = run_cli("run", str(drive), "--variant", "bsd_baseline", "--frames", "60:90", "-o", str(rrd))
    assert result.returncode == 0, result.stderr
    run = read_run(rrd)
    found = run.boxes("/bsd_baseline/detector/boxes")
    truth = run.truth_boxes or {}
    false_counts, missed_counts = [], []
    for frame in run.frames.tolist():
        d = found.get(frame, np.zeros((0, 4)))
        t = truth.get(frame, np.zeros((0, 4)))
        matched: set[int] = set()
        if len(d) and len(t):
            iou = np.zeros((len(d), len(t)))
            for i, a in enumerate(d):
                for j, b in enumerate(t):
                    w = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
                    h = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
                    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - w * h
                    iou[i, j] = w * h / union if union > 0 else 0.0
            rows, cols = linear_sum_assignment(-iou)
            matched = {int(c) for r, c in zip(rows, cols, strict=True) if iou[r, c] >= 0.5}
        false_counts.append(len(d) - len(matched))
        missed_counts.append(sum(1 for j in range(len(t)) if t[j, 3] - t[j, 1] >= 20 and j not in matched))
    assert run.scalars("/markers/bsd_baseline/false_detections").tolist() == false_counts
    assert run.scalars("/markers/bsd_baseline/missed_detections").tolist() == missed_counts
    assert sum(missed_counts) + sum(false_counts) > 0  # the drive exercises both


def test_eval_gives_the_thesis_metrics_for_seed002(tmp_path: Path) -> None:
    """TDR, FPR, ATF, AFF, AFV (formulas 5-1..5-5) in `replay eval`, from the per-frame counts the
    run logged: TDR = true / actual, FPR = false / (actual + false), A*F per frame, AFV per vehicle."""
    rrd = tmp_path / "vj.rrd"
    result = run_cli(
        "run",
        str(RECORDINGS / "synth_approach.mcap"),
        "--variant",
        "vj_active",
        "--frames",
        "100:130",
        "-o",
        str(rrd),
    )
    assert result.returncode == 0, result.stderr
    assert "TDR" in result.stderr  # in the run summary too
    out = tmp_path / "e.json"
    assert run_cli("eval", str(rrd), "--json", str(out)).returncode == 0
    (row,) = json.loads(out.read_text())["clips"]
    run = read_run(rrd)
    true, false, missed = (
        np.nansum(run.scalars(f"/vj_active/metrics/{k}")) for k in ("true", "false", "missed")
    )
    actual, frames = true + missed, np.isfinite(run.scalars("/vj_active/metrics/true")).sum()
    assert row["TDR"] == pytest.approx(true / actual, abs=1e-4)
    assert row["FPR"] == pytest.approx(false / (actual + false), abs=1e-4)
    assert row["ATF"] == pytest.approx(true / frames, abs=1e-4)
    assert row["AFF"] == pytest.approx(false / frames, abs=1e-4)
    assert row["AFV"] == pytest.approx(false / actual, abs=1e-4)
    assert row["precision"] is not None  # the raw cascade detections against the true boxes
