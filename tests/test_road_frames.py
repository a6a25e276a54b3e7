"""Real road frames as cascade backgrounds (scripts/train_cascades.py): the teacher's vehicles are
masked, so bootstrapping never takes a window on them. Run here with the bundled FastestDet as the
teacher on the real Udacity clip (the shipped cascades used YOLOX-Nano on the dev-only clips)."""

from __future__ import annotations

import numpy as np

from replay.models import resolve_model
from replay.readers import open_recording
from replay.stacks.cascade.road_frames import road_frames
from replay.stacks.cascade.teacher import MASKED_CLASSES, teacher_boxes, teacher_detector
from tests.conftest import RECORDINGS

CLIP = RECORDINGS / "udacity_vehdet_test_video.mcap"


def test_road_frames_mask_the_teachers_vehicles() -> None:
    teacher = teacher_detector(resolve_model("fastestdet"), score=0.3)
    frames = road_frames([CLIP], teacher, every=6, score=0.3, grow=0.15)
    originals = [f for f in open_recording(CLIP).frames() if f.index % 6 == 0]
    assert [r.source for r in frames] == [f"{CLIP.name}#{f.index}" for f in originals]
    # The clip has two cars ahead in every frame: the teacher finds at least one in most frames.
    assert np.mean([len(r.masked) >= 1 for r in frames]) >= 0.5
    for road, frame in zip(frames, originals, strict=True):
        h, w = frame.image.shape[:2]
        assert road.gray.shape == (h, w)
        found = teacher_boxes(teacher, frame.image, 0.3, MASKED_CLASSES)
        assert len(found) == len(road.masked)
        for (x0, y0, x1, y1), (m0, n0, m1, n1) in zip(found, road.masked, strict=True):
            # each mask is its box grown by 15 % a side, clipped to the frame
            assert m0 <= x0 and n0 <= y0 and m1 >= x1 and n1 >= y1
            assert m0 == max(0.0, x0 - 0.15 * (x1 - x0)) and m1 == min(w, x1 + 0.15 * (x1 - x0))
