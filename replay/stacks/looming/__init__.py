"""Seed 000 in the viewer: the stage wiring (``wiring``), the Rerun drawing (``drawing``) and the
views (``layout``) of the LGMD collision-warning stack over ``stages/looming/``."""

from replay.stacks.base import Scoring, Stack
from replay.stacks.looming import drawing, layout, scoring, wiring

STACK = Stack(
    name="looming",
    paper="Improved Drosophila Visual Neural Network Application in Vehicle Target Tracking and "
    "Collision Warning (seed 000)",
    stages=wiring.STAGES,
    variant_column=layout.variant_column,
    series_views=layout.series_views,
    log_static=drawing.log_series_styles,
    scoring=Scoring(warning="collision_warning/level", alarm_level=2.0, stage_metrics=scoring.stage_metrics),
    # The longest memories: the stabiliser's mean over L = 15 frames, the tracks' motion curves
    # (about 1 s), N_ts spikes and T frames in a row; 2 s covers each at least twice.
    settle_s=2.0,
    key_series=layout.KEY_SERIES,
)
