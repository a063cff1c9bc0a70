"""Fit the drag to a measured ascent by least squares (``rocketsim compare --fit cd``).

The unknowns are the drag correction of :mod:`rocketsim.compare.drag`: the scale ``s``
and, when the simulated ascent reaches Mach :data:`MACH_FIT_MIN` and every stage's drag is
a key the mission can carry, the Mach slope ``b``. The residuals are the altitude errors
z_sim(tᵢ) − zᵢ at the N measured ascent samples (m) and one row √N · (apogee_sim −
apogee_measured) · :data:`APOGEE_WEIGHT`: the apogee is the altimeter's best-measured
figure and the one a flyer flies the calibrated mission for (without it a motor whose
thrust curve is off in time makes the fit trade the apogee for the shape of the boost).
The weight 0.3 was chosen on the five published flights with logs: the smallest that
brings every refitted apogee within 2 % while the ascent's RMS error still falls (1.0
gives apogees within 0.6 % but can raise the RMS error). The slope adds one Tikhonov row
√N · b / :data:`SLOPE_PRIOR` (m), so a slope of one prior width costs as much as a 1 m RMS
error over the ascent, which keeps a poorly determined slope near zero (regularisation:
Tikhonov & Arsenin 1977). Solved with scipy's trust-region reflective least squares
(``scipy.optimize.least_squares``), derivatives by finite differences of whole flights.

Uncertainty: the covariance (JᵀJ)⁻¹ · SSR / (N − p) from the Jacobian J at the optimum
(the Gauss–Newton approximation; Press et al., Numerical Recipes, 3rd ed., §15.5), which
treats the samples' errors as independent. They are not: what is left after the fit is a
smooth misfit (thrust curve, mass, wind), so neighbouring samples err alike, and the
``correlated`` figure widens it by N / N_eff with N_eff = N (1 − ρ)/(1 + ρ), ρ the lag-1
autocorrelation of the residuals (Bretherton et al. 1999, J. Climate 12, 1990, eq. 31).
Either says how well the log pins the drag, not how right the thrust curve or the mass
were: an error in them is absorbed into the fitted drag.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from rocketsim.compare.curves import SimCurve, simulated_curve
from rocketsim.compare.drag import DragCorrection, corrected_mission, takes_mach_slope
from rocketsim.compare.metrics import ascent_residuals, rms
from rocketsim.errors import SimulationError
from rocketsim.flight.fly import fly, prepare
from rocketsim.formats.flight_log_events import FlightLog
from rocketsim.values.mission import Mission

#: A Mach slope is fitted when the simulated ascent reaches this Mach number.
MACH_FIT_MIN = 1.0
#: Prior width of the Mach slope (per unit Mach): a ±50 % change of Cd from Mach 0 to 1 is
#: the size of the subsonic rise to the transonic drag peak of slender rockets.
SLOPE_PRIOR = 0.5
SCALE_BOUNDS = (0.05, 20.0)
SLOPE_BOUNDS = (-1.5, 1.5)
#: Weight of the apogee row (module docstring).
APOGEE_WEIGHT = 0.3
#: Altitude error (m) standing for a flight that failed during the search.
FAILED_RESIDUAL_M = 1.0e4


@dataclass(frozen=True)
class DragFit:
    """The fitted correction, its 1-σ uncertainties (from the Jacobian; ``*_correlated``
    widened for correlated residuals), and the RMS ascent error before and after (m).
    The slope's figures are None when no slope was fitted."""

    correction: DragCorrection
    sigma_scale: float
    sigma_slope: float | None
    sigma_scale_correlated: float
    sigma_slope_correlated: float | None
    rms_before_m: float
    rms_after_m: float
    samples: int
    effective_samples: float
    evaluations: int
    max_mach: float


def fly_corrected(mission: Mission, corr: DragCorrection) -> SimCurve:
    """The altimeter's flight of ``mission`` with the drag correction applied."""
    return simulated_curve(fly(prepare(corrected_mission(mission, corr)), safety_checks=False))


def _effective(r: np.ndarray) -> float:
    n = len(r)
    if n < 3:
        return float(n)
    x = r - r.mean()
    denom = float(np.dot(x, x))
    rho = float(np.dot(x[:-1], x[1:]) / denom) if denom > 0 else 0.0
    rho = min(max(rho, 0.0), 0.999)
    return max(n * (1.0 - rho) / (1.0 + rho), 2.0)


def fit_drag(mission: Mission, log: FlightLog, nominal: SimCurve | None = None,
             mach_slope: bool | None = None) -> DragFit:
    """Fit the drag correction to ``log``'s ascent (module docstring). ``nominal`` is the
    uncorrected flight when already flown; ``mach_slope`` forces the slope on or off
    (None: by :data:`MACH_FIT_MIN` and the mission's drag keys)."""
    nominal = nominal or fly_corrected(mission, DragCorrection())
    t, z = log.ascent()
    _, r0 = ascent_residuals(log, nominal)
    max_mach = nominal.max_mach(log.apogee_time_s)
    if mach_slope is None:
        mach_slope = max_mach >= MACH_FIT_MIN and takes_mach_slope(mission)
    mach_ref = float(np.mean(nominal.mach_at(t))) if mach_slope else 0.0
    n = len(t)
    count = [0]

    def correction(p: np.ndarray) -> DragCorrection:
        return DragCorrection(float(p[0]), float(p[1]) if mach_slope else 0.0, mach_ref)

    def residuals(p: np.ndarray) -> np.ndarray:
        count[0] += 1
        try:
            sim = fly_corrected(mission, correction(p))
            r = np.append(sim.altitude_at(t) - z, APOGEE_WEIGHT * np.sqrt(n) * (sim.apogee_m - log.apogee_m))
        except SimulationError:
            r = np.full(n + 1, FAILED_RESIDUAL_M)
        r = np.where(np.isfinite(r), r, FAILED_RESIDUAL_M)
        if mach_slope:
            r = np.append(r, np.sqrt(n) * p[1] / SLOPE_PRIOR)
        return r

    x0 = np.array([1.0, 0.0]) if mach_slope else np.array([1.0])
    lo = [SCALE_BOUNDS[0]] + ([SLOPE_BOUNDS[0]] if mach_slope else [])
    hi = [SCALE_BOUNDS[1]] + ([SLOPE_BOUNDS[1]] if mach_slope else [])
    sol = least_squares(residuals, x0, bounds=(lo, hi), diff_step=1e-3, x_scale=0.1, xtol=1e-6, ftol=1e-8,
                        max_nfev=60)
    data = sol.fun[:n]
    p = len(x0)
    ssr = float(np.dot(sol.fun, sol.fun))
    n_eff = _effective(data)
    jtj = sol.jac.T @ sol.jac
    try:
        cov = np.linalg.inv(jtj) * ssr / max(n + 1 - p, 1)
        sig = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    except np.linalg.LinAlgError:
        sig = np.full(p, np.nan)
    wide = sig * np.sqrt(n / n_eff)
    return DragFit(correction(sol.x), float(sig[0]), float(sig[1]) if mach_slope else None, float(wide[0]),
                   float(wide[1]) if mach_slope else None, rms(r0), rms(data), n, n_eff, count[0], max_mach)
