"""UM model-level profile builder (rocketsim.atmosphere.nwp_profile) on analytic columns.

Oracle: an isothermal column written here. For constant T the hypsometric equation is exact
in geopotential height, H(p) = H_s + (R T / g0)·ln(p_s / p), and the geometric altitude is
z = r0·H / (r0 − H) (USSA-1976; FORMATS §4.5), both computed here independently.
"""

from __future__ import annotations

from datetime import datetime

import cftime
import numpy as np
import pytest

from rocketsim.atmosphere.nwp_profile import FieldSnapshot, HorizontalGrid, build_profile
from rocketsim.values.mission import Site

R_UM = 287.05
G0 = 9.80665
R0 = 6_356_766.0
T_ISO = 250.0
P_SURFACE = 100_000.0


def _pressure_at(z_geometric: np.ndarray, z_surface: float) -> np.ndarray:
    h, h_s = R0 * z_geometric / (R0 + z_geometric), R0 * z_surface / (R0 + z_surface)
    return P_SURFACE * np.exp(-G0 * (h - h_s) / (R_UM * T_ISO))


def _snapshots(z_theta: np.ndarray, z_rho: np.ndarray, z_surface: float, wind: np.ndarray) -> list[FieldSnapshot]:
    grid = HorizontalGrid(np.array([-1.0, 1.0]), np.array([50.0, 52.0]))
    time = cftime.datetime(2020, 6, 1, 12, calendar="gregorian")

    def snap(role: str, values: np.ndarray) -> FieldSnapshot:
        data = np.broadcast_to(np.asarray(values, dtype=float)[:, None, None], (len(values), 2, 2)).copy()
        return FieldSnapshot(role, "analytic", time, data, grid)

    return [
        snap("u", wind), snap("v", np.zeros_like(wind)),
        snap("p_rho", _pressure_at(z_rho, z_surface)), snap("p_theta", _pressure_at(z_theta, z_surface)),
        snap("p_surface", np.array([P_SURFACE])), snap("temperature", np.full(z_theta.size, T_ISO)),
    ]


@pytest.mark.parametrize("z_surface", [0.0, 1500.0])
def test_hydrostatic_heights_are_geometric(z_surface: float) -> None:
    z_theta = z_surface + np.arange(1, 31) * 500.0  # up to 15 km above the surface
    # rho levels between the theta levels, the top one above the top theta level
    z_rho = np.concatenate([[z_surface + 250.0], 0.5 * (z_theta[1:] + z_theta[:-1]), [z_theta[-1] + 250.0]])
    wind = 0.002 * (z_rho - z_surface)  # linear in geometric z: exact at the theta levels
    table = build_profile(_snapshots(z_theta, z_rho, z_surface, wind), datetime(2020, 6, 1, 12),
                          Site(51.0, 0.0, z_surface), "analytic")
    assert table.altitude_m == pytest.approx(z_theta, abs=0.01)
    assert table.wind_east_mps == pytest.approx(0.002 * (z_theta - z_surface), abs=1e-3)
    assert table.temperature_K == pytest.approx(np.full(z_theta.size, T_ISO))
