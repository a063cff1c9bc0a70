"""What every aerodynamic model answers: the :class:`AeroModel` protocol and the arrays
the flight kernel reads (:class:`KernelAero`, with the kernel's mode numbers).

One interface, several models (the idea of OpenRocket's ``AerodynamicCalculator``): the
component build-up (:mod:`rocketsim.aero.buildup_model`), the toolbox's Barrowman + DATCOM
table (:mod:`rocketsim.aero.datcom_model`), and the mission's overrides as a wrapper around
either (:mod:`rocketsim.aero.overrides`). :mod:`rocketsim.aero.models` holds the registry.
docs/aerodynamics.md ("The aerodynamic models") describes them.

Units: SI; coefficients on the reference area π d²/4 (d the largest body diameter),
positions in m from the configuration's nose tip, angles in rad, Reynolds number on the
configuration's total length.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

#: The kernel's drag modes (its ``P_DRAG_MODE`` slot, rocketsim.flight.layout): which
#: arrays of :class:`KernelAero` give the drag coefficient.
DRAG_ALPHA_RE_TABLE = 0  # Cd(α, Re) table × drag compressibility (the DATCOM table)
DRAG_CONSTANT = 1  # one Cd (an override)
DRAG_MACH_TABLE = 2  # Cd(Mach) rows, power off and on (an override)
DRAG_MACH_RE_TABLE = 3  # zero-α Cd(Mach, Re) cube × the axial factor at α (the build-up)

#: The kernel's normal-force modes (its ``P_NF_MODE`` slot).
NF_FIXED_CP = 0  # one CNα (× normal-force compressibility) at one CP
NF_MACH_ROWS = 1  # CNα, Xcp and the damping spread against Mach, plus body crossflow


def mach_rows(rows: tuple[tuple[float, float], ...] | None) -> np.ndarray:
    """A ((Mach, Cd), ...) table as the kernel reads it; a (1, 2) array of zeros when absent
    (the kernel tells a missing power-on table by its single row)."""
    return np.ascontiguousarray(np.array(rows, dtype=float)) if rows else np.zeros((1, 2))


@dataclass(frozen=True, eq=False)
class KernelAero:
    """The aerodynamic slots and arrays of the flight kernel (rocketsim.flight.inputs packs
    them; the Monte Carlo multipliers are applied there, not here).

    ``cna`` (1/rad), ``xcp`` (m) and ``cna_spread`` (m², Σ CNα_i (x_i − Xcp)²) are the
    fixed-CP values (read when ``nf_mode`` is :data:`NF_FIXED_CP`; the build-up's at Mach 0
    otherwise). ``drag_alpha`` (rad), ``drag_logre``, ``drag_cd`` (n_α, n_Re) are the
    Cd(α, Re) table; ``mach_cd``/``mach_cd_on`` the (Mach, Cd) override rows;
    ``aero_rows`` (Mach, CNα, Xcp, spread), ``aero_logre`` and ``aero_cd`` (2, n_M, n_R:
    power off, on) the build-up's Mach tables with ``cross_cn`` (per sin²α) acting at
    ``cross_x`` m. Arrays a mode does not read are small placeholders of the right shape.
    """

    drag_mode: int
    nf_mode: int
    cna: float
    xcp: float
    cna_spread: float
    drag_alpha: np.ndarray
    drag_logre: np.ndarray
    drag_cd: np.ndarray
    cd_const: float = 0.0
    cd_scale: float = 1.0
    mach_cd: np.ndarray = field(default_factory=lambda: mach_rows(None))
    mach_cd_on: np.ndarray = field(default_factory=lambda: mach_rows(None))
    aero_rows: np.ndarray = field(default_factory=lambda: np.zeros((2, 4)))
    aero_logre: np.ndarray = field(default_factory=lambda: np.zeros(2))
    aero_cd: np.ndarray = field(default_factory=lambda: np.zeros((2, 2, 2)))
    cross_cn: float = 0.0
    cross_x: float = 0.0


class AeroModel(Protocol):
    """One configuration's aerodynamics, as the flight and the reports ask for them.

    ``fixed_cp`` is True when the model has one CNα and one CP that the flight scales with
    the normal-force compressibility factor (Barrowman); False when CNα, Xcp and the spread
    are tables against Mach (the build-up). ``kernel`` is what the flight kernel reads.
    """

    fixed_cp: bool

    def cna(self, mach: float) -> float:
        """Normal-force slope CNα (1/rad) at ``mach``, as the flight uses it."""
        ...

    def xcp(self, mach: float) -> float:
        """Centre of pressure (m from the nose tip) at ``mach``."""
        ...

    def cna_spread(self, mach: float) -> float:
        """Σ CNα_i (x_i − Xcp)² (m²) at ``mach``: the pitch damping beyond the CP term."""
        ...

    def cd(self, mach: float, alpha: float, reynolds: float, power_on: bool = False) -> float:
        """Drag coefficient at ``mach``, incidence ``alpha`` (rad) and Reynolds number
        ``reynolds``, coasting or with the motors burning (``power_on``), as the model
        allows (a model without one of these dependencies ignores it)."""
        ...

    @property
    def kernel(self) -> KernelAero:
        """The kernel's slots and arrays for this model."""
        ...
