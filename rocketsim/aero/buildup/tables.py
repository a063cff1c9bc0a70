"""The sum: one configuration's aerodynamic tables from its parts.

:func:`aero_tables` builds each component's :class:`~rocketsim.aero.buildup.calc.ComponentAero`
with the calculator its part type names in :data:`PART_CALCULATORS` (body sections, the
steps between them and the aft base come from the body profile), and adds them up:

* zero-α drag, power off and on, on the Mach × log₁₀ Re grid;
* CNα = Σ CNα_i and Xcp = Σ CNα_i x_i / Σ CNα_i against Mach (Barrowman's moment sum;
  Niskanen 2009 eq. 3.22), and the pitch-damping spread Σ CNα_i (x_i − Xcp)²;
* the body crossflow term Σ K A_plan,i / A_ref and its centroid.

It never walks the parts during flight: the kernel interpolates these arrays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Callable, Iterable

import numpy as np

import rocketsim.aero.buildup.body_calc as body_calc
import rocketsim.aero.buildup.defaults as defaults
import rocketsim.aero.buildup.fin_aero as fin_aero
import rocketsim.aero.buildup.fin_calc as fin_calc
import rocketsim.aero.buildup.protrusion_calc as protrusion_calc
from rocketsim.aero.buildup.body_calc import Nozzle
from rocketsim.aero.buildup.calc import ComponentAero, Grid, Reference
from rocketsim.aero.buildup.shapes import Section, body_sections
from rocketsim.body import geometry

GROUPS = ("friction", "pressure", "base", "parasitic")


@dataclass(frozen=True, eq=False)
class AeroTables:
    """A configuration's build-up tables (SI; coefficients on ``reference_area``).

    * ``mach`` (n_M,) ascending from 0; ``log10_re`` (n_R,): Re = ρ V L/μ on
      ``reference_length`` = the configuration's total length;
    * ``cd_power_off``, ``cd_power_on`` (n_M, n_R): zero-α drag coefficient, coasting and
      with the motor(s) burning — read bilinearly in (Mach, log₁₀ Re), held at the edges;
    * ``cna`` (n_M,) 1/rad, ``xcp`` (n_M,) m from the nose tip, ``cna_spread`` (n_M,) m²
      = Σ CNα_i (x_i − Xcp)² — linear in Mach;
    * ``crossflow_cn`` the body's normal-force coefficient per sin²α at large α
      (Σ 1.1 A_plan/A_ref) acting at ``crossflow_x`` m (the planform centroid):
      C_N,body = crossflow_cn · sin²α, in addition to CNα·α;
    * the axial drag at incidence is C_D0 · :func:`rocketsim.aero.buildup.incidence.axial_drag_factor`;
    * ``groups``: the breakdown arrays (n_M, n_R) — ``friction``, ``pressure``, ``base``,
      ``base_on``, ``parasitic`` and ``fins`` (the fins' share, already in the others);
      ``components`` each component's own answers.
    """

    mach: np.ndarray
    log10_re: np.ndarray
    cd_power_off: np.ndarray
    cd_power_on: np.ndarray
    cna: np.ndarray
    xcp: np.ndarray
    cna_spread: np.ndarray
    crossflow_cn: float
    crossflow_x: float
    reference_area: float
    reference_diameter: float
    reference_length: float
    groups: dict[str, np.ndarray] = field(default_factory=dict)
    components: tuple[ComponentAero, ...] = ()

    def _weights(self, mach: float, reynolds: float) -> tuple[int, int, float, float]:
        def bracket(axis: np.ndarray, x: float) -> tuple[int, float]:
            x = min(max(x, float(axis[0])), float(axis[-1]))
            i = int(min(max(np.searchsorted(axis, x, side="right") - 1, 0), axis.size - 2))
            return i, (x - float(axis[i])) / float(axis[i + 1] - axis[i])

        i, u = bracket(self.mach, abs(float(mach)))
        j, v = bracket(self.log10_re, math.log10(max(float(reynolds), 1.0)))
        return i, j, u, v

    def lookup(self, grid: np.ndarray, mach: float, reynolds: float) -> float:
        """Bilinear value of an (n_M, n_R) array at (Mach, Re), held at the edges."""
        i, j, u, v = self._weights(mach, reynolds)
        g = grid
        return float((1 - u) * ((1 - v) * g[i, j] + v * g[i, j + 1]) + u * ((1 - v) * g[i + 1, j] + v * g[i + 1, j + 1]))

    def cd(self, mach: float, reynolds: float, power_on: bool = False) -> float:
        """Zero-α drag coefficient at (Mach, Re)."""
        return self.lookup(self.cd_power_on if power_on else self.cd_power_off, mach, reynolds)

    def breakdown(self, mach: float, reynolds: float, power_on: bool = False) -> dict[str, float]:
        """Cd by group at (Mach, Re): ``friction``, ``pressure``, ``base``, ``parasitic``
        (these four add up to ``total``) and ``fins`` (the fins' share of them)."""
        out = {name: self.lookup(self.groups[name], mach, reynolds) for name in ("friction", "pressure", "parasitic", "fins")}
        out["base"] = self.lookup(self.groups["base_on" if power_on else "base"], mach, reynolds)
        out["total"] = out["friction"] + out["pressure"] + out["base"] + out["parasitic"]
        return out

    def normal_force(self, mach: float) -> tuple[float, float]:
        """(CNα 1/rad, Xcp m) at ``mach``, linear in Mach, held at the ends."""
        m = abs(float(mach))
        return float(np.interp(m, self.mach, self.cna)), float(np.interp(m, self.mach, self.xcp))


@dataclass(frozen=True, eq=False)
class _Context:
    """What a part calculator may need besides its part."""

    parts: tuple
    grid: Grid
    ref: Reference
    finish_m: float
    fin_profile: str


def _roughness(part: object, ctx: _Context) -> float:
    finish = getattr(part, "finish", None)
    return ctx.finish_m if finish is None else float(finish)


def _body_radius_at(ctx: _Context, x: float) -> float:
    return 0.5 * geometry.diameter_at(ctx.parts, x)


def _finset(part: object, ctx: _Context) -> ComponentAero:
    profile = getattr(part, "profile", None) or ctx.fin_profile
    radius = _body_radius_at(ctx, float(part.position) + 0.5 * float(part.root_chord))
    fins = tuple(q for q in ctx.parts if getattr(q, "type", "") == "finset")
    return fin_calc.finset_aero(part, radius, _roughness(part, ctx), profile, ctx.grid, ctx.ref,
                                parallel_fins=fin_aero.parallel_fin_count(part, fins))


def _lug(part: object, ctx: _Context) -> ComponentAero:
    return protrusion_calc.launch_lug_aero(part, _roughness(part, ctx), ctx.grid, ctx.ref)


def _button(part: object, ctx: _Context) -> ComponentAero:
    return protrusion_calc.rail_button_aero(part, ctx.grid, ctx.ref)


def _tube_fins(part: object, ctx: _Context) -> ComponentAero:
    radius = _body_radius_at(ctx, float(part.position) + 0.5 * float(part.length))
    return protrusion_calc.tube_fins_aero(part, radius, _roughness(part, ctx), ctx.grid, ctx.ref)


#: Part ``type`` → calculator, for parts that are not body sections (a literal registry:
#: adding a part kind is one entry here). Body parts (nose, tube, cylinder, transition)
#: become sections; masses, parachutes and streamers carry no ascent aerodynamics.
PART_CALCULATORS: dict[str, Callable[[object, _Context], ComponentAero]] = {
    "finset": _finset,
    "launch_lug": _lug,
    "rail_button": _button,
    "tube_fins": _tube_fins,
}


def _body_components(sections: tuple[Section, ...], nozzles: tuple[Nozzle, ...], grid: Grid,
                     ref: Reference) -> list[tuple[ComponentAero, object]]:
    """The body's components, each with the part that owns its drag: a section its part, a
    backward step or the base the part it ends, a forward step the part it begins."""
    out = [(body_calc.section_aero(s, grid, ref), s.part) for s in sections]
    front = body_calc.front_aero(sections[0], grid, ref)
    if front is not None:
        out.append((front, sections[0].part))
    for before, after in zip(sections, sections[1:]):
        step = body_calc.step_aero(before, after, grid, ref)
        if step is not None:
            out.append((step, before.part if after.r_fore < before.r_aft else after.part))
    out.append((body_calc.base_aero(sections[-1], nozzles, grid, ref), sections[-1].part))
    return out


def _apply_drag_overrides(owned: list[tuple[ComponentAero, object]], grid: Grid) -> list[ComponentAero]:
    """A part's ``cd_override`` replaces the drag of every component it owns (its sections,
    the step or base at its aft end) by one constant in the pressure group, power on and
    off (OpenRocket's component CD override, Niskanen's "override" semantics); normal force
    and crossflow stay as computed."""
    out: list[ComponentAero] = []
    overridden: dict[int, object] = {}
    for comp, owner in owned:
        cd = getattr(owner, "cd_override", None)
        if cd is None:
            out.append(comp)
            continue
        overridden[id(owner)] = owner
        zero = grid.zeros()
        out.append(replace(comp, friction=zero, pressure=zero, base=zero, parasitic=zero, base_on=None))
    for owner in overridden.values():
        zero = grid.zeros()
        out.append(ComponentAero("override", f"{getattr(owner, 'name', '') or owner.type} (cd override)", zero,
                                 grid.full(float(owner.cd_override)), zero, zero, np.zeros(grid.mach.size),
                                 np.full(grid.mach.size, float(owner.position))))
    return out


def aero_tables(
    parts: tuple | list,
    finish_m: float = defaults.DEFAULT_FINISH_M,
    nozzles: tuple[Nozzle, ...] | list[Nozzle] = (),
    fin_profile: str = defaults.DEFAULT_FIN_PROFILE,
    mach: np.ndarray | None = None,
    log10_re: np.ndarray | None = None,
) -> AeroTables:
    """The build-up tables of one configuration (pure).

    ``parts`` are the configuration's parts, positions from its own nose tip; ``finish_m``
    the roughness height (m) of every surface that sets none of its own; ``nozzles`` the
    motors that burn in this configuration (for power-on base drag); ``fin_profile`` the
    profile of fin sets that give none. ``mach`` / ``log10_re`` replace the default axes.
    """
    d_ref = geometry.max_diameter(parts)
    if d_ref <= 0.0:
        raise ValueError("the configuration has no body (no nose, tube or transition with a surface)")
    sections = body_sections(parts, finish_m)
    l_ref = geometry.total_length(parts)
    ref = Reference(math.pi * d_ref**2 / 4.0, d_ref, l_ref, geometry.body_front(parts), geometry.body_length(parts))
    grid = Grid(defaults.mach_axis() if mach is None else np.asarray(mach, dtype=float),
                defaults.log10_re_axis() if log10_re is None else np.asarray(log10_re, dtype=float), l_ref)
    ctx = _Context(tuple(parts), grid, ref, float(finish_m), fin_profile)
    owned = _body_components(sections, tuple(nozzles), grid, ref)
    for part in sorted(parts, key=lambda p: p.position):
        calc = PART_CALCULATORS.get(getattr(part, "type", ""))
        if calc is not None:
            owned.append((calc(part, ctx), part))
    return _sum(_apply_drag_overrides(owned, grid), grid, ref)


def _added(arrays: Iterable[np.ndarray], grid: Grid) -> np.ndarray:
    """0 + a₁ + a₂ + … in this order (as ``sum`` would add them), into one new array.

    The grid's shared zero table is skipped: adding +0 changes no partial sum of this
    one, which starts at +0 and so is never −0 (IEEE round-to-nearest)."""
    total = np.zeros(grid.shape)
    zero = grid.zeros()
    for a in arrays:
        if a is not zero:
            total += a
    return total


def _sum(comps: list[ComponentAero], grid: Grid, ref: Reference) -> AeroTables:
    groups = {name: _added((getattr(c, name) for c in comps), grid) for name in GROUPS}
    groups["base_on"] = _added((c.base_power_on for c in comps), grid)
    groups["fins"] = _added((c.total for c in comps if c.is_fin), grid)
    off = groups["friction"] + groups["pressure"] + groups["base"] + groups["parasitic"]
    on = off - groups["base"] + groups["base_on"]
    cna_i = np.array([c.cna for c in comps])
    x_i = np.array([c.xcp for c in comps])
    cna = cna_i.sum(axis=0)
    middle = ref.body_front + 0.5 * ref.body_length
    safe = np.where(np.abs(cna) > 1e-12, cna, 1.0)
    xcp = np.where(np.abs(cna) > 1e-12, (cna_i * x_i).sum(axis=0) / safe, middle)
    spread = (cna_i * (x_i - xcp[None, :]) ** 2).sum(axis=0)
    cross = sum(c.crossflow for c in comps)
    cross_x = sum(c.crossflow * c.crossflow_x for c in comps) / cross if cross > 0 else middle
    return AeroTables(
        mach=grid.mach, log10_re=grid.log10_re, cd_power_off=off, cd_power_on=on,
        cna=cna, xcp=xcp, cna_spread=spread, crossflow_cn=float(cross), crossflow_x=float(cross_x),
        reference_area=ref.area, reference_diameter=ref.diameter, reference_length=ref.length,
        groups=groups, components=tuple(comps),
    )
