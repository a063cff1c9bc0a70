"""Adaptive Dormand–Prince 5(4) integration with dense output and event location (numba).

The tableau, error estimate and 4th-order continuous extension are those of Dormand &
Prince (1980) as given by Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.5–6. Events are
zero crossings g(t, y) = 0 located by the Illinois (modified regula falsi) method on the
step's dense-output polynomial, so an event time is exact to the interpolant, not to the
step (docs/performance.md has its tolerances). One phase is one call: it ends at the first terminal event, at
``t_end``, or with a failure status; every accepted step is stored.

Event rows: ``(kind, value, direction)`` with kind 0 = altitude above the pad z − value,
1 = vertical momentum P_z − value, 2 = distance travelled up the rail − value,
3 = time t − value; direction +1 rising, −1 falling, 0 either.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from rocketsim.flight.dynamics import evaluate3, evaluate6
from rocketsim.flight.layout import (
    EVENT_ALTITUDE,
    EVENT_RAIL_TRAVEL,
    EVENT_VERTICAL_MOMENTUM,
    N_DIAG,
    P_RAIL_DIR,
    P_RAIL_ORIGIN,
    STATUS_EVENT,
    STATUS_MAX_STEPS,
    STATUS_NON_FINITE,
    STATUS_STEP_UNDERFLOW,
    STATUS_T_END,
)

# Dormand–Prince 5(4) coefficients (Hairer et al., Table 5.2).
C2, C3, C4, C5 = 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0
A21 = 1.0 / 5.0
A31, A32 = 3.0 / 40.0, 9.0 / 40.0
A41, A42, A43 = 44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0
A51, A52, A53, A54 = 19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0
A61, A62, A63, A64, A65 = 9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0
B1, B3, B4, B5, B6 = 35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0
E1, E3, E4, E5, E6, E7 = 71.0 / 57600.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0
# Dense output (Hairer et al., §II.6, eq. 6.12 for DOPRI5).
D1 = -12715105075.0 / 11282082432.0
D3 = 87487479700.0 / 32700410799.0
D4 = -10690763975.0 / 1880347072.0
D5 = 701980252875.0 / 199316789632.0
D6 = -1453857185.0 / 822651844.0
D7 = 69997945.0 / 29380423.0


@njit(cache=True, error_model="numpy", inline="always")
def _rhs(kind, t, y, dy, diag, p, timetable, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, aero_rows, aero_logre, aero_cd, atmos, canopies):
    if kind == 6:
        evaluate6(t, y, dy, diag, p, timetable, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, aero_rows, aero_logre,
                  aero_cd, atmos)
    else:
        evaluate3(t, y, dy, diag, p, canopies, atmos)


@njit(cache=True, error_model="numpy")
def _event_value(kind, value, t, y, p):
    if kind == EVENT_ALTITUDE:
        return y[2] - value
    if kind == EVENT_VERTICAL_MOMENTUM:
        return y[9] - value if y.shape[0] == 13 else y[5] - value
    if kind == EVENT_RAIL_TRAVEL:
        s = 0.0
        for k in range(3):
            s += (y[k] - p[P_RAIL_ORIGIN + k]) * p[P_RAIL_DIR + k]
        return s - value
    return t - value


@njit(cache=True, error_model="numpy")
def _dense(theta, r1, r2, r3, r4, r5, out):
    for i in range(r1.shape[0]):
        out[i] = r1[i] + theta * (r2[i] + (1.0 - theta) * (r3[i] + theta * (r4[i] + (1.0 - theta) * r5[i])))


@njit(cache=True, error_model="numpy")
def _crossed(g0, g1, direction):
    # A phase that starts exactly on the level (a stage resting on the ground) counts
    # as crossing it as soon as it moves the event's way.
    if direction >= 0 and g0 <= 0.0 and g1 > 0.0 or direction >= 0 and g0 < 0.0 and g1 == 0.0:
        return True
    if direction <= 0 and g0 >= 0.0 and g1 < 0.0 or direction <= 0 and g0 > 0.0 and g1 == 0.0:
        return True
    return False


@njit(cache=True, error_model="numpy")
def _locate(kind, value, t0, h, g0, g1, r1, r2, r3, r4, r5, p, ybuf):
    """Illinois iteration for the event's θ in [0, 1] on the dense polynomial."""
    a, b = 0.0, 1.0
    fa, fb = g0, g1
    side = 0
    for _ in range(60):
        c = b - fb * (b - a) / (fb - fa) if fb != fa else 0.5 * (a + b)
        if not (a < c < b):
            c = 0.5 * (a + b)
        _dense(c, r1, r2, r3, r4, r5, ybuf)
        fc = _event_value(kind, value, t0 + c * h, ybuf, p)
        if fc == 0.0 or (b - a) * abs(h) < 1e-12:
            return c
        if (fc > 0.0) == (fb > 0.0):
            b, fb = c, fc
            if side == 1:
                fa *= 0.5
            side = 1
        else:
            a, fa = c, fc
            if side == -1:
                fb *= 0.5
            side = -1
    return 0.5 * (a + b)


@njit(cache=True, error_model="numpy")
def integrate(kind, t0, y0, t_end, h0, rtol, atol, h_max, events, stops, p, timetable, drag_alpha, drag_logre,
              drag_cd, mach_cd, mach_cd_on, aero_rows, aero_logre, aero_cd, atmos, canopies, max_steps, t_fine, fine):
    """Integrate one phase. Returns ``(ts, ys, status, event_index, steps)``.

    ``kind`` 6 or 3 selects the equations; ``atol`` is per component; ``stops`` are
    times the step may not cross (ignition, burnout: kinks in the forcing). Steps that
    start before ``t_fine`` use ``fine`` × the tolerances (the burn: a thrust curve's
    every row is a kink the error estimate of a long step can miss). Every argument is
    passed, none defaulted: numba's dispatch of omitted arguments costs ~0.4 ms a call.
    """
    n = y0.shape[0]
    cap = 512
    ts = np.empty(cap)
    ys = np.empty((cap, n))
    diag = np.empty(0)  # the derivative skips diagnostics while integrating
    k1, k2, k3, k4 = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    k5, k6, k7 = np.empty(n), np.empty(n), np.empty(n)
    y = y0.copy()
    ytmp, ynew, yerr = np.empty(n), np.empty(n), np.empty(n)
    r1, r2, r3, r4, r5 = np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    ybuf = np.empty(n)
    t = t0
    ts[0] = t
    ys[0] = y
    count = 1
    n_events = events.shape[0]
    g_old = np.empty(n_events)
    for e in range(n_events):
        g_old[e] = _event_value(int(events[e, 0]), events[e, 1], t, y, p)
    _rhs(kind, t, y, k1, diag, p, timetable, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, aero_rows, aero_logre, aero_cd, atmos, canopies)
    h = min(h0, h_max)
    steps = 0
    while steps < max_steps:
        steps += 1
        if t >= t_end:
            return ts[:count], ys[:count], STATUS_T_END, -1, steps
        limit = t_end
        for s in stops:
            if s > t + 1e-12 and s < limit:
                limit = s
        hit_stop = False
        if t + h >= limit:
            h = limit - t
            hit_stop = True
        if h < 1e-12 * max(1.0, abs(t)):
            return ts[:count], ys[:count], STATUS_STEP_UNDERFLOW, -1, steps
        # The six new stages; one call site of the (inlined) derivative keeps the compiled
        # code small. Each stage's sums are written out as in the tableau.
        for stage in range(2, 8):
            src, out, tc = ytmp, k2, t + C2 * h
            if stage == 2:
                for i in range(n):
                    ytmp[i] = y[i] + h * A21 * k1[i]
            elif stage == 3:
                for i in range(n):
                    ytmp[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i])
                out, tc = k3, t + C3 * h
            elif stage == 4:
                for i in range(n):
                    ytmp[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i])
                out, tc = k4, t + C4 * h
            elif stage == 5:
                for i in range(n):
                    ytmp[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i])
                out, tc = k5, t + C5 * h
            elif stage == 6:
                for i in range(n):
                    ytmp[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i])
                out, tc = k6, t + h
            else:
                for i in range(n):
                    ynew[i] = y[i] + h * (B1 * k1[i] + B3 * k3[i] + B4 * k4[i] + B5 * k5[i] + B6 * k6[i])
                src, out, tc = ynew, k7, t + h
            _rhs(kind, tc, src, out, diag, p, timetable, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, aero_rows, aero_logre, aero_cd, atmos, canopies)
        err = 0.0
        finite = True
        f = fine if t < t_fine else 1.0
        for i in range(n):
            yerr[i] = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i])
            scale = atol[i] * f + rtol * f * max(abs(y[i]), abs(ynew[i]))
            ratio = yerr[i] / scale
            err += ratio * ratio
            if not math.isfinite(ynew[i]):
                finite = False
        err = math.sqrt(err / n)
        if not finite or not math.isfinite(err):
            h *= 0.25
            if h < 1e-9:
                return ts[:count], ys[:count], STATUS_NON_FINITE, -1, steps
            continue
        if err > 1.0:
            h *= max(0.2, 0.9 * err ** -0.2)
            continue
        # Accepted: dense-output coefficients for event location.
        for i in range(n):
            r1[i] = y[i]
            r2[i] = ynew[i] - y[i]
            r3[i] = h * k1[i] - r2[i]
            r4[i] = r2[i] - h * k7[i] - r3[i]
            r5[i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i])
        if kind == 6:
            qn = math.sqrt(ynew[3] ** 2 + ynew[4] ** 2 + ynew[5] ** 2 + ynew[6] ** 2)
            for i in range(3, 7):
                ynew[i] /= qn
        first_theta = 2.0
        first_event = -1
        for e in range(n_events):
            g_new = _event_value(int(events[e, 0]), events[e, 1], t + h, ynew, p)
            if _crossed(g_old[e], g_new, int(events[e, 2])):
                theta = _locate(int(events[e, 0]), events[e, 1], t, h, g_old[e], g_new, r1, r2, r3, r4, r5, p, ybuf)
                if theta < first_theta:
                    first_theta = theta
                    first_event = e
            g_old[e] = g_new
        if count >= cap:
            cap *= 2
            ts2 = np.empty(cap)
            ys2 = np.empty((cap, n))
            ts2[:count] = ts[:count]
            ys2[:count] = ys[:count]
            ts, ys = ts2, ys2
        if first_event >= 0:
            _dense(first_theta, r1, r2, r3, r4, r5, ybuf)
            if kind == 6:
                qn = math.sqrt(ybuf[3] ** 2 + ybuf[4] ** 2 + ybuf[5] ** 2 + ybuf[6] ** 2)
                for i in range(3, 7):
                    ybuf[i] /= qn
            ts[count] = t + first_theta * h
            ys[count] = ybuf
            count += 1
            return ts[:count], ys[:count], STATUS_EVENT, first_event, steps
        t = limit if hit_stop else t + h
        y[:] = ynew
        ts[count] = t
        ys[count] = y
        count += 1
        for i in range(n):
            k1[i] = k7[i]
        if hit_stop:
            _rhs(kind, t, y, k1, diag, p, timetable, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, aero_rows, aero_logre, aero_cd, atmos, canopies)
        factor = 5.0 if err == 0.0 else min(5.0, max(0.2, 0.9 * err ** -0.2))
        h = min(h * factor, h_max)
    return ts[:count], ys[:count], STATUS_MAX_STEPS, -1, steps


@njit(cache=True, error_model="numpy")
def diagnostics(kind, ts, ys, p, timetable, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, aero_rows, aero_logre, aero_cd, atmos, canopies):
    """Derivative and diagnostics at each stored sample: (m, n) dy and (m, N_DIAG) diag."""
    m = ts.shape[0]
    n = ys.shape[1]
    dys = np.empty((m, n))
    diags = np.zeros((m, N_DIAG))
    for i in range(m):
        _rhs(kind, ts[i], ys[i], dys[i], diags[i], p, timetable, drag_alpha, drag_logre, drag_cd, mach_cd, mach_cd_on, aero_rows, aero_logre, aero_cd, atmos, canopies)
    return dys, diags


def kernel_cached() -> bool:
    """True when numba's on-disk cache holds the compiled integrator (so the first flight
    of a process takes well under a second rather than tens of seconds compiling).

    Reads numba's cache index location; if that cannot be determined, answers True (the
    caller only uses this to decide whether to say "compiling …").
    """
    try:
        index = integrate._cache._cache_file._index_path  # numba internals: best effort
    except AttributeError:
        return True
    import os

    return os.path.exists(index)
