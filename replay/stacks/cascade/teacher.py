"""The teacher: a stronger ONNX detector (the seed-001 decoders) that says where vehicles are in
frames without ground truth, for mining (``replay mine --teacher``) and for masking vehicles out of
real road frames used as backgrounds. Automatic annotation is the thesis' own future-work idea."""

from __future__ import annotations

from pathlib import Path

import numpy as np

Box = tuple[float, float, float, float]
VEHICLE_CLASSES = frozenset({"car", "truck", "bus", "motorcycle"})
# Everything a window must not be taken from: a person or a bicycle is no vehicle, but it is no
# background either for a detector users will read as "something is there".
MASKED_CLASSES = VEHICLE_CLASSES | {"person", "bicycle"}


def teacher_detector(model: str | Path, fmt: str | None = None, score: float = 0.4):  # type: ignore[no-untyped-def]
    """The ONNX teacher: YOLOX (416x416, BGR 0..255, letterbox padded 114) or a FastestDet-like model."""
    from replay.models import load_detector
    from stages.detector import DetectorParams

    fmt = fmt or ("yolox" if "yolox" in str(model) else "fastestdet")
    if fmt == "yolox":
        params = DetectorParams(
            model=str(model),
            format="yolox",
            input_width=416,
            input_height=416,
            pixel_scale=1.0,
            pad_value=114.0,
            score_threshold=score,
        )
    else:
        params = DetectorParams(model=str(model), format=fmt, score_threshold=score)
    return load_detector(params)


def teacher_boxes(detector, image_bgr: np.ndarray, score: float, classes: frozenset[str]) -> list[Box]:  # type: ignore[no-untyped-def]
    det = detector.detect(image_bgr, None)
    return [
        tuple(float(v) for v in b)  # type: ignore[misc]
        for b, s, n in zip(det.boxes, det.scores, det.class_names, strict=True)
        if s >= score and n in classes
    ]
