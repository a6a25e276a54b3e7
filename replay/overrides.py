"""``--set STAGE.PARAM=VALUE`` and ``--set VARIANT:STAGE.PARAM=VALUE``: parameters changed for one
run without editing a file. The value is read as TOML (``0.6``, ``true``, ``"raw"``, ``[1, 2]``; a
bare word is a string). The changed variant is checked like a file and recorded in the run's
manifest as it ran, so the .rrd says which value produced it."""

from __future__ import annotations

import dataclasses
import re
import sys
from typing import Any

from replay.errors import InputError
from replay.variants import Variant

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

_SETTING = re.compile(
    r"^(?:(?P<variant>[A-Za-z0-9_-]+):)?(?P<stage>[A-Za-z0-9_]+)\.(?P<param>[A-Za-z0-9_]+)=(?P<value>.+)$"
)


@dataclasses.dataclass(frozen=True)
class Setting:
    variant: str | None  # None: every variant that has the stage
    stage: str
    param: str
    value: Any
    text: str


def parse_setting(text: str) -> Setting:
    match = _SETTING.match(text.strip())
    if match is None:
        raise InputError("--set", f"expected [VARIANT:]STAGE.PARAM=VALUE, got {text!r}")
    raw = match["value"].strip()
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw  # a bare word: a string (a mode name, a model path)
    return Setting(match["variant"], match["stage"], match["param"], value, text.strip())


def apply_settings(variants: list[Variant], settings: list[Setting]) -> list[Variant]:
    """The variants with each setting applied; a setting that applies to none is an error."""
    out = list(variants)
    for setting in settings:
        applied = False
        for i, variant in enumerate(out):
            if setting.variant is not None and variant.name != setting.variant:
                continue
            stages = dict(variant.stages)
            if setting.stage not in stages:
                if setting.variant is not None:
                    raise InputError(
                        variant.source,
                        f"--set {setting.text}: variant {variant.name!r} has no [{setting.stage}] stage",
                    )
                continue
            new = [
                (s, {**v, setting.param: setting.value} if s == setting.stage else v)
                for s, v in variant.stages
            ]
            out[i] = dataclasses.replace(variant, stages=tuple(new))
            applied = True
        if not applied:
            names = ", ".join(v.name for v in variants)
            raise InputError("--set", f"{setting.text}: no variant ({names}) has that stage or name")
    return out
