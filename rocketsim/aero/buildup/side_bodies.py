"""Side boosters in the build-up: bodies beside the rocket, added to its tables.

A set of ``count`` identical side boosters (OpenRocket's parallel stage) is built as one
booster on its own axis (:func:`~rocketsim.aero.buildup.tables.aero_tables` of its parts),
on the same Mach axis as the core and a Reynolds axis shifted so that each row is the same
flight condition (Re is per configuration length: Re_b = Re_core · L_b / L_core). Its
coefficients are then referred to the core's reference area (× A_b/A_ref) and multiplied by
``count``: drag, CNα and crossflow add; the CP is the CNα-weighted mean and the damping
spread is re-taken about it (Barrowman's sums, Niskanen 2009 eq. 3.22, as for any two
components). Interference between the bodies is not modelled (OpenRocket does not either),
and neither is the shielding of a booster by the core in crossflow — for boosters whose
normal force matters this makes the set slightly too stabilising.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from rocketsim.aero.buildup.body_calc import Nozzle
from rocketsim.aero.buildup.tables import AeroTables, aero_tables
from rocketsim.body import geometry


def side_booster_tables(parts, count: int, finish_m: float, like: AeroTables,
                        nozzles: tuple[Nozzle, ...] = ()) -> AeroTables:
    """The tables of ``count`` side boosters made of ``parts`` (one booster, its own axis),
    on ``like``'s grid and reference area (see the module docstring)."""
    length = geometry.total_length(parts)
    shift = math.log10(length / like.reference_length) if length > 0 and like.reference_length > 0 else 0.0
    one = aero_tables(parts, finish_m, nozzles, mach=like.mach, log10_re=like.log10_re + shift)
    return scaled(one, count * one.reference_area / like.reference_area, like)


def scaled(t: AeroTables, k: float, like: AeroTables | None = None) -> AeroTables:
    """``t`` with every coefficient × ``k`` (and, given ``like``, on ``like``'s reference
    area, length and Reynolds axis — the rows are the same flight conditions)."""
    ref = like if like is not None else t
    return replace(
        t, log10_re=ref.log10_re, cd_power_off=t.cd_power_off * k, cd_power_on=t.cd_power_on * k, cna=t.cna * k,
        cna_spread=t.cna_spread * k, crossflow_cn=t.crossflow_cn * k, reference_area=ref.reference_area,
        reference_diameter=ref.reference_diameter, reference_length=ref.reference_length,
        groups={name: g * k for name, g in t.groups.items()},
    )


def combined(core: AeroTables, side: AeroTables) -> AeroTables:
    """Two sets of tables on one grid and reference added (drag, CNα, crossflow), the CP the
    CNα-weighted mean, the spread Σ CNα_i (x_i − Xcp)² over both about the new CP."""
    cna = core.cna + side.cna
    safe = np.where(np.abs(cna) > 1e-12, cna, 1.0)
    xcp = np.where(np.abs(cna) > 1e-12, (core.cna * core.xcp + side.cna * side.xcp) / safe, core.xcp)
    spread = (core.cna_spread + core.cna * (core.xcp - xcp) ** 2
              + side.cna_spread + side.cna * (side.xcp - xcp) ** 2)
    cross = core.crossflow_cn + side.crossflow_cn
    cross_x = (core.crossflow_cn * core.crossflow_x + side.crossflow_cn * side.crossflow_x) / cross if cross > 0 \
        else core.crossflow_x
    groups = {name: core.groups[name] + side.groups.get(name, 0.0) for name in core.groups}
    return replace(core, cd_power_off=core.cd_power_off + side.cd_power_off,
                   cd_power_on=core.cd_power_on + side.cd_power_on, cna=cna, xcp=xcp, cna_spread=spread,
                   crossflow_cn=float(cross), crossflow_x=float(cross_x), groups=groups,
                   components=core.components + side.components)
