"""A flying configuration and its derived tables (manual §1.2.2, INTAB1–3 and LengthAndArea).

A :class:`Configuration` is everything the flight kernel needs about one rigid body that
flies: its parts, its motors (each with the flight time it lights, or not at all in this
configuration), the time table (INTAB1), its aerodynamic model (the one the mission
chose, wrapped in its overrides: :mod:`rocketsim.aero.models`), reference length and area,
and its recovery. Each is a pure function of the stage data; :func:`build_configuration`
is the only place they are put together, and :meth:`Configuration.with_motors` re-times
the motors of a built one (a separation whose time is only known in flight) without
rebuilding its aerodynamics. A mission's configurations (one stage, or every stack and
stage) are derived in :mod:`rocketsim.rocket.staging`.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np

from rocketsim.aero.buildup.body_calc import Nozzle, nozzles_from_mounts
from rocketsim.aero.models import configured_model
from rocketsim.aero.overrides import OverriddenAero
from rocketsim.values.mission import AeroOverrides, MassOverrides, Recovery
from rocketsim.body import geometry
from rocketsim.body.mass import MassProperties, airframe_mass_properties
from rocketsim.values.mission import DEFAULT_FINISH_M
from rocketsim.values.motor import MotorMount
from rocketsim.values.parts import Parachute, Part, RecoveryDevice, Streamer
from rocketsim.body.timetable import LitMotor, TimeTable, merged_time_table, motor_instances


@dataclass(frozen=True, eq=False)
class Configuration:
    """One rigid body in flight with its derived tables (SI units, positions from the
    front of this configuration's own nose tip frame as given by its parts)."""

    name: str
    parts: tuple[Part, ...]
    motors: tuple[LitMotor, ...]
    airframe: MassProperties
    timetable: TimeTable
    #: The aerodynamics: the mission's model wrapped in its overrides (rocketsim.aero).
    aero_model: OverriddenAero
    reference_area: float
    reference_diameter: float
    length: float
    recovery: Recovery
    finish: float = DEFAULT_FINISH_M

    @property
    def ignition_time(self) -> float:
        """Flight time (s) of the time table's first row (its earliest motor ignition)."""
        return self.timetable.start_s

    @property
    def mounts(self) -> tuple[MotorMount, ...]:
        """The distinct motor mounts, in order (a cluster is one mount)."""
        out: list[MotorMount] = []
        for m in self.motors:
            if not any(m.mount is o for o in out):
                out.append(m.mount)
        return tuple(out)

    @property
    def parachutes(self) -> tuple[Parachute, ...]:
        """The configuration's canopies (drogue first)."""
        chutes = [q for q in self.parts if isinstance(q, Parachute)]
        return tuple(sorted(chutes, key=lambda c: 0 if c.role == "drogue" else 1))

    @property
    def recovery_devices(self) -> tuple[RecoveryDevice, ...]:
        """Parachutes and streamers, in the order listed."""
        return tuple(q for q in self.parts if isinstance(q, (Parachute, Streamer)))

    def with_motors(self, motors: tuple[LitMotor, ...] | list[LitMotor]) -> "Configuration":
        """The same configuration with its motors re-timed (a new time table, the same
        aerodynamics); ``self`` when nothing changes."""
        motors = tuple(motors)
        if motors == self.motors:
            return self
        return replace(self, motors=motors, timetable=merged_time_table(self.airframe, list(motors)))

    @property
    def liftoff_mass(self) -> float:
        """Mass at the first row of the time table, kg."""
        return float(self.timetable.mass_kg[0])

    @property
    def burnout_mass(self) -> float:
        """Mass at the last row of the time table, kg."""
        return float(self.timetable.mass_kg[-1])

    @functools.cached_property
    def kernel_timetable(self) -> np.ndarray:
        """The time table as the compiled kernel reads it (INTAB1, (n, 13)), built once per
        configuration; the aerodynamic arrays are the model's (``aero_model.kernel``)."""
        return self.timetable.as_matrix()

    @property
    def cna(self) -> float:
        """CNα (1/rad) at Mach 0, overrides applied (reports, the static-margin checks)."""
        return self.aero_model.cna(0.0)

    @property
    def xcp(self) -> float:
        """The CP (m from the nose tip) at Mach 0, overrides applied."""
        return self.aero_model.xcp(0.0)

    def static_margin(self, cg: float, mach: float = 0.0) -> float:
        """(Xcp − CG) / reference diameter, in calibres (the build-up's CP at ``mach``);
        NaN for a configuration without a body."""
        if self.reference_diameter <= 0.0:
            return float("nan")
        return (self.cp_at(mach) - cg) / self.reference_diameter

    def cp_at(self, mach: float) -> float:
        """The CP in m from the nose tip at ``mach``: the build-up's Xcp(M) unless an
        ``xcp`` override (or the DATCOM model's Barrowman CP) fixes it."""
        return self.aero_model.xcp(mach)


def _side_nozzles(mounts: tuple[MotorMount, ...], parts: tuple[Part, ...], count: int,
                  radial: float) -> tuple[Nozzle, ...]:
    """The nozzles in one base of a set of ``count`` side bodies of ``parts`` whose axes lie
    ``radial`` m from the rocket's: the burning mounts on those axes (within the body's
    radius of them), each body holding its share of the mount's motors, on its own axis."""
    reach = 0.5 * geometry.max_diameter(parts)
    on_axis = tuple(m for m in mounts if abs(m.radial_position - radial) <= reach)
    return _one_body_share(nozzles_from_mounts(on_axis), count)


def _one_body_share(nozzles: tuple[Nozzle, ...], count: int) -> tuple[Nozzle, ...]:
    """``nozzles`` shared among ``count`` like bodies, as one of them sees them in its base:
    its share of each (at least one), on its own axis."""
    return tuple(replace(n, count=max(1, round(n.count / count)), radial_m=0.0) for n in nozzles)


def _base_nozzles(mounts: tuple[MotorMount, ...], aero_count: int) -> tuple[Nozzle, ...]:
    """The nozzles of the burning ``mounts`` as the body's base sees them. The build-up
    counts only those whose axis lies within the base (a pod's motor fills the pod's base,
    not the core's). A set of ``aero_count`` side boosters flying on alone is built as one
    booster on its own axis (its coefficients × ``aero_count``), while its mounts keep
    their places beside the rocket's axis: each booster's base holds its share of them."""
    nozzles = nozzles_from_mounts(mounts)
    return nozzles if aero_count == 1 else _one_body_share(nozzles, aero_count)


def build_configuration(
    name: str,
    parts: tuple[Part, ...],
    motors: MotorMount | None | tuple[LitMotor, ...] | list[LitMotor],
    aero: AeroOverrides,
    overrides: MassOverrides | None,
    recovery: Recovery,
    ignition_time: float = 0.0,
    finish: float = DEFAULT_FINISH_M,
    side_boosters: tuple[tuple[tuple[Part, ...], int, float, float], ...] = (),
    aero_count: int = 1,
) -> Configuration:
    """Derive every table of one configuration from its parts (pure).

    ``motors`` is one mount lit at ``ignition_time`` (s of flight time), None, or the
    configuration's motors with their own ignition times (:class:`LitMotor`).
    ``side_boosters`` are (one booster's parts, count, finish, radial position m) beside
    the body, whose aerodynamics the build-up adds (:mod:`rocketsim.aero.buildup.side_bodies`;
    their mass is in ``overrides``), each base with the jets of the burning motors on its
    axis; ``aero_count`` multiplies the coefficients (a set of side
    boosters flying on together after it separates).
    """
    if motors is None:
        lit: tuple[LitMotor, ...] = ()
    elif isinstance(motors, MotorMount):
        lit = tuple(motor_instances(motors, ignition_time))
    else:
        lit = tuple(motors)
    airframe = airframe_mass_properties(parts, overrides)
    table = merged_time_table(airframe, list(lit))
    # one nozzle entry per mount (a cluster's motors share one mount; a re-referenced
    # stage's copies are equal mounts)
    mounts = {(id(m.mount.motor), m.mount.position, m.mount.radial_position): m.mount
              for m in lit if np.isfinite(m.ignition_s)}
    burning = tuple(mounts.values())
    # each side body's base holds the jets of the motors on its axis, the core's its own
    side = tuple((body, count, body_finish, _side_nozzles(burning, body, count, radial))
                 for body, count, body_finish, radial in side_boosters)
    model = configured_model(aero, tuple(parts), finish, _base_nozzles(burning, aero_count), side, aero_count)
    return Configuration(
        name=name,
        parts=tuple(parts),
        motors=lit,
        airframe=airframe,
        timetable=table,
        aero_model=model,
        reference_area=geometry.reference_area(parts),
        reference_diameter=geometry.max_diameter(parts),
        length=geometry.total_length(parts),
        recovery=recovery,
        finish=finish,
    )

