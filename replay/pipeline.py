"""A variant's stages composed into a pipeline: each stage reads the frame and earlier results.

Which stages exist and what each consumes belongs to the variant's stack (``replay/stacks/``);
this module only checks the variant against its stack's table and runs the stages in order.
"""

from __future__ import annotations

from typing import Any

from replay.errors import InputError
from replay.frames import Frame
from replay.stacks import KNOWN_STACKS, get_stack
from replay.stacks.base import FrameContext, Stack, StageDef, StageRunner
from replay.variants import Variant, build_params
from stages.camera import CameraModel

__all__ = ["FrameContext", "Pipeline", "StageDef", "StageRunner", "stack_of"]


def stack_of(variant: Variant) -> Stack:
    try:
        return get_stack(variant.stack)
    except KeyError:
        raise InputError(
            variant.source, f"unknown stack {variant.stack!r}; known: {', '.join(KNOWN_STACKS)}"
        ) from None


class Pipeline:
    """The stages of one variant, each with its own state; built and checked before any frame."""

    def __init__(self, variant: Variant, camera: CameraModel | None = None) -> None:
        self.variant = variant
        self.stack = stack_of(variant)
        self.stages: list[tuple[str, StageRunner]] = []
        self._params: dict[str, Any] = {}
        self._camera = camera
        table = self.stack.stages
        for stage, values in variant.stages:
            if stage not in table:
                raise InputError(
                    variant.source,
                    f"unknown stage [{stage}] for stack {self.stack.name!r}; known: {', '.join(table)}",
                )
            definition = table[stage]
            needed = definition.requires + (
                definition.requires_when(values) if definition.requires_when else ()
            )
            missing = [r for r in needed if r not in self._params]
            if missing:
                raise InputError(variant.source, f"[{stage}] needs [{'], ['.join(missing)}] before it")
            params = build_params(definition.params_type, values, variant.source, stage)
            try:
                runner = definition.build(
                    params, {**self._params, "_camera": camera, "_source": variant.source}
                )
            except (ValueError, TypeError, KeyError, ZeroDivisionError, OverflowError) as exc:
                # A combination the dataclass alone cannot judge (with the camera, or an earlier stage).
                raise InputError(variant.source, f"[{stage}] {type(exc).__name__}: {exc}") from None
            self._params[stage] = params
            self.stages.append((stage, runner))

    @property
    def stage_names(self) -> list[str]:
        return [name for name, _ in self.stages]

    def process(self, frame: Frame) -> dict[str, Any]:
        """Run every stage on one frame; returns {stage name: typed result} in pipeline order."""
        ctx = FrameContext(frame, self._camera)
        for stage, run in self.stages:
            ctx.results[stage] = run(ctx)
        return ctx.results
