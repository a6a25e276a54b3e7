"""Seed 000 in the viewer: the stage wiring (``wiring``), the Rerun drawing (``drawing``) and the
views (``layout``) of the LGMD collision-warning stack over ``stages/looming/``."""

from replay.stacks.base import Stack
from replay.stacks.looming import drawing, layout, wiring

STACK = Stack(
    name="looming",
    paper="Improved Drosophila Visual Neural Network Application in Vehicle Target Tracking and "
    "Collision Warning (seed 000)",
    stages=wiring.STAGES,
    variant_column=layout.variant_column,
    series_views=layout.series_views,
    log_static=drawing.log_series_styles,
    key_series=layout.KEY_SERIES,
)
