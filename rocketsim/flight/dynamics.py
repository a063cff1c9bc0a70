"""Equations of motion, compiled with numba: the pure derivative functions of the flight.

6-DOF state (13): position X (world, m, from the pad), attitude quaternion q (scalar
first, body→world), linear momentum P (world, kg·m/s), angular momentum L (world,
kg·m²/s) — manual §4. 3-DOF state (6): X and P of a stage under canopy.

The functions only read precomputed tables (mass/inertia/thrust vs time, drag vs α and
Reynolds, the atmosphere vs altitude) and a parameter vector laid out as the ``P_*``
indices of ``rocketsim.flight.layout``; they never allocate tables or touch Python objects. Forces and moments
(manual §4, with the toolbox's faults noted below fixed):

* air-relative velocity V = U − W, where W is the air's velocity (the wind, docs/atmosphere.md);
* thrust along the axis, and the moment of off-axis thrust (a single off-axis motor, a
  cluster lit unevenly; INTAB1 columns 11–12, body axes); gravity g0·(R/(R+h))² with h above mean sea level;
* drag from the DATCOM table Cd(α, Re) with compressibility K_D(M)
  (``rocketsim.aero.compressibility``): the zero-α part −Cd0·K_D·½ρ|V|²·A·cos α along the
  axis (it opposes the axial airspeed, not the ground speed as in the toolbox); the rise
  Cd(α) − Cd0 (Mandell's crossflow terms, α folded to [0, π/2] so tail-first flight is
  covered) as drag against the airspeed. An override Cd is used as given, along the axis.
  The crossflow rise overlaps the normal force's own induced drag, as in the toolbox; it
  matters only at large α (tumbling, ballistic descent), where crossflow dominates anyway;
* normal force CNa·K_N(M)·½ρ|V_cp|²·A·sin α_cp at the CP, where V_cp = V + ω × r_cp is
  the air velocity seen at the CP: this carries the aerodynamic damping;
* a pitch-damping moment −½ρ|V|A·Σ CNa_i (x_i − x̄_cp)²·ω⊥, the part of the Barrowman
  damping sum Σ CNa_i (x_i − x_cg)² that a single force at the CP leaves out (it equals
  the whole sum minus CNa·(x_cp − x_cg)², which the CP term already contains);
* jet damping −C_jd·ω⊥ (INTAB1 column 11, Mandell 1973);
* variable mass: Ṗ = F + ṁU, so burning propellant does not speed the rocket up by
  itself (the thrust carries the exhaust's relative momentum). For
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
from numba.extending import register_jitable

from rocketsim.aero import compressibility
from rocketsim.aero.buildup import incidence
from rocketsim.aero.buildup.incidence import axial_drag_factor
from rocketsim.aero.compressibility import drag_compressibility, normal_force_compressibility
from rocketsim.aero.interface import DRAG_CONSTANT, DRAG_MACH_RE_TABLE, DRAG_MACH_TABLE, NF_MACH_ROWS
from rocketsim.flight.tables import atmosphere_at, bilinear_at, interp_column, lerp_row, row_weights, segment, zero_and_alpha
from rocketsim.flight.layout import (  # noqa: F401  (re-exported for the kernel's readers)
    P_AREF,
    P_LREF,
    P_CNA,
    P_XCP,
    P_CNA_SPREAD,
    P_THRUST_MULT,
    P_T_IGNITION,
    P_SITE_ALT,
    P_RAIL_LEN,
    P_RAIL_DIR,
    P_RAIL_ORIGIN,
    P_ON_RAIL,
    P_DRAG_MODE,
    P_CD_MULT,
    P_CD_CONST,
    P_G0,
    P_R_EARTH,
    P_NF_MODE,
    P_CROSS_CN,
    P_CROSS_X,
    P_MASS,
    N_PARAMS,
    D_AXIS,
    D_VEL,
    D_OMEGA,
    D_ACC,
    D_ALPHA,
    D_ALPHA_CP,
    D_LEVER,
    D_FORCE,
    D_TORQUE,
    D_THRUST,
    D_MASS,
    D_CG,
    D_INERTIA,
    D_WIND,
    D_RHO,
    D_TEMP,
    D_MACH,
    D_CD,
    D_RE,
    D_QDYN,
    N_DIAG,
)

GAS_CONSTANT_AIR = 287.05287  # J/(kg·K), USSA 1976 R*/M0
GAMMA_AIR = 1.4


# The aerodynamic helpers are plain Python in their own modules (which import no numba, so
# that the flight code around the compiled kernel loads without numba); registering them
# lets the kernel's functions call them, compiled in.
for _function in (*compressibility.KERNEL_FUNCTIONS, *incidence.KERNEL_FUNCTIONS):
    register_jitable(_function)


@njit(cache=True, error_model="numpy")
def gravity(g0: float, r_earth: float, altitude_asl: float) -> float:
    """Inverse-square gravity at ``altitude_asl`` m above mean sea level, m/s²."""
    k = r_earth / (r_earth + altitude_asl)
    return g0 * k * k


@njit(cache=True, error_model="numpy")
def sutherland_viscosity(temperature: float) -> float:
    """Dynamic viscosity of air, Pa·s (Sutherland's law, USSA 1976 constants)."""
    return 1.458e-6 * temperature**1.5 / (temperature + 110.4)


@njit(cache=True, error_model="numpy")
def drag_coefficients(p, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, alpha, reynolds, mach, burning):
    """(Cd at α = 0, Cd at α) for the current flow, multipliers and compressibility applied.

    ``alpha`` is folded to [0, π/2] (a body flying tail first sees the same crossflow as
    nose first). An override Cd (a constant or a Cd(Mach) table) has no α dependence: both
    values are equal.
    """
    mode = int(p[P_DRAG_MODE])
    if mode == DRAG_CONSTANT:
        cd = p[P_CD_CONST] * p[P_CD_MULT]
        return cd, cd
    if mode == DRAG_MACH_TABLE:
        table = mach_cd_on if (burning and mach_cd_on.shape[0] > 1) else mach_cd
        cd = interp_column(table, mach, 1) * p[P_CD_MULT]
        return cd, cd
    log_re = math.log10(max(reynolds, 1.0))
    k = drag_compressibility(mach) * p[P_CD_MULT]
    cd0, cd = zero_and_alpha(drag_alpha, drag_logre, drag_cd, min(alpha, math.pi - alpha), log_re)
    return cd0 * k, cd * k


@njit(cache=True, error_model="numpy")
def buildup_drag(p, i_mach, u_mach, aero_logre, aero_cd, alpha, reynolds, mach, power_on):
    """Axial drag coefficient of the build-up model (``aero.model = "buildup"``): C_D0 from
    the (Mach, log10 Re) table — power on (motor burning) or off — at the Mach weights
    (``tables.row_weights``), times the axial factor at incidence
    (``rocketsim.aero.buildup.incidence``), times the Monte Carlo multiplier."""
    plane = 1 if power_on else 0
    cd0 = bilinear_at(aero_cd, plane, i_mach, u_mach, aero_logre, math.log10(max(reynolds, 1.0)))
    return cd0 * axial_drag_factor(alpha, mach) * p[P_CD_MULT]


@njit(cache=True, inline="always")
def _cross(a0, a1, a2, b0, b1, b2):
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(cache=True, error_model="numpy", inline="always")
def evaluate6(t, y, dy, diag, p, timetable, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, aero_rows, aero_logre,
              aero_cd, atmos) -> None:
    """6-DOF derivative ``dy`` of state ``y`` at flight time ``t``; fills ``diag`` too.

    Written with scalars only (no temporary arrays): this is the innermost loop.
    """
    # --- time table (INTAB1) at the motor's own clock
    tt = t - p[P_T_IGNITION]
    n_rows = timetable.shape[0]
    burning = tt >= 0.0 and tt < timetable[n_rows - 1, 0]
    i = segment(timetable, max(tt, 0.0))
    if i < 0 or i >= n_rows - 1:
        k = 0 if i < 0 else n_rows - 1
        w, j = 0.0, k
        inv_dt = 0.0
    else:
        k, j = i, i + 1
        inv_dt = 1.0 / (timetable[j, 0] - timetable[k, 0])
        w = (max(tt, 0.0) - timetable[k, 0]) * inv_dt
    thrust = (timetable[k, 1] + w * (timetable[j, 1] - timetable[k, 1])) * p[P_THRUST_MULT] if burning else 0.0
    mass = timetable[k, 2] + w * (timetable[j, 2] - timetable[k, 2])
    mdot = (timetable[j, 2] - timetable[k, 2]) * inv_dt if burning else 0.0
    ixx = timetable[k, 3] + w * (timetable[j, 3] - timetable[k, 3])
    iyy = timetable[k, 4] + w * (timetable[j, 4] - timetable[k, 4])
    izz = timetable[k, 5] + w * (timetable[j, 5] - timetable[k, 5])
    izz_dot = (timetable[j, 5] - timetable[k, 5]) * inv_dt if burning else 0.0
    cg = timetable[k, 9] + w * (timetable[j, 9] - timetable[k, 9])
    c_jd = timetable[k, 10] + w * (timetable[j, 10] - timetable[k, 10]) if burning else 0.0
    # Thrust moment of off-axis motors about the CG, body axes (INTAB1 columns 11, 12).
    m_bx = m_by = 0.0
    if burning:
        m_bx = (timetable[k, 11] + w * (timetable[j, 11] - timetable[k, 11])) * p[P_THRUST_MULT]
        m_by = (timetable[k, 12] + w * (timetable[j, 12] - timetable[k, 12])) * p[P_THRUST_MULT]

    # --- attitude: R(q) columns; the body axis is the third column
    qn = math.sqrt(y[3] * y[3] + y[4] * y[4] + y[5] * y[5] + y[6] * y[6])
    q0, q1, q2, q3 = y[3] / qn, y[4] / qn, y[5] / qn, y[6] / qn
    r00 = 1.0 - 2.0 * (q2 * q2 + q3 * q3)
    r01 = 2.0 * (q1 * q2 - q0 * q3)
    r02 = 2.0 * (q1 * q3 + q0 * q2)
    r10 = 2.0 * (q1 * q2 + q0 * q3)
    r11 = 1.0 - 2.0 * (q1 * q1 + q3 * q3)
    r12 = 2.0 * (q2 * q3 - q0 * q1)
    r20 = 2.0 * (q1 * q3 - q0 * q2)
    r21 = 2.0 * (q2 * q3 + q0 * q1)
    r22 = 1.0 - 2.0 * (q1 * q1 + q2 * q2)
    ax, ay, az = r02, r12, r22
    ux, uy, uz = y[7] / mass, y[8] / mass, y[9] / mass

    # --- atmosphere at the altitude above mean sea level
    altitude = y[2] + p[P_SITE_ALT]
    wx, wy, wz, rho, temperature = atmosphere_at(atmos, altitude)
    g = gravity(p[P_G0], p[P_R_EARTH], altitude)

    on_rail = p[P_ON_RAIL] > 0.5
    # Angular velocity ω = R I_b⁻¹ Rᵀ L; zero while the rail holds attitude.
    ox = oy = oz = 0.0
    if not on_rail:
        lb0 = (r00 * y[10] + r10 * y[11] + r20 * y[12]) / ixx
        lb1 = (r01 * y[10] + r11 * y[11] + r21 * y[12]) / iyy
        lb2 = (r02 * y[10] + r12 * y[11] + r22 * y[12]) / izz
        ox = r00 * lb0 + r01 * lb1 + r02 * lb2
        oy = r10 * lb0 + r11 * lb1 + r12 * lb2
        oz = r20 * lb0 + r21 * lb1 + r22 * lb2

    vx, vy, vz = ux - wx, uy - wy, uz - wz
    speed = math.sqrt(vx * vx + vy * vy + vz * vz)
    mach = speed / math.sqrt(GAMMA_AIR * GAS_CONSTANT_AIR * temperature)
    reynolds = rho * speed * p[P_LREF] / sutherland_viscosity(temperature)
    qdyn = 0.5 * rho * speed * speed
    cos_alpha = 1.0 if speed < 1e-12 else min(1.0, max(-1.0, (vx * ax + vy * ay + vz * az) / speed))
    alpha = math.acos(cos_alpha)

    # --- the CP: fixed (Barrowman) or moving with Mach (build-up rows: mach, CNa, Xcp, spread)
    buildup_nf = int(p[P_NF_MODE]) == NF_MACH_ROWS
    i_mach, u_mach = row_weights(aero_rows, mach)  # one Mach search for every build-up table
    if buildup_nf:
        cna = lerp_row(aero_rows, i_mach, u_mach, 1)
        x_cp = lerp_row(aero_rows, i_mach, u_mach, 2)
        spread = lerp_row(aero_rows, i_mach, u_mach, 3)
        k_n = 1.0
    else:
        cna, x_cp, spread = p[P_CNA], p[P_XCP], p[P_CNA_SPREAD]
        k_n = normal_force_compressibility(mach)
    # --- air velocity seen at the CP: V + ω × r_cp, r_cp = −(x_cp − x_cg)·axis
    lever = x_cp - cg
    cx, cy, cz = _cross(ox, oy, oz, -lever * ax, -lever * ay, -lever * az)
    vcx, vcy, vcz = vx + cx, vy + cy, vz + cz
    speed_cp = math.sqrt(vcx * vcx + vcy * vcy + vcz * vcz)
    v_axial = vcx * ax + vcy * ay + vcz * az
    alpha_cp = 0.0 if speed_cp < 1e-12 else math.acos(min(1.0, max(-1.0, v_axial / speed_cp)))

    power_on = burning and thrust > 0.0
    if int(p[P_DRAG_MODE]) == DRAG_MACH_RE_TABLE:
        # Build-up: the axial coefficient C_D0(M, Re)·f(α) along the axis, against the
        # axial airspeed (f folds tail-first flight); large-α drag is the crossflow normal
        # force below, so nothing acts along the airspeed itself.
        cd = buildup_drag(p, i_mach, u_mach, aero_logre, aero_cd, alpha, reynolds, mach, power_on)
        axial = thrust - cd * qdyn * p[P_AREF] * (1.0 if cos_alpha >= 0.0 else -1.0)
        fx, fy, fz = axial * ax, axial * ay, axial * az - mass * g
    else:
        cd0, cd = drag_coefficients(p, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, alpha, reynolds, mach,
                                    power_on)
        # Cd0 acts along the axis against the axial airspeed; the rise of Cd with α (DATCOM's
        # crossflow terms) is drag, so it acts against the airspeed itself.
        axial = thrust - cd0 * qdyn * p[P_AREF] * cos_alpha
        fx, fy, fz = axial * ax, axial * ay, axial * az - mass * g
        if speed > 1e-12 and cd > cd0:
            rise = (cd - cd0) * qdyn * p[P_AREF] / speed
            fx, fy, fz = fx - rise * vx, fy - rise * vy, fz - rise * vz

    tx = ty = tz = 0.0
    px_, py_, pz_ = vcx - v_axial * ax, vcy - v_axial * ay, vcz - v_axial * az
    perp = math.sqrt(px_ * px_ + py_ * py_ + pz_ * pz_)
    if perp > 1e-12 and speed_cp > 1e-12:
        q_cp = 0.5 * rho * speed_cp * speed_cp * p[P_AREF]
        sin_a = perp / speed_cp
        f_normal = cna * k_n * 0.5 * rho * speed_cp * speed_cp * p[P_AREF] * sin_a
        nx, ny, nz = -f_normal * px_ / perp, -f_normal * py_ / perp, -f_normal * pz_ / perp
        fx, fy, fz = fx + nx, fy + ny, fz + nz
        tx, ty, tz = _cross(-lever * ax, -lever * ay, -lever * az, nx, ny, nz)
        if buildup_nf and p[P_CROSS_CN] > 0.0:
            # Body crossflow lift at large α, C_N = K·(A_plan/A_ref)·sin²α at the planform
            # centroid (Niskanen 2009 eq. 3.26, after Galejs), in the same plane.
            f_cross = p[P_CROSS_CN] * q_cp * sin_a * sin_a
            cxn, cyn, czn = -f_cross * px_ / perp, -f_cross * py_ / perp, -f_cross * pz_ / perp
            arm = p[P_CROSS_X] - cg
            fx, fy, fz = fx + cxn, fy + cyn, fz + czn
            t2x, t2y, t2z = _cross(-arm * ax, -arm * ay, -arm * az, cxn, cyn, czn)
            tx, ty, tz = tx + t2x, ty + t2y, tz + t2z
    omega_axial = ox * ax + oy * ay + oz * az
    opx, opy, opz = ox - omega_axial * ax, oy - omega_axial * ay, oz - omega_axial * az
    damping = 0.5 * rho * speed * p[P_AREF] * spread * k_n + c_jd
    tx, ty, tz = tx - damping * opx, ty - damping * opy, tz - damping * opz
    if m_bx != 0.0 or m_by != 0.0:
        # body → world: the body x and y axes are R's first two columns
        tx += r00 * m_bx + r01 * m_by
        ty += r10 * m_bx + r11 * m_by
        tz += r20 * m_bx + r21 * m_by

    dpx, dpy, dpz = fx + mdot * ux, fy + mdot * uy, fz + mdot * uz
    # About the axis the exhaust leaves with (about) the propellant's own roll angular
    # momentum, so the roll rate is not changed by the burn: L̇_axial = İzz·ω_axial.
    # Transverse: −C_jd ω⊥ above is the whole exhaust effect (see timetable docstring).
    roll = izz_dot * omega_axial
    dlx, dly, dlz = tx + roll * ax, ty + roll * ay, tz + roll * az
    if on_rail:
        dx, dyr, dz = p[P_RAIL_DIR], p[P_RAIL_DIR + 1], p[P_RAIL_DIR + 2]
        along = dpx * dx + dpy * dyr + dpz * dz
        if along <= 0.0 and ux * dx + uy * dyr + uz * dz <= 1e-9:
            along = 0.0  # the pad holds the rocket until the push up the rail wins
        dpx, dpy, dpz = along * dx, along * dyr, along * dz
        fx, fy, fz = dpx - mdot * ux, dpy - mdot * uy, dpz - mdot * uz
        dlx = dly = dlz = 0.0
        tx = ty = tz = 0.0

    dy[0], dy[1], dy[2] = ux, uy, uz
    # q̇ = ½ (0, ω) ⊗ q.
    dy[3] = -0.5 * (ox * q1 + oy * q2 + oz * q3)
    dy[4] = 0.5 * (q0 * ox + oy * q3 - oz * q2)
    dy[5] = 0.5 * (q0 * oy + oz * q1 - ox * q3)
    dy[6] = 0.5 * (q0 * oz + ox * q2 - oy * q1)
    dy[7], dy[8], dy[9] = dpx, dpy, dpz
    dy[10], dy[11], dy[12] = dlx, dly, dlz
    if diag.shape[0] == 0:
        return
    diag[D_AXIS], diag[D_AXIS + 1], diag[D_AXIS + 2] = ax, ay, az
    diag[D_VEL], diag[D_VEL + 1], diag[D_VEL + 2] = ux, uy, uz
    diag[D_OMEGA], diag[D_OMEGA + 1], diag[D_OMEGA + 2] = ox, oy, oz
    diag[D_ACC], diag[D_ACC + 1], diag[D_ACC + 2] = fx / mass, fy / mass, fz / mass
    diag[D_FORCE], diag[D_FORCE + 1], diag[D_FORCE + 2] = fx, fy, fz
    diag[D_TORQUE], diag[D_TORQUE + 1], diag[D_TORQUE + 2] = tx, ty, tz
    diag[D_WIND], diag[D_WIND + 1], diag[D_WIND + 2] = wx, wy, wz
    diag[D_INERTIA], diag[D_INERTIA + 1], diag[D_INERTIA + 2] = ixx, iyy, izz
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


@njit(cache=True, error_model="numpy")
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


@njit(cache=True, error_model="numpy", inline="always")
def evaluate3(t, y, dy, diag, p, canopies, atmos) -> None:
    """3-DOF derivative of a stage under canopy: drag −Cd·S·½ρ|V|V and gravity."""
    mass = p[P_MASS]
    altitude = y[2] + p[P_SITE_ALT]
    wx, wy, wz, rho, temperature = atmosphere_at(atmos, altitude)
    u0, u1, u2 = y[3] / mass, y[4] / mass, y[5] / mass
    v0, v1, v2 = u0 - wx, u1 - wy, u2 - wz
    speed = math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
    k = 0.5 * rho * speed * canopy_drag_area(t, canopies)
    g = gravity(p[P_G0], p[P_R_EARTH], altitude)
    dy[0], dy[1], dy[2] = u0, u1, u2
    dy[3] = -k * v0
    dy[4] = -k * v1
    dy[5] = -k * v2 - mass * g
    if diag.shape[0] == 0:
        return
    diag[D_VEL], diag[D_VEL + 1], diag[D_VEL + 2] = u0, u1, u2
    diag[D_ACC], diag[D_ACC + 1], diag[D_ACC + 2] = dy[3] / mass, dy[4] / mass, dy[5] / mass
    diag[D_FORCE], diag[D_FORCE + 1], diag[D_FORCE + 2] = dy[3], dy[4], dy[5]
    diag[D_MASS] = mass
    diag[D_RHO] = rho
    diag[D_TEMP] = temperature
    diag[D_WIND], diag[D_WIND + 1], diag[D_WIND + 2] = wx, wy, wz
