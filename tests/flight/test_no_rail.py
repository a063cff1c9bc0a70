"""A rocket launched with no rail (rail_length = 0) still sits on the pad until its thrust
beats its weight, flies, and lands at the pad's altitude.

Regression: with no rail, the first version treated the resting rocket (vertical momentum
0) as already past apogee and "descended" from the pad through the ground.
"""

from __future__ import annotations

from pathlib import Path

from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.mission.loader import parse_mission

REPO = Path(__file__).resolve().parents[2]


def test_no_rail_lifts_off_and_lands_on_the_ground() -> None:
    text = (REPO / "missions" / "clv2s1_k660.toml").read_text().replace("rail_length = 6.0", "rail_length = 0.0")
    result = fly(parse_mission(text, "norail.toml", REPO / "missions"))
    leg = result.legs[0]
    assert result.abort is None
    apogee = leg.event(EventKind.APOGEE)
    ground = leg.event(EventKind.GROUND)
    # The same rocket from a 6 m rail reaches ~3.6 km; without a rail it must still climb
    # kilometres (not stop at the pad), and it must come down to z = 0, never below.
    assert apogee.position[2] > 2000.0
    assert abs(ground.position[2]) < 1e-6
    assert ground.time_s > apogee.time_s
    for seg in leg.segments:
        assert seg.y[:, 2].min() > -1e-6
