"""Safety warnings (docs/safety.md): each unsafe case produces its code, each
threshold comes from ``[safety]``, and the shipped missions produce only the ones their
designs deserve.

Independent numbers: the rail-exit speed of a rocket on a vertical rail with drag off is
checked against the work-energy theorem elsewhere (tests/flight/test_vacuum.py); here the
warnings are held to the values the flight itself reports (the same events the summary
prints) and to thresholds moved either side of them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.mission.loader import load_mission, parse_mission

REPO = Path(__file__).resolve().parents[2]
CLV2 = (REPO / "missions" / "clv2s1_k660.toml").read_text()


def codes(result) -> list[str]:
    return [w.code for w in result.warnings]


def _mission(text: str, tmp: Path | None = None, name: str = "m.toml"):
    return parse_mission(text, name, tmp or REPO / "missions")


def test_clv2_is_clean():
    assert codes(fly(_mission(CLV2))) == []


def test_rail_exit_speed_threshold_brackets_the_flown_speed():
    result = fly(_mission(CLV2))
    v = float(np.linalg.norm(result.legs[0].event(EventKind.RAIL_EXIT).velocity))
    above = fly(_mission(CLV2 + f"\n[safety]\nmin_rail_exit_speed = {v + 0.5}\n"))
    below = fly(_mission(CLV2 + f"\n[safety]\nmin_rail_exit_speed = {v - 0.5}\n"))
    assert "low_rail_exit_speed" in codes(above) and "low_rail_exit_speed" not in codes(below)


def test_cp_ahead_of_cg_is_unstable():
    # Fins moved to just behind the nose: the CP lies ahead of the CG (Barrowman).
    text = CLV2.replace("position = 1.86, name = \"F1\"", "position = 0.48, name = \"F1\"")
    result = fly(_mission(text))
    assert "unstable" in codes(result) and "low_stability" in codes(result)
    assert result.legs[0].config.static_margin(float(result.legs[0].config.timetable.cg_m[0])) < 0


def test_low_margin_at_rail_exit_threshold():
    result = fly(_mission(CLV2))
    leg = result.legs[0]
    rail = next(s for s in leg.segments if s.name == "rail")
    from rocketsim.flight import layout as d

    margin = rail.diagnostics()[1][-1, d.D_LEVER] / leg.config.reference_diameter
    assert "low_stability" in codes(fly(_mission(CLV2 + f"\n[safety]\nmin_static_margin = {margin + 0.1}\n")))
    assert "low_stability" not in codes(fly(_mission(CLV2 + f"\n[safety]\nmin_static_margin = {margin - 0.1}\n")))


def test_fast_deployment_and_main_above_apogee():
    # The main set above the apogee opens at apogee (the toolbox rule), reported; a main
    # opened by a timer during the climb opens far above 30 m/s.
    high = CLV2.replace("main_altitude = 300.0", "main_altitude = 5000.0")
    assert "main_above_apogee" in codes(fly(_mission(high)))
    timed = CLV2.replace('role = "main", cd = 1.2', 'role = "main", deploy = { event = "time", delay = 5.0 }, cd = 1.2')
    result = fly(_mission(timed))
    (main,) = [dep for dep in result.legs[0].deployments if dep.event == "time"]
    assert main.time_s == pytest.approx(5.0, abs=1e-9) and main.speed_mps > 100.0
    assert "fast_deployment" in codes(result)


def test_ballistic_failure_is_a_hard_landing():
    result = fly(_mission(CLV2), ballistic_failure=True)
    assert "hard_landing" in codes(result)
    assert "fast_deployment" not in codes(result) and not result.legs[0].deployments


def _with_table(tmp: Path, rows: list[tuple[float, float]]) -> str:
    table = tmp / "wind.csv"
    table.write_text("altitude_m,wind_east_mps,wind_north_mps\n" + "".join(f"{z},{u},0\n" for z, u in rows))
    return CLV2.replace('source = "isa"', f'source = "table"\nfile = "{table.name}"')


def test_wind_table_below_the_apogee_is_reported(tmp_path: Path):
    text = _with_table(tmp_path, [(0.0, 3.0), (305.0, 8.0)])
    warning = [w for w in fly(_mission(text, tmp_path)).warnings if w.code == "wind_extrapolated"]
    assert len(warning) == 1 and "305 m ASL" in warning[0].message


def test_wind_table_above_the_pad_is_reported(tmp_path: Path):
    text = _with_table(tmp_path, [(50_000.0, 3.0), (60_000.0, 8.0)])
    messages = [w.message for w in fly(_mission(text, tmp_path)).warnings if w.code == "wind_extrapolated"]
    assert any("below the lowest atmosphere data" in m for m in messages)


def test_table_covering_the_flight_is_quiet(tmp_path: Path):
    text = _with_table(tmp_path, [(0.0, 3.0), (10_000.0, 8.0)])
    assert "wind_extrapolated" not in codes(fly(_mission(text, tmp_path)))


def test_separation_inside_the_booster_burn_is_reported():
    text = (REPO / "missions" / "camdart.toml").read_text().replace("separation_time = 4.49", "separation_time = 1.0")
    result = fly(_mission(text))
    assert "separation_before_burnout" in codes(result)


def test_motor_overhang_is_allowed_and_reported():
    # 4 cm out of the aft end (2.12 m): 2.12 − 0.572 + 0.04 = 1.588 m.
    result = fly(_mission(CLV2.replace("position = 1.548", "position = 1.588")))
    (w,) = [w for w in result.warnings if w.code == "motor_overhang"]
    assert "40 mm" in w.message


@pytest.mark.parametrize("name, expected", [
    ("clv2s1_k660", set()),
    ("clv2s1_l730", set()),
    # The dart falls drogueless (a tumbling dart, manual §1.1.1) at ~40 m/s to its main.
    ("camdart", {"fast_deployment"}),
    # A heavy two-stage on an N2000W: 11 m/s off a 6 m rail; its sustainer coasts to 15 km
    # and keeps ~50 m/s of horizontal speed at apogee; the booster has a drogue only.
    ("blackstreak", {"low_rail_exit_speed", "fast_deployment", "hard_landing"}),
    ("three_stage", set()),
])
def test_shipped_missions_warn_only_as_their_designs_deserve(name: str, expected: set[str]):
    assert set(codes(fly(load_mission(REPO / "missions" / f"{name}.toml")))) == expected
