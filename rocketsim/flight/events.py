"""Flight events as data, not printed text: what happened, when, and where."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import numpy as np


class EventKind(str, Enum):
    """The events a flight records, in the order they usually happen. A flight that
    stops early is not an event: its leg carries the cause (``Leg.abort``)."""

    RAIL_EXIT = "rail_exit"
    BURNOUT = "burnout"
    SEPARATION = "separation"
    APOGEE = "apogee"
    DROGUE = "drogue_deploy"
    MAIN = "main_deploy"
    GROUND = "ground"


@dataclass(frozen=True, eq=False)
class Event:
    """``kind`` at flight time ``time_s`` (s), position (m, world frame) and velocity (m/s)."""

    kind: EventKind
    time_s: float
    position: np.ndarray
    velocity: np.ndarray
    note: str = ""


@dataclass(frozen=True)
class Deployment:
    """A recovery device opening: which (``device`` label, ``stage`` name), on what
    ``event`` (apogee, altitude, ejection, time), and the flight time (s), altitude above
    the pad (m) and ground speed (m/s) at the trigger (``deployments`` of summary.json);
    ``airspeed_mps`` is the speed relative to the air there (the ground velocity minus the
    atmosphere's wind at that altitude: what the opening shock depends on), and
    ``vertical_mps`` the vertical velocity (m/s, positive up: a canopy opened while climbing)."""

    device: str
    stage: str
    event: str
    time_s: float
    altitude_m: float
    speed_mps: float
    airspeed_mps: float = float("nan")
    vertical_mps: float = float("nan")
