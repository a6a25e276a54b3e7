"""Camera calibration files as users have them: our TOML, ROS camera_info YAML (what
camera_calibration / camera_calibration_parsers write) and OpenCV FileStorage YAML or XML (what
a script around cv2.calibrateCamera or cv2.fisheye.calibrate saves).

ROS and OpenCV files carry intrinsics and distortion only; the mounting (height, pitch, facing)
is then the default and listed in ``CameraModel.estimated``.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import yaml

from replay.camera_toml import load_camera_toml
from replay.errors import InputError
from stages.camera import CameraModel

MOUNT_FIELDS = ("mounting_height_m", "pitch_rad")
ESTIMATED_ALL = ("fx", "fy", "cx", "cy", "mounting_height_m", "pitch_rad")
FISHEYE_MODELS = {"fisheye", "equidistant", "kannala_brandt"}


def camera_from_intrinsics(
    width: int, height: int, k: Any, d: Any, model: str, source: str | Path
) -> CameraModel:
    """CameraModel from a 3x3 K (any nesting) and a distortion vector under ROS / OpenCV names.

    OpenCV's plumb_bob / rational order is (k1, k2, p1, p2, k3, ...); tangential terms and the
    rational k4..k6 are not modelled by the stages, so a file that needs them is refused rather
    than silently mis-undistorted.
    """
    if not isinstance(model, str):
        raise InputError(source, f"distortion model must be a name, got {model!r}")
    try:
        k = np.asarray(k, dtype=float).reshape(-1)
        d = [float(x) for x in np.asarray(d if d is not None else [], dtype=float).reshape(-1)]
    except (TypeError, ValueError) as exc:  # strings, nested lists of uneven length, tables
        raise InputError(source, f"camera matrix and distortion must be numbers ({exc})") from None
    if k.size != 9:
        raise InputError(source, f"camera matrix has {k.size} values, expected 9")
    if model.lower() in FISHEYE_MODELS:
        if len(d) < 4:
            raise InputError(source, f"fisheye model needs 4 coefficients (k1..k4), got {len(d)}")
        distortion_model, distortion = "fisheye", tuple(d[:4])
    elif any(d):
        d8 = (d + [0.0] * 8)[:8]
        if d8[2] or d8[3]:
            raise InputError(source, "tangential distortion (p1, p2) is not supported")
        if any(d8[5:]) or len(d) > 8:
            raise InputError(source, "rational / thin-prism distortion (k4..k6, s1..) is not supported")
        distortion_model, distortion = "radial", (d8[0], d8[1], d8[4])
    else:
        distortion_model, distortion = "none", ()
    try:
        if (
            isinstance(width, bool)
            or isinstance(height, bool)
            or width != int(width)
            or height != int(height)
        ):
            raise ValueError(f"image size must be whole pixels, got {width!r}x{height!r}")
        return CameraModel(
            width=int(width),
            height=int(height),
            fx=float(k[0]),
            fy=float(k[4]),
            cx=float(k[2]),
            cy=float(k[5]),
            distortion_model=distortion_model,  # type: ignore[arg-type]
            distortion=distortion,
            estimated=MOUNT_FIELDS,
        )
    except (TypeError, ValueError, OverflowError) as exc:  # int() of a string, NaN or inf
        raise InputError(source, f"bad camera model: {exc}") from None


def _ros_yaml(data: dict[str, Any], path: Path) -> CameraModel:
    try:
        k = data["camera_matrix"]["data"]
        d = (data.get("distortion_coefficients") or {}).get("data", [])
        return camera_from_intrinsics(
            data["image_width"], data["image_height"], k, d, data.get("distortion_model", "plumb_bob"), path
        )
    except KeyError as exc:
        raise InputError(path, f"ROS camera_info YAML lacks {exc}") from None
    except (TypeError, AttributeError):  # a list or a number where a table was expected
        raise InputError(
            path, "not a ROS camera_info YAML (camera_matrix and distortion_coefficients need a data list)"
        ) from None


def _opencv_storage(path: Path) -> CameraModel:
    try:
        return _read_opencv_storage(path)
    except (cv2.error, SystemError) as exc:  # cv2 wraps a parse error in a SystemError
        cause = exc.__cause__ or exc.__context__ or exc
        lines = str(cause).strip().splitlines()
        reason = lines[-1].split("error: ")[-1] if lines else type(exc).__name__
        raise InputError(path, f"OpenCV cannot read this calibration file ({reason})") from None


def _read_opencv_storage(path: Path) -> CameraModel:
    storage = cv2.FileStorage(str(path), cv2.FILE_STORAGE_READ)
    try:
        if not storage.isOpened():
            raise InputError(path, "OpenCV cannot read this calibration file")

        def node(*names: str) -> Any:
            for name in names:
                value = storage.getNode(name)
                if not value.empty():
                    return value
            return None

        k_node = node("camera_matrix", "K", "cameraMatrix", "intrinsic")
        if k_node is None:
            raise InputError(path, "no camera_matrix (or K) in the calibration file")
        d_node = node("distortion_coefficients", "D", "distCoeffs", "dist_coeffs")
        width_node, height_node = node("image_width", "width"), node("image_height", "height")
        size_node = node("image_size", "imageSize")
        if width_node is not None and height_node is not None:
            width, height = int(width_node.real()), int(height_node.real())
        elif size_node is not None:
            if size_node.isSeq():
                values = [size_node.at(i).real() for i in range(size_node.size())]
            else:
                values = list(size_node.mat().ravel())
            width, height = int(values[0]), int(values[1])
        else:
            raise InputError(path, "no image_width / image_height in the calibration file")
        model_node = node("distortion_model", "model")
        model = model_node.string() if model_node is not None else ""
        d = d_node.mat() if d_node is not None else None
        if not model:
            # cv2.fisheye.calibrate files have a 4-vector D and say nothing else.
            model = "fisheye" if d is not None and d.size == 4 else "plumb_bob"
        return camera_from_intrinsics(width, height, k_node.mat(), d, model, path)
    finally:
        storage.release()


def load_camera_file(path: str | Path) -> CameraModel:
    """A camera model from a TOML, ROS camera_info YAML or OpenCV FileStorage YAML / XML file."""
    path = Path(path)
    if not path.is_file():
        raise InputError(path, "camera file not found")
    suffix = path.suffix.lower()
    if suffix == ".toml":
        return load_camera_toml(path)
    if suffix not in (".yaml", ".yml", ".xml", ".json"):
        raise InputError(path, f"unknown camera file type {suffix!r} (expected .toml, .yaml, .yml or .xml)")
    text = path.read_text(errors="replace")
    if suffix in (".yaml", ".yml") and not text.lstrip().startswith("%YAML"):
        try:
            data = yaml.safe_load(text)
        except yaml.YAMLError as exc:
            raise InputError(path, f"not valid YAML: {str(exc).splitlines()[0]}") from None
        matrix = data.get("camera_matrix") if isinstance(data, dict) else None
        if isinstance(matrix, dict) and "data" in matrix:
            return _ros_yaml(data, path)
    return _opencv_storage(path)


def choose_camera(
    recording: Path,
    camera_file: str | Path | None,
    embedded: CameraModel | None,
    embedded_source: str,
    width: int,
    height: int,
) -> tuple[CameraModel, str]:
    """The camera model for a recording and where it came from, in order: ``--camera FILE``, the
    recording's own calibration, a sidecar beside it (``<name>.toml`` / ``.yaml``, or
    ``camera.toml`` in a folder), else a 60 degree pinhole estimate (with a warning)."""
    if camera_file is not None:
        camera, source = load_camera_file(camera_file), f"--camera {camera_file}"
    elif embedded is not None:
        camera, source = embedded, embedded_source
    else:
        camera, source = None, ""
        beside = [recording / "camera.toml"] if recording.is_dir() else []
        beside += [recording.with_suffix(s) for s in (".toml", ".yaml", ".yml", ".xml")]
        for sidecar in beside:
            if sidecar.is_file() and sidecar != recording:
                camera, source = load_camera_file(sidecar), f"sidecar {sidecar.name}"
                break
        if camera is None:
            camera = CameraModel.from_fov(width, height, 60.0, estimated=ESTIMATED_ALL)
            source = "estimate (60 degree pinhole, 1.2 m, level): no calibration found"
            print(
                f"replay: warning: {recording}: no camera calibration; assuming a 60 degree pinhole",
                file=sys.stderr,
            )
    if (camera.width, camera.height) != (width, height):
        raise InputError(
            camera_file or recording,
            f"camera model is {camera.width}x{camera.height} but the images are {width}x{height}",
        )
    return camera, source
