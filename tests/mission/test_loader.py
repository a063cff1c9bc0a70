"""The mission loader on good input: shipped missions, CLV2s1/K660 facts, relative paths,
parachute roles, massless parts, and the quality of unknown-key suggestions."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from rocketsim.errors import InputError
from rocketsim.mission.loader import load_mission, parse_mission
from rocketsim.values import parts as p

REPO = Path(__file__).resolve().parents[2]
MISSIONS = sorted((REPO / "missions").glob("*.toml"))

NOSE = '{ type = "nose", shape = "conical", length = 0.4, diameter = 0.075, mass = 0.03, position = 0.0 }'
TUBE = '{ type = "tube", length = 1.2, inner_diameter = 0.073, outer_diameter = 0.075, mass = 0.07, position = 0.4 }'
FINS = ('{ type = "finset", count = 3, root_chord = 0.14, tip_chord = 0.08, sweep = 0.03, span = 0.08, '
        'thickness = 0.004, mass = 0.016, position = 1.46 }')


#: A mission without a motor is an input error (docs/commands.md, exit 2), so the default text carries one
#: (the K660, 0.572 m, flush with the tube's aft end at 1.6 m).
K660 = 'motor = { name = "K660", position = 1.028 }'


def mission_text(*extra_parts: str, motor: str = K660, rocket_extra: str = "", top: str = "") -> str:
    parts = ",\n".join("  " + q for q in (NOSE, TUBE, FINS, *extra_parts))
    return f'{top}\n[rocket]\nparts = [\n{parts},\n]\n{motor}\n{rocket_extra}\n'


def problems_of(text: str) -> list[str]:
    with pytest.raises(InputError) as info:
        parse_mission(text, "m.toml", Path("."))
    return [str(pr) for pr in info.value.problems]


# --- shipped missions ---------------------------------------------------------------------

def test_missions_ship():
    names = {m.name for m in MISSIONS}
    assert {"clv2s1_k660.toml", "clv2s1_l730.toml", "camdart.toml", "blackstreak.toml"} <= names


@pytest.mark.parametrize("path", MISSIONS, ids=[m.stem for m in MISSIONS])
def test_shipped_mission_loads(path):
    mission = load_mission(path)
    assert mission.stages
    for stage in mission.stages:
        assert stage.parts
    if path.stem in ("camdart", "blackstreak"):
        assert mission.is_staged and len(mission.stages) == 2 and mission.staging is not None
        assert mission.stages[-1].motors, "the booster carries a motor"


def test_clv2s1_k660_facts():
    m = load_mission(REPO / "missions" / "clv2s1_k660.toml")
    assert not m.is_staged and len(m.stages) == 1
    stage = m.stages[0]
    mount = stage.motors[0]
    assert mount.motor.code.upper().endswith("K660")
    assert mount.position == pytest.approx(1.548)
    assert mount.motor.length_m == pytest.approx(0.572)
    # Flush with the aft end: body = nose 0.47 + tube 1.65 = 2.120 m; the boattail ends there too.
    aft = max(q.position + q.length for q in stage.parts
              if isinstance(q, (p.Nose, p.Tube, p.ConeTransition)) and getattr(q, "surface", True))
    assert aft == pytest.approx(2.120)
    assert mount.position + mount.motor.length_m == pytest.approx(aft, abs=1e-9)
    chutes = [q for q in stage.parts if isinstance(q, p.Parachute)]
    assert [c.role for c in chutes] == ["drogue", "main"]
    assert chutes[0].cd_s == pytest.approx(0.6 * 0.1447)
    assert chutes[1].cd_s == pytest.approx(1.2 * 1.766)
    assert stage.recovery.main_altitude == pytest.approx(300.0)
    assert m.launch.rail_length == 6.0 and m.launch.declination == 2.0 and m.launch.bearing == 90.0
    assert m.atmosphere.source == "isa"


# --- relative paths -------------------------------------------------------------------------

ENG = """; a made-up motor for the loader test
Z321 54 400 0 0.5 1.0 Testworks
   0.1 300.0
   1.0 300.0
   1.2 0.0
"""

ATMOS_CSV = """altitude_m,wind_east_mps,wind_north_mps,wind_up_mps,density_kgm3,temperature_K
0,1.0,0.0,0.0,1.225,288.15
10000,5.0,0.0,0.0,0.4135,223.25
"""


def _launch_folder(tmp_path: Path) -> tuple[Path, Path]:
    folder = tmp_path / "launch"
    (folder / "engines").mkdir(parents=True)
    (folder / "air").mkdir()
    (folder / "engines" / "z321.eng").write_text(ENG)
    (folder / "air" / "today.csv").write_text(ATMOS_CSV)
    text = mission_text(motor='motor = { file = "engines/z321.eng", position = 1.2 }',
                        top='[atmosphere]\nsource = "table"\nfile = "air/today.csv"\n')
    path = folder / "mission.toml"
    path.write_text(text)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    return path, elsewhere


def test_relative_paths_resolve_against_the_mission_folder(tmp_path, monkeypatch):
    path, elsewhere = _launch_folder(tmp_path)
    monkeypatch.chdir(elsewhere)
    mission = load_mission(path)  # absolute path to the mission, cwd somewhere else
    assert mission.stages[0].motors[0].motor.code == "Z321"
    assert mission.stages[0].motors[0].motor.length_m == pytest.approx(0.4)
    assert mission.atmosphere.file.resolve() == (path.parent / "air" / "today.csv").resolve()
    assert mission.atmosphere.file.is_file()


def test_relative_mission_path_from_another_cwd(tmp_path, monkeypatch):
    path, _ = _launch_folder(tmp_path)
    monkeypatch.chdir(tmp_path)
    mission = load_mission(Path("launch") / "mission.toml")
    assert mission.stages[0].motors[0].motor.code == "Z321"
    assert mission.atmosphere.file.resolve() == (path.parent / "air" / "today.csv").resolve()


def test_relative_motor_file_not_found_beside_cwd(tmp_path, monkeypatch):
    """The same relative name existing in the cwd must not be used."""
    folder = tmp_path / "launch"
    folder.mkdir()
    (folder / "mission.toml").write_text(mission_text(motor='motor = { file = "z321.eng", position = 1.2 }'))
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    (cwd / "z321.eng").write_text(ENG)
    monkeypatch.chdir(cwd)
    with pytest.raises(InputError) as info:
        load_mission(folder / "mission.toml")
    assert [pr.where for pr in info.value.problems] == ["rocket.motor.file"]


def test_parse_mission_base_dir(tmp_path):
    (tmp_path / "z321.eng").write_text(ENG)
    m = parse_mission(mission_text(motor='motor = { file = "z321.eng", position = 1.2 }'), "x.toml", base_dir=tmp_path)
    assert m.stages[0].motors[0].motor.code == "Z321"


# --- parachute roles, massless parts ------------------------------------------------------------

CHUTE_A = '{ type = "parachute", cd = 0.8, area = 0.2, position = 0.4, name = "A" }'
CHUTE_B = '{ type = "parachute", cd_s = 1.5, position = 0.6, name = "B" }'


def _roles(text: str) -> dict[str, str]:
    m = parse_mission(text, "m.toml", Path("."))
    return {q.name: q.role for q in m.stages[0].parts if isinstance(q, p.Parachute)}


#: A drogue and a main need the main's height (a main_altitude of 0 is refused then).
MAIN_AT_200 = "[recovery]\nmain_altitude = 200.0\n"


def test_parachute_role_defaults():
    assert _roles(mission_text(CHUTE_A, CHUTE_B, top=MAIN_AT_200)) == {"A": "drogue", "B": "main"}
    assert _roles(mission_text(CHUTE_B, CHUTE_A, top=MAIN_AT_200)) == {"B": "drogue", "A": "main"}
    assert _roles(mission_text(CHUTE_A)) == {"A": "drogue"}
    # A stated role wins; the unroled chute takes the role that is left.
    stated_main = CHUTE_A.replace('"parachute",', '"parachute", role = "main",')
    assert _roles(mission_text(stated_main, CHUTE_B, top=MAIN_AT_200)) == {"A": "main", "B": "drogue"}


def test_drogue_and_main_with_main_altitude_zero_is_refused():
    """The toolbox's rule would never open such a main: an input error."""
    assert problems_of(mission_text(CHUTE_A, CHUTE_B)) == [
        "m.toml: recovery.main_altitude: is 0 m, so the main (parts[4]) would never open under the drogue: "
        "give the height above the pad at which it opens, or give the main a deploy event"]


def test_parachute_cd_s_and_default_lag():
    m = parse_mission(mission_text(CHUTE_A, CHUTE_B, top=MAIN_AT_200), "m.toml", Path("."))
    a, b = [q for q in m.stages[0].parts if isinstance(q, p.Parachute)]
    assert a.cd_s == pytest.approx(0.8 * 0.2) and b.cd_s == pytest.approx(1.5)
    assert a.lag == 0.0 and a.mass == 0.0


def test_part_with_mass_zero_is_accepted():
    m = parse_mission(mission_text('{ type = "point_mass", mass = 0.0, position = 0.9 }',
                                   '{ type = "cylinder", length = 0.1, diameter = 0.05, mass = 0, position = 1.0 }'),
                      "m.toml", Path("."))
    masses = [q.mass for q in m.stages[0].parts]
    assert masses.count(0.0) == 2


def test_mass_from_overrides_only():
    """All parts massless but overrides.mass given (docs/mission.md, ``rocket.overrides``): accepted."""
    text = mission_text(rocket_extra="overrides = { mass = 3.0, cg = 0.9 }").replace("mass = 0.03", "mass = 0.0") \
        .replace("mass = 0.07", "mass = 0.0").replace("mass = 0.016", "mass = 0.0")
    m = parse_mission(text, "m.toml", Path("."))
    assert m.stages[0].overrides.mass == 3.0


# --- unknown-key suggestions -------------------------------------------------------------------

def _suggestion(line: str) -> str | None:
    match = re.search(r"did you mean '([^']+)'\?", line)
    return match.group(1) if match else None


@pytest.mark.parametrize("typo, good", [
    ("span", "spann"), ("root_chord", "root_chrod"), ("thickness", "thicknes"), ("tip_chord", "tipchord"),
])
def test_fin_key_typos_suggest_the_fin_key(typo, good):
    lines = problems_of(mission_text().replace(f"{typo} =", f"{good} =", 1))
    unknown = [ln for ln in lines if f".{good}:" in ln]
    assert len(unknown) == 1
    assert unknown[0].startswith(f"m.toml: rocket.parts[2].{good}: unknown key (did you mean '{typo}'?); a finset part takes ")


def test_part_suggestions_come_from_that_part_type():
    """``diameter`` is a nose/cylinder key; on a tube it should point at a tube key."""
    lines = problems_of(mission_text().replace("inner_diameter = 0.073", "diameter = 0.073", 1))
    line = next(ln for ln in lines if "rocket.parts[1].diameter:" in ln)
    assert _suggestion(line) in ("inner_diameter", "outer_diameter")


def test_far_off_key_gets_no_suggestion():
    lines = problems_of(mission_text().replace("sweep = 0.03", "sweep = 0.03, colour = 3", 1))
    line = next(ln for ln in lines if "rocket.parts[2].colour:" in ln)
    assert line.startswith("m.toml: rocket.parts[2].colour: unknown key; a finset part takes ") and "did you mean" not in line


def test_unknown_part_type_suggests_finset_and_lists_types():
    lines = problems_of(mission_text().replace('"finset"', '"fins"'))
    assert len(lines) == 1
    assert lines[0].startswith("m.toml: rocket.parts[2]: unknown part type 'fins' (did you mean 'finset'?)")
    for kind in ("nose", "tube", "cylinder", "cone_transition", "point_mass", "parachute", "finset"):
        assert kind in lines[0]


def test_motor_near_miss_suggests_k660():
    lines = problems_of(mission_text(motor='motor = { name = "K66", position = 1.0 }'))
    assert len(lines) == 1 and lines[0].startswith("m.toml: rocket.motor.name: ")
    assert "K660" in lines[0]


@pytest.mark.parametrize("key", ["mass", "latitude", "position"])
def test_no_suggestion_is_the_rejected_key_itself(key):
    lines = problems_of(mission_text(top=f"[launch]\nrail_length = 3.0\n{key} = 1.0\n"))
    line = next(ln for ln in lines if f"launch.{key}:" in ln)
    assert _suggestion(line) != key, line


def test_bad_time_has_the_key_path_as_typed():
    lines = problems_of(mission_text(top='[atmosphere]\nsource = "isa"\ntime = "tomorrow"\n'))
    assert [ln.split(": ")[1] for ln in lines] == ["atmosphere.time"]


def test_table_atmosphere_needs_a_file():
    lines = problems_of(mission_text(top='[atmosphere]\nsource = "table"\n'))
    assert any(ln.startswith("m.toml: atmosphere.file: ") or ln.startswith("m.toml: atmosphere: ") for ln in lines)


@pytest.mark.parametrize("old, new, where", [
    ("count = 3", "count = true", "rocket.parts[2].count"),
    ("length = 1.2", 'length = "1.2"', "rocket.parts[1].length"),
    ('{ type = "tube",', '{ type = "tube", surface = "yes",', "rocket.parts[1].surface"),
])
def test_wrong_toml_types_are_rejected(old, new, where):
    lines = problems_of(mission_text().replace(old, new, 1))
    assert any(ln.startswith(f"m.toml: {where}: ") for ln in lines), lines


def test_mission_files_in_utf16_with_a_bom_load_and_latin1_is_one_line(tmp_path):
    text = (REPO / "missions" / "clv2s1_k660.toml").read_text()
    (tmp_path / "u16.toml").write_bytes(b"\xff\xfe" + text.encode("utf-16-le"))
    assert load_mission(tmp_path / "u16.toml").stages[0].motors[0].motor.code.endswith("K660")
    (tmp_path / "latin.toml").write_bytes((text + '\n# café\n').encode("latin-1"))
    with pytest.raises(InputError) as info:
        load_mission(tmp_path / "latin.toml")
    (problem,) = info.value.problems
    assert problem.source == "latin.toml" and problem.where.startswith("line ") and "UTF-8" in problem.message
