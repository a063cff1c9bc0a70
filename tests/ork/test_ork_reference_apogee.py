"""Each stored OpenRocket simulation, imported with its configuration and launch settings
and flown by rocketsim, reaches an apogee within 10 % of OpenRocket's stored
``maxaltitude`` (the median within 5 %), with the build-up aerodynamics.

Oracle: ``maxaltitude`` of every up-to-date simulation in the ten reference designs
(``ork_reference``, read from the files; README "Check values at a glance"). OpenRocket
flew them with 0.1 turbulence on a 2 m/s mean wind, seed not saved, so a re-run by
OpenRocket itself differs slightly; 10 % is the acceptance band of the OpenRocket import,
not loosened here.

The tests skip only when the reference folder is absent. Everything else a case needs is
shipped, so a case whose motor is not in the motor library, whose imported mission does
not fly, or a flight that ignores ``aero.model`` (checked by flying one design with
``"buildup"`` and ``"datcom"``: the same apogee means the key is not wired into the
flight) fails.
"""

from __future__ import annotations

import statistics
from pathlib import Path

import pytest

from ork_reference import REFERENCE_DIR, reference_cases
from rocketsim.importers.design import import_openrocket
from rocketsim.mission.loader import parse_mission

CASES = reference_cases(REFERENCE_DIR)


def _apogee(text: str, base: Path) -> float:
    from rocketsim.flight.fly import fly
    from rocketsim.flight.summary import flight_summary

    mission = parse_mission(text, source="imported.toml", base_dir=base)
    return float(flight_summary(fly(mission))["apogee"]["altitude_m"])


@pytest.fixture(scope="module")
def buildup_in_flight(ork_dir: Path, tmp_path_factory) -> None:
    """Fails every case when the flight ignores ``aero.model`` (the comparison with
    OpenRocket means nothing unless the build-up aerodynamics fly)."""
    text = import_openrocket(ork_dir / "simple_model_rocket.ork").toml_text
    base = tmp_path_factory.mktemp("probe")
    datcom = text.replace("[rocket]\n", '[rocket]\naero = { model = "datcom" }\n', 1)
    buildup, table = _apogee(text, base), _apogee(datcom, base)
    if abs(buildup - table) <= 1e-6:
        pytest.fail(f"aero.model has no effect on the flight (buildup and datcom both reach {buildup:.3f} m)")


@pytest.fixture(scope="module")
def flights(ork_dir: Path, tmp_path_factory, buildup_in_flight: None) -> dict[str, tuple[float | None, str]]:
    """label → (apogee m, "") or (None, why it was not flown), which fails that case only."""
    base = tmp_path_factory.mktemp("flights")
    out: dict[str, tuple[float | None, str]] = {}
    for case in CASES:
        result = import_openrocket(ork_dir / f"{case.design}.ork", simulation=case.index)
        missing = sorted({m["name"] for m in result.details["motors"] if not m["found"]})
        if missing:
            out[case.label] = (None, f"motor(s) not in the motor library: {', '.join(missing)}")
        else:
            try:
                out[case.label] = (_apogee(result.toml_text, base), "")
            except Exception as exc:  # noqa: BLE001 - reported by that case's test, not the whole table
                out[case.label] = (None, f"the imported mission did not fly ({type(exc).__name__}: {exc})")
    return out


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.label)
def test_apogee_within_10_percent_of_openrocket(flights, case) -> None:
    apogee, reason = flights[case.label]
    if apogee is None:
        pytest.fail(f"{case.label}: {reason}")
    error = apogee / case.max_altitude - 1.0
    assert abs(error) <= 0.10, f"{case.label}: apogee {apogee:.1f} m vs OpenRocket {case.max_altitude:.1f} m ({error:+.1%})"


def test_median_apogee_within_5_percent_of_openrocket(flights) -> None:
    # over every case flown (a case not flown fails on its own above)
    errors = [abs(flights[c.label][0] / c.max_altitude - 1.0) for c in CASES if flights[c.label][0] is not None]
    assert errors, "no stored simulation was flown"
    assert statistics.median(errors) <= 0.05, f"median |error| {statistics.median(errors):.1%} over {len(errors)} flights"
