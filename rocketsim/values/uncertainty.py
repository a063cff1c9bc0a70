"""The default standard deviations of a Monte Carlo's perturbed inputs (the ``[monte]``
table of a mission; manual Table 4) and the names of its failure probabilities."""

from __future__ import annotations

#: The scalar standard deviations and their defaults (manual Table 4 / CRS Uncertainty.xml).
DEFAULTS: dict[str, float] = {
    "cd_mult": 0.2,
    "cn_mult": 0.1,
    "cp_mult": 0.1,
    "cdd_mult": 0.1,
    "cdp_mult": 0.1,
    "thrust": 0.01,
    "declination": 1.0,
    "wind_scale": 1.0,
}
#: Failure probabilities (0: off).
PROBABILITIES: tuple[str, ...] = ("ignition_failure", "ejection_failure")
