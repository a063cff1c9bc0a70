"""The wind Gaussian process of the toolbox's ``rocketflight_monte`` (manual §3.3, Table 4).

A run's horizontal wind perturbation is ΔX(h) = Φ(h)·w_x and ΔY(h) = Φ(h)·w_y, with two
independent weight vectors w ~ N(MU, SIGMA) (the toolbox's wind model, manual §3.3;
docs/monte-carlo.md). Φ has 15 columns: the constant 1, then Gaussian
bumps exp(−(h − c)²/(2·1000²)) centred at c = 0, 1000, …, 13 000 m. As in the toolbox the
profile is formed on the basis altitudes H = 0, 10, 110, …, 11 910 m and interpolated
linearly to the atmosphere table's altitudes.

Choices made here (and why):

* **Above 11 910 m the perturbation is held** at its top value. CRS and the toolbox
  extrapolate the last 100 m segment linearly, which on a table reaching 86 km (ISA)
  multiplies that segment's slope by ~740 and gives winds of hundreds of m/s.
* **h is height above the pad** (table altitude ASL − site altitude). The process
  describes forecast error in the boundary layer and above, which follows the ground;
  for a pad at sea level (every toolbox example) this is the same as ASL. Below the pad
  the ground value is held.
* **Sign**: the perturbation is added to the table's wind, which in rocketsim is the
  air's velocity (docs/atmosphere.md). With the default MU = 0 the sign is immaterial; a
  non-zero MU is therefore read as an air-velocity (toward) offset — negate a toolbox MU.
* Sampling uses the eigen-decomposition SIGMA = V Λ Vᵀ: w = MU + V Λ^½ n, n ~ N(0, I),
  as Netlab's ``gsamp`` and CRS do (tiny negative eigenvalues from round-off clipped to 0).
* The vertical wind, density and temperature are not perturbed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.errors import InputError

N_WEIGHTS = 15
#: Altitudes at which the basis is tabulated, m: 0, 10, 110, 210, …, 11 910 (121 values).
BASIS_ALTITUDES_M = np.concatenate([[0.0], np.arange(10.0, 11_911.0, 100.0)])
#: Centres of the 14 Gaussian bumps, m, and their width (standard deviation), m.
RBF_CENTRES_M = np.arange(0.0, 13_001.0, 1000.0)
RBF_WIDTH_M = 1000.0


def basis_matrix(altitude_m: np.ndarray | None = None) -> np.ndarray:
    """Φ: (len(h), 15) matrix of the basis functions at heights ``altitude_m`` (default H)."""
    h = BASIS_ALTITUDES_M if altitude_m is None else np.asarray(altitude_m, dtype=float)
    bumps = np.exp(-((h[:, None] - RBF_CENTRES_M[None, :]) ** 2) / (2.0 * RBF_WIDTH_M**2))
    return np.column_stack([np.ones_like(h), bumps])


#: Φ on :data:`BASIS_ALTITUDES_M` (121×15), computed once.
PHI = basis_matrix()
PHI.setflags(write=False)


def read_matrix_csv(path: str | Path, label: str | None = None) -> np.ndarray:
    """A numeric matrix from text: ``#`` comments, values separated by commas or blanks.

    Raises :class:`InputError` naming the file and line for anything unreadable.
    """
    path = Path(path)
    label = label or path.name
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError.single(label, "", f"cannot read: {exc}") from None
    rows: list[list[float]] = []
    for number, line in enumerate(text.splitlines(), start=1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        try:
            rows.append([float(v) for v in line.replace(",", " ").replace(";", " ").split()])
        except ValueError:
            raise InputError.single(label, f"line {number}", f"not a list of numbers: {line[:60]!r}") from None
    if not rows or len({len(r) for r in rows}) != 1:
        raise InputError.single(label, "", "expected a rectangular table of numbers")
    matrix = np.array(rows)
    if not np.all(np.isfinite(matrix)):
        raise InputError.single(label, "", "contains non-finite values")
    return matrix


def default_sigma() -> np.ndarray:
    """The shipped SIGMA (``rocketsim/data/wind_sigma.csv``, from the toolbox's SIGMA.mat)."""
    ref = resources.files("rocketsim").joinpath("data/wind_sigma.csv")
    with resources.as_file(ref) as path:
        return read_matrix_csv(path, "rocketsim/data/wind_sigma.csv")


def check_mu(mu: np.ndarray, label: str) -> np.ndarray:
    """MU as a (15,) vector (a 15×1 or 1×15 table is accepted)."""
    mu = np.asarray(mu, dtype=float).reshape(-1)
    if mu.shape != (N_WEIGHTS,) or not np.all(np.isfinite(mu)):
        raise InputError.single(label, "", f"wind MU must be {N_WEIGHTS} finite numbers, got {mu.size}")
    return mu


def check_sigma(sigma: np.ndarray, label: str) -> np.ndarray:
    """SIGMA symmetrised, after checking shape, symmetry and positive semi-definiteness."""
    sigma = np.asarray(sigma, dtype=float)
    if sigma.shape != (N_WEIGHTS, N_WEIGHTS):
        raise InputError.single(label, "", f"wind SIGMA must be {N_WEIGHTS}x{N_WEIGHTS}, got {sigma.shape}")
    scale = max(float(np.max(np.abs(sigma))), 1e-300)
    if np.max(np.abs(sigma - sigma.T)) > 1e-6 * scale:
        raise InputError.single(label, "", "wind SIGMA is not symmetric")
    sym = 0.5 * (sigma + sigma.T)
    if np.min(np.linalg.eigvalsh(sym)) < -1e-8 * scale:
        raise InputError.single(label, "", "wind SIGMA is not positive semi-definite")
    return sym


@dataclass(frozen=True, eq=False)
class WindProcess:
    """w ~ N(mu, sigma) for each horizontal axis, scaled about mu by ``scale``.

    ``factor`` is V Λ^½ (15×15), so a draw is ``mu + scale · factor @ n``.
    """

    mu: np.ndarray
    sigma: np.ndarray
    scale: float = 1.0
    factor: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        values, vectors = np.linalg.eigh(self.sigma)
        object.__setattr__(self, "factor", vectors * np.sqrt(np.clip(values, 0.0, None))[None, :])

    @property
    def is_zero(self) -> bool:
        """True when every draw equals MU = 0 (no wind perturbation at all)."""
        return (self.scale == 0.0 or not np.any(self.sigma)) and not np.any(self.mu)

    def draw(self, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """(w_x, w_y): two independent weight vectors (30 standard normals from ``rng``)."""
        n = rng.standard_normal((2, N_WEIGHTS))
        wx = self.mu + self.scale * (self.factor @ n[0])
        wy = self.mu + self.scale * (self.factor @ n[1])
        return wx, wy


def profile(weights: np.ndarray, height_m: np.ndarray) -> np.ndarray:
    """Φ·w on the basis altitudes, interpolated linearly to ``height_m`` above the pad
    (held below 0 m and above 11 910 m), m/s."""
    on_basis = PHI @ np.asarray(weights, dtype=float)
    return np.interp(np.asarray(height_m, dtype=float), BASIS_ALTITUDES_M, on_basis)


def perturbed_atmosphere(
    table: AtmosphereTable, wx: np.ndarray, wy: np.ndarray, site_altitude_m: float
) -> AtmosphereTable:
    """``table`` with ΔX (east) and ΔY (north) added to the air's velocity."""
    h = table.altitude_m - site_altitude_m
    return AtmosphereTable(
        table.altitude_m,
        table.wind_east_mps + profile(wx, h),
        table.wind_north_mps + profile(wy, h),
        table.wind_up_mps,
        table.density_kgm3,
        table.temperature_K,
        source=table.source + " + wind GP",
        data_range_m=table.data_range_m,
    )
