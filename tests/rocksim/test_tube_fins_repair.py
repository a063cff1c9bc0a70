"""Rocksim tube fins stored with inner diameter 0 (TubeFins1.rkt): repaired at import,
reported when they cannot be.

TubeFins1's ``TubeFinSet`` (6 tubes, OD 28.575 mm, Len 73.025 mm) stores ``ID`` 0., and its
``CalcMass`` 193.542 g is exactly its bulk density (688.794 kg/m³, ``DensityType`` 0) times
six *solid* rods: 6 · π/4 · 0.028575² · 0.073025 · 688.794 = 0.19354 kg. Imported as stored,
the rods have no bore: no normal force (so the CP of nose and boattail alone lies 0.83 m
ahead of the tip), a blunt disc of drag each (Cd 6.4), and the 12 m flight of a 339 g rocket
where Rocksim's stored simulation flew 134.44 m with 149.3 g.

The file stores no wall thickness for tube fins (SCHEMA: TubeCount, OD, ID, Len), so the
importer takes the wall of the body tube they stand on ('Aft Fuselage Tube', OD 29.972, ID
28.956: 0.508 mm) and keeps the wall's share of Rocksim's solid mass:
ID = 28.575 − 2·0.508 = 27.559 mm, mass = 193.542 · (1 − (27.559/28.575)²) = 13.52 g.

Oracles, from the file: its stored simulation (``Mass0`` 0.149308 kg, ``MaxAltitude``
134.44 m, Estes C6-5) and its stored rocket CP (``BarromanXN`` 429.071 mm).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from rocketsim.importers.design import import_rocksim
from rocketsim.mission.loader import parse_mission

ROCKSIM_APOGEE_M = 134.44
ROCKSIM_MASS0_KG = 0.149308
ROCKSIM_XCP_M = 0.429071
OD, BODY_OD, BODY_ID = 0.028575, 0.029972, 0.028956


@pytest.fixture(scope="module")
def rocksim_dir(reference: Path) -> Path:
    return reference / "rocksim"


def _mission(path_or_text, tmp_path: Path, motor: str = "Estes C6"):
    result = import_rocksim(path_or_text, motor)
    return result, parse_mission(result.toml_text, "imported.toml", tmp_path)


def _tube_fins(result):
    return next(q for s in result.stages for q in s.parts if q.type == "tube_fins")


def test_tube_fins_with_no_bore_are_repaired_and_reported(rocksim_dir: Path, tmp_path: Path) -> None:
    result, mission = _mission(rocksim_dir / "TubeFins1.rkt", tmp_path)
    fins = _tube_fins(result)
    inner = OD - (BODY_OD - BODY_ID)
    assert fins.inner_diameter == pytest.approx(inner, abs=1e-9)  # 27.559 mm
    assert fins.mass == pytest.approx(0.193542 * (1.0 - (inner / OD) ** 2), rel=1e-9)  # 13.52 g
    repaired = [w for w in result.warnings if "Tube fins" in w and "ID 0" in w]
    assert len(repaired) == 1 and "repaired to ID 27.56 mm" in repaired[0] and "'Aft Fuselage Tube'" in repaired[0]
    assert repaired[0][:60] in result.toml_text  # listed in the mission's header
    assert [w for w in mission.notes if w.code == "suspect_input"] == []


def test_repaired_design_weighs_what_rocksim_flew(rocksim_dir: Path, tmp_path: Path) -> None:
    # Rocksim's stored lift-off mass is 149.3 g. The parts other than the tube fins sum to
    # 122.25 g (their stored masses); the motor's mass in Rocksim's database is not stored
    # (the library's Estes C6 is 23.1 g), so 10 % covers the motor and the tube fins' wall
    # (Rocksim's own run implies about 4 g of tube fins; the repair gives 13.5 g). As stored
    # (solid rods) the rocket weighs 339 g, +127 %.
    from rocketsim.rocket.staging import stage_configuration

    _, mission = _mission(rocksim_dir / "TubeFins1.rkt", tmp_path)
    assert stage_configuration(mission, 0).liftoff_mass == pytest.approx(ROCKSIM_MASS0_KG, rel=0.10)


def test_repaired_design_has_its_cp_behind_the_nose(rocksim_dir: Path, tmp_path: Path) -> None:
    # The CP at Mach 0 lies on the body, within 15 % of Rocksim's stored 429.1 mm (measured:
    # 473 mm, +10 %: the build-up's tube-fin normal force is not Rocksim's); as stored it lay
    # at −834 mm, and the loader says so for any mission (suspect_input).
    from rocketsim.flight.fly import prepare
    from rocketsim.mission.plausibility import cp_warnings

    _, mission = _mission(rocksim_dir / "TubeFins1.rkt", tmp_path)
    configs = prepare(mission).configurations.values()
    xcp = next(iter(configs)).cp_at(0.0)
    assert 0.0 < xcp == pytest.approx(ROCKSIM_XCP_M, rel=0.15)
    assert cp_warnings(configs) == []


@pytest.mark.slow
def test_repaired_design_flies_in_rocksims_range(rocksim_dir: Path, tmp_path: Path) -> None:
    # Against Rocksim's stored 134.44 m: the band is 0.5-1.1 of it. The control is TubeFins2,
    # the same airframe whose three tube fins are stored hollow (ID 25.4 mm) and which carries
    # the same stored simulation: it flies 0.66 of Rocksim's apogee with no repair at all, so
    # the shortfall is the build-up's tube-fin drag (Cd about 1.4-1.7 here, friction on the
    # tubes and their interstices; Rocksim's own is lower), not the repair. The repaired
    # TubeFins1 flies 0.61 (81.6 m); as stored it flew 0.09 (12.4 m), a factor 5 below the band.
    from rocketsim.flight.fly import fly
    from rocketsim.flight.summary import flight_summary

    for name in ("TubeFins1.rkt", "TubeFins2.rkt"):
        _, mission = _mission(rocksim_dir / name, tmp_path)
        apogee = float(flight_summary(fly(mission))["apogee"]["altitude_m"])
        assert 0.5 * ROCKSIM_APOGEE_M < apogee < 1.1 * ROCKSIM_APOGEE_M, name


def test_tube_fins_stored_hollow_are_kept(rocksim_dir: Path) -> None:
    # TubeFins2 stores ID 25.4 mm: imported as it is, with its typed mass (KnownMass 10 g)
    result = import_rocksim(rocksim_dir / "TubeFins2.rkt")
    fins = _tube_fins(result)
    assert fins.inner_diameter == pytest.approx(0.0254) and fins.mass == pytest.approx(0.010)
    assert not [w for w in result.warnings if "ID 0" in w]


def test_without_a_wall_to_take_the_bore_stays_and_is_suspect(rocksim_dir: Path, tmp_path: Path) -> None:
    # The body tube under the fins made solid too (ID 0): no wall to take; the tube fins stay
    # solid rods, the importer says so, and the loaded mission reports suspect_input on them.
    text = (rocksim_dir / "TubeFins1.rkt").read_text(encoding="utf-8")
    head, tail = text.split("<Name>Aft Fuselage Tube</Name>", 1)
    source = tmp_path / "solid.rkt"
    source.write_text(head + "<Name>Aft Fuselage Tube</Name>" + tail.replace("<ID>28.956</ID>", "<ID>0.</ID>", 1),
                      encoding="utf-8")
    result = import_rocksim(source)
    assert _tube_fins(result).inner_diameter == 0.0
    assert any("no body tube to take a wall thickness from" in w for w in result.warnings)
    # the loader's check (without a motor: the solid body tube leaves it no room)
    from rocketsim.mission.plausibility import suspect_input_warnings

    found = suspect_input_warnings(list(result.stages), 0.9144)
    assert [w.message.split(":")[0] for w in found] == [f"rocket.parts[{_index(result)}].inner_diameter"]


def _index(result) -> int:
    return next(i for i, q in enumerate(result.stages[0].parts) if q.type == "tube_fins")


def test_any_tube_fin_and_body_wall_import_cleanly(rocksim_dir: Path, tmp_path_factory) -> None:
    # Property: whatever the tube fins' OD and the body tube's ID (the wall the bore is
    # taken from), the import gives tube fins with 0 <= ID < OD, repaired (ID > 0) exactly
    # when the body's wall fits twice inside the fins' OD, or an InputError; never a crash.
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    from rocketsim.errors import InputError

    text = (rocksim_dir / "TubeFins1.rkt").read_text(encoding="utf-8")
    head, tail = text.split("<Name>Aft Fuselage Tube</Name>", 1)
    folder = tmp_path_factory.mktemp("fuzz")

    @settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
    @given(st.floats(0.01, 200.0), st.floats(0.0, 40.0))
    def run(fin_od: float, body_id: float) -> None:
        body = tail.replace("<ID>28.956</ID>", f"<ID>{body_id:.4f}</ID>", 1).replace("<OD>28.575</OD>", f"<OD>{fin_od:.4f}</OD>", 1)
        source = folder / "f.rkt"
        source.write_text(head + "<Name>Aft Fuselage Tube</Name>" + body, encoding="utf-8")
        try:
            result = import_rocksim(source)
        except InputError:
            return
        fins = [q for s in result.stages for q in s.parts if q.type == "tube_fins"]
        if not fins:  # kept as mass only (e.g. an OD the file's other checks refuse)
            return
        wall = (29.972 - round(body_id, 4)) / 2.0
        assert 0.0 <= fins[0].inner_diameter < fins[0].outer_diameter
        assert (fins[0].inner_diameter > 0.0) == (0.0 < 2.0 * wall < round(fin_od, 4))

    run()
