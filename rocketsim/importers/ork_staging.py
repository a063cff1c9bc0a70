"""OpenRocket stage events and motor entries → rocketsim's (used by :mod:`rocketsim.importers.ork_mission`).

OpenRocket's ignition and separation events become rocketsim's (``Ignition`` /
``Separation`` of ``rocketsim.rocket``): ``automatic`` lights an upper motor at the
ejection charge of the stage below (its burnout plus that motor's delay) and a bottom
motor at launch; ``ejection`` separation is the stage's burnout plus its motor's delay;
``upperignition`` the ignition time of the stage above. A motor's entries are placed at
its mount's aft end (m from the nose tip, less the motor's length, plus its overhang),
one per radius of its cluster, each instance of an enclosing pod or booster set counted.
"""

from __future__ import annotations

from rocketsim.importers.ork import OrkDesign
from rocketsim.importers.ork_groups import Group
from rocketsim.importers.ork_motors import Ignition, LibraryMotor, MotorUse, radial_groups


def _delay_of(use: MotorUse) -> float | str:
    return "plugged" if use.delay is None else use.delay


def motor_ignition(ctx_warn, g_index: int, groups: list[Group], use: MotorUse) -> dict[str, object] | None:
    """rocketsim's ignition for a motor of group ``g_index`` (None: it never lights)."""
    ig: Ignition = use.ignition
    below = _stage_below(groups, g_index)
    if ig.event == "never":
        return None
    if ig.event == "launch" or (ig.event == "automatic" and below is None):
        return {"event": "launch", "delay": ig.delay or None}
    if below is None:
        ctx_warn(f"{use.mount.where} {use.mount.name!r}: ignition at the {ig.event} of the stage below, but there is none; "
                 "imported to light at launch")
        return {"event": "launch", "delay": ig.delay or None}
    if ig.event == "burnout":
        return {"event": "burnout", "delay": ig.delay or None}
    # the stage's own motors and its pods' (OpenRocket's pods are part of their stage)
    delays = [m.delay for x in groups if x is below or (x.attached and x.host is below) for m in x.motors if m.delay is not None]
    if not delays:  # automatic / ejectioncharge of a stage whose motors are plugged: OpenRocket never lights it
        ctx_warn(f"{use.mount.where} {use.mount.name!r}: lights at the ejection charge of {below.name!r}, whose motors "
                 "are plugged; imported to light at that stage's separation")
        return {"event": "separation", "delay": ig.delay or None}
    return {"event": "burnout", "delay": (max(delays) + ig.delay) or None}


def _stage_below(groups: list[Group], g_index: int) -> Group | None:
    """The axial stage below group ``g_index``'s stage (an attached group's: its host's);
    None for the bottom one (separating side boosters are not a stage below)."""
    g = groups[g_index]
    k = groups.index(g.host) if g.attached and g.host in groups else g_index
    below = next((x for x in groups[k + 1:] if not x.attached), None)
    return below if below is not None and not below.parallel else None


def separation_keys(ctx_warn, g_index: int, groups: list[Group], ignitions: dict[int, list[dict | None]]) -> dict | None:
    g = groups[g_index]
    sep = g.separation
    if sep is None or g.attached:
        return None
    own = [m.delay for m in g.motors if m.delay is not None]
    if sep.event == "burnout":
        return {"event": "burnout", "delay": sep.delay or None}
    if sep.event == "ejection":
        return {"event": "burnout", "delay": (max(own) + sep.delay) or None}
    if sep.event == "upperignition":
        above = max((i for i in range(g_index) if not groups[i].attached), default=g_index - 1)
        upper = [i for i in ignitions.get(above, []) if i is not None]
        first = upper[0] if upper else None
        if first is not None and first["event"] == "burnout":
            return {"event": "burnout", "delay": ((first.get("delay") or 0.0) + sep.delay) or None}
        if first is not None and first["event"] == "launch":
            return {"event": "time", "time": max((first.get("delay") or 0.0) + sep.delay, 1e-3)}
        ctx_warn(f"{g.stage.where} {g.stage.name!r}: separates when the stage above lights, which cannot be expressed "
                 "here; imported to separate at its own burnout")
        return {"event": "burnout", "delay": sep.delay or None}
    if sep.event in ("launch", "ignition"):
        lit = 0.0
        if sep.event == "ignition" and g.motors and g.motors[0].ignition.event in ("launch", "automatic"):
            lit = g.motors[0].ignition.delay
        return {"event": "time", "time": max(lit + sep.delay, 1e-3)}
    if sep.event == "altitudeascending":
        return {"event": "altitude", "altitude": max(sep.altitude, 1e-3), "delay": sep.delay or None}
    ctx_warn(f"{g.stage.where} {g.stage.name!r}: separation at {sep.event} has no rocketsim event; imported to separate "
             "at its own burnout")
    return {"event": "burnout", "delay": sep.delay or None}


def motor_entries(use: MotorUse, ignition: dict | None, lib: LibraryMotor, d: OrkDesign) -> list[dict[str, object]]:
    """The ``[[stages.motors]]`` entries of one motor use (module docstring): position in m
    from the nose tip, ``count`` and ``radial_position`` (m) per cluster radius, delay and
    ``ignition``."""
    layout = d.layout
    length = lib.length if lib.length else use.length
    if length <= 0.0:
        raise d.values.fail(f"{use.mount.where}/motormount/motor", f"motor {use.name}: no length in the file, and it is "
                            "not in the motor library")
    position = layout.front_of(use.mount) + layout.length_of(use.mount) - length + use.overhang
    axis = layout.radial.get(id(use.mount), 0.0)
    copies = 1  # a mount in a booster set or pod is repeated for each of its instances
    node = use.mount.parent
    while node is not None:
        if node.kind in ("podset", "parallelstage"):
            copies *= d.values.integer(node, "instancecount", 1)
        node = node.parent
    groups = radial_groups(use.offsets, axis) if axis == 0.0 else [(len(use.offsets), axis)]
    groups = [(count * copies, radius) for count, radius in groups]
    out = []
    for count, radius in groups:
        entry: dict[str, object] = {"name": lib.name or use.name, "position": position}
        if count > 1:
            entry["count"] = count
        if radius > 0.0:
            entry["radial_position"] = radius
        entry["delay"] = _delay_of(use)
        if ignition is not None:
            entry["ignition"] = ignition
        out.append(entry)
    return out
