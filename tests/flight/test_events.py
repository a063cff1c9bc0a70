"""Events are found to the root (docs/architecture.md, "events are data"), not to the step.

Each event's defining condition, checked on the state stored at the event:

* rail exit: the distance travelled up the rail, (X − X₀)·d̂, equals the rail length;
* apogee: the vertical velocity (P_z/m) is zero — and no stored sample anywhere is higher;
* drogue: at the apogee, same time and place (manual §3.1: dual deploy, drogue at apogee);
* main: z = main_altitude above the pad; ground: z = 0, the pad's altitude (docs/mission.md:
  event altitudes are above the pad, whatever the site's altitude ASL).
"""

from __future__ import annotations

import numpy as np
import pytest

from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.flight.frames import rail_direction

Z_TOL = 1e-6  # m


def check_common(leg, rail_length: float, rail_dir: np.ndarray, main_altitude: float) -> None:
    kinds = [e.kind for e in leg.events]
    times = [e.time_s for e in leg.events]
    assert times == sorted(times)
    assert kinds[0] == EventKind.RAIL_EXIT and kinds[-1] == EventKind.GROUND

    rail = leg.event(EventKind.RAIL_EXIT)
    assert float(rail.position @ rail_dir) == pytest.approx(rail_length, abs=Z_TOL)
    assert np.linalg.norm(np.cross(rail.position, rail_dir)) < Z_TOL  # still on the rail's line
    # the rail segment ends exactly at the event; the free flight starts from that state
    assert leg.segments[0].t_end == rail.time_s and leg.segments[1].t[0] == rail.time_s

    apogee = leg.event(EventKind.APOGEE)
    ascent = next(s for s in leg.segments if s.name == "ascent")
    assert ascent.t_end == apogee.time_s
    p = ascent.y[:, 7:10]
    assert abs(ascent.y[-1, 9]) <= 1e-6 * np.max(np.linalg.norm(p, axis=1))  # P_z = 0 at apogee
    assert abs(apogee.velocity[2]) <= 1e-6 * np.max(np.linalg.norm(ascent.velocity(), axis=1))
    highest = max(float(np.max(s.y[:, 2])) for s in leg.segments)
    assert apogee.position[2] >= highest - Z_TOL

    main = leg.event(EventKind.MAIN)
    assert main.position[2] == pytest.approx(main_altitude, abs=Z_TOL)
    assert leg.event(EventKind.GROUND).position[2] == pytest.approx(0.0, abs=Z_TOL)
    # every segment after the rail ends where an event is recorded
    event_times = set(times)
    for seg in leg.segments:
        assert seg.t_end in event_times


def test_clv2_events_are_exact(clv2):
    leg = fly(clv2).legs[0]
    assert leg.abort is None
    check_common(leg, 6.0, rail_direction(2.0, 90.0), 300.0)
    drogue, apogee = leg.event(EventKind.DROGUE), leg.event(EventKind.APOGEE)
    assert drogue.time_s == apogee.time_s
    assert np.array_equal(drogue.position, apogee.position)


@pytest.mark.parametrize("site_altitude", [0.0, 1400.0])
def test_main_only_events_above_the_pad(make_mission, site_altitude):
    """Main only: a 6-DOF free fall from apogee to main_altitude, then the canopy. Also
    from a pad 1400 m above sea level: the event altitudes stay above the pad."""
    mission = make_mission(rail_length=4.0, declination=8.0, bearing=200.0, main_altitude=250.0,
                           site_altitude=site_altitude)
    leg = fly(mission).legs[0]
    assert leg.abort is None
    check_common(leg, 4.0, rail_direction(8.0, 200.0), 250.0)
    assert leg.event(EventKind.DROGUE) is None


def test_ballistic_failure_hits_the_ground_exactly(clv2):
    leg = fly(clv2, ballistic_failure=True).legs[0]
    assert leg.abort is None
    assert [e.kind for e in leg.events] == [EventKind.RAIL_EXIT, EventKind.BURNOUT, EventKind.APOGEE, EventKind.GROUND]
    assert leg.event(EventKind.GROUND).position[2] == pytest.approx(0.0, abs=Z_TOL)
    assert all(s.kind == 6 for s in leg.segments)  # no canopy ever opens
