"""One flight phase = one call of the compiled integrator, wrapped as a :class:`Segment`.

These are the building blocks the manual's ``ascentcalc`` and ``descentcalc`` (§4, §8)
stand for: a user chains them for flights the CLI does not cover (a three-stage rocket,
a payload ejected mid-flight). Every function is pure: arrays in, a frozen Segment out.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.flight import layout as d
from rocketsim.flight import kernel
from rocketsim.flight.inputs import G0, R_EARTH, KernelInputs

#: Error tolerances (relative, and absolute per state component). Chosen so that apogee
#: and landing of every shipped mission lie within 0.1 % of a flight with 100× tighter
#: tolerances (tests/flight/test_step_accuracy.py) and a 10× tighter setting moves them by
#: < 0.1 % (tests/flight/test_convergence.py). ``tolerance = 0.1`` gives the settings used
#: before (RTOL 1e-7), exactly: the toolbox regression numbers are flown with it.
RTOL = 1e-6
ATOL_6DOF = np.array([1e-2] * 3 + [1e-7] * 4 + [1e-3] * 3 + [1e-6] * 3)
ATOL_3DOF = np.array([1e-2] * 3 + [1e-3] * 3)
#: ``tolerance`` ceiling of a flight with ballistic failure: the rocket tumbles down from
#: apogee, which amplifies any difference at apogee into the landing point (7 cm in the
#: CLV2 K660's 4.8 m at the default), so such a flight keeps the former setting (RTOL 1e-7).
TUMBLING_TOLERANCE = 0.1
#: ``tolerance`` ceiling while a motor burns: the thrust curve's rows are kinks, and the
#: former setting (RTOL 1e-7) keeps the burnout speed within 0.1 % of Tsiolkovsky's
#: (tests/staging/test_n_stages.py); the coast after it flies at ``tolerance``.
POWERED_TOLERANCE = 0.1
MAX_STEPS = 200_000
H_MAX_6DOF = 0.5   # s: keeps the step inside the fastest attitude dynamics of a flight
H_MAX_3DOF = 2.0   # s: wind varies with altitude; events are located on the interpolant

_NO_TABLE = np.zeros((1, 13))
_NO_AXIS = np.zeros(1)
_NO_AXIS2 = np.zeros(2)
_NO_GRID = np.zeros((1, 1))
_NO_MACH = np.zeros((1, 2))
_NO_ROWS = np.zeros((2, 4))
_NO_CUBE = np.zeros((2, 2, 2))
_NO_CANOPY = np.zeros((0, 3))


@dataclass(frozen=True, eq=False)
class Segment:
    """A stretch of flight: ``t`` (n,), states ``y`` (n, 13 or 6), how it ended.

    ``kind`` :data:`~rocketsim.flight.layout.RIGID_BODY` (6-DOF) or
    :data:`~rocketsim.flight.layout.UNDER_CANOPY` (3-DOF). ``end`` is the index of the
    event row that stopped it (−1 when none did) and ``status`` the integrator's code.
    """

    name: str
    kind: int
    t: np.ndarray
    y: np.ndarray
    status: int
    end: int
    inputs: KernelInputs | None = None
    canopies: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    mass: float = 0.0

    @property
    def t_end(self) -> float:
        """Flight time of the last sample, s."""
        return float(self.t[-1])

    @property
    def y_end(self) -> np.ndarray:
        """State at the last sample."""
        return self.y[-1].copy()

    def end_velocity(self) -> np.ndarray:
        """Ground velocity at the last sample, m/s (P/m; no pass over the segment)."""
        y = self.y[-1]
        if self.kind == d.UNDER_CANOPY:
            return y[3:6] / self.mass
        table = self.inputs.timetable
        mass = float(np.interp(self.t[-1] - self.inputs.params[d.P_T_IGNITION], table[:, 0], table[:, 2]))
        return y[7:10] / mass

    def velocity(self) -> np.ndarray:
        """Ground velocity (n, 3) in m/s."""
        if self.kind == d.UNDER_CANOPY:
            return self.y[:, 3:6] / self.mass
        dys, _ = self.diagnostics()
        return dys[:, 0:3]

    def diagnostics(self) -> tuple[np.ndarray, np.ndarray]:
        """(derivatives, diagnostics) at each sample; columns as in ``rocketsim.flight.layout``.

        Computed once per segment (the summary, the tables and the plots all read them)
        and returned read-only.
        """
        return self._diagnostics

    def powered_samples(self) -> np.ndarray:
        """Indices of the 6-DOF samples at which the thrust is on (from the time table,
        without evaluating the derivative)."""
        table = self.inputs.timetable
        thrust = np.interp(self.t - self.inputs.params[d.P_T_IGNITION], table[:, 0], table[:, 1], left=0.0, right=0.0)
        return np.flatnonzero(thrust > 0.0)

    @functools.cached_property
    def _diagnostics(self) -> tuple[np.ndarray, np.ndarray]:
        i = self.inputs
        if self.kind == d.RIGID_BODY:
            dys, diags = kernel.diagnostics(6, self.t, self.y, i.params, i.timetable, i.drag_alpha, i.drag_logre,
                                        i.drag_cd, i.mach_cd, i.mach_cd_on, i.aero_rows, i.aero_logre, i.aero_cd,
                                        i.atmos, _NO_CANOPY)
        else:
            dys, diags = kernel.diagnostics(3, self.t, self.y, i.params, _NO_TABLE, _NO_AXIS, _NO_AXIS, _NO_GRID,
                                        _NO_MACH, _NO_MACH, _NO_ROWS, _NO_AXIS2, _NO_CUBE, i.atmos, self.canopies)
        dys.setflags(write=False)
        diags.setflags(write=False)
        return dys, diags


def _events(rows: list[tuple[int, float, int]]) -> np.ndarray:
    return np.array(rows, dtype=float).reshape(-1, 3)


def rigid_body(
    name: str,
    inputs: KernelInputs,
    t0: float,
    y0: np.ndarray,
    t_end: float,
    events: list[tuple[int, float, int]],
    stops: tuple[float, ...] = (),
    tolerance: float = 1.0,
    h0: float = 0.01,
) -> Segment:
    """6-DOF flight from (t0, y0) until the first event in ``events`` or ``t_end``.

    ``tolerance`` scales RTOL and ATOL (0.1 = ten times tighter); until the configuration's
    burnout (the end of its time table) they are at most ``POWERED_TOLERANCE`` × RTOL, ATOL.
    """
    i = inputs
    t_burnout = float(i.params[d.P_T_IGNITION] + i.timetable[-1, 0])
    t, y, status, end, _ = kernel.integrate(
        d.RIGID_BODY, float(t0), np.ascontiguousarray(y0, dtype=float), float(t_end), h0, RTOL * tolerance, ATOL_6DOF * tolerance,
        H_MAX_6DOF, _events(events), np.array(stops, dtype=float), i.params, i.timetable, i.drag_alpha, i.drag_logre,
        i.drag_cd, i.mach_cd, i.mach_cd_on, i.aero_rows, i.aero_logre, i.aero_cd, i.atmos, _NO_CANOPY, MAX_STEPS,
        t_burnout, min(1.0, POWERED_TOLERANCE / tolerance),
    )
    return Segment(name, d.RIGID_BODY, t, y, int(status), int(end), inputs=inputs)


def descent_inputs(atmosphere: AtmosphereTable | np.ndarray, site_altitude: float, mass: float) -> KernelInputs:
    """Kernel inputs of a 3-DOF canopy phase: the atmosphere and the stage's mass."""
    p = np.zeros(d.N_PARAMS)
    p[d.P_MASS] = mass
    p[d.P_SITE_ALT] = site_altitude
    p[d.P_G0] = G0
    p[d.P_R_EARTH] = R_EARTH
    atmos = atmosphere.as_matrix() if isinstance(atmosphere, AtmosphereTable) else atmosphere
    return KernelInputs(p, _NO_TABLE, _NO_AXIS, _NO_AXIS, _NO_GRID, _NO_MACH, _NO_MACH, np.ascontiguousarray(atmos),
                        _NO_ROWS, _NO_AXIS2, _NO_CUBE)


def under_canopy(
    name: str,
    inputs: KernelInputs,
    canopies: np.ndarray,
    t0: float,
    y0: np.ndarray,
    t_end: float,
    events: list[tuple[int, float, int]],
    tolerance: float = 1.0,
) -> Segment:
    """3-DOF descent from (t0, y0 = position and momentum) under ``canopies``.

    ``canopies`` rows are (t_open, lag, Cd·S): see ``dynamics.canopy_drag_area``.
    """
    i = inputs
    c = np.ascontiguousarray(np.asarray(canopies, dtype=float).reshape(-1, 3))
    t, y, status, end, _ = kernel.integrate(
        d.UNDER_CANOPY, float(t0), np.ascontiguousarray(y0, dtype=float), float(t_end), 0.05, RTOL * tolerance, ATOL_3DOF * tolerance,
        H_MAX_3DOF, _events(events), np.zeros(0), i.params, _NO_TABLE, _NO_AXIS, _NO_AXIS, _NO_GRID, _NO_MACH,
        _NO_MACH, _NO_ROWS, _NO_AXIS2, _NO_CUBE, i.atmos, c, MAX_STEPS, -np.inf, 1.0,
    )
    return Segment(name, d.UNDER_CANOPY, t, y, int(status), int(end), inputs=inputs, canopies=c, mass=float(i.params[d.P_MASS]))
