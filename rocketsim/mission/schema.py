"""Pydantic schema of the mission TOML (DESIGN §2): shape and types, nothing physical.

Every table forbids unknown keys. Cross-field physics checks (fins that a root chord
cannot carry, a motor beyond the aft end, ...) are in :mod:`rocketsim.mission.checks`;
turning both kinds of fault into one line per problem is :mod:`rocketsim.mission.loader`'s
job. Field names are the TOML keys; units are SI, angles in degrees.
"""

from __future__ import annotations

from datetime import date, datetime
from typing import Annotated, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, model_validator

PositiveFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegativeFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]


class Strict(BaseModel):
    """Base: unknown keys are errors; types are strict (no "1.65" for a number, no true for
    a count) except that integers are accepted where floats are expected."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


class SiteSchema(Strict):
    latitude: Annotated[float, Field(ge=-90, le=90)] | None = None
    longitude: Annotated[float, Field(ge=-180, le=360)] | None = None
    altitude: FiniteFloat = 0.0


class LaunchSchema(Strict):
    rail_length: NonNegativeFloat = 0.0
    declination: Annotated[float, Field(ge=0, lt=90)] = 0.0
    bearing: FiniteFloat = 0.0
    site: SiteSchema = SiteSchema()


class WindSchema(Strict):
    speed: NonNegativeFloat
    from_: FiniteFloat = Field(alias="from")


class AtmosphereSchema(Strict):
    source: Literal["isa", "table", "f214", "metoffice", "pp", "era5", "sounding"] = "isa"
    file: str | None = None
    files: dict[str, str] | list[str] | None = None
    time: datetime | date | None = None
    wind: WindSchema | None = None


class MissionInfoSchema(Strict):
    name: str = ""
    description: str = ""


class NoseSchema(Strict):
    type: Literal["nose"]
    shape: Literal["conical", "ogive", "parabolic", "elliptical", "von_karman", "haack", "power"]
    length: PositiveFloat
    diameter: PositiveFloat
    mass: NonNegativeFloat
    position: FiniteFloat = 0.0
    exponent: PositiveFloat | None = None
    name: str = ""


class CylinderSchema(Strict):
    type: Literal["cylinder"]
    surface: bool = False
    length: PositiveFloat
    diameter: PositiveFloat
    mass: NonNegativeFloat
    position: FiniteFloat
    name: str = ""


class TubeSchema(Strict):
    type: Literal["tube"]
    surface: bool = True
    length: PositiveFloat
    inner_diameter: NonNegativeFloat
    outer_diameter: PositiveFloat
    mass: NonNegativeFloat
    position: FiniteFloat
    name: str = ""


class ConeTransitionSchema(Strict):
    type: Literal["cone_transition"]
    surface: bool = True
    upstream_diameter: NonNegativeFloat
    downstream_diameter: NonNegativeFloat
    length: PositiveFloat
    mass: NonNegativeFloat
    position: FiniteFloat
    name: str = ""


class PointMassSchema(Strict):
    type: Literal["point_mass"]
    mass: NonNegativeFloat
    position: FiniteFloat
    radial_position: NonNegativeFloat = 0.0
    name: str = ""


class ParachuteSchema(Strict):
    type: Literal["parachute"]
    role: Literal["drogue", "main"] | None = None
    cd: PositiveFloat | None = None
    area: PositiveFloat | None = None
    cd_s: PositiveFloat | None = None
    mass: NonNegativeFloat = 0.0
    position: FiniteFloat
    lag: NonNegativeFloat = 0.0
    name: str = ""

    @model_validator(mode="after")
    def _drag_given_once(self) -> "ParachuteSchema":
        if self.cd_s is not None and (self.cd is not None or self.area is not None):
            raise ValueError("give either cd_s or cd and area, not both")
        if self.cd_s is None and (self.cd is None or self.area is None):
            raise ValueError("needs cd and area (or cd_s, the drag area in m²)")
        return self


class FinSetSchema(Strict):
    type: Literal["finset"]
    count: Annotated[int, Field(ge=1, le=16)]
    root_chord: PositiveFloat
    tip_chord: NonNegativeFloat
    sweep: FiniteFloat
    span: PositiveFloat
    thickness: PositiveFloat
    mass: NonNegativeFloat
    position: FiniteFloat
    name: str = ""


PartSchema = Annotated[
    Union[
        NoseSchema,
        CylinderSchema,
        TubeSchema,
        ConeTransitionSchema,
        PointMassSchema,
        ParachuteSchema,
        FinSetSchema,
    ],
    Field(discriminator="type"),
]


class MotorSchema(Strict):
    name: str | None = None
    file: str | None = None
    position: FiniteFloat

    @model_validator(mode="after")
    def _one_source(self) -> "MotorSchema":
        if (self.name is None) == (self.file is None):
            raise ValueError("give exactly one of name (a shipped motor) or file (.eng/.rse)")
        return self


#: [[Mach, Cd], ...] rows.
MachTable = list[Annotated[list[NonNegativeFloat], Field(min_length=2, max_length=2)]]


class AeroSchema(Strict):
    cd: NonNegativeFloat | None = None
    cd_mach: MachTable | None = None
    cd_mach_power_on: MachTable | None = None
    cna: PositiveFloat | None = None
    xcp: FiniteFloat | None = None


class OverridesSchema(Strict):
    mass: PositiveFloat | None = None
    cg: FiniteFloat | None = None
    ixx: PositiveFloat | None = None
    izz: PositiveFloat | None = None


class RecoverySchema(Strict):
    main_altitude: NonNegativeFloat = 0.0


class RocketSchema(Strict):
    parts: list[PartSchema]
    motor: MotorSchema | None = None
    aero: AeroSchema = AeroSchema()
    overrides: OverridesSchema | None = None


class StageSchema(RocketSchema):
    name: str = ""
    recovery: RecoverySchema = RecoverySchema()


class StagingSchema(Strict):
    separation_time: PositiveFloat
    ignition_delay: NonNegativeFloat = 0.0


class MonteSchema(Strict):
    """``[monte]``: uncertainty standard deviations (manual Table 4) and run settings."""

    n: Annotated[int, Field(ge=1)] | None = None
    seed: Annotated[int, Field(ge=0)] | None = None
    cd_mult: NonNegativeFloat | None = None
    cp_mult: NonNegativeFloat | None = None
    cn_mult: NonNegativeFloat | None = None
    cdd_mult: NonNegativeFloat | None = None
    cdp_mult: NonNegativeFloat | None = None
    thrust: NonNegativeFloat | None = None
    declination: NonNegativeFloat | None = None
    wind_mu: str | list[FiniteFloat] | None = None
    wind_sigma: str | None = None
    wind_scale: NonNegativeFloat | None = None


class MissionSchema(Strict):
    mission: MissionInfoSchema = MissionInfoSchema()
    launch: LaunchSchema = LaunchSchema()
    atmosphere: AtmosphereSchema = AtmosphereSchema()
    rocket: RocketSchema | None = None
    recovery: RecoverySchema | None = None
    staging: StagingSchema | None = None
    stages: list[StageSchema] | None = None
    monte: MonteSchema | None = None
