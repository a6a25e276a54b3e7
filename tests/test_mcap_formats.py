"""MCAP recordings as other tools write them, and MCAP files damaged the way loggers damage them.

The Foxglove recordings are written here with foxglove-sdk itself (CompressedImage, RawImage,
CompressedVideo in H.264 and H.265, CameraCalibration); the video packets come from PyAV's
encoders. Each is replayed and the frames compared with what was written: count, pixels (colours
not swapped), timestamps. Damage: the bundled drive cut at 10, 50 and 90 % of its bytes, and with a
byte flipped inside one chunk.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from fractions import Fraction
from pathlib import Path

import av
import cv2
import foxglove
import numpy as np
import pytest
import zstandard
from foxglove.channels import (
    CameraCalibrationChannel,
    CompressedImageChannel,
    CompressedVideoChannel,
    RawImageChannel,
)
from foxglove.messages import CameraCalibration, CompressedImage, CompressedVideo, RawImage, Timestamp
from mcap.reader import make_reader

from replay.cli import main as replay_main
from replay.readers import open_recording
from tests.conftest import RECORDINGS, read_rrd, run_cli

WIDTH, HEIGHT, FRAMES = 96, 64, 24
START_NS = 1_700_000_000_000_000_000
PERIOD_NS = 40_000_000  # 25 fps
# BGR colours whose channels all differ, so an RGB/BGR swap shows.
LEFT_BGR, RIGHT_BGR = (30, 90, 220), (200, 160, 20)


def pattern(i: int) -> np.ndarray:
    """Frame i: two coloured halves and a white bar at x = 3 i, so frames can be told apart."""
    image = np.empty((HEIGHT, WIDTH, 3), np.uint8)
    image[:, : WIDTH // 2] = LEFT_BGR
    image[:, WIDTH // 2 :] = RIGHT_BGR
    image[20:44, 3 * i : 3 * i + 8] = 255
    return image


def stamp(i: int) -> int:
    return START_NS + i * PERIOD_NS


def timestamp(ns: int) -> Timestamp:
    return Timestamp(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000)


@contextlib.contextmanager
def foxglove_file(path: Path) -> Iterator[foxglove.Context]:
    context = foxglove.Context()
    with foxglove.open_mcap(path, allow_overwrite=True, context=context):
        yield context


def encode_stream(codec: str) -> list[bytes]:
    """PyAV packets, one per frame, no B-frames: what a robot's H.264/H.265 logger produces."""
    encoder = av.CodecContext.create(codec, "w")
    encoder.width, encoder.height, encoder.pix_fmt = WIDTH, HEIGHT, "yuv420p"
    encoder.time_base = Fraction(1, 25)
    encoder.max_b_frames = 0
    encoder.gop_size = 10
    if codec == "libx265":
        encoder.options = {
            "preset": "ultrafast",
            "x265-params": "bframes=0:scenecut=0:repeat-headers=1:log-level=error",
        }
    else:
        encoder.options = {"preset": "veryfast", "tune": "zerolatency", "x264-params": "scenecut=0"}
    packets: list[bytes] = []
    for i in range(FRAMES):
        frame = av.VideoFrame.from_ndarray(pattern(i), format="bgr24")
        frame.pts = i
        packets += [bytes(p) for p in encoder.encode(frame)]
    packets += [bytes(p) for p in encoder.encode(None)]
    assert len(packets) == FRAMES
    return packets


def _assert_frames_match(path: Path, tolerance: float, expected_count: int = FRAMES) -> list:  # type: ignore[type-arg]
    recording = open_recording(path)
    frames = list(recording.frames())
    assert len(frames) == expected_count
    for frame in frames:
        assert frame.timestamp_ns == stamp(frame.index)
        error = np.abs(frame.image.astype(int) - pattern(frame.index)).mean()
        assert error <= tolerance, (frame.index, error)
        # Colours not swapped: the left half is red-dominant in BGR order, as written.
        left = frame.image[5:15, 5:40].reshape(-1, 3).mean(axis=0)
        assert np.abs(left - LEFT_BGR).max() < 12
    assert recording.fps == pytest.approx(25.0, rel=1e-3)
    return frames


def test_foxglove_compressed_and_raw_images(tmp_path: Path) -> None:
    jpeg_path, raw_path = tmp_path / "jpeg.mcap", tmp_path / "raw.mcap"
    with foxglove_file(jpeg_path) as context:
        channel = CompressedImageChannel("/cam/compressed", context=context)
        for i in range(FRAMES):
            data = cv2.imencode(".jpg", pattern(i), [cv2.IMWRITE_JPEG_QUALITY, 95])[1].tobytes()
            message = CompressedImage(timestamp=timestamp(stamp(i)), frame_id="cam", data=data, format="jpeg")
            channel.log(message, log_time=stamp(i))
    frames = _assert_frames_match(jpeg_path, tolerance=4.0)
    assert frames[0].jpeg is not None  # passed through to Rerun without re-encoding

    with foxglove_file(raw_path) as context:
        channel = RawImageChannel("/cam/raw", context=context)
        calibration = CameraCalibrationChannel("/cam/calibration", context=context)
        calibration.log(
            CameraCalibration(
                timestamp=timestamp(START_NS),
                frame_id="cam",
                width=WIDTH,
                height=HEIGHT,
                distortion_model="plumb_bob",
                D=[-0.1, 0.01, 0.0, 0.0, 0.0],
                K=[80.0, 0, 47.5, 0, 81.0, 31.5, 0, 0, 1],
            ),
            log_time=START_NS,
        )
        for i in range(FRAMES):
            rgb = cv2.cvtColor(pattern(i), cv2.COLOR_BGR2RGB)
            message = RawImage(
                timestamp=timestamp(stamp(i)),
                frame_id="cam",
                width=WIDTH,
                height=HEIGHT,
                encoding="rgb8",
                step=WIDTH * 3,
                data=rgb.tobytes(),
            )
            channel.log(message, log_time=stamp(i))
    _assert_frames_match(raw_path, tolerance=0.0)  # raw: exact
    recording = open_recording(raw_path)
    camera = recording.camera
    assert (camera.fx, camera.fy, camera.cx, camera.distortion) == (80.0, 81.0, 47.5, (-0.1, 0.01, 0.0))
    assert recording.camera_source == "foxglove.CameraCalibration on /cam/calibration"


@pytest.mark.parametrize(("codec", "fmt"), [("libx264", "h264"), ("libx265", "h265")])
def test_foxglove_compressed_video(tmp_path: Path, codec: str, fmt: str) -> None:
    path = tmp_path / f"{fmt}.mcap"
    with foxglove_file(path) as context:
        channel = CompressedVideoChannel("/cam/video", context=context)
        for i, packet in enumerate(encode_stream(codec)):
            message = CompressedVideo(timestamp=timestamp(stamp(i)), frame_id="cam", data=packet, format=fmt)
            channel.log(message, log_time=stamp(i))
    frames = _assert_frames_match(path, tolerance=6.0)
    assert frames[0].video is not None and frames[0].video.codec == fmt and frames[0].video.is_keyframe
    # A range that starts mid-GOP is decoded from the keyframe before it.
    assert [f.index for f in open_recording(path).frames(13, 17)] == [13, 14, 15, 16]

    # Replayed to Rerun: the camera is the recording's own packets as VideoStream samples.
    rrd = tmp_path / f"{fmt}.rrd"
    assert replay_main(["run", str(path), "--variant", "original", "-o", str(rrd), "--no-progress"]) == 0
    camera = read_rrd(rrd, "/camera")
    samples = [bytes(np.asarray(cell[0], np.uint8)) for cell in camera["/camera:VideoStream:sample"]]
    assert samples == [bytes(p) for p in encode_stream(codec)]


def test_video_that_starts_mid_gop_waits_for_a_keyframe(tmp_path: Path) -> None:
    path = tmp_path / "late.mcap"
    packets = encode_stream("libx264")  # keyframes at 0, 10, 20
    with foxglove_file(path) as context:
        channel = CompressedVideoChannel("/cam/video", context=context)
        for i in range(3, FRAMES):  # the logger started after the first keyframe
            message = CompressedVideo(timestamp=timestamp(stamp(i)), data=packets[i], format="h264")
            channel.log(message, log_time=stamp(i))
    recording = open_recording(path)
    frames = list(recording.frames())
    # Message indices count from the first message logged; 7 packets wait for the keyframe.
    assert [f.index for f in frames] == list(range(7, FRAMES - 3))
    assert recording.problems.messages == ["7 video packets before the first keyframe on /cam/video skipped"]
    for frame in frames:
        assert np.abs(frame.image.astype(int) - pattern(frame.index + 3)).mean() < 6.0


def test_a_packet_that_does_not_decode_is_skipped_and_said(tmp_path: Path) -> None:
    path = tmp_path / "garbled.mcap"
    packets = encode_stream("libx264")
    packets[5] = bytes(np.random.default_rng(0).integers(0, 256, 200, dtype=np.uint8))
    with foxglove_file(path) as context:
        channel = CompressedVideoChannel("/cam/video", context=context)
        for i, packet in enumerate(packets):
            channel.log(
                CompressedVideo(timestamp=timestamp(stamp(i)), data=packet, format="h264"), log_time=stamp(i)
            )
    recording = open_recording(path)
    frames = list(recording.frames())
    assert [f.index for f in frames] == [i for i in range(FRAMES) if i != 5]
    (problem,) = recording.problems.messages
    assert problem.startswith("packet 5 does not decode")
    # The pictures after it still match their frames (the decoder conceals what 5 would have changed).
    for frame in frames:
        assert np.abs(frame.image.astype(int) - pattern(frame.index)).mean() < 8.0, frame.index


def test_two_cameras_first_by_default_and_topic_picks(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    path = tmp_path / "two.mcap"
    with foxglove_file(path) as context:
        front = CompressedImageChannel("/front/image", context=context)
        rear = CompressedImageChannel("/rear/image", context=context)
        for i in range(4):
            for channel, image in ((front, pattern(i)), (rear, 255 - pattern(i))):
                data = cv2.imencode(".png", image)[1].tobytes()
                channel.log(CompressedImage(timestamp=timestamp(stamp(i)), data=data, format="png"))
    recording = open_recording(path)
    assert recording.image_topic == "/front/image"
    assert "replaying /front/image (also: /rear/image; pick with --topic)" in capsys.readouterr().err
    rear = open_recording(path, topic="/rear/image")
    assert np.array_equal(next(iter(rear.frames())).image, 255 - pattern(0))
    result = run_cli("run", str(path), "--topic", "/nope", "-o", str(tmp_path / "x.rrd"))
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2 and len(lines) == 1
    assert "--topic /nope: not an image topic here; image topics: /front/image, /rear/image" in lines[0]


# -- damage ------------------------------------------------------------------------------------
SOURCE = RECORDINGS / "synth_shaky.mcap"


def _image_messages_by_position(path: Path) -> tuple[list[tuple[float, float]], float]:
    """Where each camera message of an intact file lies, in file bytes: (start, end), its
    position inside a compressed chunk taken in proportion to the chunk's compression, and the
    largest span of file bytes one zstd block (128 KiB uncompressed) takes."""
    spans: list[tuple[float, float]] = []
    block_bytes = 0.0
    with open(path, "rb") as stream:
        reader = make_reader(stream)
        summary = reader.get_summary()
        camera = next(c.id for c in summary.channels.values() if c.topic == "/camera/image")
        for index in summary.chunk_indexes:
            stream.seek(index.chunk_start_offset)
            raw = stream.read(index.chunk_length)
            header = 9 + 28 + 4 + len(index.compression) + 8
            body = raw[header:]
            data = zstandard.ZstdDecompressor().decompress(body, max_output_size=index.uncompressed_size)
            ratio = len(body) / len(data)
            block_bytes = max(block_bytes, 131072 * ratio)
            position = 0
            while position < len(data):
                opcode = data[position]
                length = int.from_bytes(data[position + 1 : position + 9], "little")
                if opcode == 0x05 and int.from_bytes(data[position + 9 : position + 11], "little") == camera:
                    begin = index.chunk_start_offset + header + position * ratio
                    spans.append((begin, begin + (9 + length) * ratio))
                position += 9 + length
    return spans, block_bytes


@pytest.mark.parametrize("fraction", [0.1, 0.5, 0.9])
def test_truncated_mcap_replays_up_to_the_cut(tmp_path: Path, fraction: float) -> None:
    data = SOURCE.read_bytes()
    cut = int(len(data) * fraction)
    path = tmp_path / f"cut_{int(fraction * 100)}.mcap"
    path.write_bytes(data[:cut])
    intact = [(f.index, f.timestamp_ns) for f in open_recording(SOURCE).frames()]
    recording = open_recording(path)
    replayed = [(f.index, f.timestamp_ns, f.ground_truth is not None) for f in recording.frames()]
    # The frames replayed are the drive's first frames, each with its ground truth...
    assert [r[:2] for r in replayed] == intact[: len(replayed)]
    assert all(r[2] for r in replayed)
    # ... and every frame written before the cut is among them, but for the last zstd block
    # that the cut left incomplete (a decoder can only give whole blocks).
    spans, block_bytes = _image_messages_by_position(SOURCE)
    before_cut = sum(end <= cut for _, end in spans)
    within_block = sum(end <= cut and end > cut - block_bytes for _, end in spans)
    assert before_cut - within_block <= len(replayed) <= before_cut
    assert recording.frame_count == len(replayed) > 0
    (problem,) = recording.problems.messages
    assert problem.startswith(f"truncated at byte {cut}")

    rrd = tmp_path / "cut.rrd"
    result = run_cli("run", str(path), "--variant", "original", "-o", str(rrd), "--no-progress")
    assert result.returncode == 0, result.stderr
    warnings = [line for line in result.stderr.splitlines() if line.startswith("replay: warning")]
    assert len(warnings) == 1 and f"{len(replayed)} frames on /camera/image are readable" in warnings[0]
    assert "Traceback" not in result.stderr
    assert len(read_rrd(rrd, "/camera")) == len(replayed)


def test_corrupt_chunk_is_skipped_and_counted(tmp_path: Path) -> None:
    data = bytearray(SOURCE.read_bytes())
    with open(SOURCE, "rb") as stream:
        chunks = make_reader(stream).get_summary().chunk_indexes
    damaged = chunks[2]
    data[damaged.chunk_start_offset + damaged.chunk_length // 2] ^= 0xFF
    path = tmp_path / "flipped.mcap"
    path.write_bytes(bytes(data))
    intact = {f.index: f.timestamp_ns for f in open_recording(SOURCE).frames()}
    recording = open_recording(path)
    frames = {f.index: f.timestamp_ns for f in recording.frames()}
    lost = [i for i, ns in intact.items() if damaged.message_start_time <= ns <= damaged.message_end_time]
    assert sorted(frames) == sorted(set(intact) - set(lost)) and 0 < len(lost) < len(intact) // 2
    assert all(frames[i] == intact[i] for i in frames)
    (problem,) = recording.problems.messages
    assert problem.startswith(f"corrupt chunk at byte {damaged.chunk_start_offset} skipped")

    result = run_cli(
        "run", str(path), "--variant", "original", "-o", str(tmp_path / "f.rrd"), "--no-progress"
    )
    assert result.returncode == 0 and "Traceback" not in result.stderr
    assert "1 read problem(s)" in result.stderr and "corrupt chunk" in result.stderr


ROS2_TIME = """================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
"""


def test_foxglove_msgs_video_recorded_from_ros2(tmp_path: Path) -> None:
    """foxglove_msgs/msg/CompressedVideo in CDR: what ros2 bag records from foxglove_bridge users."""
    from mcap_ros2.writer import Writer as Ros2Writer

    definition = (
        "builtin_interfaces/Time timestamp\nstring frame_id\nuint8[] data\nstring format\n" + ROS2_TIME
    )
    path = tmp_path / "ros2_video.mcap"
    with open(path, "wb") as stream:
        writer = Ros2Writer(stream)
        schema = writer.register_msgdef("foxglove_msgs/msg/CompressedVideo", definition)
        for i, packet in enumerate(encode_stream("libx264")):
            ns = stamp(i)
            message = {
                "timestamp": {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000},
                "frame_id": "cam",
                "data": packet,
                "format": "h264",
            }
            writer.write_message("/cam/video", schema, message, log_time=ns, publish_time=ns)
        writer.finish()
    frames = _assert_frames_match(path, tolerance=6.0)
    assert frames[0].video is not None and frames[0].video.is_keyframe
