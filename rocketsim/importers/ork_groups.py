"""The stages of an OpenRocket design as rocketsim will fly them (the "Stages" paragraph of
:mod:`rocketsim.importers.ork_mission`): which components each stage holds, its motors, its
separation, and which booster sets stay attached (never separating: side bodies) or fly
as the bottom stage.

Pods (``<podset>`` on an axial stage's body) are side bodies of the stage that carries
them: one group each, attached (no separation), listed right after its host stage so that
the mission gives it to that stage (rocketsim's pods: a side-booster stage without a
separation is a pod set of the nearest axial stage above it). Their motors belong to the
host stage in OpenRocket (a pod is not a stage: ``rc/PodSet.java`` is a plain component
assembly), so they light on the host's events. A pod set without a body (nose, tube or
transition) has no aerodynamics of its own and stays mass of its host.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from rocketsim.importers.ork import OrkDesign
from rocketsim.importers.ork_events import Trigger, separation
from rocketsim.importers.ork_motors import MotorUse, OrkMotorConfiguration
from rocketsim.importers.ork_placement import BODY_KINDS
from rocketsim.importers.ork_tree import Component, walk


@dataclass
class Group:
    """One rocketsim stage in the making: its OpenRocket roots, name, motors, separation."""

    name: str
    stage: Component                       # the axial stage (or booster set) it stands for
    roots: list[Component]                 # components whose subtrees it holds
    parallel: bool = False
    attached: bool = False  # a parallel set that never separates, or a pod set: side bodies (pods)
    host: "Group | None" = None  # an attached group: the axial stage it rides beside
    merged: list[Component] = field(default_factory=list)  # stages below that never separate, flown with it
    motors: list[MotorUse] = field(default_factory=list)
    separation: Trigger | None = None
    carried: list[MotorUse] = field(default_factory=list)  # motors not flown (in pods): kept as mass


def stage_numbers(rocket: Component) -> dict[int, int]:
    """OpenRocket's stage numbers: axial stages and booster sets in document order."""
    numbers: dict[int, int] = {}
    for c in walk(rocket):
        if c.kind in ("stage", "parallelstage"):
            numbers[id(c)] = len(numbers)
    return numbers


def carrier_of(c: Component) -> Component:
    """The stage, booster set or pod a component is carried by."""
    node = c.parent
    while node is not None and node.kind not in ("stage", "parallelstage", "podset"):
        node = node.parent
    return node if node is not None else c


def _has_body(c: Component) -> bool:
    return any(b.kind in BODY_KINDS for b in c.children)


def stage_groups(d: OrkDesign, cfg: OrkMotorConfiguration | None, uses: list[MotorUse], warn) -> list[Group]:
    v = d.values
    numbers = stage_numbers(d.rocket)
    inactive = cfg.inactive if cfg else frozenset()
    groups: list[Group] = []
    parallel: list[Group] = []
    pods: list[Group] = []
    for s in d.rocket.children:
        if numbers[id(s)] in inactive:
            warn(f"{s.where} {s.name!r}: not active in this configuration; left out")
            continue
        groups.append(Group(s.name or f"stage{len(groups) + 1}", s, list(s.children)))
        for c in walk(s):  # pods carried straight by this stage's body (not by a pod or a booster set)
            if c.kind == "podset" and carrier_of(c) is s and _has_body(c):
                pods.append(Group(c.name or "pods", c, [c], parallel=True, attached=True))
    for use in uses:
        carrier = carrier_of(use.mount)
        target = next((g for g in groups + pods if g.stage is carrier), None)
        if target is None and carrier.kind == "parallelstage" and numbers[id(carrier)] not in inactive:
            target = next((g for g in parallel if g.stage is carrier), None)
            if target is None:
                target = Group(carrier.name or "boosters", carrier, [carrier], parallel=True)
                parallel.append(target)
        if target is None:
            warn(f"{use.mount.where} {use.mount.name!r}: motor {use.name} in {carrier.label}, which rocketsim cannot fly "
                 "as a stage; the motor is not flown: it is kept as its loaded mass (and the pod's parts as mass)")
            holder = next((g for g in groups if g.stage is use.mount.stage()), None)
            if holder is not None:
                holder.carried.append(use)
            continue
        target.motors.append(use)
    for c in (c for s in d.rocket.children for c in walk(s)):
        # a booster set without a motor in this configuration still rides beside the body
        if c.kind == "parallelstage" and numbers.get(id(c)) not in inactive and not any(g.stage is c for g in parallel):
            parallel.append(Group(c.name or "boosters", c, [c], parallel=True))
    cid = cfg.configid if cfg else None
    for g in groups[1:] + parallel:
        g.separation = separation(v, g.stage, cid)
    kept = [groups[0]] if groups else []
    for g in pods:
        g.separation = None
    for g in groups[1:]:
        if never_separates(g):
            warn(f"{g.stage.where} {g.stage.name!r}: never separates in this configuration "
                 f"({g.separation.event}); kept attached to {kept[-1].name!r}")
            kept[-1].roots += g.roots
            kept[-1].merged += [g.stage] + g.merged
            kept[-1].motors += g.motors
            kept[-1].carried += g.carried
            continue
        kept.append(g)
    separating: list[Group] = []
    attached: list[Group] = []
    for g in parallel:
        if never_separates(g):
            g.attached = True
            warn(f"{g.stage.where} {g.stage.name!r}: never separates in this configuration; imported as side boosters "
                 "without a separation (they stay attached: their mass and aerodynamics fly with the rocket)")
            attached.append(g)
            continue
        warn(f"{g.stage.where} {g.stage.name!r}: parallel boosters imported as side boosters (the bottom stage, first "
             "to separate, radial_position and count): their motors an off-axis cluster, their parts on their own "
             "axis; after separation the set flies on as one body")
        separating.append(g)
    for g in pods:
        warn(f"{g.stage.where} {g.stage.name!r}: pods imported as side bodies that stay attached (a stage with "
             "radial_position and count, no separation): their drag, normal force and mass fly with the stage that "
             "carries them" + (", their motors light on that stage's events" if g.motors else ""))
    return _with_hosts(kept, attached + pods) + separating


def _with_hosts(axial: list[Group], attached: list[Group]) -> list[Group]:
    """The axial groups, each followed by the attached groups (pods, booster sets that never
    separate) whose component lies in its subtree (the last axial group if none does)."""
    out: list[Group] = []
    for g in axial:
        out.append(g)
        mine = [a for a in attached if any(inside(a.stage, {id(r)}) for r in g.roots)]
        for a in mine:
            a.host = g
        out += mine
    rest = [a for a in attached if a.host is None]
    for a in rest:
        a.host = axial[-1] if axial else None
    return out + rest


def never_separates(g: Group) -> bool:
    sep = g.separation
    if sep is None or sep.event == "never":
        return sep is not None
    if sep.event in ("ejection", "burnout", "ignition"):
        if not g.motors:
            return True
        if sep.event == "ejection" and all(m.delay is None for m in g.motors):
            return True
    return False


def mass_only_roots(groups: list[Group]) -> set[int]:
    """Components whose subtree is mass only: pods and booster sets that are no group of
    their own (a pod without a body, pods inside pods or booster sets)."""
    separate = {id(g.stage) for g in groups if g.parallel}
    out: set[int] = set()
    for g in groups:
        for root in g.roots:
            for c in walk(root):
                if c.kind in ("podset", "parallelstage") and id(c) not in separate:
                    out.add(id(c))
    return out


def inside(c: Component, ids: set[int]) -> bool:
    node: Component | None = c
    while node is not None:
        if id(node) in ids:
            return True
        node = node.parent
    return False
