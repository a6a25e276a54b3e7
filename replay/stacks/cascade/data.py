"""The real vehicle crops the cascades are trained and tested on, and how they are split.

Dev-only data (``../shared/data/dev-only/vehicles/``, never committed; see the README for sources):

- GTI (Universidad Politécnica de Madrid), motorway rear views 64x64 in four folders cut from video
  sequences (near-duplicates within a folder): GTI_Far, GTI_MiddleClose and GTI_Right train the
  ``rear`` cascade, **GTI_Left is held out**; the 3,900 road crops (non-vehicles/GTI) split by index
  block, the first 3,100 (sorted names) train, the last 800 test.
- MIT CBCL cars 128x128, front and rear, car centred: the first 412 (sorted) train, the last 104 test;
  the car is taken as the centred square of side 84 px (measured on the photographs).
- UIUC CarData side views 100x40 and non-car crops: positives pos-0..pos-439 train the ``side``
  cascade, pos-440..pos-549 test; negatives neg-0..neg-399 train, neg-400..neg-499 test.

Split by folder or index block, never at random: the crops come from video sequences.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

DEFAULT_ROOT = Path(__file__).resolve().parents[3] / ".." / "shared" / "data" / "dev-only" / "vehicles"
GTI_TRAIN_FOLDERS = ("GTI_Far", "GTI_MiddleClose", "GTI_Right")
GTI_TEST_FOLDERS = ("GTI_Left",)
GTI_NEG_TRAIN = 3100
CBCL_TRAIN = 412
CBCL_BOX = 84  # side of the centred square holding the car in a 128x128 CBCL photograph
UIUC_POS_TRAIN = 440
UIUC_NEG_TRAIN = 400


def data_root() -> Path:
    """Where the vehicle crops are: $VEHICLES_ROOT or ../shared/data/dev-only/vehicles."""
    env = os.environ.get("VEHICLES_ROOT")
    if env:
        return Path(env)
    for cand in (DEFAULT_ROOT, Path("/work/shared/data/dev-only/vehicles")):
        if cand.exists():
            return cand.resolve()
    return DEFAULT_ROOT


def available(root: Path | None = None) -> bool:
    root = root or data_root()
    return (
        (root / "gti").is_dir()
        and (root / "uiuc_cardata").is_dir()
        and (root / "mit_cbcl_cars128x128").is_dir()
    )


def _natural(p: Path) -> tuple:
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", p.name))


def _gray(path: Path) -> np.ndarray:
    img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if img is None:
        raise OSError(f"{path}: not an image")
    return img


@dataclass
class CropSet:
    """Grey images, each either one whole vehicle (``box`` = where in the image) or background."""

    images: list[np.ndarray]
    boxes: list[tuple[float, float, float, float] | None]  # xyxy of the vehicle, None for background
    source: str


def gti_positives(folders: tuple[str, ...], root: Path | None = None) -> CropSet:
    root = root or data_root()
    imgs = []
    for f in folders:
        imgs += [_gray(p) for p in sorted((root / "gti" / "vehicles" / f).glob("*.png"), key=_natural)]
    return CropSet(imgs, [(0, 0, im.shape[1], im.shape[0]) for im in imgs], "GTI " + "+".join(folders))


def gti_negatives(train: bool, root: Path | None = None) -> CropSet:
    root = root or data_root()
    paths = sorted((root / "gti" / "non-vehicles" / "GTI").glob("*.png"), key=_natural)
    paths = paths[:GTI_NEG_TRAIN] if train else paths[GTI_NEG_TRAIN:]
    imgs = [_gray(p) for p in paths]
    return CropSet(imgs, [None] * len(imgs), f"GTI non-vehicles {'train' if train else 'test'}")


def cbcl_positives(train: bool, root: Path | None = None) -> CropSet:
    root = root or data_root()
    paths = sorted((root / "mit_cbcl_cars128x128").glob("*.ppm"), key=_natural)
    paths = paths[:CBCL_TRAIN] if train else paths[CBCL_TRAIN:]
    imgs = [_gray(p) for p in paths]
    a = (128 - CBCL_BOX) / 2
    return CropSet(
        imgs, [(a, a, a + CBCL_BOX, a + CBCL_BOX)] * len(imgs), f"CBCL {'train' if train else 'test'}"
    )


def uiuc(positive: bool, train: bool, root: Path | None = None) -> CropSet:
    root = root or data_root()
    stem = "pos" if positive else "neg"
    paths = sorted((root / "uiuc_cardata" / "TrainImages").glob(f"{stem}-*.pgm"), key=_natural)
    n = UIUC_POS_TRAIN if positive else UIUC_NEG_TRAIN
    paths = paths[:n] if train else paths[n:]
    imgs = [_gray(p) for p in paths]
    boxes = [(0, 0, im.shape[1], im.shape[0]) for im in imgs] if positive else [None] * len(imgs)
    return CropSet(imgs, boxes, f"UIUC {stem} {'train' if train else 'test'}")


def windows_from(crops: CropSet, window: tuple[int, int], mirror: bool = True) -> np.ndarray:
    """The vehicle of each crop resized to the window (N, H, W) uint8, plus mirror images."""
    out = []
    for im, box in zip(crops.images, crops.boxes, strict=True):
        if box is None:
            continue
        x0, y0, x1, y1 = (int(round(v)) for v in box)
        w = cv2.resize(im[y0:y1, x0:x1], window, interpolation=cv2.INTER_AREA)
        out.append(w)
        if mirror:
            out.append(w[:, ::-1].copy())
    return np.stack(out)
