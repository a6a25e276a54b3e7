"""Seed 001 in the viewer: the stage wiring (``wiring``), the Rerun drawing (``drawing``) and the
views (``layout``) of the blind-spot / lane-change stack over ``stages/blindspot/``."""

from replay.stacks.base import Stack
from replay.stacks.blindspot import drawing, layout, wiring

STACK = Stack(
    name="blindspot",
    paper="Lee & Park, Rearview Camera-Based Blind-Spot Detection and Lane Change Assistance System "
    "for Autonomous Vehicles, Appl. Sci. 2025, 15, 419 (seed 001)",
    stages=wiring.STAGES,
    variant_column=layout.variant_column,
    series_views=layout.series_views,
    log_static=drawing.log_series_styles,
    key_series=layout.KEY_SERIES,
)
