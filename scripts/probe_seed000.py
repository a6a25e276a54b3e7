"""Seed 000's warnings on the dev clips' tuning or validation half, fast, with why each threat was lost.

    .venv/bin/python scripts/probe_seed000.py --half tuning [--variant improved] [--clip NAME]

A development tool (``replay.stacks.looming.probe``): the tables are ``scripts/eval_seed000.py``'s.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from replay.stacks.looming import splits
from replay.stacks.looming.probe import outcome, probe_clips, summary


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--half", choices=["tuning", "validation", "both"], default="tuning")
    parser.add_argument("--variant", default="improved", help="bundled name or TOML path")
    parser.add_argument("--clip", action="append", help="only clips whose name contains this")
    parser.add_argument("--json", type=Path, help="write the per-frame records here")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    halves = ["tuning", "validation"] if args.half == "both" else [args.half]
    out: dict[str, object] = {}
    for half in halves:
        clips = splits.clips(half)
        if args.clip:
            clips = [c for c in clips if any(k in c.name for k in args.clip)]
        probes = probe_clips(clips, args.variant, splits.label_files(), args.workers)
        print(f"## {half} half, {args.variant}")
        for p in probes:
            top = ", ".join(f"{k} {v}" for k, v in p.losses().most_common(3))
            print(f"{Path(p.clip).name:45s} {outcome(p):40s} lost at: {top}")
        s = summary(probes)
        print(json.dumps(s))
        out[half] = {
            "summary": s,
            "clips": [
                {"clip": Path(p.clip).name, "outcome": outcome(p), "records": [r.__dict__ for r in p.records]}
                for p in probes
            ],
        }
    if args.json:
        args.json.write_text(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
