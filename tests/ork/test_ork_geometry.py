"""OpenRocket placement, radii, shapes and masses, each against a hand calculation.

Positions follow SCHEMA.md §5.1 (front-to-front ``top``, middle-to-middle ``middle``,
aft-to-aft ``bottom``, ``absolute`` from the nose tip, ``after`` stacked); masses are
density × volume of each component's geometry (Niskanen 2009, techdoc "Mass and moment of
inertia calculations"); profiles are the techdoc appendix formulas, checked here against
the textbook forms (tangent ogive of radius ρ = (R² + L²)/2R; von Kármán at half length).
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

from ork_docs import document, inner_tube, material, mount, nose, tube
from rocketsim.importers.ork import parse_ork_bytes
from rocketsim.importers.ork_mass import mass_items
from rocketsim.importers.ork_mission import build_mission
from rocketsim.importers.ork_shapes import Profile, section_volume, shape_radius
from rocketsim.importers.ork_tree import Values, file_version
from rocketsim.mission.writer import mission_toml


def _parts(text: str) -> list[dict]:
    plan = build_mission(parse_ork_bytes(text.encode(), "t.ork")).plan
    data = tomllib.loads(mission_toml(plan))
    return data["rocket"]["parts"] if "rocket" in data else [p for s in data["stages"] for p in s["parts"]]


def _named(parts: list[dict], name: str, kind: str | None = None) -> dict:
    return next(p for p in parts if p.get("name") == name and (kind is None or p["type"] == kind))


def test_simple_model_rocket_positions_by_hand(ork_dir: Path) -> None:
    # Nose 0.1 m, then the 0.3 m body tube at 0.1 (after). In the tube (front 0.1, L 0.3):
    # fins "bottom 0.0", root 0.0508 → 0.1 + 0.3 − 0.0508; lug "middle 0.0", L 0.035 →
    # 0.1 + (0.3 − 0.035)/2; inner tube "bottom 0.005", L 0.075 → 0.1 + 0.3 − 0.075 + 0.005;
    # its engine block "top 0.002" → 0.33 + 0.002; parachute "top 0.032", packed 0.042 →
    # its CG at 0.1 + 0.032 + 0.021 (a parachute sits where its mass is).
    parts = _parts((ork_dir / "simple_model_rocket.xml").read_text())
    assert _named(parts, "Body tube")["position"] == pytest.approx(0.1)
    assert _named(parts, "Trapezoidal fin set")["position"] == pytest.approx(0.1 + 0.3 - 0.0508)
    assert _named(parts, "Launch lug")["position"] == pytest.approx(0.1 + (0.3 - 0.035) / 2)
    assert _named(parts, "Inner Tube")["position"] == pytest.approx(0.1 + 0.3 - 0.075 + 0.005)
    assert _named(parts, "Engine block")["position"] == pytest.approx(0.332)
    assert _named(parts, "Parachute")["position"] == pytest.approx(0.1 + 0.032 + 0.021)


def test_axial_methods(tmp_path: Path) -> None:
    # Tube front 0.1 (after a 0.1 m nose), length 0.5; children of length 0.1.
    def child(method: str, offset: float, name: str) -> str:
        return (f'<masscomponent><name>{name}</name><axialoffset method="{method}">{offset}</axialoffset>'
                f"<packedlength>0.1</packedlength><mass>0.01</mass></masscomponent>")
    kids = child("top", 0.05, "t") + child("middle", 0.02, "m") + child("bottom", -0.01, "b") + child("absolute", 0.2, "a")
    parts = _parts(document(nose(), tube(0.5, children=kids), tube(0.2, name="Second")))
    cg = {p["name"]: p["position"] for p in parts if p["type"] == "point_mass"}  # a mass object's CG: its middle
    assert cg["t"] == pytest.approx(0.1 + 0.05 + 0.05)
    assert cg["m"] == pytest.approx(0.1 + 0.02 + (0.5 - 0.1) / 2 + 0.05)
    assert cg["b"] == pytest.approx(0.1 + 0.5 - 0.1 - 0.01 + 0.05)
    assert cg["a"] == pytest.approx(0.2 + 0.05)
    assert _named(parts, "Second")["position"] == pytest.approx(0.6)  # stacked after the 0.5 m tube


def test_versions_compare_as_integers() -> None:
    import xml.etree.ElementTree as ET

    v = Values("t.ork")
    assert file_version(ET.fromstring('<openrocket version="1.10"/>'), v) == 110
    assert file_version(ET.fromstring('<openrocket version="1.9"/>'), v) == 109 < 110
    assert not v.warnings
    assert file_version(ET.fromstring('<openrocket version="2.0"/>'), v) == 200
    assert any("outside 1.0–1.11" in w for w in v.warnings)


def test_automatic_radius_comes_from_the_neighbours(ork_dir: Path) -> None:
    # dual_parachute_deployment stores its payload tube's radius as "auto 0.025", a stale
    # value: OpenRocket recomputes it from the next section with a fixed radius (0.028321,
    # README "radius 0.028321"), through an automatic switch band. Plain "auto" (old files)
    # likewise: here the nose's base takes the tube's 15 mm.
    parts = _parts((ork_dir / "dual_parachute_deployment.xml").read_text())
    tubes = [p for p in parts if p["type"] == "tube" and p["surface"]]
    assert all(t["outer_diameter"] == pytest.approx(2 * 0.028321) for t in tubes)
    assert _named(parts, "Nose cone", "nose")["diameter"] == pytest.approx(2 * 0.028321)
    plain = _parts(document(nose(radius="auto"), tube(radius="0.015")))
    assert _named(plain, "Nose", "nose")["diameter"] == pytest.approx(0.03)


def test_shapes_against_the_textbook_profiles() -> None:
    R, L = 0.05, 0.3
    x = np.linspace(0.0, L, 7)
    rho = (R * R + L * L) / (2 * R)  # tangent ogive: circle through the tip, tangent at the base
    assert shape_radius("ogive", x, R, L, 1.0) == pytest.approx(np.sqrt(rho**2 - (L - x) ** 2) + R - rho, abs=1e-12)
    # von Kármán (Haack C = 0) at half length: θ = π/2, r = R √((π/2)/π) = R/√2
    assert shape_radius("haack", np.array([L / 2]), R, L, 0.0)[0] == pytest.approx(R / math.sqrt(2))
    # full parabola (K = 1): r = R (2ξ − ξ²) → 0.75 R at ξ = ½; conical: linear
    assert shape_radius("parabolic", np.array([L / 2]), R, L, 1.0)[0] == pytest.approx(0.75 * R)
    assert shape_radius("conical", x, R, L, 0.0) == pytest.approx(R * x / L)
    # a transition 20 → 40 mm, not clipped, is the shape scaled into the 20 mm step
    t = Profile(0.02, 0.04, 0.1, "conical").radius(np.array([0.0, 0.05, 0.1]))
    assert t == pytest.approx([0.02, 0.03, 0.04])
    boattail = Profile(0.04, 0.02, 0.1, "conical").radius(np.array([0.0, 0.1]))  # larger end forward: mirrored
    assert boattail == pytest.approx([0.04, 0.02])


def test_conical_shell_volume_by_hand() -> None:
    # A cone of base radius R, length L with a wall t thick normal to its surface: the inner
    # surface is the same cone moved in by d = t √(1 + (R/L)²) radially, so it starts at
    # x₀ = d L/R and ends with radius R − d: V = π/3 [R² L − (R − d)² (L − x₀)].
    R, L, t = 0.04, 0.2, 0.002
    d = t * math.sqrt(1 + (R / L) ** 2)
    x0 = d * L / R
    exact = math.pi / 3 * (R * R * L - (R - d) ** 2 * (L - x0))
    volume, _ = section_volume(Profile(0.0, R, L, "conical"), t, False)
    assert volume == pytest.approx(exact, rel=2e-3)  # 128 frusta: the one where the inner cone starts is approximate
    solid, cg = section_volume(Profile(0.0, R, L, "conical"), t, True)
    assert solid == pytest.approx(math.pi / 3 * R * R * L, rel=1e-9)
    assert cg == pytest.approx(0.75 * L, rel=1e-9)  # a solid cone's centroid, 3L/4 from the tip


def test_shoulder_and_cap_volumes_by_hand() -> None:
    # An aft shoulder of radius 11.5 mm, 20 mm long, wall 2 mm, capped: a tube
    # π(r_o² − r_i²)·L_s plus a disc π r_i² · t_s at its end.
    from rocketsim.importers.ork_shapes import Shoulder

    base, _ = section_volume(Profile(0.0, 0.0125, 0.1, "conical"), 0.002, False)
    with_shoulder, _ = section_volume(Profile(0.0, 0.0125, 0.1, "conical"), 0.002, False,
                                      aft=Shoulder(0.0115, 0.02, 0.002, True))
    ring = math.pi * (0.0115**2 - 0.0095**2) * 0.02
    cap = math.pi * 0.0095**2 * 0.002
    assert with_shoulder - base == pytest.approx(ring + cap, rel=1e-12)


def test_component_masses_by_hand(ork_dir: Path) -> None:
    parts = _parts((ork_dir / "simple_model_rocket.xml").read_text())
    # body tube: 680 kg/m³ × π (12.5² − 11.5²) mm² × 0.3 m
    assert _named(parts, "Body tube")["mass"] == pytest.approx(680 * math.pi * (0.0125**2 - 0.0115**2) * 0.3, rel=1e-8)
    # 3 rounded fins: (50.8 + 50.8)/2 × 30 mm² each × 2 mm × 0.99 (rounded) × 680 kg/m³
    assert _named(parts, "Trapezoidal fin set")["mass"] == pytest.approx(3 * 0.0508 * 0.03 * 0.002 * 0.99 * 680, rel=1e-8)
    # parachute: canopy π (0.15 m)² × 0.067 kg/m² + 6 lines × 0.3 m × 0.0018 kg/m
    assert _named(parts, "Parachute")["mass"] == pytest.approx(math.pi * 0.15**2 * 0.067 + 6 * 0.3 * 0.0018, rel=1e-8)
    # centering ring, both radii automatic: outer = the body's inner radius 11.5 mm, inner =
    # the inner tube's outer radius 9.5 mm, 2 mm thick, cardboard
    rings = [p for p in parts if p.get("name") == "Centering ring"]
    assert [(r["outer_diameter"], r["inner_diameter"]) for r in rings] == [(pytest.approx(0.023), pytest.approx(0.019))] * 2
    assert rings[0]["mass"] == pytest.approx(680 * math.pi * (0.0115**2 - 0.0095**2) * 0.002, rel=1e-8)
    # shock cord: 0.4 m × 0.0018 kg/m, at the middle of its packed length (0.12 + 0.026)
    cord = _named(parts, "Shock cord")
    assert (cord["mass"], cord["position"]) == (pytest.approx(0.4 * 0.0018), pytest.approx(0.1 + 0.02 + 0.026))


def test_fin_tabs_add_their_area(ork_dir: Path) -> None:
    # dual_parachute_deployment: 3 fibreglass fins (1850 kg/m³, 2.3622 mm), root 152.4, tip
    # 88.9, span 76.2 mm, with a 152.4 × 8.001 mm tab each (SCHEMA §4.2; no cross-section
    # factor on a tab: it is inside the body).
    # The tab (centred on the root) moves the set's CG off the planform centroid, so the fin
    # part is massless and a point mass carries the set at OpenRocket's CG.
    parts = _parts((ork_dir / "dual_parachute_deployment.xml").read_text())
    fin = _named(parts, "Trapezoidal fin set", "finset")
    carried = _named(parts, "Trapezoidal fin set (mass)", "point_mass")
    area = (0.1524 + 0.0889) / 2 * 0.0762
    tab = 0.1524 * 0.008001
    assert fin["mass"] == 0.0
    assert carried["mass"] == pytest.approx(3 * (area + tab) * 0.0023622 * 1850, rel=1e-6)
    # CG: planform centroid (trapezoid formula, sweep 43.994 mm) and the tab's middle, by area
    cr, ct, m = 0.1524, 0.0889, 0.04399409051224947
    x_fin = (cr * cr + cr * ct + ct * ct + m * (cr + 2 * ct)) / (3 * (cr + ct))
    x = (area * x_fin + tab * cr / 2) / (area + tab)
    assert carried["position"] == pytest.approx(fin["position"] + x, abs=1e-6)


def test_tube_fins_touch_each_other(ork_dir: Path) -> None:
    # tube_fin_rocket: six tube fins with radius "auto" on a 12.5 mm body: they touch when
    # r = R sin(π/6)/(1 − sin(π/6)) = R (rc/TubeFinSet).
    parts = _parts((ork_dir / "tube_fin_rocket.xml").read_text())
    tf = next(p for p in parts if p["type"] == "tube_fins")
    body = next(p for p in parts if p["type"] == "tube" and p["surface"])
    assert tf["count"] == 6 and tf["outer_diameter"] == pytest.approx(body["outer_diameter"])


def test_cluster_motors_sit_on_the_ring(ork_dir: Path) -> None:
    # clustered_motors: a "4-ring" of tubes of outer radius r = 9.5 mm, cluster scale 1.1
    # (the file's value; README says 1.0): the tube centres are (±½, ±½) × 1.1 · 2r, so
    # √½ · 2.2 r = 1.1 √2 r from the axis.
    text = (ork_dir / "clustered_motors.xml").read_text()
    data = tomllib.loads(mission_toml(build_mission(parse_ork_bytes(text.encode(), "c.ork")).plan))
    [motors] = [data["rocket"]["motors"]]
    r = 0.0095  # the Clustered Inner Tube's outerradius
    assert len(motors) == 1 and motors[0]["count"] == 4
    assert motors[0]["radial_position"] == pytest.approx(1.1 * math.sqrt(2) * r, rel=1e-6)
    # the cluster's tubes are point masses off the axis, not a coaxial tube around the motors
    tubes = [p for p in data["rocket"]["parts"] if p.get("name") == "Clustered Inner Tube"]
    assert tubes and all(p["type"] == "point_mass" for p in tubes)


def test_mass_overrides_follow_openrockets_rules() -> None:
    # A 0.3 m tube (computed 15.38 g) holding a 10 g mass component.
    kid = ('<masscomponent><name>Ballast</name><axialoffset method="top">0.0</axialoffset>'
           "<packedlength>0.02</packedlength><mass>0.010</mass></masscomponent>")

    def masses(override: str) -> dict[str, float]:
        text = document(nose(), tube(children=inner_tube(extra=mount()) + kid, extra=override))
        d = parse_ork_bytes(text.encode(), "t.ork")
        tube_comp = d.rocket.children[0].children[1]
        return {i.comp.name: i.mass for i in mass_items(d.values, d.layout, tube_comp)}, {
            i.comp.name: i.x for i in mass_items(d.values, d.layout, tube_comp)}

    plain, _ = masses("")
    alone, _ = masses("<overridemass>0.05</overridemass><overridesubcomponentsmass>false</overridesubcomponentsmass>")
    assert alone["Tube"] == 0.05 and alone["Ballast"] == pytest.approx(0.010)  # own mass only; children keep theirs
    whole, _ = masses("<overridemass>0.05</overridemass><overridesubcomponentsmass>true</overridesubcomponentsmass>")
    assert whole["Tube"] == 0.05 and whole["Ballast"] == 0.0 and whole["Mount"] == 0.0  # the subtree's total
    _, moved = masses("<overridecg>0.25</overridecg><overridesubcomponentscg>true</overridesubcomponentscg>")
    assert moved["Tube"] == pytest.approx(0.1 + 0.25) and moved["Ballast"] == pytest.approx(0.35)  # CG from its own front
    legacy, _ = masses("<overridemass>0.05</overridemass><overridesubcomponents>true</overridesubcomponents>")
    assert legacy == whole  # the single pre-2022 flag sets all three (SCHEMA §6)
    assert plain["Tube"] == pytest.approx(680 * math.pi * (0.0125**2 - 0.0115**2) * 0.3)


def test_overridden_cg_is_written_as_a_point_mass() -> None:
    text = document(nose(), tube(children=inner_tube(extra=mount()),
                                 extra="<overridecg>0.05</overridecg><overridesubcomponentscg>false</overridesubcomponentscg>"))
    parts = _parts(text)
    tube_part = next(p for p in parts if p.get("name") == "Tube")
    moved = next(p for p in parts if p.get("name") == "Tube (mass)")
    assert tube_part["mass"] == 0.0 and moved["position"] == pytest.approx(0.1 + 0.05)
    assert moved["mass"] == pytest.approx(680 * math.pi * (0.0125**2 - 0.0115**2) * 0.3)


def test_fins_on_a_transition_keep_their_root_on_the_body() -> None:
    # A freeform fin on a conical transition 25 → 15 mm radius, 0.1 m long: the root
    # follows the body, so OpenRocket's last point has y = −(25 − 15)·(0.05/0.1) mm; the
    # rocketsim outline measures heights from the local surface: the root is on y = 0.
    transition = ('<transition><name>Tail</name>' + material() + "<length>0.1</length><thickness>0.002</thickness>"
                  "<shape>conical</shape><foreradius>0.025</foreradius><aftradius>0.015</aftradius><subcomponents>"
                  '<freeformfinset><name>Free</name><fincount>3</fincount><axialoffset method="top">0.0</axialoffset>'
                  + material() + "<thickness>0.003</thickness><finpoints><point x=\"0.0\" y=\"0.0\"/>"
                  '<point x="0.03" y="0.04"/><point x="0.05" y="0.035"/><point x="0.05" y="-0.005"/></finpoints>'
                  "</freeformfinset></subcomponents></transition>")
    parts = _parts(document(nose(radius="0.025"), tube(radius="0.025", children=inner_tube(extra=mount())), transition))
    fin = next(p for p in parts if p["type"] == "finset")
    assert fin["shape"] == "freeform" and fin["points"][0] == [0.0, 0.0] and fin["points"][-1][1] == 0.0
    assert fin["points"][1] == pytest.approx([0.03, 0.04 + 0.003])  # 3 mm of taper by x = 30 mm, added back
    assert fin["position"] == pytest.approx(0.4)
