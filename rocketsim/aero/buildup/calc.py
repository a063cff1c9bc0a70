"""What every component calculator answers, and the grid it answers on.

A calculator turns one component (a nose, a fin set, a launch lug, the aft base, …) into a
:class:`ComponentAero`: its drag split into the four groups the tables keep — friction,
pressure, base and parasitic — on the grid's Mach × Reynolds axes, its normal-force slope
and centre of pressure against Mach, and its body-crossflow term. The sum
(:mod:`rocketsim.aero.buildup.tables`) only adds these up; a new part type is one new
calculator and one registry entry.

Units and frames: every coefficient is referred to the configuration's reference area
A_ref = π d_max²/4; CNα is per radian; positions are m aft of the configuration's nose tip.
The Reynolds axis is Re = V L_ref/ν on the configuration's total length L_ref; a component
whose own running length is ℓ sees Re·ℓ/L_ref.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from rocketsim.aero.buildup.friction import compressibility_factors, plate_cf


@dataclass(frozen=True, eq=False)
class Grid:
    """The tables' axes: ``mach`` (n_M,) ascending, ``log10_re`` (n_R,) on ``l_ref`` m."""

    mach: np.ndarray
    log10_re: np.ndarray
    l_ref: float

    @property
    def shape(self) -> tuple[int, int]:
        """(n_M, n_R)."""
        return (self.mach.size, self.log10_re.size)

    # The derived axes below are cached: every component's calculator reads them, and the
    # axes of a frozen grid do not change.
    @cached_property
    def m2(self) -> np.ndarray:
        """Mach as an (n_M, 1) column, to broadcast against the Reynolds axis."""
        return self.mach[:, None]

    @cached_property
    def re_per_m(self) -> np.ndarray:
        """V/ν in 1/m as a (1, n_R) row: a running length ℓ has Re = ``re_per_m``·ℓ."""
        return (10.0 ** self.log10_re / self.l_ref)[None, :]

    @cached_property
    def friction_factors(self) -> tuple[np.ndarray, np.ndarray]:
        """The skin friction's (smooth, rough) compressibility multipliers on ``m2``
        (:func:`rocketsim.aero.buildup.friction.compressibility_factors`), (n_M, 1) each."""
        return compressibility_factors(self.m2)

    def plate_cf(self, roughness_m: float, length_m: float) -> np.ndarray:
        """Mean skin-friction coefficient (n_M, n_R) of a plate ``length_m`` long with
        roughness ``roughness_m`` (m) at Re = ``re_per_m``·length
        (:func:`rocketsim.aero.buildup.friction.plate_cf`). Read-only, and found once per
        (roughness, length) on this grid: neighbouring body sections meet at one station,
        and the fins take the rocket's length, where the body's last section ends."""
        key = (float(roughness_m), float(length_m))
        cf = self._plates.get(key)
        if cf is None:
            cf = plate_cf(self.re_per_m * length_m, roughness_m, length_m, self.m2, self.friction_factors)
            cf.flags.writeable = False
            self._plates[key] = cf
        return cf

    @cached_property
    def _plates(self) -> dict[tuple[float, float], np.ndarray]:
        return {}

    def full(self, values: np.ndarray | float) -> np.ndarray:
        """``values`` (a scalar, (n_M,) or (n_M, n_R)) broadcast to an (n_M, n_R) array."""
        v = np.asarray(values, dtype=float)
        if v.ndim == 1:
            v = v[:, None]
        if v.shape == self.shape and v.flags.c_contiguous:
            return v
        out = np.empty(self.shape)
        out[...] = v
        return out

    def zeros(self) -> np.ndarray:
        """The grid's (n_M, n_R) array of zeros: one read-only array, which every
        component that carries nothing in a group shares (a fresh table per component
        costs a new block of memory each; the tables' sum skips it)."""
        return self._zero_table

    @cached_property
    def _zero_table(self) -> np.ndarray:
        table = np.zeros(self.shape)
        table.flags.writeable = False
        return table


@dataclass(frozen=True)
class Reference:
    """Reference quantities of one configuration (m, m²)."""

    area: float
    diameter: float
    length: float
    body_front: float
    body_length: float


@dataclass(frozen=True, eq=False)
class ComponentAero:
    """One component's answers. Drag groups are (n_M, n_R) arrays on A_ref at α = 0;
    ``base`` is coasting (power-off) base drag; ``base_on`` the base drag while a motor
    burns (None: the same as ``base``; only the aft base differs, its nozzle exit filled by
    the plume). ``cna`` (n_M,) 1/rad and ``xcp`` (n_M,) m; ``crossflow`` = K·A_plan/A_ref,
    the body's normal-force coefficient per sin²α at large α, acting at ``crossflow_x`` m."""

    kind: str
    name: str
    friction: np.ndarray
    pressure: np.ndarray
    base: np.ndarray
    parasitic: np.ndarray
    cna: np.ndarray
    xcp: np.ndarray
    is_fin: bool = False
    crossflow: float = 0.0
    crossflow_x: float = 0.0
    base_on: np.ndarray | None = None

    @property
    def base_power_on(self) -> np.ndarray:
        """Base drag while a motor burns, (n_M, n_R)."""
        return self.base if self.base_on is None else self.base_on

    @property
    def total(self) -> np.ndarray:
        """Power-off zero-α drag of this component, (n_M, n_R)."""
        return self.friction + self.pressure + self.base + self.parasitic


def no_normal_force(grid: Grid, x: float) -> tuple[np.ndarray, np.ndarray]:
    """(CNα, Xcp) of a component that carries no normal force at small α."""
    return np.zeros(grid.mach.size), np.full(grid.mach.size, float(x))
