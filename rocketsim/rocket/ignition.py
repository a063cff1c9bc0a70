"""When each motor lights and each stage separates (docs/mission.md, ``[[stages]]``), as flight times.

Stages are indexed from the top (0) to the bottom (N − 1); stage k (k ≥ 1) separates from
the stack of stages 0 … k − 1 above it. A motor's ignition event refers to the stage below
its own (``burnout``, ``separation``) or, in the bottom stage, to that stage's motors lit
at launch (an air-start on ``burnout``). A separation on ``burnout`` or ``time`` is known
before flight; one on ``altitude`` only in flight. ``separations`` maps a stage index to
the flight time its separation happened (or is planned); an ignition that depends on a
separation not in it is ``inf`` (not lit yet).

``unlit`` names motors that fail to light (Monte Carlo air-start failures) as
(stage, mount, motor-of-the-cluster) triples; they never light, and a ``burnout`` that
refers to them is the burnout of the others.
"""

from __future__ import annotations

import math
from collections.abc import Collection
from dataclasses import replace

from rocketsim.values.mission import Mission
from rocketsim.values.motor import MotorMount
from rocketsim.body.timetable import LitMotor

INF = math.inf

#: (stage index, mount index, index within the mount's cluster).
MotorKey = tuple[int, int, int]


def _burnout(times: list[tuple[MotorMount, float]]) -> float:
    """Flight time at which the last of these lit motors burns out (inf if none is lit)."""
    ends = [t + mount.motor.burn_time_s for mount, t in times if math.isfinite(t)]
    return max(ends) if ends else INF


class _Resolver:
    """Memoised ignition times of one mission for one set of separation times."""

    def __init__(self, mission: Mission, separations: dict[int, float], unlit: Collection[MotorKey]):
        self.stages = mission.stages
        self.separations = separations
        self.unlit = frozenset(unlit)
        self._memo: dict[tuple[int, int], float] = {}
        self._busy: set[tuple[int, int]] = set()

    def ignition(self, k: int, i: int) -> float:
        key = (k, i)
        if key in self._memo:
            return self._memo[key]
        if key in self._busy:  # a cycle (the loader refuses these; be safe here)
            return INF
        self._busy.add(key)
        mount = self.stages[k].motors[i]
        event, delay = mount.ignition.event, mount.ignition.delay
        if event in ("launch", "time"):
            t = delay
        elif event == "separation":
            t = self.separations.get(k + 1, INF) + delay
        else:  # burnout of the stage below, or of this (bottom) stage's launch motors
            t = self.stage_burnout(k + 1) if k + 1 < len(self.stages) else self._launch_burnout(k)
            t += delay
        self._busy.discard(key)
        self._memo[key] = t
        return t

    def lit(self, k: int, i: int, c: int) -> float:
        """Ignition of motor c of mount i of stage k; inf for a motor that fails to light."""
        return INF if (k, i, c) in self.unlit else self.ignition(k, i)

    def _times(self, k: int, keep=lambda mount: True) -> list[tuple[MotorMount, float]]:
        out = []
        for i, mount in enumerate(self.stages[k].motors):
            if keep(mount):
                out += [(mount, self.lit(k, i, c)) for c in range(mount.count)]
        return out

    def stage_burnout(self, k: int) -> float:
        """When the last lit motor of stage k burns out (inf: none lit, or not known yet)."""
        return _burnout(self._times(k))

    def _launch_burnout(self, k: int) -> float:
        return _burnout(self._times(k, keep=lambda mount: mount.ignition.event != "burnout"))


def motor_ignitions(mission: Mission, separations: dict[int, float], stages: range | list[int],
                    unlit: Collection[MotorKey] = ()) -> list[tuple[MotorKey, MotorMount, float]]:
    """Every individual motor of the given stages with its ignition flight time."""
    r = _Resolver(mission, separations, unlit)
    return [((k, i, c), mount, r.lit(k, i, c)) for k in stages
            for i, mount in enumerate(mission.stages[k].motors) for c in range(mount.count)]


def stage_burnout(mission: Mission, separations: dict[int, float], k: int, unlit: Collection[MotorKey] = ()) -> float:
    """Flight time at which stage k's last lit motor burns out (inf if none lights)."""
    return _Resolver(mission, separations, unlit).stage_burnout(k)


def planned_separation(mission: Mission, separations: dict[int, float], k: int,
                       unlit: Collection[MotorKey] = ()) -> float | None:
    """The flight time of stage k's separation when it is known before flight
    (``time``, ``burnout``), else None (``altitude``, or a burnout that never comes)."""
    sep = mission.stages[k].separation
    if sep is None:
        return None
    if sep.event == "time":
        return float(sep.time) + sep.delay
    if sep.event == "burnout":
        t = stage_burnout(mission, separations, k, unlit)
        return t + sep.delay if math.isfinite(t) else None
    return None


def separation_plan(mission: Mission, unlit: Collection[MotorKey] = ()) -> dict[int, float]:
    """The separations known before flight, bottom stage first, each computed with the
    ones below it (a stage above may light on a lower stage's separation)."""
    plan: dict[int, float] = {}
    for k in range(len(mission.stages) - 1, 0, -1):
        t = planned_separation(mission, plan, k, unlit)
        if t is None:
            break  # the stages above depend on a separation known only in flight
        plan[k] = t
    return plan


def lit_motors(mission: Mission, separations: dict[int, float], stages: range | list[int],
               unlit: Collection[MotorKey] = (), offsets: dict[int, float] | None = None,
               thrust: dict[MotorKey, float] | None = None) -> list[LitMotor]:
    """The motors of ``stages`` as :class:`LitMotor` (angle in the cluster, ignition time).

    ``offsets`` shifts each stage's motor positions (m) when its configuration is
    re-referenced to its own front (a separated lower stage); ``thrust`` multiplies single
    motors' thrust (Monte Carlo, on top of the kernel's own thrust multiplier).
    """
    out: list[LitMotor] = []
    for key, mount, t in motor_ignitions(mission, separations, stages, unlit):
        k, _, c = key
        dx = (offsets or {}).get(k, 0.0)
        placed = replace(mount, position=mount.position - dx) if dx else mount
        out.append(LitMotor(placed, 2.0 * math.pi * c / mount.count, t, (thrust or {}).get(key, 1.0)))
    return out
