"""Seed 000 on the dev clips' two halves, apart, and why each miss, late, early or false alarm happened.

    .venv/bin/python scripts/eval_seed000.py            # ~20 min on 2 cores; needs ../shared/data/dev-only

Writes ``docs/results/seed000.md`` / ``.json`` (per clip and per half, both variants) and
``docs/results/seed000_failures.md`` (the failure analysis: for every clip not in time or not
silent, the test the closest threat failed in the scoring window, frame by frame counted), and
the README's summary between ``<!-- seed000:begin -->`` and ``<!-- seed000:end -->``.

The runs are ``replay.stacks.looming.probe``'s: the same ``Pipeline`` and variant files as
``replay run``, with no logging, scored by the same ``replay.scoring`` functions as ``replay eval``
(so the counts are ``replay eval``'s; the split is ``replay.stacks.looming.splits``).
"""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

from replay.stacks.looming import splits
from replay.stacks.looming.probe import ClipProbe, outcome, probe_clips, summary

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "docs" / "results"
VARIANTS = ("original", "improved", "improved_ttc")
# What each failed test means to a user (stages/looming/warning.py FAILED_TESTS).
MEANING = {
    "none": "no target at all (nothing detected or segmented)",
    "unseen": "its track lost the target this frame",
    "gate": "not standing on the road below the horizon",
    "fused": "a foreground box under a detected vehicle (judged with it)",
    "no reading": "no TTC cue yet (a track too short for a fit or a scale reading)",
    "path": "outside the ego corridor",
    "too wide": "a detector box wider than half the image",
    "slow": "its TTC over the 2.4 s threshold",
    "uncertain": (
        "TTC maybe under 2.4 s, not with 0.9 confidence (short track, cues disagree, impact point unsure)"
    ),
    "ttc": "dangerous, counting towards the warning (or held)",
    "young": "tracked too briefly",
    "trend": "width growth not significant",
    "closing": "bottom not closing",
    "descent": "bottom not coming down",
    "clipped": "box cut by the image side",
    "no rule": "no rule judges it",
    "network": "network rule dangerous",
    "motion": "motion rule dangerous",
    "scale": "scale rule dangerous",
}


def _row(name: str, s: dict[str, object]) -> str:
    lead = f"{s['median_lead_s']:.2f} s" if s["median_lead_s"] is not None else "-"
    return (
        f"| {name} | {s['in_time']} / {s['crashes']} | {s['late']} | {s['early']} | {s['missed']} | {lead} "
        f"| {s['safe_silent']} / {s['safe']} |"
    )


HEADER = (
    "| | crashes in time | of which late (< 2 s) | with early alarms | missed | median lead "
    "| safe drives silent |\n|---|---|---|---|---|---|---|"
)


def _failure_rows(probes: list[ClipProbe]) -> list[str]:
    rows = []
    for p in probes:
        s = p.score
        assert s is not None
        fine = (s.collision_frame is not None and s.in_time and not s.late and not s.early_frames) or (
            s.collision_frame is None and not s.false_alarms
        )
        if fine:
            continue
        losses = p.losses()
        window = max(sum(losses.values()), 1)
        top = "; ".join(f"{k} {100 * v // window} %" for k, v in losses.most_common(3))
        main = losses.most_common(1)[0][0] if losses else "none"
        rows.append(f"| {Path(p.clip).name} | {outcome(p)} | {top} | {MEANING.get(main, main)} |")
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    if not splits.available():
        print(f"eval_seed000: the dev-only clips are not in {splits.dev_root()}")
        return 2
    results: dict[str, dict[str, object]] = {}
    tables = []
    failures = []
    for variant in VARIANTS:
        for half in ("tuning", "validation"):
            probes = probe_clips(splits.clips(half), variant, splits.label_files(), args.workers)
            s = summary(probes)
            results.setdefault(variant, {})[half] = {
                "summary": s,
                "clips": {Path(p.clip).name: outcome(p) for p in probes},
            }
            print(f"{variant} {half}: {json.dumps(s)}", flush=True)
            failures.append((variant, half, _failure_rows(probes)))
    for half in ("tuning", "validation"):
        rows = "\n".join(_row(v, results[v][half]["summary"]) for v in VARIANTS)  # type: ignore[index]
        tables.append(f"**{half.capitalize()} half** ({len(splits.HALVES[half])} clips)\n\n{HEADER}\n{rows}")
    clips_md = ["| clip | half | " + " | ".join(VARIANTS) + " |", "|---|---|" + "---|" * len(VARIANTS)]
    for half in ("tuning", "validation"):
        for path in splits.clips(half):
            cells = [results[v][half]["clips"][path.name] for v in VARIANTS]  # type: ignore[index]
            clips_md.append(f"| {path.name} | {half} | " + " | ".join(cells) + " |")
    summary_md = "\n\n".join(tables)
    command = "`.venv/bin/python scripts/eval_seed000.py`"
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "seed000.json").write_text(json.dumps(results, indent=2) + "\n")
    (RESULTS / "seed000.md").write_text(
        "# Seed 000 on the real dev clips, by half\n\n"
        f'Generated by {command}; the split is `replay/stacks/looming/splits.py`. "In time" is a first '
        "alarm from 3.5 s before to 1 s after the labelled collision; late is under 2 s of lead.\n\n"
        f"{summary_md}\n\n## Per clip\n\n" + "\n".join(clips_md) + "\n"
    )
    lines = [
        "# Seed 000: why each clip was missed, late, early or falsely alarmed\n",
        f"Generated by {command}. For every frame of the scoring window (3.5 s before the collision to 1 s "
        "after; the whole drive for a safe one) on which the variant did not warn, the target that got "
        "furthest through the warning's tests, and the test it failed there (`stages/looming/warning.py` "
        "`FAILED_TESTS`). The share is of those frames.\n",
    ]
    for variant, half, rows in failures:
        lines.append(f"\n## {variant}, {half} half\n")
        if not rows:
            lines.append("Every crash in time with 2 s or more of lead, every safe drive silent.\n")
            continue
        lines.append("| clip | outcome | the closest threat failed at | what that means |\n|---|---|---|---|")
        lines.extend(rows)
    (RESULTS / "seed000_failures.md").write_text("\n".join(lines) + "\n")
    readme = ROOT / "README.md"
    text = readme.read_text()
    block = (
        "<!-- seed000:begin -->\n"
        f"Seed 000 on the real dev clips ({command}; per clip in `docs/results/seed000.md`, the failure "
        "analysis in `docs/results/seed000_failures.md`):\n\n"
        f"{summary_md}\n<!-- seed000:end -->"
    )
    if "<!-- seed000:begin -->" in text:
        text = re.sub(r"<!-- seed000:begin -->.*?<!-- seed000:end -->", lambda _: block, text, flags=re.S)
        readme.write_text(text)
    else:
        print("README has no seed000 markers; the summary is in docs/results/seed000.md")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
