"""The default layout saved inside every .rrd, composed from the stacks' own views.

One column per variant, side by side (each stack draws its variants' columns), then a column of
time series: each stack's key signals (its warning level first) with room to read them, and
below them one set of tabs with the events log, the stacks' other series, the true distances and,
when a caller passes them, run markers and a summary document.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import rerun.blueprint as rrb

if TYPE_CHECKING:
    from replay.stacks.base import Stack

GROUND_TRUTH_OVERLAYS = ["/ground_truth/boxes", "/ground_truth/lanes", "/ground_truth/vanishing_point"]
# In a view the entity stays in the contents (listed in the blueprint panel, one click on its eye
# shows it) but is not drawn until then.
HIDDEN = rrb.EntityBehavior(visible=False)


def overlays(variant: str, stages: list[str], table: dict[str, list[str]]) -> list[str]:
    """Entity paths ``/<variant>/<stage>/<name>`` of the ``table`` entries the variant has."""
    return [f"/{variant}/{stage}/{name}" for stage in stages for name in table.get(stage, [])]


def series_view(name: str, contents: list[str]) -> rrb.TimeSeriesView:
    return rrb.TimeSeriesView(name=name, contents=contents)


def hidden(paths: list[str]) -> dict[str, rrb.EntityBehavior]:
    """View overrides that leave ``paths`` in the view but not drawn by default."""
    return dict.fromkeys(paths, HIDDEN)


def build_blueprint(
    variants: dict[str, tuple[Stack, list[str]]],
    with_ground_truth: bool,
    *,
    extra_series: list[rrb.View] | None = None,
    summary: str | None = None,
) -> rrb.Blueprint:
    """``variants`` maps each variant name to its stack and its stage names in pipeline order.

    ``extra_series`` (e.g. run markers) go together into a tab "Markers" of the time-series
    column; ``summary``, the entity path of a markdown ``TextDocument``, into a tab "Summary".
    """
    columns = [
        stack.variant_column(name, stages, with_ground_truth) for name, (stack, stages) in variants.items()
    ]
    by_stack: dict[str, tuple[Stack, dict[str, list[str]]]] = {}
    for name, (stack, stages) in variants.items():
        by_stack.setdefault(stack.name, (stack, {}))[1][name] = stages
    key: list[rrb.View] = []
    more: list[rrb.View] = []
    for stack, members in by_stack.values():
        views = stack.series_views(members, with_ground_truth)
        key += views[: stack.key_series]
        more += views[stack.key_series :]
    if with_ground_truth:
        more.append(series_view("True distance (m)", ["/ground_truth/distance/**"]))
    events = ["/ground_truth/weather", "/ground_truth/events"] if with_ground_truth else []
    for name, (_, stages) in variants.items():
        # One path per stage: the query language has no "**" inside a path.
        events += [f"/{name}/{stage}/events" for stage in stages]
    # The events log is the first tab: where a user reads when a warning went off, and jumps there.
    tabs: list[rrb.Container | rrb.View] = [rrb.TextLogView(name="Events", contents=events), *more]
    if extra_series:
        tabs.append(rrb.Vertical(*extra_series, name="Markers"))
    if summary is not None:
        tabs.append(rrb.TextDocumentView(name="Summary", origin=summary))
    # At 1920x1080 this gives each key plot and the tabs about 250 px of height (nine plots in one
    # column got 60 px each, too small to read).
    series = rrb.Vertical(*key, rrb.Tabs(*tabs, active_tab=0), row_shares=[1.0] * len(key) + [1.2])
    layout = rrb.Horizontal(rrb.Horizontal(*columns), series, column_shares=[2, 1])
    # The side panels start collapsed: at 1920x1080 the views need the width (one click opens them).
    return rrb.Blueprint(
        layout,
        rrb.TimePanel(timeline="frame", state="collapsed"),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
    )
