"""Equations of motion, compiled with numba: the pure derivative functions of the flight.

6-DOF state (13): position X (world, m, from the pad), attitude quaternion q (scalar
first, body→world), linear momentum P (world, kg·m/s), angular momentum L (world,
kg·m²/s) — manual §4, PHYSICS.md §1. 3-DOF state (6): X and P of a stage under canopy.

The functions only read precomputed tables (mass/inertia/thrust vs time, drag vs α and
Reynolds, the atmosphere vs altitude) and a parameter vector whose layout is the ``P_*``
indices below; they never allocate tables or touch Python objects. Forces and moments
(PHYSICS.md §3, with its [Q] faults fixed):

* air-relative velocity V = U − W, where W is the air's velocity (DESIGN §4);
* thrust along the axis; gravity g0·(R/(R+h))² with h above mean sea level;
* axial drag −Cd(α, Re)·K_D(M)·½ρ|V|²·A·cos α along the axis (Cd from the DATCOM table,
  compressibility K_D from ``rocketsim.aero.compressibility``; an override Cd is used as
  given), so it opposes the axial part of the airspeed, not the ground speed [Q fixed];
* normal force CNa·K_N(M)·½ρ|V_cp|²·A·sin α_cp at the CP, where V_cp = V + ω × r_cp is
  the air velocity seen at the CP: this carries the aerodynamic damping (PHYSICS §3.5);
* a pitch-damping moment −½ρ|V|A·Σ CNa_i (x_i − x̄_cp)²·ω⊥, the part of the Barrowman
  damping sum Σ CNa_i (x_i − x_cg)² that a single force at the CP leaves out (it equals
  the whole sum minus CNa·(x_cp − x_cg)², which the CP term already contains);
* jet damping −C_jd·ω⊥ (INTAB1 column 11, Mandell 1973);
* variable mass: Ṗ = F + ṁU, so burning propellant does not speed the rocket up by
  itself [PHYSICS §1 Q fixed] (the thrust carries the exhaust's relative momentum). For
  rotation, L̇ = τ − C_jd ω⊥ with C_jd = |ṁ|(x_nozzle − x_cg)²: the exhaust carries away the
  angular momentum of the mass it takes from the nozzle, so with ω = I⁻¹L the net effect
  is the textbook I ω̇ = τ − |ṁ|(l_ne² − l_cc²) ω (Mandell 1973); about the axis the
  exhaust takes its own roll momentum (L̇_axial = İzz ω_axial), leaving the roll rate as is.
* On the rail, motion is constrained along it (force projected on the rail, no torque),
  and the pad holds the rocket until the force along the rail is upward.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rocketsim.aero.compressibility import drag_compressibility, normal_force_compressibility
from rocketsim.flight.tables import bilinear, interp_column, interp_row

# Parameter vector layout of the 6-DOF phase.
P_AREF = 0          # reference area, m²
P_LREF = 1          # Reynolds length (rocket length), m
P_CNA = 2           # normal-force slope, 1/rad (multipliers applied)
P_XCP = 3           # centre of pressure from the nose tip, m
P_CNA_SPREAD = 4    # Σ CNa_i (x_i − x_cp)², m² (pitch damping beyond the CP term)
P_THRUST_MULT = 5   # thrust multiplier
P_T_IGNITION = 6    # flight time at which the time table's t = 0 falls, s
P_SITE_ALT = 7      # pad altitude above mean sea level, m
P_RAIL_LEN = 8      # rail length, m
P_RAIL_DIR = 9      # 9, 10, 11: unit vector up the rail
P_RAIL_ORIGIN = 12  # 12, 13, 14: position at the start of the rail
P_ON_RAIL = 15      # 1.0 while constrained to the rail
P_DRAG_MODE = 16    # 0 DATCOM table, 1 constant Cd, 2 Cd(Mach) table(s)
P_CD_MULT = 17      # drag multiplier
P_CD_CONST = 18     # constant Cd for mode 1
P_G0 = 19           # gravity at mean sea level, m/s²
P_R_EARTH = 20      # Earth radius for g(h), m
P_PARA_TIME0 = 21   # (3-DOF) unused in 6-DOF
P_MASS = 22         # (3-DOF) stage mass, kg
N_PARAMS = 24

#: Columns of the diagnostics vector filled by :func:`evaluate6` (flight variables).
D_AXIS = 0          # 0..2 rocket axis (world)
D_VEL = 3           # 3..5 ground velocity
D_OMEGA = 6         # 6..8 angular velocity (world)
D_ACC = 9           # 9..11 linear acceleration
D_ALPHA = 15        # angle of attack at the CG, rad
D_ALPHA_CP = 16     # angle of attack at the CP, rad
D_LEVER = 17        # moment arm x_cp − x_cg, m
D_FORCE = 18        # 18..20 total force, N
D_TORQUE = 21       # 21..23 total moment, N·m
D_THRUST = 24
D_MASS = 25
D_CG = 26
D_INERTIA = 27      # 27..29 Ixx, Iyy, Izz
D_WIND = 30         # 30..32 air velocity
D_RHO = 33
D_TEMP = 34
D_MACH = 35
D_CD = 36
D_RE = 37
D_QDYN = 38
N_DIAG = 40

GAS_CONSTANT_AIR = 287.05287  # J/(kg·K), USSA 1976 R*/M0
GAMMA_AIR = 1.4


@njit(cache=True)
def gravity(g0: float, r_earth: float, altitude_asl: float) -> float:
    """Inverse-square gravity at ``altitude_asl`` m above mean sea level, m/s²."""
    k = r_earth / (r_earth + altitude_asl)
    return g0 * k * k


@njit(cache=True)
def sutherland_viscosity(temperature: float) -> float:
    """Dynamic viscosity of air, Pa·s (Sutherland's law, USSA 1976 constants)."""
    return 1.458e-6 * temperature**1.5 / (temperature + 110.4)


@njit(cache=True)
def rotation(q0: float, q1: float, q2: float, q3: float, r: np.ndarray) -> None:
    """Fill 3×3 ``r`` with R(q) for a unit, scalar-first quaternion (body→world)."""
    r[0, 0] = 1.0 - 2.0 * (q2 * q2 + q3 * q3)
    r[0, 1] = 2.0 * (q1 * q2 - q0 * q3)
    r[0, 2] = 2.0 * (q1 * q3 + q0 * q2)
    r[1, 0] = 2.0 * (q1 * q2 + q0 * q3)
    r[1, 1] = 1.0 - 2.0 * (q1 * q1 + q3 * q3)
    r[1, 2] = 2.0 * (q2 * q3 - q0 * q1)
    r[2, 0] = 2.0 * (q1 * q3 - q0 * q2)
    r[2, 1] = 2.0 * (q2 * q3 + q0 * q1)
    r[2, 2] = 1.0 - 2.0 * (q1 * q1 + q2 * q2)


@njit(cache=True)
def _angle(v: np.ndarray, axis: np.ndarray) -> float:
    speed = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    if speed < 1e-12:
        return 0.0
    c = (v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2]) / speed
    return math.acos(min(1.0, max(-1.0, c)))


@njit(cache=True)
def drag_coefficient(p, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, alpha, reynolds, mach, burning) -> float:
    """Axial drag coefficient for the current flow (see module docstring)."""
    mode = int(p[P_DRAG_MODE])
    if mode == 1:
        return p[P_CD_CONST] * p[P_CD_MULT]
    if mode == 2:
        table = mach_cd_on if (burning and mach_cd_on.shape[0] > 1) else mach_cd
        return interp_column(table, mach, 1) * p[P_CD_MULT]
    log_re = math.log10(max(reynolds, 1.0))
    return bilinear(drag_alpha, drag_logre, drag_cd, alpha, log_re) * drag_compressibility(mach) * p[P_CD_MULT]


@njit(cache=True)
def evaluate6(t, y, dy, diag, p, timetable, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, atmos) -> None:
    """6-DOF derivative ``dy`` of state ``y`` at flight time ``t``; fills ``diag`` too."""
    row = np.empty(10)
    slope = np.empty(10)
    tt = t - p[P_T_IGNITION]
    interp_row(timetable, max(tt, 0.0), row, slope)
    burning = tt >= 0.0 and tt < timetable[timetable.shape[0] - 1, 0]
    thrust = row[0] * p[P_THRUST_MULT] if burning else 0.0
    mass = row[1]
    mdot = slope[1] if burning else 0.0
    inertia = (row[2], row[3], row[4])
    idot = (slope[2], slope[3], slope[4]) if burning else (0.0, 0.0, 0.0)
    cg = row[8]
    c_jd = row[9] if burning else 0.0

    qn = math.sqrt(y[3] * y[3] + y[4] * y[4] + y[5] * y[5] + y[6] * y[6])
    q0, q1, q2, q3 = y[3] / qn, y[4] / qn, y[5] / qn, y[6] / qn
    r = np.empty((3, 3))
    rotation(q0, q1, q2, q3, r)
    axis = np.array([r[0, 2], r[1, 2], r[2, 2]])
    u = np.array([y[7] / mass, y[8] / mass, y[9] / mass])

    altitude = y[2] + p[P_SITE_ALT]
    atm = np.empty(5)
    atm_slope = np.empty(5)
    interp_row(atmos, altitude, atm, atm_slope)
    wind = np.array([atm[0], atm[1], atm[2]])
    rho = atm[3]
    temperature = atm[4]
    g = gravity(p[P_G0], p[P_R_EARTH], altitude)

    on_rail = p[P_ON_RAIL] > 0.5
    # Angular velocity ω = R I_b⁻¹ Rᵀ L (PHYSICS §1); zero while the rail holds attitude.
    omega = np.zeros(3)
    if not on_rail:
        lb = r.T @ np.array([y[10], y[11], y[12]])
        omega = r @ np.array([lb[0] / inertia[0], lb[1] / inertia[1], lb[2] / inertia[2]])

    v = u - wind
    speed = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    sound = math.sqrt(GAMMA_AIR * GAS_CONSTANT_AIR * temperature)
    mach = speed / sound
    reynolds = rho * speed * p[P_LREF] / sutherland_viscosity(temperature)
    qdyn = 0.5 * rho * speed * speed
    alpha = _angle(v, axis)

    lever = p[P_XCP] - cg
    r_cp = -lever * axis
    v_cp = v + np.cross(omega, r_cp)
    speed_cp = math.sqrt(v_cp[0] ** 2 + v_cp[1] ** 2 + v_cp[2] ** 2)
    alpha_cp = _angle(v_cp, axis)

    cd = drag_coefficient(p, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, alpha, reynolds, mach, burning)
    cos_alpha = math.cos(alpha)
    force = (thrust - cd * qdyn * p[P_AREF] * cos_alpha) * axis
    force[2] -= mass * g

    torque = np.zeros(3)
    k_n = normal_force_compressibility(mach)
    v_axial = v_cp[0] * axis[0] + v_cp[1] * axis[1] + v_cp[2] * axis[2]
    v_perp = v_cp - v_axial * axis
    perp = math.sqrt(v_perp[0] ** 2 + v_perp[1] ** 2 + v_perp[2] ** 2)
    if perp > 1e-12 and speed_cp > 1e-12:
        f_normal = p[P_CNA] * k_n * 0.5 * rho * speed_cp * speed_cp * p[P_AREF] * (perp / speed_cp)
        normal = (-f_normal / perp) * v_perp
        force += normal
        torque += np.cross(r_cp, normal)
    omega_axial = omega[0] * axis[0] + omega[1] * axis[1] + omega[2] * axis[2]
    omega_perp = omega - omega_axial * axis
    damping = 0.5 * rho * speed * p[P_AREF] * p[P_CNA_SPREAD] * k_n + c_jd
    torque -= damping * omega_perp

    dp = force + mdot * u
    # About the axis the exhaust leaves with (about) the propellant's own roll angular
    # momentum, so the roll rate is not changed by the burn: L̇_axial = İzz·ω_axial.
    # Transverse: −C_jd ω⊥ above is the whole exhaust effect (see timetable docstring).
    dl = torque + (idot[2] * omega_axial) * axis
    if on_rail:
        d = np.array([p[P_RAIL_DIR], p[P_RAIL_DIR + 1], p[P_RAIL_DIR + 2]])
        along = dp[0] * d[0] + dp[1] * d[1] + dp[2] * d[2]
        u_along = u[0] * d[0] + u[1] * d[1] + u[2] * d[2]
        if along <= 0.0 and u_along <= 1e-9:
            along = 0.0  # the pad holds the rocket until the push up the rail wins
        dp = along * d
        force = dp - mdot * u
        dl = np.zeros(3)
        torque = np.zeros(3)

    dy[0], dy[1], dy[2] = u[0], u[1], u[2]
    # q̇ = ½ (0, ω) ⊗ q (PHYSICS §1).
    dy[3] = -0.5 * (omega[0] * q1 + omega[1] * q2 + omega[2] * q3)
    dy[4] = 0.5 * (q0 * omega[0] + omega[1] * q3 - omega[2] * q2)
    dy[5] = 0.5 * (q0 * omega[1] + omega[2] * q1 - omega[0] * q3)
    dy[6] = 0.5 * (q0 * omega[2] + omega[0] * q2 - omega[1] * q1)
    for k in range(3):
        dy[7 + k] = dp[k]
        dy[10 + k] = dl[k]
        diag[D_AXIS + k] = axis[k]
        diag[D_VEL + k] = u[k]
        diag[D_OMEGA + k] = omega[k]
        diag[D_ACC + k] = force[k] / mass
        diag[D_FORCE + k] = force[k]
        diag[D_TORQUE + k] = torque[k]
        diag[D_WIND + k] = wind[k]
        diag[D_INERTIA + k] = inertia[k]
    diag[D_ALPHA] = alpha
    diag[D_ALPHA_CP] = alpha_cp
    diag[D_LEVER] = lever
    diag[D_THRUST] = thrust
    diag[D_MASS] = mass
    diag[D_CG] = cg
    diag[D_RHO] = rho
    diag[D_TEMP] = temperature
    diag[D_MACH] = mach
    diag[D_CD] = cd
    diag[D_RE] = reynolds
    diag[D_QDYN] = qdyn


@njit(cache=True)
def canopy_drag_area(t: float, canopies: np.ndarray) -> float:
    """Total Cd·S (m²) of the open canopies at time t; rows (t_open, lag, cd_s).

    A canopy's drag area grows linearly from 0 to full over its ``lag`` seconds.
    """
    total = 0.0
    for i in range(canopies.shape[0]):
        since = t - canopies[i, 0]
        if since < 0.0:
            continue
        lag = canopies[i, 1]
        fraction = 1.0 if lag <= 0.0 else min(1.0, since / lag)
        total += canopies[i, 2] * fraction
    return total


@njit(cache=True)
def evaluate3(t, y, dy, diag, p, canopies, atmos) -> None:
    """3-DOF derivative of a stage under canopy: drag −Cd·S·½ρ|V|V and gravity."""
    mass = p[P_MASS]
    altitude = y[2] + p[P_SITE_ALT]
    atm = np.empty(5)
    atm_slope = np.empty(5)
    interp_row(atmos, altitude, atm, atm_slope)
    u0, u1, u2 = y[3] / mass, y[4] / mass, y[5] / mass
    v0, v1, v2 = u0 - atm[0], u1 - atm[1], u2 - atm[2]
    speed = math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
    k = 0.5 * atm[3] * speed * canopy_drag_area(t, canopies)
    g = gravity(p[P_G0], p[P_R_EARTH], altitude)
    dy[0], dy[1], dy[2] = u0, u1, u2
    dy[3] = -k * v0
    dy[4] = -k * v1
    dy[5] = -k * v2 - mass * g
    diag[D_VEL], diag[D_VEL + 1], diag[D_VEL + 2] = u0, u1, u2
    diag[D_FORCE], diag[D_FORCE + 1], diag[D_FORCE + 2] = dy[3], dy[4], dy[5]
    diag[D_MASS] = mass
    diag[D_RHO] = atm[3]
    diag[D_TEMP] = atm[4]
    diag[D_WIND], diag[D_WIND + 1], diag[D_WIND + 2] = atm[0], atm[1], atm[2]
