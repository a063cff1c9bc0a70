"""INTAB1, the time table of a configuration (manual Table 6).

Columns, in Table 6 order: time (s), thrust (N), mass (kg), Ixx, Iyy, Izz, Ixy, Ixz, Iyz
(kg·m², body axes through the current CG; z = rocket axis; products zero), CG (m from the
nose tip) and the jet-damping coefficient C_jd (kg·m²/s); then two columns beyond the
manual's: the thrust's moment about the CG in body axes x and y (N·m), non-zero only when
off-axis motors burn unevenly (a single off-axis motor, an air-start of a cluster that
failed). One motor lit at the table's start uses the motor's own time grid (t = 0 at
ignition); several motors (clusters, air-starts, an upper stage's motor carried by the
stack) are merged on the union of their shifted grids, with a row just before each later
ignition so that a motor's thrust starts where its curve does. Between rows the table is
linear, outside it the end rows are held. ``TimeTable.start_s`` is the flight time of row 0.

Motor model (as CRS): a solid cylinder of the motor's current total mass, its length and
diameter, CG fixed at mid-length (``position + L/2``), parallel-axis shift to the current CG.
A motor not lit in this configuration (its ignition after the configuration's end, or a
failed air-start) is carried at its loaded mass. An off-axis motor at radius r adds m r² in
roll and m r²/2 in pitch (the roll average; exact for a symmetric cluster of ≥ 3); the CG is
kept on the axis.

**Jet damping.** C_jd = ṁ · (x_nozzle − x_cg)², with x_nozzle = the motor's aft end and x_cg
the current total CG: the angular momentum the exhaust carries away per second per unit
rate of turn (Mandell, Caporaso & Bengen 1973, jet-damping moment coefficient
C_2R = ṁ (L_ne − L_cg)²; Niskanen 2009 §3 "propulsive damping"). It is meant for a kernel
whose state is the angular momentum L = I ω with I = I(t) from this table, and whose torque
includes −C_jd ω (:mod:`rocketsim.flight.dynamics`). In that form the inertia loss İ ω is
already carried by ω = I⁻¹ L, so I ω̇ = τ − (C_jd + İ) ω: with İ < 0 this is the textbook
net damping, the nozzle term reduced by the propellant's own share (the ṁ(l_ne² − l_cc²)
form). Using that reduced form in an L-state kernel would count İ twice. CRS's
ṁ (l_n − l_c)² ≈ ṁ (L_motor/2)² measures the nozzle from the motor's CG rather than the
rocket's, which is far too small (a fault of CRS's table builder).

ṁ at each row: the derivative of the manual §10 rule (propellant ejected in proportion to
impulse), ṁ = Δm · F(t) / I_total, when the motor's mass table follows that rule (the usual
case: it is then exact at every row and 0 at ignition and burnout); otherwise the central
difference of the mass table (one-sided at the ends), never negative. 0 after burnout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketsim.arrays import sorted_unique
from rocketsim.body.mass import MassProperties, cylinder_inertia
from rocketsim.values.motor import Motor, MotorMount, impulse_and_mass

COLUMNS: tuple[str, ...] = ("time_s", "thrust_n", "mass_kg", "ixx", "iyy", "izz", "ixy", "ixz", "iyz", "cg_m", "jet_damping",
                             "thrust_moment_x", "thrust_moment_y")
#: The manual's own INTAB1 columns (Table 6), the first eleven.
MANUAL_COLUMNS = COLUMNS[:11]
#: Gap (s) between the zero-thrust row and a later motor's first row.
IGNITION_STEP_S = 1e-6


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
    thrust_moment_x: np.ndarray
    thrust_moment_y: np.ndarray
    start_s: float = 0.0

    def as_matrix(self) -> np.ndarray:
        """(n, 13) float array in :data:`COLUMNS` order, C-contiguous, for the numba kernel."""
        return np.ascontiguousarray(np.column_stack([getattr(self, c) for c in COLUMNS]), dtype=float)

    def at(self, t: float | np.ndarray) -> np.ndarray:
        """Rows at time(s) ``t``: linear interpolation, end rows held outside the table.

        ``t`` is on the table's own clock (0 at row 0). Returns shape (13,) for a scalar
        ``t`` and (len(t), 13) for an array.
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


@dataclass(frozen=True)
class LitMotor:
    """One motor of a configuration (one of a cluster's ``count``): its mount, its angle in
    the cluster (rad, from the body's +x axis), when it lights (flight time, s; ``inf``:
    not in this configuration) and a thrust multiplier (Monte Carlo)."""

    mount: MotorMount
    angle: float
    ignition_s: float
    thrust_mult: float = 1.0


def motor_instances(mount: MotorMount, ignition_s: float, thrust_mult: float = 1.0) -> list[LitMotor]:
    """The ``count`` motors of a mount at angles 2πk/count, all lit at ``ignition_s``."""
    return [LitMotor(mount, 2.0 * math.pi * k / mount.count, ignition_s, thrust_mult) for k in range(mount.count)]


def time_table(airframe: MassProperties, mount: MotorMount | None) -> TimeTable:
    """INTAB1 of a stage with one motor mount lit at t = 0 (or none): see :func:`merged_time_table`."""
    return merged_time_table(airframe, motor_instances(mount, 0.0) if mount is not None else [])


def _curve(motor: Motor) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    t = np.asarray(motor.time_s, dtype=float)
    return t, np.asarray(motor.thrust_n, dtype=float), np.asarray(motor.mass_kg, dtype=float), mass_flow(motor)


def _grid(lit: list[LitMotor], start: float) -> np.ndarray:
    """Row times on the table's clock: every lit motor's curve shifted to its ignition, and
    a row IGNITION_STEP_S before each ignition after the start."""
    pieces = []
    for m in lit:
        offset = m.ignition_s - start
        pieces.append(np.asarray(m.mount.motor.time_s, dtype=float) + offset if offset else np.asarray(m.mount.motor.time_s, dtype=float))
        if offset > IGNITION_STEP_S:
            pieces.append(np.array([offset - IGNITION_STEP_S]))
    return sorted_unique(np.concatenate(pieces))


def merged_time_table(airframe: MassProperties, motors: list[LitMotor]) -> TimeTable:
    """Build INTAB1 for a configuration: its airframe (motors excluded) plus its motors.

    Without a lit motor the table has one row (at the configuration's first flight time)
    with zero thrust and jet damping, every motor at its loaded mass.
    """
    if not motors:
        one, zero = np.ones(1), np.zeros(1)
        return TimeTable(zero, zero, airframe.mass * one, airframe.ixx * one, airframe.ixx * one,
                         airframe.izz * one, zero, zero, zero, airframe.cg * one, zero, zero, zero)
    lit = [m for m in motors if math.isfinite(m.ignition_s)]
    start = min((m.ignition_s for m in lit), default=0.0)
    t = _grid(lit, start) if lit else np.zeros(1)
    n = t.size
    zeros = np.zeros(n)
    thrust = zeros.copy()
    mass, moment_x, moment_y = np.full(n, airframe.mass), zeros.copy(), zeros.copy()
    first_moment = np.full(n, airframe.mass * airframe.cg)
    motor_rows = []
    for m in motors:
        motor, mount = m.mount.motor, m.mount
        x_motor = mount.position + motor.length_m / 2.0
        if math.isfinite(m.ignition_s):
            own = t - (m.ignition_s - start)
            tc, fc, mc, qc = _curve(motor)
            inside = (own >= tc[0]) & (own <= tc[-1])
            f = np.where(inside, np.interp(own, tc, fc), 0.0) * m.thrust_mult
            mm = np.interp(own, tc, mc, left=mc[0], right=mc[-1])
            q = np.where(inside, np.interp(own, tc, qc), 0.0)
        else:
            f, mm, q = zeros, np.full(n, motor.loaded_mass_kg), zeros
        thrust = thrust + f
        mass = mass + mm
        first_moment = first_moment + mm * x_motor
        # Thrust along +z at (r cos φ, r sin φ): moment r × F = (r sin φ·F, −r cos φ·F, 0).
        moment_x = moment_x + mount.radial_position * math.sin(m.angle) * f
        moment_y = moment_y - mount.radial_position * math.cos(m.angle) * f
        motor_rows.append((mm, x_motor, motor, mount.radial_position, q, mount.position + motor.length_m))
    cg = first_moment / mass
    ixx = airframe.ixx + airframe.mass * (airframe.cg - cg) ** 2
    izz = np.full(n, airframe.izz)
    jet = zeros.copy()
    for mm, x_motor, motor, radius, q, x_nozzle in motor_rows:
        ip, ir = cylinder_inertia(mm, motor.diameter_m / 2.0, motor.length_m)
        ixx = ixx + ip + mm * (x_motor - cg) ** 2 + mm * radius**2 / 2.0
        izz = izz + ir + mm * radius**2
        jet = jet + q * (x_nozzle - cg) ** 2
    return TimeTable(t, thrust, mass, ixx, ixx.copy(), izz, zeros, zeros.copy(), zeros.copy(), cg, jet,
                     moment_x, moment_y, start)
