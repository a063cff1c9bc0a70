"""Landing and apogee statistics of a Monte Carlo (manual §3.3–3.4; docs/monte-carlo.md).

The landing points' mean and N−1 covariance C are taken over every run that reached the
ground (the nominal run 0 included, as CRS does). An ellipse of Mahalanobis radius k is
{p : (p − m)ᵀ C⁻¹ (p − m) = k²}; its semi-axes are k·√λ for the eigenvalues λ of C. For a
2-D Gaussian the squared Mahalanobis distance is χ² with 2 degrees of freedom, so the
ellipse holds a probability 1 − exp(−k²/2): 39.3 % for the manual's "1σ" (k = 1), 86.5 %
for "2σ" (k = 2) — not the 68 % and 95 % of one dimension. The 95 % ellipse has
k = √(−2 ln 0.05) ≈ 2.448.

Orientation: the major axis's bearing in degrees clockwise from north, in [0, 180).

Every figure comes from one streaming pass over the rows in index order
(:mod:`rocketsim.monte.accumulate`), so a local run, a resumed one and a Dask one give the
same numbers, and memory does not grow with the number of runs: ``LegStatistics.landing``
and ``.apogee`` hold the points the plots show (every run, or a random subset beyond
``PLOT_SAMPLE`` runs).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from rocketsim.monte.accumulate import LegAccumulator, MonteAccumulator, SafeArea, wilson_interval
from rocketsim.values.stage_roles import is_lone_stage

#: Apogee percentiles reported (%), as ``apogee.p5_m``, ``p50_m``, ``p95_m``.
APOGEE_PERCENTILES: tuple[int, ...] = (5, 50, 95)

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

    @property
    def label(self) -> str:
        """What plots and the KML call it: ``1σ (39.3 %)``, ``2σ (86.5 %)``, ``95 %``."""
        if abs(self.probability - 0.95) < 1e-9:
            return "95 %"
        return f"{self.sigma:g}σ ({100 * self.probability:.1f} %)"

    def points(self, count: int = 181) -> np.ndarray:
        """(count, 2) closed outline, metres east/north."""
        theta = np.linspace(0.0, 2.0 * np.pi, count)
        b = math.radians(self.orientation_deg)
        major = np.array([math.sin(b), math.cos(b)])  # unit vector along the bearing
        minor = np.array([math.cos(b), -math.sin(b)])
        return (np.asarray(self.centre)[None, :] + np.outer(self.semi_major_m * np.cos(theta), major)
                + np.outer(self.semi_minor_m * np.sin(theta), minor))

    def as_dict(self) -> dict[str, Any]:
        """The summary's ``ellipses[]`` entry (docs/monte-carlo.md)."""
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


@dataclass(frozen=True)
class Exceedance:
    """Landings outside the safe area: ``outside`` of ``n`` landed runs, with the 95 %
    Wilson score interval of the fraction."""

    area: SafeArea
    n: int
    outside: int

    @property
    def fraction(self) -> float:
        return self.outside / self.n if self.n else math.nan

    @property
    def ci95(self) -> tuple[float, float]:
        return wilson_interval(self.outside, self.n)

    def as_dict(self) -> dict[str, Any]:
        lo, hi = self.ci95
        return {"area": self.area.as_dict(), "n_landed": self.n, "n_outside": self.outside,
                "fraction": _f(self.fraction), "ci95": [lo, hi], "ci_method": "Wilson score interval (Wilson 1927)"}


@dataclass(frozen=True, eq=False)
class LegStatistics:
    """One stage's (or the single rocket's) dispersion over its successful runs.

    ``landing`` (m east/north) and ``apogee`` (m east/north/up) are the points to plot:
    every successful run, or a random subset of them when ``sampled``.
    """

    name: str
    n: int
    landing: np.ndarray  # (k, 2) m east/north
    apogee: np.ndarray  # (k, 3) m east/north/up
    mean: np.ndarray
    cov: np.ndarray
    ellipses: tuple[Ellipse, ...]
    max_distance_m: float
    apogee_mean_m: float
    apogee_std_m: float
    apogee_max_m: float = math.nan
    sampled: bool = False
    exceedance: Exceedance | None = None
    #: Every successful run's apogee altitude, m above the pad (index order).
    apogee_altitudes: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @property
    def apogee_percentiles(self) -> dict[int, float]:
        """{5: p5, 50: p50, 95: p95} of the apogee altitudes (m), NaN without runs:
        :func:`percentiles`."""
        return percentiles(self.apogee_altitudes)

    def as_dict(self) -> dict[str, Any]:
        """``landing``, ``ellipses``, ``apogee`` as in the summary (docs/monte-carlo.md; None where undefined)."""
        apo_max = self.apogee_max_m
        if not math.isfinite(apo_max) and len(self.apogee):
            apo_max = float(np.max(self.apogee[:, 2]))
        out = {
            "landing": {"mean_x_m": _f(self.mean[0]), "mean_y_m": _f(self.mean[1]),
                        "cov_m2": [[_f(v) for v in row] for row in self.cov], "max_distance_m": _f(self.max_distance_m)},
            "ellipses": [e.as_dict() for e in self.ellipses],
            "apogee": {"mean_m": _f(self.apogee_mean_m), "std_m": _f(self.apogee_std_m), "max_m": _f(apo_max),
                       **{f"p{q}_m": _f(v) for q, v in self.apogee_percentiles.items()}},
            "max_landing_distance_m": _f(self.max_distance_m),
        }
        if self.exceedance is not None:
            out["exceedance"] = self.exceedance.as_dict()
        return out


def percentiles(values: np.ndarray, qs: tuple[int, ...] = APOGEE_PERCENTILES) -> dict[int, float]:
    """The ``qs`` percentiles of ``values`` (NaN for none), by linear interpolation between
    order statistics: Hyndman & Fan, "Sample quantiles in statistical packages", The
    American Statistician 50 (1996) 361–365, definition 7 (numpy's default): with the
    values sorted x₍₁₎ ≤ … ≤ x₍ₙ₎, h = (n − 1)·q/100 and
    Q = x₍⌊h⌋+1₎ + (h − ⌊h⌋)(x₍⌊h⌋+2₎ − x₍⌊h⌋+1₎)."""
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return {q: math.nan for q in qs}
    found = np.percentile(v, qs)
    return {q: float(x) for q, x in zip(qs, found)}


def warning_shares(counts: Mapping[str, int], n_runs: int) -> dict[str, dict[str, Any]]:
    """``warning_counts`` of summary.json: per code (sorted), ``{"runs": k, "share": k/n}``
    with k the runs whose row lists the code and n every run flown (failed ones included)."""
    return {code: {"runs": int(k), "share": (k / n_runs) if n_runs else None} for code, k in sorted(counts.items())}


def _f(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def _leg_result(name: str, acc: LegAccumulator, sampled: bool) -> LegStatistics:
    land, apo = acc.landing, acc.apogee
    n = land.n
    mean = land.mean.copy() if n else np.full(2, math.nan)
    cov = land.cov()
    found = tuple(ellipses(mean, cov)) if n >= 2 else ()
    dist = acc.max_distance if n else math.nan
    apo_mean = float(apo.mean[0]) if apo.n else math.nan
    apo_std = float(math.sqrt(max(apo.cov()[0, 0], 0.0))) if apo.n >= 2 else math.nan
    apo_max = acc.max_apogee if apo.n else math.nan
    points = np.concatenate(acc.sample_landing) if acc.sample_landing else np.zeros((0, 2))
    apogees = np.concatenate(acc.sample_apogee) if acc.sample_apogee else np.zeros((0, 3))
    exceed = Exceedance(acc.area, n, acc.outside) if acc.area is not None else None
    altitudes = np.concatenate(acc.apogee_altitudes) if acc.apogee_altitudes else np.zeros(0)
    return LegStatistics(name, n, points, apogees, mean, cov, found, dist, apo_mean, apo_std, apo_max, sampled, exceed,
                         altitudes)


def accumulate(runs, area: SafeArea | None = None) -> MonteAccumulator:
    """One streaming pass over ``runs`` (a ``StreamedRuns``, or anything
    with ``columns``, ``legs``, ``n``, ``seed`` and ``iter_rows()`` in index order)."""
    return MonteAccumulator(runs.columns, runs.legs, runs.n, runs.seed, area).add_all(runs.iter_rows())


def statistics_from(acc: MonteAccumulator) -> dict[str, LegStatistics]:
    """Each leg's :class:`LegStatistics` from a finished accumulator."""
    return {leg: _leg_result(leg, a, acc.sampled) for leg, a in acc.legs_acc.items()}


def summary_from(acc: MonteAccumulator, mission_name: str, model: dict[str, Any] | None = None,
                 stats: Mapping[str, LegStatistics] | None = None) -> dict[str, Any]:
    """``summary.json`` of a Monte Carlo (docs/monte-carlo.md) from a finished accumulator.

    Single stage: the keys at the top level. Staged: per stage under ``stages.<name>``, top
    first (each with its ``name``), and the top stage's figures repeated at the top level.
    ``apogee`` has the mean, standard deviation, highest and the 5/50/95 % percentiles
    (``p5_m``, ``p50_m``, ``p95_m``); ``warning_counts`` per code ``{runs, share}``
    (:func:`warning_shares`). With a safe area, ``exceedance`` (per stage) gives the landings outside
    it, their fraction and its 95 % Wilson interval. ``stats`` is
    :func:`statistics_from` of ``acc`` when the caller already has it.
    """
    out: dict[str, Any] = {"mission": mission_name, "n_runs": acc.n_runs, "n_failed": acc.n_failed, "seed": acc.seed}
    if stats is None:
        stats = statistics_from(acc)
    out.update(stats[acc.legs[0]].as_dict())
    if not (len(acc.legs) == 1 and is_lone_stage(acc.legs[0])):
        out["stages"] = {leg: {"name": leg, "n_ok": s.n, **s.as_dict()} for leg, s in stats.items()}
    if model is not None:
        out["uncertainty"] = model
    out["failures"] = list(acc.failures)
    out["warning_counts"] = warning_shares(acc.warning_counts, acc.n_runs)
    return out


def monte_summary(runs, mission_name: str, model: dict[str, Any] | None = None,
                  area: SafeArea | None = None) -> dict[str, Any]:
    """``summary.json`` of a Monte Carlo (see :func:`summary_from`)."""
    return summary_from(accumulate(runs, area), mission_name, model)
