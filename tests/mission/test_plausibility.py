"""``suspect_input`` (docs/plausibility.md): each plausibility check on a typical mistake, and the
nearby good value that must stay silent.

The base rocket (tests/mission/test_loader.py) is a 75 mm rocket: a 0.4 m conical nose of
30 g, a 1.2 m tube of 70 g (wall 1 mm), three fins of 0.08 m span and 16 g. Hand figures
used below:

* nose: enclosed volume π R² L / 3 = π·0.0375²·0.4/3 = 5.890e-4 m³; cone surface
  π R √(R² + L²) = π·0.0375·0.40175 = 0.04733 m²;
* tube wall volume π/4 (0.075² − 0.073²)·1.2 = 2.790e-4 m³;
* fins: 3 × (0.14 + 0.08)/2 × 0.08 × 0.004 = 1.056e-4 m³.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from rocketsim.mission.loader import parse_mission
from rocketsim.mission.plausibility import (
    MAX_DENSITY, MAX_RAIL_M, MAX_SPAN_CALIBRES, MIN_DENSITY, MIN_SHELL_AREAL_DENSITY, cp_warnings,
)

from test_loader import FINS, K660, NOSE, TUBE

REPO = Path(__file__).resolve().parents[2]


def _text(nose: str = NOSE, tube: str = TUBE, fins: str = FINS, extra: tuple[str, ...] = (), top: str = "") -> str:
    parts = ",\n".join("  " + q for q in (nose, tube, fins, *extra) if q)
    return f"{top}\n[rocket]\nparts = [\n{parts},\n]\n{K660}\n"


def suspect(text: str) -> list[str]:
    """The suspect_input messages of a mission (the loader's design notes)."""
    mission = parse_mission(text, "m.toml", REPO / "missions")
    return [w.message for w in mission.notes if w.code == "suspect_input"]


def test_the_base_rocket_is_not_suspect() -> None:
    assert suspect(_text()) == []


# -- fin span -----------------------------------------------------------------------------

def test_fins_typed_in_inches_are_suspect() -> None:
    # span = 2.36 (inches, 60 mm, typed as metres) on the 75 mm body: 31.5 diameters
    found = suspect(_text(fins=FINS.replace("span = 0.08", "span = 2.36")))
    assert len(found) == 1 and found[0].startswith("rocket.parts[2].span: fins span 2.360 m = 31.5 body diameters")


def test_a_large_but_real_fin_is_not_suspect() -> None:
    # 0.37 m = 4.93 diameters, just inside the 5-diameter bound
    assert MAX_SPAN_CALIBRES == 5.0
    assert suspect(_text(fins=FINS.replace("span = 0.08", "span = 0.37"))) == []


# -- rail ---------------------------------------------------------------------------------

def test_a_rail_in_feet_is_suspect() -> None:
    found = suspect(_text(top="[launch]\nrail_length = 96.0\n"))
    assert found == ["launch.rail_length: rail 96 m long, more than 30 m (feet typed as metres?)"]


def test_a_long_real_rail_is_not_suspect() -> None:
    assert suspect(_text(top=f"[launch]\nrail_length = {MAX_RAIL_M}\n")) == []


# -- diameters at joints ------------------------------------------------------------------

def test_a_57mm_nose_on_a_75mm_tube_is_suspect() -> None:
    found = suspect(_text(nose=NOSE.replace("diameter = 0.075", "diameter = 0.057")))
    assert len(found) == 1
    assert found[0].startswith("rocket.parts[0].diameter: the nose's 57.0 mm differs by 24% from the 75.0 mm of rocket.parts[1]")


def test_a_nose_within_5_percent_is_not_suspect() -> None:
    # 71.5 mm on 75 mm: 4.7 %
    assert suspect(_text(nose=NOSE.replace("diameter = 0.075", "diameter = 0.0715"))) == []


BOATTAIL = ('{ type = "transition", upstream_diameter = 0.075, downstream_diameter = 0.056, length = 0.05, mass = 0.01, '
            'position = 1.6 }')


def test_a_boattail_of_the_wrong_size_is_suspect() -> None:
    found = suspect(_text(extra=(BOATTAIL.replace("upstream_diameter = 0.075", "upstream_diameter = 0.098"),)))
    assert len(found) == 1 and found[0].startswith("rocket.parts[3].upstream_diameter: the transition's 98.0 mm differs by 31%")


def test_a_boattail_that_fits_or_is_drawn_over_the_tube_end_is_not_suspect() -> None:
    assert suspect(_text(extra=(BOATTAIL.replace("upstream_diameter = 0.075", "upstream_diameter = 0.074"),))) == []
    # the toolbox's convention (missions/clv2s1_*.toml): a boattail over the tube's last 35 mm
    over = BOATTAIL.replace("length = 0.05", "length = 0.035").replace("position = 1.6", "position = 1.565")
    assert suspect(_text(extra=(over,))) == []


def test_a_reducer_into_a_tube_of_another_size_is_suspect() -> None:
    # a 75 → 54 mm reducer at the aft end followed by a 60 mm tube: 10 % off
    reducer = BOATTAIL.replace("downstream_diameter = 0.056", "downstream_diameter = 0.054")
    tail = '{ type = "tube", length = 0.3, inner_diameter = 0.058, outer_diameter = 0.060, mass = 0.05, position = 1.65 }'
    found = suspect(_text(extra=(reducer, tail)))
    assert len(found) == 1 and found[0].startswith("rocket.parts[3].downstream_diameter: the transition's 54.0 mm differs by 10%")
    assert suspect(_text(extra=(reducer, tail.replace("0.058", "0.052").replace("0.060", "0.055")))) == []


def test_a_step_between_tubes_and_a_tail_cone_from_a_point_are_not_suspect() -> None:
    # two tubes of different sizes: a step, a real design (the build-up models it); a
    # transition growing from nothing (OpenRocket's "base-drag hack"): no scaling mistake
    tail = '{ type = "tube", length = 0.3, inner_diameter = 0.052, outer_diameter = 0.054, mass = 0.05, position = 1.6 }'
    hack = BOATTAIL.replace("upstream_diameter = 0.075", "upstream_diameter = 0.00003").replace("0.056", "0.075")
    assert suspect(_text(extra=(tail,))) == []
    assert suspect(_text(extra=(hack,))) == []


# -- gaps and overlaps --------------------------------------------------------------------

def test_a_12cm_gap_between_nose_and_tube_is_suspect() -> None:
    found = suspect(_text(tube=TUBE.replace("position = 0.4", "position = 0.52")))
    assert found == ["rocket.parts[1].position: 0.120 m gap between rocket.parts[0] (nose), which ends at 0.400 m, and "
                     "rocket.parts[1] (tube), which starts at 0.520 m (consecutive body parts should meet)"]


def test_an_overlap_is_suspect_and_a_millimetre_is_not() -> None:
    found = suspect(_text(tube=TUBE.replace("position = 0.4", "position = 0.35").replace("length = 1.2", "length = 1.25")))
    assert len(found) == 1 and found[0].startswith("rocket.parts[1].position: 0.050 m overlap")
    assert suspect(_text(tube=TUBE.replace("position = 0.4", "position = 0.401"))) == []


STAGED = """
[[stages]]
name = "upper"
motor = {{ name = "K660", position = 0.6 }}
parts = [
  {{ type = "nose", shape = "ogive", length = 0.4, diameter = 0.075, mass = 0.3, position = 0.0 }},
  {{ type = "tube", length = 0.8, inner_diameter = 0.072, outer_diameter = 0.075, mass = 0.5, position = 0.4 }},
  {{ type = "finset", count = 3, root_chord = 0.12, tip_chord = 0.06, sweep = 0.05, span = 0.07, thickness = 0.004, mass = 0.1, position = 1.08 }},
]
[[stages]]
name = "booster"
separation = {{ event = "burnout" }}
motor = {{ name = "K660", position = {booster_motor} }}
parts = [
  {{ type = "tube", length = 0.9, inner_diameter = 0.072, outer_diameter = 0.075, mass = 0.6, position = {booster} }},
  {{ type = "finset", count = 3, root_chord = 0.15, tip_chord = 0.07, sweep = 0.06, span = 0.09, thickness = 0.004, mass = 0.15, position = {fins} }},
]
"""


def _staged(booster: float) -> str:
    return STAGED.format(booster=booster, booster_motor=booster + 0.3, fins=booster + 0.75)


def test_a_gap_between_stages_is_suspect_and_touching_stages_are_not() -> None:
    assert suspect(_staged(1.2)) == []
    found = suspect(_staged(1.3))
    assert len(found) == 1 and found[0].startswith("stages[1].parts[0].position: 0.100 m gap between the stage above")


SIDE = """
[[stages]]
name = "core"
motors = [ { name = "Cesaroni K660", position = 1.028 } ]
parts = [
  { type = "nose", shape = "ogive", length = 0.4, diameter = 0.1, mass = 0.3, position = 0.0 },
  { type = "tube", length = 1.2, inner_diameter = 0.097, outer_diameter = 0.1, mass = 0.9, position = 0.4 },
  { type = "finset", count = 3, root_chord = 0.15, tip_chord = 0.07, sweep = 0.08, span = 0.09, thickness = 0.004, mass = 0.15, position = 1.45 },
]
[[stages]]
name = "boosters"
radial_position = 0.08
count = 2
separation = { event = "burnout", delay = 0.1 }
motors = [ { name = "Cesaroni K660", position = 1.028, count = 2, radial_position = 0.08 } ]
parts = [
  { type = "nose", shape = "conical", length = 0.15, diameter = 0.06, mass = 0.05, position = 0.88 },
  { type = "tube", length = 0.7, inner_diameter = 0.057, outer_diameter = 0.06, mass = 0.25, position = 1.03 },
  { type = "finset", count = 2, root_chord = 0.1, tip_chord = 0.05, sweep = 0.05, span = 0.05, thickness = 0.003, mass = 0.04, position = 1.63 },
]
"""


def test_side_boosters_are_bodies_of_their_own() -> None:
    # the boosters' nose starts inside the core's tube (0.88 m, on its own axis): not an
    # overlap with the core; a gap inside the booster's own body is still found, for a set
    # that separates and for pods that stay attached
    assert suspect(SIDE) == []
    assert suspect(SIDE.replace("separation = { event = \"burnout\", delay = 0.1 }\n", "")) == []
    gapped = SIDE.replace("mass = 0.25, position = 1.03", "mass = 0.25, position = 1.1")
    found = suspect(gapped)
    assert len(found) == 1 and found[0].startswith("stages[1].parts[1].position: 0.070 m gap between stages[1].parts[0]")


# -- densities ----------------------------------------------------------------------------

def test_grams_typed_as_kilograms_are_suspect() -> None:
    # a 30 g nose typed as 30 kg: 30 / 5.890e-4 = 50 930 kg/m³, above any material
    found = suspect(_text(nose=NOSE.replace("mass = 0.03", "mass = 30.0")))
    assert len(found) == 1 and found[0].startswith("rocket.parts[0].mass: 30 kg in the nose's 0.000589 m³ is 50,9")
    # fins of 16 kg: 16 / 1.056e-4 = 151 515 kg/m³
    found = suspect(_text(fins=FINS.replace("mass = 0.016", "mass = 16.0")))
    assert len(found) == 1 and found[0].startswith("rocket.parts[2].mass: 16 kg in the finset's 0.000106 m³ is 151,515 kg/m³")


def test_a_solid_lead_nose_is_not_suspect() -> None:
    # 10 kg in 5.890e-4 m³ = 16 980 kg/m³: solid lead (11 340) would not reach it, tungsten
    # (19 300) would; the bound is above the densest element
    assert 10.0 / 5.890e-4 < MAX_DENSITY
    assert suspect(_text(nose=NOSE.replace("mass = 0.03", "mass = 10.0"))) == []


def test_kilograms_typed_as_grams_are_suspect() -> None:
    # a 70 g tube typed as 0.00007 kg: 0.00007 / 2.790e-4 = 0.25 kg/m³, below any foam
    found = suspect(_text(tube=TUBE.replace("mass = 0.07", "mass = 0.00007")))
    assert len(found) == 1 and found[0].startswith("rocket.parts[1].mass: 7e-05 kg in the tube's 0.000279 m³ of material is 0.251")
    # a nose shell of 0.1 g: 0.0001 / 0.04733 = 2.1 g/m², far below paper's 80 g/m²
    found = suspect(_text(nose=NOSE.replace("mass = 0.03", "mass = 0.0001")))
    assert len(found) == 1 and found[0].startswith("rocket.parts[0].mass: 0.0001 kg over the nose's 0.0473 m² of surface is 2.11 g/m²")


def test_light_but_real_parts_are_not_suspect() -> None:
    # a foam-light tube: 0.002 / 2.790e-4 = 7.2 kg/m³; a 3 g nose shell: 63 g/m²; a part of
    # mass 0 (its mass carried by a point mass, as importers write) is not judged
    assert 0.002 / 2.790e-4 > MIN_DENSITY and 0.003 / 0.04733 > MIN_SHELL_AREAL_DENSITY
    assert suspect(_text(tube=TUBE.replace("mass = 0.07", "mass = 0.002"))) == []
    assert suspect(_text(nose=NOSE.replace("mass = 0.03", "mass = 0.003"))) == []
    assert suspect(_text(nose=NOSE.replace("mass = 0.03", "mass = 0.0"), extra=(
        '{ type = "point_mass", mass = 0.03, position = 0.27 }',))) == []


# -- tube fins and the centre of pressure -------------------------------------------------

TUBE_FINS = ('{ type = "tube_fins", count = 6, length = 0.1, outer_diameter = 0.05, inner_diameter = 0.048, mass = 0.03, '
             'position = 1.5 }')


def test_tube_fins_without_a_bore_are_suspect() -> None:
    found = suspect(_text(extra=(TUBE_FINS.replace("inner_diameter = 0.048", "inner_diameter = 0.0"),)))
    assert found == ["rocket.parts[3].inner_diameter: 0, so the tube fins are solid rods; give the tubes' inner diameter"]
    assert suspect(_text(extra=(TUBE_FINS,))) == []


def _configurations(text: str):
    from rocketsim.flight.fly import prepare

    return prepare(parse_mission(text, "m.toml", REPO / "missions")).configurations.values()


def test_a_cp_ahead_of_the_nose_tip_is_suspect() -> None:
    # no fins and a 75 → 40 mm boattail: Barrowman's nose CNα 2 at 0.2 m (the cone's 2L/3
    # is 0.267 m) and the boattail's 2((40/75)² − 1) = −1.43 at about 1.62 m give a
    # moment 2·0.27 − 1.43·1.62 < 0 on a net CNα of +0.57: the CP lies metres ahead of the tip
    tail = BOATTAIL.replace("downstream_diameter = 0.056", "downstream_diameter = 0.040")
    found = cp_warnings(_configurations(_text(fins="", extra=(tail,))))
    assert len(found) == 1 and found[0].code == "suspect_input"
    assert found[0].message.startswith("main: the centre of pressure (Mach 0, CNα 0.")
    assert cp_warnings(_configurations(_text(extra=(tail,)))) == []  # with its fins


def test_suspect_input_is_a_safety_code_shown_by_info_and_fly(tmp_path: Path) -> None:
    # fly --strict exits 5 on it (docs/safety.md) and writes it into summary.json's warnings;
    # info shows it
    from typer.testing import CliRunner

    from rocketsim.cli.main import app
    from rocketsim.flight.safety import SAFETY_CODES

    assert "suspect_input" in SAFETY_CODES
    mission = tmp_path / "m.toml"
    mission.write_text(_text(top="[launch]\nrail_length = 96.0\n"), encoding="utf-8")
    run = CliRunner().invoke(app, ["fly", str(mission), "-o", str(tmp_path / "out"), "--strict", "--quiet"])
    assert run.exit_code == 5, run.output
    summary = json.loads((tmp_path / "out" / "summary.json").read_text(encoding="utf-8"))
    assert {"code": "suspect_input", "message": "launch.rail_length: rail 96 m long, more than 30 m (feet typed as metres?)"} \
        in summary["warnings"]
    info = CliRunner().invoke(app, ["info", str(mission), "--json"])
    assert info.exit_code == 0
    assert any(w["code"] == "suspect_input" for w in json.loads(info.stdout)["warnings"])
