"""Test rockets for the build-up, from the part dataclasses.

``clv2_openrocket`` and ``simple_k660`` are the two rockets of
../shared/reference/openrocket/drag/README.md, built as that README describes (CLV2 with its
0.076 m tube behind the 0.075 m nose: the 0.5 mm step OpenRocket charges).
"""

from __future__ import annotations

from rocketsim.values.parts import FinSet, LaunchLug, Nose, RailButton, Transition, Tube, TubeFins  # noqa: F401

#: 20 °C sea-level air, the conditions of the OpenRocket tables (README): ν = μ/ρ with
#: Sutherland's μ(293.15 K) = 1.8134e-5 Pa·s and ρ = 101325/(287.05·293.15) = 1.2041 kg/m³.
NU_20C = 1.458e-6 * 293.15**1.5 / (293.15 + 110.4) / (101325.0 / (287.05287 * 293.15))
SOUND_20C = (1.4 * 287.05287 * 293.15) ** 0.5  # 343.2 m/s


def reynolds_20c(mach: float, length: float) -> float:
    """Re = V L/ν at Mach ``mach`` in 20 °C sea-level air."""
    return mach * SOUND_20C * length / NU_20C


def clv2_openrocket() -> list:
    """CLV2 as built in OpenRocket (reference README): conical nose 0.470 m Ø0.075, tube
    OD 0.076 from 0.470 to 2.085 m, 3 fins (root 0.14, tip 0.08, sweep 0.03, span 0.08,
    t 4.76 mm) at 1.860 m, conical boattail 0.035 m Ø0.075 → 0.056 at 2.085 m."""
    return [
        Nose("conical", 0.47, 0.075, 0.0, 0.0),
        Tube(1.615, 0.073, 0.076, 0.0, 0.47),
        FinSet(3, 0.14, 0.08, 0.03, 0.08, 0.00476, 0.0, 1.86),
        Transition(0.075, 0.056, 0.035, 0.0, 2.085),
    ]


def simple_k660() -> list:
    """The simple K660 rocket: tangent-ogive nose 0.30 m Ø0.102, tube 1.20 m, 4 fins root
    0.20, tip 0.10, span 0.10, sweep 0.10, t 4 mm with the leading edge at 1.30 m."""
    return [
        Nose("ogive", 0.30, 0.102, 0.0, 0.0),
        Tube(1.20, 0.099, 0.102, 0.0, 0.30),
        FinSet(4, 0.20, 0.10, 0.10, 0.10, 0.004, 0.0, 1.30),
    ]


def body_only(nose_shape: str = "ogive", nose_length: float = 0.30, diameter: float = 0.10,
              tube_length: float = 1.2) -> list:
    """A nose on a tube, nothing else."""
    return [
        Nose(nose_shape, nose_length, diameter, 0.0, 0.0),
        Tube(tube_length, diameter - 0.003, diameter, 0.0, nose_length),
    ]
