"""Shared test fixtures.

``reference`` points at ``../shared/reference`` beside the checkout (or
``$ROCKETSIM_REFERENCE``); tests that need it skip with a clear reason when it is absent.
"""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

REPO = Path(__file__).resolve().parents[1]


def _reference_dir() -> Path:
    env = os.environ.get("ROCKETSIM_REFERENCE")
    if env:
        return Path(env)
    return REPO.parent / "shared" / "reference"


REFERENCE_DIR = _reference_dir()


@pytest.fixture(scope="session")
def reference() -> Path:
    """The shared reference data folder; skips the test when it is not there."""
    if not REFERENCE_DIR.is_dir():
        pytest.skip(f"reference data not found at {REFERENCE_DIR} (set ROCKETSIM_REFERENCE)")
    return REFERENCE_DIR


@pytest.fixture(scope="session")
def repo() -> Path:
    """The repository root (missions/, motors/ live here)."""
    return REPO


@pytest.fixture(scope="session")
def prepared(repo: Path):
    """missions/clv2s1_k660.toml with its derived tables (immutable, shared by the Monte
    Carlo and cluster tests)."""
    from rocketsim.flight.fly import prepare
    from rocketsim.mission.loader import load_mission

    return prepare(load_mission(repo / "missions" / "clv2s1_k660.toml"))


@pytest.fixture(scope="session")
def model(prepared):
    """The default uncertainty model of :func:`prepared`'s mission."""
    from rocketsim.monte.uncertainty import uncertainty_model

    return uncertainty_model(prepared.mission)
