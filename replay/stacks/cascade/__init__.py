"""Seed 002 in the viewer: the stage wiring (``wiring``), the Rerun drawing (``drawing``) and the views
(``layout``) of the Viola-Jones / LK / pinhole-distance stack over ``stages/cascade/``."""

from replay.stacks.base import Scoring, Stack
from replay.stacks.cascade import drawing, layout, scoring, wiring

STACK = Stack(
    name="cascade",
    paper="Narayanan, Vision Based Robust Vehicle Detection and Tracking via Active Learning, "
    "University of Florida, 2013 (seed 002)",
    stages=wiring.STAGES,
    variant_column=layout.variant_column,
    series_views=layout.series_views,
    log_static=drawing.log_series_styles,
    # Markers: the raw cascade detections against the true boxes, per frame.
    scoring=Scoring(detections="cascade/boxes", stage_metrics=scoring.stage_metrics),
    # A track lives on LK for N_tracked = 10 frames and needs min_detections = 2 to start: 1 s
    # (30 frames) covers both.
    settle_s=1.0,
)
