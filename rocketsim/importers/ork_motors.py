"""Flight configurations and motors of an OpenRocket design (the ``.ork`` file's
``<motorconfiguration>`` and ``<motormount>`` elements).

A ``<motorconfiguration configid=…>`` on the rocket names a configuration (``default``
marks the selected one; ``<stage number active>`` leaves stages out of it). Motors sit in
their mounts (a body tube or inner tube with ``<motormount>``): one ``<motor configid=…>``
per configuration, with manufacturer, designation, ``delay`` (s after burnout, ``none`` =
plugged) and length. The motor's front is mount front + mount length − motor length +
overhang (``rc/BodyTube.getMotorPosition``). Ignition: the mount's default
``ignitionevent``/``ignitiondelay``, replaced by an ``<ignitionconfiguration>`` for the
configuration. An inner tube's cluster carries one motor per tube: the tube centres are
the cluster pattern (``rc/ClusterConfiguration``, unit spacing) × ``clusterscale`` × the
tube's outer diameter, turned by ``clusterrotation``.

The file holds no thrust curve: motors are looked up in rocketsim's library by
manufacturer + designation (:func:`rocketsim.motors.library.find_motor`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from rocketsim.errors import InputError
from rocketsim.importers.ork_placement import Layout
from rocketsim.importers.ork_tree import Component, Skip, Values, walk

_R5 = 1.0 / (2.0 * math.sin(2.0 * math.pi / 10.0))
_S2, _S3 = math.sqrt(2.0), math.sqrt(3.0)


def _ring(n: int, r: float, start: float = 0.0) -> list[tuple[float, float]]:
    return [(r * math.sin(start + 2.0 * math.pi * k / n), r * math.cos(start + 2.0 * math.pi * k / n)) for k in range(n)]


#: Cluster patterns: tube centres in units of the tube spacing (OpenRocket's table).
CLUSTERS: dict[str, list[tuple[float, float]]] = {
    "single": [(0.0, 0.0)],
    "double": [(-0.5, 0.0), (0.5, 0.0)],
    "3-row": [(-1.0, 0.0), (0.0, 0.0), (1.0, 0.0)],
    "4-row": [(-1.5, 0.0), (-0.5, 0.0), (0.5, 0.0), (1.5, 0.0)],
    "3-ring": [(-0.5, -1.0 / (2.0 * _S3)), (0.5, -1.0 / (2.0 * _S3)), (0.0, 1.0 / _S3)],
    "4-ring": [(-0.5, 0.5), (0.5, 0.5), (0.5, -0.5), (-0.5, -0.5)],
    "5-ring": _ring(5, _R5),
    "6-ring": _ring(6, 1.0),
    "3-star": [(0.0, 0.0)] + _ring(3, 1.0),
    "4-star": [(0.0, 0.0)] + _ring(4, 1.0, math.pi / 4.0),
    "5-star": [(0.0, 0.0)] + _ring(5, 1.0),
    "6-star": [(0.0, 0.0)] + _ring(6, 1.0),
    "9-grid": [(x, y) for y in (1.4, 0.0, -1.4) for x in (-1.4, 0.0, 1.4)],
    "9-star": [(0.0, 0.0)] + _ring(8, 1.4, math.pi / 2.0),
}


def cluster_points(v: Values, c: Component) -> list[tuple[float, float]]:
    """Tube centres (m from the tube's own axis) of an inner tube's cluster."""
    if c.kind != "innertube":
        return [(0.0, 0.0)]
    name = v.word(c, "clusterconfiguration", "single")
    if name not in CLUSTERS:
        v.warn(f"{c.where} {c.name!r}: unknown cluster {name[:30]!r}; read as a single tube")
        name = "single"
    scale = v.number(c, "clusterscale", 1.0, kind="ratio")
    spacing = scale * 2.0 * v.number(c, "outerradius", 0.0)
    return [(x * spacing, y * spacing) for x, y in CLUSTERS[name]]


@dataclass(frozen=True)
class OrkMotorConfiguration:
    """One of the .ork file's flight (motor) configurations — which motors fly, not the
    flying stack of :mod:`rocketsim.rocket.configuration`: id, name (may be empty), whether
    it is the default, and the stage numbers it leaves out."""

    configid: str
    name: str
    default: bool
    inactive: frozenset[int] = frozenset()

    @property
    def label(self) -> str:
        return f"{self.name!r} ({self.configid[:8]})" if self.name else self.configid[:8]


def configurations(rocket: Component, v: Values) -> list[OrkMotorConfiguration]:
    out: list[OrkMotorConfiguration] = []
    for tag in ("motorconfiguration", "flightconfiguration"):
        for elem in rocket.elem.findall(tag):
            cid = (elem.get("configid") or "").strip()
            if not cid:
                continue
            inactive = set()
            for st in elem.findall("stage"):
                if (st.get("active") or "true").strip().lower() == "false":
                    try:
                        inactive.add(int(st.get("number", "-1")))
                    except ValueError:
                        v.warn(f"rocket/{tag} {cid[:8]}: stage number {st.get('number')!r} is not a number; ignored")
            name = " ".join((elem.findtext("name") or "").split())[:120]
            out.append(OrkMotorConfiguration(cid, name, (elem.get("default") or "").lower() == "true", frozenset(inactive)))
    return out


def choose_configuration(configs: list[OrkMotorConfiguration], wanted: str | None, source: str) -> OrkMotorConfiguration | None:
    """``wanted`` by name, full id, id prefix (≥ 4 characters) or 1-based index; default:
    the design's selected configuration, else the first. None when the design has none."""
    if wanted is None:
        return next((c for c in configs if c.default), configs[0] if configs else None)
    key = wanted.strip()
    for match in (lambda c: c.name == key, lambda c: c.configid == key,
                  lambda c: len(key) >= 4 and c.configid.startswith(key), lambda c: c.name.lower() == key.lower()):
        found = [c for c in configs if match(c)]
        if len(found) == 1:
            return found[0]
    if key.isdigit() and 1 <= int(key) <= len(configs):
        return configs[int(key) - 1]
    listed = ", ".join(c.label for c in configs) or "none"
    raise InputError.single(source, "--config", f"no motor configuration {wanted!r} in the design (it has: {listed})")


@dataclass(frozen=True)
class Ignition:
    """OpenRocket's ignition event (``automatic``, ``launch``, ``ejectioncharge``,
    ``burnout``, ``never``) and delay (s)."""

    event: str
    delay: float


@dataclass(frozen=True)
class MotorUse:
    """One motor (or cluster of identical ones) in one mount for the configuration."""

    mount: Component
    manufacturer: str
    designation: str
    delay: float | None          # s after burnout; None = plugged
    length: float                # m, as the file states it
    diameter: float              # m
    overhang: float              # m
    offsets: tuple[tuple[float, float], ...]   # cluster tube centres (m) about the mount axis
    ignition: Ignition

    @property
    def name(self) -> str:
        return f"{self.manufacturer} {self.designation}".strip()


_IGNITIONS = ("automatic", "launch", "ejectioncharge", "burnout", "never")


def _ignition(v: Values, mount: Component, elem, where: str, default: Ignition) -> Ignition:
    event = (elem.findtext("ignitionevent") or "").strip().lower().replace("_", "") or default.event
    if event not in _IGNITIONS:
        raise v.fail(f"{where}/ignitionevent", f"unknown ignition event {event[:30]!r} (expected one of {', '.join(_IGNITIONS)})")
    text = (elem.findtext("ignitiondelay") or "").strip()
    delay = v.checked(v.parse(text, f"{where}/ignitiondelay"), f"{where}/ignitiondelay", kind="time") if text else default.delay
    return Ignition(event, delay)


def _motor_use(v: Values, c: Component, mm, config: OrkMotorConfiguration) -> MotorUse | None:
    where = f"{c.where}/motormount"
    if c.kind not in ("bodytube", "innertube"):
        v.warn(f"{c.where} {c.name!r}: a motor mount on a {c.kind} (OpenRocket allows body and inner tubes only); ignored")
        return None
    default = _ignition(v, c, mm, where, Ignition("automatic", 0.0))
    overhang = v.checked(v.parse((mm.findtext("overhang") or "0").strip() or "0", f"{where}/overhang"),
                         f"{where}/overhang", minimum=None)
    motor = next((m for m in mm.findall("motor") if (m.get("configid") or "").strip() == config.configid), None)
    if motor is None:
        return None
    ignition = default
    for ic in mm.findall("ignitionconfiguration"):
        if (ic.get("configid") or "").strip() == config.configid:
            ignition = _ignition(v, c, ic, f"{where}/ignitionconfiguration", default)
    mwhere = f"{where}/motor[{config.configid[:8]}]"
    designation = " ".join((motor.findtext("designation") or "").split())
    if not designation:
        raise v.fail(f"{mwhere}/designation", "missing: the motor has no designation")
    delay_text = (motor.findtext("delay") or "").strip().lower()
    if not delay_text:
        v.warn(f"{c.where} {c.name!r}: motor {designation} has no <delay>; read as plugged (as OpenRocket does)")
    delay = None if delay_text in ("", "none") else v.checked(v.parse(delay_text, f"{mwhere}/delay"), f"{mwhere}/delay", kind="time")
    length = v.checked(_motor_number(v, motor, "length", mwhere), f"{mwhere}/length")
    diameter = v.checked(_motor_number(v, motor, "diameter", mwhere), f"{mwhere}/diameter")
    return MotorUse(c, " ".join((motor.findtext("manufacturer") or "").split()), designation, delay, length,
                    diameter, overhang, tuple(cluster_points(v, c)), ignition)


def _motor_number(v: Values, motor, tag: str, where: str) -> float:
    text = (motor.findtext(tag) or "").strip()
    return v.parse(text, f"{where}/{tag}") if text else 0.0


def motors_for(rocket: Component, layout: Layout, v: Values, config: OrkMotorConfiguration) -> list[MotorUse]:
    """Every motor the configuration puts in a mount, in document order."""
    uses: list[MotorUse] = []
    for c in walk(rocket):
        mm = c.elem.find("motormount")
        if mm is None or id(c) not in layout.front:
            continue
        try:
            use = _motor_use(v, c, mm, config)
        except Skip:
            continue
        if use is not None:
            uses.append(use)
    return uses


@dataclass(frozen=True)
class LibraryMotor:
    """What the motor library says about a motor: the name to write (a curve's file name
    when another curve of the motor than the library's choice is used), its length and
    loaded mass (None when it is not in the library, with the reason), and a note."""

    name: str | None
    length: float | None = None
    loaded_mass: float | None = None
    delays: str = ""
    reason: str = ""
    note: str = ""


#: OpenRocket's stored burnout comes at the curve's last point: a curve whose burn time
#: agrees with it to this (s) is taken to be the curve OpenRocket flew.
BURN_TIME_MATCH_S = 0.002


def look_up(use: MotorUse, search_dirs: list | None = None, burn_time: float | None = None) -> LibraryMotor:
    """Find ``use`` in rocketsim's motor library by manufacturer + designation.

    The file stores no thrust curve (only its manufacturer, designation, delay and length), and the library may hold several curves
    of one motor (ThrustCurve.org's Estes B4 files differ by 19 % in impulse, 4.29 and 5.09
    N·s). When OpenRocket's stored simulation gives the motor's burn time (``burn_time``,
    s: burnout minus ignition, at the curve's last point), the library's choice stands if
    its burn time agrees to :data:`BURN_TIME_MATCH_S`; otherwise a curve of the same motor
    that does agree is used, written by its file name."""
    from rocketsim.motors.library import catalogue, find_entry, load_entry

    try:
        entry = find_entry(use.name, search_dirs=search_dirs, source="motor library")
        best = entry
        if burn_time is not None and burn_time > 0.0 and abs(entry.burn_time_s - burn_time) > BURN_TIME_MATCH_S:
            same = [e for e in catalogue(search_dirs).entries if e.motor == entry.motor and e.maker == entry.maker
                    and abs(e.burn_time_s - burn_time) <= BURN_TIME_MATCH_S]
            best = same[0] if same else entry
        motor = load_entry(best)
    except InputError as exc:
        return LibraryMotor(None, reason="; ".join(p.message for p in exc.problems))
    if best is entry:
        return LibraryMotor(use.name, motor.length_m, motor.loaded_mass_kg, motor.delays)
    name = best.file.rsplit(".", 1)[0]
    note = (f"motor {use.name}: the library's curve {entry.file} burns {entry.burn_time_s:.2f} s, OpenRocket's stored "
            f"flight {burn_time:.2f} s; the curve {best.file} ({best.burn_time_s:.2f} s, {best.total_impulse_ns:.2f} N·s) is used")
    return LibraryMotor(name, motor.length_m, motor.loaded_mass_kg, motor.delays, note=note)


def radial_groups(offsets: tuple[tuple[float, float], ...], axis_offset: float = 0.0) -> list[tuple[int, float]]:
    """Cluster tube centres grouped by distance from the rocket axis (to 1 µm): (count, radius m)."""
    groups: dict[float, list[float]] = {}
    for x, y in offsets:
        r = math.hypot(x, y + axis_offset)
        groups.setdefault(round(r, 6), []).append(r)
    return sorted(((len(rs), sum(rs) / len(rs)) for rs in groups.values()), key=lambda g: g[1])
