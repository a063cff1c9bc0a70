"""Rocksim import: bad files fail with one clean InputError; fuzzed real files never crash;
the manual's three-file staged route; imported missions load with the mission loader."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rocketsim.errors import InputError
from rocketsim.importers.rkt import parse_rkt_bytes
from rocketsim.importers.design import import_rocksim

REAL = ["BodyTubeChildrenTest.rkt", "FinsOnTransitions.rkt", "PodTest.rkt", "TubeFins1.rkt", "rocksimTestRocket2.rkt"]


def _write(tmp_path: Path, name: str, text: str | bytes) -> Path:
    path = tmp_path / name
    path.write_bytes(text.encode() if isinstance(text, str) else text)
    return path


def _design(*parts: str) -> str:
    """A minimal single-stage Rocksim document around the given external part elements."""
    return ("<RockSimDocument><FileVersion>4</FileVersion><DesignInformation><RocketDesign>"
            "<Name>t</Name><StageCount>1</StageCount><Stage3Parts>" + "".join(parts) +
            "</Stage3Parts><Stage2Parts/><Stage1Parts/></RocketDesign></DesignInformation></RockSimDocument>")


NOSE = ("<NoseCone><Name>n</Name><Len>300</Len><BaseDia>100</BaseDia><ShapeCode>1</ShapeCode>"
        "<CalcMass>200</CalcMass><CalcCG>180</CalcCG></NoseCone>")


def _tube(length: float, mass: float, extra: str = "") -> str:
    return (f"<BodyTube><Name>t{length:g}</Name><Len>{length}</Len><OD>100</OD><ID>98</ID>"
            f"<CalcMass>{mass}</CalcMass><CalcCG>{length / 2}</CalcCG><AttachedParts>{extra}</AttachedParts></BodyTube>")


@pytest.mark.parametrize(
    ("text", "where", "message"),
    [
        ("<RockSimDocument><DesignInformation>", "line 1", "broken XML"),
        ('<!DOCTYPE x [<!ENTITY e "boom">]><RockSimDocument/>', "", "DOCTYPE"),
        ("<Other/>", "Other", "not a Rocksim design"),
        (_design(NOSE.replace("<Len>300</Len>", "<Len>abc</Len>")), "RocketDesign/Stage3Parts/NoseCone[1]/Len", "not a number"),
        (_design(NOSE.replace("<Len>300</Len>", "<Len>-3</Len>")), "RocketDesign/Stage3Parts/NoseCone[1]/Len", "must be >= 0"),
        (_design(NOSE, _tube(200, 10).replace("<ID>98</ID>", "<ID>120</ID>")), "RocketDesign/Stage3Parts/BodyTube[1]/ID", "must be < OD"),
        (_design(), "RocketDesign/Stage3Parts", "empty"),
        ('<?xml version="1.0" encoding="bogus"?>' + _design(NOSE), "", "unknown encoding"),
    ],
)
def test_bad_files_give_one_clean_error(tmp_path: Path, text: str, where: str, message: str) -> None:
    with pytest.raises(InputError) as info:
        import_rocksim(_write(tmp_path, "bad.rkt", text))
    problem = info.value.problems[0]
    assert problem.source == "bad.rkt"
    assert problem.where.startswith(where)
    assert message in problem.message


def test_three_file_route(tmp_path: Path) -> None:
    # upper: nose 300 + tube 200 mm; booster: tube 400 mm with a fin set; combined: all three.
    fins = ("<FinSet><Name>f</Name><Xb>300</Xb><FinCount>3</FinCount><RootChord>100</RootChord><TipChord>50</TipChord>"
            "<SemiSpan>80</SemiSpan><SweepDistance>40</SweepDistance><Thickness>3</Thickness>"
            "<CalcMass>30</CalcMass><CalcCG>47.62</CalcCG></FinSet>")
    chute = "<Parachute><Name>c</Name><Xb>20</Xb><Dia>600</Dia><DragCoefficient>0.8</DragCoefficient><CalcMass>0</CalcMass></Parachute>"
    upper = _write(tmp_path, "upper.rkt", _design(NOSE, _tube(200, 50, chute)))
    booster = _write(tmp_path, "booster.rkt", _design(_tube(400, 80, fins)))
    combined = _write(tmp_path, "combined.rkt", _design(NOSE, _tube(200, 50), _tube(400, 80, fins)))
    result = import_rocksim([], "K660", 0.6, combined=combined, booster=booster, upper=upper)
    data = tomllib.loads(result.toml_text)
    upper_parts, booster_parts = data["stages"][0]["parts"], data["stages"][1]["parts"]
    assert [s["name"] for s in data["stages"]] == ["upper", "booster"]
    assert booster_parts[0]["position"] == pytest.approx(0.5)  # 900 - 400 mm behind the tip
    assert next(p for p in booster_parts if p["type"] == "finset")["position"] == pytest.approx(0.8)
    assert next(p for p in upper_parts if p["type"] == "parachute")["role"] == "drogue"
    assert data["stages"][1]["motors"] == [{"name": "K660", "position": 0.6}]
    assert any("stand-in cylinder" in w for w in result.warnings)
    same = import_rocksim([combined, booster, upper], "K660", 0.6)  # positional order: combined, booster, upper
    assert same.toml_text == result.toml_text


def _mutations(data: bytes) -> st.SearchStrategy[bytes]:
    text = data.decode()
    numbers = st.sampled_from(["-1", "abc", "nan", "inf", "1e400", "", "0", "-0.5", "1e-30", "12,5"])

    @st.composite
    def mutate(draw: st.DrawFn) -> bytes:
        out = text
        for _ in range(draw(st.integers(1, 4))):
            kind = draw(st.sampled_from(["number", "delete", "truncate"]))
            if kind == "truncate":
                out = out[: draw(st.integers(0, len(out)))]
                continue
            tags = [t for t in ("Len", "OD", "ID", "BaseDia", "Xb", "LocationMode", "RootChord", "SemiSpan", "FinCount",
                                "Dia", "CalcMass", "KnownMass", "UseKnownCG", "PointList", "Thickness", "ShapeCode",
                                "StageCount", "Width", "DragCoefficient") if f"<{t}>" in out]
            if not tags:
                continue
            tag = draw(st.sampled_from(tags))
            start = out.find(f"<{tag}>", draw(st.integers(0, max(len(out) - 1, 0))) % max(len(out), 1))
            if start < 0:
                start = out.find(f"<{tag}>")
            end = out.find(f"</{tag}>", start)
            if end < 0:
                continue
            replacement = "" if kind == "delete" else f"<{tag}>{draw(numbers)}"
            out = out[:start] + replacement + out[end + (len(tag) + 3 if kind == "delete" else 0):]
        return out.encode()

    return mutate()


@pytest.mark.parametrize("name", REAL)
def test_fuzzed_real_files_fail_cleanly_or_import(reference: Path, tmp_path: Path, name: str) -> None:
    data = (reference / "rocksim" / name).read_bytes()

    @settings(max_examples=100 // len(REAL) + 1, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(_mutations(data))
    def run(mutated: bytes) -> None:
        path = _write(tmp_path, name, mutated)
        try:
            assert parse_rkt_bytes(mutated, name).stages
            result = import_rocksim(path)
        except InputError as exc:
            assert exc.problems and all(p.source in (name, "rocketsim import") for p in exc.problems)
            return
        tomllib.loads(result.toml_text)  # whatever imports writes valid TOML

    run()


#: Every Rocksim design with geometry and a motor that fits it (mount diameter, length
#: up to its engine block; FinsOnTransitions, PodFins and PodTest have no mount: the motor
#: goes flush with the aft end). The stored simulation of TubeFins1/2 flew a C6.
MOTORS = {"BodyTubeChildrenTest.rkt": "AeroTech F20", "FinsOnTransitions.rkt": "Estes A8", "PodFins.rkt": "Estes C6",
          "PodTest.rkt": "AeroTech G80T", "TubeFins1.rkt": "Estes C6", "TubeFins2.rkt": "Estes C6",
          "rocksimTestRocket2.rkt": "Estes D12"}


@pytest.mark.parametrize("name", sorted(MOTORS))
def test_imported_mission_loads_unchanged(reference: Path, tmp_path: Path, name: str) -> None:
    from rocketsim.mission.loader import load_mission

    result = import_rocksim(reference / "rocksim" / name, MOTORS[name])
    mission = load_mission(_write(tmp_path, "mission.toml", result.toml_text))
    assert [len(s.parts) for s in mission.stages] == [len(s.parts) for s in result.stages]
    assert len(mission.stages[-1].motors) == 1


def test_imported_staged_mission_loads(reference: Path, tmp_path: Path) -> None:
    from rocketsim.mission.loader import load_mission

    source = reference / "rocksim" / "rocksimTestRocket2.rkt"
    result = import_rocksim(source, "Estes D12")  # the booster's mount is 24 mm
    mission = load_mission(_write(tmp_path, "mission.toml", result.toml_text))
    assert [s.name for s in mission.stages] == ["upper", "middle", "booster"]
    assert mission.stages[-1].motors[0].motor.code == "D12"
    # the middle stage has no motor: a placeholder separation time (warned); the booster's at its burnout
    assert [s.separation.event for s in mission.stages[1:]] == ["time", "burnout"]
    assert any("PLACEHOLDER time" in w for w in result.warnings)


def test_computed_fields_that_do_not_parse_are_ignored(tmp_path: Path) -> None:
    # Rocksim writes CalcCG as "nan." on some parts: its own result, not an
    # input, so it is ignored with a warning; the part's CG falls back to its middle.
    text = _design(NOSE, _tube(200, 50)).replace("<CalcCG>100.0</CalcCG>", "<CalcCG>nan.</CalcCG>")
    assert "nan." in text
    design = parse_rkt_bytes(text.encode(), "n.rkt")
    tube = next(p.part for p in design.stages[0].parts if p.rocksim_name == "t200")
    assert (tube.mass, tube.position) == (pytest.approx(0.05), pytest.approx(0.3))
    assert any("CalcCG" in w and "nan." in w for w in design.warnings)
    mass_nan = parse_rkt_bytes(_design(NOSE, _tube(200, 50)).replace("<CalcMass>50</CalcMass>", "<CalcMass>nan.</CalcMass>").encode(), "m.rkt")
    assert any("CalcMass" in w for w in mass_nan.warnings)


def test_fins_in_a_sub_assembly_lie_on_the_body(tmp_path: Path) -> None:
    # A stage list holding a SubAssembly of external parts (a tube with fins, then a
    # boattail): they stack after the nose as if listed directly, and the fins lie on the
    # tube, so the loader accepts them (fins must lie on the body).
    from rocketsim.mission.loader import load_mission

    fins = ("<FinSet><Name>f</Name><Xb>0</Xb><LocationMode>2</LocationMode><FinCount>3</FinCount><RootChord>100</RootChord>"
            "<TipChord>50</TipChord><SemiSpan>80</SemiSpan><SweepDistance>40</SweepDistance><Thickness>3</Thickness>"
            "<CalcMass>30</CalcMass><CalcCG>47.62</CalcCG></FinSet>")
    tail = ("<Transition><Name>tail</Name><Len>60</Len><FrontDia>100</FrontDia><RearDia>70</RearDia><ShapeCode>1</ShapeCode>"
            "<CalcMass>15</CalcMass><CalcCG>25</CalcCG></Transition>")
    sub = f"<SubAssembly><Name>aft section</Name><AttachedParts>{_tube(400, 80, fins)}{tail}</AttachedParts></SubAssembly>"
    result = import_rocksim(_write(tmp_path, "s.rkt", _design(NOSE, sub)), "K660")
    data = tomllib.loads(result.toml_text)
    finset = next(p for p in data["rocket"]["parts"] if p["type"] == "finset")
    assert finset["position"] == pytest.approx(0.3 + 0.4 - 0.1)  # LocationMode 2: aft end on the tube's aft end
    transition = next(p for p in data["rocket"]["parts"] if p["type"] == "transition")
    assert (transition["position"], transition["shape"]) == (pytest.approx(0.7), "ogive")
    mission = load_mission(_write(tmp_path, "m.toml", result.toml_text))
    assert mission.stages[0].parts


def _chute(name: str, xb: float, serial: int) -> str:
    return (f"<Parachute><Name>{name}</Name><Xb>{xb}</Xb><Dia>600</Dia><DragCoefficient>0.8</DragCoefficient>"
            f"<CalcMass>20</CalcMass><SerialNo>{serial}</SerialNo></Parachute>")


def _with_events(text: str, altitudes: dict[int, float]) -> str:
    events = "".join(f"<SimulationEvent><PartSerialNo>{s}</PartSerialNo><DeployAltitude>{a}</DeployAltitude></SimulationEvent>"
                     for s, a in altitudes.items())
    return text.replace("</RocketDesign>", f"<SimulationEventList>{events}</SimulationEventList></RocketDesign>")


@pytest.mark.parametrize(
    ("booster_serials", "upper_serials"),
    [((5, 6), (1, 2)),   # distinct serials: the booster's altitude is only in the booster file
     ((1, 2), (1, 2))],  # overlapping serials: the upper's altitude must not be taken
)
def test_three_file_route_each_stage_keeps_its_deploy_altitude(
    tmp_path: Path, booster_serials: tuple[int, int], upper_serials: tuple[int, int]
) -> None:
    upper_chutes = _chute("ud", 20, upper_serials[0]) + _chute("um", 150, upper_serials[1])
    booster_chutes = _chute("bd", 20, booster_serials[0]) + _chute("bm", 300, booster_serials[1])
    upper = _write(tmp_path, "upper.rkt", _with_events(_design(NOSE, _tube(200, 50, upper_chutes)), {upper_serials[1]: 400}))
    booster = _write(tmp_path, "booster.rkt", _with_events(_design(_tube(400, 80, booster_chutes)), {booster_serials[1]: 250}))
    combined = _write(tmp_path, "combined.rkt", _design(NOSE, _tube(200, 50), _tube(400, 80)))
    result = import_rocksim([], "K660", 0.6, combined=combined, booster=booster, upper=upper)
    data = tomllib.loads(result.toml_text)
    altitudes = [s["recovery"]["main_altitude"] for s in data["stages"]]
    assert altitudes == [pytest.approx(400.0), pytest.approx(250.0)]
    assert [s.recovery.main_altitude for s in result.stages] == [pytest.approx(400.0), pytest.approx(250.0)]
    assert not any("no deploy altitude" in w for w in result.warnings)


@pytest.mark.parametrize("stored", ["0", "-2"])
@pytest.mark.parametrize(
    ("element", "field", "one"),
    [
        # Dia 600 mm, Cd 0.8: cd_s = 0.8·π/4·0.6² for one canopy
        ("<Parachute><Name>pc</Name><Xb>20</Xb><Dia>600</Dia><DragCoefficient>0.8</DragCoefficient>"
         "<CalcMass>20</CalcMass><ChuteCount>{n}</ChuteCount></Parachute>", "ChuteCount", 0.8 * 3.141592653589793 / 4 * 0.36),
        # Len 1000 mm, Width 50 mm, Cd 0.5: cd_s = 0.5·1.0·0.05 for one streamer
        ("<Streamer><Name>pc</Name><Xb>20</Xb><Len>1000</Len><Width>50</Width><DragCoefficient>0.5</DragCoefficient>"
         "<CalcMass>20</CalcMass><StreamerCount>{n}</StreamerCount></Streamer>", "StreamerCount", 0.5 * 1.0 * 0.05),
    ],
)
def test_recovery_count_below_one_is_read_as_one_with_a_warning(element: str, field: str, one: float, stored: str) -> None:
    design = parse_rkt_bytes(_design(NOSE, _tube(200, 50, element.format(n=stored))).encode(), "c.rkt")
    chute = next(p.part for p in design.stages[0].parts if p.rocksim_name == "pc")
    assert chute.cd_s == pytest.approx(one)
    assert any(field in w and "'pc'" in w and f"{field} {stored}" in w for w in design.warnings)


def test_rocksim_in_other_encodings_and_containers_imports(reference: Path, tmp_path: Path) -> None:
    # The same design as UTF-16 (with its mark and a declaration), and zipped as OpenRocket
    # packs designs (first entry *.rkt): the same parts come out (content, not the file
    # name or encoding, decides how a design is read).
    import codecs
    import zipfile

    from rocketsim.importers.design import import_design

    source = reference / "rocksim" / "TubeFins1.rkt"
    plain = import_design(source, motor="Estes C6")
    text = source.read_text(encoding="utf-8")
    utf16 = _write(tmp_path, "u16.rkt", codecs.BOM_UTF16_LE + ('<?xml version="1.0" encoding="UTF-16"?>' + text).encode("utf-16-le"))
    zipped = tmp_path / "z.ork"
    with zipfile.ZipFile(zipped, "w") as z:
        z.writestr("design.rkt", text)
    for path in (utf16, zipped):
        other = import_design(path, motor="Estes C6")
        assert [type(p).__name__ for s in other.stages for p in s.parts] == [type(p).__name__ for s in plain.stages for p in s.parts]
        assert [p.mass for s in other.stages for p in s.parts] == [p.mass for s in plain.stages for p in s.parts]
