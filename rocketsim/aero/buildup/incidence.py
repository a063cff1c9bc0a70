"""Axial drag at incidence: the factor on the zero-α drag coefficient (plain floats).

Contract for the flight kernel (:func:`axial_drag_factor`):

* arguments: ``alpha`` — the angle of attack in rad between the body axis (nose first)
  and the air-relative velocity, any value (it is folded: |α|, then π − α beyond π/2, so a
  body flying tail first sees the same factor); ``mach`` — the flight Mach number (unused
  today: the fit has no Mach dependence; kept in the signature so a Mach-dependent fit can
  replace it without touching the kernel);
* returns f(α) ≥ 0 such that the **axial** force coefficient (along the body axis, opposing
  the axial component of the airspeed) is C_A(α) = C_D0 · f(α), C_D0 the table's zero-α
  drag; f(0) = 1.

The fit is Niskanen's (2009 §3.4.7, from OpenRocket's experimental data): a two-part
polynomial rising from 1 at α = 0 to 1.3 at α = 17° and falling to 0 at 90°, with zero
slope at 0°, 17° and 90°. Written here as two cubic Hermite pieces with exactly those end
values and slopes. The normal force at large α (body crossflow, K·A_plan/A_ref·sin²α, and
the fins' lift) is a separate term; this factor is only the axial part.
"""

from __future__ import annotations

import math

ALPHA_PEAK = 17.0 * math.pi / 180.0
FACTOR_PEAK = 1.3


def axial_drag_factor(alpha: float, mach: float) -> float:
    """C_A(α)/C_D0 (see the module docstring); ``mach`` is accepted and not used."""
    a = abs(alpha) % (2.0 * math.pi)
    if a > math.pi:
        a = 2.0 * math.pi - a
    if a > 0.5 * math.pi:
        a = math.pi - a
    if a <= ALPHA_PEAK:
        s = a / ALPHA_PEAK
        return 1.0 + (FACTOR_PEAK - 1.0) * s * s * (3.0 - 2.0 * s)
    s = (a - ALPHA_PEAK) / (0.5 * math.pi - ALPHA_PEAK)
    return FACTOR_PEAK * (1.0 - s * s * (3.0 - 2.0 * s))


#: The functions the flight kernel compiles (registered with numba by
#: :mod:`rocketsim.flight.dynamics`; Python calls them as they are).
KERNEL_FUNCTIONS = (axial_drag_factor,)
