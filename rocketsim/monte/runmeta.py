"""The settings a runs.csv was made with, kept beside it so ``--resume`` never mixes two
models in one file.

``runs.csv`` rows carry the seed but not the uncertainty model, the flags or the mission,
so a resume with another ``--cd-mult`` would silently append runs of another model. At
the start of every run the runner writes (atomically) a small JSON sidecar,
``.runs.json`` beside ``runs.csv`` (``.<stem>.json`` in general): the seed, n, the
ballistic flag, the uncertainty model's scalar σ's and a SHA-256 of its parameters
(scalars, wind mean and covariance), and a SHA-256 of the mission file's text. A resume
compares them and refuses a mismatch with an :class:`InputError` per differing setting;
n may grow or shrink (that is what a resume does). A file from before the sidecar has
none: it resumes on the seed check alone.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from rocketsim.errors import InputError, Problem
from rocketsim.flight.fly import PreparedMission
from rocketsim.monte.uncertainty import DEFAULTS, UncertaintyModel
from rocketsim.atomic import atomic_write_text

FORMAT = 1
_HINT = "resume with the same settings or run without --resume"


def sidecar_path(runs_csv: str | os.PathLike[str]) -> Path:
    """``.runs.json`` for ``runs.csv`` (``.<stem>.json`` beside any other name)."""
    path = Path(runs_csv)
    return path.with_name(f".{path.stem}.json")


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _array_sha256(values: np.ndarray) -> str:
    return _sha256(np.ascontiguousarray(values, dtype="<f8").tobytes())


def model_parameters(model: UncertaintyModel) -> dict[str, Any]:
    """The model's parameters as plain data: every σ, and digests of the wind mean and covariance."""
    out: dict[str, Any] = {k: float(getattr(model, k)) for k in DEFAULTS if k != "wind_scale"}
    out["wind_scale"] = float(model.wind.scale)
    out["wind_mu"] = _array_sha256(model.wind.mu)
    out["wind_sigma"] = _array_sha256(model.wind.sigma)
    return out


def _mission_sha256(prepared: PreparedMission) -> str | None:
    path = prepared.mission.path
    if path is None:
        return None
    try:
        return _sha256(Path(path).read_bytes())
    except OSError:
        return None


def run_settings(prepared: PreparedMission, model: UncertaintyModel, *, seed: int, n: int,
                 ballistic_failure: bool) -> dict[str, Any]:
    """What the sidecar records for one run."""
    params = model_parameters(model)
    return {
        "format": FORMAT,
        "seed": int(seed),
        "n": int(n),
        "ballistic_failure": bool(ballistic_failure),
        "uncertainty": params,
        "uncertainty_sha256": _sha256(json.dumps(params, sort_keys=True).encode("utf-8")),
        "mission": prepared.mission.source_label,
        "mission_sha256": _mission_sha256(prepared),
    }


def write_settings(runs_csv: str | os.PathLike[str], settings: dict[str, Any]) -> Path:
    """Write the sidecar of ``runs_csv`` (atomically)."""
    return atomic_write_text(sidecar_path(runs_csv), json.dumps(settings, indent=2) + "\n")


def _differences(old: dict[str, Any], new: dict[str, Any]) -> list[str]:
    out: list[str] = []
    if old.get("seed") != new["seed"]:
        out.append(f"was started with seed {old.get('seed')}, not {new['seed']}")
    if bool(old.get("ballistic_failure")) != new["ballistic_failure"]:
        out.append(f"was started {'with' if old.get('ballistic_failure') else 'without'} --ballistic-failure")
    if old.get("uncertainty_sha256") != new["uncertainty_sha256"]:
        was, now = old.get("uncertainty") or {}, new["uncertainty"]
        named = [k for k in now if was.get(k) != now[k]]
        for key in named:
            if key in ("wind_mu", "wind_sigma"):
                what = "mean" if key == "wind_mu" else "covariance"
                out.append(f"was started with another uncertainty {key} (the wind process {what} differs)")
            else:
                out.append(f"was started with uncertainty {key} = {was.get(key)!r}, now {now[key]!r}")
        if not named:
            out.append("was started with another uncertainty model")
    if old.get("mission_sha256") and new["mission_sha256"] and old["mission_sha256"] != new["mission_sha256"]:
        out.append(f"was started from another version of the mission file {new['mission']} (its text has changed)")
    return out


def check_resume(runs_csv: str | os.PathLike[str], settings: dict[str, Any]) -> None:
    """Refuse to resume ``runs_csv`` with other ``settings`` than it was started with.

    One :class:`InputError` problem per differing setting; nothing to compare (no sidecar,
    a file from before it) passes.
    """
    path = sidecar_path(runs_csv)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return
    except OSError as exc:
        raise InputError.single(str(path), "", f"cannot read the run's settings: {exc.strerror or exc}") from None
    try:
        old = json.loads(text)
        if not isinstance(old, dict):
            raise ValueError("not an object")
    except ValueError:
        raise InputError.single(str(path), "", "is not the JSON a run writes; remove it (the resume then checks "
                                "the seed only) or run without --resume") from None
    problems = [Problem(str(runs_csv), "--resume", f"{d}; {_HINT}") for d in _differences(old, settings)]
    if problems:
        raise InputError(problems)


def start_run(runs_csv: str | os.PathLike[str], settings: dict[str, Any], resuming: bool) -> None:
    """At the start of a run: check the settings when ``resuming`` rows already in the
    file, then record them (a fresh run overwrites whatever sidecar was there)."""
    if resuming:
        check_resume(runs_csv, settings)
    Path(runs_csv).parent.mkdir(parents=True, exist_ok=True)
    write_settings(runs_csv, settings)
