"""Write ``rocketsim/data/wind_sigma.csv``, the wind Gaussian process covariance (15×15).

Source: ``octave/SIGMA.csv`` in the shared reference folder (``../shared/reference``
beside the checkout, ``$ROCKETSIM_REFERENCE`` or ``--reference DIR``). That file is the
toolbox's ``SIGMA.mat`` written as text; it is the same matrix as the CRS
``Uncertainty.xml`` ``<Sigma>`` (reference/octave/README.md).

Output format (read by :func:`rocketsim.monte.wind.read_matrix_csv`): ``#`` comment lines
naming the source, then 15 rows of 15 comma-separated values (``repr`` of each float, so
the numbers round-trip exactly). The matrix is written as stored (symmetric to 4e-9);
the loader symmetrises it.

Usage: ``python tools/build_wind_sigma.py [--reference DIR] [--out FILE]``.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]


def _reference_dir(given: str | None) -> Path:
    if given:
        return Path(given)
    env = os.environ.get("ROCKETSIM_REFERENCE")
    return Path(env) if env else REPO.parent / "shared" / "reference"


def build(source: Path, out: Path) -> np.ndarray:
    """Read ``source`` (comma-separated 15×15), check it, write ``out``; returns the matrix."""
    text = source.read_text(encoding="utf-8")
    sigma = np.array([[float(v) for v in line.split(",")] for line in text.splitlines() if line.strip()])
    if sigma.shape != (15, 15) or not np.all(np.isfinite(sigma)):
        raise SystemExit(f"{source}: expected a finite 15x15 matrix, got shape {sigma.shape}")
    asym = float(np.max(np.abs(sigma - sigma.T)))
    if asym > 1e-6 * float(np.max(np.abs(sigma))):
        raise SystemExit(f"{source}: not symmetric (max |S - S^T| = {asym:g})")
    digest = hashlib.sha256(source.read_bytes()).hexdigest()
    lines = [
        "# rocketsim wind Gaussian process covariance SIGMA (15 x 15) of the weight vector w",
        "# basis: column 1 constant, columns 2-15 exp(-(h - c)^2 / (2 * 1000^2)), c = 0, 1000, ..., 13000 m",
        "# source: Cambridge Rocketry Toolbox SIGMA.mat via github:caiodf/CRT_mod 4f46ac7 (reference/octave/SIGMA.csv)",
        f"# source sha256: {digest}",
        "# written by tools/build_wind_sigma.py; rows = rows, comma separated, units (m/s)^2",
    ]
    lines += [",".join(repr(float(v)) for v in row) for row in sigma]
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return sigma


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", help="the shared reference folder")
    parser.add_argument("--out", default=str(REPO / "rocketsim" / "data" / "wind_sigma.csv"))
    args = parser.parse_args(argv)
    source = _reference_dir(args.reference) / "octave" / "SIGMA.csv"
    if not source.is_file():
        print(f"not found: {source}", file=sys.stderr)
        return 2
    build(source, Path(args.out))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
