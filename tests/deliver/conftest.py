"""Delivery test fixtures: the shipped missions flown through a shipped windy atmosphere.

``missions/clv2s1_k660.toml`` and ``missions/camdart.toml`` fly in still ISA air as
shipped; the tests copy them into a temporary folder with ``[atmosphere]`` pointed at
``missions/atmospheres/wpSWsterly02.csv`` (a south-westerly: the air moves toward the
north-east, 25 m/s north at 7.3 km) by absolute path, so the rocket drifts ~1.4 km
north-east when launched vertically and the target has to be aimed for.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from rocketsim.flight.fly import PreparedMission, prepare
from rocketsim.mission.loader import load_mission

REPO = Path(__file__).resolve().parents[2]
WINDY = REPO / "missions" / "atmospheres" / "wpSWsterly02.csv"
ISA_BLOCK = '[atmosphere]\nsource = "isa"\n'


def windy_copy(mission: str, folder: Path, drop_site_latlon: bool = False) -> Path:
    """``missions/<mission>`` rewritten into ``folder`` with the windy table; optionally
    without the site's latitude and longitude."""
    text = (REPO / "missions" / mission).read_text(encoding="utf-8")
    assert ISA_BLOCK in text, f"{mission} no longer has the [atmosphere] block this fixture replaces"
    text = text.replace(ISA_BLOCK, f'[atmosphere]\nsource = "table"\nfile = "{WINDY.as_posix()}"\n')
    if drop_site_latlon:
        text = text.replace("site = { latitude = 52.175, longitude = 0.043, altitude = 0.0 }", "")
    path = folder / mission
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture(scope="session")
def windy_clv2_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """CLV2 + K660 mission file in the south-westerly."""
    return windy_copy("clv2s1_k660.toml", tmp_path_factory.mktemp("deliver_clv2"))


@pytest.fixture(scope="session")
def windy_clv2(windy_clv2_path: Path) -> PreparedMission:
    """The same, loaded and prepared once for all solver tests."""
    return prepare(load_mission(windy_clv2_path))


@pytest.fixture(scope="session")
def windy_camdart_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """CamDart (boosted dart) mission file in the south-westerly."""
    return windy_copy("camdart.toml", tmp_path_factory.mktemp("deliver_camdart"))


@pytest.fixture(scope="session")
def windy_clv2_no_latlon_path(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """CLV2 in the south-westerly with a site that has no latitude/longitude."""
    return windy_copy("clv2s1_k660.toml", tmp_path_factory.mktemp("deliver_nolatlon"), drop_site_latlon=True)
