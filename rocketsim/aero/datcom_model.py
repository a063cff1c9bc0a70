"""The toolbox's model (``aero.model = "datcom"``): Barrowman CNα and CP, one for all Mach
numbers, and the DATCOM drag table Cd(α, Re) (manual §6 and §9).

The flight scales CNα (and the damping spread) by the normal-force compressibility
factor and the table's Cd by the drag compressibility factor
(:mod:`rocketsim.aero.compressibility`). A configuration without an outer body (a side
booster written as point masses) flies with :func:`point_mass_model`: this model with no
normal force and no drag.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from rocketsim.aero.barrowman import BarrowmanResult, barrowman
from rocketsim.aero.compressibility import compressibility_factor, normal_force_factor
from rocketsim.aero.datcom import DragTable, drag_table
from rocketsim.aero.interface import DRAG_ALPHA_RE_TABLE, NF_FIXED_CP, KernelAero
from rocketsim.body import geometry
from rocketsim.values.parts import Part

#: The drag table of a configuration without a body: Cd 0 everywhere.
NO_DRAG = DragTable(np.zeros(1), np.ones(1), np.zeros((1, 1)))


def cna_spread(result: BarrowmanResult, xcp: float) -> float:
    """Σ CNa_i (x_i − x_cp)² in m²: the pitch-damping sum beyond the single CP term.

    Barrowman's damping sum about the CG is Σ CNa_i (x_i − x_cg)² = CNa (x_cp − x_cg)² +
    Σ CNa_i (x_i − x_cp)² when x_cp is the CNa-weighted mean; the kernel's CP term carries
    the first part, this the second (it does not depend on the CG).
    """
    return float(sum(c.cna * (c.xcp - xcp) ** 2 for c in result.components))


@dataclass(frozen=True, eq=False)
class DatcomModel:
    """Barrowman's components (``barrowman``) and the DATCOM table (``drag``) of one
    configuration; answers the :class:`~rocketsim.aero.interface.AeroModel` protocol."""

    barrowman: BarrowmanResult
    drag: DragTable
    fixed_cp: ClassVar[bool] = True

    def cna(self, mach: float) -> float:
        """Barrowman's CNα (1/rad) times the normal-force compressibility factor (1 at M 0)."""
        return self.barrowman.cna * float(normal_force_factor(mach))

    def xcp(self, mach: float) -> float:
        """Barrowman's CP (m from the nose tip), the same at every Mach number."""
        return self.barrowman.xcp

    def cna_spread(self, mach: float) -> float:
        """Σ CNα_i (x_i − Xcp)² (m²) times the normal-force factor, as the flight damps."""
        return self._spread * float(normal_force_factor(mach))

    def cd(self, mach: float, alpha: float, reynolds: float, power_on: bool = False) -> float:
        """The table's Cd at (α rad, Re) times the drag compressibility factor at ``mach``
        (the DATCOM build-up has no power-on base drag); 0 without a body."""
        if self.drag is NO_DRAG:  # a one-point table the kernel reads as Cd 0 (DragTable.at cannot)
            return 0.0
        return float(self.drag.at(alpha, reynolds)) * float(compressibility_factor(mach))

    @functools.cached_property
    def _spread(self) -> float:
        return cna_spread(self.barrowman, self.barrowman.xcp)

    @functools.cached_property
    def kernel(self) -> KernelAero:
        """Drag from the Cd(α, Re) table, normal force at the fixed CP."""
        return KernelAero(
            drag_mode=DRAG_ALPHA_RE_TABLE,
            nf_mode=NF_FIXED_CP,
            cna=self.barrowman.cna,
            xcp=self.barrowman.xcp,
            cna_spread=self._spread,
            drag_alpha=np.ascontiguousarray(self.drag.alpha_rad, dtype=float),
            drag_logre=np.ascontiguousarray(np.log10(self.drag.reynolds), dtype=float),
            drag_cd=np.ascontiguousarray(self.drag.cd, dtype=float),
        )


def datcom_model(parts: tuple[Part, ...] | list[Part]) -> DatcomModel:
    """Barrowman and the DATCOM table of a configuration with a body (pure)."""
    return DatcomModel(barrowman(parts), drag_table(parts))


def point_mass_model(parts: tuple[Part, ...] | list[Part]) -> DatcomModel:
    """No normal force (its CP put at the body's front) and no drag: a configuration
    without an outer body, which also has zero reference area."""
    return DatcomModel(BarrowmanResult(0.0, geometry.body_front(parts), ()), NO_DRAG)
