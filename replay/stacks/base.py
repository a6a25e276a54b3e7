"""What a stack is: its stage table, its Rerun drawing and its blueprint views.

A stack is one paper's pipeline. Each lives in its own package under ``replay/stacks/`` (wiring,
drawing, layout) over its own algorithms in ``stages/<stack>/``; the runner, the pipeline and the
blueprint only compose stacks and never name one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import cv2
import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from replay.frames import Frame
from stages.camera import CameraModel


@dataclass
class FrameContext:
    """One frame as the stages see it, plus the results of the stages that already ran."""

    frame: Frame
    camera: CameraModel | None = None
    results: dict[str, Any] = field(default_factory=dict)
    # Derived images several stages share (e.g. the stabilised frame in grey), computed once.
    cache: dict[str, Any] = field(default_factory=dict)

    @cached_property
    def gray(self) -> np.ndarray:
        return cv2.cvtColor(self.frame.image, cv2.COLOR_BGR2GRAY)


StageRunner = Callable[[FrameContext], Any]


@dataclass(frozen=True)
class StageDef:
    params_type: type
    # Builds the stage from its parameters and those of the stages before it (by stage name; the
    # recording's camera, when known, under "_camera"). Raises ValueError for a bad configuration.
    build: Callable[[Any, dict[str, Any]], StageRunner]
    requires: tuple[str, ...] = ()  # stages that must run earlier in the same variant
    # Further stages required by some parameter values (e.g. a mask input switched on).
    requires_when: Callable[[dict[str, Any]], tuple[str, ...]] | None = None


# (variant name -> its stage names in pipeline order, with ground truth?) -> views
ColumnBuilder = Callable[[str, list[str], bool], "rrb.Container | rrb.View"]
SeriesBuilder = Callable[[dict[str, list[str]], bool], list["rrb.View"]]
StaticLogger = Callable[[rr.RecordingStream, str, list[str]], None]
# (the run read back from its .rrd, a variant name) -> {metric name: value}; see replay.signals.
StageMetrics = Callable[[Any, str], dict[str, float | None]]


@dataclass(frozen=True)
class Scoring:
    """Where a stack's results meet the truth (entity paths relative to ``/<variant>/``)."""

    warning: str | None = None  # the warning level, a scalar per frame
    alarm_level: float = 2.0  # levels at or above this are alarms
    true_level: str | None = None  # a per-frame true level, where the stack logs one
    detections: str | None = None  # Boxes2D in camera pixels, scored against the true boxes
    stage_metrics: StageMetrics | None = None  # each stage's own metric against the truth


@dataclass(frozen=True)
class Stack:
    """One paper's pipeline as the generic runner sees it."""

    name: str
    paper: str
    stages: dict[str, StageDef]
    variant_column: ColumnBuilder  # the spatial views of one variant
    series_views: SeriesBuilder  # time series over all variants of this stack
    log_static: StaticLogger  # series names and colours, once per variant
    scoring: Scoring = Scoring()
    settle_s: float = 3.0  # how long its stages take to forget where a run started (bug reports)
    # How many of series_views' first views are the stack's key signals (its warning level
    # first): the blueprint gives them room, the rest go into tabs below them.
    key_series: int = 1
