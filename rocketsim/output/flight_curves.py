"""The curves of ``flight.png``, pulled out of a FlightResult once (no matplotlib here).

Plain arrays per leg and phase, small enough to pickle cheaply to the CLI's plot helper
process, which then needs neither the compiled kernel nor the whole result. What each
quantity is (all read from the stored solution, none recomputed):

* altitude: the state's z, m above the pad (world frame, docs/outputs.md);
* speed: |ground velocity| (``Segment.diagnostics`` column ``D_VEL``), the quantity of
  ``summary.json``'s ``max_speed_mps``;
* acceleration: |F/m| (``D_ACC``, gravity included), the quantity of
  ``max_acceleration_mps2`` (and of each canopy's opening shock);
* axial acceleration: the same acceleration's component along the rocket's axis, positive
  toward the nose (``D_ACC`` · ``D_AXIS``, both world frame): what the ascent panel draws,
  so that thrust reads positive and the coast's deceleration (drag and the weight's
  component along the axis) negative. NaN under canopy, where the point-mass descent has
  no attitude;
* static margin: (x_cp − x_cg) / reference diameter in calibres (``D_LEVER`` over
  ``config.reference_diameter``: the kernel's CP and the time table's CG), over the
  rigid-body flight up to the leg's apogee (powered flight and the coast).

Events are the legs' own (``leg.events``). Burnout, until a flight records it as an event,
is the end of the configuration's time table (:func:`rocketsim.flight.inputs.burn_end_time`),
marked when it falls inside the leg's own flight.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from rocketsim.flight import layout as d
from rocketsim.values.stage_roles import is_lone_stage

if TYPE_CHECKING:
    from rocketsim.flight.fly import FlightResult
    from rocketsim.rocket.configuration import Configuration
    from rocketsim.values.motor import Motor


@dataclass(frozen=True, eq=False)
class PhaseCurve:
    """One flight phase (a segment): time (s), altitude above the pad (m), speed (m/s),
    acceleration magnitude (m/s²) and the signed axial acceleration (m/s², + toward the
    nose; NaN without an attitude) at the stored samples."""

    phase: str
    t: np.ndarray
    altitude_m: np.ndarray
    speed_mps: np.ndarray
    acceleration_mps2: np.ndarray
    axial_acceleration_mps2: np.ndarray | None = None


@dataclass(frozen=True)
class Mark:
    """An event to mark: its kind (an ``EventKind`` value or ``"burnout"``), time (s),
    altitude above the pad (m), and a note (the motor of a burnout)."""

    kind: str
    time_s: float
    altitude_m: float
    note: str = ""


@dataclass(frozen=True, eq=False)
class StageCurves:
    """One leg of the flight: its name, legend label, phases, static margin against time
    (s, calibres; rigid-body flight up to the leg's apogee) and events. ``stack`` is True
    for stages flying joined; ``order`` is the leg's place among the stacks (full stack 0)
    or among the stages (top stage 0), which picks its colour."""

    name: str
    label: str
    phases: tuple[PhaseCurve, ...]
    margin_t: np.ndarray
    margin_cal: np.ndarray
    marks: tuple[Mark, ...]
    apogee_s: float | None
    landing_s: float | None
    stack: bool = False
    order: int = 0
    n_stages: int = 1


@dataclass(frozen=True, eq=False)
class FlightCurves:
    """Everything :func:`flight_figure` draws (plain data, SI)."""

    title: str
    subtitle: str
    staged: bool
    stages: tuple[StageCurves, ...]
    abort: str | None = None
    min_static_margin: float = 1.0


def stage_label(leg_name: str, config_name: str, stack: bool = False, order: int = 0) -> str:
    """Legend label of a leg: ``stages joined`` for the full stack (``… joined`` for a
    smaller one), else the stage's name (with the configuration's, when it differs)."""
    if stack:
        return "stages joined" if order == 0 else f"{leg_name} joined"
    if leg_name == config_name or is_lone_stage(leg_name):
        return config_name
    return f"{config_name} ({leg_name})"


def leg_roles(result: FlightResult) -> dict[str, tuple[bool, int]]:
    """Leg name → (is a stack, order): a stack's place from the full stack
    (``result.stack_names``), a stage's from the top (``result.stage_names``)."""
    roles: dict[str, tuple[bool, int]] = {}
    for leg in result.legs:
        if leg.name in result.stack_names:
            roles[leg.name] = (True, result.stack_names.index(leg.name))
        else:
            roles[leg.name] = (False, result.stage_names.index(leg.name))
    return roles


def _norm(a: np.ndarray) -> np.ndarray:
    return np.sqrt(np.sum(np.asarray(a, dtype=float) ** 2, axis=1))


def _phase(seg) -> PhaseCurve:
    _, diag = seg.diagnostics()
    acc = np.asarray(diag[:, d.D_ACC:d.D_ACC + 3], dtype=float)
    if seg.kind == d.RIGID_BODY:  # rigid body: the rocket's axis (world frame) is known
        axial = np.einsum("ij,ij->i", acc, np.asarray(diag[:, d.D_AXIS:d.D_AXIS + 3], dtype=float))
    else:
        axial = np.full(len(seg.t), np.nan)
    return PhaseCurve(seg.name, np.asarray(seg.t, dtype=float).copy(), np.asarray(seg.y[:, 2], dtype=float).copy(),
                      _norm(diag[:, d.D_VEL:d.D_VEL + 3]), _norm(acc), axial)


def _first_time(leg, kind: str) -> float | None:
    return next((float(e.time_s) for e in leg.events if e.kind.value == kind), None)


def _first_motor(config: Configuration) -> Motor | None:
    """The motor of the configuration's first mount (None without motors): the one a mark
    without a note of its own is labelled with."""
    return config.mounts[0].motor if config.mounts else None


def _burnout(leg, t: np.ndarray, z: np.ndarray) -> Mark | None:
    """The burnout of the leg's motor, when it falls inside the leg's own flight."""
    motor = _first_motor(leg.config)
    if motor is None or not len(t):
        return None
    # Imported here: the plot helper unpickles these curves without the flight's modules.
    from rocketsim.flight.inputs import burn_end_time

    t_b = burn_end_time(leg.config)
    if not (t[0] <= t_b <= t[-1]):
        return None
    return Mark("burnout", t_b, float(np.interp(t_b, t, z)), motor.code)


def _stage(leg, stack: bool = False, order: int = 0, n_stages: int = 1) -> StageCurves:
    phases = tuple(_phase(seg) for seg in leg.segments if len(seg.t))
    apogee = _first_time(leg, "apogee")
    margin_t, margin = [], []
    for seg, curve in zip((s for s in leg.segments if len(s.t)), phases):
        if seg.kind != d.RIGID_BODY:
            continue
        _, diag = seg.diagnostics()
        keep = curve.t <= apogee + 1e-9 if apogee is not None else np.ones(len(curve.t), dtype=bool)
        margin_t.append(curve.t[keep])
        margin.append(np.asarray(diag[keep, d.D_LEVER], dtype=float) / leg.config.reference_diameter)
    motor = _first_motor(leg.config)
    code = motor.code if motor is not None else ""
    marks = [Mark(e.kind.value, float(e.time_s), float(e.position[2]),
                  e.note or (code if e.kind.value == "burnout" else ""))
             for e in leg.events]
    if not any(m.kind == "burnout" for m in marks) and phases:
        t = np.concatenate([p.t for p in phases])
        z = np.concatenate([p.altitude_m for p in phases])
        burnout = _burnout(leg, t, z)
        if burnout is not None:
            marks.append(burnout)
    marks.sort(key=lambda m: m.time_s)
    return StageCurves(leg.name, stage_label(leg.name, leg.config.name, stack, order), phases,
                       np.concatenate(margin_t) if margin_t else np.zeros(0),
                       np.concatenate(margin) if margin else np.zeros(0),
                       tuple(marks), apogee, _first_time(leg, "ground"), stack, order, n_stages)


def flight_curves(result, min_static_margin: float = 1.0) -> FlightCurves:
    """The curves and events of a :class:`~rocketsim.flight.fly.FlightResult` (every leg,
    in order; legs that never flew are left out). ``min_static_margin`` (calibres) is the
    mission's ``[safety]`` threshold, marked on the margin panel."""
    subtitle = f"rail {result.declination_deg:.1f}° from vertical toward {result.bearing_deg:05.1f}°"
    if result.ballistic_failure:
        subtitle += " · ballistic failure (no canopy)"
    roles = leg_roles(result)
    n_stages = sum(1 for stack, _ in roles.values() if not stack)
    stages = tuple(_stage(leg, *roles[leg.name], n_stages) for leg in result.legs if leg.segments)
    return FlightCurves(result.mission_name, subtitle, bool(result.is_staged), stages, result.abort,
                        float(min_static_margin))
