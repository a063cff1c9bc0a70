"""The registry of aerodynamic models and the one function that builds a configuration's.

:data:`AERO_MODELS` maps ``aero.model`` (docs/mission.md) to the function that builds that
model from a configuration's parts; :func:`configured_model` builds the chosen one only
(never the other), wraps it in the mission's overrides (:mod:`rocketsim.aero.overrides`),
and gives a configuration without an outer body the point-mass model. The protocol every
model answers is :class:`rocketsim.aero.interface.AeroModel`.
"""

from __future__ import annotations

from typing import Callable

from rocketsim.aero.buildup.body_calc import Nozzle
from rocketsim.aero.buildup_model import SideBoosters, buildup_model
from rocketsim.aero.datcom_model import datcom_model, point_mass_model
from rocketsim.aero.interface import AeroModel
from rocketsim.aero.overrides import OverriddenAero
from rocketsim.body import geometry
from rocketsim.values.mission import AeroOverrides
from rocketsim.values.parts import Part


def _datcom(parts: tuple[Part, ...], finish: float, nozzles: tuple[Nozzle, ...], side_boosters: SideBoosters,
            aero_count: int) -> AeroModel:
    # The toolbox's method knows neither surface finish, nozzles nor side bodies.
    return datcom_model(parts)


#: ``aero.model`` → builder (parts, finish m, nozzles, side boosters, coefficient count).
AERO_MODELS: dict[str, Callable[[tuple[Part, ...], float, tuple[Nozzle, ...], SideBoosters, int], AeroModel]] = {
    "buildup": buildup_model,
    "datcom": _datcom,
}


def configured_model(overrides: AeroOverrides, parts: tuple[Part, ...], finish: float,
                     nozzles: tuple[Nozzle, ...] = (), side_boosters: SideBoosters = (),
                     aero_count: int = 1) -> OverriddenAero:
    """The aerodynamics of one configuration: the model ``overrides.model`` names, built
    from ``parts`` (positions from the configuration's nose tip), wrapped in the overrides.

    A configuration without an outer body (a side booster written as point masses) flies
    as a point mass whatever the model: no normal force, no drag (and zero reference area).
    """
    if geometry.max_diameter(parts) <= 0.0:
        base = point_mass_model(parts)
    else:
        base = AERO_MODELS[overrides.model](tuple(parts), finish, tuple(nozzles), side_boosters, aero_count)
    return OverriddenAero(base, overrides)
