"""The Monte Carlo uncertainty model (manual Table 4; CRS defaults; docs/monte-carlo.md).

Every value is a standard deviation; 0 switches that perturbation off.

| key | default | what one run draws |
|---|---|---|
| ``cd_mult`` | 0.2 | c ~ N(1, σ) > 0 multiplies the whole drag table (power on and off) |
| ``cn_mult`` | 0.1 | CNα × N(1, σ) > 0 |
| ``cp_mult`` | 0.1 | the static-margin arm (Xcp − CG at lift-off) × k, k ~ N(1, σ) truncated to k > 0 |
| ``cdd_mult`` | 0.1 | the main canopy's Cd·S × N(1, σ) > 0 (CRS ``CDd``: parachute entry 0, the main) |
| ``cdp_mult`` | 0.1 | every other canopy (drogue, drogueless "parachute") × N(1, σ) > 0 (CRS ``CDp``) |
| ``thrust`` | 0.01 | the whole thrust curve × N(1, σ) truncated to ±1σ (CRS; mass table untouched) |
| ``declination`` | 1° | rail declination N(De, σ) truncated to ±1σ (CRS; bearing not perturbed) |
| ``wind_mu``/``wind_sigma`` | 0 / shipped SIGMA | wind Gaussian process weights (:mod:`rocketsim.monte.wind`) |
| ``wind_scale`` | 1 | multiplies the wind perturbation about MU (0 = no wind perturbation) |
| ``ignition_failure`` | 0 | probability that a motor not lit at launch (an air-start, an upper stage's motor) fails to light |
| ``ejection_failure`` | 0 | probability that a stage's ejection charge fails (its ``ejection`` devices never open) |

**Several motors.** Every motor is perturbed: the first motor of the mission (the bottom
stage's, the toolbox's single thrust draw) takes ``thrust_mult``; each further motor
(each motor of a cluster, every stage's motors, bottom stage first) draws its own
multiplier from the same distribution, after the toolbox's draws, so a one-motor mission's
runs are the same as before. One wind draw is shared by every stage.

**CP.** CRS multiplies the *absolute* Xcp (distance from the nose tip) by N(1, 0.1): for
a 1.5 m Xcp that is σ = 0.15 m, more than the whole margin of a 1-calibre design, so
about one run in six of a stable rocket flies unstable — not an uncertainty of the
design but an impossible one. The toolbox adds N(0, 0.1) m, which has the same flaw.
Here the *arm* from the lift-off CG to the CP is scaled instead (``Perturbation.cp_arm_mult``
applies the same k to every configuration of a staged rocket): the margin varies by
σ·100 % of itself, and a draw of k is truncated to k > 0, so a stable design stays stable.

Where the manual and CRS disagree on the canopy labels (the manual's Table 4 calls CDD the
drogue and CDP the main, the CRS core applies CDd to the main), the CRS core is followed;
with the defaults (both 0.1) the two readings give the same distribution.

Reproducibility: run ``i`` uses ``default_rng(SeedSequence(seed).spawn(n)[i])``, computed
directly as ``SeedSequence(seed, spawn_key=(i,))`` (the same generator, without making
n children). Run 0 is the nominal flight and draws nothing. Draws are made in a fixed
order (cd, cn, cp, main, drogue, thrust, declination, wind x, wind y, then each further
motor's thrust, each air-start's ignition, each stage's ejection charge); a σ or
probability of 0 draws nothing for that variable.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.errors import InputError
from rocketsim.flight.inputs import NOMINAL, Perturbation
from rocketsim.values.mission import Mission
from rocketsim.values.uncertainty import DEFAULTS, PROBABILITIES
from rocketsim.monte.wind import N_WEIGHTS, WindProcess, basis_matrix, check_mu, check_sigma, default_sigma, perturbed_atmosphere, read_matrix_csv

_MAX_REJECTIONS = 10_000


@dataclass(frozen=True, eq=False)
class UncertaintyModel:
    """Standard deviations of every perturbed input, and the wind process."""

    cd_mult: float = DEFAULTS["cd_mult"]
    cn_mult: float = DEFAULTS["cn_mult"]
    cp_mult: float = DEFAULTS["cp_mult"]
    cdd_mult: float = DEFAULTS["cdd_mult"]
    cdp_mult: float = DEFAULTS["cdp_mult"]
    thrust: float = DEFAULTS["thrust"]
    declination: float = DEFAULTS["declination"]
    wind: WindProcess | None = None
    ignition_failure: float = 0.0
    ejection_failure: float = 0.0

    def __post_init__(self) -> None:
        if self.wind is None:
            object.__setattr__(self, "wind", WindProcess(np.zeros(N_WEIGHTS), default_sigma()))

    def as_dict(self) -> dict[str, Any]:
        """The model as plain data (for ``summary.json``)."""
        out: dict[str, Any] = {k: float(getattr(self, k)) for k in DEFAULTS if k != "wind_scale"}
        out.update({k: float(getattr(self, k)) for k in PROBABILITIES})
        out["wind_scale"] = float(self.wind.scale)
        out["wind_mu"] = [float(v) for v in self.wind.mu]
        phi0 = basis_matrix(np.zeros(1))[0]
        out["wind_sd_at_pad_mps"] = float(self.wind.scale * np.sqrt(phi0 @ self.wind.sigma @ phi0))
        return out


def zero_model() -> UncertaintyModel:
    """Every uncertainty off: each run flies the nominal flight."""
    return UncertaintyModel(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, WindProcess(np.zeros(N_WEIGHTS), np.zeros((N_WEIGHTS, N_WEIGHTS)), 0.0))


def _resolve(value: Any, base: Path | None) -> Path:
    path = Path(value)
    return path if path.is_absolute() or base is None else base / path


def uncertainty_model(mission: Mission, overrides: dict[str, Any] | None = None) -> UncertaintyModel:
    """The model for ``mission``: defaults, then its ``[monte]`` table, then ``overrides``.

    Keys as in ``[monte]``. ``wind_mu`` is 15 numbers or a file, ``wind_sigma`` a file
    (15×15; :func:`rocketsim.monte.wind.read_matrix_csv`); file names in the mission
    resolve against its folder, :class:`~pathlib.Path` overrides are used as given.
    """
    label = mission.source_label
    base = mission.path.parent if mission.path else None
    settings: dict[str, Any] = dict(mission.monte or {})
    settings.update({k: v for k, v in (overrides or {}).items() if v is not None})
    scalars = {}
    for key, default in DEFAULTS.items():
        value = float(settings.get(key, default))
        if not np.isfinite(value) or value < 0:
            raise InputError.single(label, f"monte.{key}", f"must be a finite number >= 0, got {value}")
        scalars[key] = value
    mu = np.zeros(N_WEIGHTS)
    raw_mu = settings.get("wind_mu")
    if isinstance(raw_mu, (str, Path)):
        path = _resolve(raw_mu, base if isinstance(raw_mu, str) else None)
        mu = check_mu(read_matrix_csv(path), path.name)
    elif raw_mu is not None:
        mu = check_mu(np.asarray(raw_mu, dtype=float), f"{label}: monte.wind_mu")
    raw_sigma = settings.get("wind_sigma")
    if raw_sigma is not None:
        path = _resolve(raw_sigma, base if isinstance(raw_sigma, str) else None)
        sigma = check_sigma(read_matrix_csv(path), path.name)
    else:
        sigma = check_sigma(default_sigma(), "rocketsim/data/wind_sigma.csv")
    wind = WindProcess(mu, sigma, scalars.pop("wind_scale"))
    for key in PROBABILITIES:
        value = float(settings.get(key) or 0.0)
        if not 0.0 <= value <= 1.0:
            raise InputError.single(label, f"monte.{key}", f"must be a probability in [0, 1], got {value}")
        scalars[key] = value
    return UncertaintyModel(**scalars, wind=wind)


def rng_for_run(seed: int, index: int) -> np.random.Generator:
    """The generator of run ``index``: ``default_rng(SeedSequence(seed).spawn(n)[index])``."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(index,)))


def truncated_normal(rng: np.random.Generator, mean: float, sd: float, low: float, high: float) -> float:
    """N(mean, sd) restricted to (low, high) by resampling; ``mean`` when sd is 0."""
    if sd == 0.0:
        return float(mean)
    for _ in range(_MAX_REJECTIONS):
        x = mean + sd * float(rng.standard_normal())
        if low < x < high:
            return x
    return float(mean)  # unreachable for any interval that contains the mean


@dataclass(frozen=True, eq=False)
class RunDraw:
    """Everything one run perturbs: the kernel's :class:`Perturbation` (multipliers, 1 =
    nominal; the motors that fail to light and the ejections that fail), the run's rail
    declination in degrees and the wind weights (15 each, east and north; None: no wind
    perturbation)."""

    index: int
    perturbation: Perturbation = NOMINAL
    declination_deg: float = 0.0
    wind_x: np.ndarray | None = None
    wind_y: np.ndarray | None = None

    def extra_field(self, column: str) -> str:
        """The runs.csv text of one of the extra draws (``runner.extra_columns``)."""
        p = self.perturbation
        if column == "motor_thrust_mults":
            return ";".join(repr(float(m)) for _, m in p.motor_thrust)
        if column == "unlit_motors":
            return ";".join(".".join(map(str, k)) for k in sorted(p.unlit_motors))
        if column == "failed_ejections":
            return ";".join(str(k) for k in sorted(p.failed_ejections))
        raise KeyError(column)

    def atmosphere(self, table: AtmosphereTable, site_altitude_m: float) -> AtmosphereTable:
        """The run's atmosphere: ``table`` with its wind perturbation (unchanged if none)."""
        if self.wind_x is None or self.wind_y is None:
            return table
        return perturbed_atmosphere(table, self.wind_x, self.wind_y, site_altitude_m)


def motor_keys(mission: Mission) -> list[tuple[int, int, int]]:
    """Every motor of the mission as (stage, mount, motor-in-cluster), bottom stage first."""
    return [(k, i, c) for k in range(len(mission.stages) - 1, -1, -1)
            for i, mount in enumerate(mission.stages[k].motors) for c in range(mount.count)]


def _air_starts(mission: Mission) -> list[tuple[int, int, int]]:
    """The motors not lit at launch (air-starts, upper stages' motors)."""
    return [key for key in motor_keys(mission) if mission.stages[key[0]].motors[key[1]].ignition.event != "launch"]


def _ejection_stages(mission: Mission) -> list[int]:
    """Stages with a device that opens on the ejection charge."""
    return [k for k, st in enumerate(mission.stages)
            if any(getattr(q, "deploy", None) is not None and q.deploy.event == "ejection" for q in st.parts)]


def draw_run(model: UncertaintyModel, seed: int, index: int, declination_deg: float,
             mission: Mission | None = None) -> RunDraw:
    """Run ``index``'s draw; run 0 is nominal. ``declination_deg`` is the rail's setting;
    ``mission`` (when given) adds the draws of its further motors and failures."""
    if index == 0:
        if mission is not None and len(motor_keys(mission)) > 1:
            return RunDraw(0, Perturbation(motor_thrust=tuple((key, 1.0) for key in motor_keys(mission))),
                           declination_deg=declination_deg)
        return RunDraw(0, declination_deg=declination_deg)
    rng = rng_for_run(seed, index)
    inf = np.inf
    cd = truncated_normal(rng, 1.0, model.cd_mult, 0.0, inf)
    cn = truncated_normal(rng, 1.0, model.cn_mult, 0.0, inf)
    cp = truncated_normal(rng, 1.0, model.cp_mult, 0.0, inf)
    main = truncated_normal(rng, 1.0, model.cdd_mult, 0.0, inf)
    drogue = truncated_normal(rng, 1.0, model.cdp_mult, 0.0, inf)
    # ±1σ truncation as in CRS (MonteFy.cpp); the closed interval's ends have measure 0.
    thrust = truncated_normal(rng, 1.0, model.thrust, 1.0 - model.thrust, 1.0 + model.thrust)
    dec = truncated_normal(rng, declination_deg, model.declination,
                           declination_deg - model.declination, declination_deg + model.declination)
    wind_x = wind_y = None
    if not model.wind.is_zero:
        wind_x, wind_y = model.wind.draw(rng)
    if mission is None:
        return RunDraw(index, Perturbation(cd_mult=cd, cna_mult=cn, cp_arm_mult=cp, thrust_mult=thrust,
                                           drogue_mult=drogue, main_mult=main), dec, wind_x, wind_y)
    keys = motor_keys(mission)
    motor_thrust: tuple = ()
    if len(keys) > 1:
        # The first motor keeps the toolbox's draw; each further one draws its own.
        own = [thrust] + [truncated_normal(rng, 1.0, model.thrust, 1.0 - model.thrust, 1.0 + model.thrust)
                          for _ in keys[1:]]
        motor_thrust = tuple(zip(keys, own))
    unlit = frozenset(key for key in _air_starts(mission)
                      if model.ignition_failure > 0.0 and float(rng.random()) < model.ignition_failure)
    failed = frozenset(k for k in _ejection_stages(mission)
                       if model.ejection_failure > 0.0 and float(rng.random()) < model.ejection_failure)
    perturbation = Perturbation(cd_mult=cd, cna_mult=cn, cp_arm_mult=cp, thrust_mult=thrust, drogue_mult=drogue,
                                main_mult=main, unlit_motors=unlit, failed_ejections=failed, motor_thrust=motor_thrust)
    return RunDraw(index, perturbation, dec, wind_x, wind_y)
