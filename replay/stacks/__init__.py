"""The stacks, one package per paper; looked up by the ``stack`` key of a variant file.

Importing a stack registers its drawing on ``replay.rerun_log.log_result``; stacks are imported on
first use so that no stack imports another.
"""

from __future__ import annotations

import importlib

from replay.stacks.base import Stack

# stack name -> the paper it implements (the package replay.stacks.<name> defines STACK)
KNOWN_STACKS: dict[str, str] = {
    "looming": "seed 000: improved Drosophila visual neural network (LGMD) collision warning",
    "blindspot": "seed 001: rear-view blind-spot detection and lane-change assist (Lee & Park 2025)",
    "cascade": "seed 002: Viola-Jones vehicle detection by active learning, LK tracking (Narayanan 2013)",
}
DEFAULT_STACK = "looming"


def get_stack(name: str) -> Stack:
    """The stack ``name``; raises KeyError for an unknown name."""
    if name not in KNOWN_STACKS:
        raise KeyError(name)
    return importlib.import_module(f"replay.stacks.{name}").STACK
