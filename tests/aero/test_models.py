"""One aerodynamic-model interface (rocketsim.aero.models, .overrides, docs/aerodynamics.md
"The aerodynamic models"): the registry builds the chosen model only, and the overrides
wrap it with one precedence — ``cd`` over ``cd_mach`` over the model, ``cd_scale`` on all,
``cna``/``xcp`` replacing the model's, a fixed CP's damping spread scaling with ``cna``.
The expected values are the model's own answers and the overrides written by hand.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import rocketsim.aero.buildup_model as buildup_model
import rocketsim.aero.datcom_model as datcom_model
from rocketsim.aero.compressibility import compressibility_factor, normal_force_factor
from rocketsim.aero.interface import (DRAG_ALPHA_RE_TABLE, DRAG_CONSTANT, DRAG_MACH_RE_TABLE, DRAG_MACH_TABLE,
                                      NF_FIXED_CP, NF_MACH_ROWS)
from rocketsim.aero.models import AERO_MODELS, configured_model
from rocketsim.mission.loader import load_mission
from rocketsim.values.mission import AeroOverrides

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def parts():
    return load_mission(REPO / "missions" / "clv2s1_k660.toml").stages[0].parts


def _refuse(*args, **kwargs):
    raise AssertionError("the model the mission did not choose was built")


def test_the_registry_builds_only_the_chosen_model(parts, monkeypatch) -> None:
    assert set(AERO_MODELS) == {"buildup", "datcom"}
    with monkeypatch.context() as m:
        m.setattr(datcom_model, "drag_table", _refuse)
        m.setattr(datcom_model, "barrowman", _refuse)
        model = configured_model(AeroOverrides(), parts, 1e-5)
    assert not model.fixed_cp and model.kernel.drag_mode == DRAG_MACH_RE_TABLE and model.kernel.nf_mode == NF_MACH_ROWS
    with monkeypatch.context() as m:
        m.setattr(buildup_model, "aero_tables", _refuse)
        model = configured_model(AeroOverrides(model="datcom"), parts, 1e-5)
    assert model.fixed_cp and model.kernel.drag_mode == DRAG_ALPHA_RE_TABLE and model.kernel.nf_mode == NF_FIXED_CP


def test_each_model_answers_from_its_own_tables(parts) -> None:
    mach, reynolds = 0.5, 5e6
    buildup = configured_model(AeroOverrides(), parts, 1e-5).base
    t = buildup.tables
    assert buildup.cd(mach, 0.0, reynolds, power_on=True) == t.cd(mach, reynolds, power_on=True)
    assert (buildup.cna(mach), buildup.xcp(mach)) == t.normal_force(mach)
    assert buildup.xcp(0.0) == t.xcp[0] == buildup.kernel.xcp
    datcom = configured_model(AeroOverrides(model="datcom"), parts, 1e-5).base
    assert datcom.cd(mach, 0.1, reynolds) == pytest.approx(float(datcom.drag.at(0.1, reynolds))
                                                           * compressibility_factor(mach), rel=1e-15)
    assert datcom.cna(mach) == pytest.approx(datcom.barrowman.cna * normal_force_factor(mach), rel=1e-15)
    assert datcom.cna(0.0) == datcom.barrowman.cna and datcom.xcp(0.9) == datcom.barrowman.xcp


@pytest.mark.parametrize("name", ["buildup", "datcom"])
def test_drag_overrides_win_in_order_and_cd_scale_multiplies(parts, name: str) -> None:
    mach, reynolds = 0.4, 4e6
    table = ((0.0, 0.4), (1.0, 0.6))
    plain = configured_model(AeroOverrides(model=name), parts, 1e-5)
    both = configured_model(AeroOverrides(model=name, cd=0.5, cd_mach=table, cd_scale=2.0), parts, 1e-5)
    assert both.cd(mach, 0.0, reynolds) == 1.0
    assert both.kernel.drag_mode == DRAG_CONSTANT and both.kernel.cd_const == 0.5 and both.kernel.cd_scale == 2.0
    rows = configured_model(AeroOverrides(model=name, cd_mach=table, cd_mach_power_on=((0.0, 0.3), (1.0, 0.3)),
                                          cd_scale=2.0), parts, 1e-5)
    assert rows.cd(mach, 0.0, reynolds) == pytest.approx(2.0 * (0.4 + 0.4 * 0.2), rel=1e-15)
    assert rows.cd(mach, 0.0, reynolds, power_on=True) == pytest.approx(0.6, rel=1e-15)
    assert rows.kernel.drag_mode == DRAG_MACH_TABLE
    np.testing.assert_array_equal(rows.kernel.mach_cd, np.array(table))
    scaled = configured_model(AeroOverrides(model=name, cd_scale=1.5), parts, 1e-5)
    assert scaled.cd(mach, 0.0, reynolds) == 1.5 * plain.cd(mach, 0.0, reynolds)
    assert scaled.kernel.drag_mode == plain.kernel.drag_mode


def test_normal_force_overrides(parts) -> None:
    datcom = configured_model(AeroOverrides(model="datcom"), parts, 1e-5)
    cna = 2.0 * datcom.cna(0.0)
    fixed = configured_model(AeroOverrides(model="datcom", cna=cna, xcp=1.2), parts, 1e-5)
    # a Barrowman sum is linear in CNα: the damping spread doubles with it
    assert fixed.kernel.cna_spread == pytest.approx(2.0 * datcom.kernel.cna_spread, rel=1e-15)
    assert (fixed.kernel.cna, fixed.kernel.xcp) == (cna, 1.2) and fixed.xcp(2.0) == 1.2
    assert fixed.cna(0.5) == pytest.approx(cna * normal_force_factor(0.5), rel=1e-15)
    buildup = configured_model(AeroOverrides(), parts, 1e-5)
    rows = configured_model(AeroOverrides(cna=9.0, xcp=1.2), parts, 1e-5).kernel.aero_rows
    assert np.all(rows[:, 1] == 9.0) and np.all(rows[:, 2] == 1.2)
    # the build-up's Mach rows keep their own spread; the model's own rows are untouched
    np.testing.assert_array_equal(rows[:, 3], buildup.base.tables.cna_spread)
    np.testing.assert_array_equal(buildup.kernel.aero_rows[:, 2], buildup.base.tables.xcp)


def test_a_configuration_without_a_body_flies_as_a_point_mass(parts) -> None:
    bodyless = tuple(p for p in parts if p.type == "point_mass")  # CLV2's five point masses
    model = configured_model(AeroOverrides(), bodyless, 1e-5)
    assert model.fixed_cp and model.cna(0.3) == 0.0 and model.cd(0.3, 0.0, 1e6) == 0.0
    assert model.kernel.drag_mode == DRAG_ALPHA_RE_TABLE and model.kernel.cna_spread == 0.0
