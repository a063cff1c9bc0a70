"""Absurd values and structured mutations of the real OpenRocket designs.

Any input must either import to valid TOML or give one clean :class:`InputError` per
problem naming the file and the element path; never a traceback. The
mutations act on the reference documents (``reference/openrocket/*.xml``, the real
designs with their data rows left out): numbers replaced by junk, negative, NaN or
1e300; elements deleted; axial methods and material types changed; documents truncated.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ork_docs import document, inner_tube, mount, nose, simple, tube
from rocketsim.errors import InputError
from rocketsim.importers.ork import parse_ork_bytes
from rocketsim.importers.ork_mission import build_mission
from rocketsim.mission.writer import mission_toml

REAL = ["simple_model_rocket", "dual_parachute_deployment", "two_stage_high_power_rocket", "parallel_booster_staging",
        "three_stage_low_power_rocket", "rasaero_01_one_stage", "base_drag_hack_short_wide", "tube_fin_rocket"]


def _import(text: str | bytes, name: str = "t.ork") -> str:
    data = text.encode() if isinstance(text, str) else text
    return mission_toml(build_mission(parse_ork_bytes(data, name)).plan)


def _problems(text: str) -> list[str]:
    with pytest.raises(InputError) as info:
        _import(text)
    assert all(p.source == "t.ork" for p in info.value.problems)
    return [str(p) for p in info.value.problems]


@pytest.mark.parametrize(("old", "new", "where", "message"), [
    ("<length>0.3</length>", "<length>1e300</length>", "rocket/stage[1]/bodytube[1]/length", "absurd value"),
    ("<length>0.3</length>", "<length>-0.3</length>", "rocket/stage[1]/bodytube[1]/length", "must be > 0"),
    ("<length>0.3</length>", "<length>NaN</length>", "rocket/stage[1]/bodytube[1]/length", "not a finite number"),
    ("<length>0.3</length>", "<length>abc</length>", "rocket/stage[1]/bodytube[1]/length", "not a number"),
    ("<radius>0.0125</radius>", "<radius>auto -1</radius>", "rocket/stage[1]/bodytube[1]/radius", "must be >= 0"),
    ('density="680.0"', 'density="inf"', "material/@density", "not a finite number"),
    ("<delay>5</delay>", "<delay>-2</delay>", "motor", "must be >= 0"),
    ("<shape>ogive</shape>", "<shape>banana</shape>", "rocket/stage[1]/nosecone[1]/shape", "unknown shape"),
    ('<axialoffset method="bottom">', '<axialoffset method="sideways">', "axialoffset", "unknown axial method"),
])
def test_absurd_values_name_the_element(old: str, new: str, where: str, message: str) -> None:
    text = simple()
    assert old in text
    lines = _problems(text.replace(old, new, 1))
    assert any(where in line and message in line for line in lines), lines


def test_all_problems_are_reported_together() -> None:
    text = simple().replace("<length>0.3</length>", "<length>-1</length>").replace("<length>0.1</length>", "<length>x</length>")
    assert len(_problems(text)) == 2


def test_unknown_components_are_skipped_with_a_warning() -> None:
    text = simple(children="<hovercraft><name>H</name><mass>1</mass></hovercraft>")
    plan = build_mission(parse_ork_bytes(text.encode(), "t.ork")).plan
    assert any("unknown OpenRocket component <hovercraft>" in w for w in plan.warnings)


def test_no_configuration_still_writes_valid_toml() -> None:
    text = document(nose(), tube(children=inner_tube(extra=mount())), configs="")
    out = _import(text)
    tomllib.loads(out)
    assert "no motor configuration" in out


_NUMBER = re.compile(r">(-?\d+(?:\.\d+)?(?:[eE]-?\d+)?)<")
_JUNK = ["-1", "abc", "NaN", "Infinity", "1e300", "", "0", "-0.0", "1e-300", "1,5", "auto", "auto x", "none", "true"]


def _mutations(text: str) -> st.SearchStrategy[str]:
    numbers = [m.span(1) for m in _NUMBER.finditer(text)]
    elements = [m.span() for m in re.finditer(r"<(\w+)>[^<]*</\1>", text)]

    @st.composite
    def mutate(draw: st.DrawFn) -> str:
        out = text
        for _ in range(draw(st.integers(1, 3))):
            kind = draw(st.sampled_from(["number", "number", "delete", "method", "material", "truncate"]))
            if kind == "number" and numbers:
                a, b = draw(st.sampled_from(numbers))
                if b <= len(out):
                    out = out[:a] + draw(st.sampled_from(_JUNK)) + out[b:]
            elif kind == "delete" and elements:
                a, b = draw(st.sampled_from(elements))
                if b <= len(out):
                    out = out[:a] + out[b:]
            elif kind == "method":
                out = out.replace('method="' + draw(st.sampled_from(["top", "bottom", "middle", "after"])) + '"',
                                  'method="' + draw(st.sampled_from(["absolute", "after", "wobble", ""])) + '"', 1)
            elif kind == "material":
                out = out.replace('type="bulk"', f'type="{draw(st.sampled_from(["surface", "line", "??"]))}"', 1)
            else:
                out = out[: draw(st.integers(0, len(out)))]
        return out

    return mutate()


@pytest.mark.parametrize("name", REAL)
def test_mutated_real_designs_import_or_fail_cleanly(ork_dir: Path, name: str) -> None:
    text = (ork_dir / f"{name}.xml").read_text(encoding="utf-8")

    @settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(_mutations(text))
    def run(mutated: str) -> None:
        try:
            out = _import(mutated, f"{name}.ork")
        except InputError as exc:
            assert exc.problems and all(p.source == f"{name}.ork" for p in exc.problems)
            return
        tomllib.loads(out)  # whatever imports is valid TOML

    run()


@pytest.mark.parametrize("name", ['He said "go"\nnow', "tab\there", "del\x7fchar", "ctrl\x01x", "# not a comment ]]", "42\" ø 火"])
def test_any_component_name_gives_valid_toml(name: str) -> None:
    # Names land in TOML strings and comments: quotes, newlines and the control characters
    # TOML forbids must not break either (XML 1.0 carries \x7f and, as &#1;-style references
    # in 1.1, the others; ElementTree hands them over as text).
    from xml.sax.saxutils import escape

    text = simple().replace("<name>Tube</name>", f"<name>{escape(name)}</name>")
    data = tomllib.loads(_import(text.replace("\x01", "")))
    assert any(p.get("name") == " ".join(name.replace("\x01", "").split()) for p in data["rocket"]["parts"])
