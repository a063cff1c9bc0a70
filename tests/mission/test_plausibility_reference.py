"""No real design is ``suspect_input``: the shipped missions, the real flights' missions,
every reference OpenRocket design under each of its stored simulations and motor
configurations, and every reference Rocksim design that imports (with a motor that fits).

These are designs people built and flew (or OpenRocket's and Rocksim's own examples), so
each warning here would be a false alarm, or a defect of an importer, except two Rocksim
test fixtures that are assembled from catalogue parts that do not fit each other, where
the warning is right and is asserted (:data:`WRONG_SIZE_PARTS`):

* ``PodTest.rkt``: 'Transition 1' is a LOC "Airframe Reducer from 3.00 to 2.14"
  (``PartNo`` AR-3.00-2.14: front 57.4 mm, the 2.14-in tube's OD) placed behind
  'Body tube 1' of 50.0 mm OD (15 % off);
* ``rocksimTestRocket2.rkt``: the booster's 'Transition' is a BalsaMachining TA6080
  ("Transition T60 to T80": rear 41.4 mm, a BT-60's size) in front of a 46.0 mm LOC
  tube (10 % off).
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from rocketsim.flight.fly import prepare
from rocketsim.mission.loader import load_mission, parse_mission
from rocketsim.mission.plausibility import cp_warnings

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tests" / "ork"))
from ork_reference import DESIGNS, REFERENCE_DIR, document, stored_simulations  # noqa: E402

#: Rocksim designs with geometry, and a motor that fits each (as tests/rocksim flies them).
ROCKSIM_MOTORS = {"BodyTubeChildrenTest.rkt": "AeroTech F20", "FinsOnTransitions.rkt": "Estes A8", "PodFins.rkt": "Estes C6",
                  "PodTest.rkt": "AeroTech G80T", "TubeFins1.rkt": "Estes C6", "TubeFins2.rkt": "Estes C6",
                  "rocksimTestRocket2.rkt": "Estes D12"}

#: The fixtures whose parts do not fit (module docstring): the one warning each must give.
WRONG_SIZE_PARTS = {
    "PodTest.rkt": "rocket.parts[6].upstream_diameter: the transition's 57.4 mm differs by 15% from the 50.0 mm of "
                   "rocket.parts[4] (Body tube 1)",
    "rocksimTestRocket2.rkt": "stages[2].parts[0].downstream_diameter: the transition's 41.4 mm differs by 10% from the "
                              "46.0 mm of stages[2].parts[2] (Body tube)",
}


def _suspect(mission) -> list[str]:
    found = [w for w in mission.notes if w.code == "suspect_input"]
    found += cp_warnings(prepare(mission).configurations.values())
    return [w.message for w in found]


MISSIONS = sorted((REPO / "missions").glob("*.toml"))


@pytest.mark.parametrize("path", MISSIONS, ids=[p.stem for p in MISSIONS])
def test_shipped_missions_are_not_suspect(path: Path) -> None:
    assert _suspect(load_mission(path)) == []


def test_real_flights_are_not_suspect(reference: Path) -> None:
    flights = sorted((reference / "flights").glob("*/mission.toml"))
    assert len(flights) >= 6
    found = {p.parent.name: _suspect(load_mission(p)) for p in flights}
    assert found == {name: [] for name in found}


def _ork_variants(reference: Path, design: str) -> list[dict]:
    """Import options for the design's default, each stored simulation and each motor
    configuration (by number)."""
    configs = len(document(reference / "openrocket" / f"{design}.ork").findall("rocket/motorconfiguration"))
    return ([{}] + [{"simulation": s.index} for s in stored_simulations(reference, design)]
            + [{"config": str(k)} for k in range(1, configs + 1)])


@pytest.mark.parametrize("design", DESIGNS if (REFERENCE_DIR / "openrocket").is_dir() else [])
def test_openrocket_designs_are_not_suspect(reference: Path, tmp_path: Path, design: str) -> None:
    from rocketsim.importers.design import import_openrocket

    found = {}
    for options in _ork_variants(reference, design):
        text = import_openrocket(reference / "openrocket" / f"{design}.ork", **options).toml_text
        found[str(options)] = _suspect(parse_mission(text, "imported.toml", tmp_path))
    assert found == {k: [] for k in found}


@pytest.mark.parametrize("name", sorted(ROCKSIM_MOTORS))
def test_rocksim_designs_are_not_suspect(reference: Path, tmp_path: Path, name: str) -> None:
    from rocketsim.importers.design import import_rocksim

    text = import_rocksim(reference / "rocksim" / name, ROCKSIM_MOTORS[name]).toml_text
    found = _suspect(parse_mission(text, "imported.toml", tmp_path))
    if name in WRONG_SIZE_PARTS:
        assert len(found) == 1 and found[0].startswith(WRONG_SIZE_PARTS[name])
    else:
        assert found == []


def test_every_rocksim_design_with_geometry_is_covered(reference: Path) -> None:
    # the one file left out has no geometry at all and fails to import (tests/rocksim)
    names = {p.name for p in (reference / "rocksim").glob("*.rkt")}
    assert names - set(ROCKSIM_MOTORS) == {"icl_The_Sporadic_Impulse.rkt"}
