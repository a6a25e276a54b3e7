"""Object detector stage: one ONNX network, decoded and filtered into vehicle boxes.

Shared by the stacks (seed 001's detector, seed 002's teacher, seed 000's improved proposals),
so it lives beside the camera model rather than in one paper's folder.

The seed-001 paper compares two ways of feeding the frame to the detector (Table 2, Table 10):
the whole frame zero-padded to the network's square input ("letterbox"), and the whole frame plus
a second pass on the lane region of interest, cropped and upscaled 2x ("lane_roi"), which finds
the small, far vehicles the downscaled whole frame loses. Here both are ``input_mode`` values of
one ``Detector``.

Three output layouts are decoded (``format``), all to boxes in network-input pixels:
- "fastestdet": [1, 5+nc, H, W], one box per grid cell. The bundled export already applies the
  objectness sigmoid and the class softmax in the graph (checked on its nodes: Sigmoid on channel
  0, Softmax over channels 5..); the box channels are raw, so x/y get tanh (offset from the cell's
  corner) and w/h get sigmoid (fraction of the input size), and score = obj^0.6 * cls^0.4, as the
  upstream onnx-runtime example does.
- "yolox": [1, N, 5+nc] over strides 8/16/32, score = obj * cls (both already sigmoid in the usual
  export). Raw exports hold grid offsets and log sizes; ``yolox_decoded`` says the export already
  turned them into pixels.
- "yolov8": Ultralytics v8/v9/v11 [1, 4+nc, N], centre/size in pixels, class scores, no objectness.

Choices where the paper is vague:
- an object's size for the small/large split is its box height, not max(w, h): a car in the
  next lane seen from behind at an angle is long and low, so its width grows with the viewing
  angle while its height follows the distance, which is what decides whether the downscaled
  whole frame can still resolve it;
- small whole-frame boxes are dropped only where the ROI pass looked (box centre inside the ROI);
  outside it the whole-frame pass is the only source;
- ROI boxes touching a ROI edge inside the frame are dropped: they are objects cut by the crop;
- ``raw_count`` counts the decoded candidates at or above ``score_threshold`` over all passes,
  before the class filter, the merge and NMS (every grid cell decodes to a box, so counting
  below the threshold would only count cells).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

import cv2
import numpy as np

Format = Literal["fastestdet", "yolox", "yolov8"]
FORMATS: tuple[str, ...] = ("fastestdet", "yolox", "yolov8")
YOLO_STRIDES: tuple[int, ...] = (8, 16, 32)
# Input sizes must divide into each format's coarsest grid.
_MAX_STRIDE = {"fastestdet": 16, "yolox": 32, "yolov8": 32}
# A ROI box edge this close to an inner ROI edge (frame pixels) counts as cut by the crop.
ROI_BORDER_MARGIN_PX = 2.0
# The darknet coco.names and the COCO 2017 names spell some classes differently; match either.
_ALIASES = {
    "motorbike": "motorcycle",
    "aeroplane": "airplane",
    "sofa": "couch",
    "tvmonitor": "tv",
    "diningtable": "dining table",
    "pottedplant": "potted plant",
}


def canonical_class(name: str) -> str:
    """The COCO 2017 spelling of a class name (lower case, darknet aliases mapped)."""
    key = name.strip().lower()
    return _ALIASES.get(key, key)


def _check_choice(name: str, value: object, choices: tuple[str, ...]) -> None:
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(repr(c) for c in choices)}, got {value!r}")


@dataclass(frozen=True)
class DetectorParams:
    model: str = "fastestdet"  # bundled name or path, resolved by replay/models.py
    format: Format = "fastestdet"
    input_width: int = 352
    input_height: int = 352
    resize: Literal["letterbox", "stretch"] = "letterbox"  # letterbox: aspect kept, padded
    pad_value: float = 0.0  # letterbox fill, in 0..255 pixel units (before pixel_scale)
    pixel_scale: float = 1 / 255  # FastestDet: BGR / 255; YOLOX: 1.0
    channel_order: Literal["bgr", "rgb"] = "bgr"
    score_threshold: float = 0.3
    nms_threshold: float = 0.45
    classes: tuple[str, ...] = ("car", "motorcycle", "bus", "truck", "person", "bicycle")
    input_mode: Literal["letterbox", "lane_roi"] = "letterbox"
    roi_scale: float = 2.0  # lane ROI upscale factor before it goes to the network
    small_object_px: float = 20.0  # box height below which the ROI pass is the source
    yolox_decoded: bool = False  # YOLOX export already outputs pixel boxes

    def __post_init__(self) -> None:
        if isinstance(self.classes, (list, tuple)):
            object.__setattr__(self, "classes", tuple(self.classes))  # TOML gives lists
        else:
            raise ValueError(f"classes must be a list of class names, got {self.classes!r}")
        if not isinstance(self.model, str) or not self.model.strip():
            raise ValueError(f"model must be a bundled model name or a path, got {self.model!r}")
        _check_choice("format", self.format, FORMATS)
        _check_choice("resize", self.resize, ("letterbox", "stretch"))
        _check_choice("channel_order", self.channel_order, ("bgr", "rgb"))
        _check_choice("input_mode", self.input_mode, ("letterbox", "lane_roi"))
        stride = _MAX_STRIDE[self.format]
        for name in ("input_width", "input_height"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < stride or value % stride:
                raise ValueError(
                    f"{name} must be a positive multiple of {stride} for {self.format}, got {value!r}"
                )
        if not 0.0 <= self.pad_value <= 255.0:
            raise ValueError(f"pad_value must be in [0, 255], got {self.pad_value}")
        if not self.pixel_scale > 0.0:
            raise ValueError(f"pixel_scale must be > 0, got {self.pixel_scale}")
        if not 0.0 < self.score_threshold < 1.0:
            raise ValueError(f"score_threshold must be in (0, 1), got {self.score_threshold}")
        if not 0.0 < self.nms_threshold <= 1.0:
            raise ValueError(f"nms_threshold must be in (0, 1], got {self.nms_threshold}")
        if not self.classes or not all(isinstance(c, str) and c.strip() for c in self.classes):
            raise ValueError(f"classes must be a non-empty list of class names, got {list(self.classes)}")
        if len({canonical_class(c) for c in self.classes}) != len(self.classes):
            raise ValueError(f"classes has duplicates: {list(self.classes)}")
        if not self.roi_scale >= 1.0:
            raise ValueError(f"roi_scale must be >= 1, got {self.roi_scale}")
        if not self.small_object_px > 0.0:
            raise ValueError(f"small_object_px must be > 0, got {self.small_object_px}")
        if not isinstance(self.yolox_decoded, bool):
            raise ValueError(f"yolox_decoded must be true or false, got {self.yolox_decoded!r}")

    @property
    def input_size(self) -> tuple[int, int]:
        """(width, height) of the network input."""
        return self.input_width, self.input_height


@dataclass(frozen=True, eq=False)
class Detections:
    boxes: np.ndarray  # (N, 4) float32 xyxy, input-frame pixels
    scores: np.ndarray  # (N,) float32
    class_ids: np.ndarray  # (N,) int64, index into the model's class list
    class_names: tuple[str, ...]  # one per box, COCO 2017 spelling
    source: np.ndarray  # (N,) int8: 0 whole-frame pass, 1 ROI pass
    roi: tuple[float, float, float, float] | None = None  # the ROI used, xyxy frame pixels
    raw_count: int = 0  # candidates >= score_threshold before class filter, merge and NMS
    skipped: bool = False  # the network did not run on this frame (a detection cadence above 1)

    @staticmethod
    def empty(
        roi: tuple[float, float, float, float] | None = None, raw_count: int = 0, skipped: bool = False
    ) -> Detections:
        return Detections(
            boxes=np.zeros((0, 4), np.float32),
            scores=np.zeros(0, np.float32),
            class_ids=np.zeros(0, np.int64),
            class_names=(),
            source=np.zeros(0, np.int8),
            roi=roi,
            raw_count=raw_count,
            skipped=skipped,
        )

    def __len__(self) -> int:
        return len(self.scores)


@dataclass(frozen=True)
class OutputSpec:
    """The output layout a format expects; ``num_classes`` checks a concrete shape against it."""

    format: str
    layout: str  # for messages, e.g. "[1, 5+nc, H, W]"

    def num_classes(self, shape: Sequence[int], input_size: tuple[int, int]) -> int:
        """nc of a model with this output ``shape``; ValueError saying expected/found when it does not fit."""
        shape = tuple(int(s) for s in shape)
        width, height = input_size
        anchors = sum((width // s) * (height // s) for s in YOLO_STRIDES)
        if self.format == "fastestdet":
            grid = (height // 16, width // 16)
            fits = len(shape) == 4 and shape[0] == 1 and shape[1] > 5 and shape[2:] == grid
            expected = f"[1, 5+nc, {grid[0]}, {grid[1]}]"
            nc = shape[1] - 5 if fits else 0
        elif self.format == "yolox":
            fits = len(shape) == 3 and shape[0] == 1 and shape[1] == anchors and shape[2] > 5
            expected = f"[1, {anchors}, 5+nc]"
            nc = shape[2] - 5 if fits else 0
        else:
            fits = len(shape) == 3 and shape[0] == 1 and shape[1] > 4 and shape[2] == anchors
            expected = f"[1, 4+nc, {anchors}]"
            nc = shape[1] - 4 if fits else 0
        if not fits:
            raise ValueError(
                f"output shape {list(shape)} does not fit format {self.format!r} at input "
                f"{width}x{height}: expected {expected}"
            )
        return nc


def expected_output(format: str) -> OutputSpec:
    """The output layout of ``format``: FastestDet [1,5+nc,H,W], YOLOX [1,N,5+nc], YOLOv8 [1,4+nc,N]."""
    _check_choice("format", format, FORMATS)
    layouts = {"fastestdet": "[1, 5+nc, H, W]", "yolox": "[1, N, 5+nc]", "yolov8": "[1, 4+nc, N]"}
    return OutputSpec(format, layouts[format])


# ---- preprocessing and its inverse ----


def preprocess(
    image: np.ndarray, params: DetectorParams
) -> tuple[np.ndarray, tuple[float, float], tuple[int, int]]:
    """NCHW float32 network input, (x, y) scale and (x, y) padding mapping frame to input pixels.

    Scale is per axis: a stretch resize has two, and a letterbox rounds the resized size, so the
    exact per-axis factor maps boxes back without a rounding drift.
    """
    height, width = image.shape[:2]
    net_w, net_h = params.input_size
    if params.resize == "stretch":
        canvas = cv2.resize(image, (net_w, net_h), interpolation=cv2.INTER_LINEAR).astype(np.float32)
        scale, pad = (net_w / width, net_h / height), (0, 0)
    else:
        ratio = min(net_w / width, net_h / height)
        new_w, new_h = max(1, round(width * ratio)), max(1, round(height * ratio))
        pad = ((net_w - new_w) // 2, (net_h - new_h) // 2)
        canvas = np.full((net_h, net_w, 3), params.pad_value, np.float32)
        canvas[pad[1] : pad[1] + new_h, pad[0] : pad[0] + new_w] = cv2.resize(
            image, (new_w, new_h), interpolation=cv2.INTER_LINEAR
        )
        scale = (new_w / width, new_h / height)
    if params.channel_order == "rgb":
        canvas = canvas[..., ::-1]
    tensor = canvas.transpose(2, 0, 1)[None]
    if params.pixel_scale != 1.0:
        tensor = tensor * np.float32(params.pixel_scale)
    return np.ascontiguousarray(tensor, np.float32), scale, pad


def to_frame(boxes: np.ndarray, scale: tuple[float, float], pad: tuple[int, int]) -> np.ndarray:
    """Inverse of preprocess's mapping: xyxy network-input pixels -> xyxy frame pixels."""
    offset = np.array([pad[0], pad[1], pad[0], pad[1]], np.float32)
    factor = np.array([scale[0], scale[1], scale[0], scale[1]], np.float32)
    return ((np.asarray(boxes, np.float32) - offset) / factor).astype(np.float32)


# ---- decoders: raw output -> (xyxy input pixels, scores, class ids), before NMS ----

Decoded = tuple[np.ndarray, np.ndarray, np.ndarray]


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 1.0 / (1.0 + np.exp(-np.clip(x, -60.0, 60.0)))


def _best_class(class_scores: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per row of (N, nc): the best class id and its score."""
    ids = class_scores.argmax(axis=1)
    return ids.astype(np.int64), np.take_along_axis(class_scores, ids[:, None], axis=1)[:, 0]


def _xywh_to_xyxy(cx: np.ndarray, cy: np.ndarray, w: np.ndarray, h: np.ndarray) -> np.ndarray:
    return np.stack([cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2], axis=1).astype(np.float32)


def decode_fastestdet(out: np.ndarray, input_size: tuple[int, int]) -> Decoded:
    """FastestDet [1, 5+nc, H, W] (obj and classes already activated) at input (width, height)."""
    fmap = np.asarray(out, np.float32)[0]
    _, grid_h, grid_w = fmap.shape
    width, height = input_size
    gy, gx = np.mgrid[0:grid_h, 0:grid_w].astype(np.float32)
    cx = (np.tanh(fmap[1]) + gx) / grid_w * width
    cy = (np.tanh(fmap[2]) + gy) / grid_h * height
    w, h = _sigmoid(fmap[3]) * width, _sigmoid(fmap[4]) * height
    ids, cls = _best_class(fmap[5:].reshape(fmap.shape[0] - 5, -1).T)
    obj = np.clip(fmap[0].ravel(), 0.0, 1.0)
    scores = obj**0.6 * np.clip(cls, 0.0, 1.0) ** 0.4
    return _xywh_to_xyxy(cx.ravel(), cy.ravel(), w.ravel(), h.ravel()), scores.astype(np.float32), ids


def yolo_grid(input_size: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """(N, 2) cell x/y and (N,) stride of the stride-8/16/32 anchors, row-major per stride."""
    width, height = input_size
    cells, strides = [], []
    for stride in YOLO_STRIDES:
        gy, gx = np.mgrid[0 : height // stride, 0 : width // stride]
        cells.append(np.stack([gx.ravel(), gy.ravel()], axis=1))
        strides.append(np.full(gx.size, stride))
    return np.concatenate(cells).astype(np.float32), np.concatenate(strides).astype(np.float32)


def decode_yolox(out: np.ndarray, input_size: tuple[int, int], decoded: bool = False) -> Decoded:
    """YOLOX [1, N, 5+nc]: raw grid offsets and log sizes, or already pixels when ``decoded``."""
    pred = np.asarray(out, np.float32)[0]
    if decoded:
        xy, wh = pred[:, :2], pred[:, 2:4]
    else:
        cells, strides = yolo_grid(input_size)
        if len(cells) != len(pred):
            raise ValueError(f"YOLOX output has {len(pred)} anchors, input {input_size} needs {len(cells)}")
        xy = (pred[:, :2] + cells) * strides[:, None]
        wh = np.exp(np.clip(pred[:, 2:4], -20.0, 20.0)) * strides[:, None]
    ids, cls = _best_class(pred[:, 5:])
    scores = (pred[:, 4] * cls).astype(np.float32)
    return _xywh_to_xyxy(xy[:, 0], xy[:, 1], wh[:, 0], wh[:, 1]), scores, ids


def decode_yolov8(out: np.ndarray) -> Decoded:
    """Ultralytics v8/v9/v11 [1, 4+nc, N]: cx, cy, w, h in input pixels, then class scores."""
    pred = np.asarray(out, np.float32)[0].T
    ids, scores = _best_class(pred[:, 4:])
    return _xywh_to_xyxy(pred[:, 0], pred[:, 1], pred[:, 2], pred[:, 3]), scores.astype(np.float32), ids


def class_aware_nms(
    boxes: np.ndarray, scores: np.ndarray, class_ids: np.ndarray, iou_threshold: float
) -> np.ndarray:
    """Indices kept by per-class NMS (boxes of different classes never suppress each other), best first."""
    if len(boxes) == 0:
        return np.zeros(0, np.int64)
    xywh = np.asarray(boxes, np.float64).copy()
    xywh[:, 2:] -= xywh[:, :2]
    keep = cv2.dnn.NMSBoxesBatched(
        xywh, np.asarray(scores, np.float32), np.asarray(class_ids, np.int32), 0.0, float(iou_threshold)
    )
    keep = np.asarray(keep, np.int64).reshape(-1)
    return keep[np.argsort(-np.asarray(scores)[keep], kind="stable")]


# ---- the stage ----


@dataclass
class _Pass:
    boxes: np.ndarray  # xyxy frame pixels
    scores: np.ndarray
    class_ids: np.ndarray
    raw_count: int


class Detector:
    """Runs one network (an onnxruntime.InferenceSession made by the caller) on frames."""

    def __init__(self, session: Any, params: DetectorParams, class_names: Sequence[str]) -> None:
        self.session = session
        self.params = params
        self.class_names = tuple(class_names)
        model_input = session.get_inputs()[0]
        self.input_name: str = model_input.name
        shape = list(model_input.shape)
        if len(shape) != 4 or (isinstance(shape[1], int) and shape[1] != 3):
            raise ValueError(f"model input {self.input_name!r} has shape {shape}, expected [1, 3, H, W]")
        fixed_h, fixed_w = (d if isinstance(d, int) else None for d in shape[2:])
        if (fixed_w or params.input_width, fixed_h or params.input_height) != params.input_size:
            raise ValueError(
                f"model input is {fixed_w}x{fixed_h} but input_width x input_height is "
                f"{params.input_width}x{params.input_height}"
            )
        self._names = tuple(canonical_class(n) for n in self.class_names)
        missing = [c for c in params.classes if canonical_class(c) not in self._names]
        if missing:
            raise ValueError(f"classes {missing} are not among the model's {len(self._names)} class names")
        wanted = {canonical_class(c) for c in params.classes}
        self._keep = np.array([n in wanted for n in self._names], bool)

    def decode(self, out: np.ndarray) -> Decoded:
        """The format's decoder on one raw output: boxes in network-input pixels."""
        p = self.params
        if p.format == "fastestdet":
            return decode_fastestdet(out, p.input_size)
        if p.format == "yolox":
            return decode_yolox(out, p.input_size, p.yolox_decoded)
        return decode_yolov8(out)

    def run_pass(self, image: np.ndarray) -> _Pass:
        """One network pass on ``image``: thresholded, class-filtered boxes in its own pixels, no NMS."""
        tensor, scale, pad = preprocess(image, self.params)
        (out, *_) = self.session.run(None, {self.input_name: tensor})
        boxes, scores, ids = self.decode(out)
        above = scores >= self.params.score_threshold
        raw = int(above.sum())
        if len(ids) and ids.max() >= len(self._keep):
            raise ValueError(f"model output has more classes than the {len(self._keep)} class names")
        above &= self._keep[ids]
        frame_boxes = to_frame(boxes[above], scale, pad)
        height, width = image.shape[:2]
        frame_boxes[:, 0::2] = frame_boxes[:, 0::2].clip(0, width)
        frame_boxes[:, 1::2] = frame_boxes[:, 1::2].clip(0, height)
        return _Pass(frame_boxes, scores[above], ids[above], raw)

    def detect(self, image_bgr: np.ndarray, roi: tuple[int, int, int, int] | None = None) -> Detections:
        """Detections in ``image_bgr`` (HxWx3 uint8); ``roi`` (xyxy) is used in "lane_roi" mode only."""
        if image_bgr.ndim != 3 or image_bgr.shape[2] != 3 or image_bgr.dtype != np.uint8:
            raise ValueError(f"image must be HxWx3 uint8, got {image_bgr.shape} {image_bgr.dtype}")
        p = self.params
        whole = self.run_pass(image_bgr)
        box_roi = _clip_roi(roi, image_bgr.shape) if p.input_mode == "lane_roi" and roi is not None else None
        if box_roi is None:
            passes = [(whole, np.ones(len(whole.scores), bool), 0)]
        else:
            roi_pass = self._roi_pass(image_bgr, box_roi)
            passes = [
                (whole, self._keep_whole(whole, box_roi), 0),
                (roi_pass, self._keep_roi(roi_pass, box_roi, image_bgr.shape), 1),
            ]
        boxes = np.concatenate([q.boxes[k] for q, k, _ in passes]).reshape(-1, 4)
        scores = np.concatenate([q.scores[k] for q, k, _ in passes])
        ids = np.concatenate([q.class_ids[k] for q, k, _ in passes])
        source = np.concatenate([np.full(int(k.sum()), s, np.int8) for _, k, s in passes])
        raw = sum(q.raw_count for q, _, _ in passes)
        roi_out: tuple[float, float, float, float] | None = None
        if box_roi is not None:
            roi_out = (float(box_roi[0]), float(box_roi[1]), float(box_roi[2]), float(box_roi[3]))
        keep = class_aware_nms(boxes, scores, ids, p.nms_threshold)
        if len(keep) == 0:
            return Detections.empty(roi_out, raw)
        return Detections(
            boxes=boxes[keep].astype(np.float32),
            scores=scores[keep].astype(np.float32),
            class_ids=ids[keep].astype(np.int64),
            class_names=tuple(self._names[i] for i in ids[keep]),
            source=source[keep],
            roi=roi_out,
            raw_count=raw,
        )

    def _roi_pass(self, image: np.ndarray, roi: tuple[int, int, int, int]) -> _Pass:
        """The ROI upscaled (up to roi_scale), cut into side-by-side strips stacked into one input.

        A lane ROI is a wide, low band (e.g. 420x50 px in a 640x360 frame): upscaled 2x and then
        fitted into a square network input it would be shrunk again, and the upscale lost (the
        802x100 band letterboxed into 352x352 is a net 0.9x). Cut into k overlapping strips stacked
        vertically, it fills the input at the scale the paper asks for with one inference.
        ``roi_mosaic`` chooses k and the largest scale <= roi_scale that fits.
        """
        x1, y1, x2, y2 = roi
        layout = roi_mosaic(x2 - x1, y2 - y1, self.params)
        pad = int(np.clip(round(self.params.pad_value), 0, 255))
        canvas = np.full((self.params.input_height, self.params.input_width, 3), pad, np.uint8)
        for strip in layout.strips:
            crop = image[y1:y2, x1 + strip.x0 : x1 + strip.x1]
            up = cv2.resize(crop, (strip.width_px, strip.height_px), interpolation=cv2.INTER_LINEAR)
            canvas[strip.top : strip.top + strip.height_px, : strip.width_px] = up
        found = self.run_pass(canvas)
        boxes, keep = [], []
        cy = (found.boxes[:, 1] + found.boxes[:, 3]) / 2
        for i, strip in enumerate(layout.strips):
            mine = (cy >= strip.top) & (cy < strip.top + strip.height_px)
            b = found.boxes.copy()
            b[:, 0::2] = b[:, 0::2] / layout.scale + x1 + strip.x0
            b[:, 1::2] = (b[:, 1::2] - strip.top) / layout.scale + y1
            # Cut by a strip's inner edge: the overlapping neighbour sees that object whole.
            m = ROI_BORDER_MARGIN_PX
            cut = np.zeros(len(b), bool)
            if i > 0:
                cut |= b[:, 0] <= x1 + strip.x0 + m
            if i < len(layout.strips) - 1:
                cut |= b[:, 2] >= x1 + strip.x1 - m
            boxes.append(b)
            keep.append(mine & ~cut)
        kept = np.concatenate(keep) if keep else np.zeros(0, bool)
        all_boxes = np.concatenate(boxes).reshape(-1, 4) if boxes else np.zeros((0, 4), np.float32)
        n = len(found.scores)
        index = np.tile(np.arange(n), len(layout.strips))[kept]
        return _Pass(
            all_boxes[kept].astype(np.float32), found.scores[index], found.class_ids[index], found.raw_count
        )

    def _keep_whole(self, whole: _Pass, roi: tuple[int, int, int, int]) -> np.ndarray:
        """Whole-frame boxes to keep: large ones, and small ones where the ROI pass did not look."""
        b = whole.boxes
        cx, cy = (b[:, 0] + b[:, 2]) / 2, (b[:, 1] + b[:, 3]) / 2
        inside = (cx >= roi[0]) & (cx < roi[2]) & (cy >= roi[1]) & (cy < roi[3])
        return ((b[:, 3] - b[:, 1]) >= self.params.small_object_px) | ~inside

    def _keep_roi(self, found: _Pass, roi: tuple[int, int, int, int], shape: tuple[int, ...]) -> np.ndarray:
        """ROI boxes to keep: small ones not cut by a ROI edge (edges on the frame border cut nothing new)."""
        b = found.boxes
        height, width = shape[:2]
        m = ROI_BORDER_MARGIN_PX
        cut = np.zeros(len(b), bool)
        if roi[0] > 0:
            cut |= b[:, 0] <= roi[0] + m
        if roi[1] > 0:
            cut |= b[:, 1] <= roi[1] + m
        if roi[2] < width:
            cut |= b[:, 2] >= roi[2] - m
        if roi[3] < height:
            cut |= b[:, 3] >= roi[3] - m
        return ((b[:, 3] - b[:, 1]) < self.params.small_object_px) & ~cut


@dataclass(frozen=True)
class MosaicStrip:
    x0: int  # the strip's columns in the ROI, [x0, x1)
    x1: int
    top: int  # its first row in the network input
    width_px: int  # its size in the network input
    height_px: int


@dataclass(frozen=True)
class RoiMosaic:
    scale: float  # network-input pixels per frame pixel
    strips: tuple[MosaicStrip, ...]


def roi_mosaic(width: int, height: int, params: DetectorParams, max_strips: int = 4) -> RoiMosaic:
    """How to lay a width x height ROI into the network input: k strips stacked, the largest scale.

    Neighbouring strips overlap by small_object_px frame pixels, so an object smaller than that is
    whole in at least one strip. The scale never exceeds roi_scale.
    """
    in_w, in_h = params.input_width, params.input_height
    gap = 4  # padding rows between strips, so no box spans two
    overlap = params.small_object_px
    best: tuple[float, int] = (0.0, 1)
    for k in range(1, max_strips + 1):
        strip_w = (width + (k - 1) * overlap) / k
        scale = min(params.roi_scale, in_w / strip_w, (in_h - (k - 1) * gap) / (k * height))
        if scale > best[0] * 1.02:  # more strips only for a real gain
            best = (scale, k)
    scale, k = best
    strip_w = (width + (k - 1) * overlap) / k
    step = strip_w - overlap
    strips = []
    for i in range(k):
        x0 = int(round(i * step))
        x1 = min(width, int(round(i * step + strip_w)))
        # Floors, so rounding never pushes the last strip out of the input.
        w_px = max(1, min(in_w, int((x1 - x0) * scale)))
        h_px = max(1, min(int(height * scale), (in_h - (k - 1) * gap) // k))
        strips.append(MosaicStrip(x0, x1, i * (h_px + gap), w_px, h_px))
    return RoiMosaic(scale, tuple(strips))


def _clip_roi(roi: Sequence[float], shape: tuple[int, ...]) -> tuple[int, int, int, int] | None:
    """The ROI clipped to the frame as ints, or None when fewer than 2 px remain on a side."""
    height, width = shape[:2]
    x1, y1 = max(0, int(np.floor(roi[0]))), max(0, int(np.floor(roi[1])))
    x2, y2 = min(width, int(np.ceil(roi[2]))), min(height, int(np.ceil(roi[3])))
    if x2 - x1 < 2 or y2 - y1 < 2:
        return None
    return x1, y1, x2, y2
