"""Camera models in TOML sidecar files (``[camera]`` table, field names as in ``CameraModel``)."""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path
from typing import Any

import tomli_w

from replay.errors import InputError
from replay.param_check import check_fields
from stages.camera import CameraModel

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib


def camera_to_dict(camera: CameraModel) -> dict[str, Any]:
    data = dataclasses.asdict(camera)
    data["distortion"] = list(camera.distortion)
    data["estimated"] = list(camera.estimated)
    return data


def camera_from_dict(data: dict[str, Any], source: str | Path) -> CameraModel:
    problem = check_fields(CameraModel, data)
    if problem is not None:
        raise InputError(source, f"[camera] {problem}")
    try:
        values = dict(data)
        for key in ("distortion", "estimated"):
            if key in values:
                values[key] = tuple(values[key])
        return CameraModel(**values)
    except (TypeError, ValueError) as exc:
        raise InputError(source, f"bad camera model: {exc}") from None


def load_camera_toml(path: str | Path) -> CameraModel:
    """Read a camera model from a TOML file with a ``[camera]`` table."""
    path = Path(path)
    if not path.is_file():
        raise InputError(path, "camera file not found")
    try:
        data = tomllib.loads(path.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise InputError(path, f"not valid TOML: {exc}") from None
    if "camera" not in data or not isinstance(data["camera"], dict):
        raise InputError(path, "no [camera] table")
    return camera_from_dict(data["camera"], path)


def camera_toml_text(camera: CameraModel, comment: str = "") -> str:
    text = tomli_w.dumps({"camera": camera_to_dict(camera)})
    return "".join(f"# {line}\n" for line in comment.splitlines()) + text


def save_camera_toml(camera: CameraModel, path: str | Path, comment: str = "") -> None:
    Path(path).write_text(camera_toml_text(camera, comment))
