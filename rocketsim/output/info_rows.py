"""The tables ``rocketsim info`` shows, as plain data built from its document.

Three per configuration that flies: its figures (mass, CG, CP, static margin at lift-off
and burnout, or in the states a staged configuration flies in; CNα, Cd, motors,
canopies), the build-up's Cd breakdown, and the mass and CG of every part. The rows come
from the :func:`rocketsim.output.design_report.design_report` document (the one
``--json`` prints), so the console and the JSON cannot disagree. The CLI renders them with
rich; lengths in m from the nose tip, masses in kg, CNα per radian.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

LEFT, RIGHT = "left", "right"


@dataclass(frozen=True)
class InfoTable:
    """A titled table: ``columns`` as (heading, justification) pairs, ``rows`` of texts
    (one per column), and an optional caption."""

    title: str
    columns: tuple[tuple[str, str], ...]
    rows: tuple[tuple[str, ...], ...]
    caption: str | None = None


def _state_heading(state: Mapping[str, Any]) -> str:
    """A state column's heading: "on the rail", "at separation (4.49 s)", …"""
    return state["label"] if state["state"] == "liftoff" else f"{state['label']} ({state['time_s']:.2f} s)"


def flight_caption(cfg: Mapping[str, Any]) -> str:
    """When a staged configuration flies, and what is assumed."""
    states = cfg["states"]
    if cfg.get("flies_from") == "rail":
        text = "the whole stack, on the rail"
    else:
        text = f"alone from separation at {states[0]['time_s']:.2f} s"
        if cfg.get("motor_spent_at_separation"):
            text += f", motor spent (burnt out at {cfg['motor_burnout_time_s']:.2f} s)"
    if cfg.get("bottom_stage"):
        text += f"; {cfg['bottom_stage']} separates at {cfg['bottom_separation_time_s']:.2f} s"
    if cfg.get("assumption"):
        text += f"; {cfg['assumption']}"
    return text


def figures_table(report: Mapping[str, Any], cfg: Mapping[str, Any]) -> InfoTable:
    """The design figures of configuration ``cfg`` (an entry of ``report["configurations"]``)."""
    rows: list[tuple[str, ...]] = []
    caption = None
    states = cfg.get("states")
    if not states:  # a single stage: lift-off and burnout
        columns = (("quantity", LEFT), ("lift-off", RIGHT), ("burnout", RIGHT))
        rows.append(("mass (kg)", f"{cfg['mass_liftoff_kg']:.3f}", f"{cfg['mass_burnout_kg']:.3f}"))
        rows.append(("CG from nose tip (m)", f"{cfg['cg_liftoff_m']:.3f}", f"{cfg['cg_burnout_m']:.3f}"))
        rows.append(("CP from nose tip (m)", f"{cfg['cp_m']:.3f}", f"{cfg['cp_m']:.3f}"))
        rows.append(("static margin (cal)", f"{cfg['static_margin_liftoff_cal']:.2f}",
                     f"{cfg['static_margin_burnout_cal']:.2f}"))
    else:  # a staged rocket's configuration in the states it really flies in
        columns = (("quantity", LEFT), (_state_heading(states[0]), RIGHT),
                   (_state_heading(states[1]) if len(states) > 1 else "", RIGHT))
        pad = [""] * (2 - len(states))

        def cells(key: str, fmt: str) -> list[str]:
            return [format(s[key], fmt) for s in states] + pad

        rows.append(("mass (kg)", *cells("mass_kg", ".3f")))
        rows.append(("CG from nose tip (m)", *cells("cg_m", ".3f")))
        rows.append(("CP from nose tip (m)", *[f"{cfg['cp_m']:.3f}"] * len(states), *pad))
        rows.append(("static margin (cal)", *cells("static_margin_cal", ".2f")))
        caption = flight_caption(cfg)
    rows.append(("CNα (1/rad)", f"{cfg['cna_per_rad']:.3f}", ""))
    rows.append((f"Cd at α=0, 100 m/s (Re {cfg['cd_reynolds']:.1e})", f"{cfg['cd0']:.3f}", ""))
    rows.append(("  toolbox DATCOM table, same flow", f"{cfg['cd_datcom']:.3f}", ""))
    rows.append(("length / ref. diameter (m)", f"{cfg['length_m']:.3f}", f"{cfg['reference_diameter_m']:.4f}"))
    for motor in cfg.get("motors", []):
        count = f"{motor['count']} × " if motor.get("count", 1) > 1 else ""
        rows.append((f"motor {count}{motor['manufacturer']} {motor['code']}", f"{motor['total_impulse_ns']:.0f} N·s",
                     f"{motor['burn_time_s']:.2f} s burn"))
    if not cfg.get("motors"):
        # a design with no motor at all is reported dry; an unpowered stage of a powered
        # rocket (a boosted dart) simply has none
        rows.append(("motor", "none given: dry rocket" if report.get("motor_given") is False else "none (unpowered)", ""))
    for chute in cfg["parachutes"]:
        rows.append((f"{chute['role']} canopy Cd·S (m²)", f"{chute['cd_s_m2']:.4f}", ""))
    return InfoTable(f"{report['mission']} — {cfg['name']}", columns, tuple(rows), caption)


def breakdown_table(cfg: Mapping[str, Any]) -> InfoTable:
    """The build-up's Cd breakdown of ``cfg`` at its Mach number, α = 0, coasting and burning."""
    b = cfg["cd_buildup"]
    rows = (
        ("total Cd", f"{b['total']:.3f}", f"{b['total_power_on']:.3f}"),
        ("  friction", f"{b['friction']:.3f}", f"{b['friction']:.3f}"),
        ("  pressure (noses, transitions, fin edges)", f"{b['pressure']:.3f}", f"{b['pressure']:.3f}"),
        ("  base", f"{b['base']:.3f}", f"{b['base_power_on']:.3f}"),
        ("  parasitic (lugs, buttons, steps)", f"{b['parasitic']:.3f}", f"{b['parasitic']:.3f}"),
        ("fins' share of the above", f"{b['fins']:.3f}", f"{b['fins']:.3f}"),
        (f"CNα at Mach {b['mach']:g} (1/rad)", f"{b['cna_per_rad']:.3f}", f"{b['cna_per_rad']:.3f}"),
        (f"CP at Mach {b['mach']:g}, from nose tip (m)", f"{b['xcp_m']:.3f}", f"{b['xcp_m']:.3f}"),
    )
    return InfoTable(f"build-up Cd at Mach {b['mach']:g}, α = 0 (Re {b['reynolds']:.1e}, sea level)",
                     (("drag", LEFT), ("coasting", RIGHT), ("motor burning", RIGHT)), rows)


def parts_table(cfg: Mapping[str, Any]) -> InfoTable:
    """The mass (kg) and CG (m from the nose tip) of every part of ``cfg``."""
    rows = tuple((row["name"] or "—", row["type"], f"{row['mass_kg']:.4f}", f"{row['cg_m']:.3f}")
                 for row in cfg["parts"])
    return InfoTable(f"parts — {cfg['name']}",
                     (("part", LEFT), ("type", LEFT), ("mass (kg)", RIGHT), ("CG from nose tip (m)", RIGHT)), rows)


def info_tables(report: Mapping[str, Any]) -> list[InfoTable]:
    """Every table of ``report``, in the order shown: per configuration its figures, its
    Cd breakdown and its parts."""
    tables: list[InfoTable] = []
    configurations: Sequence[Mapping[str, Any]] = report["configurations"]
    for cfg in configurations:
        tables += [figures_table(report, cfg), breakdown_table(cfg), parts_table(cfg)]
    return tables
