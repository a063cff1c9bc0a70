"""The default integrator tolerances against a 100× tighter reference flight.

The step control's error tolerances (``rocketsim.flight.phases.RTOL``, ``ATOL_*``) are
the accuracy/speed lever of the kernel. A flight with every tolerance 100× tighter is
taken as the truth: Dormand–Prince 5(4) has a local error O(h⁵), so that flight's error
is smaller than the default's by about 100^(4/5) ≈ 40 (Hairer, Nørsett & Wanner, *Solving
ODEs I*, §II.4), and the difference between the two bounds the default flight's error.
A flight with ballistic failure (which tumbles down from apogee) never flies looser than
``TUMBLING_TOLERANCE`` (the former setting), so its reference is 100× tighter than that.
Requirement: apogee, landing point and every event time of every shipped mission, nominal
and with ballistic failure, within 0.1 % of the reference (the landing point as a distance
between the two points, relative to the larger of the landing distance from the pad and the
apogee height: the flight's scale).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from rocketsim.flight import kernel
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly, prepare
from rocketsim.mission.loader import load_mission

REPO = Path(__file__).resolve().parents[2]
MISSIONS = sorted(p.stem for p in (REPO / "missions").glob("*.toml"))
LIMIT = 1e-3  # 0.1 %
TIGHT = 0.01  # tolerance factor of the reference flight: every tolerance 100× tighter
TIGHT_TUMBLING = 0.001  # ... and 100× tighter than a ballistic flight's (phases.TUMBLING_TOLERANCE)


def _compare(default, reference) -> list[tuple[str, float]]:
    """(what, relative difference) of each leg's apogee, landing point and event times."""
    out = []
    assert [leg.name for leg in default.legs] == [leg.name for leg in reference.legs]
    for a, b in zip(default.legs, reference.legs):
        assert a.abort is None and b.abort is None
        assert [e.kind for e in a.events] == [e.kind for e in b.events], a.name
        top_a, top_b = a.event(EventKind.APOGEE), b.event(EventKind.APOGEE)
        if top_b is not None:
            out.append((f"{a.name} apogee", abs(top_a.position[2] / top_b.position[2] - 1.0)))
        land_a, land_b = a.event(EventKind.GROUND), b.event(EventKind.GROUND)
        if land_b is not None:
            # On the flight's scale (as tests/flight/test_convergence.py): a ballistic CLV2
            # falls back 3-5 m from the pad after a 3 km climb, where a few cm of tumbling
            # difference would be "2 %" of the landing distance.
            distance = float(np.hypot(*land_b.position[:2]))
            height = top_b.position[2] if top_b is not None else 0.0
            miss = float(np.hypot(*(land_a.position[:2] - land_b.position[:2])))
            out.append((f"{a.name} landing", miss / max(distance, height)))
        for ea, eb in zip(a.events, b.events):
            if eb.time_s > 0.0:
                out.append((f"{a.name} {eb.kind.value} time", abs(ea.time_s / eb.time_s - 1.0)))
    return out


@pytest.mark.parametrize("ballistic", [False, True], ids=["nominal", "ballistic"])
@pytest.mark.parametrize("name", MISSIONS)
def test_default_tolerances_within_0p1_percent_of_a_100x_tighter_flight(name: str, ballistic: bool) -> None:
    prepared = prepare(load_mission(REPO / "missions" / f"{name}.toml"))
    default = fly(prepared, ballistic_failure=ballistic, safety_checks=False)
    reference = fly(prepared, ballistic_failure=ballistic, safety_checks=False,
                    tolerance=TIGHT_TUMBLING if ballistic else TIGHT)
    differences = _compare(default, reference)
    assert any("apogee" in what for what, _ in differences)
    assert any("landing" in what for what, _ in differences)
    worst = max(differences, key=lambda d: d[1])
    assert worst[1] < LIMIT, f"{name}: {worst[0]} differs by {100 * worst[1]:.3f} % from the tight flight"


def test_the_reference_flight_is_a_different_integration(monkeypatch) -> None:
    """Guard: the tolerance reaches the integrator, so the reference takes more steps
    (the comparison above is not a flight against itself)."""
    prepared = prepare(load_mission(REPO / "missions" / "clv2s1_k660.toml"))
    steps = []
    original = kernel.integrate

    def counted(*args):
        out = original(*args)
        steps[-1] += int(out[4])
        return out

    monkeypatch.setattr(kernel, "integrate", counted)
    for tolerance in (1.0, TIGHT):
        steps.append(0)
        fly(prepared, safety_checks=False, tolerance=tolerance)
    assert steps[1] > 1.5 * steps[0]  # 100^(1/5) ≈ 2.5× asymptotically; the burn already flies tight
