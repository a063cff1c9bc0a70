"""RockSim .rse reader: units, masses from the m points, safety, errors, fuzzing."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rocketsim.errors import InputError
from rocketsim.formats.rse import RSE_UNITS, parse_rse, read_rse


def _rse_files(reference: Path) -> list[Path]:
    return sorted((reference / "motors").glob("*.rse"))


def test_masses_and_sizes_match_the_file_attributes(reference: Path) -> None:
    files = _rse_files(reference)
    assert len(files) == 17  # 16 OpenRocket + the RocketPy example
    for path in files:
        engine = ET.parse(path).getroot().find("engine-list/engine")
        assert engine is not None
        (m,) = read_rse(path)
        g_to_kg = RSE_UNITS["initWt"]
        assert g_to_kg == 1e-3
        assert m.loaded_mass_kg == pytest.approx(float(engine.get("initWt")) / 1000), path.name
        assert m.propellant_mass_kg == pytest.approx(float(engine.get("propWt")) / 1000), path.name
        assert m.diameter_m == pytest.approx(float(engine.get("dia")) / 1000), path.name
        assert m.length_m == pytest.approx(float(engine.get("len")) / 1000), path.name
        assert m.code == engine.get("code") and m.manufacturer == engine.get("mfg")
        # total mass = dry + the file's m (propellant left, g) at every point
        dry = (float(engine.get("initWt")) - float(engine.get("propWt"))) / 1000
        m_points = [float(e.get("m")) / 1000 for e in engine.iter("eng-data")]
        np.testing.assert_allclose(m.mass_kg, dry + np.array(m_points), err_msg=path.name)
        assert m.mass_kg[0] == pytest.approx(m.loaded_mass_kg) and m.mass_kg[-1] == pytest.approx(dry, abs=1e-6)


def test_total_impulse_matches_itot_attribute(reference: Path) -> None:
    for path in _rse_files(reference):
        engine = ET.parse(path).getroot().find("engine-list/engine")
        (m,) = read_rse(path)
        assert m.total_impulse_ns == pytest.approx(float(engine.get("Itot")), rel=0.005), path.name


def test_h153_by_hand(reference: Path) -> None:
    # Cesaroni_H153.rse: initWt 303.9 g, propWt 143.9 g, dia 38 mm, len 186 mm; point 2 m=138.5 g
    (m,) = read_rse(reference / "motors" / "Cesaroni_H153.rse")
    assert (m.code, m.delays) == ("H153", "13")
    assert m.loaded_mass_kg == pytest.approx(0.3039) and m.dry_mass_kg == pytest.approx(0.160)
    assert m.mass_kg[1] == pytest.approx(0.160 + 0.1385)
    assert (m.time_s[1], m.thrust_n[1]) == (0.13, 149.36)


def test_repeated_t0_is_a_step(reference: Path) -> None:
    # L730.rse starts t=0 f=0, t=0 f=81.36: kept as a step, grid strictly increasing
    (m,) = read_rse(reference / "motors" / "Cesaroni_L730.rse")
    assert np.all(np.diff(m.time_s) > 0) and m.thrust_n[1] == 81.36 and m.time_s[1] < 1e-5


def _doc(engines: str) -> str:
    return f"<engine-database><engine-list>{engines}</engine-list></engine-database>"


ENGINE = ('<engine code="T10" mfg="Test" dia="29." len="124" initWt="100" propWt="40" delays="5">'
          '<data>{points}</data></engine>')


def test_impulse_rule_when_no_m_points() -> None:
    # triangle 0→100 N at 1 s → 0 at 2 s: half the impulse by 1 s, half the 40 g propellant left
    text = _doc(ENGINE.format(points='<eng-data t="0" f="0"/><eng-data t="1" f="100"/><eng-data t="2" f="0"/>'))
    (m,) = parse_rse(text, "t.rse")
    np.testing.assert_allclose(m.mass_kg, [0.1, 0.06 + 0.02, 0.06])


def test_implicit_start_and_several_engines() -> None:
    one = ENGINE.format(points='<eng-data t="0.5" f="10" m="30"/><eng-data t="1e0" f="0." m="0"/>')
    a, b = parse_rse(_doc(one + one.replace('code="T10"', 'code="T11"')), "two.rse")
    assert (a.code, b.code) == ("T10", "T11")
    np.testing.assert_allclose(a.time_s, [0.0, 0.5, 1.0])
    np.testing.assert_allclose(a.mass_kg, [0.1, 0.09, 0.06])


@pytest.mark.parametrize(
    ("text", "where", "fragment"),
    [
        ('<!DOCTYPE x [<!ENTITY a "b">]>' + _doc(""), "line 1", "DOCTYPE declarations are not allowed"),
        ('<?xml version="1.0"?>\n<!ENTITY a "b">', "line 2", "ENTITY declarations are not allowed"),
        ("<engine-database><engine-list>", "line 1, column 30", "invalid XML"),
        ("<motors/>", "", "root element must be <engine-database>"),
        (_doc(""), "", "no <engine> elements"),
        (_doc('<engine code="T10"/>'), "engine[1] 'T10'", "missing attribute 'dia'"),
        (_doc(ENGINE.format(points="").replace('dia="29."', 'dia="abc"')), "engine[1] 'T10'",
         "dia must be a number, got 'abc'"),
        (_doc(ENGINE.format(points="").replace('propWt="40"', 'propWt="400"')), "engine[1] 'T10'",
         "exceeds the total mass"),
        (_doc(ENGINE.format(points='<eng-data t="0" f="0"/><eng-data t="1" f="x"/>')),
         "engine[1] 'T10' eng-data[2]", "f must be a number, got 'x'"),
        (_doc(ENGINE.format(points='<eng-data t="0.5" f="5"/><eng-data t="0.2" f="0"/>')),
         "engine[1] 'T10' eng-data[2]", "times must increase"),
        (_doc(ENGINE.format(points='<eng-data t="0" f="5" m="40"/><eng-data t="1" f="0"/>')),
         "engine[1] 'T10'", "give it on all or none"),
        (_doc(ENGINE.format(points='<eng-data t="0" f="5" m="50"/><eng-data t="1" f="0" m="0"/>')),
         "engine[1] 'T10' eng-data[1]", "exceeds propWt"),
        (_doc(ENGINE.format(points='<eng-data t="0" f="5" m="10"/><eng-data t="1" f="0" m="20"/>')),
         "engine[1] 'T10' eng-data[2]", "must not increase"),
        (_doc(ENGINE.format(points='<eng-data t="1" f="0"/>')), "engine[1] 'T10' <data>", "at least 2 points"),
        (_doc(ENGINE.format(points="").replace("<data></data>", "")), "engine[1] 'T10'", "missing <data>"),
    ],
)
def test_malformed_input_names_file_and_element(text: str, where: str, fragment: str) -> None:
    with pytest.raises(InputError) as info:
        parse_rse(text, "bad.rse")
    assert any(p.source == "bad.rse" and p.where == where and fragment in p.message for p in info.value.problems), (
        [str(p) for p in info.value.problems])


def test_billion_laughs_is_refused_before_parsing() -> None:
    bomb = '<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;">]><lolz>&lol2;</lolz>'
    with pytest.raises(InputError, match="not allowed"):
        parse_rse(bomb, "bomb.rse")


def test_encoding_declaration_cannot_smuggle_a_doctype(tmp_path: Path) -> None:
    # the text is decoded by us (UTF-8/Latin-1) and handed to the parser as str
    path = tmp_path / "e.rse"
    path.write_bytes(b'<?xml version="1.0" encoding="utf-16"?>' + _doc("").encode())
    with pytest.raises(InputError, match="no <engine> elements"):
        read_rse(path)


def test_missing_file_is_an_input_error(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="nope.rse: cannot read"):
        read_rse(tmp_path / "nope.rse")


def _either_parses_or_input_error(text: str) -> None:
    try:
        motors = parse_rse(text, "fuzz.rse")
    except InputError as exc:
        assert exc.problems and all(p.source == "fuzz.rse" for p in exc.problems)
        return
    for m in motors:
        assert m.time_s[0] == 0.0 and np.all(np.diff(m.time_s) > 0) and np.all(np.isfinite(m.mass_kg))


FUZZ = settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


@FUZZ
@given(st.text(max_size=300))
def test_fuzz_random_text(text: str) -> None:
    _either_parses_or_input_error(text)


@FUZZ
@given(st.lists(st.sampled_from(["<engine-database>", "<engine-list>", "<engine ", "<data>", "<eng-data ", "/>",
                                 ">", "</data>", "</engine>", "</engine-list>", "</engine-database>", 't="1" ',
                                 'f="-2" ', 'm="3" ', 'dia="x" ', 'code="A" ', "<!DOCTYPE", "&amp;", "\x00"]),
                max_size=40).map("".join))
def test_fuzz_xml_fragments(text: str) -> None:
    _either_parses_or_input_error(text)


@FUZZ
@given(data=st.data())
def test_fuzz_mutated_reference_files(reference: Path, data: st.DataObject) -> None:
    text = data.draw(st.sampled_from(_rse_files(reference))).read_text(encoding="utf-8")
    for _ in range(data.draw(st.integers(1, 4))):
        i = data.draw(st.integers(0, len(text)))
        j = data.draw(st.integers(i, min(len(text), i + 8)))
        text = text[:i] + data.draw(st.text(alphabet='0123456789.-e"<>/= x', max_size=6)) + text[j:]
    _either_parses_or_input_error(text)
