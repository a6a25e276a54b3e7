"""Configuration values checked against the dataclass they fill, before any frame is read.

Every stage's parameters and the camera model are frozen dataclasses with type hints; a TOML
table is checked against them here so that a mistake is one line naming the file, the table,
the key and what is wrong, and never a TypeError at frame 500:

- an unknown key, with the closest known name suggested (``sigma_a`` -> ``sigma_A``);
- a value of the wrong type (a string for a number, a float for a count, a list for a number);
- NaN (TOML has ``nan``); ``inf`` is allowed, as a threshold switched off (``sigma_h = inf`` in
  the original variant keeps every motion vector); where it makes no sense (a focal length) the
  dataclass refuses it;
- a negative scalar: every scalar numeric parameter of the three papers is a size, a count, a time, a
  rate, a weight or a threshold on a non-negative quantity (checked on all of them: none has a
  negative default), so a negative value is a typo. Ranges narrower than that (a scale factor
  above 1, an odd kernel) are each dataclass's own ``__post_init__`` check.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import types
import typing
from typing import Any, Literal, Union, get_args, get_origin

# Fields that may be negative (signed quantities), by dataclass name and field.
SIGNED_FIELDS = {"CameraModel": {"pitch_rad", "cx", "cy"}}


def closest(name: str, known: list[str]) -> str:
    """``; did you mean X?`` for the nearest known name, or nothing."""
    lowered = {k.lower(): k for k in known}
    match = difflib.get_close_matches(name.lower(), list(lowered), n=1, cutoff=0.6)
    return f" (did you mean {lowered[match[0]]!r}?)" if match else ""


def _describe(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def type_problem(hint: Any, value: Any) -> str | None:
    """Why ``value`` does not fit the type hint ``hint``, or None."""
    origin = get_origin(hint)
    if origin in (Union, types.UnionType):
        problems = [type_problem(option, value) for option in get_args(hint)]
        return None if any(p is None for p in problems) else next(p for p in problems if p)
    if hint is type(None):
        return None if value is None else "expected nothing"
    if origin is Literal:
        choices = get_args(hint)
        return None if value in choices else f"expected one of {', '.join(map(repr, choices))}"
    if hint is bool:
        return None if isinstance(value, bool) else "expected true or false"
    if hint is int:
        return None if isinstance(value, int) and not isinstance(value, bool) else "expected a whole number"
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return "expected a number"
        # +inf is a threshold switched off (``sigma_h = inf``: keep every vector); NaN is no value.
        return "expected a number, got nan" if math.isnan(value) else None
    if hint is str:
        return None if isinstance(value, str) else "expected a string"
    if origin in (tuple, list):
        if not isinstance(value, (list, tuple)):
            return "expected a list"
        args = get_args(hint)
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(value) != len(args):
                return f"expected a list of {len(args)}"
            pairs = list(zip(args, value, strict=True))
        else:
            item = args[0] if args else Any
            pairs = [(item, v) for v in value]
        for item_hint, item in pairs:
            problem = type_problem(item_hint, item)
            if problem is not None:
                return f"{problem} in the list"
        return None
    return None  # Any and types we do not model: the dataclass checks them


def _negative(value: Any) -> bool:
    """A negative scalar. Lists are left alone: they hold signed weights and coefficients (the
    weather classifier's matrices, lens distortion)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and value < 0


def check_fields(cls: type, values: dict[str, Any], where: str = "") -> str | None:
    """The first problem of ``values`` as keyword arguments of dataclass ``cls``, or None.
    ``where`` prefixes the message (e.g. ``[foreground] ``)."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    known = sorted(fields)
    for key in values:
        if key not in fields:
            return f"{where}unknown key {key!r}{closest(key, known)}; known: {', '.join(known)}"
    missing = [
        name
        for name, f in fields.items()
        if name not in values
        and f.default is dataclasses.MISSING
        and f.default_factory is dataclasses.MISSING
    ]
    if missing:
        return f"{where}missing key(s) {', '.join(missing)}"
    hints = typing.get_type_hints(cls)
    signed = SIGNED_FIELDS.get(cls.__name__, set())
    for key, value in values.items():
        problem = type_problem(hints[key], value)
        if problem is not None:
            return f"{where}{key} = {_describe(value)}: {problem}"
        if key not in signed and _negative(value):
            return f"{where}{key} = {_describe(value)}: must not be negative"
    return None
