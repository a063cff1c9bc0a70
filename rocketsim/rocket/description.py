"""Design figures of a mission's configurations, for ``rocketsim info`` (pure data).

Per configuration:

* mass, CG, CP, CNα and static margin (lift-off and burnout; for a staged rocket in the
  states each configuration flies in, :mod:`rocketsim.rocket.flown_states`), motors, canopies;
* ``cd0``: the zero-α Cd the flight uses at :data:`TYPICAL_SPEED_MPS` through sea-level
  ISA air — the configuration's model with the mission's overrides (``aero.cd``, or
  ``aero.cd_mach`` at that Mach number, win; ``aero.cd_scale`` multiplies); and
  ``cd_datcom``, the toolbox's DATCOM table there times its compressibility factor (the
  toolbox's figure, for comparison);
* ``cd_buildup``: the component build-up's breakdown at Mach :data:`BREAKDOWN_MACH`
  (friction, pressure, base, parasitic — which add up to the total — and the fins' share
  of them), coasting and with the motors burning, at the sea-level ISA Reynolds number of
  the configuration's length;
* ``parts``: the mass and CG of every part (the mass models of rocketsim.body.mass).

:func:`aero_curve` gives aero.csv's columns (docs/outputs.md) and :func:`toolbox_tables` the
toolbox's INTAB1–3 as the mission builds them. The aerodynamic figures come through the
configuration's model (:class:`rocketsim.aero.interface.AeroModel`); the model the
mission did not choose is built only here, for comparison.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rocketsim.aero.buildup.body_calc import nozzles_from_mounts
from rocketsim.aero.buildup.tables import AeroTables, aero_tables
from rocketsim.aero.buildup_model import BuildupModel
from rocketsim.aero.datcom_model import DatcomModel, datcom_model
from rocketsim.atmosphere.isa import dynamic_viscosity, isa, speed_of_sound
from rocketsim.values.mission import Mission
from rocketsim.rocket.configuration import Configuration
from rocketsim.rocket.flown_states import (SAME_TIME_S, FlightSpan, assumed_plan, burnout_time, flown_states,
                                           mission_spans, state_keys)
from rocketsim.body.mass import part_inertia
from rocketsim.values.motor import MotorMount

TYPICAL_SPEED_MPS = 100.0
BREAKDOWN_MACH = 0.3
LOW_MARGIN_CAL = 1.0
#: aero.csv's Mach range (docs/outputs.md: Mach 0.05 … 3).
CURVE_MACH = (0.05, 3.0)
AERO_COLUMNS = ("mach", "cd_power_off", "cd_power_on", "cd_friction", "cd_pressure", "cd_base", "cd_fins",
                "cd_parasitic", "cna_per_rad", "xcp_m")


def sea_level_air() -> tuple[float, float, float]:
    """(density kg/m³, dynamic viscosity Pa·s, speed of sound m/s) of ISA at 0 m."""
    t, _, rho = isa(0.0)
    return float(rho), float(dynamic_viscosity(t)), float(speed_of_sound(t))


def sea_level_reynolds(mach: float | np.ndarray, length: float) -> float | np.ndarray:
    """Re = ρ V L/μ at Mach ``mach`` in sea-level ISA air over ``length`` m."""
    rho, mu, a = sea_level_air()
    return rho * np.asarray(mach, dtype=float) * a * length / mu


def buildup_tables(config: Configuration) -> AeroTables:
    """The configuration's build-up tables: its own model's (``aero.model = "buildup"``)
    or built from its parts, finish and motors (raises ValueError without a body)."""
    own = config.aero_model.base
    if isinstance(own, BuildupModel):
        return own.tables
    return aero_tables(config.parts, finish_m=float(config.finish), nozzles=nozzles_from_mounts(config.mounts))


def datcom_figures(config: Configuration) -> DatcomModel:
    """The configuration's Barrowman and DATCOM table: its own model's (``aero.model =
    "datcom"``, or a configuration without a body) or built from its parts."""
    own = config.aero_model.base
    return own if isinstance(own, DatcomModel) else datcom_model(config.parts)


def cd_breakdown(tables: AeroTables, mach: float = BREAKDOWN_MACH) -> dict[str, Any]:
    """The build-up's Cd groups at ``mach`` and its sea-level Reynolds number."""
    reynolds = float(sea_level_reynolds(mach, tables.reference_length))
    off = tables.breakdown(mach, reynolds)
    on = tables.breakdown(mach, reynolds, power_on=True)
    cna, xcp = tables.normal_force(mach)
    return {
        "mach": mach,
        "reynolds": round(reynolds, -3),
        "total": round(off["total"], 4),
        "friction": round(off["friction"], 4),
        "pressure": round(off["pressure"], 4),
        "base": round(off["base"], 4),
        "parasitic": round(off["parasitic"], 4),
        "fins": round(off["fins"], 4),
        "total_power_on": round(on["total"], 4),
        "base_power_on": round(on["base"], 4),
        "cna_per_rad": round(cna, 4),
        "xcp_m": round(xcp, 4),
    }


def aero_curve(tables: AeroTables) -> dict[str, list[float]]:
    """aero.csv's columns (:data:`AERO_COLUMNS`) at the tables' Mach points in
    :data:`CURVE_MACH`: α = 0, Re at each Mach in sea-level ISA air for the configuration's
    length; cd_power_off = friction + pressure + base + parasitic, cd_fins the fins' share."""
    lo, hi = CURVE_MACH
    mach = tables.mach[(tables.mach >= lo - 1e-9) & (tables.mach <= hi + 1e-9)]
    out: dict[str, list[float]] = {c: [] for c in AERO_COLUMNS}
    for m in mach:
        re = float(sea_level_reynolds(float(m), tables.reference_length))
        off = tables.breakdown(float(m), re)
        cna, xcp = tables.normal_force(float(m))
        row = (float(m), off["total"], tables.cd(float(m), re, power_on=True), off["friction"], off["pressure"],
               off["base"], off["fins"], off["parasitic"], cna, xcp)
        for column, value in zip(AERO_COLUMNS, row):
            out[column].append(value)
    return out


def _typical_cd(config: Configuration, reynolds: float, mach: float) -> tuple[float, float]:
    """(Cd the flight uses at α = 0, ``mach`` and ``reynolds`` coasting, DATCOM's Cd there)."""
    return (config.aero_model.cd(mach, 0.0, reynolds),
            datcom_figures(config).cd(mach, 0.0, reynolds))


def part_rows(config: Configuration) -> list[dict[str, Any]]:
    """Mass (kg) and CG (m from the nose tip) of every part, in the order listed."""
    rows = []
    for part in config.parts:
        inertia = part_inertia(part, config.parts)
        rows.append({"type": part.type, "name": part.name, "mass_kg": round(inertia.mass, 6), "cg_m": round(inertia.cg, 5)})
    return rows


def _motor_entry(mount: MotorMount) -> dict[str, Any]:
    motor = mount.motor
    return {
        "code": motor.code,
        "manufacturer": motor.manufacturer,
        "count": int(mount.count),
        "total_impulse_ns": round(motor.total_impulse_ns, 1),
        "burn_time_s": round(motor.burn_time_s, 3),
        "average_thrust_n": round(motor.average_thrust_n, 1),
        "diameter_m": motor.diameter_m,
        "position_m": mount.position,
    }


def configuration_report(config: Configuration, span: FlightSpan | None = None) -> dict[str, Any]:
    """Mass, CG, CP, CNa, Cd and static margin of one configuration (SI, margins in calibres).

    ``span``: when the configuration of a staged rocket flies (:mod:`rocketsim.rocket.
    flown_states`); the report then lists the ``states`` it flies in, and a configuration
    that does not leave the pad has its figures at separation (and at its own burnout) in
    place of the lift-off and burnout ones. None (a single stage): lift-off and burnout."""
    rho, mu, a = sea_level_air()
    reynolds = rho * TYPICAL_SPEED_MPS * config.length / mu
    mach = TYPICAL_SPEED_MPS / a
    tables = buildup_tables(config)
    cd0, cd_datcom = _typical_cd(config, reynolds, mach)
    tt = config.timetable
    report: dict[str, Any] = {
        "name": config.name,
        "aero_model": config.aero_model.overrides.model,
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
        "cd0": round(cd0, 4),
        "cd_datcom": round(cd_datcom, 4),
        "cd_reynolds": round(reynolds, -3),
        "cd_buildup": cd_breakdown(tables),
        "static_margin_liftoff_cal": round(config.static_margin(float(tt.cg_m[0])), 3),
        "static_margin_burnout_cal": round(config.static_margin(float(tt.cg_m[-1])), 3),
        "parachutes": [
            {"role": c.role, "cd_s_m2": round(c.cd_s, 5), "name": c.name} for c in config.parachutes
        ],
        "parts": part_rows(config),
    }
    if config.mounts:
        report["motors"] = [_motor_entry(m) for m in config.mounts]
        report["motor"] = report["motors"][0]
    if span is not None:
        _apply_span(report, config, span)
    warnings = []
    margin = min(s["static_margin_cal"] for s in report["states"]) if "states" in report else \
        min(report["static_margin_liftoff_cal"], report["static_margin_burnout_cal"])
    if margin < 0:
        warnings.append(f"{config.name}: UNSTABLE, the CP is ahead of the CG (static margin {margin:.2f} cal)")
    elif margin < LOW_MARGIN_CAL:
        warnings.append(f"{config.name}: static margin {margin:.2f} cal is under {LOW_MARGIN_CAL:g} calibre")
    report["warnings"] = warnings
    return report


_STACK_ONLY = ("mass_liftoff_kg", "mass_burnout_kg", "cg_liftoff_m", "cg_burnout_m", "ixx_liftoff_kgm2",
               "izz_liftoff_kgm2", "static_margin_liftoff_cal", "static_margin_burnout_cal")


def _apply_span(report: dict[str, Any], config: Configuration, span: FlightSpan) -> None:
    """Add the states flown; a separated configuration loses the lift-off/burnout keys of
    its time table's ends (a state it never flies in) for the keys of its states."""
    states = flown_states(config, span)
    report["flies_from"] = "rail" if span.on_rail else "separation"
    report["states"] = states
    if not span.on_rail:
        for key in _STACK_ONLY:
            report.pop(key, None)
    report.update(state_keys(states, span.on_rail))
    burnout = burnout_time(config)
    if not span.on_rail and burnout is not None and burnout <= span.start_s + SAME_TIME_S:
        report["motor_spent_at_separation"] = True
        report["motor_burnout_time_s"] = round(burnout, 3)
    if span.end_s is not None:  # a stack: when its bottom stage parts from it
        report["bottom_separation_time_s"] = round(span.end_s, 3)
        report["bottom_stage"] = span.end_name
    if span.note:
        report["assumption"] = span.note


def toolbox_tables(config: Configuration) -> dict[str, dict[str, Any]]:
    """The toolbox's INTAB1–3 as this configuration builds them (manual §4, Tables 6–7),
    each as ``{"columns": [...], "rows": [[...], ...]}``:

    * ``intab1``: the time table (time s, thrust N, mass kg, Ixx/Iyy/Izz and products kg·m²
      in body axes, CG m from the nose tip, jet-damping coefficient kg·m²/s);
    * ``intab2``: the DATCOM Cd against α (rows, rad) and Reynolds number (columns);
    * ``intab3``: CNα (1/rad) and Xcp (m from the nose tip) as the flight uses them at small
      Mach (overrides applied).
    """
    from rocketsim.body.timetable import MANUAL_COLUMNS

    tt = config.timetable
    units = {"time_s": "time_s", "thrust_n": "thrust_N", "mass_kg": "mass_kg", "ixx": "ixx_kgm2", "iyy": "iyy_kgm2",
             "izz": "izz_kgm2", "ixy": "ixy_kgm2", "ixz": "ixz_kgm2", "iyz": "iyz_kgm2", "cg_m": "cg_m",
             "jet_damping": "jet_damping_kgm2ps"}
    intab1 = {"columns": [units.get(c, c) for c in MANUAL_COLUMNS],
              "rows": np.column_stack([getattr(tt, c) for c in MANUAL_COLUMNS]).tolist()}
    drag = datcom_figures(config).drag
    intab2 = {"columns": ["alpha_rad"] + [f"Re_{r:.6g}" for r in drag.reynolds],
              "rows": np.column_stack([drag.alpha_rad, drag.cd]).tolist()}
    intab3 = {"columns": ["cna_per_rad", "xcp_m"], "rows": [[float(config.cna), float(config.xcp)]]}
    return {"intab1": intab1, "intab2": intab2, "intab3": intab3}


def mission_configurations(mission: Mission) -> list[Configuration]:
    """Every configuration that flies (the stack first for staged missions), its motors
    timed by the separations known before flight (one known only in flight assumed as
    :func:`rocketsim.rocket.flown_states.assumed_plan` says)."""
    from rocketsim.rocket.staging import staged_configurations

    return list(staged_configurations(mission, assumed_plan(mission)[0]).values())


def configuration_spans(mission: Mission) -> list[FlightSpan | None]:
    """When each of :func:`mission_configurations` flies (None for a single stage)."""
    return mission_spans(mission) if mission.is_staged else [None]

