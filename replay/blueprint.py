"""The default layout saved inside every .rrd, composed from the stacks' own views.

One column per variant, side by side (each stack draws its variants' columns), then a column of
time series: each stack's series over its variants, the true distances, and the events log.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import rerun.blueprint as rrb

if TYPE_CHECKING:
    from replay.stacks.base import Stack

GROUND_TRUTH_OVERLAYS = ["/ground_truth/boxes", "/ground_truth/lanes", "/ground_truth/vanishing_point"]


def overlays(variant: str, stages: list[str], table: dict[str, list[str]]) -> list[str]:
    """Entity paths ``/<variant>/<stage>/<name>`` of the ``table`` entries the variant has."""
    return [f"/{variant}/{stage}/{name}" for stage in stages for name in table.get(stage, [])]


def series_view(name: str, contents: list[str]) -> rrb.TimeSeriesView:
    return rrb.TimeSeriesView(name=name, contents=contents)


def build_blueprint(
    variants: dict[str, tuple[Stack, list[str]]],
    with_ground_truth: bool,
    extra_series: list[rrb.View] | None = None,
    summary: str | None = None,
) -> rrb.Blueprint:
    """``variants`` maps each variant name to its stack and its stage names in pipeline order;
    ``extra_series`` (the run's markers) and ``summary`` (a markdown TextDocument) get their tabs."""
    columns = [
        stack.variant_column(name, stages, with_ground_truth) for name, (stack, stages) in variants.items()
    ]
    by_stack: dict[str, tuple[Stack, dict[str, list[str]]]] = {}
    for name, (stack, stages) in variants.items():
        by_stack.setdefault(stack.name, (stack, {}))[1][name] = stages
    series: list[rrb.View] = []
    for stack, members in by_stack.values():
        series += stack.series_views(members, with_ground_truth)
    if with_ground_truth:
        series.append(series_view("True distance (m)", ["/ground_truth/distance/**"]))
    events = ["/ground_truth/weather", "/ground_truth/events"] if with_ground_truth else []
    for name, (_, stages) in variants.items():
        # One path per stage: the query language has no "**" inside a path.
        events += [f"/{name}/{stage}/events" for stage in stages]
    series.append(rrb.TextLogView(name="Events", contents=events))
    side: rrb.Container = rrb.Vertical(*series)
    if extra_series or summary:
        tabs: list[rrb.Container | rrb.View] = [rrb.Vertical(*series, name="Signals")]
        if extra_series:
            tabs.append(rrb.Vertical(*extra_series, name="Markers"))
        if summary:
            tabs.append(rrb.TextDocumentView(name="Summary", origin=summary))
        side = rrb.Tabs(*tabs)
    layout = rrb.Horizontal(rrb.Horizontal(*columns), side, column_shares=[2, 1])
    # The side panels start collapsed: at 1920x1080 the views need the width (one click opens them).
    return rrb.Blueprint(
        layout,
        rrb.TimePanel(timeline="frame", state="collapsed"),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
    )
