"""The real dev clips of seed 000, split once into a tuning half and a validation half (issue 31).

Every parameter of the seed-000 variants is chosen on the rendered drives and the **tuning** half
only. The **validation** half is a check, never a score to tune on: a change that helps the tuning
half and hurts the validation half is rejected, and no parameter moves because of a validation clip.
The two halves are reported apart in every table (``scripts/eval_seed000.py``).

How the split was made (2026-12-24, before any result on the DAD clips was seen):

- the clips parameters had already been chosen on go to the tuning half: the head-on clip
  (``min_height_plain_m``), nc07 (``path_centre``) and the turning car at night
  (``scale_min_age_s``);
- of the others, one clip per source and kind goes to the validation half, the first by the SHA-1
  of ``"seed000-split:" + name``: crashes from LGMD-Plus (c02, c29), from the Ensemble-of-LGMD
  set (four), from DAD (two); safe drives from LGMD-Plus (nc03), from DAD (three) and the two
  Udacity clips. So each half has crashes and safe drives of every source, and the validation
  half is small (3 crashes, 3 safe drives).

What each clip is: ``../shared/data/README.md``; its collision frame: ``LABEL_FILES``.
"""

from __future__ import annotations

from pathlib import Path

# Relative to ../shared/data/dev-only, except the Udacity clips, which are bundled recordings.
TUNING_CRASHES = (
    "c02.mp4",
    "crossing_car_collision_in_strong_light.mp4",
    "head-on_collision_with_a_balloon.mp4",  # tuned on before the split (min_height_plain_m)
    "night-time_rear-end_collision.mp4",
    "serial_vehicle_collision.mp4",
    "sudden_turning-around_vehicle.mp4",  # tuned on before the split (scale_min_age_s)
    "dad/dad000493_scooter_crossing.mp4",
)
TUNING_SAFE = (
    "nc07.mp4",  # tuned on before the split (path_centre)
    "dad/dad000478_normal_avenue.mp4",
    "dad/dad000550_normal_intersection.mp4",
    "recordings:udacity_vehdet_test_video.mcap",
)
VALIDATION_CRASHES = (
    "c29.mp4",
    "vehicle_following_crash.mp4",
    "dad/dad000487_scooter_rearend.mp4",
)
VALIDATION_SAFE = (
    "nc03.mp4",
    "dad/dad000540_normal_stopandgo.mp4",
    "recordings:udacity_solidWhiteRight.mcap",
)
HALVES = {
    "tuning": TUNING_CRASHES + TUNING_SAFE,
    "validation": VALIDATION_CRASHES + VALIDATION_SAFE,
}
# Collision frames: the shared labels, DAD's, ours for c29 / c02 / nc03, the bundled drives'.
LABEL_FILES = (
    "dev:collision_labels.csv",
    "dev:dad/collision_labels.csv",
    "repo:tests/data/dev_only_extra_labels.csv",
    "repo:recordings/labels.csv",
)


def repo_root() -> Path:
    return Path(__file__).resolve().parents[3]


def dev_root() -> Path:
    """``../shared/data/dev-only`` beside the checkout (absent on a user's fresh clone)."""
    return repo_root().parent / "shared" / "data" / "dev-only"


def _resolve(name: str) -> Path:
    if name.startswith("recordings:"):
        return repo_root() / "recordings" / name.split(":", 1)[1]
    if name.startswith("repo:"):
        return repo_root() / name.split(":", 1)[1]
    if name.startswith("dev:"):
        return dev_root() / name.split(":", 1)[1]
    return dev_root() / name


def clips(half: str) -> list[Path]:
    """The clips of ``half`` ("tuning" or "validation")."""
    if half not in HALVES:
        raise ValueError(f"half must be one of {sorted(HALVES)}, got {half!r}")
    return [_resolve(name) for name in HALVES[half]]


def label_files() -> list[Path]:
    return [_resolve(name) for name in LABEL_FILES]


def available() -> bool:
    """Are the dev-only clips here?"""
    return all(p.exists() for half in HALVES for p in clips(half))
