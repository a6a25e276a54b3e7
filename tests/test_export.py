"""`replay export`: a real run written back to MCAP, read with the mcap library and the Foxglove
schemas, and compared with what the .rrd holds, frame by frame."""

from __future__ import annotations

import argparse
import json
import math
import warnings
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import rerun as rr
from mcap.reader import make_reader
from mcap.records import Chunk
from mcap.stream_reader import StreamReader
from mcap_protobuf.decoder import DecoderFactory

from replay import export_cli
from replay.cli import main
from replay.errors import InputError
from replay.export import export_run
from replay.rrd_read import RunReader
from replay.signals import read_manifest
from tests.conftest import RECORDINGS

FRAMES = "0:30"
N_FRAMES = 30


@pytest.fixture(scope="module")
def shaky(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """Seed 000 (original, improved) on the shaky drive, and its export."""
    folder = tmp_path_factory.mktemp("export_shaky")
    rrd = folder / "shaky.rrd"
    assert (
        main(
            ["run", str(RECORDINGS / "synth_shaky.mcap"), "--frames", FRAMES, "-o", str(rrd), "--no-progress"]
        )
        == 0
    )
    out = folder / "shaky.mcap"
    export_run(rrd, out)
    return rrd, out


@pytest.fixture(scope="module")
def bsd(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """Seed 001 (bsd_baseline, bsd_proposed) on the highway drive: lane strips and tracks."""
    folder = tmp_path_factory.mktemp("export_bsd")
    rrd = folder / "bsd.rrd"
    args = [
        "run",
        str(RECORDINGS / "synth_bsd_highway.mcap"),
        "--frames",
        FRAMES,
        "-o",
        str(rrd),
        "--no-progress",
    ]
    assert main([*args, "--variant", "bsd_baseline", "--variant", "bsd_proposed"]) == 0
    out = folder / "bsd.mcap"
    export_run(rrd, out)
    return rrd, out


def read_mcap(path: Path) -> dict[str, list[tuple[Any, Any]]]:
    """{topic: [(mcap message, decoded)]}: protobuf with the Foxglove schemas, JSON parsed."""
    factory = DecoderFactory()
    topics: dict[str, list[tuple[Any, Any]]] = defaultdict(list)
    with open(path, "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages(log_time_order=True):
            if channel.message_encoding == "json":
                decoded = json.loads(message.data)
            else:
                decoder = factory.decoder_for(channel.message_encoding, schema)
                assert decoder is not None, channel.topic
                decoded = decoder(message.data)
            topics[channel.topic].append((message, decoded))
    return topics


def rrd_store(path: Path) -> Any:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rr.chunk.RrdReader(str(path)).stream().collect()


def frame_times(rrd: Path) -> tuple[list[int], list[int], list[bytes]]:
    """The camera's frames, their `time` (ns) and their JPEG bytes, straight from the .rrd."""
    frame = rrd_store(rrd).reader(index="frame", contents=["/camera"]).to_pandas().sort_values("frame")
    times = frame["time"].to_numpy("datetime64[ns]").astype(np.int64).tolist()
    blobs = [bytes(np.asarray(c[0], np.uint8)) for c in frame["/camera:EncodedImage:blob"]]
    return frame["frame"].astype(int).tolist(), times, blobs


def entities_with(rrd: Path, archetype: str, prefix: str = "/") -> list[str]:
    schema = rrd_store(rrd).schema()
    return sorted(
        {
            str(c.entity_path)
            for c in schema.component_columns()
            if not c.is_static
            and str(c.component).startswith(f"{archetype}:")
            and str(c.entity_path).startswith(prefix)
        }
    )


def by_entity(drawn: Any, kind: int) -> dict[str, list[Any]]:
    out: dict[str, list[Any]] = defaultdict(list)
    for p in drawn.points:
        if p.type == kind:
            out[{m.key: m.value for m in p.metadata}["entity"]].append(p)
    return out


def xy(points: Any) -> np.ndarray:
    return np.array([[p.x, p.y] for p in points], np.float64).reshape(-1, 2)


def ns(ts: Any) -> int:
    return ts.seconds * 1_000_000_000 + ts.nanos


def test_camera_messages_are_the_rrd_jpegs_at_the_rrd_times(shaky: tuple[Path, Path]) -> None:
    rrd, out = shaky
    frames, times, blobs = frame_times(rrd)
    camera = read_mcap(out)["/camera"]
    assert len(frames) == N_FRAMES and len(camera) == N_FRAMES
    for (message, image), t, blob in zip(camera, times, blobs, strict=True):
        assert type(image).__name__ == "CompressedImage"
        assert image.format == "jpeg" and image.frame_id == "camera"
        assert image.data == blob
        assert message.log_time == t == message.publish_time == ns(image.timestamp)


def check_boxes(rrd: Path, out: Path, groups: list[str]) -> int:
    """Every group's boxes, frame by frame and entity by entity; returns how many were compared."""
    from replay.signals import read_run

    run = read_run(rrd)
    _, times, _ = frame_times(rrd)
    topics = read_mcap(out)
    compared = 0
    for group in groups:
        messages = topics[f"/{group}/annotations"]
        # One message per frame, also where nothing is drawn, at the frame's time.
        assert [m.log_time for m, _ in messages] == times
        assert all(ns(p.timestamp) == m.log_time for m, a in messages for p in a.points)
        for entity in entities_with(rrd, "Boxes2D", f"/{group}/"):
            truth = run.boxes(entity)
            for f, (_, drawn) in enumerate(messages):
                loops = by_entity(drawn, 2).get(entity, [])
                expected = truth.get(f, np.zeros((0, 4)))
                assert len(loops) == len(expected), (entity, f)
                for loop, (x1, y1, x2, y2) in zip(loops, expected, strict=True):
                    corners = xy(loop.points)
                    want = [[x1, y1], [x2, y1], [x2, y2], [x1, y2]]
                    assert np.abs(corners - want).max() < 0.01, (entity, f)
                compared += len(expected)
    return compared


def test_annotations_hold_every_variants_boxes_frame_by_frame(shaky: tuple[Path, Path]) -> None:
    rrd, out = shaky
    assert check_boxes(rrd, out, ["original", "improved", "ground_truth"]) > 100


def test_bsd_lane_strips_tracks_and_labels(bsd: tuple[Path, Path]) -> None:
    rrd, out = bsd
    assert check_boxes(rrd, out, ["bsd_baseline", "bsd_proposed", "ground_truth"]) > 50
    reader = RunReader(rrd)
    topics = read_mcap(out)
    strips_seen = 0
    for group in ("bsd_baseline", "bsd_proposed", "ground_truth"):
        messages = topics[f"/{group}/annotations"]
        for entity in entities_with(rrd, "LineStrips2D", f"/{group}/"):
            truth = reader.strips(entity)
            for f, (_, drawn) in enumerate(messages):
                got = by_entity(drawn, 3).get(entity, [])
                expected = truth.get(f, [])
                assert len(got) == len(expected), (entity, f)
                for strip, want in zip(got, expected, strict=True):
                    assert np.abs(xy(strip.points) - want).max() < 0.01
                strips_seen += len(expected) if entity.endswith("/lanes/lines") else 0
    assert strips_seen > 0  # the fitted lane lines are there
    tracks = sum(
        len(by_entity(a, 2).get("/bsd_proposed/tracking/boxes", []))
        for _, a in topics["/bsd_proposed/annotations"]
    )
    assert tracks > 0
    # Labels as Rerun shows them: at each box's top-left corner, not where show_labels is off.
    shown = "/bsd_proposed/collision/boxes"
    labels = reader.labels(shown, "Boxes2D")
    hidden = reader.component("/bsd_proposed/tracking/boxes", "Boxes2D:show_labels")
    assert any(labels.values()) and not any(bool(c[0]) for c in hidden.values())
    for f, (_, drawn) in enumerate(topics["/bsd_proposed/annotations"]):
        texts = [t for t in drawn.texts if t.metadata[0].value == shown]
        assert [t.text for t in texts] == labels.get(f, [])
        corners = [xy(b.points)[0] for b in by_entity(drawn, 2).get(shown, [])]
        assert all(np.allclose([t.position.x, t.position.y], c) for t, c in zip(texts, corners, strict=True))
        assert not [t for t in drawn.texts if t.metadata[0].value == "/bsd_proposed/tracking/boxes"]


def test_points_and_arrows_are_drawn(shaky: tuple[Path, Path]) -> None:
    rrd, out = shaky
    reader = RunReader(rrd)
    messages = read_mcap(out)["/improved/annotations"]
    vectors = reader.component("/improved/global_motion/global_vector", "Arrows2D:vectors")
    origins = reader.component("/improved/global_motion/global_vector", "Arrows2D:origins")
    for f, (_, drawn) in enumerate(messages):
        (arrow,) = by_entity(drawn, 4).get("/improved/global_motion/global_vector", [None])
        if f not in vectors:
            assert arrow is None
            continue
        o, v = np.asarray(origins[f][0], float), np.asarray(vectors[f][0], float)
        assert np.abs(xy(arrow.points) - [o, o + v]).max() < 0.01
    centres = reader.component("/improved/regions/centres", "Points2D:positions")
    for f, (_, drawn) in enumerate(messages):
        points = by_entity(drawn, 1).get("/improved/regions/centres", [])
        assert sum(len(p.points) for p in points) == len(centres.get(f, []))


def test_every_scalar_topic_equals_the_rrd_series(shaky: tuple[Path, Path]) -> None:
    rrd, out = shaky
    frames, times, _ = frame_times(rrd)
    frame_at = dict(zip(times, frames, strict=True))
    reader = RunReader(rrd)
    topics = read_mcap(out)
    scalars = entities_with(rrd, "Scalars")
    assert "/improved/collision_warning/level" in scalars and "/improved/lgmd/membrane_potential" in scalars
    for entity in scalars:
        truth = reader.scalars(entity)
        got = {frame_at[m.log_time]: value["value"] for m, value in topics.get(entity, [])}
        assert got.keys() == truth.keys(), entity
        for f, want in truth.items():
            assert (got[f] is None and not math.isfinite(want)) or got[f] == want, (entity, f)
    with open(out, "rb") as f:
        channels = make_reader(f).get_summary().channels.values()
    schema_of = {c.topic: c for c in channels}
    assert schema_of["/improved/collision_warning/level"].message_encoding == "json"


def test_text_logs_become_foxglove_logs(shaky: tuple[Path, Path]) -> None:
    rrd, out = shaky
    topics = read_mcap(out)
    reader = RunReader(rrd)
    entities = entities_with(rrd, "TextLog")
    assert "/improved/collision_warning/events" in entities
    for entity in entities:
        texts = reader.component(entity, "TextLog:text")
        logs = topics[entity]
        assert [log.message for _, log in logs] == [str(t[0]) for _, t in sorted(texts.items())]
        assert all(log.name == entity and log.level > 0 for _, log in logs)


def test_manifest_metadata_and_zstd_chunks(shaky: tuple[Path, Path]) -> None:
    rrd, out = shaky
    with open(out, "rb") as f:
        metadata = {m.name: m.metadata for m in make_reader(f).iter_metadata()}
    assert json.loads(metadata["adas_replay"]["manifest"]) == json.loads(read_manifest(rrd).to_json())
    with open(out, "rb") as f:
        chunks = [r for r in StreamReader(f, emit_chunks=True).records if isinstance(r, Chunk)]
    assert chunks and all(c.compression == "zstd" for c in chunks)


def test_video_stream_camera_becomes_compressed_video(tmp_path: Path) -> None:
    rrd = tmp_path / "video.rrd"
    rec = rr.RecordingStream("video_export_test")
    rec.save(str(rrd))
    rec.log("/camera", rr.VideoStream(codec=rr.VideoCodec.H264), static=True)
    samples = [bytes([0, 0, 0, 1, 0x65, i]) for i in range(5)]
    for i, sample in enumerate(samples):
        rec.set_time("frame", sequence=i)
        rec.set_time("time", timestamp=np.datetime64(1_000_000_000 + i * 33_333_333, "ns"))
        rec.log("/camera", rr.VideoStream.from_fields(sample=sample))
        if i % 2 == 0:  # drawn on even frames only: the odd ones get an empty ImageAnnotations
            rec.log("/v/boxes", rr.Boxes2D(centers=[[10, 10]], half_sizes=[[2, 3]]))
        else:
            rec.log("/v/boxes", rr.Clear(recursive=False))
    rec.disconnect()
    summary = export_run(rrd, tmp_path / "video.mcap")
    assert summary.camera_format == "h264" and summary.messages["/camera"] == 5
    topics = read_mcap(tmp_path / "video.mcap")
    assert [type(v).__name__ for _, v in topics["/camera"]] == ["CompressedVideo"] * 5
    assert [v.data for _, v in topics["/camera"]] == samples
    assert [v.format for _, v in topics["/camera"]] == ["h264"] * 5
    assert [len(a.points) for _, a in topics["/v/annotations"]] == [1, 0, 1, 0, 1]
    assert xy(topics["/v/annotations"][0][1].points[0].points).tolist() == [
        [8, 7],
        [12, 7],
        [12, 13],
        [8, 13],
    ]


def test_bad_input_is_one_line_naming_the_file(tmp_path: Path) -> None:
    text = tmp_path / "notes.rrd"
    text.write_text("not a recording\n")
    no_camera = tmp_path / "scalars_only.rrd"
    rec = rr.RecordingStream("no_camera_test")
    rec.save(str(no_camera))
    rec.set_time("frame", sequence=0)
    rec.log("/x", rr.Scalars(1.0))
    rec.disconnect()
    cases = {
        tmp_path / "missing.rrd": "not found",
        text: "not a readable .rrd",
        RECORDINGS / "synth_shaky.mcap": "not an .rrd",
        no_camera: "no /camera",
    }
    for path, problem in cases.items():
        with pytest.raises(InputError) as err:
            export_run(path, tmp_path / "out.mcap")
        message = str(err.value)
        assert "\n" not in message and str(path) in message and problem in message, message
    with pytest.raises(InputError, match="must be an .mcap"):
        export_run(no_camera, tmp_path / "out.rrd")


def test_cli_command_prints_a_short_summary(
    shaky: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    rrd, _ = shaky
    parser = argparse.ArgumentParser()
    export_cli.add_commands(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["export", str(rrd), "-o", str(tmp_path / "r.mcap")])
    assert args.command in export_cli.COMMANDS
    assert export_cli.run(args) == 0
    printed = capsys.readouterr().out.strip().splitlines()
    assert len(printed) <= 5 and "30 frames" in printed[0]
    assert "/improved/annotations 30" in printed[2]
    assert (tmp_path / "r.mcap").stat().st_size > 0
