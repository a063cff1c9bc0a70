"""INTAB1, the time table of a stage (manual Table 6; PHYSICS.md §2).

Columns, in Table 6 order: time (s), thrust (N), mass (kg), Ixx, Iyy, Izz, Ixy, Ixz, Iyz
(kg·m², body axes through the current CG; z = rocket axis; products zero), CG (m from the
nose tip) and the jet-damping coefficient C_jd (kg·m²/s). The motor's own time grid is used
(t = 0 at ignition); between rows the table is linear, outside it the end rows are held.

Motor model (as CRS): a solid cylinder of the motor's current total mass, its length and
diameter, CG fixed at mid-length (``position + L/2``), parallel-axis shift to the current CG.

**Jet damping.** C_jd = ṁ · (x_nozzle − x_cg)², with x_nozzle = the motor's aft end and x_cg
the current total CG: the angular momentum the exhaust carries away per second per unit
rate of turn (Mandell, Caporaso & Bengen 1973, jet-damping moment coefficient
C_2R = ṁ (L_ne − L_cg)²; Niskanen 2009 §3 "propulsive damping"). It is meant for a kernel
whose state is the angular momentum L = I ω with I = I(t) from this table, and whose torque
includes −C_jd ω (PHYSICS.md §3.10). In that form the inertia loss İ ω is already carried by
ω = I⁻¹ L, so I ω̇ = τ − (C_jd + İ) ω: with İ < 0 this is the textbook net damping, the
nozzle term reduced by the propellant's own share (the ṁ(l_ne² − l_cc²) form). Using that
reduced form in an L-state kernel would count İ twice. CRS's ṁ (l_n − l_c)² ≈ ṁ (L_motor/2)² measures the nozzle from the
motor's CG rather than the rocket's, which is far too small (PHYSICS.md §2 [Q]).

ṁ at each row: the derivative of the manual §10 rule (propellant ejected in proportion to
impulse), ṁ = Δm · F(t) / I_total, when the motor's mass table follows that rule (the usual
case: it is then exact at every row and 0 at ignition and burnout); otherwise the central
difference of the mass table (one-sided at the ends), never negative. 0 after burnout.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocketsim.rocket.mass import MassProperties, cylinder_inertia
from rocketsim.rocket.motor import Motor, MotorMount, impulse_and_mass

COLUMNS: tuple[str, ...] = ("time_s", "thrust_n", "mass_kg", "ixx", "iyy", "izz", "ixy", "ixz", "iyz", "cg_m", "jet_damping")


@dataclass(frozen=True, eq=False)
class TimeTable:
    """INTAB1 as named arrays of equal length (units in the module docstring)."""

    time_s: np.ndarray
    thrust_n: np.ndarray
    mass_kg: np.ndarray
    ixx: np.ndarray
    iyy: np.ndarray
    izz: np.ndarray
    ixy: np.ndarray
    ixz: np.ndarray
    iyz: np.ndarray
    cg_m: np.ndarray
    jet_damping: np.ndarray

    def as_matrix(self) -> np.ndarray:
        """(n, 11) float array in Table 6 column order, C-contiguous, for the numba kernel."""
        return np.ascontiguousarray(np.column_stack([getattr(self, c) for c in COLUMNS]), dtype=float)

    def at(self, t: float | np.ndarray) -> np.ndarray:
        """Rows at time(s) ``t``: linear interpolation, end rows held outside the table.

        Returns shape (11,) for a scalar ``t`` and (len(t), 11) for an array.
        """
        tt = np.asarray(t, dtype=float)
        cols = [np.interp(tt, self.time_s, getattr(self, c)) if c != "time_s" else tt for c in COLUMNS]
        return np.stack(cols, axis=-1)


def mass_flow(motor: Motor) -> np.ndarray:
    """Mass flow ṁ ≥ 0 in kg/s at each point of the motor's curve (module docstring)."""
    t = np.asarray(motor.time_s, dtype=float)
    f = np.asarray(motor.thrust_n, dtype=float)
    m = np.asarray(motor.mass_kg, dtype=float)
    if len(t) < 2:
        return np.zeros_like(t)
    burnt = float(m[0] - m[-1])
    remaining, impulse = impulse_and_mass(t, f, burnt)
    if impulse > 0.0 and np.allclose(m - m[-1], remaining, rtol=1e-6, atol=1e-9 + 1e-6 * abs(burnt)):
        flow = np.maximum(burnt * f / impulse, 0.0)
    else:
        flow = np.maximum(-np.gradient(m, t), 0.0)
    flow[-1] = 0.0  # the last row is held after burnout
    return flow


def _combine(airframe: MassProperties, m_motor: np.ndarray, x_motor: float, ip_motor: np.ndarray, ir_motor: np.ndarray):
    """Total mass, CG, pitch and roll inertia of airframe + motor at each time."""
    mass = airframe.mass + m_motor
    cg = (airframe.mass * airframe.cg + m_motor * x_motor) / mass
    ixx = airframe.ixx + airframe.mass * (airframe.cg - cg) ** 2 + ip_motor + m_motor * (x_motor - cg) ** 2
    izz = airframe.izz + ir_motor
    return mass, cg, ixx, izz


def time_table(airframe: MassProperties, mount: MotorMount | None) -> TimeTable:
    """Build INTAB1 for a stage: its airframe (motor excluded) plus the motor, if any.

    Without a motor the table has one row at t = 0 with zero thrust and jet damping.
    """
    if mount is None:
        one = np.ones(1)
        zero = np.zeros(1)
        return TimeTable(zero, zero, airframe.mass * one, airframe.ixx * one, airframe.ixx * one,
                         airframe.izz * one, zero, zero, zero, airframe.cg * one, zero)
    motor = mount.motor
    t = np.asarray(motor.time_s, dtype=float)
    m_motor = np.asarray(motor.mass_kg, dtype=float)
    radius = motor.diameter_m / 2.0
    ip_motor, ir_motor = cylinder_inertia(m_motor, radius, motor.length_m)
    x_motor = mount.position + motor.length_m / 2.0
    mass, cg, ixx, izz = _combine(airframe, m_motor, x_motor, ip_motor, ir_motor)
    x_nozzle = mount.position + motor.length_m
    jet = mass_flow(motor) * (x_nozzle - cg) ** 2
    zeros = np.zeros_like(t)
    return TimeTable(t.copy(), np.asarray(motor.thrust_n, dtype=float).copy(), mass, ixx, ixx.copy(), izz,
                     zeros, zeros.copy(), zeros.copy(), cg, jet)
