"""The flight's data tables: ``Asc``, ``Des`` (manual §3.1) and the 39 flight variables
(manual §3.8, Table 5), as ``(headers, array)`` pairs, plus an atomic CSV writer.

Frames (docs/outputs.md): x east, y north, z up from the pad, m; quaternion scalar first,
body→world; linear momentum (kg·m/s) and angular momentum (kg·m²/s) in the world frame.
Every function is pure and reads only the stored solution of a
:class:`~rocketsim.flight.legs.Leg`; nothing is re-integrated.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from rocketsim.flight import layout as d
from rocketsim.flight.legs import Leg
from rocketsim.flight.phases import Segment
from rocketsim.atomic import atomic_open

ASCENT_HEADERS: tuple[str, ...] = (
    "time_s", "x_m", "y_m", "z_m", "q0", "q1", "q2", "q3",
    "px_kgmps", "py_kgmps", "pz_kgmps", "lx_kgm2ps", "ly_kgm2ps", "lz_kgm2ps",
)
DESCENT_HEADERS: tuple[str, ...] = ("time_s", "x_m", "y_m", "z_m", "px_kgmps", "py_kgmps", "pz_kgmps")


def _xyz(stem: str, unit: str) -> tuple[str, str, str]:
    return tuple(f"{stem}{c}{unit}" for c in "xyz")  # type: ignore[return-value]


#: Manual Table 5, in order, with units in the names. Vectors are world-frame components
#: (x east, y north, z up); the manual's θ, ϕ, ψ rates are ω's x, y, z components.
FLIGHT_VARIABLE_HEADERS: tuple[str, ...] = (
    "time_s", "x_m", "y_m", "z_m",                                   # 1-4 position
    "axis_x", "axis_y", "axis_z",                                    # 5-7 rocket axis (unit)
    "vx_mps", "vy_mps", "vz_mps",                                    # 8-10 ground velocity
    *_xyz("omega_", "_radps"),                                       # 11-13 angular velocity
    "ax_mps2", "ay_mps2", "az_mps2",                                 # 14-16 acceleration
    *_xyz("omega_dot_", "_radps2"),                                  # 17-19 angular acceleration
    "alpha_cg_rad", "alpha_cp_rad", "moment_arm_m",                  # 20-22
    "fx_n", "fy_n", "fz_n",                                          # 23-25 total force
    *_xyz("torque_", "_nm"),                                         # 26-28 total moment
    "thrust_n", "mass_kg", "cg_m",                                   # 29-31 (CG from the nose tip)
    "ixx_kgm2", "iyy_kgm2", "izz_kgm2",                              # 32-34 body principal axes
    "wind_x_mps", "wind_y_mps", "wind_z_mps",                        # 35-37 air velocity
    "density_kgm3", "temperature_k",                                 # 38-39
)


def _joined(parts: list[tuple[np.ndarray, np.ndarray]], width: int) -> np.ndarray:
    """Stack (t, rows) pieces in time order, dropping a piece's leading samples that are
    not later than the previous piece's last time (the shared sample at a phase join)."""
    out: list[np.ndarray] = []
    last = -np.inf
    for t, rows in parts:
        keep = t > last
        if np.any(keep):
            out.append(np.column_stack([t[keep], rows[keep]]))
            last = float(t[keep][-1])
    if not out:
        return np.zeros((0, width))
    return np.vstack(out)


def rigid_body_segments(leg: Leg) -> list[Segment]:
    """The leg's 6-DOF segments (rail, ascent, ballistic fall) in time order."""
    return sorted((s for s in leg.segments if s.kind == d.RIGID_BODY), key=lambda s: float(s.t[0]))


def canopy_segments(leg: Leg) -> list[Segment]:
    """The leg's 3-DOF (under canopy) segments in time order."""
    return sorted((s for s in leg.segments if s.kind == d.UNDER_CANOPY), key=lambda s: float(s.t[0]))


def ascent_table(leg: Leg) -> tuple[tuple[str, ...], np.ndarray]:
    """Manual ``Asc``: the 13-state rigid-body solution of every 6-DOF segment of ``leg``.

    Columns :data:`ASCENT_HEADERS` (s, m, unit quaternion, kg·m/s, kg·m²/s).
    """
    parts = [(s.t, s.y[:, 0:13]) for s in rigid_body_segments(leg)]
    return ASCENT_HEADERS, _joined(parts, len(ASCENT_HEADERS))


def descent_table(leg: Leg) -> tuple[tuple[str, ...], np.ndarray]:
    """Manual ``Des``: position and linear momentum under canopy (3-DOF segments).

    Columns :data:`DESCENT_HEADERS`; no rows when no canopy opened (ballistic failure).
    """
    parts = [(s.t, s.y[:, 0:6]) for s in canopy_segments(leg)]
    return DESCENT_HEADERS, _joined(parts, len(DESCENT_HEADERS))


def _rotation_matrices(q: np.ndarray) -> np.ndarray:
    """(n, 3, 3) body→world rotation matrices of scalar-first quaternions (normalised here)."""
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    q0, q1, q2, q3 = q.T
    return np.stack([
        np.stack([1 - 2 * (q2 * q2 + q3 * q3), 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)], axis=-1),
        np.stack([2 * (q1 * q2 + q0 * q3), 1 - 2 * (q1 * q1 + q3 * q3), 2 * (q2 * q3 - q0 * q1)], axis=-1),
        np.stack([2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), 1 - 2 * (q1 * q1 + q2 * q2)], axis=-1),
    ], axis=1)


def _inertia_rate(segment: Segment) -> np.ndarray:
    """(n, 3) d/dt of the body principal inertias (Ixx, Iyy, Izz), kg·m²/s.

    The kernel interpolates the time table linearly and holds it outside the burn, so the
    rate is the slope of the table interval that holds each sample, zero when not burning
    (as ``dynamics.evaluate6`` does).
    """
    table = segment.inputs.timetable
    tt = segment.t - segment.inputs.params[d.P_T_IGNITION]
    times = table[:, 0]
    out = np.zeros((tt.size, 3))
    if times.size < 2:
        return out
    burning = (tt >= 0.0) & (tt < times[-1])
    i = np.clip(np.searchsorted(times, tt, side="right") - 1, 0, times.size - 2)
    slope = np.diff(table[:, 3:6], axis=0) / np.diff(times)[:, None]
    out[burning] = slope[i[burning]]
    return out


def angular_acceleration(segment: Segment, dy: np.ndarray, diag: np.ndarray) -> np.ndarray:
    """(n, 3) world-frame angular acceleration ω̇, rad/s², of a 6-DOF segment, exact for
    the model rather than a finite difference of ω.

    With ω = R I⁻¹ Rᵀ L (I the body principal inertias) and Ṙ = [ω]× R,
    ω̇ = R I⁻¹ Rᵀ (L̇ − ω × L) + R (d I⁻¹/dt) Rᵀ L, where d I⁻¹/dt = −İ/I²; L̇ is the
    kernel's own derivative ``dy``. Differentiating the stored ω instead would smear the
    jumps at rail exit and burnout over the (up to 0.5 s) sample spacing. On the rail the
    attitude is held, so ω̇ = 0 there.
    """
    r = _rotation_matrices(segment.y[:, 3:7])
    ang = segment.y[:, 10:13]
    omega = diag[:, d.D_OMEGA : d.D_OMEGA + 3]
    inertia = diag[:, d.D_INERTIA : d.D_INERTIA + 3]
    to_body = lambda v: np.einsum("nji,nj->ni", r, v)  # noqa: E731  Rᵀ v
    to_world = lambda v: np.einsum("nij,nj->ni", r, v)  # noqa: E731  R v
    rate = to_world(to_body(dy[:, 10:13] - np.cross(omega, ang)) / inertia)
    rate -= to_world(to_body(ang) * _inertia_rate(segment) / inertia**2)
    if segment.inputs.params[d.P_ON_RAIL] > 0.5:
        rate[:] = 0.0
    return rate


def _segment_variables(segment: Segment) -> np.ndarray:
    """(n, 38) flight variables (all but time) of one 6-DOF segment, from its diagnostics."""
    dy, diag = segment.diagnostics()
    vec = lambda k: diag[:, k : k + 3]  # noqa: E731
    col = lambda k: diag[:, k : k + 1]  # noqa: E731
    return np.hstack([
        segment.y[:, 0:3], vec(d.D_AXIS), vec(d.D_VEL), vec(d.D_OMEGA), vec(d.D_ACC),
        angular_acceleration(segment, dy, diag),
        col(d.D_ALPHA), col(d.D_ALPHA_CP), col(d.D_LEVER), vec(d.D_FORCE), vec(d.D_TORQUE),
        col(d.D_THRUST), col(d.D_MASS), col(d.D_CG), vec(d.D_INERTIA), vec(d.D_WIND),
        col(d.D_RHO), col(d.D_TEMP),
    ])


def flight_variables(leg: Leg) -> tuple[tuple[str, ...], np.ndarray]:
    """Manual Table 5 (39 columns, :data:`FLIGHT_VARIABLE_HEADERS`) over the rows of
    :func:`ascent_table` (the leg's 6-DOF flight), from the stored solution.

    Units: s, m, unit vector, m/s, rad/s, m/s², rad/s², rad, rad, m, N, N·m, N, kg,
    m from the nose tip, kg·m², m/s, kg/m³, K.
    """
    parts = [(s.t, _segment_variables(s)) for s in rigid_body_segments(leg)]
    return FLIGHT_VARIABLE_HEADERS, _joined(parts, len(FLIGHT_VARIABLE_HEADERS))


def csv_text(headers: tuple[str, ...] | list[str], array: np.ndarray, fmt: str = "%.9g") -> str:
    """CSV text: one header line, then one line per row formatted with ``fmt``."""
    a = np.asarray(array, dtype=float).reshape(-1, len(headers))
    lines = [",".join(headers)]
    row_fmt = ",".join([fmt] * len(headers))
    lines += [row_fmt % tuple(row) for row in a]
    return "\n".join(lines) + "\n"


def write_csv(path: str | os.PathLike[str], headers: tuple[str, ...] | list[str], array: np.ndarray,
              fmt: str = "%.9g") -> Path:
    """Write ``array`` under ``headers`` to ``path`` atomically (``%.9g``: 9 significant
    digits, enough for mm over 100 km and a quaternion's norm to 1e-9)."""
    text = csv_text(headers, array, fmt)
    with atomic_open(path, "w") as f:
        f.write(text)
    return Path(path)
