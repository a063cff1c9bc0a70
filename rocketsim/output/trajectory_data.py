"""What ``trajectory.png`` draws of a flight, as plain data (positions and names).

:func:`trajectory_data` takes it from a :class:`~rocketsim.flight.fly.FlightResult` in the
process that flew; :mod:`rocketsim.output.plots` draws from it. The plot helper process of
``rocketsim fly`` receives only this (pickled), so it draws without importing the
flight's modules (the configurations, the aerodynamics, the kernel's inputs) at all.
Positions are in the world frame, m from the pad (x east, y north, z up).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from rocketsim.flight.events import EventKind
from rocketsim.output.flight_curves import leg_roles


@dataclass(frozen=True)
class PathSegment:
    """One phase of a leg: its name (``rail``, ``powered``, ``ascent``, ``drogue``, …) and
    the positions of its samples, (n, 3) m."""

    name: str
    positions: np.ndarray


@dataclass(frozen=True)
class PathLeg:
    """One leg (a stack or a stage): its name, its configuration's name, its phases and
    the positions of its apogee and landing (None where it reached neither)."""

    name: str
    config_name: str
    segments: tuple[PathSegment, ...]
    apogee: np.ndarray | None
    ground: np.ndarray | None


@dataclass(frozen=True)
class TrajectoryData:
    """The legs drawn and the figure's words: ``roles`` maps a leg's name to (is a stack,
    order), as :func:`rocketsim.output.flight_curves.leg_roles`."""

    legs: tuple[PathLeg, ...]
    roles: dict[str, tuple[bool, int]]
    is_staged: bool
    mission_name: str
    declination_deg: float
    bearing_deg: float
    ballistic_failure: bool


def _position(leg, kind: EventKind) -> np.ndarray | None:
    event = leg.event(kind)
    return None if event is None else np.asarray(event.position, dtype=float).copy()


def trajectory_data(result) -> TrajectoryData:
    """The :class:`TrajectoryData` of a FlightResult (a copy: nothing refers back to it)."""
    legs = tuple(
        PathLeg(leg.name, leg.config.name,
                tuple(PathSegment(s.name, np.ascontiguousarray(s.y[:, 0:3], dtype=float)) for s in leg.segments),
                _position(leg, EventKind.APOGEE), _position(leg, EventKind.GROUND))
        for leg in result.legs)
    return TrajectoryData(legs, leg_roles(result), bool(result.is_staged), result.mission_name,
                          float(result.declination_deg), float(result.bearing_deg), bool(result.ballistic_failure))

