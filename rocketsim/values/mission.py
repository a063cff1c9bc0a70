"""The validated mission model: frozen dataclasses of SI floats (docs/mission.md; its place
in the layers: docs/architecture.md).

``rocketsim.mission.loader.load_mission`` builds a :class:`Mission` from a TOML file;
scripts may also build one directly. Every flight function takes these objects and
nothing else from the mission file.

Angles are in degrees here because that is how users state them (declination from the
vertical, bearings clockwise from true north); the flight layer converts once.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

from rocketsim.values.motor import MotorMount
from rocketsim.values.parts import Part


@dataclass(frozen=True)
class Site:
    """Launch site: latitude/longitude in degrees (optional), pad altitude ASL in m."""

    latitude: float | None = None
    longitude: float | None = None
    altitude: float = 0.0


@dataclass(frozen=True)
class Launch:
    """Launch rail: length in m, declination from vertical and bearing in degrees."""

    rail_length: float = 0.0
    declination: float = 0.0
    bearing: float = 0.0
    site: Site = field(default_factory=Site)


@dataclass(frozen=True)
class ConstantWind:
    """A constant horizontal wind of ``speed`` m/s blowing FROM ``from_deg`` (true)."""

    speed: float
    from_deg: float


@dataclass(frozen=True)
class AtmosphereSpec:
    """The ``[atmosphere]`` table: which source builds the atmosphere table (docs/atmosphere.md).

    ``file`` for single-file sources (table, f214, era5, sounding); ``files`` for
    ``metoffice`` (a mapping of role → path: u, v, p_rho, p_theta, p_surface, temperature)
    or ``pp`` (a tuple of paths). Paths are already resolved against the mission's folder.
    """

    source: str = "isa"
    file: Path | None = None
    files: dict[str, Path] | tuple[Path, ...] | None = None
    time: datetime | None = None
    wind: ConstantWind | None = None


@dataclass(frozen=True)
class AeroOverrides:
    """The aerodynamic model and optional replacements for it (``[rocket] aero``).

    ``model`` is ``"buildup"`` (the component build-up, the default) or ``"datcom"`` (the
    toolbox's Mandell/DATCOM table, manual §9). ``cd`` constant drag coefficient; ``cd_mach`` a ((Mach, Cd), ...) table, and
    ``cd_mach_power_on`` one used while the motor burns; ``cna`` per radian; ``xcp`` in m
    from the nose tip. An override replaces the computed value entirely (no further
    compressibility factor on an override drag). ``cd_scale`` multiplies whichever drag
    coefficient the flight uses (a calibration, e.g. fitted by ``rocketsim compare --fit cd``).
    """

    cd: float | None = None
    model: str = "buildup"
    cd_mach: tuple[tuple[float, float], ...] | None = None
    cd_mach_power_on: tuple[tuple[float, float], ...] | None = None
    cna: float | None = None
    xcp: float | None = None
    cd_scale: float = 1.0


@dataclass(frozen=True)
class MassOverrides:
    """Airframe (without motor) mass in kg, CG in m from the nose tip, and moments of
    inertia about that CG in kg·m²: ``ixx`` pitch/yaw, ``izz`` roll. Any may be None."""

    mass: float | None = None
    cg: float | None = None
    ixx: float | None = None
    izz: float | None = None


@dataclass(frozen=True)
class Recovery:
    """``main_altitude``: m above the pad at which a main canopy opens (manual ``altpd``)."""

    main_altitude: float = 0.0


@dataclass(frozen=True)
class Separation:
    """When a stage below the top parts from the stack above it (docs/mission.md,
    ``stages[].separation``).

    ``"burnout"``: ``delay`` s after this stage's last motor burns out; ``"time"``: at
    flight time ``time`` (+ ``delay``); ``"altitude"``: climbing through ``altitude`` m above
    the pad (+ ``delay``).
    """

    event: str
    delay: float = 0.0
    time: float | None = None
    altitude: float | None = None


@dataclass(frozen=True)
class PodSet:
    """Bodies that ride beside a stage and never separate (side boosters without a
    separation, OpenRocket's pods): ``count`` copies of ``parts`` (one pod on its own axis,
    positions from the nose tip), their axes ``radial_position`` m from the rocket's."""

    name: str
    parts: tuple[Part, ...]
    count: int
    radial_position: float
    finish: float
    overrides: "MassOverrides | None" = None


#: Default finish: OpenRocket's "regular paint", 60 µm (Niskanen 2009, Table 3.2).
DEFAULT_FINISH_M = 60e-6


@dataclass(frozen=True)
class Stage:
    """One stage (a single-stage mission has exactly one).

    Part positions are measured from the nose tip of the complete stacked rocket.
    ``motors`` lists its motor mounts (clusters and air-starts included); ``separation``
    (stages below the top) says when it leaves the stack above; ``finish`` is the stage's
    surface roughness in m (a part may set its own).
    """

    name: str
    parts: tuple[Part, ...]
    motors: tuple[MotorMount, ...] = ()
    recovery: Recovery = field(default_factory=Recovery)
    aero: AeroOverrides = field(default_factory=AeroOverrides)
    overrides: MassOverrides | None = None
    separation: Separation | None = None
    finish: float = DEFAULT_FINISH_M
    #: Side boosters: ``count`` copies of the parts, their axes ``radial_position`` m from
    #: the rocket's (0: a stage on the rocket's own axis).
    radial_position: float = 0.0
    count: int = 1
    #: Side bodies that stay attached to this stage (their mass and aerodynamics fly with it).
    pods: tuple[PodSet, ...] = ()

    @property
    def is_side_boosters(self) -> bool:
        """True for a set of side (parallel) boosters beside the stack."""
        return self.radial_position > 0.0


@dataclass(frozen=True)
class Staging:
    """The toolbox's two-stage table: ``separation_time`` s after lift-off; the upper
    motor lights ``ignition_delay`` s later. The loader turns it into the booster's
    :class:`Separation` and the upper motors' ignition; it is kept for display."""

    separation_time: float
    ignition_delay: float = 0.0


@dataclass(frozen=True)
class SafetyThresholds:
    """``[safety]``: the thresholds of the safety warnings (docs/safety.md), SI units."""

    min_static_margin: float = 1.0       # cal at rail exit
    min_rail_exit_speed: float = 15.0    # m/s
    max_deployment_speed: float = 30.0   # m/s
    max_landing_speed: float = 9.0       # m/s, vertical
    max_deployment_climb: float = 5.0    # m/s, climbing when a canopy opens before apogee


@dataclass(frozen=True)
class Mission:
    """A whole mission: where and how to launch, the air, and the stages top first."""

    name: str
    launch: Launch
    atmosphere: AtmosphereSpec
    stages: tuple[Stage, ...]
    staging: Staging | None = None
    monte: dict | None = None
    path: Path | None = None
    safety: SafetyThresholds = field(default_factory=SafetyThresholds)
    #: True when the stages carry no names of their own (output names upper/booster/combined).
    unnamed_stages: bool = False
    #: Warnings about the design found while loading (e.g. ``motor_overhang``).
    notes: tuple = ()

    @property
    def is_staged(self) -> bool:
        """True for rockets of two or more stages (boosted darts included)."""
        return len(self.stages) > 1

    @property
    def source_label(self) -> str:
        """The mission file's name, for messages."""
        return self.path.name if self.path else "<mission>"
