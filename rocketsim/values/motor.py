"""Rocket motors: a thrust curve with its masses, and where it sits in the rocket.

A :class:`Motor` is plain data read from a RASP ``.eng`` or RockSim ``.rse`` file (see
``rocketsim.formats.eng`` / ``rocketsim.formats.rse``). Its time grid starts at t = 0 s
(ignition) with the thrust the file gives there (0 N when the file's first point is
later). ``mass_kg`` is the total motor mass (casing + remaining propellant) at each
time point; by default it follows the toolbox's ``impulse_and_mass`` rule (manual §10):
propellant is ejected in proportion to the impulse delivered.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np


def impulse_and_mass(time_s: np.ndarray, thrust_n: np.ndarray, propellant_mass_kg: float) -> tuple[np.ndarray, float]:
    """Propellant mass remaining at each time, and the total impulse (manual §10).

    Mass ejected is proportional to impulse delivered; impulse is integrated with the
    trapezoid rule between the given points. Returns ``(propellant_remaining_kg, I_Ns)``:
    the remaining propellant starts at ``propellant_mass_kg`` and ends at exactly 0.
    """
    t = np.asarray(time_s, dtype=float)
    f = np.asarray(thrust_n, dtype=float)
    segment = 0.5 * (f[1:] + f[:-1]) * np.diff(t)
    cumulative = np.concatenate(([0.0], np.cumsum(segment)))
    total = float(cumulative[-1])
    if total <= 0.0:
        return np.full_like(t, propellant_mass_kg), 0.0
    remaining = propellant_mass_kg * (1.0 - cumulative / total)
    remaining[-1] = 0.0
    return remaining, total


#: Fraction of the peak thrust that starts and ends the standard burn time (NFPA 1125's
#: 5 %, as ThrustCurve.org applies it).
BURN_TIME_CUTOFF = 0.05


def standard_burn_window(time_s: np.ndarray, thrust_n: np.ndarray, cutoff: float = BURN_TIME_CUTOFF) -> tuple[float, float]:
    """(start, end) of the standard burn, s: where the thrust first reaches ``cutoff`` × peak
    and where it last drops below it, interpolated linearly between points (a curve that
    starts above the threshold, or after zero-thrust points only, is taken to rise from
    (0, 0), as ThrustCurve.org's analysis does).
    A curve of fewer than three points, or with no thrust, burns from 0 to its last point."""
    t = np.asarray(time_s, dtype=float)
    f = np.asarray(thrust_n, dtype=float)
    if len(t) == 0:
        return 0.0, 0.0
    peak = float(np.max(f))
    if peak <= 0.0 or len(t) < 3:
        return 0.0, float(t[-1])
    level = cutoff * peak
    if level <= 0.0:  # a peak so small that 5 % of it underflows to zero: no burn to find
        return 0.0, float(t[-1])
    above = np.flatnonzero(f >= level)
    first, last = int(above[0]), int(above[-1])
    if first == 0 or not np.any(f[:first] > 0.0):
        # only zero thrust before: the rise is taken from (0, 0), as ThrustCurve.org drops
        # leading zero-thrust points
        start = float(t[first]) * level / float(f[first])
    else:
        t0, f0, t1, f1 = t[first - 1], f[first - 1], t[first], f[first]
        start = float(t0 + (t1 - t0) * (level - f0) / (f1 - f0))
    if last == len(t) - 1:
        end = float(t[-1])
    else:
        t0, f0, t1, f1 = t[last], f[last], t[last + 1], f[last + 1]
        end = float(t0 + (t1 - t0) * (f0 - level) / (f0 - f1))
    return start, end


#: The window (s) of a motor's *initial thrust*: its mean thrust over the first 0.5 s, "more
#: useful than the average thrust for determining how heavy a rocket the motor can safely
#: lift, especially for long-burn motors" (ThrustCurve.org, "Motor Statistics").
INITIAL_THRUST_S = 0.5


def initial_thrust_n(time_s: np.ndarray, thrust_n: np.ndarray, window_s: float = INITIAL_THRUST_S) -> float:
    """Mean thrust (N) over the first ``window_s`` s of the curve (the whole burn when it is
    shorter): the exact integral of the piecewise-linear curve divided by the window."""
    t = np.asarray(time_s, dtype=float)
    end = min(window_s, float(t[-1])) if len(t) else 0.0
    if end <= 0.0:
        return 0.0
    inside = t[(t > 0.0) & (t < end)]
    grid = np.concatenate(([0.0], inside, [end]))
    f = np.interp(grid, t, np.asarray(thrust_n, dtype=float))
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(grid)) / end)


@dataclass(frozen=True, eq=False)
class Motor:
    """A motor's thrust curve and masses (SI units).

    ``code`` is the motor designation as printed in the file ("K660", "J350W-L");
    ``time_s``, ``thrust_n`` and ``mass_kg`` are equally long arrays starting at t = 0;
    ``mass_kg`` is the *total* motor mass (loaded at t = 0, dry at burnout).
    """

    code: str
    manufacturer: str
    diameter_m: float
    length_m: float
    loaded_mass_kg: float
    propellant_mass_kg: float
    time_s: np.ndarray
    thrust_n: np.ndarray
    mass_kg: np.ndarray
    delays: str = ""
    source: str = ""
    comments: tuple[str, ...] = field(default_factory=tuple)

    @property
    def dry_mass_kg(self) -> float:
        """Burnt-out motor mass in kg."""
        return self.loaded_mass_kg - self.propellant_mass_kg

    @property
    def total_impulse_ns(self) -> float:
        """Total impulse in N·s, trapezoid rule over the curve."""
        return float(np.sum(0.5 * (self.thrust_n[1:] + self.thrust_n[:-1]) * np.diff(self.time_s)))

    @property
    def burn_time_s(self) -> float:
        """Time of the last point of the curve (thrust falls to 0 there), in s."""
        return float(self.time_s[-1])

    @property
    def standard_burn_time_s(self) -> float:
        """The burn time as ThrustCurve.org states it, in s: from the moment the thrust first
        rises to :data:`BURN_TIME_CUTOFF` of its peak to the moment it last falls below it,
        each found by linear interpolation between the curve's points (the NFPA 1125 5 %
        threshold; thrustcurve.org/info/motorstats.html). Shorter than :attr:`burn_time_s`
        by the ignition rise and the slow tail-off."""
        start, end = standard_burn_window(self.time_s, self.thrust_n)
        return end - start

    @property
    def average_thrust_n(self) -> float:
        """Average thrust as ThrustCurve.org publishes it, in N: the total impulse (the whole
        curve) divided by :attr:`standard_burn_time_s` (thrustcurve.org/info/motorstats.html:
        "dividing the total [impulse] over the normalized burn time — within the 5 %
        threshold"). This is the number a motor's designation carries (the 261 of 2021K261):
        dividing by the time to the curve's last point instead would give 226 N there, the
        long tail-off counted as burning."""
        burn = self.standard_burn_time_s
        return self.total_impulse_ns / burn if burn > 0 else 0.0

    @property
    def peak_thrust_n(self) -> float:
        """Largest thrust on the curve, in N."""
        return float(np.max(self.thrust_n))


IgnitionEvent = Literal["launch", "burnout", "separation", "time"]


@dataclass(frozen=True)
class Ignition:
    """When a motor lights: ``delay`` s after ``event`` (docs/mission.md,
    ``rocket.motor.ignition``).

    * ``"launch"``: lift-off (flight time 0);
    * ``"burnout"``: the burnout of the stage below (its last motor out); for the bottom
      stage, of its own motors lit at launch (an air-start);
    * ``"separation"``: the separation of the stage below from this motor's stage;
    * ``"time"``: flight time 0 + ``delay``.
    """

    event: IgnitionEvent = "launch"
    delay: float = 0.0


@dataclass(frozen=True)
class MotorMount:
    """A motor (or a cluster of ``count`` identical motors) placed in a stage.

    ``position`` is nose tip → motor's forward end, in m. A cluster's motors sit
    ``radial_position`` m from the axis at angles 2πk/count (k = 0 … count−1, the first on
    the body's +x axis); a single motor with a radial position is off-axis. ``ejection_delay``
    is the ejection charge's delay in s after burnout (None: not given; ``inf``: plugged).
    """

    motor: Motor
    position: float
    count: int = 1
    radial_position: float = 0.0
    ignition: Ignition = field(default_factory=Ignition)
    ejection_delay: float | None = None

    @property
    def loaded_mass_kg(self) -> float:
        """Loaded mass of all ``count`` motors, kg."""
        return self.count * self.motor.loaded_mass_kg

    @property
    def label(self) -> str:
        """``"3 × Cesaroni K660"`` or ``"Cesaroni K660"``."""
        name = f"{self.motor.manufacturer} {self.motor.code}".strip()
        return f"{self.count} × {name}" if self.count > 1 else name
