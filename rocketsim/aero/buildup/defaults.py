"""Defaults of the build-up and the axes of its tables.

**Finish** (surface roughness height, m): OpenRocket's classes (Niskanen 2009 table 3.2
after Hoerner 1965 p. 5-3, as docs/mission.md names them): polished 2 µm, smooth 20 µm,
regular 60 µm, unfinished 150 µm, rough 500 µm. The default is "regular" (60 µm,
OpenRocket's "regular paint"): a painted high-power airframe (spray can over filled
cardboard, phenolic or glass-fibre tube) is neither polished nor raw; Hoerner's table puts
mass-production aircraft paint at 20 µm and badly sprayed paint at 200 µm.

**Fin profile** when a fin set gives none: ``"rounded"``. High-power fins are flat plates
(G10/G12 glass fibre, aircraft plywood) whose leading and trailing edges builders sand
round or bevel, as the building guides recommend (G. H. Stine & B. Stine, *Handbook of
Model Rocketry*, 7th ed., 2004, on finishing fins). A square edge doubles a CLV2-sized rocket's fin drag (Cd 0.80
against 0.60 in OpenRocket); "square" is OpenRocket's default because a cut plate is
square, not because a finished rocket is. Rounded is also the lower-drag, higher-apogee
choice: an altitude waiver is checked against the higher estimate.

**Axes**: Mach 0 … 5 (0.05 steps to 0.7, 0.02 through the transonic 0.7–1.3, 0.05 to 2,
0.1 to 5); log₁₀ Re on the configuration's length from 3 to 9.5 in eighths of a decade
(a 2 m rocket at 1 m/s is Re ≈ 1.3·10⁵; at Mach 5 low down ≈ 2·10⁸).
"""

from __future__ import annotations

import numpy as np

from rocketsim.arrays import sorted_unique

FINISHES: dict[str, float] = {
    "polished": 2e-6,
    "smooth": 20e-6,
    "regular": 60e-6,
    "unfinished": 150e-6,
    "rough": 500e-6,
}
DEFAULT_FINISH = "regular"
DEFAULT_FINISH_M = FINISHES[DEFAULT_FINISH]
DEFAULT_FIN_PROFILE = "rounded"


# The axes are constants, built once; the functions hand out copies, which every table
# then owns.
_MACH_AXIS = sorted_unique(np.round(np.concatenate((
    np.arange(0.0, 0.7, 0.05),
    np.arange(0.7, 1.3, 0.02),
    np.arange(1.3, 2.0, 0.05),
    np.arange(2.0, 5.0 + 1e-9, 0.1),
)), 10))
_LOG10_RE_AXIS = np.round(np.arange(3.0, 9.5 + 1e-9, 0.125), 10)


def mach_axis() -> np.ndarray:
    """The tables' Mach axis (ascending, 0 … 5)."""
    return _MACH_AXIS.copy()


def log10_re_axis() -> np.ndarray:
    """The tables' log₁₀ Re axis (3 … 9.5 in steps of 1/8)."""
    return _LOG10_RE_AXIS.copy()
