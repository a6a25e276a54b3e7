"""Labels for real clips, in the formats users have them.

* collisions: CSV with a header holding ``clip`` and ``collision_frame`` (empty: no collision);
  other columns are ignored. ``clip`` is matched to a recording by its stem
  (``vehicle_following_crash.mp4`` labels the run of ``vehicle_following_crash``).
* lanes: TuSimple JSON lines (``raw_file``, ``h_samples``, ``lanes``; x = -2 where a lane has no
  point), the frame from a ``frame`` key or else the number in ``raw_file``'s stem; ``width``
  (image width) when given. Matched by ``raw_file``'s first path part or stem, or a ``clip`` key.
* boxes: MOTChallenge CSV ``frame,id,x,y,w,h,conf,...`` (frames from 1, as MOTChallenge), one
  file per clip named after it (``<clip>.txt`` / ``<clip>.csv``).
"""

from __future__ import annotations

import csv
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from replay.errors import InputError


@dataclass(frozen=True)
class LaneLabel:
    frame: int
    rows: np.ndarray
    lanes: list[np.ndarray]  # x per row, -2 where missing
    width: int | None


@dataclass
class Labels:
    collisions: dict[str, int | None] = field(default_factory=dict)  # clip stem -> collision frame
    lanes: dict[str, list[LaneLabel]] = field(default_factory=dict)
    boxes: dict[str, dict[int, np.ndarray]] = field(default_factory=dict)  # clip -> frame -> xyxy

    def collision_for(self, clip: str) -> int | None | str:
        """The labelled collision frame, None for a clip labelled safe, "truth" when not labelled."""
        return self.collisions.get(clip, "truth")


def load_labels(paths: list[Path]) -> Labels:
    labels = Labels()
    for path in paths:
        if not path.is_file():
            raise InputError(path, "labels file not found")
        text = path.read_text(errors="replace")
        first = text.lstrip().splitlines()[0] if text.strip() else ""
        if first.startswith("{"):
            _tusimple(path, text, labels)
        elif "collision_frame" in first:
            _collisions(path, text, labels)
        elif re.match(r"^\s*-?\d+(\.\d+)?\s*,", first):
            labels.boxes[path.stem] = _mot(path, text)
        else:
            raise InputError(
                path,
                "unknown labels format: expected a CSV with clip,collision_frame, TuSimple JSON lines, "
                "or MOTChallenge CSV",
            )
    return labels


def _collisions(path: Path, text: str, labels: Labels) -> None:
    try:
        _collision_rows(path, text, labels)
    except csv.Error as exc:  # a field over csv's size limit, a stray quote
        raise InputError(path, f"not a readable CSV ({exc})") from None


def _collision_rows(path: Path, text: str, labels: Labels) -> None:
    reader = csv.DictReader(text.splitlines())
    if not reader.fieldnames or "clip" not in reader.fieldnames:
        raise InputError(path, "collision labels need a 'clip' column")
    for line, row in enumerate(reader, start=2):
        clip = Path((row.get("clip") or "").strip()).stem
        value = (row.get("collision_frame") or "").strip()
        if not clip:
            raise InputError(path, f"line {line}: empty clip name")
        try:
            labels.collisions[clip] = int(value) if value else None
        except ValueError:
            raise InputError(
                path, f"line {line}: collision_frame must be a frame number, got {value!r}"
            ) from None


def _tusimple(path: Path, text: str, labels: Labels) -> None:
    for line, raw in enumerate(text.splitlines(), start=1):
        if not raw.strip():
            continue
        try:
            item = json.loads(raw)
            raw_file = str(item.get("raw_file", ""))
            if "clip" in item:
                clip = str(item["clip"])
            elif "/" in raw_file:  # TuSimple's own: clips/<set>/<sequence>/<n>.jpg
                clip = Path(raw_file).parent.name
            else:
                clip = Path(raw_file).stem
            if "frame" in item:
                frame = int(item["frame"])
            else:
                digits = re.findall(r"\d+", Path(raw_file).stem)
                frame = int(digits[-1])
            rows = np.asarray(item["h_samples"], np.float64)
            lanes = [np.asarray(lane, np.float64) for lane in item["lanes"]]
            width = int(item["width"]) if "width" in item else None
            _check_lanes(rows, lanes, width)
        # AttributeError: a line that is JSON but not an object; OverflowError: int() of inf.
        except (ValueError, KeyError, IndexError, TypeError, AttributeError, OverflowError) as exc:
            raise InputError(path, f"line {line}: not a TuSimple lane label ({exc})") from None
        labels.lanes.setdefault(clip, []).append(LaneLabel(frame, rows, lanes, width))


def _check_lanes(rows: np.ndarray, lanes: list[np.ndarray], width: int | None) -> None:
    """What scoring relies on: one x per row in every lane, finite numbers, a positive width."""
    if rows.ndim != 1 or not np.isfinite(rows).all():
        raise ValueError("h_samples must be a list of row numbers")
    for lane in lanes:
        if lane.shape != rows.shape or not np.isfinite(lane).all():
            raise ValueError(f"each lane needs one x per h_samples row ({rows.size}), got shape {lane.shape}")
    if width is not None and width <= 0:
        raise ValueError(f"width must be positive, got {width}")


def _mot(path: Path, text: str) -> dict[int, np.ndarray]:
    boxes: dict[int, list[list[float]]] = {}
    for line, raw in enumerate(text.splitlines(), start=1):
        if not raw.strip():
            continue
        parts = raw.split(",")
        try:
            frame, _, x, y, w, h = (float(p) for p in parts[:6])
        except ValueError:
            raise InputError(path, f"line {line}: MOTChallenge rows are frame,id,x,y,w,h,...") from None
        # float() reads "nan" and "inf" too: a frame must be a whole number from 1, a box finite.
        if not (math.isfinite(frame) and frame == int(frame) and frame >= 1):
            raise InputError(
                path, f"line {line}: frame must be a whole number from 1, got {parts[0].strip()!r}"
            )
        if not all(math.isfinite(v) for v in (x, y, w, h)):
            raise InputError(path, f"line {line}: box x,y,w,h must be finite numbers")
        boxes.setdefault(int(frame) - 1, []).append([x, y, x + w, y + h])
    return {f: np.asarray(b, np.float64) for f, b in boxes.items()}
