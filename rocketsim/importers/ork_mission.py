"""An OpenRocket design → a rocketsim mission plan (the mission file of docs/mission.md).

Stages: every active axial ``<stage>`` of the configuration is a ``[[stages]]`` entry,
top first (OpenRocket numbers stages from the top too). A booster stage that never
separates in the configuration (event ``never``, or an ejection charge its motors lack)
stays attached: its parts join the stage above. A parallel booster set
(``<parallelstage>``) with motors in the configuration becomes the bottom stage, the first
to separate: its motors are an off-axis cluster (``count``, ``radial_position``) and its
parts one booster on its own axis; one that never separates stays attached (side bodies).
Pods (``<podset>``) are side bodies of the stage that carries them (``ork_groups``): a
stage with ``radial_position`` and ``count`` and no separation, right after its host, its
parts one pod on its own axis (their drag and normal force in the build-up), its recovery
devices mass only (rocketsim's pods do not deploy), its motors timed as the host's
(OpenRocket's pods are no stage). Pod motors of one host that differ only in their count
are written as one evenly spaced cluster: OpenRocket's simulation takes every thrust along
the axis, and so does an evenly spaced cluster (no net moment).

Events: OpenRocket's ignition and separation events become rocketsim's (``Ignition`` /
``Separation`` of ``rocketsim.rocket``): ``automatic`` lights an upper motor at the
ejection charge of the stage below (its burnout plus that motor's delay) and a bottom
motor at launch; ``ejection`` separation is the stage's burnout plus its motor's delay;
``upperignition`` the ignition time of the stage above (``ork_staging``, which also
places the motor entries). Recovery devices keep their deploy events (``ork_parts``).
Launch settings, site and the average wind come from the stored simulation flying the
configuration (``ork_events``, mapped by ``ork_launch``).

This module assembles the plan: each stage's parts (mass items, part builders, booster
axes, carried motors, drag overrides, finish), its motors and events, and the mission.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, replace

from rocketsim.errors import InputError
from rocketsim.importers.ork import OrkDesign
from rocketsim.importers.ork_events import Simulation, choose_simulation, simulations, stored_burn_times
from rocketsim.importers.ork_groups import Group, inside, mass_only_roots, stage_groups
from rocketsim.importers.ork_mass import MassItem, mass_items
from rocketsim.importers.ork_launch import launch_settings
from rocketsim.importers.ork_motors import LibraryMotor, OrkMotorConfiguration, choose_configuration, configurations, look_up, motors_for
from rocketsim.importers.ork_overrides import inside_overridden, stage_override
from rocketsim.importers.ork_parts import BUILDERS, Context, finish_of, place, radial_masses
from rocketsim.importers.ork_pods import merged_pods
from rocketsim.importers.ork_staging import motor_entries, motor_ignition, separation_keys
from rocketsim.importers.ork_tree import Component, Skip, walk
from rocketsim.mission.writer import PART_KEYS, MissionPlan, PartEntry, StagePlan

#: Parts that take a ``finish`` key (the part definitions' own keys).
_FINISHED = frozenset(kind for kind, keys in PART_KEYS.items() if "finish" in keys)


@dataclass(frozen=True)
class MotorReport:
    """How one motor of the configuration was resolved (for ``--json`` and the header)."""

    name: str
    stage: str
    found: bool
    count: int
    delay: float | None
    reason: str = ""


@dataclass(frozen=True)
class OrkImport:
    """The mission plan and what went into it: configuration, simulation, motors, and
    the airframe (no motors) mass (kg) and CG (m) as imported."""

    plan: MissionPlan
    configuration: OrkMotorConfiguration | None
    simulation: Simulation | None
    motors: tuple[MotorReport, ...]
    airframe_mass: float
    airframe_cg: float


def _items(d: OrkDesign, g: Group, skip: set[int]) -> list[MassItem]:
    items: list[MassItem] = []
    for root in g.roots:
        try:
            items += [i for i in mass_items(d.values, d.layout, root) if i.comp is None or not inside(i.comp, skip)]
        except Skip:
            continue
    return items


def _parts(ctx: Context, d: OrkDesign, g: Group, items: list[MassItem], mass_only: set[int],
           elsewhere: set[int]) -> list[PartEntry]:
    by_comp: dict[int, list[MassItem]] = {}
    loose: list[MassItem] = []
    for item in items:
        if item.comp is None:
            loose.append(item)
        else:
            by_comp.setdefault(id(item.comp), []).append(item)
    out: list[PartEntry] = []
    for root in g.roots:
        for c in walk(root):
            if inside(c, elsewhere):
                continue  # a booster set flown as its own stage
            mine = by_comp.get(id(c), [])
            if g.attached and g.stage.kind == "podset" and c.kind in ("parachute", "streamer"):
                ctx.values.warn(f"{c.where} {c.name!r}: a recovery device in a pod is kept as mass (rocketsim's pods "
                                "do not deploy recovery)")
                out += place(None, mine, c)
                continue
            if inside(c, mass_only):
                if c.kind not in ("podset", "parallelstage") or any(i.mass > 0 for i in mine):
                    out += place(None, mine, c)
                if c.kind in ("podset", "parallelstage"):
                    ctx.values.warn(f"{c.where} {c.name!r}: {('pods' if c.kind == 'podset' else 'side boosters')} without a "
                                    "body of their own, or inside other pods or boosters, are no side bodies here; "
                                    "their parts are kept as point masses at their CGs (their drag and lift are not modelled)")
                continue
            builder = BUILDERS.get(c.kind)
            try:
                entry = builder(ctx, c) if builder is not None else None
            except Skip:
                continue
            if entry is None and c.kind == "innertube" and mine:
                mine = [part for item in mine for part in radial_masses(ctx.values, d.layout, c, item)]
            out += place(entry, mine, c)
    for item in loose:
        out.append(PartEntry("point_mass", {"mass": item.mass, "position": item.x, "name": item.note}, "OpenRocket override"))
    if g.parallel:
        out = _on_booster_axis(out, _booster_radius(d, g), _booster_count(d, g))
    return [e for e in out if e.type != "point_mass" or e.mass > 0.0]


def _booster_radius(d: OrkDesign, g: Group) -> float:
    """How far a parallel booster set's axes lie from the rocket's, m."""
    return float(d.layout.radial.get(id(g.stage), 0.0))


def _booster_count(d: OrkDesign, g: Group) -> int:
    """How many boosters a parallel booster set has (OpenRocket ``instancecount``)."""
    return int(d.values.integer(g.stage, "instancecount", 1))


def _on_booster_axis(entries: list[PartEntry], radius: float, count: int) -> list[PartEntry]:
    """A side booster's parts are written for ONE booster on its own axis (rocketsim's
    side-booster stage: ``count`` copies at ``radial_position`` = the set's radius): the
    masses, which OpenRocket's mass model gives for all the instances, are divided by
    ``count``; off-axis masses keep their offset from the booster's axis."""
    out = []
    for e in entries:
        keys = dict(e.keys)
        r = keys.get("radial_position")
        if isinstance(r, (int, float)) and r:
            keys["radial_position"] = abs(float(r) - radius)
        if isinstance(keys.get("mass"), (int, float)) and count > 1:
            keys["mass"] = float(keys["mass"]) / count
        out.append(replace(e, keys=keys))
    return out


def _carried_masses(d: OrkDesign, g: Group, library: dict[int, LibraryMotor]) -> list[PartEntry]:
    """Motors that are not flown (in pods) as point masses of their loaded mass."""
    out: list[PartEntry] = []
    for use in g.carried:
        lib = library.get(id(use))
        if lib is None or lib.loaded_mass is None:
            d.values.warn(f"{use.mount.where} {use.mount.name!r}: motor {use.name} is not in the motor library: "
                          "its mass is not included")
            continue
        for entry in motor_entries(use, {"event": "launch"}, lib, d):
            count = int(entry.get("count", 1))
            out.append(PartEntry("point_mass", {"mass": lib.loaded_mass * count, "position": float(entry["position"]) + lib.length / 2.0,
                                                "radial_position": entry.get("radial_position"), "name": f"{use.name} (not flown)"},
                                 f"OpenRocket motor {use.name} in {use.mount.label} ({use.mount.where})",
                                 f"{count} motor(s) at their loaded mass"))
    return out


#: Part types that carry a ``cd_override`` (their own drag replaced; docs/mission.md, "Drag
#: overrides").
_CD_OVERRIDABLE = frozenset(kind for kind, keys in PART_KEYS.items() if "cd_override" in keys)


def _drag_override(d: OrkDesign, g: Group, entries: list[PartEntry]) -> dict[str, object] | None:
    """A whole-stage drag override (``overridecd`` with its subcomponents flag) becomes the
    stage's constant ``aero.cd``; a component's own override becomes its part's
    ``cd_override`` (its friction, pressure and aft base or step drag replaced); one whose
    component wrote no part with a surface is named in a warning (its drag is computed)."""
    v = d.values
    aero = None
    for c in [g.stage] + [c for root in g.roots for c in walk(root)]:
        text = c.child_text("overridecd")
        if text in (None, ""):
            continue
        cd = v.number(c, "overridecd", 0.0, kind="ratio")
        flag = "overridesubcomponentscd" if c.elem.find("overridesubcomponentscd") is not None else "overridesubcomponents"
        if c is g.stage and v.flag(c, flag, False):
            aero = {"cd": cd}
            v.warn(f"{c.where} {c.name!r}: OpenRocket's drag override Cd {cd:g} for the whole stage written as aero.cd")
        else:
            own = [e for e in entries if e.ref == c.where and e.type in _CD_OVERRIDABLE]
            for e in own:
                e.keys["cd_override"] = cd
            if not own:
                v.warn(f"{c.where} {c.name!r}: its drag override (overridecd {cd:g}) is on a component that wrote no "
                       "surface part; its drag is computed")
    return aero


def _finish(ctx: Context, parts: list[PartEntry], comps: dict[str, Component]) -> str | float:
    """The stage's finish: the most common among its outer parts; others set their own."""
    finishes: dict[int, str | float] = {}
    for i, entry in enumerate(parts):
        c = comps.get(entry.ref)
        if c is not None and entry.type in _FINISHED and entry.keys.get("surface", True) is not False:
            finishes[i] = finish_of(ctx.values, c)
    counts = Counter(finishes.values())
    common = counts.most_common(1)[0][0] if counts else "regular"
    for i, f in finishes.items():
        if f != common:
            parts[i].keys["finish"] = f
    return common


def build_mission(d: OrkDesign, config: str | None = None, simulation: str | int | None = None,
                  search_dirs: list | None = None) -> OrkImport:
    """Map the parsed design onto a mission plan (see the module docstring). Raises
    :class:`InputError` with every problem found."""
    try:
        result = _build(d, config, simulation, search_dirs)
    except Skip:
        result = None
    if d.values.problems or result is None:
        raise InputError(d.values.problems)
    return result


def _build(d: OrkDesign, config: str | None, simulation: str | int | None, search_dirs: list | None) -> OrkImport:
    v = d.values
    warn = v.warn
    configs = configurations(d.rocket, v)
    sims = simulations(d.root, v)
    cfg = choose_configuration(configs, config, d.source) if configs else None
    sim = choose_simulation(sims, cfg.configid if cfg else None, simulation, d.source)
    if simulation is not None and config is None and sim is not None and sim.configid:
        cfg = next((c for c in configs if c.configid == sim.configid), cfg)
    if cfg is None:
        warn("the design has no motor configuration: no motor is written (add one before flying)")
    elif sim is not None and sim.configid != cfg.configid:
        warn(f"no stored simulation flies configuration {cfg.label}; launch settings taken from simulation {sim.index}")
    uses = motors_for(d.rocket, d.layout, v, cfg) if cfg else []
    groups = stage_groups(d, cfg, uses, warn)
    if not groups:
        raise InputError.single(d.source, "rocket", "no stage is active in this configuration")
    mass_only = mass_only_roots(groups)
    burns = stored_burn_times(d.root, sim) if sim is not None and cfg is not None and sim.configid == cfg.configid else {}
    library = {id(u): look_up(u, search_dirs, burns.get((u.mount.child_text("id") or ""))) for g in groups for u in g.motors + g.carried}
    for lib in library.values():
        if lib.note:
            warn(lib.note)
    ctx = Context(v, d.layout, cfg.configid if cfg else None,
                  {id(g.stage): [m.delay for m in g.motors] for g in groups})
    for g in groups:  # a chute in a merged booster ejects on its own (merged) motors
        for root in g.roots:
            for c in walk(root):
                if c.kind == "stage":
                    ctx.stage_delays[id(c)] = [m.delay for m in g.motors]
    ignitions: dict[int, list[dict | None]] = {k: [motor_ignition(warn, k, groups, u) for u in g.motors] for k, g in enumerate(groups)}
    plans: list[StagePlan] = []
    reports: list[MotorReport] = []
    all_items: list[MassItem] = []
    pod_items: dict[int, list[MassItem]] = {}
    for g in groups:
        if g.attached and g.stage.kind == "podset":
            pod_items[id(g)] = inside_overridden(d, g, _items(d, g, {id(x.stage) for x in groups if x.parallel and x is not g}))
    pods_by_comp = [(g.stage, pod_items[id(g)]) for g in groups if id(g) in pod_items]
    for k, g in enumerate(groups):
        elsewhere = {id(x.stage) for x in groups if x.parallel and x is not g}
        if id(g) in pod_items:
            items, overrides = pod_items[id(g)], None
        elif g.parallel:
            items, overrides = _items(d, g, elsewhere), None
        else:
            overrides, items = stage_override(d, g, _items(d, g, elsewhere), pods_by_comp)
            pod_items[id(g)] = items
        all_items += items if overrides is None else [MassItem(g.stage, overrides["mass"], overrides["cg"])]
        entries = _parts(ctx, d, g, items, mass_only, elsewhere)
        entries += _carried_masses(d, g, library)
        comps = {c.where: c for root in g.roots for c in walk(root)}
        finish = _finish(ctx, entries, comps)
        aero = _drag_override(d, g, entries)
        motors: list[dict[str, object]] = []
        comments: list[str] = []
        for use, ignition in zip(g.motors, ignitions[k]):
            lib = library[id(use)]
            try:
                mine = motor_entries(use, ignition, lib, d)
            except Skip:
                continue
            reports.append(MotorReport(use.name, g.name, lib.name is not None, sum(int(e.get("count", 1)) for e in mine),
                                       use.delay, lib.reason))
            if ignition is None:
                warn(f"{use.mount.where} {use.mount.name!r}: motor {use.name} never lights in this configuration; not written")
                continue
            if lib.name is None:
                warn(f"motor {use.name} (stage {g.name!r}) is not in rocketsim's motor library ({lib.reason}); written as a "
                     "placeholder: give its .eng/.rse file (file = ...) or a motor rocketsim has before flying")
                comments.append(f"PLACEHOLDER: motor {use.name!r} is not in the motor library; replace name by file = \"...\" "
                                "or a motor `rocketsim motors` lists")
            motors += mine
        if g.motors and not motors and k == len(groups) - 1:
            warn(f"stage {g.name!r}: no motor written; the mission needs one before it flies")
        side = {"radial_position": _booster_radius(d, g), "count": _booster_count(d, g)} if g.parallel else None
        plans.append(StagePlan(g.name, tuple(entries), tuple(motors), tuple(comments), None, overrides,
                               separation_keys(warn, k, groups, ignitions) if k > 0 else None, finish, aero, side))
    if v.problems:
        raise InputError(v.problems)
    plans = merged_pods(plans, groups, pod_items, warn)
    seen: set[str] = set()
    for i, p in enumerate(plans):  # rocketsim needs distinct stage names
        if p.name in seen:
            plans[i] = replace(p, name=f"{p.name} {i + 1}")
        seen.add(plans[i].name)
    launch, atmosphere, launch_comment, atmo_comment = launch_settings(sim, warn)
    mass = sum(i.mass for i in all_items)
    cg = sum(i.mass * i.x for i in all_items) / mass if mass > 0.0 else math.nan
    notes = [f"OpenRocket file version {d.version // 100}.{d.version % 100}, {d.container} container; "
             f"configuration {cfg.label if cfg else 'none'}" + (f", launch settings of simulation {sim.index} ({sim.name})" if sim else "")]
    plan = MissionPlan(d.name, f"the OpenRocket design {d.source}", tuple(plans), tuple(v.warnings), launch, launch_comment,
                       atmosphere, atmo_comment, notes=tuple(notes))
    return OrkImport(plan, cfg, sim, tuple(reports), mass, cg)
