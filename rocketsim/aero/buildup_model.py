"""The component build-up as an aerodynamic model (``aero.model = "buildup"``, the default).

CNα, Xcp and the damping spread are tables against Mach, the zero-α drag a table against
Mach and Reynolds number, coasting and powered (:class:`~rocketsim.aero.buildup.tables.
AeroTables`); the kernel interpolates them and adds the body's crossflow lift at large α.
docs/aerodynamics.md describes the model and its sources.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from rocketsim.aero.buildup.body_calc import Nozzle
from rocketsim.aero.buildup.incidence import axial_drag_factor
from rocketsim.aero.buildup.side_bodies import combined, scaled, side_booster_tables
from rocketsim.aero.buildup.tables import AeroTables, aero_tables
from rocketsim.aero.interface import DRAG_MACH_RE_TABLE, NF_MACH_ROWS, KernelAero
from rocketsim.values.parts import Part

#: The side booster sets beside the body: (one booster's parts, count, surface finish m,
#: the burning nozzles in one booster's base).
SideBoosters = tuple[tuple[tuple[Part, ...], int, float, tuple[Nozzle, ...]], ...]


@dataclass(frozen=True, eq=False)
class BuildupModel:
    """One configuration's build-up ``tables``; answers the
    :class:`~rocketsim.aero.interface.AeroModel` protocol."""

    tables: AeroTables
    fixed_cp: ClassVar[bool] = False

    def cna(self, mach: float) -> float:
        """CNα (1/rad) at ``mach``, linear in Mach, held at the table's ends."""
        return float(np.interp(abs(mach), self.tables.mach, self.tables.cna))

    def xcp(self, mach: float) -> float:
        """Xcp (m from the nose tip) at ``mach``, linear in Mach, held at the ends."""
        return float(np.interp(abs(mach), self.tables.mach, self.tables.xcp))

    def cna_spread(self, mach: float) -> float:
        """Σ CNα_i (x_i − Xcp)² (m²) at ``mach``, linear in Mach, held at the ends."""
        return float(np.interp(abs(mach), self.tables.mach, self.tables.cna_spread))

    def cd(self, mach: float, alpha: float, reynolds: float, power_on: bool = False) -> float:
        """The axial Cd: C_D0(Mach, Re), coasting or powered, times the axial factor at
        incidence ``alpha`` (rad, :func:`~rocketsim.aero.buildup.incidence.axial_drag_factor`)."""
        cd0 = self.tables.cd(mach, reynolds, power_on=power_on)
        return cd0 if alpha == 0.0 else cd0 * float(axial_drag_factor(alpha, mach))

    @functools.cached_property
    def kernel(self) -> KernelAero:
        """Drag from the (Mach, Re) cube, normal force from the Mach rows; the fixed-CP
        slots carry the Mach-0 values (the kernel does not read them in this mode)."""
        t = self.tables
        return KernelAero(
            drag_mode=DRAG_MACH_RE_TABLE,
            nf_mode=NF_MACH_ROWS,
            cna=float(t.cna[0]),
            xcp=float(t.xcp[0]),
            cna_spread=float(t.cna_spread[0]),
            # the Cd(α, Re) table is not read in this drag mode
            drag_alpha=np.zeros(1),
            drag_logre=np.zeros(1),
            drag_cd=np.zeros((1, 1)),
            aero_rows=np.ascontiguousarray(np.column_stack([t.mach, t.cna, t.xcp, t.cna_spread]), dtype=float),
            aero_logre=np.ascontiguousarray(t.log10_re, dtype=float),
            aero_cd=np.ascontiguousarray(np.stack([t.cd_power_off, t.cd_power_on]), dtype=float),
            cross_cn=float(t.crossflow_cn),
            cross_x=float(t.crossflow_x),
        )


def buildup_model(parts: tuple[Part, ...] | list[Part], finish: float, nozzles: tuple[Nozzle, ...] = (),
                  side_boosters: SideBoosters = (), aero_count: int = 1) -> BuildupModel:
    """The build-up of a configuration with a body (pure).

    ``finish`` is the roughness (m) of surfaces that set none; ``nozzles`` the motors that
    burn in it (power-on base drag); ``side_boosters`` the bodies beside it (and the
    motors burning in each one's base) whose aerodynamics add to its own (:mod:`rocketsim.aero.buildup.side_bodies`);
    ``aero_count`` multiplies the coefficients (a set of side boosters flying on together).
    """
    tables = aero_tables(parts, finish, nozzles)
    if aero_count != 1:
        tables = scaled(tables, float(aero_count))
    for booster_parts, count, booster_finish, booster_nozzles in side_boosters:
        tables = combined(tables, side_booster_tables(booster_parts, count, booster_finish, tables, booster_nozzles))
    return BuildupModel(tables)
