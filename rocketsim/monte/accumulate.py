"""Streaming Monte Carlo statistics: one pass over the rows in index order, bounded memory.

Used by every runner (local and Dask) over the same rows in the same order, so the
figures are identical whichever engine flew the runs.

* Rows are taken in blocks of :data:`BLOCK` (by position in the index-ordered stream, so
  the blocks do not depend on chunking or cluster size). A block's mean and co-moment are
  computed with numpy and merged into the running ones with the pairwise update of
  Chan, Golub & LeVeque ("Algorithms for computing the sample variance", The American
  Statistician 37 (1983) 242–247, eq. 2.1): for blocks A and B with n_A, n_B points,
  δ = m_B − m_A, m = m_A + δ·n_B/n, M = M_A + M_B + δδᵀ·n_A·n_B/n. Stable, and exact
  in the order it is fed.
* The largest landing distance, the highest apogee and the number of landings outside a
  safe area (:class:`SafeArea`) are running maxima and counts.
* Points for the scatter plots: every run when n ≤ :data:`PLOT_SAMPLE`, else a random
  subset of :data:`PLOT_SAMPLE` run indices (drawn from the run seed, so it is the same
  subset on every engine).
* The fraction outside the safe area carries a 95 % Wilson score interval
  (:func:`wilson_interval`).
* Apogee percentiles (5, 50, 95 %) need every value: each leg keeps one float64 per
  successful run's apogee altitude (8 bytes a run: 0.8 MB at 10⁵ runs, flat beside the
  rows, which stay on disk), nothing else per run. The histogram of ``apogee.png`` is
  drawn from the same array.
* Warning codes: per code, the number of runs (failed ones included) whose row lists it.
"""


from __future__ import annotations

import csv
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from rocketsim.errors import InputError
from rocketsim.values.stage_roles import is_lone_stage

#: Rows per merged block.
BLOCK = 4096
#: Scatter plots show at most this many runs (a random subset beyond it).
PLOT_SAMPLE = 20_000
#: Φ⁻¹(0.975): the two-sided 95 % normal quantile.
Z95 = 1.959963984540054


def wilson_interval(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion k/n (95 % for the default z).

    E. B. Wilson, "Probable inference, the law of succession, and statistical inference",
    J. Am. Stat. Assoc. 22 (1927) 209–212; recommended over the normal (Wald) interval by
    Brown, Cai & DasGupta, Statistical Science 16 (2001) 101–133, in particular for the
    small fractions (k near 0) that range-safety cases are about:
    (p̂ + z²/2n ± z·√(p̂(1−p̂)/n + z²/4n²)) / (1 + z²/n). For n = 0 it is (0, 1).
    """
    if n <= 0:
        return 0.0, 1.0
    p = k / n
    z2 = z * z
    denom = 1.0 + z2 / n
    centre = (p + z2 / (2 * n)) / denom
    half = z * math.sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denom
    lo = 0.0 if k == 0 else max(0.0, centre - half)  # exactly 0 (1) at k = 0 (n), not a rounding residue
    hi = 1.0 if k == n else min(1.0, centre + half)
    return lo, hi


@dataclass(frozen=True, eq=False)
class SafeArea:
    """The range's safe landing area: a circle of ``radius_m`` about the pad, or a polygon
    (m east/north, vertices in order, closed implicitly)."""

    label: str
    radius_m: float | None = None
    polygon: np.ndarray | None = None

    @classmethod
    def circle(cls, radius_m: float) -> "SafeArea":
        if not (radius_m > 0 and math.isfinite(radius_m)):
            raise InputError.single("--radius", "", f"must be a positive number of metres, got {radius_m}")
        return cls(f"radius {radius_m:g} m", radius_m=float(radius_m))

    @classmethod
    def from_csv(cls, path: str | Path) -> "SafeArea":
        """A polygon from CSV rows ``x_m,y_m`` (m east, north of the pad; header optional)."""
        label = str(path)
        try:
            with open(path, newline="", encoding="utf-8") as f:
                lines = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
        except OSError as exc:
            raise InputError.single(label, "", f"cannot read the boundary: {exc.strerror or exc}") from None
        if lines and [c.strip() for c in lines[0]] == ["x_m", "y_m"]:
            lines = lines[1:]
        points = []
        for k, row in enumerate(lines, start=1):
            try:
                x, y = (float(c) for c in row)
            except ValueError:
                raise InputError.single(label, f"row {k}", f"expected two numbers x_m,y_m, got {','.join(row)!r}") from None
            if not (math.isfinite(x) and math.isfinite(y)):
                raise InputError.single(label, f"row {k}", "coordinates must be finite")
            points.append((x, y))
        if len(points) < 3:
            raise InputError.single(label, "", f"a boundary polygon needs at least 3 vertices, got {len(points)}")
        return cls(f"boundary {Path(path).name} ({len(points)} vertices)", polygon=np.array(points, dtype=float))

    def outside(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Boolean mask of the points strictly outside (circle) / outside by the even-odd
        rule (polygon; a point exactly on an edge may fall either way)."""
        if self.radius_m is not None:
            return np.hypot(x, y) > self.radius_m
        poly = self.polygon
        inside = np.zeros(len(x), dtype=bool)
        xj, yj = poly[-1]
        for xi, yi in poly:  # ray casting toward +x (even-odd rule)
            crosses = (yi > y) != (yj > y)
            with np.errstate(divide="ignore", invalid="ignore"):
                x_at = xi + (y - yi) * (xj - xi) / (yj - yi)
            inside ^= crosses & (x < x_at)
            xj, yj = xi, yi
        return ~inside

    def as_dict(self) -> dict[str, Any]:
        if self.radius_m is not None:
            return {"kind": "radius", "radius_m": self.radius_m, "label": self.label}
        return {"kind": "polygon", "vertices_m": self.polygon.tolist(), "label": self.label}


class _Moments:
    """Running mean and co-moment of d-dimensional points, merged block by block."""

    def __init__(self, d: int) -> None:
        self.n = 0
        self.mean = np.zeros(d)
        self.m2 = np.zeros((d, d))

    def add_block(self, pts: np.ndarray) -> None:
        nb = len(pts)
        if nb == 0:
            return
        mb = pts.mean(axis=0)
        dev = pts - mb
        m2b = dev.T @ dev
        if self.n == 0:
            self.n, self.mean, self.m2 = nb, mb, m2b
            return
        n = self.n + nb
        delta = mb - self.mean
        self.mean = self.mean + delta * (nb / n)
        self.m2 = self.m2 + m2b + np.outer(delta, delta) * (self.n * nb / n)
        self.n = n

    def cov(self) -> np.ndarray:
        return self.m2 / (self.n - 1) if self.n >= 2 else np.zeros_like(self.m2)


class LegAccumulator:
    """One leg's landing and apogee statistics, fed column blocks of ok runs."""

    def __init__(self, area: SafeArea | None) -> None:
        self.area = area
        self.landing = _Moments(2)
        self.apogee = _Moments(1)
        self.max_distance = -math.inf
        self.max_apogee = -math.inf
        self.outside = 0
        self.sample_landing: list[np.ndarray] = []
        self.sample_apogee: list[np.ndarray] = []
        #: Every successful run's apogee altitude (m above the pad), block by block.
        self.apogee_altitudes: list[np.ndarray] = []

    def add_block(self, land: np.ndarray, apo: np.ndarray, land_sampled: np.ndarray, apo_sampled: np.ndarray) -> None:
        land_ok = np.all(np.isfinite(land), axis=1)
        apo_ok = np.all(np.isfinite(apo), axis=1)
        land_pts, apo_pts = land[land_ok], apo[apo_ok]
        self.landing.add_block(land_pts)
        self.apogee.add_block(apo_pts[:, 2:3])
        if len(land_pts):
            self.max_distance = max(self.max_distance, float(np.max(np.hypot(land_pts[:, 0], land_pts[:, 1]))))
            if self.area is not None:
                self.outside += int(np.count_nonzero(self.area.outside(land_pts[:, 0], land_pts[:, 1])))
        if len(apo_pts):
            self.max_apogee = max(self.max_apogee, float(np.max(apo_pts[:, 2])))
            self.apogee_altitudes.append(apo_pts[:, 2].copy())
        self.sample_landing.append(land[land_ok & land_sampled])
        self.sample_apogee.append(apo[apo_ok & apo_sampled])


def plot_sample_mask(n: int, seed: int, limit: int = PLOT_SAMPLE) -> np.ndarray | None:
    """Which run indices the scatter plots show: None (all) for n ≤ limit, else a mask
    of ``limit`` indices drawn without replacement from a generator of the run seed."""
    if n <= limit:
        return None
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(2**63 - 1,)))  # no run uses this key
    mask = np.zeros(n, dtype=bool)
    mask[rng.choice(n, size=limit, replace=False)] = True
    return mask


def column_prefix(leg: str) -> str:
    """The prefix of a stage's runs.csv columns: ``""`` for a single stage (``main``), else
    its name with anything but letters, digits, ``+``, ``-`` and ``_`` as ``_``, then ``_``."""
    if is_lone_stage(leg):
        return ""
    return "".join(c if c.isalnum() or c in "+-_" else "_" for c in leg) + "_"


class MonteAccumulator:
    """Feeds on runs.csv rows (text fields, in index order) and keeps only running figures."""

    def __init__(self, columns: Sequence[str], legs: Sequence[str], n: int, seed: int,
                 area: SafeArea | None = None, sample_limit: int = PLOT_SAMPLE) -> None:
        self.columns, self.legs, self.n_planned, self.seed = tuple(columns), tuple(legs), n, seed
        self.area = area
        self.sample_mask = plot_sample_mask(n, seed, sample_limit)
        self.i_status, self.i_reason = self.columns.index("status"), self.columns.index("reason")
        self.i_warnings = self.columns.index("warnings") if "warnings" in self.columns else None
        #: Runs in which each warning code was raised (counted in the summary, docs/monte-carlo.md).
        self.warning_counts: dict[str, int] = {}
        self._cols: dict[str, list[int]] = {}
        for leg in self.legs:
            prefix = column_prefix(leg)
            names = ("landing_x_m", "landing_y_m", "apogee_x_m", "apogee_y_m", "apogee_alt_m")
            self._cols[leg] = [self.columns.index(prefix + c) for c in names]
        self.legs_acc = {leg: LegAccumulator(area) for leg in self.legs}
        self.n_runs = 0
        self.n_failed = 0
        self.failures: list[dict[str, Any]] = []
        self._block: list[list[str]] = []

    def add(self, row: list[str]) -> None:
        """One run's row; rows must come in index order."""
        self.n_runs += 1
        if self.i_warnings is not None and row[self.i_warnings]:
            for code in row[self.i_warnings].split(";"):
                self.warning_counts[code] = self.warning_counts.get(code, 0) + 1
        if row[self.i_status] != "ok":
            self.n_failed += 1
            if len(self.failures) < 50:
                self.failures.append({"index": int(row[0]), "reason": row[self.i_reason]})
            return
        self._block.append(row)
        if len(self._block) >= BLOCK:
            self._flush()

    def add_all(self, rows: Iterable[list[str]]) -> "MonteAccumulator":
        """Every row of ``rows`` (in index order), then :meth:`finish`."""
        for row in rows:
            self.add(row)
        return self.finish()

    def finish(self) -> "MonteAccumulator":
        """Merge the rows still waiting in the current block."""
        self._flush()
        return self

    def _flush(self) -> None:
        block, self._block = self._block, []
        if not block:
            return
        index = np.array([int(r[0]) for r in block])
        sampled = np.ones(len(block), dtype=bool) if self.sample_mask is None else self.sample_mask[index]
        for leg, cols in self._cols.items():
            vals = np.array([[float(r[j]) if r[j] != "" else math.nan for j in cols] for r in block], dtype=float)
            self.legs_acc[leg].add_block(vals[:, 0:2], vals[:, 2:5], sampled, sampled)

    @property
    def sampled(self) -> bool:
        """True when the scatter plots show a random subset, not every run."""
        return self.sample_mask is not None

