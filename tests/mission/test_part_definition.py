"""The part dataclasses are the one definition of a part: the writer's keys, the schema's
part models and the loader agree on them.

Oracle: a round trip. A resolved part of every type, written as the mission writer writes
it (``part_entry_of``), is accepted by that type's schema model and loads back
(``build_part``) to the very same dataclass; and every key a schema part model takes is a
field of its dataclass, with the file's defaults where the file may leave it out.
"""

from __future__ import annotations

import dataclasses

import pytest

from rocketsim.mission.loader import PART_SCHEMAS
from rocketsim.mission.stages import build_part
from rocketsim.mission.writer import PART_KEYS, part_entry_of
from rocketsim.values import parts as p

#: One resolved part of each type, with every optional key set away from its default.
SAMPLES: tuple[p.Part, ...] = (
    p.Nose("power", 0.3, 0.075, 0.1, 0.0, exponent=0.5, name="nose cone", finish=2e-6, cd_override=0.1),
    p.Cylinder(0.2, 0.07, 0.3, 0.55, surface=True, name="bay", finish=20e-6, cd_override=0.2),
    p.Tube(1.0, 0.073, 0.075, 0.35, 0.3, surface=False, name="body", finish=60e-6),
    p.Transition(0.075, 0.056, 0.05, 0.01, 1.3, name="boattail", shape="ogive", finish=150e-6, cd_override=0.05),
    p.PointMass(0.05, 0.25, 0.01, name="ballast"),
    p.Parachute(0.087, 0.12, 0.5, "main", lag=0.5, name="main",
                deploy=p.DeployTrigger("altitude", 300.0, 1.0)),
    p.Streamer(1.4, 0.1, 0.02, 0.45, 0.6 * 1.4 * 0.1, cd=0.6, lag=0.2, name="streamer",
               deploy=p.DeployTrigger("apogee", None, 2.0)),
    p.FinSet(3, 0.14, 0.08, 0.03, 0.08, 0.00476, 0.06, 1.15, name="fins", profile="airfoil", cant=1.5,
             finish=2e-6, cd_override=0.3),
    p.LaunchLug(0.05, 0.012, 0.010, 0.003, 0.9, count=2, name="lug", finish=20e-6, cd_override=0.01),
    p.RailButton(3, 0.011, 0.008, 0.004, 0.9, name="buttons", cd_override=0.01),
    p.TubeFins(6, 0.15, 0.03, 0.029, 0.05, 1.15, name="tube fins", finish=60e-6, cd_override=0.02),
)


def test_every_part_type_has_a_sample() -> None:
    assert {q.type for q in SAMPLES} == set(p.PART_TYPES) - {"cone_transition"}


@pytest.mark.parametrize("part", SAMPLES, ids=lambda q: q.type)
def test_a_written_part_loads_back_to_itself(part: p.Part) -> None:
    entry = part_entry_of(part, "test")
    validated = PART_SCHEMAS[part.type].model_validate({"type": part.type, **entry.keys})
    problems: list = []
    back = build_part(validated, "rocket.parts[0]", "test.toml", stage_finish=1e-3, problems=problems)
    assert problems == []
    assert back == part


@pytest.mark.parametrize("kind", sorted(p.PART_TYPES))
def test_schema_keys_are_dataclass_fields_with_the_files_defaults(kind: str) -> None:
    model = PART_SCHEMAS[kind]
    fields = {f.name: f for f in dataclasses.fields(p.PART_TYPES[kind])}
    assert set(model.model_fields) - {"type"} <= set(fields)
    assert set(PART_KEYS[kind]) | {"name"} == set(model.model_fields) - {"type"}
    for name, info in model.model_fields.items():
        if name == "type":
            continue
        own = fields[name]
        if "file_default" in own.metadata:
            assert not info.is_required() and info.default == own.metadata["file_default"], name
        elif own.default is dataclasses.MISSING:
            assert info.is_required(), name
        else:
            assert not info.is_required() and info.default == own.default, name


def test_a_streamers_computed_keys_are_not_keys_of_the_file() -> None:
    assert {"cd_s", "role"}.isdisjoint(PART_SCHEMAS["streamer"].model_fields)
    assert {"shape", "exponent"}.isdisjoint(PART_SCHEMAS["cone_transition"].model_fields)
