"""Object detector stage (seed 001): decoders on planted outputs, the real FastestDet on a real frame,
the lane-ROI pass, class-aware NMS and the model loader's errors."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import onnx
import onnxruntime as ort
import pytest
from onnx import TensorProto, helper, numpy_helper

from replay.errors import InputError
from replay.models import BUNDLED_MODELS, load_detector
from replay.readers import open_recording
from stages.detector import (
    Detections,
    Detector,
    DetectorParams,
    class_aware_nms,
    expected_output,
)
from tests.conftest import RECORDINGS, SHARED

COCO = [line.strip() for line in (BUNDLED_MODELS / "coco.names").read_text().splitlines() if line.strip()]
CAR = COCO.index("car")
YOLOX_NANO = SHARED / "dev-only" / "yolox_nano.onnx"
# Hand-labelled on frame 0 of the Udacity clip (looked at, zoomed): the two cars ahead on the right,
# and a far car near the vanishing point, about 15 px tall.
BLACK_CAR = (814.0, 406.0, 944.0, 499.0)
WHITE_CAR = (1002.0, 405.0, 1198.0, 500.0)
FAR_CAR = (778.0, 411.0, 795.0, 427.0)
LANE_ROI = (560, 380, 880, 480)


def iou(a: np.ndarray | tuple[float, ...], b: np.ndarray | tuple[float, ...]) -> float:
    ix = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = ix * iy
    return inter / ((a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter)


def constant_model(output: np.ndarray, input_name: str, input_hw: tuple[int, int]) -> bytes:
    """An ONNX graph whose output is ``output`` whatever the image (the input enters times zero)."""
    nodes = [
        helper.make_node("ReduceMean", [input_name], ["mean"], keepdims=0),
        helper.make_node("Mul", ["mean", "zero"], ["nothing"]),
        helper.make_node("Add", ["planted", "nothing"], ["out"]),
    ]
    graph = helper.make_graph(
        nodes,
        "planted",
        [helper.make_tensor_value_info(input_name, TensorProto.FLOAT, [1, 3, *input_hw])],
        [helper.make_tensor_value_info("out", TensorProto.FLOAT, list(output.shape))],
        initializer=[
            numpy_helper.from_array(output.astype(np.float32), "planted"),
            numpy_helper.from_array(np.zeros((), np.float32), "zero"),
        ],
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    return model.SerializeToString()


def session(model: bytes) -> ort.InferenceSession:
    return ort.InferenceSession(model, providers=["CPUExecutionProvider"])


def to_input(box: tuple[float, ...], frame_wh: tuple[int, int], net_wh: tuple[int, int], resize: str):
    """A frame box in network-input pixels, worked out here independently of preprocess()."""
    (w, h), (nw, nh) = frame_wh, net_wh
    if resize == "stretch":
        sx, sy, px, py = nw / w, nh / h, 0, 0
    else:
        r = min(nw / w, nh / h)
        sx, sy = round(w * r) / w, round(h * r) / h
        px, py = (nw - round(w * r)) // 2, (nh - round(h * r)) // 2
    return box[0] * sx + px, box[1] * sy + py, box[2] * sx + px, box[3] * sy + py


def logit(p: float) -> float:
    return math.log(p / (1 - p))


def plant_fastestdet(box: tuple[float, ...], net: tuple[int, int]) -> np.ndarray:
    grid_w, grid_h = net[0] // 16, net[1] // 16
    out = np.zeros((1, 85, grid_h, grid_w), np.float32)
    out[0, 5:] = 1 / 80  # the export's softmax: classes sum to 1 in every cell
    cx, cy = (box[0] + box[2]) / 2 / net[0] * grid_w, (box[1] + box[3]) / 2 / net[1] * grid_h
    gx, gy = int(cx), int(cy)
    out[0, 0, gy, gx] = 0.9
    out[0, 1, gy, gx], out[0, 2, gy, gx] = math.atanh(cx - gx), math.atanh(cy - gy)
    out[0, 3, gy, gx] = logit((box[2] - box[0]) / net[0])
    out[0, 4, gy, gx] = logit((box[3] - box[1]) / net[1])
    out[0, 5:, gy, gx] = 0.1 / 79
    out[0, 5 + CAR, gy, gx] = 0.9
    return out


def plant_yolox(box: tuple[float, ...], net: tuple[int, int]) -> np.ndarray:
    counts = [(net[0] // s) * (net[1] // s) for s in (8, 16, 32)]
    out = np.zeros((1, sum(counts), 85), np.float32)
    stride, cols = 16, net[0] // 16  # plant on the stride-16 level, after all stride-8 anchors
    cx, cy = (box[0] + box[2]) / 2 / stride, (box[1] + box[3]) / 2 / stride
    row = counts[0] + int(cy) * cols + int(cx)
    w, h = math.log((box[2] - box[0]) / stride), math.log((box[3] - box[1]) / stride)
    out[0, row, :4] = cx - int(cx), cy - int(cy), w, h
    out[0, row, 4], out[0, row, 5 + CAR] = 0.9, 0.95
    return out


def plant_yolov8(box: tuple[float, ...], net: tuple[int, int]) -> np.ndarray:
    anchors = sum((net[0] // s) * (net[1] // s) for s in (8, 16, 32))
    out = np.zeros((1, 84, anchors), np.float32)
    out[0, :4, 1234] = (box[0] + box[2]) / 2, (box[1] + box[3]) / 2, box[2] - box[0], box[3] - box[1]
    out[0, 4 + CAR, 1234] = 0.9
    return out


PLANTERS = {
    "fastestdet": (plant_fastestdet, (352, 352), "input.1", {}),
    "yolox": (plant_yolox, (416, 416), "images", {"pad_value": 114.0, "pixel_scale": 1.0}),
    "yolov8": (plant_yolov8, (640, 640), "images", {"channel_order": "rgb"}),
}


@pytest.mark.parametrize("fmt", sorted(PLANTERS))
@pytest.mark.parametrize("resize", ["letterbox", "stretch"])
@pytest.mark.parametrize("frame_wh", [(1280, 720), (640, 360)])
def test_decoder_puts_a_planted_box_back_in_frame_pixels(
    fmt: str, resize: str, frame_wh: tuple[int, int]
) -> None:
    plant, net, input_name, extra = PLANTERS[fmt]
    k = frame_wh[0] / 1280
    box = (903.0 * k, 401.0 * k, 1101.0 * k, 517.0 * k)
    out = plant(to_input(box, frame_wh, net, resize), net)
    params = DetectorParams(format=fmt, input_width=net[0], input_height=net[1], resize=resize, **extra)
    found = Detector(session(constant_model(out, input_name, net[::-1])), params, COCO).detect(
        np.zeros((frame_wh[1], frame_wh[0], 3), np.uint8)
    )
    assert len(found) == 1 and found.class_names == ("car",) and found.class_ids.tolist() == [CAR]
    np.testing.assert_allclose(found.boxes[0], box, atol=1.0)
    assert found.source.tolist() == [0] and found.roi is None


def test_expected_output_names_the_layout_and_rejects_the_others() -> None:
    assert expected_output("fastestdet").num_classes((1, 85, 22, 22), (352, 352)) == 80
    assert expected_output("yolox").num_classes((1, 3549, 85), (416, 416)) == 80
    assert expected_output("yolov8").num_classes((1, 84, 8400), (640, 640)) == 80
    with pytest.raises(ValueError, match=r"expected \[1, 5\+nc, 22, 22\]"):
        expected_output("fastestdet").num_classes((1, 3549, 85), (352, 352))
    with pytest.raises(ValueError, match=r"expected \[1, 4\+nc, 3549\]"):
        expected_output("yolov8").num_classes((1, 3549, 85), (416, 416))


def test_params_validate_and_take_lists() -> None:
    assert DetectorParams(classes=["car", "truck"]).classes == ("car", "truck")  # type: ignore[arg-type]
    for bad in (
        {"format": "ssd"},
        {"input_width": 350},
        {"score_threshold": 0.0},
        {"classes": []},
        {"roi_scale": 0.5},
        {"resize": "crop"},
    ):
        with pytest.raises(ValueError):
            DetectorParams(**bad)  # type: ignore[arg-type]


def test_nms_is_class_aware() -> None:
    boxes = np.array([[10, 10, 60, 60], [12, 12, 62, 62]], np.float32)
    scores = np.array([0.9, 0.8], np.float32)
    assert sorted(class_aware_nms(boxes, scores, np.array([2, 7]), 0.45).tolist()) == [0, 1]
    assert class_aware_nms(boxes, scores, np.array([2, 2]), 0.45).tolist() == [0]
    assert class_aware_nms(np.zeros((0, 4)), np.zeros(0), np.zeros(0), 0.45).tolist() == []


# ---- the real FastestDet on a real frame ----


@pytest.fixture(scope="module")
def udacity_frame() -> np.ndarray:
    recording = open_recording(RECORDINGS / "udacity_vehdet_test_video.mcap")
    return next(recording.frames(0, 1)).image


@pytest.mark.parametrize("resize", ["letterbox", "stretch"])
def test_real_fastestdet_finds_the_cars_ahead(udacity_frame: np.ndarray, resize: str) -> None:
    params = DetectorParams(resize=resize)
    found = load_detector(params).detect(udacity_frame)
    cars = found.boxes[np.array(found.class_names) == "car"]
    for label in (BLACK_CAR, WHITE_CAR):
        assert max(iou(b, label) for b in cars) > 0.6
    height, width = udacity_frame.shape[:2]
    assert np.all(found.boxes[:, 2:] > found.boxes[:, :2])
    assert (
        np.all(found.boxes >= 0)
        and np.all(found.boxes[:, 2] <= width)
        and np.all(found.boxes[:, 3] <= height)
    )
    assert np.all((found.scores >= params.score_threshold) & (found.scores <= 1))
    assert set(found.class_names) <= set(params.classes)
    assert found.raw_count >= len(found)


@pytest.mark.skipif(not YOLOX_NANO.is_file(), reason="dev-only YOLOX-Nano is not in ../shared")
def test_real_yolox_finds_the_cars_ahead(udacity_frame: np.ndarray) -> None:
    params = DetectorParams(
        model=str(YOLOX_NANO),
        format="yolox",
        input_width=416,
        input_height=416,
        pad_value=114.0,
        pixel_scale=1.0,
    )
    found = load_detector(params).detect(udacity_frame)
    cars = found.boxes[np.array(found.class_names) == "car"]
    for label in (BLACK_CAR, WHITE_CAR):
        assert max(iou(b, label) for b in cars) > 0.7


def test_lane_roi_pass_finds_the_far_car_the_whole_frame_misses(udacity_frame: np.ndarray) -> None:
    whole = load_detector(DetectorParams()).detect(udacity_frame, LANE_ROI)
    assert whole.roi is None and not np.any(whole.source)  # letterbox mode ignores the ROI
    assert all(iou(b, FAR_CAR) < 0.1 for b in whole.boxes)

    params = DetectorParams(input_mode="lane_roi")
    both = load_detector(params).detect(udacity_frame, LANE_ROI)
    assert both.roi == tuple(float(v) for v in LANE_ROI)
    from_roi = both.boxes[both.source == 1]
    assert max(iou(b, FAR_CAR) for b in from_roi) > 0.5
    # ROI boxes are small, mapped back inside the ROI; the big cars still come from the whole frame.
    assert np.all(from_roi[:, 3] - from_roi[:, 1] < params.small_object_px)
    assert np.all((from_roi[:, :2] >= LANE_ROI[:2]) & (from_roi[:, 2:] <= LANE_ROI[2:]))
    big = both.boxes[both.source == 0]
    for label in (BLACK_CAR, WHITE_CAR):
        assert max(iou(b, label) for b in big) > 0.6


def test_detections_empty() -> None:
    empty = Detections.empty()
    assert len(empty) == 0 and empty.boxes.shape == (0, 4) and empty.boxes.dtype == np.float32


# ---- loader errors ----


def assert_one_line_input_error(
    params: DetectorParams, path: Path, match: str, source: Path | None = None
) -> None:
    with pytest.raises(InputError, match=match) as caught:
        load_detector(params, source)
    assert str(path) in str(caught.value) and "\n" not in str(caught.value)


def test_load_errors_name_the_file(tmp_path: Path) -> None:
    missing = tmp_path / "nope.onnx"
    assert_one_line_input_error(DetectorParams(model=str(missing)), missing, "not found")

    garbage = tmp_path / "notes.onnx"
    garbage.write_text("these are not the weights you are looking for\n")
    assert_one_line_input_error(DetectorParams(model=str(garbage)), garbage, "not a loadable ONNX model")

    flat = tmp_path / "flat.onnx"
    flat.write_bytes(constant_model(np.zeros((1, 7), np.float32), "input.1", (352, 352)))
    assert_one_line_input_error(
        DetectorParams(model=str(flat)), flat, r"\[1, 7\].*expected \[1, 5\+nc, 22, 22\]"
    )

    ten = tmp_path / "ten.onnx"  # 10 classes, but the bundled 80 COCO names
    ten.write_bytes(constant_model(np.zeros((1, 15, 22, 22), np.float32), "input.1", (352, 352)))
    assert_one_line_input_error(DetectorParams(model=str(ten)), ten, "10 classes but coco.names lists 80")


def test_relative_model_path_falls_back_to_the_variant_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "models").mkdir()
    out = plant_fastestdet((100.0, 100.0, 200.0, 180.0), (352, 352))
    (tmp_path / "models" / "planted.onnx").write_bytes(constant_model(out, "input.1", (352, 352)))
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    detector = load_detector(DetectorParams(model="models/planted.onnx"), source=tmp_path / "variant.toml")
    assert len(detector.detect(np.zeros((352, 352, 3), np.uint8))) == 1
    assert_one_line_input_error(
        DetectorParams(model="models/planted.onnx"), Path("models/planted.onnx"), "not found"
    )


def test_roi_mosaic_keeps_the_upscale() -> None:
    """A wide, low lane ROI is cut into overlapping strips stacked in one network input, so the
    paper's 2x upscale survives the square input (a 420x50 band letterboxed whole would be 0.84x)."""
    from stages.detector import roi_mosaic

    params = DetectorParams()
    layout = roi_mosaic(420, 50, params)
    assert layout.scale == pytest.approx(params.roi_scale)
    strips = layout.strips
    assert strips[0].x0 == 0 and strips[-1].x1 == 420
    for a, b in zip(strips, strips[1:], strict=False):
        assert a.x1 - b.x0 >= params.small_object_px - 1  # an object under 20 px is whole in one strip
        assert b.top >= a.top + a.height_px  # stacked, not overlapping
    assert strips[-1].top + strips[-1].height_px <= params.input_height
    assert max(s.width_px for s in strips) <= params.input_width
    # A band too large for 2x gets the largest scale that fits, never more than roi_scale.
    big = roi_mosaic(1280, 100, params)
    assert 0.5 < big.scale < params.roi_scale
