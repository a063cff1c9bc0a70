"""A flying configuration and its derived tables (manual §1.2.2, INTAB1–3 and LengthAndArea).

A :class:`Configuration` is everything the flight kernel needs about one rigid body that
flies: its parts, its motors (each with the flight time it lights, or not at all in this
configuration), the time table (INTAB1), the drag table (INTAB2), Barrowman CNa/Xcp
(INTAB3), reference length and area, and its recovery. Each is a pure function of the
stage data; :func:`build_configuration` is the only place they are put together, and
:meth:`Configuration.with_motors` re-times the motors of a built one (a separation whose
time is only known in flight) without rebuilding its aerodynamics. A mission's
configurations (one stage, or every stack and stage) are derived in
:mod:`rocketsim.rocket.staging`.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np

from rocketsim.aero.barrowman import BarrowmanResult, barrowman
from rocketsim.aero.buildup.tables import AeroTables
from rocketsim.aero.datcom import DragTable, drag_table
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
    barrowman: BarrowmanResult
    cna: float
    xcp: float
    cna_spread: float
    drag: DragTable
    aero: AeroOverrides
    reference_area: float
    reference_diameter: float
    length: float
    recovery: Recovery
    finish: float = DEFAULT_FINISH_M
    #: The component build-up (``aero.model = "buildup"``), None for the toolbox's DATCOM.
    aero_tables: AeroTables | None = None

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
    def kernel_tables(self) -> tuple[np.ndarray, ...]:
        """The tables as the compiled kernel reads them, built once per configuration:
        (INTAB1 (n, 13), drag α axis (rad), drag log10 Re axis, Cd grid, Cd(Mach) rows,
        powered Cd(Mach) rows); a missing Mach table is a (1, 2) array of zeros."""

        def mach(rows: tuple[tuple[float, float], ...] | None) -> np.ndarray:
            return np.ascontiguousarray(np.array(rows, dtype=float)) if rows else np.zeros((1, 2))

        return (
            self.timetable.as_matrix(),
            np.ascontiguousarray(self.drag.alpha_rad, dtype=float),
            np.ascontiguousarray(np.log10(self.drag.reynolds), dtype=float),
            np.ascontiguousarray(self.drag.cd, dtype=float),
            mach(self.aero.cd_mach),
            mach(self.aero.cd_mach_power_on),
        )

    @functools.cached_property
    def buildup_kernel_tables(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, float]:
        """The build-up tables as the kernel reads them: rows (Mach, CNα, Xcp, spread), the
        log10 Re axis, the (2, n_M, n_R) Cd cube (power off, on), crossflow CN and its x."""
        t = self.aero_tables
        rows = np.ascontiguousarray(np.column_stack([t.mach, t.cna, t.xcp, t.cna_spread]), dtype=float)
        cube = np.ascontiguousarray(np.stack([t.cd_power_off, t.cd_power_on]), dtype=float)
        return rows, np.ascontiguousarray(t.log10_re, dtype=float), cube, float(t.crossflow_cn), float(t.crossflow_x)

    def static_margin(self, cg: float, mach: float = 0.0) -> float:
        """(Xcp − CG) / reference diameter, in calibres (the build-up's CP at ``mach``);
        NaN for a configuration without a body."""
        if self.reference_diameter <= 0.0:
            return float("nan")
        return (self.cp_at(mach) - cg) / self.reference_diameter

    def cp_at(self, mach: float) -> float:
        """The CP in m from the nose tip at ``mach``: the build-up's Xcp(M) unless an
        ``xcp`` override (or the DATCOM model's Barrowman CP) fixes it."""
        if self.aero_tables is None or self.aero.xcp is not None:
            return self.xcp
        return float(np.interp(abs(mach), self.aero_tables.mach, self.aero_tables.xcp))


#: The drag table of a configuration without a body: Cd 0 everywhere.
_NO_DRAG = DragTable(np.zeros(1), np.ones(1), np.zeros((1, 1)))


def cna_spread(result: BarrowmanResult, xcp: float) -> float:
    """Σ CNa_i (x_i − x_cp)² in m²: the pitch-damping sum beyond the single CP term.

    Barrowman's damping sum about the CG is Σ CNa_i (x_i − x_cg)² = CNa (x_cp − x_cg)² +
    Σ CNa_i (x_i − x_cp)² when x_cp is the CNa-weighted mean; the kernel's CP term carries
    the first part, this the second (it does not depend on the CG).
    """
    return float(sum(c.cna * (c.xcp - xcp) ** 2 for c in result.components))


def build_configuration(
    name: str,
    parts: tuple[Part, ...],
    motors: MotorMount | None | tuple[LitMotor, ...] | list[LitMotor],
    aero: AeroOverrides,
    overrides: MassOverrides | None,
    recovery: Recovery,
    ignition_time: float = 0.0,
    finish: float = DEFAULT_FINISH_M,
    side_boosters: tuple[tuple[tuple[Part, ...], int, float], ...] = (),
    aero_count: int = 1,
) -> Configuration:
    """Derive every table of one configuration from its parts (pure).

    ``motors`` is one mount lit at ``ignition_time`` (s of flight time), None, or the
    configuration's motors with their own ignition times (:class:`LitMotor`).
    ``side_boosters`` are (one booster's parts, count, finish) beside the body, whose
    aerodynamics the build-up adds (:mod:`rocketsim.aero.buildup.side_bodies`; their mass
    is in ``overrides``); ``aero_count`` multiplies the coefficients (a set of side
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
    bodyless = geometry.max_diameter(parts) <= 0.0
    # A configuration without an outer body (a side booster written as point masses) flies
    # as a point mass: no aerodynamic tables, zero reference area (the loader warns).
    result = barrowman(parts) if not bodyless else BarrowmanResult(0.0, geometry.body_front(parts), ())
    cna = aero.cna if aero.cna is not None else result.cna
    xcp = aero.xcp if aero.xcp is not None else result.xcp
    spread = cna_spread(result, result.xcp)
    if aero.cna is not None and result.cna > 0:
        spread *= aero.cna / result.cna
    d_ref = geometry.max_diameter(parts)
    tables = None
    if aero.model == "buildup" and not bodyless:
        from rocketsim.aero.buildup import aero_tables, nozzles_from_mounts

        # one nozzle entry per mount (a cluster's motors share one mount; a re-referenced
        # stage's copies are equal mounts)
        mounts = {(id(m.mount.motor), m.mount.position, m.mount.radial_position): m.mount
                  for m in lit if np.isfinite(m.ignition_s)}
        tables = aero_tables(parts, finish, nozzles_from_mounts(list(mounts.values())))
        if side_boosters or aero_count != 1:
            from rocketsim.aero.buildup.side_bodies import combined, scaled, side_booster_tables

            if aero_count != 1:
                tables = scaled(tables, float(aero_count))
            for booster_parts, count, booster_finish in side_boosters:
                tables = combined(tables, side_booster_tables(booster_parts, count, booster_finish, tables))
        # The build-up's own CNα and CP at low speed stand for the configuration's (info,
        # the static margin in the summary); the kernel reads them against Mach.
        if aero.cna is None:
            cna = float(tables.cna[0])
        if aero.xcp is None:
            xcp = float(tables.xcp[0])
        spread = float(tables.cna_spread[0])
    return Configuration(
        name=name,
        parts=tuple(parts),
        motors=lit,
        airframe=airframe,
        timetable=table,
        barrowman=result,
        cna=cna,
        xcp=xcp,
        cna_spread=spread,
        drag=drag_table(parts) if not bodyless else _NO_DRAG,
        aero=aero,
        reference_area=geometry.reference_area(parts),
        reference_diameter=d_ref,
        length=geometry.total_length(parts),
        recovery=recovery,
        finish=finish,
        aero_tables=tables,
    )

