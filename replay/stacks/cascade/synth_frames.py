"""Frames of synthetic drives with their vehicle boxes, for mining, training backgrounds and evaluation."""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import cv2
import numpy as np

from replay.synth import make_scenario, synthesize

Box = tuple[float, float, float, float]


def synth_frames(
    scenarios: Sequence[str],
    seeds: Sequence[int],
    every: int = 10,
    n_frames: int | None = None,
    min_size: tuple[int, int] = (20, 20),
) -> Iterator[tuple[np.ndarray, list[Box], list[Box]]]:
    """``(gray, truth, ignore)`` for every ``every``-th frame of each scenario and seed.

    ``truth``: visible vehicles whose box is at least ``min_size`` (w, h); ``ignore``: the other
    vehicles (too small or mostly hidden), neither true nor false when a detection lands on them.
    """
    for name in scenarios:
        for seed in seeds:
            sc = make_scenario(name, seed=seed, n_frames=n_frames)
            for f in synthesize(sc):
                if f.index % every:
                    continue
                truth, ignore = [], []
                for o in f.ground_truth.objects:
                    x0, y0, x1, y1 = o.box_xyxy
                    if x1 - x0 <= 0 or y1 - y0 <= 0:
                        continue
                    big = (x1 - x0) >= min_size[0] and (y1 - y0) >= min_size[1]
                    (truth if o.visible and big else ignore).append(tuple(o.box_xyxy))
                yield cv2.cvtColor(f.image, cv2.COLOR_BGR2GRAY), truth, ignore
