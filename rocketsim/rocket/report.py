"""Design figures of a mission's configurations, for ``rocketsim info`` (pure data).

Cd is quoted at zero angle of attack for flight at :data:`TYPICAL_SPEED_MPS` through
sea-level ISA air: the DATCOM table at that Reynolds number (over the rocket's length)
times the compressibility factor at that Mach number, or the override (``aero.cd``, or
``aero.cd_mach`` at that Mach number) when the mission gives one — the value the flight
uses there.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rocketsim.aero.compressibility import compressibility_factor
from rocketsim.atmosphere.isa import dynamic_viscosity, isa, speed_of_sound
from rocketsim.mission.model import Mission
from rocketsim.rocket.configuration import Configuration, single_stage_configuration

TYPICAL_SPEED_MPS = 100.0
LOW_MARGIN_CAL = 1.0


def _typical_cd(config: Configuration, reynolds: float, mach: float) -> float:
    """Zero-α Cd the flight uses at the typical speed (see the module docstring)."""
    if config.aero.cd is not None:
        return float(config.aero.cd)
    if config.aero.cd_mach:
        table = np.array(config.aero.cd_mach, dtype=float)
        return float(np.interp(mach, table[:, 0], table[:, 1]))
    return float(config.drag.at(0.0, reynolds)) * float(compressibility_factor(mach))


def configuration_report(config: Configuration) -> dict[str, Any]:
    """Mass, CG, CP, CNa, Cd and static margin of one configuration (SI, margins in calibres)."""
    t, _, rho = isa(0.0)
    reynolds = float(rho) * TYPICAL_SPEED_MPS * config.length / float(dynamic_viscosity(t))
    mach = TYPICAL_SPEED_MPS / float(speed_of_sound(t))
    tt = config.timetable
    report: dict[str, Any] = {
        "name": config.name,
        "length_m": round(config.length, 4),
        "reference_diameter_m": round(config.reference_diameter, 4),
        "reference_area_m2": round(config.reference_area, 6),
        "mass_liftoff_kg": round(float(tt.mass_kg[0]), 4),
        "mass_burnout_kg": round(float(tt.mass_kg[-1]), 4),
        "cg_liftoff_m": round(float(tt.cg_m[0]), 4),
        "cg_burnout_m": round(float(tt.cg_m[-1]), 4),
        "ixx_liftoff_kgm2": round(float(tt.ixx[0]), 5),
        "izz_liftoff_kgm2": round(float(tt.izz[0]), 6),
        "cp_m": round(config.xcp, 4),
        "cna_per_rad": round(config.cna, 4),
        "cd0": round(_typical_cd(config, reynolds, mach), 4),
        "cd_reynolds": round(reynolds, -3),
        "static_margin_liftoff_cal": round(config.static_margin(float(tt.cg_m[0])), 3),
        "static_margin_burnout_cal": round(config.static_margin(float(tt.cg_m[-1])), 3),
        "parachutes": [
            {"role": c.role, "cd_s_m2": round(c.cd_s, 5), "name": c.name} for c in config.parachutes
        ],
    }
    if config.mount is not None:
        motor = config.mount.motor
        report["motor"] = {
            "code": motor.code,
            "manufacturer": motor.manufacturer,
            "total_impulse_ns": round(motor.total_impulse_ns, 1),
            "burn_time_s": round(motor.burn_time_s, 3),
            "average_thrust_n": round(motor.average_thrust_n, 1),
            "position_m": config.mount.position,
        }
    warnings = []
    margin = min(report["static_margin_liftoff_cal"], report["static_margin_burnout_cal"])
    if margin < 0:
        warnings.append(f"{config.name}: UNSTABLE, the CP is ahead of the CG (static margin {margin:.2f} cal)")
    elif margin < LOW_MARGIN_CAL:
        warnings.append(f"{config.name}: static margin {margin:.2f} cal is under {LOW_MARGIN_CAL:g} calibre")
    report["warnings"] = warnings
    return report


def mission_report(mission: Mission) -> dict[str, Any]:
    """``rocketsim info`` data: one report per configuration that flies."""
    if mission.is_staged:
        from rocketsim.rocket.staging import staged_configurations

        configs = list(staged_configurations(mission).values())
    else:
        configs = [single_stage_configuration(mission)]
    return {"mission": mission.name, "configurations": [configuration_report(c) for c in configs]}
