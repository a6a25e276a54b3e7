"""Pixel parameters given at a reference image width, scaled to the drive's (ours).

The paper's sizes are pixels of its own frames; a variant that sets ``reference_width`` means its
pixel lengths at that width, so a 1280 px frame is judged as a 640 px one.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any, TypeVar

Params = TypeVar("Params")


def scaled_to_width(
    params: Params,
    width: int,
    lengths: tuple[str, ...] = (),
    areas: tuple[str, ...] = (),
    kernels: tuple[str, ...] = (),
) -> Params:
    """``params`` for frames ``width`` px wide: ``lengths`` scale with the width, ``areas`` with its
    square, ``kernels`` (odd integer sizes) with the width and stay odd (even sizes round up).
    Unchanged when ``params.reference_width`` is 0 (pixels as given)."""
    reference = getattr(params, "reference_width")  # noqa: B009 - every caller's params have it
    if not reference:
        return params
    k = width / reference
    changes: dict[str, Any] = {"reference_width": 0.0}
    for name in lengths:
        changes[name] = getattr(params, name) * k
    for name in areas:
        changes[name] = round(getattr(params, name) * k * k)
    for name in kernels:
        size = getattr(params, name)
        scaled = max(1, round(size * k))
        changes[name] = size if size <= 1 else scaled + (1 - scaled % 2)
    return replace(params, **changes)  # type: ignore[type-var]
