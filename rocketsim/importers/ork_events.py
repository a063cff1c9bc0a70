"""Recovery deployment, stage separation and the stored simulations' launch conditions.

* Deployment: a parachute or streamer carries its default
  ``deployevent`` (``launch``, ``ejection``, ``apogee``, ``altitude``,
  ``lowerstageseparation``, ``never``), ``deployaltitude`` (m above the site, used by
  ``altitude``) and ``deploydelay`` (s); a ``<deploymentconfiguration configid>`` for the
  configuration flown replaces them. Defaults: ejection, 200 m, 0 s.
* Separation (§10): a booster stage (number > 0) or booster set carries
  ``separationevent`` (``launch``, ``ignition``, ``burnout``, ``ejection``,
  ``upperignition``, ``altitudeascending``, ``apogee``, ``altitudedescending``, ``never``),
  ``separationaltitude`` and ``separationdelay``; a ``<separationconfiguration>`` for the
  configuration wins. Defaults: ejection, 0 s.
* Simulations (§11): each ``<simulation>``'s ``<conditions>``: the configuration flown,
  rod length (m), angle from vertical and direction (deg, azimuth toward which the rod
  leans; replaced by the wind's direction when ``launchintowind``), the average wind
  (m/s, direction it blows FROM in **radians**), site altitude (m ASL), latitude and
  longitude (deg), the atmosphere model; and ``<flightdata maxaltitude=…>``.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from rocketsim.importers.ork_tree import Component, Values

DEPLOY_EVENTS = ("launch", "ejection", "apogee", "altitude", "lowerstageseparation", "never")
SEPARATION_EVENTS = ("launch", "ignition", "burnout", "ejection", "upperignition", "altitudeascending", "apogee",
                     "altitudedescending", "never")


@dataclass(frozen=True)
class Trigger:
    """An OpenRocket event with its altitude (m above the site) and delay (s)."""

    event: str
    altitude: float
    delay: float


def _trigger(v: Values, elem: ET.Element, where: str, prefix: str, events: tuple[str, ...], default: Trigger) -> Trigger:
    text = (elem.findtext(f"{prefix}event") or "").strip().lower().replace("_", "")
    event = text or default.event
    if event not in events:
        raise v.fail(f"{where}/{prefix}event", f"unknown event {text[:30]!r} (expected one of {', '.join(events)})")
    values = []
    for tag, kind, fallback in ((f"{prefix}altitude", "altitude", default.altitude), (f"{prefix}delay", "time", default.delay)):
        raw = (elem.findtext(tag) or "").strip()
        values.append(v.checked(v.parse(raw, f"{where}/{tag}"), f"{where}/{tag}", kind=kind, minimum=None if kind == "altitude" else 0.0)
                      if raw else fallback)
    return Trigger(event, values[0], values[1])


def _configured(v: Values, c: Component, block: str, prefix: str, events: tuple[str, ...], default: Trigger,
                configid: str | None) -> Trigger:
    base = _trigger(v, c.elem, c.where, prefix, events, default)
    for elem in c.elem.findall(block):
        if configid is not None and (elem.get("configid") or "").strip() == configid:
            return _trigger(v, elem, f"{c.where}/{block}", prefix, events, base)
    return base


def deployment(v: Values, c: Component, configid: str | None) -> Trigger:
    """When the recovery device ``c`` opens in configuration ``configid``."""
    return _configured(v, c, "deploymentconfiguration", "deploy", DEPLOY_EVENTS, Trigger("ejection", 200.0, 0.0), configid)


def separation(v: Values, c: Component, configid: str | None) -> Trigger:
    """When the stage or booster set ``c`` separates in configuration ``configid``."""
    return _configured(v, c, "separationconfiguration", "separation", SEPARATION_EVENTS, Trigger("ejection", 200.0, 0.0), configid)


@dataclass(frozen=True)
class Simulation:
    """One stored simulation: its 1-based index, name, status, configuration and
    conditions (SI; angles in degrees, the wind's FROM direction converted to degrees)."""

    index: int
    name: str
    status: str
    configid: str
    rod_length: float
    rod_angle: float
    rod_direction: float
    into_wind: bool | None
    wind_speed: float
    wind_from_deg: float
    turbulence: float
    wind_model: str
    site_altitude: float
    latitude: float | None
    longitude: float | None
    atmosphere: str
    base_temperature: float | None
    base_pressure: float | None
    max_altitude: float | None

    @property
    def bearing(self) -> float:
        """The rod's azimuth (deg): into the wind when OpenRocket was told so."""
        return self.wind_from_deg % 360.0 if self.into_wind else self.rod_direction


def _num(v: Values, elem: ET.Element | None, tag: str, where: str, default: float | None, kind: str = "length",
         minimum: float | None = None) -> float | None:
    raw = (elem.findtext(tag) or "").strip() if elem is not None else ""
    if not raw:
        return default
    return v.checked(v.parse(raw, f"{where}/{tag}"), f"{where}/{tag}", kind=kind, minimum=minimum)


def simulations(root: ET.Element, v: Values) -> list[Simulation]:
    out: list[Simulation] = []
    for i, sim in enumerate(root.findall("simulations/simulation")):
        where = f"simulations/simulation[{i + 1}]"
        cond = sim.find("conditions")
        cw = f"{where}/conditions"
        wind = cond.find("wind[@model='average']") if cond is not None else None
        speed = _num(v, wind, "speed", cw + "/wind", None, "ratio", 0.0)
        if speed is None:
            speed = _num(v, cond, "windaverage", cw, 2.0, "ratio", 0.0)
        direction = _num(v, wind, "direction", cw + "/wind", None, "angle")
        if direction is None:
            direction = _num(v, cond, "winddirection", cw, math.pi / 2.0, "angle")  # default π/2: from the east
        atmosphere = cond.find("atmosphere") if cond is not None else None
        into = (cond.findtext("launchintowind") or "").strip().lower() if cond is not None else ""
        flight = sim.find("flightdata")
        max_alt = None
        if flight is not None and flight.get("maxaltitude") not in (None, ""):
            try:
                max_alt = float(flight.get("maxaltitude", ""))
            except ValueError:
                max_alt = None
        out.append(Simulation(
            index=i + 1,
            name=" ".join((sim.findtext("name") or f"Simulation {i + 1}").split())[:120],
            status=(sim.get("status") or "").strip().lower(),
            configid=(cond.findtext("configid") or "").strip() if cond is not None else "",
            rod_length=_num(v, cond, "launchrodlength", cw, 1.0, minimum=0.0),
            rod_angle=_num(v, cond, "launchrodangle", cw, 0.0, "angle"),
            rod_direction=_num(v, cond, "launchroddirection", cw, 90.0, "angle"),
            into_wind={"true": True, "false": False}.get(into),
            wind_speed=speed,
            wind_from_deg=math.degrees(direction),
            turbulence=_num(v, cond, "windturbulence", cw, 0.1, "ratio", 0.0),
            wind_model=(cond.findtext("windmodeltype") or "Average").strip() if cond is not None else "Average",
            site_altitude=_num(v, cond, "launchaltitude", cw, 0.0, "altitude"),
            latitude=_num(v, cond, "launchlatitude", cw, None, "angle"),
            longitude=_num(v, cond, "launchlongitude", cw, None, "angle"),
            atmosphere=(atmosphere.get("model") or "isa").strip().lower() if atmosphere is not None else "isa",
            base_temperature=_num(v, atmosphere, "basetemperature", cw + "/atmosphere", None, "ratio", 0.0),
            base_pressure=_num(v, atmosphere, "basepressure", cw + "/atmosphere", None, "ratio", 0.0),
            max_altitude=max_alt,
        ))
    return out


def stored_burn_times(root: ET.Element, sim: Simulation | None) -> dict[str, float]:
    """Burn time (s) of each motor mount as OpenRocket flew it in ``sim``: its stored
    ``burnout`` minus ``ignition`` events, by the mount's component ``id`` (events carry a
    ``source`` from file version 1.9 on; older files give nothing here)."""
    if sim is None:
        return {}
    node = root.findall("simulations/simulation")[sim.index - 1]
    lit: dict[str, float] = {}
    out: dict[str, float] = {}
    for event in node.iter("event"):
        source, kind = event.get("source") or "", event.get("type")
        try:
            t = float(event.get("time", ""))
        except ValueError:
            continue
        if not source or not math.isfinite(t):
            continue
        if kind == "ignition":
            lit.setdefault(source, t)
        elif kind == "burnout" and source in lit and source not in out:
            out[source] = t - lit[source]
    return out


def choose_simulation(sims: list[Simulation], configid: str | None, wanted: str | int | None, source: str) -> Simulation | None:
    """The simulation whose launch settings are used: ``wanted`` (1-based index or name),
    else the first up-to-date one that flies ``configid``, else any that flies it, else
    the first simulation; None when the file stores none."""
    from rocketsim.errors import InputError

    if wanted is not None:
        key = str(wanted).strip()
        for s in sims:
            if (key.isdigit() and s.index == int(key)) or s.name == key:
                return s
        listed = ", ".join(f"{s.index}: {s.name!r}" for s in sims) or "none"
        raise InputError.single(source, "--simulation", f"no simulation {wanted!r} in the design (it has: {listed})")
    flying = [s for s in sims if configid is not None and s.configid == configid]
    fresh = [s for s in flying if s.status in ("uptodate", "loaded")]
    return (fresh or flying or sims or [None])[0]
