"""Seed 001's views: per variant the camera with the lane search and fits, the camera with the
detections and the judged tracks, and the edge strength; time series of W_C against the truth,
t_C, distance, v_rel and the pitch against the true pitch.

What each view draws by default is what a user reads first; the other overlays stay in the view,
hidden (the blueprint panel lists them, one click on an eye shows one).
"""

from __future__ import annotations

import rerun as rr
import rerun.blueprint as rrb

from replay.blueprint import GROUND_TRUTH_OVERLAYS, hidden, series_view

# Relative to /<variant>/; an entry shows when the variant has its stage (the first part).
LANE_OVERLAYS = [
    "lanes/search_windows",
    "lanes/edge_pairs",
    "lanes/inner_points",
    "lanes/lines",
    "vanishing/tangents",
    "vanishing/point",
    "vanishing/horizon_band",
]
# The search itself (windows, edge pairs, inner edges) and the near-field tangents are hidden by
# default: a hundred points and outlines over the fitted boundaries and the vanishing point, which
# are the lane stage's results.
HIDDEN_LANE_OVERLAYS = [
    "lanes/search_windows",
    "lanes/edge_pairs",
    "lanes/inner_points",
    "vanishing/tangents",
    "vanishing/horizon_band",
]
TARGET_OVERLAYS = ["lanes/lines", "detector/roi", "detector/boxes", "collision/boxes"]
# The raw detections sit under the judged tracks (which carry the labels): hidden by default.
HIDDEN_TARGET_OVERLAYS = ["detector/boxes"]
# The first KEY_SERIES of series_views get room in the blueprint: W_C against the true level, t_C.
KEY_SERIES = 2


def variant_column(variant: str, stages: list[str], with_ground_truth: bool) -> rrb.Container | rrb.View:
    def present(paths: list[str]) -> list[str]:
        return [f"/{variant}/{p}" for p in paths if p.split("/")[0] in stages]

    truth = GROUND_TRUTH_OVERLAYS if with_ground_truth else []
    views: list[rrb.View] = []
    if "lanes" in stages:
        views.append(
            rrb.Spatial2DView(
                name=f"{variant}: lanes, edge pairs, vanishing point",
                origin="/",
                contents=["/camera", *[t for t in truth if "boxes" not in t], *present(LANE_OVERLAYS)],
                overrides=hidden(present(HIDDEN_LANE_OVERLAYS)),
            )
        )
    target_overrides: dict[str, object] = dict(hidden(present(HIDDEN_TARGET_OVERLAYS)))
    if truth:
        # The judged tracks carry the labels a user reads; the true boxes' would cover them.
        target_overrides["/ground_truth/boxes"] = rr.Boxes2D.from_fields(show_labels=False)
    if "detector" in stages:
        # The ROI's label sits at its centre, on the far cars' labels; the magenta box needs none.
        target_overrides[f"/{variant}/detector/roi"] = rr.Boxes2D.from_fields(show_labels=False)
    views.append(
        rrb.Spatial2DView(
            name=f"{variant}: detections, tracks, warning",
            origin="/",
            contents=["/camera", *[t for t in truth if "boxes" in t], *present(TARGET_OVERLAYS)],
            overrides=target_overrides,  # type: ignore[arg-type]
        )
    )
    if "lanes" in stages:
        views.append(rrb.Spatial2DView(name=f"{variant}: edge strength", origin=f"/{variant}/lanes/edges"))
    return rrb.Vertical(*views, row_shares=[2, 2, 1][: len(views)]) if len(views) > 1 else views[0]


def series_views(variants: dict[str, list[str]], with_ground_truth: bool) -> list[rrb.View]:
    def having(stage: str) -> list[str]:
        return [v for v, s in variants.items() if stage in s]

    views: list[rrb.View] = []
    if having("collision"):
        level = [f"/{v}/collision/level" for v in having("collision")]
        if with_ground_truth:
            level += [f"/{v}/collision/true_level" for v in having("collision")[:1]]
        views.append(series_view("Warning level W_C (0 none .. 3 warning)", level))
        for name, title in (
            ("ttc", "Time to collision t_C (s)"),
            ("distance", "Distance of the object warned about (m)"),
            ("v_rel", "Relative speed v_rel (m/s, < 0 approaching)"),
        ):
            views.append(series_view(title, [f"/{v}/collision/{name}" for v in having("collision")]))
    if having("vanishing"):
        pitch = [f"/{v}/vanishing/pitch_deg" for v in having("vanishing")]
        if with_ground_truth:
            pitch.append("/ground_truth/pitch_deg")
        views.append(series_view("Pitch theta_n vs true pitch (deg)", pitch))
    return views
