"""Pack a configuration, the atmosphere and the launch into the kernel's plain arrays.

:class:`KernelInputs` holds exactly what :func:`rocketsim.flight.integrator.integrate`
reads. :class:`Perturbation` carries the Monte Carlo multipliers (manual Table 4); the
default is the nominal flight.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from rocketsim.aero.interface import DRAG_CONSTANT, NF_FIXED_CP, NF_MACH_ROWS
from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.flight import layout as d
from rocketsim.rocket.configuration import Configuration

G0 = 9.80665  # m/s², standard gravity (USSA 1976)
R_EARTH = 6_371_008.8  # m, mean Earth radius (IUGG)


@dataclass(frozen=True)
class Perturbation:
    """Multipliers and offsets one Monte Carlo run applies (1 / 0 = nominal).

    ``cp_arm_mult`` scales the static-margin arm (Xcp − CG at lift-off) of every
    configuration, so one draw perturbs all stages alike and never flips the sign of the
    margin; ``xcp_shift_m`` then moves the CP along the axis (m, + aft); ``drogue_mult``
    and ``main_mult`` scale the canopies' Cd·S. ``unlit_motors`` are motors that fail to
    light, as (stage, mount, motor-in-cluster) index triples; ``failed_ejections`` the
    stage indices whose ejection charge fails (their ``ejection`` devices never open).
    """

    cd_mult: float = 1.0
    cna_mult: float = 1.0
    cp_arm_mult: float = 1.0
    xcp_shift_m: float = 0.0
    thrust_mult: float = 1.0
    drogue_mult: float = 1.0
    main_mult: float = 1.0
    unlit_motors: frozenset = frozenset()
    failed_ejections: frozenset = frozenset()
    #: ((stage, mount, motor-in-cluster), multiplier) of every motor when they differ; the
    #: first motor's equals ``thrust_mult`` (the kernel's, applied to all).
    motor_thrust: tuple = ()

    def relative_thrust(self) -> dict:
        """Each motor's thrust multiplier relative to ``thrust_mult`` (for the time tables)."""
        if not self.motor_thrust or self.thrust_mult == 0.0:
            return {}
        return {key: mult / self.thrust_mult for key, mult in self.motor_thrust}


NOMINAL = Perturbation()


@dataclass(frozen=True, eq=False)
class KernelInputs:
    """Arrays for the compiled integrator (index layout in ``rocketsim.flight.layout``)."""

    params: np.ndarray
    timetable: np.ndarray
    drag_alpha: np.ndarray
    drag_logre: np.ndarray
    drag_cd: np.ndarray
    mach_cd: np.ndarray
    mach_cd_on: np.ndarray
    atmos: np.ndarray
    #: Build-up aerodynamics (``aero.model = "buildup"``): rows (Mach, CNα, Xcp, spread),
    #: the log10 Re axis and the (2, n_M, n_R) zero-α Cd cube (power off, power on)
    #: (:class:`rocketsim.aero.interface.KernelAero`).
    aero_rows: np.ndarray = field(default_factory=lambda: np.zeros((2, 4)))
    aero_logre: np.ndarray = field(default_factory=lambda: np.zeros(2))
    aero_cd: np.ndarray = field(default_factory=lambda: np.zeros((2, 2, 2)))

    def with_params(self, **changes: float) -> "KernelInputs":
        """A copy with some parameter slots changed, e.g. ``with_params(ON_RAIL=0.0)``."""
        p = self.params.copy()
        for key, value in changes.items():
            p[getattr(d, "P_" + key)] = value
        # Built directly: dataclasses.replace re-reads the fields each call (a flight makes
        # this copy twice, and every Monte Carlo run does).
        return KernelInputs(p, self.timetable, self.drag_alpha, self.drag_logre, self.drag_cd, self.mach_cd,
                            self.mach_cd_on, self.atmos, self.aero_rows, self.aero_logre, self.aero_cd)


def kernel_inputs(
    config: Configuration,
    atmosphere: AtmosphereTable,
    site_altitude: float,
    rail_length: float,
    rail_direction: np.ndarray,
    perturbation: Perturbation = NOMINAL,
    rail_origin: np.ndarray | None = None,
) -> KernelInputs:
    """Everything the 6-DOF kernel needs for ``config``; the rail starts at ``rail_origin``
    (default the pad, the world origin).

    The aerodynamic slots and arrays are the configuration's model's
    (``config.aero_model.kernel``: its drag and normal-force modes, overrides applied);
    the Monte Carlo draws act on them here: CNα (and the damping spread, and the build-up's
    crossflow) × cna_mult, the arm from the lift-off CG to the CP × cp_arm_mult, then the
    CP shifted by xcp_shift_m, the drag × cd_mult.
    """
    aero = config.aero_model.kernel
    p = np.zeros(d.N_PARAMS)
    p[d.P_AREF] = config.reference_area
    p[d.P_LREF] = config.length
    p[d.P_CNA] = aero.cna * perturbation.cna_mult
    cg0 = float(config.timetable.cg_m[0])
    p[d.P_XCP] = cg0 + (aero.xcp - cg0) * perturbation.cp_arm_mult + perturbation.xcp_shift_m
    p[d.P_CNA_SPREAD] = aero.cna_spread * perturbation.cna_mult
    p[d.P_THRUST_MULT] = perturbation.thrust_mult
    p[d.P_T_IGNITION] = config.ignition_time
    p[d.P_SITE_ALT] = site_altitude
    p[d.P_RAIL_LEN] = rail_length
    p[d.P_RAIL_DIR : d.P_RAIL_DIR + 3] = rail_direction
    if rail_origin is not None:
        p[d.P_RAIL_ORIGIN : d.P_RAIL_ORIGIN + 3] = rail_origin
    p[d.P_ON_RAIL] = 1.0 if rail_length > 0 else 0.0
    p[d.P_DRAG_MODE] = float(aero.drag_mode)
    p[d.P_CD_CONST] = aero.cd_const
    p[d.P_CD_MULT] = perturbation.cd_mult * aero.cd_scale
    p[d.P_G0] = G0
    p[d.P_R_EARTH] = R_EARTH
    p[d.P_NF_MODE] = float(aero.nf_mode)
    rows = aero.aero_rows
    if aero.nf_mode == NF_MACH_ROWS:
        rows = rows.copy()
        rows[:, 1] *= perturbation.cna_mult
        rows[:, 3] *= perturbation.cna_mult
        rows[:, 2] = cg0 + (rows[:, 2] - cg0) * perturbation.cp_arm_mult + perturbation.xcp_shift_m
        p[d.P_CROSS_CN] = aero.cross_cn * perturbation.cna_mult
        p[d.P_CROSS_X] = aero.cross_x
    return KernelInputs(p, config.kernel_timetable, aero.drag_alpha, aero.drag_logre, aero.drag_cd, aero.mach_cd,
                        aero.mach_cd_on, np.ascontiguousarray(atmosphere.as_matrix()), np.ascontiguousarray(rows),
                        aero.aero_logre, aero.aero_cd)


def vacuum_like(inputs: KernelInputs) -> KernelInputs:
    """Inputs with drag and normal force switched off (for analytic checks)."""
    return inputs.with_params(DRAG_MODE=float(DRAG_CONSTANT), CD_CONST=0.0, CNA=0.0, CNA_SPREAD=0.0,
                              NF_MODE=float(NF_FIXED_CP), CROSS_CN=0.0)


def burn_end_time(config: Configuration) -> float:
    """Flight time at which this configuration's motor burns out (its ignition if none)."""
    return config.ignition_time + float(config.timetable.time_s[-1])

