"""Seed 001 in the viewer: the stage wiring (``wiring``), the Rerun drawing (``drawing``) and the
views (``layout``) of the blind-spot / lane-change stack over ``stages/blindspot/``."""

from replay.stacks.base import Scoring, Stack
from replay.stacks.blindspot import drawing, layout, scoring, wiring

STACK = Stack(
    name="blindspot",
    paper="Lee & Park, Rearview Camera-Based Blind-Spot Detection and Lane Change Assistance System "
    "for Autonomous Vehicles, Appl. Sci. 2025, 15, 419 (seed 001)",
    stages=wiring.STAGES,
    variant_column=layout.variant_column,
    series_views=layout.series_views,
    log_static=drawing.log_series_styles,
    scoring=Scoring(
        warning="collision/level",
        alarm_level=2.0,
        true_level="collision/true_level",
        detections="detector/boxes",
        stage_metrics=scoring.stage_metrics,
    ),
    # The lane Kalman filters lock within about 1 s, the range filter's v_rel (and so t_C) needs
    # about 2 s of track; 3 s covers both.
    settle_s=3.0,
    key_series=layout.KEY_SERIES,
)
