"""ROS bags as recordings: rosbag2 (mcap and sqlite3 storage) and ROS 1 .bag files written with
rosbags' own writers, read back through open_recording, whole and cut short."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import pytest
from rosbags.rosbag1 import Writer as Ros1Writer
from rosbags.rosbag2 import CompressionFormat, CompressionMode, StoragePlugin
from rosbags.rosbag2 import Writer as Ros2Writer
from rosbags.typesys import Stores, get_typestore

from replay.errors import InputError
from replay.readers import open_recording
from replay.readers.images import decode_raw
from replay.readers.rosbag_reader import RosbagRecording
from tests.conftest import read_rrd

ROS1 = get_typestore(Stores.ROS1_NOETIC)
ROS2 = get_typestore(Stores.ROS2_HUMBLE)
KINDS = ("mcap", "sqlite3", "ros1")
FORMAT_NAMES = {"mcap": "rosbag2 (mcap)", "sqlite3": "rosbag2 (sqlite3)", "ros1": "ROS 1 bag"}
W, H, N = 64, 48, 12
BAG_T0 = 1_000_000_000  # bag (receive) time of frame 0; frames every 100 ms
STAMP_T0 = 5_000_000_123  # header stamps differ from the bag times so the test can tell which is used

Message = tuple[str, str, int, Any]  # topic, msgtype, bag time, message


def rgb_frame(i: int) -> np.ndarray:
    """Frame i as RGB: red high and blue low everywhere (a swap is obvious), both stepping with i
    so frames differ, green a ramp across the image so pixels differ."""
    y, x = np.mgrid[0:H, 0:W]
    image = np.empty((H, W, 3), np.uint8)
    image[..., 0] = 200 + 4 * i
    image[..., 1] = (3 * x + y) % 256
    image[..., 2] = 20 + 4 * i
    return image


def _header(ts: Any, stamp_ns: int) -> Any:
    time = ts.types["builtin_interfaces/msg/Time"](sec=stamp_ns // 10**9, nanosec=stamp_ns % 10**9)
    extra = {"seq": 0} if ts is ROS1 else {}
    return ts.types["std_msgs/msg/Header"](stamp=time, frame_id="cam", **extra)


def image_msg(ts: Any, stamp_ns: int, pixels: np.ndarray, encoding: str, bigendian: bool = False) -> Any:
    height, width = pixels.shape[:2]
    data = np.ascontiguousarray(pixels).view(np.uint8).reshape(-1)
    return ts.types["sensor_msgs/msg/Image"](
        header=_header(ts, stamp_ns),
        height=height,
        width=width,
        encoding=encoding,
        is_bigendian=int(bigendian),
        step=data.size // height,
        data=data,
    )


def compressed_msg(ts: Any, stamp_ns: int, data: bytes, fmt: str) -> Any:
    return ts.types["sensor_msgs/msg/CompressedImage"](
        header=_header(ts, stamp_ns), format=fmt, data=np.frombuffer(data, np.uint8)
    )


def camera_info_msg(ts: Any, fx: float, cx: float, d: list[float], model: str) -> Any:
    k = np.array([fx, 0, cx, 0, fx + 1, 23.5, 0, 0, 1], float)
    r = np.eye(3).reshape(-1)
    p = np.array([fx, 0, cx, 0, 0, fx + 1, 23.5, 0, 0, 0, 1, 0], float)
    roi = ts.types["sensor_msgs/msg/RegionOfInterest"](
        x_offset=0, y_offset=0, height=0, width=0, do_rectify=False
    )
    fields = (
        {"D": np.array(d), "K": k, "R": r, "P": p}
        if ts is ROS1
        else {"d": np.array(d), "k": k, "r": r, "p": p}
    )
    return ts.types["sensor_msgs/msg/CameraInfo"](
        header=_header(ts, 1),
        height=H,
        width=W,
        distortion_model=model,
        binning_x=0,
        binning_y=0,
        roi=roi,
        **fields,
    )


def write_bag(path: Path, kind: str, messages: list[Message], compress: bool = False) -> Path:
    """A bag of ``kind`` (mcap / sqlite3 rosbag2 folder, or ros1 .bag) holding ``messages``;
    ``compress``: zstd storage compression for rosbag2, lz4 chunks for ROS 1."""
    ts = ROS1 if kind == "ros1" else ROS2
    if kind == "ros1":
        path = path.with_suffix(".bag")
        writer: Any = Ros1Writer(path)
        if compress:
            writer.set_compression(Ros1Writer.CompressionFormat.LZ4)
    else:
        plugin = StoragePlugin.MCAP if kind == "mcap" else StoragePlugin.SQLITE3
        writer = Ros2Writer(path, version=9, storage_plugin=plugin)
        if compress:
            writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
    with writer:
        connections: dict[str, Any] = {}
        for topic, msgtype, time_ns, message in messages:
            if topic not in connections:
                connections[topic] = writer.add_connection(topic, msgtype, typestore=ts)
            data = (
                ts.serialize_ros1(message, msgtype) if kind == "ros1" else ts.serialize_cdr(message, msgtype)
            )
            writer.write(connections[topic], time_ns, data)
    return path


def camera_messages(
    ts: Any, topic: str = "/cam/image_raw", encoding: str = "rgb8", frames: int = N
) -> list[Message]:
    convert = {"rgb8": lambda im: im, "bgr8": lambda im: im[..., ::-1]}[encoding]
    return [
        (
            topic,
            "sensor_msgs/msg/Image",
            BAG_T0 + i * 100_000_000,
            image_msg(ts, STAMP_T0 + i * 100_000_000, convert(rgb_frame(i)), encoding),
        )
        for i in range(frames)
    ]


def bag_of(kind: str, tmp_path: Path, build: Callable[[Any], list[Message]], name: str = "drive") -> Path:
    return write_bag(tmp_path / name, kind, build(ROS1 if kind == "ros1" else ROS2))


@pytest.mark.parametrize("kind", KINDS)
def test_raw_frames_timestamps_and_topics_in_every_format(kind: str, tmp_path: Path) -> None:
    path = bag_of(kind, tmp_path, camera_messages)
    recording = open_recording(path)
    assert isinstance(recording, RosbagRecording)
    assert recording.format_name == FORMAT_NAMES[kind]
    assert recording.name == "drive" and recording.has_ground_truth is False
    frames = list(recording.frames())
    assert recording.frame_count == len(frames) == N
    assert [f.index for f in frames] == list(range(N))
    assert [f.timestamp_ns for f in frames] == [STAMP_T0 + i * 100_000_000 for i in range(N)]
    for i, frame in enumerate(frames):
        np.testing.assert_array_equal(frame.image, rgb_frame(i)[..., ::-1])  # BGR out, exact
        assert frame.jpeg is None
    (topic,) = recording.topics
    assert (topic.topic, topic.schema, topic.message_count) == ("/cam/image_raw", "sensor_msgs/msg/Image", N)
    assert topic.rate_hz == pytest.approx(10.0) and recording.fps == pytest.approx(10.0)
    assert recording.image_topic == "/cam/image_raw"
    assert recording.duration_s == pytest.approx(1.1)
    assert len(recording.problems) == 0
    assert [f.index for f in recording.frames(3, 5)] == [3, 4]


def test_zero_stamp_falls_back_to_bag_time(tmp_path: Path) -> None:
    messages = [
        (t, m, b, image_msg(ROS2, 0, rgb_frame(i), "rgb8"))
        for i, (t, m, b, _) in enumerate(camera_messages(ROS2, frames=3))
    ]
    frames = list(open_recording(write_bag(tmp_path / "zero", "mcap", messages)).frames())
    assert [f.timestamp_ns for f in frames] == [BAG_T0, BAG_T0 + 100_000_000, BAG_T0 + 200_000_000]


@pytest.mark.parametrize("kind", ("mcap", "ros1"))
def test_rgb8_and_bgr8_are_not_swapped_and_the_first_topic_is_the_default(
    kind: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    def build(ts: Any) -> list[Message]:
        return camera_messages(ts, "/cam_rear/image_raw", "bgr8", 4) + camera_messages(
            ts, "/cam_front/image_raw", "rgb8", 4
        )

    path = bag_of(kind, tmp_path, build)
    capsys.readouterr()
    default = open_recording(path)
    err = capsys.readouterr().err.strip().splitlines()
    assert err[0] == (
        f"replay: {path}: replaying /cam_front/image_raw (also: /cam_rear/image_raw; pick with --topic)"
    )
    assert default.image_topic == "/cam_front/image_raw"
    rear = open_recording(path, topic="/cam_rear/image_raw")
    assert rear.image_topic == "/cam_rear/image_raw"
    assert "replaying" not in capsys.readouterr().err  # an explicit choice says nothing
    for front_frame, rear_frame in zip(default.frames(), rear.frames(), strict=True):
        np.testing.assert_array_equal(front_frame.image, rear_frame.image)
        blue, _, red = front_frame.image[0, 0]
        assert red > 190 and blue < 70  # red stayed red in both encodings
    with pytest.raises(InputError, match="image topics: /cam_front/image_raw, /cam_rear/image_raw"):
        open_recording(path, topic="/nope")


def test_a_non_image_topic_is_refused_and_a_bag_without_images_lists_its_topics(tmp_path: Path) -> None:
    info = (
        "/cam/camera_info",
        "sensor_msgs/msg/CameraInfo",
        BAG_T0,
        camera_info_msg(ROS2, 50, 31.5, [], "plumb_bob"),
    )
    path = write_bag(tmp_path / "mixed", "mcap", [info] + camera_messages(ROS2, frames=2))
    with pytest.raises(InputError, match="--topic /cam/camera_info: not an image topic"):
        open_recording(path, topic="/cam/camera_info")
    only_info = write_bag(tmp_path / "info_only", "mcap", [info])
    with pytest.raises(
        InputError, match=r"no image topic .*topics: /cam/camera_info \(sensor_msgs/msg/CameraInfo\)"
    ):
        open_recording(only_info)


@pytest.mark.parametrize(
    ("encoding", "opencv_layout"),
    [("bayer_rggb8", "RGGB"), ("bayer_bggr8", "BGGR"), ("bayer_gbrg8", "GBRG"), ("bayer_grbg8", "GRBG")],
)
def test_bayer_demosaic_gives_the_scene_colour(encoding: str, opencv_layout: str) -> None:
    rgb = np.zeros((H, W, 3), np.uint8)
    rgb[..., 0], rgb[..., 1], rgb[..., 2] = 220, 90, 30  # an orange-red scene
    mosaic = np.zeros((H, W), np.uint8)
    channel = {"R": 0, "G": 1, "B": 2}
    for dy in (0, 1):
        for dx in (0, 1):
            mosaic[dy::2, dx::2] = rgb[dy::2, dx::2, channel[opencv_layout[2 * dy + dx]]]
    bgr = decode_raw(mosaic.tobytes(), W, H, W, encoding)
    blue, green, red = bgr[H // 2, W // 2].astype(int)
    assert (red, green, blue) == (220, 90, 30)
    wide = decode_raw((mosaic.astype("<u2") * 257).tobytes(), W, H, 2 * W, encoding.replace("8", "16"))
    np.testing.assert_array_equal(wide, bgr)


def test_bayer_through_a_bag(tmp_path: Path) -> None:
    mosaic = np.zeros((H, W), np.uint8)
    mosaic[0::2, 0::2] = 240  # R sites of an RGGB mosaic: a red scene
    messages = [
        ("/cam/image_raw", "sensor_msgs/msg/Image", BAG_T0, image_msg(ROS1, STAMP_T0, mosaic, "bayer_rggb8"))
    ]
    (frame,) = open_recording(write_bag(tmp_path / "bayer", "ros1", messages)).frames()
    blue, green, red = frame.image[H // 2, W // 2]
    assert red == 240 and green == 0 and blue == 0


@pytest.mark.parametrize("bigendian", [False, True])
def test_mono16_keeps_the_top_byte_the_same_in_every_frame(bigendian: bool, tmp_path: Path) -> None:
    levels = (np.arange(W * H).reshape(H, W) % 256).astype(np.uint16)
    samples = (levels * 257).astype(">u2" if bigendian else "<u2")
    bright = samples.copy()
    bright[:4] = 65535  # a frame with a bright band: the rest must not change (no per-frame stretch)
    messages = [
        (
            "/depth/image",
            "sensor_msgs/msg/Image",
            BAG_T0 + i,
            image_msg(ROS2, STAMP_T0 + i, s, "mono16", bigendian),
        )
        for i, s in enumerate((samples, bright))
    ]
    first, second = open_recording(write_bag(tmp_path / "mono16", "sqlite3", messages)).frames()
    np.testing.assert_array_equal(first.image, np.repeat(levels.astype(np.uint8)[..., None], 3, axis=2))
    np.testing.assert_array_equal(second.image[4:], first.image[4:])
    assert (second.image[:4] == 255).all()
    as16uc1 = decode_raw(samples.tobytes(), W, H, 2 * W, "16UC1", is_bigendian=bigendian)
    np.testing.assert_array_equal(as16uc1, first.image)


def test_other_raw_encodings() -> None:
    rgb = rgb_frame(3)
    bgr = rgb[..., ::-1]
    alpha = np.full((H, W, 1), 7, np.uint8)
    rgba, bgra = np.concatenate([rgb, alpha], axis=2), np.concatenate([bgr, alpha], axis=2)
    np.testing.assert_array_equal(decode_raw(rgba.tobytes(), W, H, 4 * W, "rgba8"), bgr)
    np.testing.assert_array_equal(decode_raw(bgra.tobytes(), W, H, 4 * W, "bgra8"), bgr)
    gray = rgb[..., 1]
    np.testing.assert_array_equal(decode_raw(gray.tobytes(), W, H, W, "mono8")[..., 0], gray)
    with pytest.raises(ValueError, match="unsupported raw image encoding"):
        decode_raw(gray.tobytes(), W, H, W, "yuv422")


@pytest.mark.parametrize("kind", ("sqlite3", "ros1"))
def test_compressed_jpeg_passes_through_and_png_is_exact(kind: str, tmp_path: Path) -> None:
    def build(ts: Any) -> list[Message]:
        messages = []
        for i in range(4):
            bgr = rgb_frame(i)[..., ::-1]
            for topic, ext, fmt in (("/a/jpeg", ".jpg", "jpeg"), ("/b/png", ".png", "png")):
                data = cv2.imencode(ext, bgr)[1].tobytes()
                messages.append(
                    (
                        topic,
                        "sensor_msgs/msg/CompressedImage",
                        BAG_T0 + i,
                        compressed_msg(ts, STAMP_T0 + i, data, fmt),
                    )
                )
        return messages

    path = bag_of(kind, tmp_path, build)
    jpeg_frames = list(open_recording(path, topic="/a/jpeg").frames())
    png_frames = list(open_recording(path, topic="/b/png").frames())
    assert len(jpeg_frames) == len(png_frames) == 4
    for i, (jpeg, png) in enumerate(zip(jpeg_frames, png_frames, strict=True)):
        bgr = rgb_frame(i)[..., ::-1]
        assert jpeg.jpeg is not None and jpeg.jpeg[:2] == b"\xff\xd8"
        np.testing.assert_array_equal(
            cv2.imdecode(np.frombuffer(jpeg.jpeg, np.uint8), cv2.IMREAD_COLOR), jpeg.image
        )
        assert np.abs(jpeg.image.astype(int) - bgr).mean() < 6  # JPEG tolerance
        np.testing.assert_array_equal(png.image, bgr)
        assert png.jpeg is None and png.timestamp_ns == STAMP_T0 + i


@pytest.mark.parametrize("kind", ("mcap", "ros1"))
def test_camera_info_in_the_image_topics_namespace_gives_the_camera(kind: str, tmp_path: Path) -> None:
    def build(ts: Any) -> list[Message]:
        infos = [
            (
                "/cam_front/camera_info",
                "sensor_msgs/msg/CameraInfo",
                BAG_T0,
                camera_info_msg(ts, 50.0, 31.5, [-0.1, 0.01, 0.0, 0.0, 0.002], "plumb_bob"),
            ),
            (
                "/cam_rear/camera_info",
                "sensor_msgs/msg/CameraInfo",
                BAG_T0,
                camera_info_msg(ts, 40.0, 30.0, [0.1, 0.02, 0.003, 0.004], "equidistant"),
            ),
        ]
        return (
            infos
            + camera_messages(ts, "/cam_rear/image_raw", frames=2)
            + camera_messages(ts, "/cam_front/image_raw", frames=2)
        )

    path = bag_of(kind, tmp_path, build)
    front = open_recording(path)
    camera = front.camera
    assert front.camera_source == "CameraInfo on /cam_front/camera_info"
    assert (camera.width, camera.height, camera.fx, camera.fy, camera.cx, camera.cy) == (
        W,
        H,
        50.0,
        51.0,
        31.5,
        23.5,
    )
    assert camera.distortion_model == "radial" and camera.distortion == (-0.1, 0.01, 0.002)
    assert camera.estimated == ("mounting_height_m", "pitch_rad")
    rear = open_recording(path, topic="/cam_rear/image_raw")
    assert rear.camera_source == "CameraInfo on /cam_rear/camera_info"
    assert (rear.camera.fx, rear.camera.cx) == (40.0, 30.0)
    assert rear.camera.distortion_model == "fisheye" and rear.camera.distortion == (0.1, 0.02, 0.003, 0.004)


def test_no_camera_info_estimates_and_camera_file_wins(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = bag_of("mcap", tmp_path, lambda ts: camera_messages(ts, frames=2))
    capsys.readouterr()
    recording = open_recording(path)
    assert recording.camera_source.startswith("estimate")
    assert "no camera calibration" in capsys.readouterr().err
    calibration = tmp_path / "cam.yaml"
    calibration.write_text(
        "image_width: 64\nimage_height: 48\ndistortion_model: plumb_bob\n"
        "camera_matrix: {rows: 3, cols: 3, data: [45, 0, 32, 0, 45, 24, 0, 0, 1]}\n"
        "distortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n"
    )
    chosen = open_recording(path, camera_file=calibration)
    assert chosen.camera.fx == 45.0 and chosen.camera_source == f"--camera {calibration}"


def test_unreadable_metadata_and_missing_storage_are_one_line_errors(tmp_path: Path) -> None:
    from replay.cli import main

    path = bag_of("mcap", tmp_path, lambda ts: camera_messages(ts, frames=2))
    broken = tmp_path / "broken"
    shutil.copytree(path, broken)
    (broken / "metadata.yaml").write_text("rosbag2_bagfile_information: [unclosed\n")
    with pytest.raises(InputError, match="metadata.yaml: not valid YAML"):
        open_recording(broken)
    missing = tmp_path / "missing"
    shutil.copytree(path, missing)
    next(missing.glob("*.mcap")).unlink()
    with pytest.raises(InputError, match=r"storage file drive\.mcap named in metadata.yaml is missing"):
        open_recording(missing)
    assert (
        main(["run", str(missing), "--variant", "original", "-o", str(tmp_path / "x.rrd"), "--no-progress"])
        == 2
    )


def _payload_ends(data: bytes, payloads: list[bytes]) -> list[int]:
    """Where each frame's serialised message ends in the file: a frame survives a cut at byte c
    when its bytes lie wholly before it (the payload is the last field of its record)."""
    ends = []
    for payload in payloads:
        start = data.find(payload)
        assert start > 0 and data.find(payload, start + 1) == -1
        ends.append(start + len(payload))
    return ends


def _cut(source: Path, storage: Path, tmp_path: Path, fraction: float) -> tuple[Path, int]:
    """A copy of the bag with its storage file cut to ``fraction`` of its bytes."""
    cut_bag = tmp_path / f"cut_{int(fraction * 100)}{source.suffix}"
    if source.is_dir():
        shutil.copytree(source, cut_bag)
        target = cut_bag / storage.name
    else:
        shutil.copy(source, cut_bag)
        target = cut_bag
    size = int(storage.stat().st_size * fraction)
    with open(target, "r+b") as file:
        file.truncate(size)
    return cut_bag, size


@pytest.mark.parametrize(("kind", "expected"), [("mcap", (1, 6, 10)), ("ros1", (0, 5, 10))])
def test_a_cut_bag_replays_exactly_the_frames_before_the_cut(
    kind: str, expected: tuple[int, ...], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    ts = ROS1 if kind == "ros1" else ROS2
    messages = camera_messages(ts)
    source = write_bag(tmp_path / "whole", kind, messages)
    storage = next(source.glob("*.mcap")) if kind == "mcap" else source
    serialise = ts.serialize_ros1 if kind == "ros1" else ts.serialize_cdr
    ends = _payload_ends(storage.read_bytes(), [bytes(serialise(m, t)) for _, t, _, m in messages])
    counts = []
    for fraction in (0.1, 0.5, 0.9):
        cut_bag, cut_at = _cut(source, storage, tmp_path, fraction)
        whole_before = sum(end <= cut_at for end in ends)
        counts.append(whole_before)
        capsys.readouterr()
        if whole_before == 0:
            with pytest.raises(InputError, match="cut short .*no complete frame before it"):
                open_recording(cut_bag)
            continue
        recording = open_recording(cut_bag)
        frames = list(recording.frames())
        assert recording.frame_count == len(frames) == whole_before
        for i, frame in enumerate(frames):
            np.testing.assert_array_equal(frame.image, rgb_frame(i)[..., ::-1])
            assert frame.timestamp_ns == STAMP_T0 + i * 100_000_000
        warnings = [line for line in capsys.readouterr().err.splitlines() if "cut short" in line]
        noun = "frame" if whole_before == 1 else "frames"
        assert len(warnings) == 1 and str(cut_bag) in warnings[0]
        assert warnings[0].endswith(f"replaying the {whole_before} {noun} before it")
        assert recording.problems.messages == [warnings[0].split(f"{cut_bag}: ", 1)[1]]
    assert tuple(counts) == expected  # what the record layout says is whole: 10 / 50 / 90 % of the bytes


@pytest.mark.parametrize(("kind", "expected"), [("mcap", [1, 6, 10]), ("ros1", [1, 5, 10])])
def test_a_cut_bag_of_several_chunks_keeps_the_whole_chunks_and_the_cut_ones_start(
    kind: str, expected: list[int], tmp_path: Path
) -> None:
    # Both writers close a chunk past 1 MiB: 12 noise frames of 320x240 make three chunks.
    ts = ROS1 if kind == "ros1" else ROS2
    rng = np.random.default_rng(4)
    pictures = [rng.integers(0, 256, (240, 320, 3), dtype=np.uint8) for _ in range(N)]
    messages = [
        ("/cam/image_raw", "sensor_msgs/msg/Image", BAG_T0 + i, image_msg(ts, STAMP_T0 + i, p, "bgr8"))
        for i, p in enumerate(pictures)
    ]
    source = write_bag(tmp_path / "long", kind, messages)
    storage = next(source.glob("*.mcap")) if kind == "mcap" else source
    serialise = ts.serialize_ros1 if kind == "ros1" else ts.serialize_cdr
    ends = _payload_ends(storage.read_bytes(), [bytes(serialise(m, t)) for _, t, _, m in messages])
    assert storage.stat().st_size > 2.5 * 2**20  # so three chunks
    counts = []
    for fraction in (0.1, 0.5, 0.9):
        cut_bag, cut_at = _cut(source, storage, tmp_path, fraction)
        frames = list(open_recording(cut_bag).frames())
        assert len(frames) == sum(end <= cut_at for end in ends)
        assert all(np.array_equal(f.image, pictures[f.index]) for f in frames)
        counts.append(len(frames))
    assert counts == expected


@pytest.mark.parametrize("kind", ("mcap", "ros1"))
def test_a_cut_compressed_bag_replays_the_frames_that_decompress(kind: str, tmp_path: Path) -> None:
    # Zstandard (rosbag2 storage compression) decodes block by block, at most 128 KiB each, and
    # LZ4 frames (ROS 1 chunks) likewise, so a cut chunk still gives the messages in its whole
    # blocks. How many depends on the block layout: bounded, not exact. Noise frames of 160x120
    # so the chunk spans several blocks (the smooth frames compress into one).
    ts = ROS1 if kind == "ros1" else ROS2
    rng = np.random.default_rng(3)
    pictures = [rng.integers(0, 256, (120, 160, 3), dtype=np.uint8) for _ in range(N)]
    messages = [
        ("/cam/image_raw", "sensor_msgs/msg/Image", BAG_T0 + i, image_msg(ts, STAMP_T0 + i, p, "bgr8"))
        for i, p in enumerate(pictures)
    ]
    source = write_bag(tmp_path / "packed", kind, messages, compress=True)
    storage = next(source.glob("*.mcap")) if kind == "mcap" else source
    counts = []
    for fraction in (0.5, 0.9):
        cut_bag, _ = _cut(source, storage, tmp_path, fraction)
        recording = open_recording(cut_bag)
        frames = list(recording.frames())
        for i, frame in enumerate(frames):
            np.testing.assert_array_equal(frame.image, pictures[i])
        assert len(frames) == recording.frame_count and len(recording.problems) == 1
        counts.append(len(frames))
    assert 0 < counts[0] < counts[1] < N, counts


def test_a_cut_sqlite3_storage_is_a_one_line_error(tmp_path: Path) -> None:
    source = bag_of("sqlite3", tmp_path, camera_messages)
    cut_bag, _ = _cut(source, next(source.glob("*.db3")), tmp_path, 0.5)
    with pytest.raises(InputError, match="cannot read the sqlite3 storage"):
        open_recording(cut_bag)


def test_run_replays_every_bag_frame_into_the_rrd(tmp_path: Path) -> None:
    from replay.cli import main

    path = bag_of("ros1", tmp_path, camera_messages)
    out = tmp_path / "out.rrd"
    assert main(["run", str(path), "--variant", "original", "-o", str(out), "--no-progress"]) == 0
    frame = read_rrd(out, "/camera")
    camera_columns = [c for c in frame.columns if c.startswith("/camera:")]
    assert camera_columns
    logged = frame.dropna(subset=camera_columns, how="all")
    assert sorted(logged["frame"]) == list(range(N))
