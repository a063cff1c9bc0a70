"""One row of the motor guide: a library motor and what the mission does when it flies it.

:func:`flight_figures` is the small function that reads the motor-choice figures off a
:class:`~rocketsim.flight.fly.FlightResult` (thrust-to-weight at lift-off, optimum ejection
delay, static margin at rail exit); :func:`row_of_flight` adds the figures ``fly``'s
summary gives (:func:`rocketsim.flight.summary.flight_summary`) and the flight's warnings.
Rows are frozen: the guide returns them, the CLI and the writers only read them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from rocketsim.flight.events import EventKind
from rocketsim.flight.headline import coast_apogee_time, rail_exit_margin, thrust_to_weight
from rocketsim.flight.safety import SAFETY_CODES
from rocketsim.formats.motor_delays import parse_delays
from rocketsim.values.motor import Motor, MotorMount
from rocketsim.warning import FlightWarning

#: Standard gravity, m/s² (the weight in the thrust-to-weight ratio).
G0 = 9.80665
#: Warning codes that are notes (never unsafe): a motor sticking out, a delay not sold.
NOTE_CODES = frozenset({"motor_overhang", "ejection_delay"})


def nearest_delay(motor: Motor, optimum_s: float | None) -> float | None:
    """The delay (s) the motor is sold with that is nearest ``optimum_s`` (a tie: the
    shorter); for an adjustable range (a Cesaroni ``"7-17"``) the whole second nearest it
    inside the range (:meth:`rocketsim.formats.motor_delays.Delays.nearest`). None when the
    file lists none or the optimum is unknown."""
    if optimum_s is None or not math.isfinite(optimum_s):
        return None
    return parse_delays(motor.delays, motor.manufacturer).nearest(optimum_s)


def _first(legs, kind: EventKind):
    return next((e for leg in legs for e in leg.events if e.kind == kind), None)


def flight_figures(result, mount: MotorMount, stage: str | None = None) -> dict[str, float | None]:
    """Motor-choice figures of a flight for the motor of ``mount`` (SI; None when the flight
    never got there). ``stage`` names the stage that carries it (default: the bottom one).

    * ``thrust_to_weight``: as ``fly`` reports it
      (:func:`rocketsim.flight.headline.thrust_to_weight`) for what stands on the rail;
    * ``optimum_delay_s``: the motor's burnout to the apogee of the stage that carries it,
      the ejection delay that fires the charge at the top (RASP delays count from burnout);
    * ``rail_exit_margin_cal``: static margin (x_cp − x_cg)/d_ref at rail exit, with the CP
      the kernel used there (Mach-dependent with the build-up aerodynamics).
    """
    first = result.legs[0]  # the configuration on the rail (a staged rocket's whole stack)
    config = first.config
    motor = mount.motor
    out: dict[str, float | None] = {"thrust_to_weight": thrust_to_weight(config),
                                    "optimum_delay_s": None, "rail_exit_margin_cal": None}
    name = stage if stage is not None else result.stage_names[-1]
    # the apogee the stage would coast to: a canopy opened while climbing (the mission's
    # delay too short for this motor) stops the climb early (as ``fly``'s optimum delay)
    apogee_t = coast_apogee_time(result.stage_path(name) if result.is_staged else [first])
    if apogee_t is not None:
        out["optimum_delay_s"] = float(apogee_t) - (mount.ignition.delay + motor.burn_time_s)
    out["rail_exit_margin_cal"] = rail_exit_margin(first)  # as fly's summary gives it
    return out


@dataclass(frozen=True)
class GuideRow:
    """The mission flown on one library motor (SI units; None: not reached or not known).

    ``status`` is ``"ok"`` (landed), ``"failed"`` (the flight stopped early: ``reason``) or
    ``"refused"`` (the motor cannot sit in the rocket: ``reason``). ``warnings`` are the
    flight's safety warnings (the ones ``fly`` raises, docs/safety.md), ``notes`` the rest
    (``motor_overhang``, ``ejection_delay``, ...). ``delay_s`` is the delay the motor is
    sold with nearest the optimum; ``delays`` the file's list as written.
    """

    file: str
    manufacturer: str
    designation: str
    code: str
    impulse_class: str
    diameter_mm: float
    length_mm: float
    total_impulse_ns: float
    position_m: float
    status: str = "ok"
    reason: str = ""
    apogee_m: float | None = None
    max_speed_mps: float | None = None
    max_mach: float | None = None
    rail_exit_speed_mps: float | None = None
    thrust_to_weight: float | None = None
    rail_exit_margin_cal: float | None = None
    optimum_delay_s: float | None = None
    delay_s: float | None = None
    delays: str = ""
    landing_distance_m: float | None = None
    warnings: tuple[FlightWarning, ...] = field(default_factory=tuple)
    notes: tuple[FlightWarning, ...] = field(default_factory=tuple)

    @property
    def safe(self) -> bool:
        """True for a flight that landed with no safety warning."""
        return self.status == "ok" and not self.warnings

    @property
    def label(self) -> str:
        """``Cesaroni K660``."""
        return f"{self.manufacturer} {self.code}".strip()

    def codes(self) -> list[str]:
        """The safety codes, each once, in order."""
        return list(dict.fromkeys(w.code for w in self.warnings))

    def as_dict(self) -> dict:
        """JSON-ready form (warnings and notes as ``{code, message}``)."""
        out = {name: getattr(self, name) for name in self.__dataclass_fields__ if name not in ("warnings", "notes")}
        out["safe"] = self.safe
        out["warnings"] = [w.as_dict() for w in self.warnings]
        out["notes"] = [w.as_dict() for w in self.notes]
        return out


def split_warnings(found) -> tuple[tuple[FlightWarning, ...], tuple[FlightWarning, ...]]:
    """(safety warnings, notes) of a flight's warnings: a safety code (docs/safety.md) that is
    not one of :data:`NOTE_CODES` is a warning, anything else a note."""
    warnings = tuple(w for w in found if w.code in SAFETY_CODES and w.code not in NOTE_CODES)
    notes = tuple(w for w in found if w not in warnings)
    return warnings, notes


def _number(value) -> float | None:
    return None if value is None else float(value)


def row_of_flight(base: GuideRow, result, mount: MotorMount, stage: str | None = None,
                  extra_notes: tuple[FlightWarning, ...] = ()) -> GuideRow:
    """``base`` (the motor's identity) completed with ``result``'s figures for the motor of
    ``mount`` in ``stage``. Apogee, speeds and landing are the top stage's, as the top level
    of ``fly``'s summary gives them (a single stage's own)."""
    from dataclasses import replace

    from rocketsim.flight.summary import flight_summary

    summary = flight_summary(result)
    figures = flight_figures(result, mount, stage)
    path = result.stage_path(result.stage_names[0]) if result.is_staged else [result.legs[0]]
    apogee = _first(path, EventKind.APOGEE)
    ground = _first(path, EventKind.GROUND)
    rail = _first(path, EventKind.RAIL_EXIT)
    warnings, notes = split_warnings(result.warnings)
    motor = mount.motor
    return replace(
        base,
        status="failed" if result.abort else "ok",
        reason=result.abort or "",
        apogee_m=None if apogee is None else float(apogee.position[2]),
        max_speed_mps=_number(summary.get("max_speed_mps")),
        max_mach=_number(summary.get("max_mach")),
        rail_exit_speed_mps=None if rail is None else float(np.linalg.norm(rail.velocity)),
        thrust_to_weight=figures["thrust_to_weight"],
        rail_exit_margin_cal=figures["rail_exit_margin_cal"],
        optimum_delay_s=figures["optimum_delay_s"],
        delay_s=nearest_delay(motor, figures["optimum_delay_s"]),
        landing_distance_m=None if ground is None else float(math.hypot(ground.position[0], ground.position[1])),
        warnings=warnings,
        notes=notes + tuple(extra_notes),
    )


def sort_rows(rows, target_apogee_m: float | None = None) -> tuple[GuideRow, ...]:
    """Rows by apogee, lowest first, or by closeness to ``target_apogee_m``; the motors
    without an apogee (failed, refused) last, by impulse."""
    def key(row: GuideRow):
        if row.apogee_m is None:
            return (1, row.total_impulse_ns, row.label)
        first = abs(row.apogee_m - target_apogee_m) if target_apogee_m is not None else row.apogee_m
        return (0, first, row.label)

    return tuple(sorted(rows, key=key))
