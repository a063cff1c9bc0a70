"""A rocket with its CP ahead of its CG is unstable: reported so, and it tumbles cleanly.

Static margin = (x_cp − x_cg)/d in calibres (Barrowman 1967; manual §6): negative when the
CP is ahead of the CG, and then the normal-force moment F_N·(x_cp − x_cg) turns the nose
AWAY from the relative wind (PHYSICS §3.10 with X̄ < 0): any angle of attack grows. The
test rocket's CG is (3.0·0.9 + 1.2·1.25)/4.2 = 1.000 m from the nose at lift-off and
(3.0·0.9 + 0.6·1.25)/3.6 = 0.958 m at burnout (overrides + motor at mid-length, conftest);
an xcp override of 0.2 m therefore gives margins of (0.2 − 1.0)/0.075 = −10.67 and
(0.2 − 0.958)/0.075 = −10.11 cal.
A 5° rail and a 3 m/s crosswind give the first angle of attack.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from flight_kit import (
    AIRFRAME_CG, AIRFRAME_MASS, BODY_DIAMETER, MOTOR_LENGTH, MOTOR_POSITION, MOTOR_PROPELLANT, MOTOR_TOTAL,
)
from rocketsim.flight.fly import fly
from rocketsim.flight.frames import launch_quaternion, quaternion_to_matrix
from rocketsim.flight.summary import flight_summary, is_finite_summary

XCP_UNSTABLE = 0.2  # m from the nose tip
SETUP = dict(declination=5.0, bearing=0.0, wind="speed = 3.0, from = 0.0")


def deviation_during_burn(result) -> float:
    """Largest angle (deg) between the rocket axis and the rail during the first 2.5 s."""
    axis0 = quaternion_to_matrix(launch_quaternion(SETUP["declination"], SETUP["bearing"]))[:, 2]
    worst = 0.0
    for seg in result.legs[0].segments:
        if seg.kind != 6:
            continue
        burn = seg.t <= 2.5
        if not burn.any():
            continue
        axes = np.array([quaternion_to_matrix(q)[:, 2] for q in seg.y[burn, 3:7]])
        worst = max(worst, float(np.degrees(np.max(np.arccos(np.clip(axes @ axis0, -1.0, 1.0))))))
    return worst


def test_cp_ahead_of_cg_is_reported_unstable_and_tumbles(make_mission):
    result = fly(make_mission(aero=f"xcp = {XCP_UNSTABLE}", **SETUP))
    summary = flight_summary(result)

    # Margin from the hand numbers: lift-off CG = mass-weighted airframe and full motor
    # (motor CG at its mid-length, PHYSICS §2).
    x_motor = MOTOR_POSITION + MOTOR_LENGTH / 2
    cg0 = (AIRFRAME_MASS * AIRFRAME_CG + MOTOR_TOTAL * x_motor) / (AIRFRAME_MASS + MOTOR_TOTAL)
    assert summary["static_margin_cal"] == pytest.approx((XCP_UNSTABLE - cg0) / BODY_DIAMETER, abs=1e-3)
    dry = MOTOR_TOTAL - MOTOR_PROPELLANT
    cg_b = (AIRFRAME_MASS * AIRFRAME_CG + dry * x_motor) / (AIRFRAME_MASS + dry)
    assert summary["static_margin_burnout_cal"] == pytest.approx((XCP_UNSTABLE - cg_b) / BODY_DIAMETER, abs=1e-3)
    assert summary["static_margin_cal"] < 0 and summary["static_margin_burnout_cal"] < 0

    # The flight ends cleanly: no exception (we got here), a plain-text cause or none,
    # finite numbers, and either a landing or an abort.
    leg = result.legs[0]
    assert leg.abort is None or (isinstance(leg.abort, str) and leg.abort.strip() and "nan" not in leg.abort.lower())
    assert is_finite_summary(summary)
    assert ("landing" in summary) != (leg.abort is not None)
    for seg in leg.segments:
        assert np.all(np.isfinite(seg.y))
        if seg.kind == 6:
            assert np.max(np.abs(np.linalg.norm(seg.y[:, 3:7], axis=1) - 1.0)) < 1e-9

    # It tumbles: the axis turns more than 90° away from the rail while still burning.
    assert deviation_during_burn(result) > 90.0


def test_control_the_stable_rocket_holds_its_course(make_mission):
    """Same rail and wind with the Barrowman CP (margin ≈ +3 cal): it only weathercocks
    a few degrees during the burn — so the tumble above is the instability, not the setup."""
    result = fly(make_mission(**SETUP))
    assert flight_summary(result)["static_margin_cal"] > 1.0
    deviation = deviation_during_burn(result)
    # the wind can tilt it by at most about atan(3 m/s / speed) once it flies fast
    assert deviation < 10.0
    assert math.isfinite(deviation)
