"""Global motion by grayscale projection (seed 000, formulas 1-2) against constructed and rendered truth."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from stages.looming.motion import (
    GlobalMotionEstimator,
    GlobalMotionParams,
    cell_grid,
    combine_cell_vectors,
    match_projection,
)
from tests.conftest import textured_image
from tests.test_foundation import shake_errors

ORIGINAL = GlobalMotionParams(r=1, region_top=0.0, skip_middle=False, sigma_h=float("inf"), consensus="mean")


@pytest.mark.parametrize("shift", [(2.3, -1.7), (0.0, 0.0), (-5.0, 4.5), (0.4, 0.6)])
@pytest.mark.parametrize("params", [GlobalMotionParams(), ORIGINAL], ids=["improved", "original"])
def test_known_translation_of_a_texture(shift: tuple[float, float], params: GlobalMotionParams) -> None:
    gray = cv2.cvtColor(textured_image(5, 640, 360), cv2.COLOR_BGR2GRAY)
    matrix = np.float32([[1, 0, shift[0]], [0, 1, shift[1]]])
    moved = cv2.warpAffine(gray, matrix, (640, 360), borderMode=cv2.BORDER_REFLECT)
    estimator = GlobalMotionEstimator(params)
    assert not estimator.update(gray).valid  # nothing to match on the first frame
    result = estimator.update(moved)
    assert result.valid
    assert np.allclose(result.vector, shift, atol=0.3), result.vector


def test_the_search_range_grows_with_the_frame_width() -> None:
    """A 5.4 px shake at 640 px is 16.2 px at 1920x1080: past the paper's 12 px range, found when
    the range is meant at 640 px (36 px at 1920). Frames narrower than 640 px keep the 12 px and
    1 px as given (tests/test_seed000_stack.py and the real 432 px clips)."""
    shift = (16.2, -9.0)
    gray = cv2.cvtColor(textured_image(5, 1920, 1080), cv2.COLOR_BGR2GRAY)
    matrix = np.float32([[1, 0, shift[0]], [0, 1, shift[1]]])
    moved = cv2.warpAffine(gray, matrix, (1920, 1080), borderMode=cv2.BORDER_REFLECT)
    for params, found in ((GlobalMotionParams(), False), (GlobalMotionParams(reference_width=640), True)):
        estimator = GlobalMotionEstimator(params.at_width(1920))
        estimator.update(gray)
        result = estimator.update(moved)
        assert (result.valid and np.allclose(result.vector, shift, atol=0.3)) == found, result.vector
    small = GlobalMotionParams(reference_width=640).at_width(432)
    assert (small.search_range, small.sigma_h) == (12, 1.0)
    assert GlobalMotionParams(reference_width=640).at_width(1280).search_range == 24


def test_grid_leaves_out_the_top_quarter_and_the_middle_cell() -> None:
    cells = cell_grid(640, 360, GlobalMotionParams(r=9))
    assert len(cells) == 8
    assert cells[:, 1].min() == 90 and cells[:, 3].max() == 360
    centres = np.column_stack([(cells[:, 0] + cells[:, 2]) / 2, (cells[:, 1] + cells[:, 3]) / 2])
    assert not np.any(np.all(np.isclose(centres, (320, 225)), axis=1))
    assert len(cell_grid(640, 360, GlobalMotionParams(r=16))) == 12  # the central 2x2 skipped
    assert len(cell_grid(640, 360, ORIGINAL)) == 1


def test_a_match_at_the_end_of_the_search_range_is_invalid() -> None:
    curve = np.sin(np.linspace(0, 12, 120)) + np.linspace(0, 1, 120)
    shift, valid = match_projection(curve, np.roll(curve, 3), search_range=8)
    assert valid and shift == pytest.approx(3.0, abs=0.05)
    _, valid = match_projection(curve, np.roll(curve, 20), search_range=8)
    assert not valid


def test_formula_2_mean_and_outlier_rejection() -> None:
    vectors = np.array([[1.0, 0.0], [1.2, 0.1], [0.9, -0.1], [6.0, 5.0]])
    mean, final, inliers = combine_cell_vectors(vectors, sigma_h=3.0, consensus="mean")
    assert mean == pytest.approx((2.275, 1.25))
    assert inliers.tolist() == [True, True, True, False]
    assert final == pytest.approx((1.0333, 0.0), abs=1e-3)


def test_mode_consensus_survives_a_biased_majority() -> None:
    """Five of eight cells biased the same way (the road under forward motion): the paper's mean
    lands between the groups and keeps the wrong ones; the mode finds the consistent group."""
    true = np.array([[0.5, -1.0]] * 3)
    biased = np.array([[0.4, 2.2], [0.6, 2.6], [0.5, 3.5], [0.3, 4.4], [0.7, 5.0]])
    vectors = np.vstack([true, biased])
    _, final_mean, _ = combine_cell_vectors(vectors, sigma_h=1.0, consensus="mean")
    _, final_mode, inliers = combine_cell_vectors(vectors, sigma_h=1.0, consensus="mode")
    assert final_mode == pytest.approx((0.5, -1.0))
    assert inliers.tolist() == [True] * 3 + [False] * 5
    assert abs(final_mean[1] - -1.0) > 1.0


def test_mode_consensus_on_rendered_drives() -> None:
    """Where a close vehicle and the road fill the cells (approach drive, no shake: true motion 0),
    the paper's mean-first rejection errs by about a pixel; ours stays within 0.1 px."""
    errors = {
        consensus: shake_errors("approach", 0, 90, GlobalMotionParams(consensus=consensus, sigma_h=sigma_h))
        for consensus, sigma_h in (("mean", 1.5), ("mode", 1.0))
    }
    assert np.median(errors["mode"]) < 0.1
    assert np.percentile(errors["mode"], 95) < 0.2
    assert np.percentile(errors["mean"], 95) > 1.0


def test_invalid_parameters() -> None:
    with pytest.raises(ValueError, match="perfect square"):
        GlobalMotionParams(r=6)
    with pytest.raises(ValueError, match="consensus"):
        GlobalMotionParams(consensus="median")
