"""Calculators for the body: noses, transitions and tubes, the steps between them, the base.

**Normal force** (slender-body theory; Barrowman 1966/1967, Niskanen 2009 §3.2.1): a
section whose area grows from A₀ at x₀ to A₁ at x₁ carries CNα = 2(A₁ − A₀)/A_ref at
X = (x₁A₁ − x₀A₀ − V)/(A₁ − A₀) (V its volume), at every Mach number — the nose CNα = 2
on its base area (a boattail's is negative; a tube's zero). At large α each section adds
the crossflow lift K (A_plan/A_ref) sin²α, K = 1.1, at its planform centroid (Galejs;
Hoerner 1965 p. 3-11; Niskanen 2009 §3.2.1).

**Friction** on the section's own wetted area (its own diameters, not the largest one),
with the body's boundary layer running from the body front: the section from x₀ to x₁
carries the plate drag between those stations (rocketsim.aero.buildup.friction), times
the body's form factor (Hoerner's 1 + 1.5(d/l)^1.5 + 7(d/l)³ on the whole body's fineness).

**Pressure**: a nose or shoulder by its shape (rocketsim.aero.buildup.nose_drag) on its
frontal area; a boattail from the base drag it saves (Niskanen 2009 §3.4.3, after Hoerner's
wedge data): C = C_base × (1 for γ < 1, (3 − γ)/2 for 1 ≤ γ ≤ 3, 0 beyond), γ = L/(d₁ − d₂),
on its frontal annulus.

**Steps** between sections (OpenRocket's rule, Niskanen 2009 §3.4.5): a forward-facing
step (the body widens without a shoulder) is a blunt face, 0.85 q_stag/q on the step's
annulus — parasitic drag; a backward-facing one drags like a base on its annulus — base
drag (OpenRocket counts it there too). This charges the step's full free-stream dynamic
pressure, although a step lower than the boundary layer sees less (Hoerner 1965 ch. 5);
kept so that a 0.5 mm nose/tube step costs what OpenRocket says (0.023 on CLV2).

**Front**: a body that does not start at a point (a booster on its own) has a blunt face
there, 0.85 q_stag/q on its area.

**Base**: the aft end's area × C_base(M) (Fleeman 2001 p. 23). While a motor burns its
jet fills the base over the nozzle *exit* area A_e, which is subtracted: Fleeman's powered
base drag is (1 − A_e/S_ref)·C_base (Fleeman 2001 p. 23). Only a nozzle whose axis lies
within the base's radius fills it: a motor in a pod or side booster (its axis outside the
body) exhausts into that body's own base, not this one's. OpenRocket subtracts the whole
motor case instead (OpenRocket technical documentation §3.4.5, "subtracting the area of the
thrusting motors"), for want of nozzle data; but the ring of the motor's aft closure
around the exit, and any airframe around the case, is a base face like the rest. A .eng or
.rse file has no exit diameter, so a :class:`Nozzle` without one takes
``NOZZLE_EXIT_RATIO`` = 0.7 of the case diameter: the median of the exits published with
four flown motors (Cesaroni Pro54 K: 40.5/54 = 0.75; Pro75 L1395: 49.5/75 = 0.66; Pro75
L995: 67/75 = 0.89; a 133 mm hybrid: 89.4/133 = 0.67; RocketPy's example notebooks'
``nozzle_radius``), chosen from the hardware, not fitted to any apogee. The plume of an
under-expanded nozzle does spread past the exit at altitude, and a subsonic jet also
entrains base air and lowers the base pressure (Hoerner 1965 ch. 3); the two are of
opposite sign and neither is modelled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from rocketsim.aero.buildup.calc import ComponentAero, Grid, Reference
from rocketsim.aero.buildup.flow import base_cd, stagnation_cd
from rocketsim.aero.buildup.friction import body_form_factor, segment_cf
from rocketsim.aero.buildup.nose_drag import nose_pressure_cd
from rocketsim.aero.buildup.shapes import Section

BODY_LIFT_K = 1.1  # crossflow drag coefficient of a cylinder side-on (Hoerner 1965 p. 3-11)
#: Nozzle exit diameter / motor case diameter when the exit is not known (module docstring).
NOZZLE_EXIT_RATIO = 0.7
_TOL = 1e-9


@dataclass(frozen=True)
class Nozzle:
    """A burning motor's exhaust at the base: motor case ``diameter_m``, ``aft_position_m``
    (m from the configuration's nose tip, the motor's aft end), ``count`` (a cluster), the
    nozzle ``exit_diameter_m`` (None: ``NOZZLE_EXIT_RATIO`` × the case diameter) and
    ``radial_m``, the distance of the motor's axis from the body's (a cluster's radius, or
    a pod's motor beside the body)."""

    diameter_m: float
    aft_position_m: float = 0.0
    count: int = 1
    exit_diameter_m: float | None = None
    radial_m: float = 0.0

    @property
    def exit_m(self) -> float:
        """Nozzle exit diameter, m (given, or the default ratio of the case)."""
        return NOZZLE_EXIT_RATIO * self.diameter_m if self.exit_diameter_m is None else float(self.exit_diameter_m)

    @property
    def area(self) -> float:
        """Area of the base the jets fill (the nozzle exits), m²."""
        return self.count * math.pi * self.exit_m**2 / 4.0


def nozzles_from_mounts(mounts: object) -> tuple[Nozzle, ...]:
    """The :class:`Nozzle` of each motor mount (``rocketsim.values.motor.MotorMount``:
    the motor's case diameter, its aft end at position + length, the cluster count and
    its radial position)."""
    return tuple(
        Nozzle(float(m.motor.diameter_m), float(m.position) + float(m.motor.length_m), int(m.count),
               radial_m=float(m.radial_position))
        for m in mounts
    )


def _normal_force(section: Section, ref: Reference, n_mach: int) -> tuple[np.ndarray, np.ndarray]:
    a0, a1 = math.pi * section.r_fore**2, math.pi * section.r_aft**2
    if abs(a1 - a0) <= 1e-12 * max(a0, a1, 1e-30):
        return np.zeros(n_mach), np.full(n_mach, 0.5 * (section.x0 + section.x1))
    cna = 2.0 * (a1 - a0) / ref.area
    xcp = (section.x1 * a1 - section.x0 * a0 - section.volume) / (a1 - a0)
    return np.full(n_mach, cna), np.full(n_mach, xcp)


def _pressure(section: Section, grid: Grid, ref: Reference) -> np.ndarray | None:
    """The section's pressure drag against Mach (n_M,), None where it has none."""
    r0, r1 = section.r_fore, section.r_aft
    if section.kind == "tube" or abs(r1 - r0) < _TOL:
        return None
    frontal = math.pi * abs(r1**2 - r0**2)
    fineness = section.length / (2.0 * abs(r1 - r0))
    if r1 > r0:  # a nose or a shoulder
        shape = getattr(section.part, "shape", "conical") or "conical"
        exponent = getattr(section.part, "exponent", None)
        cd = nose_pressure_cd(shape, exponent, fineness, section.joint_sine(), grid.mach)
    else:  # a boattail: the base drag its slope recovers
        ramp = 1.0 if fineness < 1.0 else (0.0 if fineness > 3.0 else (3.0 - fineness) / 2.0)
        cd = base_cd(grid.mach) * ramp
    return cd * frontal / ref.area


def section_aero(section: Section, grid: Grid, ref: Reference) -> ComponentAero:
    """A nose, transition or tube section's :class:`ComponentAero`."""
    x0 = section.x0 - ref.body_front
    x1 = section.x1 - ref.body_front
    cf = segment_cf(grid.re_per_m, section.roughness, x0, x1, grid.m2,
                    plate=lambda x: grid.plate_cf(section.roughness, x))
    form = body_form_factor(ref.body_length, ref.diameter)
    friction = cf * form  # then in place: (cf · form · A_wet) / A_ref, in that order
    friction *= section.wet_area
    friction /= ref.area
    friction = grid.full(friction)
    cna, xcp = _normal_force(section, ref, grid.mach.size)
    zero = grid.zeros()
    pressure = _pressure(section, grid, ref)
    return ComponentAero(
        kind=section.kind,
        name=section.name,
        friction=friction,
        pressure=zero if pressure is None else grid.full(pressure),
        base=zero,
        parasitic=zero,
        cna=cna,
        xcp=xcp,
        crossflow=BODY_LIFT_K * section.plan_area / ref.area,
        crossflow_x=section.plan_centroid,
    )


def step_aero(before: Section, after: Section, grid: Grid, ref: Reference) -> ComponentAero | None:
    """The step where ``before`` ends and ``after`` begins, or None if they meet flush."""
    ra, rb = before.r_aft, after.r_fore
    if abs(rb - ra) < 1e-6 or abs(after.x0 - before.x1) > 1e-6:
        return None
    area = math.pi * abs(rb**2 - ra**2) / ref.area
    cna, xcp = np.zeros(grid.mach.size), np.full(grid.mach.size, after.x0)
    zero = grid.zeros()
    if rb > ra:
        return ComponentAero("step", f"step at {after.x0:.3f} m", zero, zero, zero,
                             grid.full(stagnation_cd(grid.mach) * area), cna, xcp)
    return ComponentAero("step", f"step at {after.x0:.3f} m", zero, zero, grid.full(base_cd(grid.mach) * area),
                         zero, cna, xcp)


def front_aero(first: Section, grid: Grid, ref: Reference) -> ComponentAero | None:
    """A body that starts blunt (a booster flying on its own, its front a tube's open or
    capped end): a blunt face, 0.85 q_stag/q on the front area (Hoerner 1965 p. 3-12; the
    fineness-0 limit of the nose curves); pressure drag. None for a pointed nose."""
    if first.r_fore < 1e-6:
        return None
    area = math.pi * first.r_fore**2 / ref.area
    zero = grid.zeros()
    return ComponentAero("front", "blunt front", zero, grid.full(stagnation_cd(grid.mach) * area), zero, zero,
                         np.zeros(grid.mach.size), np.full(grid.mach.size, first.x0))


def base_aero(last: Section, nozzles: tuple[Nozzle, ...], grid: Grid, ref: Reference) -> ComponentAero:
    """The aft base (power-off and power-on, see the module docstring): the nozzles whose
    axis lies within the base's radius fill it."""
    area = math.pi * last.r_aft**2
    filled = min(sum(n.area for n in nozzles if n.radial_m <= last.r_aft), area)
    cd = base_cd(grid.mach)
    zero = grid.zeros()
    return ComponentAero(
        kind="base",
        name="base",
        friction=zero,
        pressure=zero,
        base=grid.full(cd * area / ref.area),
        parasitic=zero,
        cna=np.zeros(grid.mach.size),
        xcp=np.full(grid.mach.size, last.x1),
        base_on=grid.full(cd * (area - filled) / ref.area),
    )
