"""missions/atmospheres/*.csv: physical sign (air velocity = −CRS wind), reproducible by
tools/build_atmospheres.py from ../shared/reference."""

from __future__ import annotations

import importlib.util
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from rocketsim.formats.atmosphere_csv import read_atmosphere_csv

REPO = Path(__file__).resolve().parents[2]
SHIPPED = REPO / "missions" / "atmospheres"


def _tool():
    spec = importlib.util.spec_from_file_location("build_atmospheres", REPO / "tools" / "build_atmospheres.py")
    module = importlib.util.module_from_spec(spec)
    assert spec.loader is not None
    spec.loader.exec_module(module)
    return module


def test_southwesterly_air_moves_north_east() -> None:
    # crs/atmospheres/README.md: wpSWsterly02 is FROM 190–237°, its parachutes drift NE
    t = read_atmosphere_csv(SHIPPED / "wpSWsterly02.csv")
    assert np.all(t.wind_east_mps > 0) and np.all(t.wind_north_mps > 0)
    toward = np.degrees(np.arctan2(t.wind_east_mps, t.wind_north_mps))
    assert np.all((0 < toward) & (toward < 90))


def test_northerly_air_moves_south() -> None:
    t = read_atmosphere_csv(SHIPPED / "wpNtherly01.csv")
    high = t.altitude_m > 3000.0  # FROM 000° above 3 km
    assert np.all(t.wind_north_mps[high] < 0) and np.allclose(t.wind_east_mps[high], 0.0, atol=1e-9)


def test_every_history_xml_converted_with_the_sign_flipped(reference: Path) -> None:
    for xml in sorted((reference / "crs" / "history" / "atmospheres").glob("*.xml")):
        values = {c.tag.lower(): np.array([float(x) for x in c.text.split(",")])
                  for c in ET.parse(xml).getroot() if c.tag != "Name"}
        t = read_atmosphere_csv(SHIPPED / f"{xml.stem}.csv")
        np.testing.assert_allclose(t.altitude_m, values["altitude"])
        np.testing.assert_allclose(t.wind_east_mps, -values["xwind"], atol=1e-12)
        np.testing.assert_allclose(t.wind_north_mps, -values["ywind"], atol=1e-12)
        np.testing.assert_allclose(t.wind_up_mps, -values["zwind"], atol=1e-12)
        np.testing.assert_allclose(t.density_kgm3, values["rho"])
        np.testing.assert_allclose(t.temperature_K, values["theta"])


def test_tool_regenerates_the_shipped_files(reference: Path, tmp_path: Path) -> None:
    written = _tool().build(reference, tmp_path)
    assert sorted(p.name for p in written) == sorted(p.name for p in SHIPPED.glob("*.csv"))
    for path in written:
        assert path.read_bytes() == (SHIPPED / path.name).read_bytes(), path.name


def test_readme_lists_every_file() -> None:
    readme = (SHIPPED / "README.md").read_text()
    for path in SHIPPED.glob("*.csv"):
        assert f"`{path.name}`" in readme


@pytest.mark.parametrize("name", ["5230N0230W", "klob1", "wpNtherly01", "wpNWsterly02"])
def test_f214_level_files_keep_the_stored_mph_speeds(name: str) -> None:
    t = read_atmosphere_csv(SHIPPED / f"{name}.csv")
    knots = np.hypot(t.wind_east_mps, t.wind_north_mps) / 0.447  # whole knots × the mph factor
    assert knots == pytest.approx(np.round(knots), abs=1e-6)
