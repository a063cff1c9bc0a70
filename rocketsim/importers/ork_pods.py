"""OpenRocket pod sets in the written mission (used by :mod:`rocketsim.importers.ork_mission`).

Each ``<podset>`` is first a stage plan of its own (``ork_groups``: a side-booster stage
without a separation, right after its host). Here the pod sets of one host that are the
same pod at the same radius (twins, one each side: OpenRocket's single pods at ±120°, say)
become one set, their counts added; the host's pod motors that differ only in ``count``
become one evenly spaced cluster (OpenRocket's simulation takes every thrust along the
axis, and so does an evenly spaced cluster: no net moment); a lone single pod (count 1,
no twin: rocketsim's side sets need 2 or more) stays mass of its host, its motors on the
host's axis.
"""

from __future__ import annotations

from dataclasses import replace

from rocketsim.importers.ork_groups import Group
from rocketsim.importers.ork_mass import MassItem
from rocketsim.mission.writer import PartEntry, StagePlan


def _signature(plan: StagePlan) -> str:
    """A pod set's shape and radius, names left out: twins (one pod each side) match."""
    parts = [(e.type, sorted((k, repr(v)) for k, v in e.keys.items() if k != "name")) for e in plan.parts]
    return repr(((plan.side or {}).get("radial_position"), parts))


def merged_motors(motors) -> tuple[dict[str, object], ...]:
    """Motors that differ only in ``count`` as one evenly spaced cluster (module docstring)."""
    merged: dict[str, dict[str, object]] = {}
    for m in motors:
        key = repr(sorted((k, repr(v)) for k, v in m.items() if k != "count"))
        if key in merged:
            merged[key]["count"] = int(merged[key].get("count", 1)) + int(m.get("count", 1))
        else:
            merged[key] = dict(m)
    return tuple(merged.values())


def merged_pods(plans: list[StagePlan], groups: list[Group], items: dict[int, list[MassItem]], warn) -> list[StagePlan]:
    """Pod sets of one host merged where they are twins (the same pod at the same radius:
    one set, the counts added), their motors merged as one evenly spaced cluster per host;
    a lone single pod (count 1, no twin: rocketsim's side sets need 2 or more) stays mass of
    its host, its motors on the host's axis (module docstring)."""
    keep = [True] * len(plans)
    out = list(plans)
    hosts = {id(g.host): g.host for g in groups if g.attached and g.host is not None and g.stage.kind == "podset"}
    for host in hosts.values():
        h = groups.index(host)
        idx = [i for i, g in enumerate(groups) if g.attached and g.host is host and g.stage.kind == "podset"]
        first: dict[str, int] = {}
        for i in idx:
            sig = _signature(out[i])
            if sig in first:
                j = first[sig]
                side = dict(out[j].side or {})
                side["count"] = int(side.get("count", 1)) + int((out[i].side or {}).get("count", 1))
                out[j] = replace(out[j], side=side, name=f"{out[j].name} + {out[i].name}", motors=out[j].motors + out[i].motors)
                keep[i] = False
                warn(f"{groups[i].stage.where} {groups[i].stage.name!r}: the same pod as {groups[j].stage.name!r} at the "
                     f"same radius: imported together as one set of {side['count']}")
            else:
                first[sig] = i
        motors: tuple[dict[str, object], ...] = ()
        for i in idx:
            if not keep[i]:
                continue
            if int((out[i].side or {}).get("count", 1)) < 2:
                g = groups[i]
                warn(f"{g.stage.where} {g.stage.name!r}: a single pod with no twin is kept as mass of {host.name!r} "
                     "(rocketsim's side bodies come in evenly spaced sets of 2 or more; its drag and lift are not "
                     "modelled)" + ("; its motors are flown on the rocket's axis, as OpenRocket takes their thrust"
                                    if out[i].motors else ""))
                masses = [PartEntry("point_mass", {"mass": it.mass, "position": it.x, "radial_position": it.radial or None,
                                                   "name": it.comp.name if it.comp is not None else g.stage.name},
                                    f"OpenRocket pod {g.stage.label} ({g.stage.where})", "a single pod: mass only")
                          for it in items.get(id(g), []) if it.mass > 0.0]
                out[h] = replace(out[h], parts=out[h].parts + tuple(masses),
                                 motors=out[h].motors + tuple({k: v for k, v in m.items() if k != "radial_position"}
                                                              for m in out[i].motors))
                keep[i] = False
                continue
            motors += out[i].motors
            out[i] = replace(out[i], motors=())
        carrier = next((i for i in idx if keep[i]), None)
        if carrier is not None:
            out[carrier] = replace(out[carrier], motors=merged_motors(motors))
    return [p for p, k in zip(out, keep) if k]
