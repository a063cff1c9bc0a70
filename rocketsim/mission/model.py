"""The validated mission model: frozen dataclasses of SI floats (DESIGN §2, §7).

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

from rocketsim.rocket.motor import MotorMount
from rocketsim.rocket.parts import Part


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
    """The ``[atmosphere]`` table: which source builds the atmosphere table (DESIGN §5).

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
    """Optional replacements for computed aerodynamics (``[rocket] aero``).

    ``cd`` constant drag coefficient; ``cd_mach`` a ((Mach, Cd), ...) table, and
    ``cd_mach_power_on`` one used while the motor burns; ``cna`` per radian; ``xcp`` in m
    from the nose tip. An override replaces the computed value entirely (no further
    compressibility factor on an override drag).
    """

    cd: float | None = None
    cd_mach: tuple[tuple[float, float], ...] | None = None
    cd_mach_power_on: tuple[tuple[float, float], ...] | None = None
    cna: float | None = None
    xcp: float | None = None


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
class Stage:
    """One stage (a single-stage mission has exactly one).

    Part positions are measured from the nose tip of the complete stacked rocket.
    """

    name: str
    parts: tuple[Part, ...]
    motor: MotorMount | None = None
    recovery: Recovery = field(default_factory=Recovery)
    aero: AeroOverrides = field(default_factory=AeroOverrides)
    overrides: MassOverrides | None = None


@dataclass(frozen=True)
class Staging:
    """``separation_time`` s after lift-off; upper motor lights ``ignition_delay`` s later."""

    separation_time: float
    ignition_delay: float = 0.0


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

    @property
    def is_staged(self) -> bool:
        """True for two-stage rockets and boosted darts."""
        return len(self.stages) > 1

    @property
    def source_label(self) -> str:
        """The mission file's name, for messages."""
        return self.path.name if self.path else "<mission>"
