"""The build-up against OpenRocket's own build-up on the same two rockets (Done-when of #12).

Reference: ../shared/reference/openrocket/drag/ (OpenRocket's BarrowmanCalculator, core
2025-11, 20 °C sea-level Reynolds numbers, finish 60 µm). The rockets are built as that
README says (tests/aero/buildup_rockets.py).

How the groups map: OpenRocket has no parasitic group — its "pressure" holds the nose,
boattail, fin-edge and forward-step pressure drag (and lugs and buttons, none here), its
"base" the base and the backward steps. So OpenRocket's pressure is compared with
rocketsim's pressure + parasitic, its base with rocketsim's base.

Tolerances (the issue's): total within 10 %, each group within 20 %, Mach 0.1–0.8. The
known differences inside them (docs/aerodynamics.md): rocketsim takes the fins' friction on
their own chord's Reynolds number (OpenRocket: the rocket's length) — +5 % friction on CLV2,
+11 % on the simple K660 with its large fins — and each body section's friction between its
own stations. Above Mach 1 the departures are documented, not tested here.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from rocketsim.aero.buildup import aero_tables
from buildup_rockets import clv2_openrocket, reynolds_20c, simple_k660

ROCKETS = {"clv2s1": clv2_openrocket, "simple_k660": simple_k660}


def openrocket_rows(reference: Path, name: str) -> list[dict[str, float]]:
    with (reference / "openrocket" / "drag" / f"{name}.csv").open(newline="") as handle:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(handle)]


@pytest.mark.parametrize("rocket", sorted(ROCKETS))
@pytest.mark.parametrize("profile", ["square", "rounded"])
def test_subsonic_cd_and_groups_within_the_issues_tolerances(reference, rocket, profile):
    tables = aero_tables(ROCKETS[rocket](), finish_m=60e-6, fin_profile=profile)
    rows = [r for r in openrocket_rows(reference, f"{rocket}_{profile}_fins") if 0.1 - 1e-9 <= r["mach"] <= 0.8 + 1e-9]
    assert len(rows) == 15
    for row in rows:
        ours = tables.breakdown(row["mach"], reynolds_20c(row["mach"], tables.reference_length))
        where = f"{rocket} {profile} M {row['mach']}"
        assert ours["total"] == pytest.approx(row["cd_total"], rel=0.10), where
        assert ours["friction"] == pytest.approx(row["cd_friction"], rel=0.20), where
        assert ours["pressure"] + ours["parasitic"] == pytest.approx(row["cd_pressure"], rel=0.20), where
        assert ours["base"] == pytest.approx(row["cd_base"], rel=0.20), where


@pytest.mark.parametrize("profile, openrocket_cd", [("square", 0.799), ("rounded", 0.600)])
def test_clv2_at_mach_03(profile, openrocket_cd):
    """OpenRocket's CLV2 at Mach 0.3 (README): 0.799 with square fins, 0.600 rounded."""
    tables = aero_tables(clv2_openrocket(), finish_m=60e-6, fin_profile=profile)
    cd = tables.cd(0.3, reynolds_20c(0.3, 2.12))
    assert cd == pytest.approx(openrocket_cd, rel=0.05)


def test_clv2_pieces_the_readme_names(reference):
    """The README's CLV2 items at Mach 0.3: the nose/tube step 0.023; "fins 0.091 of which
    0.075 is pressure drag on the square edges" — per fin, as OpenRocket's component table
    lists them (0.075 × 3 = 0.225; the square − rounded difference of its tables is 0.1997);
    the boattail with its base 0.111."""
    square = aero_tables(clv2_openrocket(), finish_m=60e-6, fin_profile="square")
    rounded = aero_tables(clv2_openrocket(), finish_m=60e-6, fin_profile="rounded")
    re = reynolds_20c(0.3, 2.12)
    i = int(np.argmin(np.abs(square.mach - 0.3)))
    j_re = np.log10(re)
    step = next(c for c in square.components if c.kind == "step" and c.parasitic.max() > 0)
    assert step.xcp[0] == pytest.approx(0.47)
    assert float(np.interp(j_re, square.log10_re, step.parasitic[i])) == pytest.approx(0.023, abs=0.001)
    rows = {r["mach"]: r for r in openrocket_rows(reference, "clv2s1_square_fins")}
    rows_r = {r["mach"]: r for r in openrocket_rows(reference, "clv2s1_rounded_fins")}
    or_difference = rows[0.3]["cd_pressure"] - rows_r[0.3]["cd_pressure"]
    assert or_difference == pytest.approx(0.1997, abs=1e-4)
    ours = square.breakdown(0.3, re)["pressure"] - rounded.breakdown(0.3, re)["pressure"]
    assert ours == pytest.approx(or_difference, rel=0.02)
    fins = next(c for c in square.components if c.kind == "finset")
    assert float(np.interp(j_re, square.log10_re, fins.pressure[i])) == pytest.approx(3 * 0.075, rel=0.03)
    boattail = next(c for c in square.components if c.kind == "transition")
    tail = float(np.interp(j_re, square.log10_re, boattail.pressure[i])) + square.breakdown(0.3, re)["base"]
    assert tail == pytest.approx(0.111, abs=0.005)


def test_simple_k660_normal_force_rises_as_per_component_models_say():
    """With Barrowman/Diederich fin lift the whole CNα of the simple K660 rocket
    rises only about 6 % by Mach 0.8 (11.16 → 11.82 per rad in RocketPy's per-component
    model), not by Prandtl–Glauert's 67 %."""
    tables = aero_tables(simple_k660())
    cna0, _ = tables.normal_force(0.0)
    cna8, _ = tables.normal_force(0.8)
    assert cna0 == pytest.approx(11.16, rel=0.01)
    assert cna8 == pytest.approx(11.82, rel=0.01)
