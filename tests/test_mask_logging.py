"""The foreground mask logged shrunk under a scale transform: every foreground pixel of the frame
stays covered where the viewer draws it, at any frame size, and the .rrd holds the transform."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest
import rerun as rr

from replay.rerun_log import log_result
from replay.stacks.looming.drawing import MASK_MAX_WIDTH, shrink_mask
from stages.looming.targets import Foreground
from tests.conftest import column, read_rrd


@pytest.mark.parametrize("shape", [(360, 640), (480, 640), (720, 1280), (721, 1281), (1080, 1920)])
def test_shrunk_mask_covers_every_foreground_pixel_and_nothing_else(shape: tuple[int, int]) -> None:
    rng = np.random.default_rng(shape[1])
    mask = rng.random(shape) < 0.02
    mask[100:140, 200:260] = True  # a vehicle-sized blob beside the speckle
    small, (scale_x, scale_y) = shrink_mask(mask)
    assert small.shape[1] <= MASK_MAX_WIDTH
    assert small.dtype == np.uint8 and set(np.unique(small)) <= {0, 255}
    # Where the viewer draws each frame pixel's centre: cell (x // k, y // k) after the scale.
    ys, xs = np.nonzero(mask)
    assert (small[(ys / scale_y).astype(int), (xs / scale_x).astype(int)] == 255).all()
    # And no cell is set without a foreground pixel under it.
    k = int(scale_x)
    cells_y, cells_x = np.nonzero(small)
    for y, x in zip(cells_y, cells_x, strict=True):
        assert mask[y * k : (y + 1) * k, x * k : (x + 1) * k].any()
    # Lit area grows by less than the cell's size around each blob: the 40x60 blob stays <= (40+k)(60+k).
    blob_cells = small[100 // k : 140 // k + 1, 200 // k : 260 // k + 1]
    assert (blob_cells == 255).sum() * k * k <= (40 + k) * (60 + k)


def logged_mask(result: Foreground, path: Path) -> tuple[np.ndarray, np.ndarray]:
    """``result`` drawn into a real .rrd at ``path`` and read back: the mask image as the viewer
    decodes it, and the scale of its transform (x, y, z)."""
    rec = rr.RecordingStream("mask_test")
    rec.save(str(path))
    rec.set_time("frame", sequence=0)
    log_result(result, rec, "/v/foreground")
    rec.disconnect()
    frame = read_rrd(path, "/v/foreground/mask")
    blob = column(frame, "/v/foreground/mask", "blob").iloc[0]
    image = cv2.imdecode(np.frombuffer(bytes(blob[0]), np.uint8), cv2.IMREAD_GRAYSCALE)
    scale = np.asarray(column(frame, "/v/foreground/mask", "scale").iloc[0][0]).reshape(-1)
    return image, scale


def test_the_rrd_holds_the_shrunk_mask_and_its_scale(tmp_path: Path) -> None:
    mask = np.zeros((720, 1280), bool)
    mask[300:400, 600:700] = True
    result = Foreground(
        difference=np.zeros((720, 1280), np.uint8),
        mask=mask,
        boxes=np.array([[600.0, 300.0, 700.0, 400.0]]),
        areas=np.array([10_000]),
    )
    image, scale = logged_mask(result, tmp_path / "mask.rrd")
    assert image.shape == (360, 640)
    assert list(scale) == [2.0, 2.0, 1.0]
    ys, xs = np.nonzero(image)
    # The blob drawn at frame pixels: cells x scale span the true 600..700 x 300..400 exactly.
    assert (xs.min() * 2, (xs.max() + 1) * 2, ys.min() * 2, (ys.max() + 1) * 2) == (600, 700, 300, 400)
