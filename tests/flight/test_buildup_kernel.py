"""The flight kernel reads the build-up tables as their owner defines them.

The compiled derivative is evaluated at hand-made states of CLV2 and compared with
``AeroTables`` (rocketsim.aero.buildup, plain numpy): the axial drag coefficient at α = 0
is the table's C_D0(M, Re) (power on while the motor burns), the CP lever is Xcp(M) − CG,
and at a small incidence the normal force is CNα(M)·q·A·sin α + C_cross·q·A·sin²α — the
definitions written in ``AeroTables``' docstring, checked here by hand at one state each.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from rocketsim.flight import layout as d
from rocketsim.flight.dynamics import GAMMA_AIR, GAS_CONSTANT_AIR, evaluate6, sutherland_viscosity
from rocketsim.flight.fly import prepare
from rocketsim.flight.inputs import kernel_inputs
from rocketsim.mission.loader import load_mission

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def clv2():
    prepared = prepare(load_mission(REPO / "missions" / "clv2s1_k660.toml"))
    config = prepared.configurations["main"]
    inputs = kernel_inputs(config, prepared.atmosphere, 0.0, 0.0, np.array([0.0, 0.0, 1.0]))
    return config, inputs.with_params(ON_RAIL=0.0)


def _state(config, t: float, altitude: float, speed: float, alpha: float) -> np.ndarray:
    """Axis up (+z); velocity at ``alpha`` from the axis in the x-z plane; no rotation."""
    y = np.zeros(13)
    y[2] = altitude
    y[3] = 1.0
    mass = float(np.interp(t, config.timetable.time_s, config.timetable.mass_kg))
    y[7] = mass * speed * math.sin(alpha)
    y[9] = mass * speed * math.cos(alpha)
    return y


def _evaluate(inputs, t: float, y: np.ndarray) -> np.ndarray:
    dy, diag = np.zeros(13), np.zeros(d.N_DIAG)
    i = inputs
    evaluate6(t, y, dy, diag, i.params, i.timetable, i.drag_alpha, i.drag_logre, i.drag_cd, i.mach_cd, i.mach_cd_on,
              i.aero_rows, i.aero_logre, i.aero_cd, i.atmos)
    return diag


@pytest.mark.parametrize("t, altitude, speed", [(10.0, 500.0, 100.0), (10.0, 3000.0, 300.0), (1.0, 200.0, 150.0),
                                                (12.0, 1500.0, 360.0)])
def test_axial_drag_is_the_table_cd0(clv2, t: float, altitude: float, speed: float) -> None:
    config, inputs = clv2
    diag = _evaluate(inputs, t, _state(config, t, altitude, speed, 0.0))
    temperature, rho = diag[d.D_TEMP], diag[d.D_RHO]
    mach = speed / math.sqrt(GAMMA_AIR * GAS_CONSTANT_AIR * temperature)
    reynolds = rho * speed * config.length / sutherland_viscosity(temperature)
    burning = t < config.timetable.time_s[-1]
    assert diag[d.D_MACH] == pytest.approx(mach, rel=1e-12)
    assert diag[d.D_CD] == pytest.approx(config.aero_model.base.tables.cd(mach, reynolds, power_on=burning), rel=1e-9)
    cg = float(np.interp(t, config.timetable.time_s, config.timetable.cg_m))
    assert diag[d.D_LEVER] == pytest.approx(config.aero_model.base.tables.normal_force(mach)[1] - cg, rel=1e-9)


def test_normal_force_at_incidence(clv2) -> None:
    config, inputs = clv2
    t, speed, alpha = 10.0, 200.0, math.radians(4.0)
    diag = _evaluate(inputs, t, _state(config, t, 1000.0, speed, alpha))
    mach = diag[d.D_MACH]
    cna, _ = config.aero_model.base.tables.normal_force(mach)
    q_area = 0.5 * diag[d.D_RHO] * speed**2 * config.reference_area
    normal = (cna * math.sin(alpha) + config.aero_model.base.tables.crossflow_cn * math.sin(alpha) ** 2) * q_area
    from rocketsim.aero.buildup.incidence import axial_drag_factor
    from rocketsim.flight.inputs import G0, R_EARTH

    axial = config.aero_model.base.tables.cd(mach, diag[d.D_RE]) * axial_drag_factor(alpha, mach) * q_area
    weight = diag[d.D_MASS] * G0 * (R_EARTH / (R_EARTH + 1000.0)) ** 2
    # Body axes = world axes here: the normal force acts along −x (against the crossflow),
    # the axial drag and the weight along −z (t = 10 s: the motor has burnt out).
    assert -diag[d.D_FORCE] == pytest.approx(normal, rel=1e-9)
    assert -diag[d.D_FORCE + 2] - weight == pytest.approx(axial, rel=1e-9)


def test_datcom_missions_keep_the_toolbox_kernel_path(clv2) -> None:
    """``aero.model = "datcom"``: no build-up tables, the Barrowman CP at the P_XCP slot."""
    text = (REPO / "missions" / "clv2s1_k660.toml").read_text().replace(
        'motor = { name = "K660"', 'aero = { model = "datcom" }\nmotor = { name = "K660"')
    from rocketsim.mission.loader import parse_mission

    prepared = prepare(parse_mission(text, "datcom.toml", REPO / "missions"))
    config = prepared.configurations["main"]
    assert config.aero_model.base.fixed_cp  # Barrowman, no build-up tables
    inputs = kernel_inputs(config, prepared.atmosphere, 0.0, 0.0, np.array([0.0, 0.0, 1.0]))
    assert inputs.params[d.P_NF_MODE] == 0.0 and inputs.params[d.P_DRAG_MODE] == 0.0
    assert inputs.params[d.P_XCP] == pytest.approx(config.aero_model.base.barrowman.xcp)
