"""The mission's aerodynamic overrides as a wrapper around the chosen model: the one place
their precedence is applied (``[rocket] aero``, docs/mission.md).

* Drag: a constant ``cd`` wins, then a ``cd_mach`` table (``cd_mach_power_on`` while the
  motors burn, when given), then the model's own Cd; ``cd_scale`` multiplies whichever the
  flight uses. An override Cd gets no compressibility factor and no α dependence.
* Normal force: ``cna`` (1/rad) and ``xcp`` (m from the nose tip) replace the model's at
  every Mach number. A fixed-CP model (Barrowman) still has its CNα — the override too —
  scaled by the normal-force compressibility factor in flight, and its damping spread (a
  Barrowman sum, linear in CNα) scales with the override; the build-up's Mach rows keep
  their own spread.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace

import numpy as np

from rocketsim.aero.compressibility import normal_force_factor
from rocketsim.aero.interface import DRAG_CONSTANT, DRAG_MACH_TABLE, AeroModel, KernelAero, mach_rows
from rocketsim.values.mission import AeroOverrides


@dataclass(frozen=True, eq=False)
class OverriddenAero:
    """``base`` (the model the mission chose) with the mission's ``overrides`` applied;
    answers the :class:`~rocketsim.aero.interface.AeroModel` protocol itself."""

    base: AeroModel
    overrides: AeroOverrides

    @property
    def fixed_cp(self) -> bool:
        """The base model's: True for one CNα at one CP (Barrowman)."""
        return self.base.fixed_cp

    def cna(self, mach: float) -> float:
        """The ``cna`` override (× the normal-force factor on a fixed-CP model), else the
        model's CNα (1/rad)."""
        if self.overrides.cna is None:
            return self.base.cna(mach)
        return self.overrides.cna * float(normal_force_factor(mach)) if self.base.fixed_cp else self.overrides.cna

    def xcp(self, mach: float) -> float:
        """The ``xcp`` override, else the model's CP (m from the nose tip)."""
        return self.overrides.xcp if self.overrides.xcp is not None else self.base.xcp(mach)

    def cna_spread(self, mach: float) -> float:
        """The model's damping spread (m²), scaled with a ``cna`` override on a fixed CP."""
        spread = self.base.cna_spread(mach)
        ratio = self._spread_ratio
        return spread * ratio if ratio is not None else spread

    def cd(self, mach: float, alpha: float, reynolds: float, power_on: bool = False) -> float:
        """``cd_scale`` × (the ``cd`` override, the ``cd_mach`` row at ``mach``, or the
        model's Cd)."""
        o = self.overrides
        if o.cd is not None:
            return o.cd_scale * float(o.cd)
        if o.cd_mach:
            rows = o.cd_mach_power_on if (power_on and o.cd_mach_power_on) else o.cd_mach
            table = np.array(rows, dtype=float)
            return o.cd_scale * float(np.interp(mach, table[:, 0], table[:, 1]))
        return o.cd_scale * self.base.cd(mach, alpha, reynolds, power_on)

    @property
    def _spread_ratio(self) -> float | None:
        """cna override / the model's CNα for a fixed CP (None when the spread stays)."""
        base = self.base.kernel
        if self.overrides.cna is not None and self.base.fixed_cp and base.cna > 0:
            return self.overrides.cna / base.cna
        return None

    @functools.cached_property
    def kernel(self) -> KernelAero:
        """The base model's kernel arrays with the overrides applied (built once)."""
        o = self.overrides
        base = self.base.kernel
        spread = base.cna_spread
        ratio = self._spread_ratio
        if ratio is not None:
            spread *= ratio
        drag_mode = base.drag_mode
        if o.cd is not None:
            drag_mode = DRAG_CONSTANT
        elif o.cd_mach:
            drag_mode = DRAG_MACH_TABLE
        rows = base.aero_rows
        if not self.base.fixed_cp and (o.cna is not None or o.xcp is not None):
            rows = rows.copy()
            if o.cna is not None:
                rows[:, 1] = o.cna
            if o.xcp is not None:
                rows[:, 2] = o.xcp
        return replace(
            base,
            drag_mode=drag_mode,
            cna=o.cna if o.cna is not None else base.cna,
            xcp=o.xcp if o.xcp is not None else base.xcp,
            cna_spread=spread,
            cd_const=float(o.cd) if o.cd is not None else 0.0,
            cd_scale=o.cd_scale,
            mach_cd=mach_rows(o.cd_mach),
            mach_cd_on=mach_rows(o.cd_mach_power_on),
            aero_rows=rows,
        )
