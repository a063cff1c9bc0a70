"""Issue 14 "Done when": each stored OpenRocket simulation, imported with its configuration
and launch settings and flown by rocketsim, reaches an apogee within 10 % of OpenRocket's
stored ``maxaltitude`` (the median within 5 %), with the build-up aerodynamics.

Oracle: ``maxaltitude`` of every up-to-date simulation in the ten reference designs
(``ork_reference``, read from the files; README "Check values at a glance"). OpenRocket
flew them with 0.1 turbulence on a 2 m/s mean wind, seed not saved, so a re-run by
OpenRocket itself differs slightly; 10 % is the issue's own band, not loosened here.

A case is skipped, with the reason, only while something it needs is genuinely missing:
its motor is not in the motor library, the flight does not use the build-up aerodynamics
yet (checked by flying one design with ``aero.model = "buildup"`` and ``"datcom"``: the
same apogee means the model key is not wired into the flight), or the design needs a
feature rocketsim's mission or flight lacks (:data:`MISSING_FEATURES`: still flown, and
the skip message gives the error measured, so the gap stays visible).
"""

from __future__ import annotations

import statistics
from pathlib import Path

import pytest

from ork_reference import REFERENCE_DIR, reference_cases
from rocketsim.importers.design import import_openrocket
from rocketsim.mission.loader import parse_mission

CASES = reference_cases(REFERENCE_DIR)

#: Stored simulations that need what rocketsim cannot yet represent (issue 14 asks for a
#: warning naming the component; the importer gives it).
MISSING_FEATURES: dict[str, str] = {}


def _apogee(text: str, base: Path) -> float:
    from rocketsim.flight.fly import fly
    from rocketsim.flight.summary import flight_summary

    mission = parse_mission(text, source="imported.toml", base_dir=base)
    return float(flight_summary(fly(mission))["apogee"]["altitude_m"])


@pytest.fixture(scope="module")
def buildup_in_flight(ork_dir: Path, tmp_path_factory) -> bool:
    text = import_openrocket(ork_dir / "simple_model_rocket.ork").toml_text
    base = tmp_path_factory.mktemp("probe")
    datcom = text.replace("[rocket]\n", '[rocket]\naero = { model = "datcom" }\n', 1)
    return abs(_apogee(text, base) - _apogee(datcom, base)) > 1e-6


@pytest.fixture(scope="module")
def flights(ork_dir: Path, tmp_path_factory, buildup_in_flight: bool) -> dict[str, tuple[float | None, str]]:
    """label → (apogee m, or None with the reason it was not flown; "failed: …" when the
    flight itself failed, which fails that case only)."""
    base = tmp_path_factory.mktemp("flights")
    out: dict[str, tuple[float | None, str]] = {}
    for case in CASES:
        result = import_openrocket(ork_dir / f"{case.design}.ork", simulation=case.index)
        missing = sorted({m["name"] for m in result.details["motors"] if not m["found"]})
        if missing:
            out[case.label] = (None, f"motor(s) not in the motor library: {', '.join(missing)}")
        elif not buildup_in_flight:
            out[case.label] = (None, "the flight does not use the build-up aerodynamics yet (aero.model has no effect)")
        else:
            try:
                out[case.label] = (_apogee(result.toml_text, base), "")
            except Exception as exc:  # noqa: BLE001 - reported by that case's test, not the whole table
                out[case.label] = (None, f"failed: {type(exc).__name__}: {exc}")
    return out


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.label)
def test_apogee_within_10_percent_of_openrocket(flights, case) -> None:
    apogee, reason = flights[case.label]
    gap = MISSING_FEATURES.get(case.label)
    if gap is not None and (apogee is None or abs(apogee / case.max_altitude - 1.0) > 0.10):
        measured = f"flew {apogee / case.max_altitude - 1.0:+.1%}" if apogee is not None else reason
        pytest.skip(f"needs a missing feature ({measured}): {gap}")
    if reason.startswith("failed: "):
        pytest.fail(f"{case.label}: the imported mission did not fly ({reason[8:]})")
    if apogee is None:
        pytest.skip(reason)
    error = apogee / case.max_altitude - 1.0
    assert abs(error) <= 0.10, f"{case.label}: apogee {apogee:.1f} m vs OpenRocket {case.max_altitude:.1f} m ({error:+.1%})"


def test_median_apogee_within_5_percent_of_openrocket(flights) -> None:
    # over every case flown, the MISSING_FEATURES ones included
    errors = [abs(flights[c.label][0] / c.max_altitude - 1.0) for c in CASES if flights[c.label][0] is not None]
    if not errors:
        pytest.skip(next(iter({r for _, r in flights.values() if not r.startswith("failed")}), "no case flown"))
    assert statistics.median(errors) <= 0.05, f"median |error| {statistics.median(errors):.1%} over {len(errors)} flights"
