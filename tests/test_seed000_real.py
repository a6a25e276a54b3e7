"""Seed 000 on the real dev clips' validation half (issue 31), behind a skip without the dev-only
clips (``replay/stacks/looming/splits.py``: the split, made once). The validation half chose no
parameter; what it is held to is the issue's target for unseen crashes and safe drives.

Takes ~8 min on 2 cores (both halves: the validation half is judged against the tuning half).
"""

from __future__ import annotations

import pytest

from replay.stacks.looming import splits
from replay.stacks.looming.probe import outcome, probe_clips, summary

pytestmark = pytest.mark.skipif(not splits.available(), reason="dev-only clips absent (../shared)")

_RUNS: dict[str, dict] = {}


def half(name: str) -> dict:
    if name not in _RUNS:
        probes = probe_clips(splits.clips(name), "improved", splits.label_files())
        for p in probes:
            print(f"{name}: {p.clip.rsplit('/', 1)[-1]}: {outcome(p)}")
        _RUNS[name] = summary(probes)
    return _RUNS[name]


def test_the_validation_halfs_safe_drives_stay_silent() -> None:
    """No alarm on a real drive without a crash (the issue: 3 of 3)."""
    validation = half("validation")
    assert validation["safe_silent"] == validation["safe"] == 3


@pytest.mark.xfail(
    strict=True,
    reason="BLOCKED (issue 31): the vehicle-following crash alarms from frame 20, 4.0 s before the shared "
    "label (140); 2.4 s before its first contact (92, tests/data/dev_only_first_contact.csv)",
)
def test_the_validation_half_has_no_early_alarm() -> None:
    assert half("validation")["early"] == 0


@pytest.mark.xfail(
    strict=True,
    reason="BLOCKED (issue 31): in time on 2 of 3 validation crashes against 5 of 7 tuning ones "
    "(the DAD scooter rear-end is missed); docs/results/seed000.md",
)
def test_the_validation_half_is_as_good_as_the_tuning_half() -> None:
    """In time on a share of crashes and a median lead at least the tuning half's."""
    tuning, validation = half("tuning"), half("validation")
    print(f"tuning {tuning}\nvalidation {validation}")
    assert validation["in_time"] / validation["crashes"] >= tuning["in_time"] / tuning["crashes"]
    assert (validation["median_lead_s"] or 0.0) >= (tuning["median_lead_s"] or 0.0)


@pytest.mark.xfail(strict=True, reason="BLOCKED (issue 31): 2 of 3 validation crashes in time")
def test_the_validation_half_meets_the_unseen_crash_target() -> None:
    """The issue's target on unseen crashes, with the validation half as its proxy: in time on
    13 of 15 (here every one of 3) with a median lead of 1.5 s or more."""
    validation = half("validation")
    assert validation["in_time"] == validation["crashes"]
    assert validation["median_lead_s"] is not None and validation["median_lead_s"] >= 1.5
