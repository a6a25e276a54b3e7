"""Seed 000 at a working width and the stabilised frame drawn as the shifted camera (issue 12).

The foreground of a wide frame is found on the frame shrunk to ``working_width`` (640 px in both
shipped variants): its boxes must still be in the frame's pixels, where the truth is, and its mask
must land on the frame in the viewer. The stabilised frame is logged as the camera's own JPEG
under a translation by the compensation: the bytes must be the camera's and the translation the
compensation the stage reports.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from replay.frames import Frame
from replay.readers import open_recording
from replay.runner import run_recording
from replay.stacks.base import FrameContext
from replay.stacks.looming.wiring import _foreground
from replay.variants import load_variant
from stages.looming.lgmd import LGMD, LGMDParams
from stages.looming.targets import ForegroundParams
from tests.conftest import RECORDINGS, column, read_rrd, textured_image
from tests.test_mask_logging import logged_mask

DARK = 40


def _pair(width: int, height: int, rect: tuple[int, int, int, int], step: int) -> list[Frame]:
    """Two frames of a static texture with a dark rectangle that moves ``step`` px right."""
    base = textured_image(7, width, height)
    base = np.clip(base.astype(np.int16) // 2 + 120, 0, 255).astype(np.uint8)  # grey 120..240
    frames = []
    for i in range(2):
        image = base.copy()
        x0, y0, x1, y1 = rect
        image[y0:y1, x0 + i * step : x1 + i * step] = DARK
        frames.append(Frame(index=i, timestamp_ns=i * 33_333_333, image=image))
    return frames


def _found(params: ForegroundParams, frames: list[Frame]):  # type: ignore[no-untyped-def]
    run = _foreground(params, {})
    result = None
    for frame in frames:
        result = run(FrameContext(frame))
    return result


def test_foreground_at_a_working_width_reports_frame_pixels() -> None:
    """A 1280x720 frame pair: the changed region (the old and new rectangle, 400..580 x 300..420)
    comes out within one working pixel plus the morphology's growth (1 working px a side) of the
    truth, in frame pixels; the mask is the working size and says so."""
    frames = _pair(1280, 720, (400, 300, 560, 420), step=20)
    params = ForegroundParams(reference_width=640, working_width=640)
    found = _found(params, frames)
    assert found.mask.shape == (360, 640)
    assert found.scale == (2.0, 2.0)
    truth = np.array([400, 300, 580, 420], float)
    # The rectangle's body is still dark in both frames: the change is its two vertical bands.
    near = [b for b in found.boxes if abs(b[1] - 300) < 8 and abs(b[3] - 420) < 8]
    assert len(near) >= 1
    union = np.array(
        [min(b[0] for b in near), min(b[1] for b in near), max(b[2] for b in near), max(b[3] for b in near)]
    )
    error = np.abs(union - truth)
    print(f"working-width boxes {union}, truth {truth}, error {error} px")
    assert error.max() <= 2 * (1 + 1)
    # The same pair found at full size (the sizes scaled to 1280 px): the same boxes within a
    # working pixel and the same total area within 10 %.
    full = _found(ForegroundParams(reference_width=640), frames)
    assert full.mask.shape == (720, 1280) and full.scale == (1.0, 1.0)
    assert abs(int(found.areas.sum()) - int(full.areas.sum())) <= 0.1 * full.areas.sum()


def test_working_width_leaves_narrower_frames_alone() -> None:
    frames = _pair(640, 360, (200, 150, 280, 210), step=10)
    shrunk = _found(ForegroundParams(working_width=640), frames)
    plain = _found(ForegroundParams(), frames)
    assert shrunk.scale == (1.0, 1.0)
    assert np.array_equal(shrunk.mask, plain.mask) and np.array_equal(shrunk.boxes, plain.boxes)


def test_the_working_size_mask_lands_on_the_frame_and_gates_the_network(tmp_path: Path) -> None:
    frames = _pair(1280, 720, (400, 300, 560, 420), step=20)
    found = _found(ForegroundParams(reference_width=640, working_width=640), frames)
    image, scale = logged_mask(found, tmp_path / "mask.rrd")
    # Image size times scale is the frame: the viewer lays it over the camera pixel for pixel.
    assert (image.shape[1] * scale[0], image.shape[0] * scale[1]) == (1280.0, 720.0)
    # The LGMD of the full frame takes the smaller mask (resized to its own grid).
    network = LGMD(LGMDParams(downsample=2))
    gray = [cv2.cvtColor(f.image, cv2.COLOR_BGR2GRAY) for f in frames]
    network.step(gray[0], found.mask)
    gated = network.step(gray[1], found.mask)
    assert gated.photoreceptor.shape == (360, 640)
    assert (gated.photoreceptor[~found.mask] == 0).all()


def test_stabilised_frame_is_the_camera_jpeg_under_the_compensation(tmp_path: Path) -> None:
    out = tmp_path / "shaky.rrd"
    recording = open_recording(RECORDINGS / "synth_shaky.mcap")
    run_recording(recording, [load_variant("improved")], out, stop=20)
    frame = read_rrd(out, "/**")
    camera = column(frame, "/camera", "blob")
    stabilised = column(frame, "/improved/stabilization/frame", "blob")
    translation = column(frame, "/improved/stabilization/frame", "translation")
    dx = column(frame, "/improved/stabilization/compensation/dx", "scalars")
    dy = column(frame, "/improved/stabilization/compensation/dy", "scalars")
    assert len(stabilised) == len(camera) == 20
    moved = 0
    for index in camera.index:
        assert bytes(stabilised[index][0]) == bytes(camera[index][0])
        shift = np.asarray(translation[index][0]).reshape(-1)
        assert np.allclose(shift, [dx[index][0], dy[index][0], 0.0], atol=1e-4)
        moved += bool(np.abs(shift[:2]).max() > 0.5)
    assert moved >= 5  # the drive shakes: the frames do move


def test_resize_clips_writes_the_clip_at_another_size(tmp_path) -> None:
    """scripts/resize_clips.py (the README's check of seed 000 on the real clips at twice the
    size): every frame, at the scale asked, under the clip's own name, at its own rate."""
    import cv2
    import numpy as np

    from scripts.resize_clips import resize_clip

    source = tmp_path / "clip.mp4"
    writer = cv2.VideoWriter(str(source), cv2.VideoWriter_fourcc(*"mp4v"), 25.0, (64, 48))
    for i in range(5):
        writer.write(np.full((48, 64, 3), 40 * i, np.uint8))
    writer.release()
    target = tmp_path / "out.mp4"
    assert resize_clip(source, target, 2.0) == 5
    capture = cv2.VideoCapture(str(target))
    assert capture.get(cv2.CAP_PROP_FPS) == 25.0
    ok, frame = capture.read()
    assert ok and frame.shape == (96, 128, 3)
