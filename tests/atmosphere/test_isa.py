"""USSA-1976 against its published tables.

Geopotential values: U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), Table 4 (layer
bases, H in m'). Geometric values: the same report's Table I, which lists geometric
altitude Z (with H beside it): e.g. Z = 11 000 m is H = 10 981 m'. FORMATS.md §4.5 check:
geometric 1524 m → H 1523.63 m', 278.246 K, 84 311.05 Pa.
"""

from __future__ import annotations

import numpy as np
import pytest

from rocketsim.atmosphere.isa import (
    dynamic_viscosity,
    geometric_altitude,
    geopotential_altitude,
    isa,
    isa_geopotential,
    isa_table,
    speed_of_sound,
)

# (H m', T K, p Pa): USSA-1976 Table 4 layer bases
GEOPOTENTIAL_BASES = [
    (0.0, 288.15, 101325.0),
    (11000.0, 216.65, 22632.06),
    (20000.0, 216.65, 5474.889),
    (32000.0, 228.65, 868.0187),
    (47000.0, 270.65, 110.9063),
    (51000.0, 270.65, 66.93887),
    (71000.0, 214.65, 3.956420),
]

# (Z m geometric, T K, p Pa, rho kg/m³): USSA-1976 Table I (5 significant figures)
GEOMETRIC_TABLE = [
    (0.0, 288.150, 1.01325e5, 1.2250),
    (11000.0, 216.774, 2.2700e4, 3.6480e-1),
    (20000.0, 216.650, 5.5293e3, 8.8910e-2),
    (32000.0, 228.490, 8.8906e2, 1.3555e-2),
    (50000.0, 270.650, 7.9779e1, 1.0269e-3),
]


@pytest.mark.parametrize("h, t, p", GEOPOTENTIAL_BASES)
def test_geopotential_layer_bases(h: float, t: float, p: float) -> None:
    temperature, pressure, _ = isa_geopotential(h)
    assert float(temperature) == pytest.approx(t, abs=1e-9)
    assert float(pressure) == pytest.approx(p, rel=2e-6)


@pytest.mark.parametrize("z, t, p, rho", GEOMETRIC_TABLE)
def test_geometric_table(z: float, t: float, p: float, rho: float) -> None:
    temperature, pressure, density = isa(z)
    assert float(temperature) == pytest.approx(t, abs=5e-4)
    assert float(pressure) == pytest.approx(p, rel=5e-5)
    assert float(density) == pytest.approx(rho, rel=5e-5)


def test_same_level_given_as_geometric_or_geopotential() -> None:
    # 11 km geopotential is 11 019.07 m geometric; 11 km geometric is 10 981 m' (Table I)
    assert float(geopotential_altitude(11000.0)) == pytest.approx(10981.0, abs=0.5)
    z = float(geometric_altitude(11000.0))
    assert z == pytest.approx(11019.07, abs=0.05)
    assert [float(v) for v in isa(z)] == pytest.approx([float(v) for v in isa_geopotential(11000.0)])
    assert float(isa_geopotential(11000.0)[2]) == pytest.approx(0.363918, rel=1e-5)  # FORMATS.md


def test_formats_check_value_5000_ft() -> None:
    assert float(geopotential_altitude(1524.0)) == pytest.approx(1523.63, abs=0.01)
    t, p, _ = isa(1524.0)
    assert float(t) == pytest.approx(278.246, abs=1e-3)
    assert float(p) == pytest.approx(84311.05, abs=0.05)


def test_86_km() -> None:
    # Table I at 86 km: p = 3.7338e-1 Pa, molecular-scale temperature 186.946 K
    t, p, _ = isa(86000.0)
    assert float(p) == pytest.approx(0.37338, rel=1e-4)
    assert float(t) == pytest.approx(186.946, abs=1e-3)


def test_altitude_conversions_round_trip() -> None:
    z = np.linspace(-1000.0, 86000.0, 101)
    assert geometric_altitude(geopotential_altitude(z)) == pytest.approx(z, abs=1e-6)


def test_vectorised_and_density_falls() -> None:
    z = np.linspace(0.0, 86000.0, 500)
    t, p, rho = isa(z)
    assert t.shape == p.shape == rho.shape == z.shape
    assert np.all(np.diff(p) < 0) and np.all(np.diff(rho) < 0)


def test_speed_of_sound_and_viscosity_sea_level() -> None:
    # USSA-1976 Table I at 0 m: a = 340.294 m/s, μ = 1.7894e-5 Pa·s
    assert float(speed_of_sound(288.15)) == pytest.approx(340.294, abs=1e-3)
    assert float(dynamic_viscosity(288.15)) == pytest.approx(1.7894e-5, rel=1e-4)
    # Table I at 20 km (216.65 K): μ = 1.4216e-5 Pa·s
    assert float(dynamic_viscosity(216.65)) == pytest.approx(1.4216e-5, rel=1e-4)


def test_isa_table_is_still_air_to_86_km() -> None:
    table = isa_table()
    assert table.altitude_m[0] == 0.0 and table.altitude_m[-1] == 86000.0
    assert np.all(np.diff(table.altitude_m) > 0)
    assert not np.any(table.wind_east_mps) and not np.any(table.wind_north_mps) and not np.any(table.wind_up_mps)
    assert table.density_kgm3[0] == pytest.approx(1.225, rel=1e-5)
    odd = isa_table(bottom_m=-50.0, top_m=1000.0, step_m=300.0)
    assert list(odd.altitude_m) == pytest.approx([-50.0, 250.0, 550.0, 850.0, 1000.0])
