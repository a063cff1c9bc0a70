"""Rocksim external pods → the mission's pods (used by :mod:`rocketsim.importers.design`).

Rocksim stores every pod as its own ``ExternalPod`` (one body each, placed by
``RadialLoc``/``RadialAngle``); rocketsim's pods are sets of ``count`` identical bodies
evenly spaced round the axis (a side-booster stage without a separation, docs/mission.md "Stages").
Pods of one stage that are the same body (the same parts at the same places, names
aside) at the same radius are twins: they become one set, ``count`` = how many there
are. The set's aerodynamics then sit on the axis as the twins' do on average, and its
CG on the axis, which is where the twins' joint CG is when they are evenly spaced. A
lone pod (no twin) stays what it was before: its parts are point masses of the stage at
their CGs, off the axis by the pod's radius; its drag and lift are not modelled.
"""

from __future__ import annotations

from dataclasses import asdict, replace

from rocketsim.importers.rkt_design import ImportedPart, PodDesign, StageDesign
from rocketsim.body.mass import part_inertia
from rocketsim.values.parts import Parachute, PointMass, Streamer

_DIGITS = 9  # positions and sizes compared to 1e-9 m: the file's own mm to 6 decimals


def _signature(pod: PodDesign) -> str:
    def clean(value):
        return round(value, _DIGITS) if isinstance(value, float) else value
    parts = [(type(i.part).__name__, sorted((k, repr(clean(v))) for k, v in asdict(i.part).items() if k != "name"))
             for i in pod.parts]
    return repr((round(pod.radial, _DIGITS), parts))


def recovery_as_mass(items: list[ImportedPart], where: str, warnings: list[str]) -> tuple[ImportedPart, ...]:
    """A pod's parts with its parachutes and streamers as point masses (rocketsim's pods do
    not deploy recovery), each named in ``warnings``."""
    out = []
    for item in items:
        if isinstance(item.part, (Parachute, Streamer)):
            warnings.append(f"{where}: {item.rocksim_name!r} is a recovery device in a pod; kept as mass "
                            "(rocketsim's pods do not deploy recovery)")
            item = replace(item, part=PointMass(item.part.mass, item.part.position, 0.0, item.part.name),
                           note="recovery device in a pod: mass only")
        out.append(item)
    return tuple(out)


def pod_sets(stage: StageDesign) -> tuple[list[tuple[PodDesign, int]], list[ImportedPart], list[str]]:
    """The stage's pods as (one pod, count) sets of twins, the lone pods' parts as point
    masses for the stage, and the warnings saying which was which (module docstring)."""
    groups: dict[str, list[PodDesign]] = {}
    for pod in stage.pods:
        groups.setdefault(_signature(pod), []).append(pod)
    sets: list[tuple[PodDesign, int]] = []
    masses: list[ImportedPart] = []
    warnings: list[str] = []
    for twins in groups.values():
        first = twins[0]
        if len(twins) >= 2:
            sets.append((first, len(twins)))
            names = ", ".join(repr(p.name) for p in twins)
            warnings.append(f"{first.where}: the pods {names} are the same body at {first.radial * 1e3:g} mm from the "
                            f"axis: imported as a set of {len(twins)} pods (their drag, normal force and mass fly)")
            continue
        parts = tuple(i.part for i in first.parts)
        for item in first.parts:
            if item.part.mass <= 0.0:
                continue
            cg = part_inertia(item.part, parts).cg
            point = PointMass(item.part.mass, cg, first.radial, item.part.name)
            masses.append(replace(item, part=point, serial=None, note=f"in the lone pod {first.name!r}: mass only"))
        warnings.append(f"{first.where} {first.name!r}: a pod with no twin (rocketsim's pods are evenly spaced sets "
                        "of 2 or more); its parts are kept as point masses (its drag and lift are not modelled)")
    return sets, masses, warnings
