"""``deliver(mission, target)``: the rail setting that lands the rocket on a target
(manual §3.6 ``rocketflight_delivery``; §3.7 for two stages, where the upper stage's
landing is the one aimed).

Method. The landing point L (m east, north of the pad) is a smooth function of the rail's
tilt vector u = δ·(sin β, cos β) (degrees; see :mod:`rocketsim.deliver.linear`), close to
linear over the ±20° a range allows. The solver flies the start setting, measures the
2×2 Jacobian dL/du by forward differences (one extra flight per component), then takes
Newton steps on L(u) − target, updating the Jacobian with Broyden's secant formula from
every later flight instead of spending more flights on differences. Each Newton step is
the minimiser of the linear model over the disk |u| ≤ δmax, so a declination above the
limit is never proposed; a step that does not reduce the miss is rejected and the next
one is limited to half its length (backtracking from the best point so far).

A target outside the reachable area shows itself as steps pinned to the disk's edge that
no longer reduce the miss; the solver then stops with :class:`DeliveryError` giving the
closest landing found and its setting, rather than spending the remaining flights.

Every flight is the full simulation (:func:`rocketsim.flight.fly.fly`), and every flight,
including the Jacobian's, counts in ``iterations`` and appears in ``history``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from rocketsim.deliver.linear import broyden_update, clip_to_disk, constrained_solve, rail_setting, tilt_vector
from rocketsim.errors import DeliveryError, InputError, Problem, SimulationError
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import FlightResult, PreparedMission, fly, prepare
from rocketsim.values.mission import Mission

#: Forward-difference step of the first Jacobian, degrees of tilt. Large enough that the
#: difference is a secant over the range the Newton step will cover (the landing map is
#: gently curved), small against the usual 20° limit.
FD_STEP_DEG = 2.0
#: A pinned step that improves the miss by less than this fraction (or by less than the
#: tolerance) counts as a stall; this many stalls in a row mean the target is out of reach.
STALL_FRACTION = 0.02
STALLS_TO_GIVE_UP = 2
#: Shortest step worth flying, degrees of tilt.
MIN_STEP_DEG = 1e-4


@dataclass(frozen=True)
class Iteration:
    """One flight of the search: the rail setting (degrees), where the rocket (the upper
    stage of a staged mission) landed, in m east and north of the pad, and the miss
    distance to the target in m (NaN landing and miss when the flight did not land)."""

    declination: float
    bearing: float
    landing_x: float
    landing_y: float
    miss: float


@dataclass(frozen=True, eq=False)
class DeliveryResult:
    """The rail setting found (degrees), the flights used, the final miss (m), the landing
    point (m east, north of the pad), the flight at that setting, and every flight tried."""

    declination_deg: float
    bearing_deg: float
    iterations: int
    miss_distance_m: float
    landing: tuple[float, float]
    flight: FlightResult
    history: tuple[Iteration, ...]


@dataclass(frozen=True, eq=False)
class _Sample:
    tilt: np.ndarray
    landing: np.ndarray | None
    miss: float
    flight: FlightResult


def landing_point(result: FlightResult) -> np.ndarray | None:
    """Ground contact (east, north) in m of the flight, or of its upper stage when staged;
    None when that leg did not reach the ground."""
    leg = result.leg(result.stage_names[0]) if result.is_staged else result.legs[0]  # the top stage
    if leg.abort:
        return None
    ground = leg.event(EventKind.GROUND)
    return None if ground is None else np.array(ground.position[:2], dtype=float)


def _check(target: tuple[float, float], tolerance_m: float, max_iter: int, max_declination_deg: float) -> None:
    problems = []
    if len(target) != 2 or not all(math.isfinite(float(v)) for v in target):
        problems.append(("target", f"must be two finite numbers (m east, north), got {target!r}"))
    if not (tolerance_m > 0.0 and math.isfinite(tolerance_m)):
        problems.append(("tolerance", f"must be > 0 m, got {tolerance_m}"))
    if max_iter < 1:
        problems.append(("max_iter", f"must be at least 1, got {max_iter}"))
    if not (0.0 < max_declination_deg < 90.0):
        problems.append(("max_declination", f"must be between 0 and 90 degrees, got {max_declination_deg}"))
    if problems:
        raise InputError(tuple(Problem("deliver", where, message) for where, message in problems))


class _Search:
    """The flights of one delivery: flies tilt vectors, keeps the history and the best."""

    def __init__(self, prepared: PreparedMission, target: np.ndarray, max_dec: float,
                 callback: Callable[[Iteration], None] | None) -> None:
        self.prepared = prepared
        self.target = target
        self.max_dec = max_dec
        self.callback = callback
        self.history: list[Iteration] = []
        self.best: _Sample | None = None

    def fly(self, tilt: np.ndarray) -> _Sample:
        tilt = clip_to_disk(tilt, self.max_dec)
        dec, bea = rail_setting(tilt, self.max_dec)
        result = fly(self.prepared, declination_deg=dec, bearing_deg=bea)
        landing = landing_point(result)
        miss = math.inf if landing is None else float(np.linalg.norm(landing - self.target))
        x, y = (math.nan, math.nan) if landing is None else (float(landing[0]), float(landing[1]))
        it = Iteration(dec, bea, x, y, miss if landing is not None else math.nan)
        self.history.append(it)
        if self.callback is not None:
            self.callback(it)
        sample = _Sample(tilt, landing, miss, result)
        if landing is not None and (self.best is None or miss < self.best.miss):
            self.best = sample
        return sample

    def result(self) -> DeliveryResult:
        best = self.best
        assert best is not None and best.landing is not None
        dec, bea = rail_setting(best.tilt, self.max_dec)
        return DeliveryResult(dec, bea, len(self.history), best.miss, (float(best.landing[0]), float(best.landing[1])),
                              best.flight, tuple(self.history))

    def failure(self, why: str) -> DeliveryError:
        best = self.result()
        tx, ty = self.target
        return DeliveryError(
            f"{why}: target ({tx:.1f}, {ty:.1f}) m east, north of the pad; closest landing found "
            f"({best.landing[0]:.1f}, {best.landing[1]:.1f}) m, {best.miss_distance_m:.1f} m from the target, "
            f"at declination {best.declination_deg:.2f}°, bearing {best.bearing_deg:.1f}° "
            f"({best.iterations} flights)",
            best=best,
        )


def _initial_jacobian(search: _Search, start: _Sample, tol: float, max_iter: int) -> np.ndarray | None:
    """Forward-difference Jacobian dL/du (m per degree) at ``start``: one flight per tilt
    component, stepping inward where the outward step would cross the disk's edge. None
    when a flight lands within tolerance (or the flight budget runs out) on the way."""
    assert start.landing is not None
    tilts = np.zeros((2, 2))  # columns: the tilt changes really flown (after clipping)
    moves = np.zeros((2, 2))  # columns: the landing changes they caused
    for k in range(2):
        if len(search.history) >= max_iter:
            return None
        step = np.zeros(2)
        step[k] = FD_STEP_DEG if search.max_dec > 2.0 * FD_STEP_DEG else 0.5 * search.max_dec
        if np.linalg.norm(start.tilt + step) > search.max_dec:
            step = -step
        sample = search.fly(start.tilt + step)
        if sample.landing is None:
            raise SimulationError(f"delivery: the flight at tilt {sample.tilt.round(3).tolist()}° did not land: "
                                  f"{sample.flight.abort}")
        if sample.miss <= tol:
            return None
        tilts[:, k] = sample.tilt - start.tilt
        moves[:, k] = sample.landing - start.landing
    # J·ΔT = ΔL for the steps actually flown: on the disk's edge a step may have been
    # clipped, so divide by what was flown, not by what was asked for.
    if abs(np.linalg.det(tilts)) < 1e-12:
        return None
    return moves @ np.linalg.inv(tilts)


def deliver(
    mission_or_prepared: Mission | PreparedMission,
    target: tuple[float, float],
    tolerance_m: float = 10.0,
    max_iter: int = 20,
    max_declination_deg: float = 20.0,
    callback: Callable[[Iteration], None] | None = None,
) -> DeliveryResult:
    """Find the rail declination and bearing (degrees) that land the rocket — the upper
    stage of a staged mission — within ``tolerance_m`` of ``target`` (m east, north of the
    pad), using at most ``max_iter`` flights and never a declination above
    ``max_declination_deg``.

    The search starts from the mission's own rail setting (clipped to the limit).
    ``callback`` receives each :class:`Iteration` as its flight finishes (progress
    display). Raises :class:`DeliveryError` (with ``best`` = the closest
    :class:`DeliveryResult`) when the target is out of reach or the budget runs out,
    :class:`SimulationError` when the starting flight does not land.
    """
    _check(target, tolerance_m, max_iter, max_declination_deg)
    prepared = mission_or_prepared if isinstance(mission_or_prepared, PreparedMission) else prepare(mission_or_prepared)
    launch = prepared.mission.launch
    search = _Search(prepared, np.array([float(target[0]), float(target[1])]), float(max_declination_deg), callback)

    start = search.fly(tilt_vector(launch.declination, launch.bearing))
    if start.landing is None:
        raise SimulationError(f"delivery: the flight at the mission's rail setting did not land: {start.flight.abort}")
    if start.miss <= tolerance_m:
        return search.result()
    jac = _initial_jacobian(search, start, tolerance_m, max_iter)
    if jac is None:
        if search.best is not None and search.best.miss <= tolerance_m:
            return search.result()
        raise search.failure(f"no landing within {tolerance_m:g} m after {max_iter} flights")

    # The linear model L(u) ≈ L(best) + J (u − u_best) is anchored at the best flight so far.
    trust = 2.0 * search.max_dec  # the whole disk: the landing map is nearly linear
    stalls = 0
    while len(search.history) < max_iter:
        best = search.best
        assert best is not None and best.landing is not None
        rhs = search.target - best.landing + jac @ best.tilt
        aim, pinned = constrained_solve(jac, rhs, search.max_dec)
        step = aim - best.tilt
        length = float(np.linalg.norm(step))
        if length > trust:
            step *= trust / length
            length = trust
        predicted = float(np.linalg.norm(jac @ aim - rhs))  # the model's miss at the aim point, m
        if pinned and predicted > tolerance_m and length * float(np.linalg.norm(jac, 2)) < tolerance_m:
            # On the edge, and the step could not move the landing by a tolerance: the
            # closest reachable point is where we are, and it is not close enough.
            raise search.failure(f"target out of reach with declination ≤ {search.max_dec:g}°")
        if length < MIN_STEP_DEG:
            if pinned:
                raise search.failure(f"target out of reach with declination ≤ {search.max_dec:g}°")
            raise search.failure(f"no progress towards the target (within {tolerance_m:g} m)")
        sample = search.fly(best.tilt + step)
        if sample.landing is None:  # did not land: keep the model, shorten the step
            trust = 0.5 * length
            continue
        jac = broyden_update(jac, sample.tilt - best.tilt, sample.landing - best.landing)
        if sample.miss <= tolerance_m:
            return search.result()
        gain = best.miss - sample.miss
        trust = max(trust, 2.0 * length) if gain > 0.0 else 0.5 * length
        on_edge = pinned and float(np.linalg.norm(sample.tilt)) >= search.max_dec * (1.0 - 1e-9)
        if on_edge and gain < max(tolerance_m, STALL_FRACTION * best.miss):
            stalls += 1
            if stalls >= STALLS_TO_GIVE_UP:
                raise search.failure(f"target out of reach with declination ≤ {search.max_dec:g}°")
        else:
            stalls = 0
    raise search.failure(f"no landing within {tolerance_m:g} m after {max_iter} flights")
