"""A run read back from its .rrd as the per-frame signals scoring needs.

Which entity holds a variant's warning level, true level and detections is its stack's
``Scoring`` (``replay/stacks/<stack>/__init__.py``); which variants ran, on which stack, is in the
run's manifest (``replay.manifest``). The same reading serves the markers a run logs at its end,
``replay eval``, ``replay compare`` and ``replay sweep``.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import rerun as rr

from replay.errors import InputError
from replay.manifest import PROPERTY, RunManifest, VariantInfo

TRUTH_PROPERTY = "ground_truth"
IMAGE_COMPONENTS = [
    "EncodedImage:blob",
    "EncodedDepthImage:blob",
    "Image:buffer",
    "DepthImage:buffer",
    "VideoStream:sample",  # replay run --video, or a recording's own H.264
]


def _load_store(path: Path, contents: list[str] | None = None, keep_images: bool = False) -> Any:
    with warnings.catch_warnings():
        # A run still being written (the markers are computed before the footer) has no footer.
        warnings.simplefilter("ignore")
        try:
            stream = rr.chunk.RrdReader(str(path)).stream()
            if contents is not None:
                stream = stream.filter(content=contents)
            if not keep_images:
                # The images (camera, stabilised frames, layers) are most of a run and scoring
                # never reads them: dropped as they stream by, so memory stays flat.
                stream = stream.drop(components=IMAGE_COMPONENTS)
            return stream.collect()
        except Exception as exc:  # the reader raises plain errors for files that are not .rrd
            raise InputError(path, f"not a readable .rrd ({type(exc).__name__}: {exc})") from None


def _properties(store: Any) -> dict[str, Any]:
    frame = store.reader(index=None, contents=["/__properties/**"]).to_pandas()
    if frame.empty:
        return {}
    row = frame.iloc[0].to_dict()
    return {k: v for k, v in row.items() if k.startswith("property:")}


def _first(cell: Any) -> Any:
    if cell is None:
        return None
    try:
        return cell[0] if len(cell) else None
    except TypeError:
        return cell


@dataclass
class RunData:
    """Per-frame signals of one run: the frames and their times, each variant's series, the truth."""

    path: Path
    manifest: RunManifest
    frames: np.ndarray  # frame indices in order
    times_s: np.ndarray  # sensor time of each frame, s from the first
    time_ns: np.ndarray  # the same, absolute integer nanoseconds (the ``time`` timeline)
    collision_frame: int | None  # the drive's true collision frame (ground truth), when known
    truth_boxes: dict[int, np.ndarray] | None  # xyxy per frame, None when the drive has no boxes
    store: Any = field(repr=False, default=None)

    @property
    def variants(self) -> list[VariantInfo]:
        return self.manifest.variants

    def scalars(self, entity: str) -> np.ndarray:
        """The entity's scalar at every frame (NaN where it was not logged)."""
        column = f"{entity}:Scalars:scalars"
        frame = self.store.reader(index="frame", contents=[entity]).to_pandas()
        values = dict.fromkeys(self.frames.tolist(), np.nan)
        if column in frame.columns:
            for f, cell in zip(frame["frame"], frame[column], strict=True):
                value = _first(cell)
                if value is not None and int(f) in values:
                    values[int(f)] = float(value)
        return np.array([values[f] for f in self.frames.tolist()], np.float64)

    def boxes(self, entity: str) -> dict[int, np.ndarray]:
        """{frame: (N, 4) xyxy} of a Boxes2D entity."""
        frame = self.store.reader(index="frame", contents=[entity]).to_pandas()
        centers, halves = f"{entity}:Boxes2D:centers", f"{entity}:Boxes2D:half_sizes"
        out: dict[int, np.ndarray] = {}
        if centers not in frame.columns or halves not in frame.columns:
            return out
        for f, c, h in zip(frame["frame"], frame[centers], frame[halves], strict=True):
            if c is None or h is None or (isinstance(c, float) and np.isnan(c)) or not len(c):
                continue
            c = np.stack(list(c)).astype(np.float64).reshape(-1, 2)
            h = np.stack(list(h)).astype(np.float64).reshape(-1, 2)
            out[int(f)] = np.hstack([c - h, c + h])
        return out

    def has_entity(self, entity: str) -> bool:
        frame = self.store.reader(index="frame", contents=[entity]).to_pandas()
        return any(c.startswith(f"{entity}:") for c in frame.columns)


def read_manifest(path: Path, store: Any | None = None) -> RunManifest:
    store = store if store is not None else _load_store(path, ["/__properties/**"])
    props = _properties(store)
    text = _first(props.get(f"property:{PROPERTY}:manifest"))
    if text is None:
        raise InputError(path, "not a run made by replay (no adas_replay manifest in the recording)")
    try:
        return RunManifest.from_json(str(text))
    except (ValueError, TypeError, KeyError) as exc:
        raise InputError(path, f"unreadable run manifest ({exc})") from None


def read_run(path: str | Path, contents: list[str] | None = None) -> RunData:
    """Load a run; ``contents`` narrows what is read (the camera images are skipped by default)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(path, "file not found")
    store = _load_store(path, None if contents is None else contents + ["/__properties/**"])
    manifest = read_manifest(path, store)
    # The frames and their times from the camera (logged on every frame); a wide read of every
    # entity would cost memory in proportion to the whole run.
    index = store.reader(index="frame", contents=["/camera"]).to_pandas()
    if index.empty:
        index = store.reader(index="frame", contents=["/**"]).to_pandas()
    if index.empty:
        frames = np.zeros(0, np.int64)
        times, ns = np.zeros(0), np.zeros(0, np.int64)
    else:
        index = index.drop_duplicates("frame").sort_values("frame")
        frames = index["frame"].to_numpy(np.int64)
        if "time" in index.columns and index["time"].notna().all():
            ns = index["time"].to_numpy("datetime64[ns]").astype(np.int64)
            times = (ns - ns[0]) / 1e9
        else:
            ns = (frames * (1e9 / 30.0)).astype(np.int64)
            times = frames / 30.0
    props = _properties(store)
    truth = _first(props.get(f"property:{TRUTH_PROPERTY}:json"))
    collision = None
    if truth is not None:
        collision = json.loads(str(truth)).get("collision_frame")
    run = RunData(path, manifest, frames, np.asarray(times, np.float64), ns, collision, None, store)
    if manifest.has_ground_truth:
        run.truth_boxes = run.boxes("/ground_truth/boxes")
    return run
