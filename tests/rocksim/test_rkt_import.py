"""Rocksim import against the shared real designs (reference/rocksim, SCHEMA.md).

Oracles: Rocksim's own stored values. Mass and CG: the sum of the parts' stored masses
(``CalcMass``, or ``KnownMass`` under ``UseKnownCG``) placed at their stored CGs, walked here
independently of the importer from SCHEMA §4's position rules; plus the stored stage CG of
BodyTubeChildrenTest (426.63 mm). CP: the stored rocket-level ``BarromanXN``.
"""

from __future__ import annotations

import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from rocketsim.aero.barrowman import barrowman
from rocketsim.errors import InputError
from rocketsim.importers.design import import_rocksim
from rocketsim.body.mass import airframe_mass_properties

GEOMETRY_FILES = [
    "BodyTubeChildrenTest.rkt", "FinsOnTransitions.rkt", "PodFins.rkt", "PodTest.rkt",
    "TubeFins1.rkt", "TubeFins2.rkt", "rocksimTestRocket2.rkt",
]

# Rocksim's stored Barrowman CP vs ours, to 1.5 mm (or 0.2 %): the comparable files agree to
# 1.3 mm (rocksimTestRocket2's stacks 0.5 mm, PodFins 566.4/567.7 mm, FinsOnTransitions
# 50.9/51.9 mm), so a
# 5 % band (44 mm on rocksimTestRocket2) would hide a misplaced fin set. Not comparable:
#  * PodTest: the four external pods carry nose cones and fins that Rocksim includes in its
#    CP (458 mm); rocketsim keeps pods as mass only, so our CP (346 mm) has only the main
#    nose and transition. Not comparable.
#  * TubeFins1/2: the only fins are a TubeFinSet, which Barrowman (and rocketsim) does not
#    model; only nose and boattail remain and the CP moves ahead of the nose. The two files
#    also store different CPs (429 / 329 mm) for the same geometry (README), so the stored
#    values are not a geometry oracle anyway.
CP_NOT_COMPARABLE = {"PodTest.rkt", "TubeFins1.rkt", "TubeFins2.rkt"}


def _f(elem: ET.Element, name: str, default: float = 0.0) -> float:
    child = elem.find(name)
    return float(child.text) if child is not None and child.text and child.text.strip() else default


def _stored_mass_cg(path: Path) -> tuple[float, float]:
    """Σ stored part masses (kg) and their CG (m), positions from SCHEMA §4.

    Same mass rules as the importer documents: UseKnownCG → KnownMass and KnownCG (an unset
    KnownCG of 0 keeps CalcCG); a MassObject's CG at its centre (its KnownCG repeats Xb).
    """
    design = ET.parse(path).getroot().find("DesignInformation/RocketDesign")
    items: list[tuple[float, float]] = []

    def own_len(e: ET.Element) -> float:
        return _f(e, "RootChord") if e.tag in ("FinSet", "CustomFinSet") else _f(e, "Len")

    def add(e: ET.Element, front: float) -> None:
        if _f(e, "UseKnownCG") == 1:
            m, cg = _f(e, "KnownMass"), _f(e, "KnownCG")
            cg = own_len(e) / 2 if e.tag == "MassObject" else (cg or _f(e, "CalcCG"))
        else:
            m, cg = _f(e, "CalcMass"), _f(e, "CalcCG")
        items.append((m, front + cg))

    def walk(e: ET.Element, front: float, length: float) -> None:
        for c in e.find("AttachedParts") if e.find("AttachedParts") is not None else []:
            mode, xb = int(_f(c, "LocationMode")), _f(c, "Xb")
            fr = {0: front + xb, 1: xb, 2: front + length - xb - own_len(c)}[mode]
            add(c, fr)
            walk(c, fr, own_len(c))

    x = 0.0
    count = int(_f(design, "StageCount", 1))
    for tag in ("Stage3Parts", "Stage2Parts", "Stage1Parts")[:count]:
        for c in design.find(tag):
            add(c, x)
            walk(c, x, _f(c, "Len"))
            x += _f(c, "Len")
    mass = sum(m for m, _ in items)
    return mass * 1e-3, sum(m * x for m, x in items) / mass * 1e-3


@pytest.fixture(scope="module")
def rocksim_dir(reference: Path) -> Path:
    return reference / "rocksim"


@pytest.mark.parametrize("name", GEOMETRY_FILES)
def test_imports_and_toml_parses(rocksim_dir: Path, name: str) -> None:
    result = import_rocksim(rocksim_dir / name)
    data = tomllib.loads(result.toml_text)
    assert data["mission"]["name"]
    assert data["atmosphere"]["source"] == "isa"
    assert name in result.toml_text.splitlines()[0]
    parts = data["rocket"]["parts"] if "rocket" in data else [p for s in data["stages"] for p in s["parts"]]
    assert len(parts) == sum(len(s.parts) for s in result.stages)
    for w in result.warnings:  # every warning is listed in the header
        assert " ".join(w.split())[:60] in result.toml_text


#: Parts the importer repairs, by file: (Rocksim's stored mass of the part in g, the share of it
#: kept). TubeFins1's tube fins are stored with ID 0, as solid rods of CalcMass 193.542 g; they
#: are imported as tubes with the 0.508 mm wall of their body tube (OD 28.575 → ID 27.559 mm),
#: keeping the wall's share 1 − (27.559/28.575)² of the solid's mass (test_tube_fins_repair.py).
#: The third value is the part's stored CG, m from the nose tip (aft tube front 311.201 mm +
#: Xb 174.625 + CalcCG 36.5125), where the mass taken away sat.
REPAIRED_MASS = {"TubeFins1.rkt": (193.542, 1.0 - (27.559 / 28.575) ** 2, 0.5223385)}


@pytest.mark.parametrize("name", GEOMETRY_FILES)
def test_mass_and_cg_match_rocksim(rocksim_dir: Path, name: str) -> None:
    result = import_rocksim(rocksim_dir / name)
    parts = [p for s in result.stages for p in s.parts]
    props = airframe_mass_properties(parts)
    mass, cg = _stored_mass_cg(rocksim_dir / name)
    if name in REPAIRED_MASS:
        stored, kept, x = REPAIRED_MASS[name]
        removed = stored * 1e-3 * (1.0 - kept)
        mass, cg = mass - removed, (mass * cg - removed * x) / (mass - removed)
        assert props.mass == pytest.approx(mass, rel=1e-4)  # the ID rounded to 1 µm above
        assert props.cg == pytest.approx(cg, rel=5e-4)
        return
    # Same stored masses at the same stored CGs: the sums agree to rounding (largest CG gap
    # 0.03 %, rocksimTestRocket2), so 1 % would be ~2 cm of slack on a 2 m stack.
    assert props.mass == pytest.approx(mass, rel=1e-6)
    assert props.cg == pytest.approx(cg, rel=5e-4)


def test_stage_cg_stored_by_rocksim(rocksim_dir: Path) -> None:
    # BodyTubeChildrenTest stores Stage3CG = 426.6301716552979 mm (UseKnownMass = 0, so it
    # is the computed CG, not an override); our airframe CG must be that value.
    result = import_rocksim(rocksim_dir / "BodyTubeChildrenTest.rkt")
    assert result.stages[0].overrides is None
    assert airframe_mass_properties(result.stages[0].parts).cg == pytest.approx(0.4266301716552979, rel=1e-4)


@pytest.mark.parametrize("name", [n for n in GEOMETRY_FILES if n not in CP_NOT_COMPARABLE])
def test_cp_matches_rocksim_barrowman(rocksim_dir: Path, name: str) -> None:
    text = ET.parse(rocksim_dir / name).getroot().findtext("DesignInformation/RocketDesign/BarromanXN")
    if not text:
        pytest.skip("no stored CP")
    stored = [float(v) * 1e-3 for v in text.split(",")[1:]]
    result = import_rocksim(rocksim_dir / name)
    for k in range(len(result.stages)):  # stacks: top alone, top two, all three
        stack = [p for s in result.stages[: k + 1] for p in s.parts]
        assert barrowman(stack).xcp == pytest.approx(stored[k], rel=2e-3, abs=1.5e-3)


def test_file_without_geometry_fails_cleanly(rocksim_dir: Path) -> None:
    with pytest.raises(InputError) as info:
        import_rocksim(rocksim_dir / "icl_The_Sporadic_Impulse.rkt")
    first = info.value.problems[0]
    assert first.source == "icl_The_Sporadic_Impulse.rkt"
    assert first.where == "RocketDesign/Stage3Parts/NoseCone[1]/Len"


def test_parts_map_onto_rocketsim_parts(rocksim_dir: Path) -> None:
    # Each Rocksim part becomes the rocketsim part of the same kind, with the file's
    # dimensions (mm → m) and Rocksim's stored mass: TubeFins1's TubeFinSet (TubeCount 6,
    # OD 28.575, ID 0, Len 73.025 mm, CalcMass 193.542 g); BodyTubeChildrenTest's streamer
    # (114.3 × 114.3 mm, Cd 0.138); rocksimTestRocket2's elliptical fins (root 92, semi-span
    # 46.9 mm) and its free-form fins (PointList "152.4,0|126.202,146.715|36.455,146.715|0,0|",
    # which runs from the trailing edge: read from the leading edge over the tip).
    # (its stored ID 0 is repaired to the body tube's wall: test_tube_fins_repair.py)
    tube_fins = next(p for s in import_rocksim(rocksim_dir / "TubeFins1.rkt").stages for p in s.parts if p.type == "tube_fins")
    assert (tube_fins.count, tube_fins.outer_diameter, tube_fins.length) == (6, pytest.approx(0.028575), pytest.approx(0.073025))
    assert tube_fins.inner_diameter == pytest.approx(0.028575 - (0.029972 - 0.028956))
    assert tube_fins.mass == pytest.approx(0.193542 * (1.0 - (tube_fins.inner_diameter / 0.028575) ** 2))
    streamer = next(p for p in import_rocksim(rocksim_dir / "BodyTubeChildrenTest.rkt").stages[0].parts if p.type == "streamer")
    assert (streamer.length, streamer.width, streamer.cd) == (pytest.approx(0.1143), pytest.approx(0.1143), 0.138)
    three = [p for s in import_rocksim(rocksim_dir / "rocksimTestRocket2.rkt").stages for p in s.parts if p.type == "finset"]
    elliptical = next(f for f in three if f.shape == "elliptical")
    assert (elliptical.root_chord, elliptical.span) == (pytest.approx(0.092), pytest.approx(0.0469))
    free = next(f for f in three if f.shape == "freeform")
    expected = [(0.0, 0.0), (0.036455, 0.146715), (0.126202, 0.146715), (0.1524, 0.0)]
    assert [pytest.approx(p, abs=1e-9) for p in expected] == list(free.points)
    pod_test = import_rocksim(rocksim_dir / "PodTest.rkt")
    # each of the four pods is named: 1 has no body, 3 sits inside 2, and 2 and 4 differ (no twin)
    assert sum("external pod" in w or "no twin" in w for w in pod_test.warnings) == 4
    # the launch lug sits in pod 2, a lone pod: kept as a point mass with its stored 2.796 g
    lug = [p for p in pod_test.stages[0].parts if p.name.startswith("Launch lug 1")]
    assert all(p.type == "point_mass" for p in lug) and sum(p.mass for p in lug) == pytest.approx(0.002796)


def test_transitions_are_transition_parts_with_their_shape(rocksim_dir: Path) -> None:
    # TubeFins1's "Rear Boattail": ShapeCode 1 (ogive), 29.97 → 18.69 mm (README); the
    # two conical transitions of FinsOnTransitions (25 → 50 and 50 → 25 mm, 75 mm long).
    boattail = next(p for p in import_rocksim(rocksim_dir / "TubeFins1.rkt").stages[0].parts if p.type == "transition")
    assert (boattail.shape, boattail.upstream_diameter, boattail.downstream_diameter) == (
        "ogive", pytest.approx(0.02997, abs=1e-5), pytest.approx(0.01869, abs=1e-5))
    fins = import_rocksim(rocksim_dir / "FinsOnTransitions.rkt").stages[0].parts
    cones = [p for p in fins if p.type == "transition"]
    assert [(c.shape, round(c.upstream_diameter, 4), round(c.downstream_diameter, 4), round(c.length, 4)) for c in cones] == [
        ("conical", 0.025, 0.05, 0.075), ("conical", 0.05, 0.025, 0.075)]


def test_three_stage_file_becomes_stages(rocksim_dir: Path) -> None:
    result = import_rocksim(rocksim_dir / "rocksimTestRocket2.rkt", motor="K660", motor_position=0.9664)
    data = tomllib.loads(result.toml_text)
    assert [s["name"] for s in data["stages"]] == ["upper", "middle", "booster"]
    assert data["stages"][2]["motors"] == [{"name": "K660", "position": 0.9664}]
    # the booster's transition starts where the upper two stages end: 88.9 + 200 + 360.68 mm
    transition = next(p for p in data["stages"][2]["parts"] if p["type"] == "transition")
    assert transition["position"] == pytest.approx(0.64958)
    # Rocksim stores no separation event: each lower stage separates at its burnout (warned)
    assert [s.get("separation") for s in data["stages"]] == [None, {"event": "time", "time": 1.0}, {"event": "burnout"}]
    assert any("no separation event" in w for w in result.warnings)


def test_motor_defaults_to_the_engine_block(rocksim_dir: Path) -> None:
    # TubeFins1: engine block in the mount, aft end 577.9 mm from the tip (LocationMode 2);
    # a C6 (70 mm) placed by the mount's EngineOverhang would reach forward of it, so it
    # sits against the block.
    result = import_rocksim(rocksim_dir / "TubeFins1.rkt", motor="C6")
    assert tomllib.loads(result.toml_text)["rocket"]["motors"] == [{"name": "C6", "position": pytest.approx(0.577901)}]
    assert any("engine block" in w for w in result.warnings)


def test_motor_without_a_mount_sits_at_the_aft_end(rocksim_dir: Path) -> None:
    # FinsOnTransitions has no motor mount: the motor's aft end goes to the rocket's
    # (2 × 75 mm of transitions), so an Estes A8 (70 mm) starts at 0.15 − 0.07 m.
    result = import_rocksim(rocksim_dir / "FinsOnTransitions.rkt", motor="Estes A8")
    assert tomllib.loads(result.toml_text)["rocket"]["motors"][0]["position"] == pytest.approx(0.15 - 0.07)
    assert any("no motor mount" in w for w in result.warnings)


def test_stored_launch_settings_are_carried_over(rocksim_dir: Path) -> None:
    # TubeFins1 stores a 914.4 mm (36 in) launch guide and a 0.174533 rad (10°) launch angle.
    launch = tomllib.loads(import_rocksim(rocksim_dir / "TubeFins1.rkt").toml_text)["launch"]
    assert (launch["rail_length"], launch["declination"]) == (pytest.approx(0.9144), pytest.approx(10.0, abs=1e-4))
