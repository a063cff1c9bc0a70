"""Two-stage flight: configurations add up, momentum is continuous across separation, and
the stacked leg equals an independently written single-stage mission.

Sources: manual §1.2.2 (the three INTABs: stacked with the upper motor as a loaded-mass
cylinder; booster with its burnt-out motor as a cylinder; upper stage with its motor) and
Newton's laws (separation is internal: it cannot change the total momentum).
"""

from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np
import pytest
import tomli_w

from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly, prepare
from rocketsim.flight.frames import launch_quaternion, quaternion_to_matrix, rail_direction
from rocketsim.flight.inputs import kernel_inputs
from rocketsim.flight.legs import ascend, initial_state, mass_at
from rocketsim.flight.staged import separate
from rocketsim.mission.loader import load_mission, parse_mission
from rocketsim.rocket.staging import stack_name, stage_configuration, stage_front, staged_configurations

REPO = Path(__file__).resolve().parents[2]
STAGED = ["camdart.toml", "blackstreak.toml"]


def names(mission) -> tuple[str, str, str]:
    """(stack, upper stage, booster) configuration names: the stages' own names (docs/outputs.md)."""
    return stack_name(mission, 1), mission.stages[0].name, mission.stages[1].name


@pytest.mark.parametrize("name", STAGED)
def test_configuration_masses_add_up(name: str) -> None:
    mission = load_mission(REPO / "missions" / name)
    configs = staged_configurations(mission)
    combined, upper, booster = (configs[n] for n in names(mission))
    # After the booster burn: stacked = upper (motor loaded) + booster (motor burnt out).
    assert combined.burnout_mass == pytest.approx(upper.liftoff_mass + booster.burnout_mass, rel=1e-12)
    # Hand sum from the mission file: every part mass, both motors loaded at lift-off.
    parts = sum(q.mass for st in mission.stages for q in st.parts)
    motors = sum(st.motors[0].motor.loaded_mass_kg for st in mission.stages if st.motors)
    assert combined.liftoff_mass == pytest.approx(parts + motors, rel=1e-12)
    # The booster's own frame starts at its front.
    assert min(q.position for q in booster.parts) == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize("name", STAGED)
def test_momentum_continuous_across_separation(name: str) -> None:
    mission = load_mission(REPO / "missions" / name)
    prepared = prepare(mission)
    result = fly(prepared)
    stack, upper, booster = names(mission)
    combined = result.leg(stack)
    t_sep = combined.event(EventKind.SEPARATION).time_s
    y = combined.segments[-1].y_end
    configs = {n: result.leg(n).config for n in (stack, upper, booster)}  # as flown (motors timed)
    states = {
        upper: separate(configs[stack], configs[upper], 0.0, t_sep, y),
        booster: separate(configs[stack], configs[booster], stage_front(mission, 1), t_sep, y),
    }
    # The legs really start from these states.
    for leg in (upper, booster):
        np.testing.assert_allclose(result.leg(leg).segments[0].y[0], states[leg], rtol=1e-12, atol=1e-12)
    m_c = mass_at(configs[stack], t_sep)
    m_u, m_b = mass_at(configs[upper], t_sep), mass_at(configs[booster], t_sep)
    assert m_u + m_b == pytest.approx(m_c, rel=1e-9)  # the booster burn is over by separation
    p_total = states[upper][7:10] + states[booster][7:10]
    np.testing.assert_allclose(p_total, y[7:10], rtol=1e-9, atol=1e-9)
    # Centre of mass is where the stacked CG was.
    com = (m_u * states[upper][0:3] + m_b * states[booster][0:3]) / m_c
    np.testing.assert_allclose(com, y[0:3], atol=1e-9)
    # Angular momentum about the common CG: Σ (L_i + r_i × p_i) = L_stacked (parallel axis).
    total_l = sum(s[10:13] + np.cross(s[0:3] - y[0:3], s[7:10]) for s in states.values())
    np.testing.assert_allclose(total_l, y[10:13], rtol=1e-6, atol=1e-6 * max(1.0, np.linalg.norm(y[10:13])))
    # Same attitude.
    for s in states.values():
        np.testing.assert_allclose(quaternion_to_matrix(s[3:7]), quaternion_to_matrix(y[3:7]), atol=1e-12)


def _equivalent_single_stage(mission_path: Path) -> str:
    """The stacked rocket written by hand as a single-stage mission (manual §1.2.2, INTAB_TR):
    every part of both stages, the booster motor, the upper motor (if any) replaced by a
    cylinder of its loaded mass and size, and upper-stage skin inside the booster made
    internal (the dart's coupler and boattail sit inside the interstage); canopies as mass."""
    data = tomllib.loads(mission_path.read_text())
    upper, booster = data["stages"]
    booster_front_m = min(q["position"] for q in booster["parts"] if q["type"] != "finset")
    booster_end = max(q["position"] + q["length"] for q in booster["parts"] if q["type"] in ("tube", "cone_transition"))
    parts = []
    for q in upper["parts"]:
        q = dict(q)
        if q.get("surface") and q["type"] != "finset" and q["position"] >= booster_front_m \
                and q["position"] + q["length"] <= booster_end:
            q["surface"] = False
        parts.append(q)
    if "motor" in upper:
        from rocketsim.motors.library import find_motor

        motor = find_motor(upper["motor"]["name"])
        parts.append({"type": "cylinder", "surface": False, "length": motor.length_m, "diameter": motor.diameter_m,
                      "mass": motor.loaded_mass_kg, "position": upper["motor"]["position"]})
    parts += booster["parts"]
    # Canopies do nothing before separation; as mass they are point masses (the inertia
    # model treats a packed parachute as one), and a single stage may hold one drogue.
    parts = [{"type": "point_mass", "mass": q["mass"], "position": q["position"]} if q["type"] == "parachute" else q
             for q in parts]
    single = {
        "mission": {"name": "stacked by hand"},
        "launch": data["launch"],
        "atmosphere": data["atmosphere"],
        "rocket": {"parts": parts, "motor": booster["motor"]},
    }
    return tomli_w.dumps(single)


@pytest.mark.parametrize("name", STAGED)
def test_stacked_leg_equals_hand_written_single_stage(name: str, tmp_path: Path) -> None:
    path = REPO / "missions" / name
    staged = load_mission(path)
    result = fly(staged)
    combined = result.leg(names(staged)[0])
    t_sep = combined.event(EventKind.SEPARATION).time_s
    y_staged = combined.segments[-1].y_end

    single = parse_mission(_equivalent_single_stage(path), "stacked.toml", REPO / "missions")
    config = stage_configuration(single, 0)
    launch = single.launch
    dec, bea = launch.declination, launch.bearing
    inputs = kernel_inputs(config, result.atmosphere, launch.site.altitude, launch.rail_length, rail_direction(dec, bea))
    segments, _, cause, _ = ascend(config, inputs, 0.0, initial_state(launch_quaternion(dec, bea)),
                                   launch.rail_length, until=t_sep)
    assert cause is None
    y_single = segments[-1].y_end
    assert segments[-1].t_end == pytest.approx(t_sep, abs=1e-9)
    # Position and velocity at separation within 0.1 %.
    np.testing.assert_allclose(y_single[0:3], y_staged[0:3], rtol=1e-3, atol=1e-3 * np.linalg.norm(y_staged[0:3]))
    np.testing.assert_allclose(y_single[7:10], y_staged[7:10], rtol=1e-3, atol=1e-3 * np.linalg.norm(y_staged[7:10]))


def test_dart_flies_higher_than_separation_and_lands_apart() -> None:
    result = fly(load_mission(REPO / "missions" / "camdart.toml"))
    sep = result.leg("dart+booster").event(EventKind.SEPARATION)
    dart_apogee = result.leg("dart").event(EventKind.APOGEE)
    assert dart_apogee.position[2] > sep.position[2]
    land_u = result.leg("dart").event(EventKind.GROUND).position
    land_b = result.leg("booster").event(EventKind.GROUND).position
    assert np.linalg.norm(land_u[:2] - land_b[:2]) > 10.0
