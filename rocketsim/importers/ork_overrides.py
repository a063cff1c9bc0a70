"""OpenRocket's whole-stage mass and CG overrides as OpenRocket's mass model means them
(used by :mod:`rocketsim.importers.ork_mission`; the file format's override rules, SCHEMA §6):
an axial stage's ``overridemass`` with the subcomponents flag replaces the mass of the
stage and of everything in it (pods included), its ``overridecg`` (from the stage's own
front) with the flag moves all of it there; without the flag the override mass is added
at the override CG, else at the stage's CG. Motors are never included.
"""

from __future__ import annotations

from dataclasses import replace

from rocketsim.importers.ork import OrkDesign
from rocketsim.importers.ork_groups import Group, inside
from rocketsim.importers.ork_mass import MassItem, _override
from rocketsim.importers.ork_tree import Component


def stage_override(d: OrkDesign, g: Group, items: list[MassItem],
                    pods: list[tuple[Component, list[MassItem]]]) -> tuple[dict[str, float] | None, list[MassItem]]:
    """OpenRocket's overrides on the axial stages a group holds (its own, and those of
    stages merged into it), as OpenRocket's mass model means them (``MassCalculation``):
    with the subcomponents flag an override mass replaces the stage and everything in it
    (its pods included: they keep their own mass, which the stage's then lacks, so that the
    sum is the override's mass and CG; ``pods``: each pod set's component and mass items),
    an override CG (from the stage's front) moves all of it there (:func:`inside_overridden`);
    without the flag the override mass is added at the override CG (else at the stage's CG). Motors are never included. Returns the stage's rocketsim
    ``overrides`` (mass and CG: the group's own stage alone, so that the parts keep their
    mass distribution for the inertia) and the mass items after the other overrides."""
    v = d.values
    overrides: dict[str, float] = {}
    out = list(items)
    for s in [g.stage] + g.merged:
        ov_mass, sub_mass = _override(v, s, "mass")
        ov_cg, sub_cg = _override(v, s, "cg")
        if ov_mass is None and ov_cg is None:
            continue
        mine = [i for i in out if i.comp is not None and inside(i.comp, {id(s)})]
        total = sum(i.mass for i in mine)
        centre = sum(i.mass * i.x for i in mine) / total if total > 0.0 else d.layout.front_of(s) + d.layout.length_of(s) / 2.0
        x = d.layout.front_of(s) + ov_cg if ov_cg is not None else centre
        if ov_mass is not None and sub_mass:
            held = [i for pod, its in pods if inside(pod, {id(s)}) for i in its]
            m_pods = sum(i.mass for i in held)
            if ov_mass - m_pods <= 0.0:
                raise v.fail(f"{s.where}/overridemass", f"a whole-stage mass override of {ov_mass:g} kg leaves nothing for "
                             f"the stage beside its pods ({m_pods:g} kg)" if m_pods else
                             "a whole-stage mass override of 0 kg leaves the stage without mass")
            x = (ov_mass * x - sum(i.mass * i.x for i in held)) / (ov_mass - m_pods)
            ov_mass -= m_pods
        if ov_mass is not None and sub_mass and s is g.stage and not g.merged:
            return {"mass": ov_mass, "cg": x}, out
        keep = [i for i in out if not (i.comp is not None and inside(i.comp, {id(s)}))]
        if ov_mass is not None and sub_mass:
            mine = [replace(i, mass=0.0, note=f"included in the override of {s.label}") for i in mine]
            mine.append(MassItem(None, ov_mass, x, 0.0, False, f"override mass of {s.label} (the whole stage)"))
        else:
            if ov_cg is not None and sub_cg:
                mine = [replace(i, x=x, natural=False, note=f"CG moved by the override of {s.label}") for i in mine]
            if ov_mass is not None and ov_mass > 0.0:
                mine.append(MassItem(None, ov_mass, x, 0.0, False, f"override mass of {s.label}"))
        out = keep + mine
    return (overrides or None), out


def inside_overridden(d: OrkDesign, g: Group, items: list[MassItem]) -> list[MassItem]:
    """A pod set's mass items under its stage's whole-stage CG override (:func:`stage_override`):
    moved to the override CG when that covers the stage's subcomponents (and no override
    mass does, which takes the pods' mass into account itself)."""
    s = g.stage.stage()
    if s is None:
        return items
    ov_mass, sub_mass = _override(d.values, s, "mass")
    ov_cg, sub_cg = _override(d.values, s, "cg")
    if ov_cg is not None and sub_cg and not (ov_mass is not None and sub_mass):
        x = d.layout.front_of(s) + ov_cg
        return [replace(i, x=x, natural=False, note=f"CG moved by the override of {s.label}") for i in items]
    return items
