"""Seed 002 in the viewer: the stage wiring (``wiring``), the Rerun drawing (``drawing``) and the views
(``layout``) of the Viola-Jones / LK / pinhole-distance stack over ``stages/cascade/``."""

from replay.stacks.base import Stack
from replay.stacks.cascade import drawing, layout, wiring

STACK = Stack(
    name="cascade",
    paper="Narayanan, Vision Based Robust Vehicle Detection and Tracking via Active Learning, "
    "University of Florida, 2013 (seed 002)",
    stages=wiring.STAGES,
    variant_column=layout.variant_column,
    series_views=layout.series_views,
    log_static=drawing.log_series_styles,
)
