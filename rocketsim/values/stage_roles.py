"""What the stages, stacks and legs of a flight are called, and which part each plays.

The toolbox's names are decided here, once: a single-stage rocket's leg is ``main``; an
unnamed two-stage rocket's stages are ``upper`` and ``booster`` and the two flying joined
are ``combined`` (manual §3.2). Otherwise a stage keeps the name its mission gives it
(``stage1``, ``stage2``, … when unnamed) and a stack is its stages' names joined with ``+``
(``sustainer+booster``). These names are an output interface (summary.json's legs,
runs.csv's columns, file names; docs/outputs.md), so they never change.

Readers — reports, figures, importers — ask :func:`toolbox_role` what a name stands for
instead of comparing it with string literals.
"""

from __future__ import annotations

from collections.abc import Sequence
from enum import Enum


class ToolboxRole(Enum):
    """The parts the toolbox gives names of their own; the value is that name."""

    #: The one stage of a single-stage rocket, and its leg.
    LONE_STAGE = "main"
    #: The upper stage of an unnamed two-stage rocket.
    UPPER = "upper"
    #: The bottom stage of an unnamed two-stage rocket.
    BOOSTER = "booster"
    #: An unnamed two-stage rocket's stages flying joined (its only stack).
    JOINED = "combined"


_BY_NAME = {role.value: role for role in ToolboxRole}


def toolbox_role(name: str | None) -> ToolboxRole | None:
    """The toolbox role a stage, stack or leg name stands for; None for a name of the
    mission's own (a named stage, a ``+``-joined stack)."""
    return _BY_NAME.get(name) if isinstance(name, str) else None


def is_lone_stage(name: str | None) -> bool:
    """True for the leg (or stage) name of a single-stage rocket."""
    return toolbox_role(name) is ToolboxRole.LONE_STAGE


def unnamed_stage_names(count: int) -> list[str]:
    """The names of ``count`` stages a mission leaves unnamed, top first: ``main`` for one
    (a ``[rocket]``), ``upper`` and ``booster`` for two, ``stage1``, ``stage2``, … else."""
    if count == 1:
        return [ToolboxRole.LONE_STAGE.value]
    if count == 2:
        return [ToolboxRole.UPPER.value, ToolboxRole.BOOSTER.value]
    return [numbered_stage_name(i) for i in range(count)]


def numbered_stage_name(index: int) -> str:
    """The name of an unnamed stage at ``index`` (0 = top) among named ones: ``stage1``, …"""
    return f"stage{index + 1}"


def stack_name(stage_names: Sequence[str], k: int, unnamed: bool) -> str:
    """The name of the stack of stages 0 … k (k ≥ 1) of a rocket whose stages, top first,
    are ``stage_names`` (``unnamed``: the mission named none of them)."""
    if unnamed and len(stage_names) == 2 and k == 1:
        return ToolboxRole.JOINED.value
    return "+".join(stage_names[: k + 1])


def leg_names(stage_names: Sequence[str]) -> tuple[str, ...]:
    """The name of each stage's own leg, top first: a single stage's is ``main`` whatever
    the stage is called (side bodies folded into one stage keep their stage's name for its
    configuration, while the leg keeps the toolbox's); each of several stages' is the
    stage's name."""
    if len(stage_names) == 1:
        return (ToolboxRole.LONE_STAGE.value,)
    return tuple(stage_names)
