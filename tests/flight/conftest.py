"""Fixtures of the flight tests; the hand-made rocket itself is in ``flight_kit``."""

from __future__ import annotations

from pathlib import Path

import pytest

from flight_kit import ENG_TEXT, mission_toml
from rocketsim.mission.loader import load_mission, parse_mission


@pytest.fixture
def make_mission(tmp_path: Path):
    """Factory: ``make_mission(**mission_toml kwargs) -> Mission`` with the .eng beside it."""
    (tmp_path / "tst400.eng").write_text(ENG_TEXT)

    def build(**kwargs):
        return parse_mission(mission_toml(**kwargs), source="tr1.toml", base_dir=tmp_path)

    return build


@pytest.fixture(scope="session")
def clv2(repo: Path):
    """The shipped CLV2 K660 mission."""
    return load_mission(repo / "missions" / "clv2s1_k660.toml")
