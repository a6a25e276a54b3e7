"""Foreground extraction and target region synthesis (stages/targets.py, paper formulas 11-13).

Frames are a static textured background (a stabilised view) in grey levels 120..240 with dark
rectangles (grey 40) drawn on it, so every pixel a rectangle covers or uncovers changes by more
than 80 levels and no other pixel changes: the changed region is known from the drawing. With the
default 3 x 3 erosion and 5 x 5 dilation a solid changed rectangle at least 3 px thick comes out
1 px larger on each side (the erosion shrinks it by 1, the dilation grows it by 2).
"""

from __future__ import annotations

from dataclasses import replace

import cv2
import numpy as np
import pytest

from stages.looming.targets import (
    Foreground,
    ForegroundParams,
    RegionSynthesisParams,
    extract_foreground,
    rectangle_gap,
    synthesize_regions,
)
from tests.conftest import textured_image

WIDTH, HEIGHT = 320, 180
DARK = 40
GROW = 1  # px per side the default morphology adds to a solid changed region


def _background(seed: int = 3) -> np.ndarray:
    grey = cv2.cvtColor(textured_image(seed, WIDTH, HEIGHT), cv2.COLOR_BGR2GRAY).astype(np.float64)
    return np.rint(120 + (grey - 20) * (120 / 220)).astype(np.uint8)


def _draw(background: np.ndarray, boxes: list[tuple[int, int, int, int]]) -> np.ndarray:
    """Dark rectangles x0, y0, x1, y1 (exclusive ends) on a copy of the background."""
    frame = background.copy()
    for x0, y0, x1, y1 in boxes:
        frame[y0:y1, x0:x1] = DARK
    return frame


def _iou(a: np.ndarray | tuple[float, ...], b: np.ndarray | tuple[float, ...]) -> float:
    ax0, ay0, ax1, ay1 = a
    bx0, by0, bx1, by1 = b
    inter = max(0.0, min(ax1, bx1) - max(ax0, bx0)) * max(0.0, min(ay1, by1) - max(ay0, by0))
    union = (ax1 - ax0) * (ay1 - ay0) + (bx1 - bx0) * (by1 - by0) - inter
    return inter / union


def _grown(box: tuple[int, int, int, int], by: int = GROW) -> tuple[int, int, int, int]:
    return (box[0] - by, box[1] - by, box[2] + by, box[3] + by)


def test_appearing_rectangle_is_found_exactly() -> None:
    background = _background()
    box = (100, 60, 150, 100)
    fg = extract_foreground(background, _draw(background, [box]))
    assert isinstance(fg, Foreground)
    assert fg.boxes.shape == (1, 4)
    np.testing.assert_array_equal(fg.boxes[0], _grown(box))
    assert fg.areas[0] == (50 + 2) * (40 + 2)
    assert fg.mask.dtype == bool and fg.mask.shape == (HEIGHT, WIDTH)
    assert fg.mask.sum() == fg.areas[0]
    assert _iou(fg.boxes[0], box) > 0.9


def test_growing_rectangle_gives_its_new_outline() -> None:
    """An approach: the changed region is the ring between the old and the new rectangle."""
    background = _background()
    old, new = (140, 70, 180, 110), (134, 64, 186, 116)
    fg = extract_foreground(_draw(background, [old]), _draw(background, [new]))
    assert len(fg.boxes) == 1
    np.testing.assert_array_equal(fg.boxes[0], _grown(new))
    assert _iou(fg.boxes[0], new) > 0.9
    # The unchanged inside of the old rectangle is not foreground.
    assert not fg.mask[old[1] + GROW + 6 : old[3] - GROW - 6, old[0] + GROW + 6 : old[2] - GROW - 6].any()


def test_translating_rectangle_gives_its_leading_and_trailing_strips() -> None:
    background = _background()
    dx = 6
    old = (100, 60, 140, 100)
    new = (old[0] + dx, old[1], old[2] + dx, old[3])
    fg = extract_foreground(_draw(background, [old]), _draw(background, [new]))
    trailing = (old[0], old[1], new[0], old[3])  # uncovered background
    leading = (old[2], old[1], new[2], old[3])  # newly covered background
    assert len(fg.boxes) == 2
    found = sorted(fg.boxes.tolist())
    np.testing.assert_array_equal(found[0], _grown(trailing))
    np.testing.assert_array_equal(found[1], _grown(leading))
    # Their gap: the rectangle's width less the shift, less the morphology's growth on both sides.
    assert rectangle_gap(found[0], found[1]) == pytest.approx((old[2] - old[0]) - dx - 2 * GROW)
    # Synthesis with sigma at least that gap gives back the swept region, old and new together.
    regions = synthesize_regions(fg.boxes, RegionSynthesisParams(sigma=old[2] - old[0] - dx))
    assert len(regions.boxes) == 1
    swept = (old[0], old[1], new[2], new[3])
    np.testing.assert_array_equal(regions.boxes[0], _grown(swept))


def test_noise_below_the_kernel_and_min_area_is_dropped() -> None:
    background = _background()
    rng = np.random.default_rng(0)
    current = background.copy()
    # Isolated changed pixels (salt noise, 1 % of the frame): the 3 x 3 erosion removes all of
    # them, since no 3 x 3 block is entirely noise unless 9 fall together (odds ~1e-18 per block).
    ys, xs = rng.integers(0, HEIGHT, 576), rng.integers(0, WIDTH, 576)
    current[ys, xs] = DARK
    # A 4 x 4 speck: eroded to 2 x 2, dilated to 6 x 6 = 36 px, under min_area = 50.
    current[20:24, 250:254] = DARK
    fg = extract_foreground(background, current)
    assert len(fg.boxes) == 0 and not fg.mask.any()
    # With min_area 0 the speck stays, as its 6 x 6 dilated self.
    fg = extract_foreground(background, current, ForegroundParams(min_area=0))
    assert (20 - 1, 250 - 1) in [(int(b[1]), int(b[0])) for b in fg.boxes]
    assert 36 in fg.areas.tolist()


def test_validity_mask_excludes_a_region() -> None:
    background = _background()
    sky = (50, 5, 90, 35)  # a change above row 40, the "sky"
    road = (200, 100, 240, 140)
    valid = np.ones((HEIGHT, WIDTH), bool)
    valid[:40] = False
    fg = extract_foreground(background, _draw(background, [sky, road]), valid=valid)
    assert len(fg.boxes) == 1
    np.testing.assert_array_equal(fg.boxes[0], _grown(road))
    assert not fg.mask[:40].any()


def test_threshold_is_strict_and_parameters_are_checked() -> None:
    previous = np.full((40, 40), 100, np.uint8)
    current = previous.copy()
    current[10:30, 10:30] = 125  # a change of exactly the default threshold, 25
    assert len(extract_foreground(previous, current).boxes) == 0
    current[10:30, 10:30] = 126
    assert len(extract_foreground(previous, current).boxes) == 1
    with pytest.raises(ValueError):
        extract_foreground(previous, current[:, :30])
    with pytest.raises(ValueError):
        extract_foreground(previous.astype(np.float32), current.astype(np.float32))
    with pytest.raises(ValueError):
        ForegroundParams(threshold=300)


@pytest.mark.parametrize(
    ("a", "b", "gap"),
    [
        ((0, 0, 10, 10), (5, 5, 15, 15), 0.0),  # overlap
        ((0, 0, 10, 10), (2, 2, 8, 8), 0.0),  # containment
        ((0, 0, 10, 10), (10, 3, 20, 7), 0.0),  # touching along an edge
        ((0, 0, 10, 10), (10, 10, 20, 20), 0.0),  # touching at a corner
        ((0, 0, 10, 10), (15, 2, 20, 8), 5.0),  # horizontal gap
        ((0, 0, 10, 10), (3, 17, 8, 30), 7.0),  # vertical gap
        ((0, 0, 10, 10), (13, 14, 20, 20), 5.0),  # diagonal: 3 across, 4 down
        ((-20, -5, -8, 0), (0, 6, 4, 9), 10.0),  # diagonal the other way: 8 across, 6 down
    ],
)
def test_rectangle_gap(a: tuple[float, ...], b: tuple[float, ...], gap: float) -> None:
    assert rectangle_gap(a, b) == pytest.approx(gap)
    assert rectangle_gap(b, a) == pytest.approx(gap)


def test_synthesis_merges_fragments_and_keeps_objects_apart() -> None:
    # One object in two fragments 8 px apart (the two tail lights of a car), and a second object
    # 32 px to the right of it; sigma = 15 between the two gaps.
    fragments = np.array([[10, 10, 20, 40], [28, 12, 38, 38], [70, 10, 90, 40]], dtype=float)
    regions = synthesize_regions(fragments, RegionSynthesisParams(sigma=15.0))
    assert regions.members == ((0, 1), (2,))
    np.testing.assert_array_equal(regions.boxes, [[10, 10, 38, 40], [70, 10, 90, 40]])
    np.testing.assert_array_equal(regions.centres, [[24, 25], [80, 25]])


def test_synthesis_repeats_until_no_pair_merges() -> None:
    # A and B are 10 px apart; C is 12.17 px from each (12 across, 2 down) but exactly 12 px from
    # their union [0, 0, 10, 30]: with sigma = 12 it joins only in a second pass.
    a, b, c = (0, 0, 10, 10), (0, 20, 10, 30), (22, 12, 30, 18)
    assert rectangle_gap(a, c) > 12 and rectangle_gap(b, c) > 12 and rectangle_gap(a, b) <= 12
    regions = synthesize_regions(np.array([a, b, c], float), RegionSynthesisParams(sigma=12.0))
    assert regions.members == ((0, 1, 2),)
    np.testing.assert_array_equal(regions.boxes, [[0, 0, 30, 30]])
    # One pixel less and C stays out.
    regions = synthesize_regions(np.array([a, b, c], float), RegionSynthesisParams(sigma=11.0))
    assert regions.members == ((0, 1), (2,))


def test_synthesis_does_not_depend_on_input_order() -> None:
    rng = np.random.default_rng(5)
    xy = rng.uniform(0, 300, (25, 2))
    wh = rng.uniform(3, 30, (25, 2))
    boxes = np.hstack([xy, xy + wh])
    params = RegionSynthesisParams(sigma=10.0)
    reference = synthesize_regions(boxes, params)
    perm = rng.permutation(len(boxes))
    shuffled = synthesize_regions(boxes[perm], params)
    as_sets = {frozenset(int(perm[i]) for i in m) for m in shuffled.members}
    assert as_sets == {frozenset(m) for m in reference.members}
    # Fixed point: no two result boxes are within sigma; every input lies inside its region.
    for i in range(len(reference.boxes)):
        for j in range(i + 1, len(reference.boxes)):
            assert rectangle_gap(reference.boxes[i], reference.boxes[j]) > params.sigma
        for k in reference.members[i]:
            assert np.all(boxes[k, :2] >= reference.boxes[i, :2]) and np.all(
                boxes[k, 2:] <= reference.boxes[i, 2:]
            )


def test_synthesis_of_nothing_and_of_one() -> None:
    empty = synthesize_regions(np.zeros((0, 4)))
    assert empty.boxes.shape == (0, 4) and empty.centres.shape == (0, 2) and empty.members == ()
    one = synthesize_regions(np.array([[1.0, 2.0, 5.0, 10.0]]))
    assert one.members == ((0,),)
    np.testing.assert_array_equal(one.centres, [[3.0, 6.0]])


def test_fragments_of_one_drawn_object_merge_with_the_default_sigma() -> None:
    """Extraction then synthesis: an object drawn as two blocks 10 px apart, another 40 px off."""
    background = _background()
    car = [(60, 80, 80, 100), (90, 80, 110, 100)]  # 10 px of background between the blocks
    other = [(150, 80, 190, 100)]  # 40 px from the car
    fg = extract_foreground(background, _draw(background, car + other))
    assert len(fg.boxes) == 3
    regions = synthesize_regions(fg.boxes)  # default sigma 15 > 10 - 2 GROW, < 40 - 2 GROW
    assert len(regions.boxes) == 2
    by_x = regions.boxes[np.argsort(regions.boxes[:, 0])]
    np.testing.assert_array_equal(by_x[0], _grown((60, 80, 110, 100)))
    np.testing.assert_array_equal(by_x[1], _grown(other[0]))


def test_foreground_sizes_scale_with_the_image_width() -> None:
    params = ForegroundParams(erode_size=3, dilate_size=5, min_area=50, reference_width=640)
    wide = params.at_width(1280)
    assert (wide.erode_size, wide.dilate_size, wide.min_area) == (7, 11, 200)
    assert params.at_width(640) == replace(params, reference_width=0.0)
    assert ForegroundParams(min_area=50).at_width(1280).min_area == 50


def test_region_grouping_matches_scipy_connected_components() -> None:
    """The regions' own grouping (label propagation, issue 12: scipy.sparse's matrix
    construction cost more than the search) gives scipy.sparse.csgraph's partition, numbered by
    smallest member, on random box sets from sparse to fully joined, and the same regions as
    formula 11 evaluated pair by pair."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    from stages.looming.targets import _connected_groups, _pairwise_gaps, _within

    rng = np.random.default_rng(12)
    for _ in range(200):
        n = int(rng.integers(1, 120))
        corners = rng.uniform(0, 600, (n, 2))
        boxes = np.hstack([corners, corners + rng.uniform(0, 40, (n, 2))])
        sigma = float(rng.uniform(0, 60))
        near = _within(boxes, sigma)
        assert np.array_equal(near, _pairwise_gaps(boxes, boxes) <= sigma)
        count, group = _connected_groups(near)
        expected_count, expected = connected_components(csr_matrix(near), directed=False)
        assert count == expected_count
        # The same partition: each scipy component maps to exactly one of ours.
        assert len(set(zip(expected.tolist(), group.tolist(), strict=True))) == count
        firsts = [int(np.flatnonzero(group == g)[0]) for g in range(count)]
        assert firsts == sorted(firsts)
