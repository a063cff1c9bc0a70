"""Which burning motors fill which base: the core's holds only the nozzles in it, a pod's its own.

Hand calculation (Fleeman 2001 p. 23, the build-up's base drag: C_base = 0.12 + 0.13 M²
below Mach 1, powered (1 − A_e/A_base)·C_base on the base area, here referred to the core's
own 0.1 m reference): at Mach 0.3 C_base = 0.1317. The core of side_boosters.toml.in ends
in a 0.1 m base and burns one Cesaroni K660 (54 mm case, exit 0.7 × 54 = 37.8 mm, the
module's default ratio): power on 0.1317 × (1 − 0.0378²/0.1²) = 0.1317 × 0.857116. Its two
K660-powered pods exhaust into their own 60 mm bases; were their nozzles counted at the
core's base too, it would fall to 0.1317 × (1 − 3 × 0.142884). Each pod's base (on the
pod's own 60 mm reference, before the set is referred to the core's) holds one exit:
0.1317 × (1 − 0.0378²/0.06²) = 0.1317 × 0.6031.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from rocketsim.aero.buildup import Nozzle, aero_tables
from rocketsim.mission.loader import parse_mission
from rocketsim.rocket.staging import staged_configurations
from rocketsim.values.parts import Nose, Tube

REPO = Path(__file__).resolve().parents[2]
CORE = (REPO / "tests" / "staging" / "data" / "side_boosters.toml.in").read_text()
C_BASE_M03 = 0.12 + 0.13 * 0.3**2
EXIT_SHARE = (0.7 * 0.054) ** 2 / 0.1**2  # one K660 exit in the core's 0.1 m base


def _mission(separation: str):
    return parse_mission(CORE.replace("{separation}", separation), "boosters.toml", REPO / "missions")


POD_SHARE = (0.7 * 0.054) ** 2 / 0.06**2  # one K660 exit in a pod's 60 mm base


def _base_at_mach(tables, mach: float, power_on: bool, which: int = 0) -> float:
    """A base component's coefficient at ``mach`` (it does not depend on Re): the first is
    the core's own, the next a side body's (on that body's own reference area)."""
    base = [c for c in tables.components if c.kind == "base"][which]
    i = int(np.argmin(np.abs(tables.mach - mach)))
    assert tables.mach[i] == pytest.approx(mach)
    row = (base.base_on if power_on else base.base)[i]
    assert np.ptp(row) == pytest.approx(0.0, abs=1e-15)
    return float(row[0])


def test_the_k660_case_is_54_mm() -> None:
    # the hand figures above take the K660's case diameter from its file
    core = _mission("").stages[0]
    assert {round(m.motor.diameter_m, 4) for m in core.motors} == {0.054}


def test_powered_pods_leave_the_core_base_to_the_core_motor() -> None:
    mission = _mission("")  # no separation: the boosters are pods of the core
    (config,) = staged_configurations(mission).values()
    assert len(config.mounts) == 2 and config.mounts[1].radial_position == pytest.approx(0.08)
    tables = config.aero_model.base.tables
    assert _base_at_mach(tables, 0.3, power_on=False) == pytest.approx(C_BASE_M03, rel=1e-12)
    assert _base_at_mach(tables, 0.3, power_on=True) == pytest.approx(C_BASE_M03 * (1.0 - EXIT_SHARE), rel=1e-9)
    # the same as the core with its own motor alone
    alone = aero_tables(config.parts, config.finish, (Nozzle(0.054, 1.028 + config.mounts[0].motor.length_m),))
    assert _base_at_mach(tables, 0.3, True) == pytest.approx(_base_at_mach(alone, 0.3, True), rel=1e-12)
    # and each pod's jet fills the pod's own base
    assert _base_at_mach(tables, 0.3, False, 1) == pytest.approx(C_BASE_M03, rel=1e-12)
    assert _base_at_mach(tables, 0.3, True, 1) == pytest.approx(C_BASE_M03 * (1.0 - POD_SHARE), rel=1e-9)


def test_side_boosters_in_the_stack_leave_the_core_base_to_the_core_motor() -> None:
    mission = _mission('separation = { event = "burnout", delay = 0.1 }')
    stack = staged_configurations(mission)["core+boosters"]
    tables = stack.aero_model.base.tables
    assert _base_at_mach(tables, 0.3, power_on=True) == pytest.approx(C_BASE_M03 * (1.0 - EXIT_SHARE), rel=1e-9)
    assert _base_at_mach(tables, 0.3, True, 1) == pytest.approx(C_BASE_M03 * (1.0 - POD_SHARE), rel=1e-9)


def test_a_separated_booster_set_fills_each_booster_base_with_its_own_motor() -> None:
    """The set flies as one 60 mm booster × 2: each base holds one K660 exit, 37.8²/60² of
    it (on the booster's own reference area), not both."""
    mission = _mission('separation = { event = "burnout", delay = 0.1 }')
    boosters = staged_configurations(mission)["boosters"]
    one = _base_at_mach(boosters.aero_model.base.tables, 0.3, power_on=True)
    assert one == pytest.approx(C_BASE_M03 * (1.0 - POD_SHARE), rel=1e-9)


def test_a_nozzle_off_the_base_does_not_fill_it() -> None:
    """A nozzle whose axis lies outside the base's radius (0.05 m here) leaves it alone; a
    cluster motor within it counts."""
    parts = (Nose("ogive", 0.3, 0.1, 0.0, 0.0), Tube(1.2, 0.097, 0.1, 0.0, 0.3))
    bare = aero_tables(parts)
    outside = aero_tables(parts, nozzles=(Nozzle(0.054, 1.5, radial_m=0.08),))
    inside = aero_tables(parts, nozzles=(Nozzle(0.029, 1.5, count=3, radial_m=0.03),))
    np.testing.assert_array_equal(outside.cd_power_on, bare.cd_power_on)
    assert _base_at_mach(inside, 0.3, True) == pytest.approx(C_BASE_M03 * (1 - 3 * 0.0203**2 / 0.1**2), rel=1e-9)
