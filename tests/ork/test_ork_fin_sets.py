"""Several fin sets on one body section (through-the-wall fins beside contre-fins, plus
canards further up): the importers keep every set with its own position and shape, and
the build-up gives each set Barrowman's normal force with its own geometry and the
fin–fin interference of every fin beside it.

Hand check (Barrowman 1967, eq. 3-14/3-22 via Niskanen 2009 eqs. 3.35–3.40, subsonic,
Mach 0): one set of N fins on a body of diameter d (the reference diameter) has
(CNα)_N = 4N(s/d)² / (1 + √(1 + (2 l_m/(c_r + c_t))²)), l_m the mid-chord line's length,
times the fin–body interference K_T(B) = 1 + r/(s + r) and the multiple-fin factor of
N_tot, the fins of every set whose roots overlap (1.0 up to 4, 0.948 5, 0.913 6, 0.854 7,
0.81 8, 0.75 beyond: MIL-HDBK-762 p. 5-24 via Niskanen 2009). The sets' CNα add and
their CPs combine as the CNα-weighted mean (Barrowman's sum).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from rocketsim.aero.buildup import aero_tables
from rocketsim.importers.rkt import parse_rkt_bytes
from rocketsim.importers.design import import_openrocket
from rocketsim.mission.loader import parse_mission
from rocketsim.values.parts import FinSet

R = 0.05        # body radius, m (d = 0.1 m: the reference diameter)
BODY = 1.0      # body tube length, m, behind a 0.3 m nose: the tube ends at 1.3 m

#: (name, N, root, tip, sweep, span, front m from the nose tip); the contre-fins are a
#: free-form outline (0,0) (0.05,0.04) (0.12,0.04) (0.15,0): root 0.15, tip 0.07, sweep 0.05.
SETS = [
    ("ttw", 4, 0.20, 0.10, 0.10, 0.10, 1.10),
    ("contre", 8, 0.15, 0.07, 0.05, 0.04, 1.15),
    ("canards", 3, 0.06, 0.03, 0.03, 0.04, 0.45),
]
N_TOT = {"ttw": 12, "contre": 12, "canards": 3}
FACTOR = {12: 0.75, 3: 1.0}


def barrowman_cna(n: int, root: float, tip: float, sweep: float, span: float, parallel: int) -> float:
    """The module docstring's formula, per rad on the body's frontal area."""
    d = 2.0 * R
    mid = math.hypot(span, sweep + tip / 2.0 - root / 2.0)
    cna = 4.0 * n * (span / d) ** 2 / (1.0 + math.sqrt(1.0 + (2.0 * mid / (root + tip)) ** 2))
    return cna * (1.0 + R / (span + R)) * FACTOR[parallel]


def _ork() -> str:
    return f"""<?xml version="1.0" encoding="utf-8"?>
<openrocket version="1.6" creator="OpenRocket 15.03">
 <rocket><name>twelve fins</name><motorconfiguration configid="c1" default="true"/>
  <subcomponents><stage><name>Sustainer</name><subcomponents>
   <nosecone><name>Nose</name><finish>normal</finish><material type="bulk" density="1000">x</material>
    <length>0.3</length><thickness>0.002</thickness><shape>ogive</shape><shapeparameter>1.0</shapeparameter>
    <aftradius>{R}</aftradius></nosecone>
   <bodytube><name>Body</name><finish>normal</finish><material type="bulk" density="1000">x</material>
    <length>{BODY}</length><thickness>0.002</thickness><radius>auto</radius>
    <subcomponents>
     <trapezoidfinset><name>ttw</name><fincount>4</fincount><position type="bottom">0.0</position>
      <finish>normal</finish><material type="bulk" density="1000">x</material><thickness>0.004</thickness>
      <crosssection>rounded</crosssection><rootchord>0.2</rootchord><tipchord>0.1</tipchord>
      <sweeplength>0.1</sweeplength><height>0.1</height>
      <tabheight>0.045</tabheight><tablength>0.15</tablength><tabposition relativeto="front">0.02</tabposition></trapezoidfinset>
     <freeformfinset><name>contre</name><fincount>8</fincount><rotation>22.5</rotation><position type="bottom">0.0</position>
      <finish>normal</finish><material type="bulk" density="1000">x</material><thickness>0.003</thickness>
      <crosssection>rounded</crosssection>
      <finpoints><point x="0.0" y="0.0"/><point x="0.05" y="0.04"/><point x="0.12" y="0.04"/><point x="0.15" y="0.0"/></finpoints></freeformfinset>
     <trapezoidfinset><name>canards</name><fincount>3</fincount><position type="top">0.15</position>
      <finish>normal</finish><material type="bulk" density="1000">x</material><thickness>0.002</thickness>
      <crosssection>square</crosssection><rootchord>0.06</rootchord><tipchord>0.03</tipchord>
      <sweeplength>0.03</sweeplength><height>0.04</height></trapezoidfinset>
    </subcomponents></bodytube>
  </subcomponents></stage></subcomponents></rocket>
</openrocket>
"""


def _rkt() -> str:
    """The same body and fin sets as a Rocksim design (mm, g; ``Xb`` from the tube's front)."""
    def trap(name, n, root, tip, sweep, span, x, thick):
        return (f"<FinSet><Name>{name}</Name><FinCount>{n}</FinCount><RootChord>{root * 1e3:g}</RootChord>"
                f"<TipChord>{tip * 1e3:g}</TipChord><SweepDistance>{sweep * 1e3:g}</SweepDistance>"
                f"<SemiSpan>{span * 1e3:g}</SemiSpan><Thickness>{thick}</Thickness><Xb>{x * 1e3:g}</Xb>"
                "<LocationMode>0</LocationMode><CalcMass>10</CalcMass><CalcCG>50</CalcCG></FinSet>")
    contre = ("<CustomFinSet><Name>contre</Name><FinCount>8</FinCount><Thickness>3</Thickness><Xb>850</Xb>"
              "<LocationMode>0</LocationMode><PointList>0,0|50,40|120,40|150,0</PointList>"
              "<CalcMass>8</CalcMass><CalcCG>70</CalcCG></CustomFinSet>")
    fins = trap("ttw", 4, 0.2, 0.1, 0.1, 0.1, 0.8, 4) + contre + trap("canards", 3, 0.06, 0.03, 0.03, 0.04, 0.15, 2)
    return ("<RockSimDocument><FileVersion>4</FileVersion><DesignInformation><RocketDesign><Name>t</Name>"
            "<StageCount>1</StageCount><Stage3Parts>"
            "<NoseCone><Name>n</Name><Len>300</Len><BaseDia>100</BaseDia><ShapeCode>1</ShapeCode>"
            "<CalcMass>200</CalcMass><CalcCG>180</CalcCG></NoseCone>"
            f"<BodyTube><Name>b</Name><Len>1000</Len><OD>100</OD><ID>98</ID><CalcMass>300</CalcMass><CalcCG>500</CalcCG>"
            f"<AttachedParts>{fins}</AttachedParts></BodyTube>"
            "</Stage3Parts><Stage2Parts/><Stage1Parts/></RocketDesign></DesignInformation></RockSimDocument>")


def _ork_parts(tmp_path: Path) -> tuple:
    """The imported design's parts (a motor added: the design has none)."""
    path = tmp_path / "fins.ork"
    path.write_text(_ork())
    text = import_openrocket(path).toml_text
    text = text.replace("[rocket]\n", '[rocket]\nmotor = { name = "Cesaroni K660", position = 1.0 }\n', 1)
    return parse_mission(text, source="fins.toml", base_dir=tmp_path).stages[0].parts


def _ork_fins(tmp_path: Path) -> tuple[FinSet, ...]:
    return tuple(p for p in _ork_parts(tmp_path) if isinstance(p, FinSet))


def _check_sets(fins: tuple[FinSet, ...]) -> None:
    by_name = {f.name: f for f in fins}
    assert sorted(by_name) == sorted(s[0] for s in SETS)
    for name, n, root, tip, sweep, span, front in SETS:
        f = by_name[name]
        assert (f.count, f.position) == (n, pytest.approx(front, abs=1e-9)), name
        assert (f.root_chord, f.span) == (pytest.approx(root, abs=1e-9), pytest.approx(span, abs=1e-9)), name
    assert by_name["contre"].shape == "freeform"
    assert np.asarray(by_name["contre"].points, dtype=float).ravel().tolist() == pytest.approx(
        [0, 0, 0.05, 0.04, 0.12, 0.04, 0.15, 0])


def test_the_openrocket_importer_keeps_every_fin_set_with_its_own_place_and_shape(tmp_path) -> None:
    _check_sets(_ork_fins(tmp_path))


def test_the_rocksim_importer_keeps_every_fin_set_with_its_own_place_and_shape() -> None:
    design = parse_rkt_bytes(_rkt().encode(), "fins.rkt")
    _check_sets(tuple(p.part for p in design.stages[0].parts if isinstance(p.part, FinSet)))


def test_each_set_has_barrowmans_normal_force_and_the_sets_add(tmp_path) -> None:
    tables = aero_tables(_ork_parts(tmp_path))
    assert tables.mach[0] == 0.0
    comps = {c.name: c for c in tables.components if c.kind == "finset"}
    hand = {}
    for name, n, root, tip, sweep, span, _ in SETS:
        hand[name] = barrowman_cna(n, root, tip, sweep, span, N_TOT[name])
        assert float(comps[name].cna[0]) == pytest.approx(hand[name], rel=1e-6), name
    # the total is the body's plus every set's, and the CP their CNα-weighted mean
    others = [c for c in tables.components if c.kind != "finset"]
    assert float(tables.cna[0]) == pytest.approx(sum(float(c.cna[0]) for c in others) + sum(hand.values()), rel=1e-9)
    moment = sum(float(c.cna[0] * c.xcp[0]) for c in tables.components)
    assert float(tables.xcp[0]) == pytest.approx(moment / float(tables.cna[0]), rel=1e-9)


def test_sets_whose_roots_do_not_overlap_keep_their_own_fin_count() -> None:
    """The contre-fins moved 0.3 m forward no longer overlap the through-the-wall fins: each
    set takes its own N for the multiple-fin factor (8 fins: 0.81, 4 fins: 1.0)."""
    from rocketsim.aero.buildup import fin_aero

    ttw = FinSet(4, 0.2, 0.1, 0.1, 0.1, 0.004, 0.0, 1.1)
    contre = FinSet(8, 0.15, 0.07, 0.05, 0.04, 0.003, 0.0, 1.15)
    apart = FinSet(8, 0.15, 0.07, 0.05, 0.04, 0.003, 0.0, 0.85)
    assert fin_aero.parallel_fin_count(ttw, (ttw, contre)) == 12
    assert fin_aero.parallel_fin_count(contre, (ttw, contre)) == 12
    assert fin_aero.parallel_fin_count(ttw, (ttw, apart)) == 4
    assert fin_aero.parallel_fin_count(apart, (ttw, apart)) == 8
    assert fin_aero.fin_count_factor(8, 12) == pytest.approx(4 * 0.75)
    assert fin_aero.fin_count_factor(4, 12) == pytest.approx(2 * 0.75)
    assert fin_aero.fin_count_factor(8) == pytest.approx(4 * 0.81)
    assert np.isfinite(fin_aero.fin_count_factor(1, 12))
