"""``fly(mission) -> FlightResult``: the toolbox's ``rocketflight`` (manual §3.1) as a function.

Builds the configurations and the atmosphere from the mission, flies them, and returns an
immutable result; nothing is printed or written. Every mission, one stage or many, flies
through the stage loop of :mod:`rocketsim.flight.staged`.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path

from rocketsim.mission.atmosphere import build_atmosphere
from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.flight.frames import launch_quaternion, rail_direction
from rocketsim.flight.inputs import NOMINAL, Perturbation
from rocketsim.flight.legs import Leg, LegSettings
from rocketsim.flight.staged import fly_stages
from rocketsim.values.mission import Mission, Site
from rocketsim.rocket.configuration import Configuration
from rocketsim.rocket.staging import leg_names, stack_name, staged_configurations
from rocketsim.warning import FlightWarning


@dataclass(frozen=True, eq=False)
class FlightResult:
    """A whole flight: its legs (one for a single stage; for a staged rocket the stacks
    from the full one up, then each stage from the top — ``combined``, ``upper``,
    ``booster`` for an unnamed two-stage rocket), the atmosphere it flew through, and its
    warnings (:class:`~rocketsim.warning.FlightWarning`).

    ``abort`` names what stopped the flight early (None when every leg landed).
    """

    mission_name: str
    legs: tuple[Leg, ...]
    atmosphere: AtmosphereTable
    site: Site
    declination_deg: float
    bearing_deg: float
    ballistic_failure: bool
    warnings: tuple[FlightWarning, ...] = ()
    stage_names: tuple[str, ...] = ()
    stack_names: tuple[str, ...] = ()
    mission_file: Path | None = None

    @property
    def abort(self) -> str | None:
        """The abort cause of the first leg that aborted (``"leg: cause"``), or None."""
        return next((f"{leg.name}: {leg.abort}" for leg in self.legs if leg.abort), None)

    @property
    def is_staged(self) -> bool:
        """True when the flight has separate stage legs."""
        return len(self.legs) > 1

    def stage_path(self, stage: str) -> list[Leg]:
        """The legs one stage flew, in order: the stacks it rode in, then its own leg."""
        if not self.is_staged:
            return [self.legs[0]]
        k = self.stage_names.index(stage)
        stacks = {name: self.leg(name) for name in self.stack_names if any(l.name == name for l in self.legs)}
        # stack_names[j] is the stack of stages 0 … n-1-j; stage k rides every stack that contains it
        n = len(self.stage_names)
        path = [stacks[name] for j, name in enumerate(self.stack_names) if n - 1 - j >= max(k, 1) and name in stacks]
        return path + [self.leg(stage)]

    def leg(self, name: str) -> Leg:
        """The leg called ``name``."""
        for leg in self.legs:
            if leg.name == name:
                return leg
        raise KeyError(name)


def mission_atmosphere(mission: Mission) -> AtmosphereTable:
    """The atmosphere table the mission's ``[atmosphere]`` produces."""
    return build_atmosphere(mission.atmosphere, mission.launch.site, mission.source_label)


@dataclass(frozen=True, eq=False)
class PreparedMission:
    """A mission with its derived tables built once, for many flights (Monte Carlo,
    delivery): the configurations by name, the nominal atmosphere, and for a staged
    rocket the name of each stack (``stack_names[k]``: stages 0 … k)."""

    mission: Mission
    configurations: dict[str, Configuration]
    atmosphere: AtmosphereTable
    stack_names: dict[int, str] = field(default_factory=dict)

    @cached_property
    def design_warnings(self) -> tuple[FlightWarning, ...]:
        """The design's own warnings, the same for every flight of it: the mission's notes
        (motor overhang, suspect inputs, …) and a CP ahead of a configuration's nose tip.
        Found once per prepared mission, not once per flight of a Monte Carlo."""
        from rocketsim.mission.plausibility import cp_warnings

        return tuple(self.mission.notes) + tuple(cp_warnings(self.configurations.values()))


def prepare(mission: Mission, atmosphere: AtmosphereTable | None = None) -> PreparedMission:
    """Build every configuration's tables and the atmosphere of ``mission`` (pure);
    ``atmosphere``, when given, is used instead of building the mission's own (a caller
    preparing the same mission with many motors builds it once)."""
    configs = staged_configurations(mission)
    stacks = {k: stack_name(mission, k) for k in range(1, len(mission.stages))}
    return PreparedMission(mission, configs, atmosphere if atmosphere is not None else mission_atmosphere(mission), stacks)


def fly(
    mission: Mission | PreparedMission,
    *,
    ballistic_failure: bool = False,
    perturbation: Perturbation = NOMINAL,
    atmosphere: AtmosphereTable | None = None,
    declination_deg: float | None = None,
    bearing_deg: float | None = None,
    tolerance: float = 1.0,
    safety_checks: bool = True,
) -> FlightResult:
    """Simulate the mission's flight and recovery.

    ``atmosphere`` replaces the mission's own (Monte Carlo passes perturbed winds);
    ``declination_deg``/``bearing_deg`` replace the rail setting (delivery);
    ``tolerance`` scales the integrator's error tolerances; ``safety_checks`` adds the
    safety warnings of :mod:`rocketsim.flight.safety` (and the design's) to the result's
    warnings (a delivery search turns them off for its trial flights). Pass a
    :class:`PreparedMission` to reuse derived tables across many flights.
    """
    prepared = mission if isinstance(mission, PreparedMission) else prepare(mission)
    mission = prepared.mission
    if atmosphere is None:
        atmosphere = prepared.atmosphere
    launch = mission.launch
    dec = launch.declination if declination_deg is None else declination_deg
    bea = launch.bearing if bearing_deg is None else bearing_deg
    # One stage is the N = 1 case of the stage loop: no stack, the top stage flies alone.
    settings = LegSettings(atmosphere, launch.site.altitude, rail_direction(dec, bea), ballistic_failure,
                           perturbation, tolerance)
    legs, warnings = fly_stages(prepared, settings, launch_quaternion(dec, bea))
    stages = leg_names(mission)
    stacks = tuple(prepared.stack_names[k] for k in sorted(prepared.stack_names, reverse=True))
    result = FlightResult(mission.name, tuple(legs), atmosphere, launch.site, dec, bea, ballistic_failure,
                          (), stages, stacks, mission.path)
    if not safety_checks:
        return replace(result, warnings=tuple(warnings))
    from rocketsim.flight.safety import safety_warnings
    found = list(prepared.design_warnings) + list(warnings) + safety_warnings(result, mission.safety)
    return replace(result, warnings=tuple(found))
