"""A three-stage rocket, chained from the library's phases (manual Part II: "a user wishing
to write their own functions ... for example a three stage rocket").

The CLI flies one- and two-stage missions; for more stages a script builds each flying
configuration with ``build_configuration`` and chains ``ascend``/``separate``/``fly_leg``:

    stack of 3 ──t1──▶ stage 1 (spent) falls     + stack of 2 ──t2──▶ stage 2 falls
                                                                      + stage 3 flies on

Run:  python examples/three_stage.py      (prints apogee and landing of each stage)
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from rocketsim.atmosphere.isa import isa_table
from rocketsim.flight.events import EventKind
from rocketsim.flight.frames import launch_quaternion, rail_direction
from rocketsim.flight.inputs import kernel_inputs
from rocketsim.flight.legs import Leg, ascend, fly_leg, initial_state
from rocketsim.flight.staged import separate
from rocketsim.mission.model import AeroOverrides, Recovery
from rocketsim.rocket.configuration import Configuration, build_configuration
from rocketsim.rocket.motor import MotorMount
from rocketsim.rocket.motor_library import find_motor
from rocketsim.rocket.parts import FinSet, Nose, Parachute, Part, PointMass, Tube
from rocketsim.rocket.staging import motor_as_cylinder

D = 0.079  # body diameter, m


def stage_parts(front: float, length: float, fins_span: float, with_nose: bool) -> tuple[Part, ...]:
    """Body tube (with a nose if it is the top stage), fins at the aft end, a canopy."""
    parts: list[Part] = []
    x = front
    if with_nose:
        parts.append(Nose("ogive", 0.35, D, 0.25, x))
        x += 0.35
    parts += [
        Tube(length, D - 0.003, D, 0.6 * length, x),
        FinSet(3, 0.18, 0.08, 0.10, fins_span, 0.004, 0.15, x + length - 0.18),
        PointMass(0.5, x + 0.2),
        Parachute(1.2 * 0.8, 0.05, x + 0.1, "drogue"),
    ]
    return tuple(parts)


def configurations() -> dict[str, Configuration]:
    """Stage 3 (top), 2, 1 (bottom) and the two stacks, positions from the top nose tip."""
    top = stage_parts(0.0, 1.0, 0.07, True)
    middle = stage_parts(1.35, 0.9, 0.08, False)
    bottom = stage_parts(2.25, 0.9, 0.10, False)
    motors = {"top": MotorMount(find_motor("K570"), 1.35 - 0.488),
              "middle": MotorMount(find_motor("K660"), 2.25 - 0.572),
              "bottom": MotorMount(find_motor("L1115"), 3.15 - 0.621)}
    none = AeroOverrides()
    t1, t2 = 4.6, 8.5  # separation times: just after each lower motor burns out (s)
    loaded = {k: motor_as_cylinder(m, loaded=True) for k, m in motors.items()}
    spent = {k: motor_as_cylinder(m, loaded=False) for k, m in motors.items()}

    def shifted(parts: tuple[Part, ...], dx: float) -> tuple[Part, ...]:
        return tuple(replace(q, position=q.position - dx) for q in parts)

    def as_mass(parts: tuple[Part, ...]) -> tuple[Part, ...]:
        # Canopies of the stages below travel as mass while stacked (one drogue per body).
        return tuple(PointMass(q.mass, q.position) if isinstance(q, Parachute) else q for q in parts)

    return {
        "stack3": build_configuration("stack3", top + as_mass(middle + bottom) + (loaded["top"], loaded["middle"]),
                                      motors["bottom"], none, None, Recovery()),
        "stage1": build_configuration("stage1", shifted(bottom + (spent["bottom"],), 2.25), None, none, None, Recovery()),
        "stack2": build_configuration("stack2", top + as_mass(middle) + (loaded["top"],), motors["middle"], none, None,
                                      Recovery(), ignition_time=t1),
        "stage2": build_configuration("stage2", shifted(middle + (spent["middle"],), 1.35), None, none, None, Recovery()),
        "stage3": build_configuration("stage3", top, motors["top"], none, None, Recovery(), ignition_time=t2),
        "_times": (t1, t2),  # type: ignore[dict-item]
    }


def fly_three_stages() -> dict[str, Leg]:
    """Fly the three-stage rocket in still ISA air from a 6 m vertical rail."""
    c = configurations()
    t1, t2 = c.pop("_times")  # type: ignore[misc]
    atmosphere = isa_table()
    direction = rail_direction(0.0, 0.0)
    inputs = kernel_inputs(c["stack3"], atmosphere, 0.0, 6.0, direction)
    segments, events, cause = ascend("stack3", c["stack3"], inputs, 0.0,
                                     initial_state(launch_quaternion(0.0, 0.0)), 6.0, until=t1)
    assert cause is None, cause
    legs = {"stack3": Leg("stack3", c["stack3"], tuple(segments), tuple(events))}
    y = segments[-1].y_end
    stage1_state = separate(c["stack3"], c["stage1"], 2.25, t1, y)
    legs["stage1"], _ = fly_leg("stage1", c["stage1"], atmosphere, 0.0, t1, stage1_state, 0.0, direction)
    y2 = separate(c["stack3"], c["stack2"], 0.0, t1, y)
    stack2_inputs = kernel_inputs(c["stack2"], atmosphere, 0.0, 0.0, direction)
    segments, events, cause = ascend("stack2", c["stack2"], stack2_inputs, t1, y2, 0.0, until=t2)
    assert cause is None, cause
    legs["stack2"] = Leg("stack2", c["stack2"], tuple(segments), tuple(events))
    y = segments[-1].y_end
    legs["stage2"], _ = fly_leg("stage2", c["stage2"], atmosphere, 0.0, t2,
                                separate(c["stack2"], c["stage2"], 1.35, t2, y), 0.0, direction)
    legs["stage3"], _ = fly_leg("stage3", c["stage3"], atmosphere, 0.0, t2,
                                separate(c["stack2"], c["stage3"], 0.0, t2, y), 0.0, direction)
    return legs


def main() -> None:
    legs = fly_three_stages()
    for name in ("stage1", "stage2", "stage3"):
        leg = legs[name]
        apogee, ground = leg.event(EventKind.APOGEE), leg.event(EventKind.GROUND)
        print(f"{name}: apogee {apogee.position[2]:8.1f} m at {apogee.time_s:6.2f} s, "
              f"lands {np.hypot(*ground.position[:2]):7.1f} m from the pad at {ground.time_s:6.1f} s")


if __name__ == "__main__":
    main()
