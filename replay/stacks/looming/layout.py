"""Seed 000's views: per variant the camera with its motion overlays, the stabilised frame with the
targets found in it and the LGMD layers; time series comparing the variants with ground truth.

What each view draws by default is what a user reads first; the other overlays stay in the view,
hidden (the blueprint panel lists them, one click on an eye shows one).
"""

from __future__ import annotations

import rerun as rr
import rerun.blueprint as rrb

from replay.blueprint import GROUND_TRUTH_OVERLAYS, hidden, overlays, series_view

# Entities of each stage drawn over the raw camera image (relative to /<variant>/<stage>/).
CAMERA_OVERLAYS: dict[str, list[str]] = {
    "global_motion": ["cells", "cell_vectors", "global_vector"],
}
# Drawn over the stabilised frame, whose coordinates they are in.
STABILIZED_OVERLAYS: dict[str, list[str]] = {
    "foreground": ["mask"],
    "regions": ["boxes"],
    "tracking": ["boxes", "curves"],
    "detections": ["boxes", "roi", "tracks"],
    "collision_warning": ["boxes"],
}
# Hidden by default: the per-cell motion (a dozen boxes and arrows under the global vector), the
# true lanes and vanishing point (this stack estimates neither), and the merged regions, tracked
# boxes and track curves (on a textured road a dozen of each, covering the road), and the
# foreground mask: by default the stabilised frame shows the targets the warning judged, yellow
# while counting up, red warning.
HIDDEN_CAMERA = {"global_motion": ["cells", "cell_vectors"]}
HIDDEN_TRUTH = ["/ground_truth/lanes", "/ground_truth/vanishing_point"]
HIDDEN_STABILIZED = {
    "foreground": ["mask"],
    "regions": ["boxes"],
    "tracking": ["boxes", "curves"],
    "detections": ["boxes", "roi", "tracks"],
}
LGMD_LAYERS = ["photoreceptor", "excitation", "inhibition", "summation"]
# Time-series views, in display order: (stage, title, outputs under /<variant>/<stage>/). The
# first KEY_SERIES get room in the blueprint: the warning level and the signal it comes from.
SERIES_VIEWS: list[tuple[str, str, tuple[str, ...]]] = [
    ("collision_warning", "Warning level (0 safe, 1 caution, 2 warning)", ("level",)),
    ("lgmd", "LGMD membrane potential Y_lob and T_sp", ("membrane_potential", "threshold")),
    ("collision_warning", "Strongest target's network output vs sigma_A", ("max_behaviour", "sigma_A")),
    ("collision_warning", "TTC from the growth of in-path targets (s)", ("ttc",)),
    (
        "collision_warning",
        "Most urgent threat: TTC, one standard error either side, and the threshold (s)",
        ("threat/ttc", "threat/ttc_low", "threat/ttc_high", "ttc_threshold"),
    ),
    ("collision_warning", "Most urgent threat: P(TTC under the threshold)", ("threat/confidence",)),
    ("foreground", "Speed from the road's motion (m/s)", ("road_speed",)),
    ("foreground", "Yaw rate from the road's motion (deg/s, > 0 turning right)", ("road_yaw_rate",)),
    ("stabilization", "Stabilisation: PSNR to previous frame (dB)", ("psnr",)),
    ("stabilization", "Stabilisation: cumulative offset M (px)", ("cumulative_offset/**",)),
    ("weather", "Weather scores w1 sunny, w2 overcast, w3 foggy", ("score/**",)),
]
KEY_SERIES = 2


def variant_column(variant: str, stages: list[str], with_ground_truth: bool) -> rrb.Container | rrb.View:
    truth = GROUND_TRUTH_OVERLAYS if with_ground_truth else []
    camera = ["/camera", *truth, *overlays(variant, stages, CAMERA_OVERLAYS)]
    camera_hidden = [*(HIDDEN_TRUTH if truth else []), *overlays(variant, stages, HIDDEN_CAMERA)]
    if "stabilization" not in stages:  # no stabilised frame: the targets go over the camera
        camera += overlays(variant, stages, STABILIZED_OVERLAYS)
        camera_hidden += overlays(variant, stages, HIDDEN_STABILIZED)
    overrides: dict[str, object] = dict(hidden(camera_hidden))
    if "global_motion" in stages:
        # The vector's label would sit on the true box's distance label; the series show its value.
        overrides[f"/{variant}/global_motion/global_vector"] = rr.Arrows2D.from_fields(show_labels=False)
    views: list[rrb.Container | rrb.View] = [
        rrb.Spatial2DView(name=f"{variant}: camera", origin="/", contents=camera, overrides=overrides)  # type: ignore[arg-type]
    ]
    if "stabilization" in stages:
        views.append(
            rrb.Spatial2DView(
                name=f"{variant}: stabilised + targets",
                origin="/",
                contents=[f"/{variant}/stabilization/frame", *overlays(variant, stages, STABILIZED_OVERLAYS)],
                overrides=hidden(overlays(variant, stages, HIDDEN_STABILIZED)),
            )
        )
    if "lgmd" in stages:
        views.append(
            rrb.Grid(
                *[
                    rrb.Spatial2DView(
                        name=f"{variant}: LGMD {layer}", origin=f"/{variant}/lgmd/layers/{layer}"
                    )
                    for layer in LGMD_LAYERS
                ],
                grid_columns=2,
            )
        )
    return rrb.Vertical(*views) if len(views) > 1 else views[0]


def series_views(variants: dict[str, list[str]], with_ground_truth: bool) -> list[rrb.View]:
    """Time series of all seed-000 variants, each view beside the others' and the truth."""

    def having(stage: str) -> list[str]:
        return [v for v, s in variants.items() if stage in s]

    series: list[rrb.View] = []
    for stage, title, outputs in SERIES_VIEWS:
        variants_with = having(stage)
        if variants_with:
            series.append(series_view(title, [f"/{v}/{stage}/{o}" for v in variants_with for o in outputs]))
    for axis, label in (("dx", "horizontal"), ("dy", "vertical")):
        if having("global_motion"):  # each axis beside the true shake
            contents = [f"/{v}/global_motion/vector/{axis}" for v in having("global_motion")]
            if with_ground_truth:
                contents.append(f"/ground_truth/shake_motion/{axis}")
            series.append(series_view(f"Global motion {label} (px/frame)", contents))
    return series
