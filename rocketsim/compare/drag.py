"""A drag correction and how a mission carries it.

The correction multiplies the rocket's drag coefficient by

    f(M) = s · (1 + b · (M − M_ref))

a scale ``s`` and, where a flight spans enough Mach numbers to tell, a linear Mach slope
``b`` about the ascent's mean Mach number ``M_ref`` (about it, so that ``s`` and ``b`` are
nearly uncorrelated and ``s`` keeps its meaning: the scale at the typical speed). A straight
line is the lowest order that can tilt a Cd curve; the measured ascent of one flight does
not determine more.

How the mission carries it (docs/mission.md, ``aero``): a constant ``aero.cd`` becomes ``cd · s``
(or, with a slope, a ``cd_mach`` table of ``cd · f(M)``); a ``cd_mach`` table (and
``cd_mach_power_on``) has each row multiplied by ``f(M)``, on its own Mach points and every
:data:`MACH_STEP` between them (the kernel interpolates linearly, so the product of the
two lines is followed closely). A stage whose drag comes from the build-up or the DATCOM
table carries the scale as ``aero.cd_scale`` (multiplied into any it already has), and
takes no slope.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from rocketsim.values.mission import AeroOverrides, Mission

#: Mach spacing of a corrected table (the table's own points are kept too).
MACH_STEP = 0.05
#: Highest Mach of a table made from a constant Cd with a slope (held beyond).
MACH_TABLE_TOP = 3.0
#: Smallest multiplier a slope may give (a drag coefficient stays positive).
MIN_FACTOR = 0.05


@dataclass(frozen=True)
class DragCorrection:
    """``f(M) = scale · (1 + mach_slope · (M − mach_ref))`` (module docstring)."""

    scale: float = 1.0
    mach_slope: float = 0.0
    mach_ref: float = 0.0

    def factor(self, mach: np.ndarray | float) -> np.ndarray:
        m = np.asarray(mach, dtype=float)
        return self.scale * np.maximum(1.0 + self.mach_slope * (m - self.mach_ref), MIN_FACTOR)


def drag_source(aero: AeroOverrides) -> str:
    """``"cd"``, ``"cd_mach"`` or the model (``"buildup"``, ``"datcom"``) a stage's drag comes from."""
    if aero.cd is not None:
        return "cd"
    if aero.cd_mach:
        return "cd_mach"
    return aero.model


def mission_drag_sources(mission: Mission) -> tuple[str, ...]:
    """Each stage's drag source, top first."""
    return tuple(drag_source(st.aero) for st in mission.stages)


def takes_mach_slope(mission: Mission) -> bool:
    """True when every stage's drag is a key the corrected mission can carry (cd, cd_mach)."""
    return all(s in ("cd", "cd_mach") for s in mission_drag_sources(mission))


def _table(rows: tuple[tuple[float, float], ...], corr: DragCorrection) -> tuple[tuple[float, float], ...]:
    m = np.array([r[0] for r in rows], dtype=float)
    cd = np.array([r[1] for r in rows], dtype=float)
    if len(m) > 1:  # refined whatever the slope, so the table does not jump as the slope leaves 0
        grid = np.unique(np.round(np.concatenate((m, np.arange(m[0], m[-1], MACH_STEP))), 6))
        cd, m = np.interp(grid, m, cd), grid
    new = cd * corr.factor(m)
    return tuple((float(a), float(b)) for a, b in zip(m, new))


def corrected_aero(aero: AeroOverrides, corr: DragCorrection) -> AeroOverrides:
    """The stage's aero keys with the correction applied (module docstring)."""
    source = drag_source(aero)
    if source == "cd":
        if corr.mach_slope == 0.0:
            return replace(aero, cd=float(aero.cd * corr.scale))
        grid = np.arange(0.0, MACH_TABLE_TOP + 0.5 * MACH_STEP, MACH_STEP)
        rows = tuple((float(m), float(aero.cd * f)) for m, f in zip(grid, corr.factor(grid)))
        return replace(aero, cd=None, cd_mach=rows, cd_mach_power_on=None)
    if source == "cd_mach":
        on = _table(aero.cd_mach_power_on, corr) if aero.cd_mach_power_on else None
        return replace(aero, cd_mach=_table(aero.cd_mach, corr), cd_mach_power_on=on)
    if corr.mach_slope != 0.0:
        raise ValueError(f"a stage whose drag comes from the {source} model takes no Mach slope")
    return replace(aero, cd_scale=float(aero.cd_scale * corr.scale))


def corrected_mission(mission: Mission, corr: DragCorrection) -> Mission:
    """The mission flying with the corrected drag (every stage)."""
    return replace(mission, stages=tuple(replace(st, aero=corrected_aero(st.aero, corr)) for st in mission.stages))
