"""``deliver()`` on CLV2 + K660 in the shipped south-westerly.

Every converged result is checked by flying the returned rail setting again with
``fly`` on a freshly loaded mission and measuring the miss from the ground event itself,
not from anything the solver returns.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from rocketsim.deliver.solver import DeliveryResult, Iteration, deliver
from rocketsim.errors import DeliveryError, InputError
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.mission.loader import load_mission

#: Targets (m east, north of the pad) around the reachable area, which in this wind is
#: roughly a 2.2 km-radius disk centred on the vertical-launch landing (746, 1185) m:
#: the design card's example, points on every side of the drift, and the pad itself.
REACHABLE = [(300.0, -120.0), (1500.0, 1500.0), (-1000.0, 1500.0), (2000.0, 0.0), (0.0, 2000.0),
             (-500.0, 500.0), (1000.0, -500.0), (0.0, 0.0)]


def independent_miss(mission_path, result: DeliveryResult, target) -> float:
    """Fly the returned setting on a newly loaded mission; miss of its ground contact, m."""
    flight = fly(load_mission(mission_path), declination_deg=result.declination_deg, bearing_deg=result.bearing_deg)
    assert flight.abort is None
    ground = flight.legs[0].event(EventKind.GROUND)
    return math.hypot(ground.position[0] - target[0], ground.position[1] - target[1])


@pytest.mark.parametrize("target", REACHABLE, ids=lambda t: f"{t[0]:g},{t[1]:g}")
def test_reachable_targets_converge_within_six_flights(windy_clv2, windy_clv2_path, target) -> None:
    result = deliver(windy_clv2, target, tolerance_m=10.0)
    assert result.iterations <= 6
    assert result.iterations == len(result.history)
    assert result.miss_distance_m <= 10.0
    assert result.history[-1].miss == pytest.approx(result.miss_distance_m)
    assert 0.0 <= result.declination_deg <= 20.0 and 0.0 <= result.bearing_deg < 360.0
    assert all(h.declination <= 20.0 for h in result.history)
    miss = independent_miss(windy_clv2_path, result, target)
    assert miss <= 10.0
    assert miss == pytest.approx(result.miss_distance_m, abs=1e-6)
    assert result.flight.declination_deg == pytest.approx(result.declination_deg)


def test_tighter_tolerance_is_met(windy_clv2, windy_clv2_path) -> None:
    target = (300.0, -120.0)
    result = deliver(windy_clv2, target, tolerance_m=0.5)
    assert result.miss_distance_m <= 0.5
    assert result.iterations <= 8
    assert independent_miss(windy_clv2_path, result, target) <= 0.5


def test_accepts_an_unprepared_mission(windy_clv2_path) -> None:
    result = deliver(load_mission(windy_clv2_path), (1500.0, 1500.0))
    assert result.miss_distance_m <= 10.0


def test_callback_sees_every_flight_in_order(windy_clv2) -> None:
    seen: list[Iteration] = []
    result = deliver(windy_clv2, (0.0, 2000.0), callback=seen.append)
    assert tuple(seen) == result.history
    # The first flight is the mission's own setting (2° toward 90°).
    assert seen[0].declination == pytest.approx(2.0) and seen[0].bearing == pytest.approx(90.0)


def _assert_closest_in_message(exc: DeliveryError, target) -> DeliveryResult:
    best = exc.best
    assert isinstance(best, DeliveryResult)
    landed = [h for h in best.history if not math.isnan(h.miss)]
    assert best.miss_distance_m == pytest.approx(min(h.miss for h in landed))
    text = str(exc)
    assert f"({best.landing[0]:.1f}, {best.landing[1]:.1f}) m" in text
    assert f"declination {best.declination_deg:.2f}°" in text and f"bearing {best.bearing_deg:.1f}°" in text
    assert f"{best.miss_distance_m:.1f} m from the target" in text
    return best


@pytest.mark.parametrize("target", [(5000.0, -3000.0), (-3000.0, -3000.0), (700.0, -1200.0)],
                         ids=["far-south-east", "far-south-west", "just-outside"])
def test_unreachable_target_is_detected_not_looped_on(windy_clv2, target) -> None:
    with pytest.raises(DeliveryError, match="out of reach") as info:
        deliver(windy_clv2, target, max_iter=20)
    best = _assert_closest_in_message(info.value, target)
    assert best.iterations < 20  # detected, not the budget running out
    assert all(h.declination <= 20.0 for h in best.history)
    assert best.declination_deg == pytest.approx(20.0)  # the closest point is on the range limit
    # The closest point found really is about the closest on the 20° circle (swept at 5°).
    sweep = [fly(windy_clv2, declination_deg=20.0, bearing_deg=b).legs[0].event(EventKind.GROUND).position
             for b in np.arange(0.0, 360.0, 5.0)]
    closest = min(math.hypot(p[0] - target[0], p[1] - target[1]) for p in sweep)
    assert best.miss_distance_m <= closest + 1.0


def test_small_declination_limit_is_never_exceeded(windy_clv2) -> None:
    # (300, -120) needs ~11.5°; with a 5° limit it is out of reach. The mission's own 2°
    # start is inside; the limit also clips a start above it (checked with 1°).
    for limit in (5.0, 1.0):
        with pytest.raises(DeliveryError, match=re.escape(f"declination ≤ {limit:g}°")) as info:
            deliver(windy_clv2, (300.0, -120.0), max_declination_deg=limit)
        best = _assert_closest_in_message(info.value, (300.0, -120.0))
        assert max(h.declination for h in best.history) <= limit
        assert len(best.history) <= 20


def test_budget_exhausted_raises_with_best(windy_clv2) -> None:
    with pytest.raises(DeliveryError, match="after 2 flights") as info:
        deliver(windy_clv2, (300.0, -120.0), max_iter=2)
    best = _assert_closest_in_message(info.value, (300.0, -120.0))
    assert best.iterations == 2 == len(best.history)


def test_target_at_the_start_landing_takes_one_flight(windy_clv2) -> None:
    start = fly(windy_clv2).legs[0].event(EventKind.GROUND).position
    result = deliver(windy_clv2, (start[0] + 3.0, start[1]))
    assert result.iterations == 1 and result.miss_distance_m == pytest.approx(3.0)


@pytest.mark.parametrize("kwargs", [{"tolerance_m": 0.0}, {"max_iter": 0}, {"max_declination_deg": 95.0},
                                    {"target": (math.nan, 0.0)}])
def test_bad_arguments_are_input_errors(windy_clv2, kwargs) -> None:
    args = {"target": (0.0, 0.0), **kwargs}
    with pytest.raises(InputError):
        deliver(windy_clv2, **args)
