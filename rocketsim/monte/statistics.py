"""Landing and apogee statistics of a Monte Carlo (manual §3.3–3.4, PHYSICS.md §7).

The landing points' mean and N−1 covariance C are taken over every run that reached the
ground (the nominal run 0 included, as CRS does). An ellipse of Mahalanobis radius k is
{p : (p − m)ᵀ C⁻¹ (p − m) = k²}; its semi-axes are k·√λ for the eigenvalues λ of C. For a
2-D Gaussian the squared Mahalanobis distance is χ² with 2 degrees of freedom, so the
ellipse holds a probability 1 − exp(−k²/2): 39.3 % for the manual's "1σ" (k = 1), 86.5 %
for "2σ" (k = 2) — not the 68 % and 95 % of one dimension. The 95 % ellipse has
k = √(−2 ln 0.05) ≈ 2.448.

Orientation: the major axis's bearing in degrees clockwise from north, in [0, 180).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from rocketsim.monte.runner import MonteRuns

#: Mahalanobis radii reported: the manual's 1σ and 2σ, and the 95 % ellipse.
ELLIPSE_SIGMAS: tuple[float, ...] = (1.0, 2.0, math.sqrt(-2.0 * math.log(0.05)))


def ellipse_probability(k: float) -> float:
    """Probability inside the Mahalanobis-k ellipse of a 2-D Gaussian: 1 − exp(−k²/2)."""
    return 1.0 - math.exp(-0.5 * k * k)


@dataclass(frozen=True)
class Ellipse:
    """A landing ellipse: centre (m east, north), semi-axes (m), major-axis bearing (deg)."""

    sigma: float
    probability: float
    centre: tuple[float, float]
    semi_major_m: float
    semi_minor_m: float
    orientation_deg: float

    def points(self, count: int = 181) -> np.ndarray:
        """(count, 2) closed outline, metres east/north."""
        theta = np.linspace(0.0, 2.0 * np.pi, count)
        b = math.radians(self.orientation_deg)
        major = np.array([math.sin(b), math.cos(b)])  # unit vector along the bearing
        minor = np.array([math.cos(b), -math.sin(b)])
        return (np.asarray(self.centre)[None, :] + np.outer(self.semi_major_m * np.cos(theta), major)
                + np.outer(self.semi_minor_m * np.sin(theta), minor))

    def as_dict(self) -> dict[str, Any]:
        """The DESIGN §3 ``ellipses[]`` entry."""
        return {"sigma": self.sigma, "probability": self.probability, "semi_major_m": self.semi_major_m,
                "semi_minor_m": self.semi_minor_m, "orientation_deg": self.orientation_deg}


def ellipses(mean: np.ndarray, cov: np.ndarray, sigmas: tuple[float, ...] = ELLIPSE_SIGMAS) -> list[Ellipse]:
    """The Mahalanobis-k ellipses of a 2-D mean and covariance (m, m²)."""
    values, vectors = np.linalg.eigh(np.asarray(cov, dtype=float))
    values = np.clip(values, 0.0, None)
    east, north = vectors[:, 1]  # eigh sorts ascending: column 1 is the major axis
    bearing = math.degrees(math.atan2(east, north)) % 180.0
    if values[1] == 0.0:
        bearing = 0.0
    return [Ellipse(float(k), ellipse_probability(k), (float(mean[0]), float(mean[1])),
                    float(k * math.sqrt(values[1])), float(k * math.sqrt(values[0])), float(bearing)) for k in sigmas]


def inside(points: np.ndarray, mean: np.ndarray, cov: np.ndarray, k: float) -> np.ndarray:
    """Boolean mask: which (n, 2) points lie inside the Mahalanobis-k ellipse."""
    d = np.asarray(points, dtype=float) - np.asarray(mean, dtype=float)[None, :]
    return np.einsum("ij,jk,ik->i", d, np.linalg.pinv(cov), d) <= k * k


@dataclass(frozen=True, eq=False)
class LegStatistics:
    """One stage's (or the single rocket's) dispersion over its successful runs."""

    name: str
    n: int
    landing: np.ndarray  # (n, 2) m east/north
    apogee: np.ndarray  # (n, 3) m east/north/up
    mean: np.ndarray
    cov: np.ndarray
    ellipses: tuple[Ellipse, ...]
    max_distance_m: float
    apogee_mean_m: float
    apogee_std_m: float

    def as_dict(self) -> dict[str, Any]:
        """``landing``, ``ellipses``, ``apogee`` as in DESIGN §3 (None where undefined)."""
        return {
            "landing": {"mean_x_m": _f(self.mean[0]), "mean_y_m": _f(self.mean[1]),
                        "cov_m2": [[_f(v) for v in row] for row in self.cov], "max_distance_m": _f(self.max_distance_m)},
            "ellipses": [e.as_dict() for e in self.ellipses],
            "apogee": {"mean_m": _f(self.apogee_mean_m), "std_m": _f(self.apogee_std_m),
                       "max_m": _f(float(np.max(self.apogee[:, 2])) if self.n else math.nan)},
            "max_landing_distance_m": _f(self.max_distance_m),
        }


def _f(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def leg_statistics(runs: MonteRuns, leg: str) -> LegStatistics:
    """Statistics of ``leg`` ("main", "upper", "booster") over the runs with status ok."""
    prefix = "" if leg == "main" else f"{leg}_"
    ok = runs.ok()
    land = np.column_stack([runs.column(prefix + "landing_x_m"), runs.column(prefix + "landing_y_m")])[ok]
    apo = np.column_stack([runs.column(prefix + c) for c in ("apogee_x_m", "apogee_y_m", "apogee_alt_m")])[ok]
    land = land[np.all(np.isfinite(land), axis=1)]
    apo = apo[np.all(np.isfinite(apo), axis=1)]
    n = len(land)
    mean = land.mean(axis=0) if n else np.full(2, math.nan)
    cov = np.cov(land.T, ddof=1) if n >= 2 else np.zeros((2, 2))
    found = tuple(ellipses(mean, cov)) if n >= 2 else ()
    dist = float(np.max(np.hypot(land[:, 0], land[:, 1]))) if n else math.nan
    apo_mean = float(apo[:, 2].mean()) if len(apo) else math.nan
    apo_std = float(apo[:, 2].std(ddof=1)) if len(apo) >= 2 else math.nan
    return LegStatistics(leg, n, land, apo, mean, cov, found, dist, apo_mean, apo_std)


def monte_summary(runs: MonteRuns, mission_name: str, model: dict[str, Any] | None = None) -> dict[str, Any]:
    """``summary.json`` of a Monte Carlo (DESIGN §3).

    Single stage: the keys at the top level. Staged: per stage under ``stages.upper`` and
    ``stages.booster`` (each with its ``name``), and the upper stage's figures repeated at
    the top level.
    """
    status = runs.columns.index("status")
    reason = runs.columns.index("reason")
    failures = [{"index": i, "reason": runs.rows[i][reason]} for i in sorted(runs.rows) if runs.rows[i][status] != "ok"]
    out: dict[str, Any] = {"mission": mission_name, "n_runs": len(runs.rows), "n_failed": len(failures), "seed": runs.seed}
    stats = {leg: leg_statistics(runs, leg) for leg in runs.legs}
    if runs.legs == ("main",):
        out.update(stats["main"].as_dict())
    else:
        out.update(stats["upper"].as_dict())
        out["stages"] = {leg: {"name": leg, "n_ok": s.n, **s.as_dict()} for leg, s in stats.items()}
    if model is not None:
        out["uncertainty"] = model
    out["failures"] = failures[:50]
    return out
