"""Pydantic schema of the mission TOML (docs/mission.md): shape and types, nothing physical.

Every table forbids unknown keys. Cross-field physics checks (fins that a root chord
cannot carry, a motor beyond the aft end, ...) are in :mod:`rocketsim.mission.checks`;
turning both kinds of fault into one line per problem is :mod:`rocketsim.mission.loader`'s
job. Field names are the TOML keys; units are SI, angles in degrees.

The part models (``NoseSchema`` … ``TubeFinsSchema``) are built from the part dataclasses
(:func:`rocketsim.values.parts.file_keys`: keys, types, defaults, units, ranges and
descriptions), plus the two cross-field rules a dataclass cannot state (a parachute's drag
given once, a fin set's planform keys).
"""

from __future__ import annotations

import types
import typing
from datetime import date, datetime
from typing import Annotated, Any, Literal, Optional, Union

from pydantic import BaseModel, ConfigDict, Field, create_model, model_validator

from rocketsim.values import parts as p
from rocketsim.values.part_keys import (DURATION, LENGTH, MASS, MAX_MASS_KG, MAX_POSITION_M, MAX_TIME_S,
                                        NONNEGATIVE_LENGTH, PART_KEY_INFO, POSITION, POSITIVE, SIGNED_LENGTH, Bounds)


def bounded(kind: type, bounds: Bounds | None) -> Any:
    """``kind`` (float or int) constrained to ``bounds`` (and, for a float, finite when the
    bounds say so)."""
    if bounds is None:
        return kind
    limits = {k: v for k, v in (("gt", bounds.gt), ("ge", bounds.ge), ("lt", bounds.lt), ("le", bounds.le)) if v is not None}
    if kind is float and bounds.finite:
        limits["allow_inf_nan"] = False
    return Annotated[kind, Field(**limits)]


PositiveFloat = bounded(float, POSITIVE)
NonNegativeFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]
FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]

# The bounds that no rocket reaches (MAX_LENGTH_M …) are the parts' own
# (rocketsim.values.part_keys); the other tables use them too.
Length = bounded(float, LENGTH)
NonNegativeLength = bounded(float, NONNEGATIVE_LENGTH)
SignedLength = bounded(float, SIGNED_LENGTH)
Position = bounded(float, POSITION)
Mass = bounded(float, MASS)
Duration = bounded(float, DURATION)
Altitude = Annotated[float, Field(ge=0, le=1.0e5, allow_inf_nan=False)]


class Strict(BaseModel):
    """Base: unknown keys are errors; types are strict (no "1.65" for a number, no true for
    a count) except that integers are accepted where floats are expected."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


class SiteSchema(Strict):
    latitude: Annotated[float, Field(ge=-90, le=90)] | None = None
    longitude: Annotated[float, Field(ge=-180, le=360)] | None = None
    altitude: Annotated[float, Field(ge=-1000, le=10000, allow_inf_nan=False)] = 0.0  # m ASL


class LaunchSchema(Strict):
    rail_length: Annotated[float, Field(ge=0, le=MAX_POSITION_M, allow_inf_nan=False)] = 0.0
    # Beyond 45° from vertical a rail launch is no longer a rocket flight a range allows.
    declination: Annotated[float, Field(ge=0, le=45)] = 0.0
    bearing: FiniteFloat = 0.0
    site: SiteSchema = SiteSchema()


class WindSchema(Strict):
    speed: Annotated[float, Field(ge=0, le=200, allow_inf_nan=False)]  # m/s
    from_: FiniteFloat = Field(alias="from")


class AtmosphereSchema(Strict):
    source: Literal["isa", "table", "f214", "metoffice", "pp", "era5", "sounding"] = "isa"
    file: str | None = None
    files: dict[str, str] | list[str] | None = None
    time: datetime | date | None = None
    wind: WindSchema | None = None


#: OpenRocket's surface finish classes (Niskanen 2009, Table 3.2), roughness height in m.
FINISH_ROUGHNESS_M: dict[str, float] = {
    "polished": 2e-6,
    "smooth": 20e-6,
    "regular": 60e-6,
    "unfinished": 150e-6,
    "rough": 500e-6,
}

#: A surface finish: one of the named classes, or a roughness height in m.
Finish = Literal["polished", "smooth", "regular", "unfinished", "rough"] | Annotated[float, Field(ge=0, lt=0.01, allow_inf_nan=False)]


class MissionInfoSchema(Strict):
    name: str = ""
    description: str = ""


class DeploySchema(Strict):
    """When a recovery device opens."""

    event: Literal["apogee", "altitude", "ejection", "time"]
    altitude: Altitude | None = None
    delay: Duration = 0.0

    @model_validator(mode="after")
    def _altitude_for_altitude(self) -> "DeploySchema":
        if self.event == "altitude" and self.altitude is None:
            raise ValueError("deploy event 'altitude' needs altitude (m above the pad)")
        if self.event != "altitude" and self.altitude is not None:
            raise ValueError(f"altitude only goes with event 'altitude', not {self.event!r}")
        return self


class _DragGivenOnce(Strict):
    """The parachute's cross-field rule: its drag as cd_s, or as cd and area."""

    @model_validator(mode="after")
    def _drag_given_once(self) -> "_DragGivenOnce":
        if self.cd_s is not None and (self.cd is not None or self.area is not None):
            raise ValueError("give either cd_s or cd and area, not both")
        if self.cd_s is None and (self.cd is None or self.area is None):
            raise ValueError("needs cd and area (or cd_s, the drag area in m²)")
        return self


#: The planform keys each fin shape needs (docs/mission.md, the finset part).
FIN_SHAPE_KEYS: dict[str, tuple[str, ...]] = {
    "trapezoidal": ("root_chord", "tip_chord", "sweep", "span"),
    "elliptical": ("root_chord", "span"),
    "freeform": ("points",),
}
#: Every planform key, of which each fin shape takes its own.
FIN_PLANFORM_KEYS: tuple[str, ...] = ("root_chord", "tip_chord", "sweep", "span", "points")


class _KeysOfShape(Strict):
    """The fin set's cross-field rule: the planform keys of its shape, and no others."""

    @model_validator(mode="after")
    def _keys_of_shape(self) -> "_KeysOfShape":
        # Missing keys are reported per key by the loader (fin_keys_missing), with the
        # other schema errors; this catches keys that do not belong to the shape.
        needs = FIN_SHAPE_KEYS[self.shape]
        if any(getattr(self, k) is None for k in needs):
            raise ValueError(f"a {self.shape} fin set needs {', '.join(needs)}")
        extra = [k for k in FIN_PLANFORM_KEYS if k not in needs and getattr(self, k) is not None]
        if extra:
            raise ValueError(f"a {self.shape} fin set takes {', '.join(needs)}, not {', '.join(extra)}")
        return self


def _key_annotation(key: p.FileKey) -> Any:
    """The pydantic type of one part key, from its dataclass type and range: a number gets
    its bounds, ``finish`` the finish classes, ``deploy`` its table, ``points`` the outline's
    rows; a key the file may leave out as None is optional."""
    union = typing.get_origin(key.hint) in (Union, types.UnionType)
    members = typing.get_args(key.hint) if union else (key.hint,)
    optional = type(None) in members or (not key.required and key.default is None)
    (base,) = [m for m in members if m is not type(None)]  # a part field is one type, or it or None
    info = key.info
    if key.name == "finish":
        annotation: Any = Finish
    elif base is p.DeployTrigger:
        annotation = DeploySchema
    elif base in (float, int):
        annotation = bounded(base, info.bounds)
    elif typing.get_origin(base) is tuple:  # fin outline points: [[x, y], ...] in the file
        point = Annotated[list[bounded(float, info.bounds)], Field(min_length=2, max_length=2)]
        fewest, most = info.items
        annotation = Annotated[list[point], Field(min_length=fewest, max_length=most)]
    else:  # Literal, bool, str
        annotation = base
    return Optional[annotation] if optional else annotation


def _part_schema(type_name: str, model_name: str, base: type[Strict] = Strict) -> type[Strict]:
    """The pydantic model of part type ``type_name``: ``type``, then the keys of
    :func:`rocketsim.values.parts.file_keys` not already in ``base``."""
    type_info = PART_KEY_INFO["type"]
    fields: dict[str, Any] = {"type": (Literal[type_name], Field(description=type_info.doc))}
    for key in p.file_keys(type_name):
        if key.name in base.model_fields:
            continue
        extra = {"unit": key.info.unit} if key.info.unit else None
        default = ... if key.required else key.default
        fields[key.name] = (_key_annotation(key), Field(default, description=key.info.doc, json_schema_extra=extra))
    return create_model(model_name, __base__=base, __module__=__name__, **fields)


NoseSchema = _part_schema("nose", "NoseSchema")
CylinderSchema = _part_schema("cylinder", "CylinderSchema")
TubeSchema = _part_schema("tube", "TubeSchema")
ConeTransitionSchema = _part_schema("cone_transition", "ConeTransitionSchema")
#: A transition is a cone transition with a shape (its docs' examples are the cone's).
TransitionSchema = _part_schema("transition", "TransitionSchema", ConeTransitionSchema)
PointMassSchema = _part_schema("point_mass", "PointMassSchema")
ParachuteSchema = _part_schema("parachute", "ParachuteSchema", _DragGivenOnce)
StreamerSchema = _part_schema("streamer", "StreamerSchema")
FinSetSchema = _part_schema("finset", "FinSetSchema", _KeysOfShape)
LaunchLugSchema = _part_schema("launch_lug", "LaunchLugSchema")
RailButtonSchema = _part_schema("rail_button", "RailButtonSchema")
TubeFinsSchema = _part_schema("tube_fins", "TubeFinsSchema")


PartSchema = Annotated[
    Union[
        NoseSchema,
        CylinderSchema,
        TubeSchema,
        ConeTransitionSchema,
        TransitionSchema,
        PointMassSchema,
        ParachuteSchema,
        StreamerSchema,
        FinSetSchema,
        LaunchLugSchema,
        RailButtonSchema,
        TubeFinsSchema,
    ],
    Field(discriminator="type"),
]


class IgnitionSchema(Strict):
    """When a motor lights; ``delay`` s after the event."""

    event: Literal["launch", "burnout", "separation", "time"]
    delay: Duration = 0.0


class MotorSchema(Strict):
    name: str | None = None
    file: str | None = None
    position: Position
    count: Annotated[int, Field(ge=1, le=32)] = 1
    radial_position: NonNegativeLength = 0.0
    ignition: IgnitionSchema | None = None
    delay: Duration | Literal["plugged"] | None = None

    @model_validator(mode="after")
    def _one_source(self) -> "MotorSchema":
        if (self.name is None) == (self.file is None):
            raise ValueError("give exactly one of name (a shipped motor) or file (.eng/.rse)")
        return self


#: [[Mach, Cd], ...] rows.
MachTable = list[Annotated[list[Annotated[float, Field(ge=0, le=100, allow_inf_nan=False)]], Field(min_length=2, max_length=2)]]


class AeroSchema(Strict):
    model: Literal["buildup", "datcom"] = "buildup"
    cd: Annotated[float, Field(ge=0, le=100, allow_inf_nan=False)] | None = None
    cd_mach: MachTable | None = None
    cd_mach_power_on: MachTable | None = None
    cd_scale: Annotated[float, Field(gt=0, le=100, allow_inf_nan=False)] = 1.0
    cna: Annotated[float, Field(gt=0, le=1000, allow_inf_nan=False)] | None = None
    xcp: Position | None = None


class OverridesSchema(Strict):
    mass: Annotated[float, Field(gt=0, le=MAX_MASS_KG, allow_inf_nan=False)] | None = None
    cg: Position | None = None
    ixx: Annotated[float, Field(gt=0, le=1.0e7, allow_inf_nan=False)] | None = None
    izz: Annotated[float, Field(gt=0, le=1.0e7, allow_inf_nan=False)] | None = None


class RecoverySchema(Strict):
    main_altitude: Altitude = 0.0


class RocketSchema(Strict):
    parts: list[PartSchema]
    motor: MotorSchema | None = None
    motors: list[MotorSchema] | None = None
    aero: AeroSchema = AeroSchema()
    overrides: OverridesSchema | None = None
    finish: Finish = "regular"


class SeparationSchema(Strict):
    """When a stage below the top separates from the stack above it."""

    event: Literal["burnout", "time", "altitude"]
    delay: Duration = 0.0
    time: Annotated[float, Field(gt=0, le=MAX_TIME_S, allow_inf_nan=False)] | None = None
    altitude: Annotated[float, Field(gt=0, le=1.0e5, allow_inf_nan=False)] | None = None

    @model_validator(mode="after")
    def _value_of_event(self) -> "SeparationSchema":
        if self.event == "time" and self.time is None:
            raise ValueError("separation event 'time' needs time (s after lift-off)")
        if self.event == "altitude" and self.altitude is None:
            raise ValueError("separation event 'altitude' needs altitude (m above the pad)")
        for key in ("time", "altitude"):
            if getattr(self, key) is not None and self.event != key:
                raise ValueError(f"{key} only goes with event {key!r}, not {self.event!r}")
        return self


class StageSchema(RocketSchema):
    name: str = ""
    recovery: RecoverySchema = RecoverySchema()
    separation: SeparationSchema | None = None
    # Side boosters: ``count`` copies of this stage's parts (one booster, on its own axis)
    # whose axes lie ``radial_position`` m from the rocket's, evenly spaced around it.
    radial_position: NonNegativeLength = 0.0
    count: Annotated[int, Field(ge=1, le=16)] = 1


class StagingSchema(Strict):
    separation_time: Annotated[float, Field(gt=0, le=MAX_TIME_S, allow_inf_nan=False)]
    ignition_delay: Duration = 0.0


class SafetySchema(Strict):
    """``[safety]``: thresholds of the safety warnings (docs/safety.md)."""

    min_static_margin: FiniteFloat = 1.0          # cal, at rail exit (low_stability)
    min_rail_exit_speed: NonNegativeFloat = 15.0  # m/s (low_rail_exit_speed)
    max_deployment_speed: PositiveFloat = 30.0    # m/s, a canopy opening faster (fast_deployment)
    max_landing_speed: PositiveFloat = 9.0        # m/s, vertical descent rate at the ground (hard_landing)
    max_deployment_climb: NonNegativeFloat = 5.0  # m/s, climb rate of a canopy opening before apogee (early_deployment)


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
    ignition_failure: Annotated[float, Field(ge=0, le=1)] | None = None
    ejection_failure: Annotated[float, Field(ge=0, le=1)] | None = None


class MissionSchema(Strict):
    mission: MissionInfoSchema = MissionInfoSchema()
    launch: LaunchSchema = LaunchSchema()
    atmosphere: AtmosphereSchema = AtmosphereSchema()
    rocket: RocketSchema | None = None
    recovery: RecoverySchema | None = None
    staging: StagingSchema | None = None
    stages: list[StageSchema] | None = None
    monte: MonteSchema | None = None
    safety: SafetySchema = SafetySchema()
