"""Side boosters and pods, and a part's own drag override (OpenRocket's parallel
stages and component CD overrides must fly, not be dropped).

Independent checks:
* mass: ``count`` bodies at radius r about the axis — m_total = n·m, roll I = n(I_own + m r²),
  pitch I = n(I_own + m r²/2) (parallel-axis theorem, roll-averaged), CG unchanged;
* aerodynamics: coefficients of a side body refer to the core's reference area, so a set
  adds n·(A_b/A_ref)·C_b; the CP is the CNα-weighted mean (Barrowman's sum);
* a part's ``cd_override`` replaces exactly that part's drag: the total changes by
  (override − the part's own computed drag), the normal force not at all;
* Newton at the side boosters' separation: the pieces' masses and momenta add up.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from rocketsim.aero.buildup import aero_tables
from rocketsim.aero.buildup.side_bodies import side_booster_tables
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly, prepare
from rocketsim.flight.legs import mass_at
from rocketsim.mission.loader import parse_mission
from rocketsim.body.mass import airframe_mass_properties
from rocketsim.values.parts import FinSet, LaunchLug, Nose, Tube
from rocketsim.body.pods import set_mass

REPO = Path(__file__).resolve().parents[2]

CORE = (REPO / "tests" / "staging" / "data" / "side_boosters.toml.in").read_text()


def _mission(separation: str):
    return parse_mission(CORE.replace("{separation}", separation), "boosters.toml", REPO / "missions")


def test_side_booster_mass_is_n_bodies_at_the_radius() -> None:
    mission = _mission('separation = { event = "burnout", delay = 0.1 }')
    boosters = mission.stages[1]
    one = airframe_mass_properties(boosters.parts, None)
    s = set_mass(boosters.parts, None, 2, 0.08)
    assert s.mass == pytest.approx(2 * one.mass, rel=1e-12) and s.cg == pytest.approx(one.cg, rel=1e-12)
    assert s.izz == pytest.approx(2 * (one.izz + one.mass * 0.08**2), rel=1e-12)
    assert s.ixx == pytest.approx(2 * (one.ixx + one.mass * 0.08**2 / 2.0), rel=1e-12)


def test_a_set_of_side_bodies_adds_its_coefficients_on_the_core_reference() -> None:
    core = (Nose("ogive", 0.4, 0.1, 0.3, 0.0), Tube(1.2, 0.097, 0.1, 0.9, 0.4),
            FinSet(3, 0.15, 0.07, 0.08, 0.09, 0.004, 0.15, 1.45))
    pod = (Nose("conical", 0.15, 0.06, 0.05, 0.88), Tube(0.7, 0.057, 0.06, 0.25, 1.03),
           FinSet(2, 0.1, 0.05, 0.05, 0.05, 0.003, 0.04, 1.63))
    tc = aero_tables(core)
    ts = side_booster_tables(pod, 2, 60e-6, tc)
    # The pod alone sees Re × (L_pod/L_core): L_pod = 0.15 + 0.7 = 0.85 m (0.88 … 1.73 m,
    # fins to the tube's end), L_core = 0.4 + 1.2 = 1.6 m.
    one = aero_tables(pod, mach=tc.mach, log10_re=tc.log10_re + np.log10(0.85 / 1.6))
    ratio = 2 * (0.06 / 0.1) ** 2
    np.testing.assert_allclose(ts.cd_power_off, ratio * one.cd_power_off, rtol=1e-12)
    np.testing.assert_allclose(ts.cna, ratio * one.cna, rtol=1e-12)
    np.testing.assert_allclose(ts.xcp, one.xcp, rtol=1e-12)
    from rocketsim.aero.buildup.side_bodies import combined

    both = combined(tc, ts)
    np.testing.assert_allclose(both.cna, tc.cna + ts.cna, rtol=1e-12)
    np.testing.assert_allclose(both.xcp, (tc.cna * tc.xcp + ts.cna * ts.xcp) / (tc.cna + ts.cna), rtol=1e-12)


def test_side_boosters_separate_with_mass_and_momentum_conserved() -> None:
    prepared = prepare(_mission('separation = { event = "burnout", delay = 0.1 }'))
    result = fly(prepared)
    assert result.abort is None
    stack, core, boosters = result.leg("core+boosters"), result.leg("core"), result.leg("boosters")
    t, y = stack.segments[-1].t_end, stack.segments[-1].y_end
    assert stack.event(EventKind.SEPARATION).time_s == pytest.approx(3.69 + 0.1, abs=0.02)  # K660 burns 3.69 s
    assert mass_at(core.config, t) + mass_at(boosters.config, t) == pytest.approx(mass_at(stack.config, t), rel=1e-12)
    np.testing.assert_allclose(core.segments[0].y[0, 7:10] + boosters.segments[0].y[0, 7:10], y[7:10], rtol=1e-9)
    # all three K660s light at launch (the core's default ignition beside side boosters)
    assert stack.config.timetable.thrust_n.max() == pytest.approx(3 * 1079.0, rel=0.01)  # K660 peak 1079 N (reference README)
    for leg in (core, boosters):
        assert leg.event(EventKind.GROUND) is not None


def test_pods_that_never_separate_fly_with_the_stage() -> None:
    mission = _mission("")
    assert len(mission.stages) == 1 and mission.stages[0].pods[0].count == 2
    config = prepare(mission).configurations["main"]
    core_alone = airframe_mass_properties(mission.stages[0].parts, None)
    pod = set_mass(mission.stages[0].pods[0].parts, None, 2, 0.08)
    assert config.airframe.mass == pytest.approx(core_alone.mass + pod.mass, rel=1e-12)
    # three K660s on the pad: the pods' two motors fly with the stage
    assert config.timetable.thrust_n.max() == pytest.approx(3 * mission.stages[0].motors[0].motor.peak_thrust_n, rel=1e-9)
    # and their drag too: more than the core's alone
    bare = aero_tables(mission.stages[0].parts)
    assert config.aero_model.base.tables.cd(0.3, 5e6) > bare.cd(0.3, 5e6) * 1.1


def test_a_parts_cd_override_replaces_only_its_own_drag() -> None:
    body = (Nose("ogive", 0.4, 0.1, 0.3, 0.0), Tube(1.2, 0.097, 0.1, 0.9, 0.4),
            FinSet(3, 0.15, 0.07, 0.08, 0.09, 0.004, 0.15, 1.45))
    lug = LaunchLug(0.05, 0.012, 0.010, 0.003, 1.0)
    plain = aero_tables(body)
    with_lug = aero_tables(body + (lug,))
    from dataclasses import replace

    overridden = aero_tables(body + (replace(lug, cd_override=0.2),))
    lug_own = with_lug.cd_power_off - plain.cd_power_off
    assert np.all(lug_own > 0)
    np.testing.assert_allclose(overridden.cd_power_off, with_lug.cd_power_off - lug_own + 0.2, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(overridden.cna, with_lug.cna, rtol=1e-12)
    np.testing.assert_allclose(overridden.xcp, with_lug.xcp, rtol=1e-12)
