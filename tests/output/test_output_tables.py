"""The Asc / Des tables and the 39 flight variables (manual §3.1, §3.8 Table 5) against
facts that do not come from the table code: the flight's events, P = m·v, unit
quaternions, free fall in vacuum (g0·(R/(R+z))², rocketsim.flight.dynamics.gravity), and a
finite difference of ω."""

from __future__ import annotations

import numpy as np
import pytest

from rocketsim.atmosphere.table import AtmosphereTable
from rocketsim.flight.events import EventKind
from rocketsim.flight.fly import fly
from rocketsim.mission.loader import load_mission
from rocketsim.output.tables import (
    ASCENT_HEADERS, DESCENT_HEADERS, ascent_table, descent_table, flight_variables, write_csv,
)

G0 = 9.80665  # m/s², standard gravity (USSA 1976)
R_EARTH = 6_371_008.8  # m, IUGG mean radius, as rocketsim's g(z) uses (flight/inputs.py)

UNITS = ("_s", "_m", "_mps", "_radps", "_mps2", "_radps2", "_rad", "_n", "_nm", "_kg", "_kgm2", "_kgm3", "_k")


@pytest.fixture(scope="module")
def clv2(repo):
    return load_mission(repo / "missions" / "clv2s1_k660.toml")


@pytest.fixture(scope="module")
def leg(clv2):
    return fly(clv2).legs[0]


@pytest.fixture(scope="module")
def dense_leg(clv2):
    """The flight at the former step control (every tolerance 10× tighter): stored samples
    close enough for a central difference to resolve ω (the check is of ω̇, not of the step
    control, which tests/flight/test_step_accuracy.py holds)."""
    return fly(clv2, tolerance=0.1).legs[0]


@pytest.fixture(scope="module")
def ballistic_leg(clv2):
    return fly(clv2, ballistic_failure=True).legs[0]


@pytest.fixture(scope="module")
def vacuum_leg(clv2):
    """CLV2 in an atmosphere without air: after burnout only gravity acts."""
    z = np.array([-1000.0, 0.0, 100_000.0])
    zero = np.zeros(3)
    table = AtmosphereTable(z, zero, zero, zero, zero, np.full(3, 288.15), source="vacuum")
    return fly(clv2, atmosphere=table, ballistic_failure=True).legs[0]


def test_headers_are_the_design_columns(leg):
    assert ascent_table(leg)[0] == ASCENT_HEADERS == (
        "time_s", "x_m", "y_m", "z_m", "q0", "q1", "q2", "q3",
        "px_kgmps", "py_kgmps", "pz_kgmps", "lx_kgm2ps", "ly_kgm2ps", "lz_kgm2ps")
    assert descent_table(leg)[0] == DESCENT_HEADERS == (
        "time_s", "x_m", "y_m", "z_m", "px_kgmps", "py_kgmps", "pz_kgmps")


def test_flight_variables_have_39_columns_each_with_a_unit(leg):
    headers, table = flight_variables(leg)
    assert len(headers) == 39 == table.shape[1]
    assert len(set(headers)) == 39
    for name in headers:
        assert name.startswith("axis_") or name.endswith(UNITS), name


def test_times_strictly_increase_across_segment_joins(leg):
    for _, table in (ascent_table(leg), descent_table(leg), flight_variables(leg)):
        assert np.all(np.diff(table[:, 0]) > 0)


def test_ascent_runs_from_the_pad_to_apogee(leg):
    _, asc = ascent_table(leg)
    apogee = leg.event(EventKind.APOGEE)
    np.testing.assert_allclose(asc[0, 1:4], 0.0, atol=1e-12)
    assert asc[-1, 0] == pytest.approx(apogee.time_s, abs=1e-12)
    np.testing.assert_allclose(asc[-1, 1:4], apogee.position, atol=1e-9)
    assert asc[-1, 3] == pytest.approx(asc[:, 3].max())


def test_descent_runs_from_apogee_to_the_landing(leg):
    _, des = descent_table(leg)
    apogee, ground = leg.event(EventKind.APOGEE), leg.event(EventKind.GROUND)
    np.testing.assert_allclose(des[0, 1:4], apogee.position, atol=1e-9)
    np.testing.assert_allclose(des[-1, 1:4], ground.position, atol=1e-9)
    assert des[-1, 0] == pytest.approx(ground.time_s, abs=1e-12)
    assert des[-1, 3] == pytest.approx(0.0, abs=1e-6)


def test_quaternions_have_unit_norm(leg):
    _, asc = ascent_table(leg)
    np.testing.assert_allclose(np.linalg.norm(asc[:, 4:8], axis=1), 1.0, atol=1e-6)


def test_momentum_over_mass_is_the_velocity(leg):
    headers, fv = flight_variables(leg)
    _, asc = ascent_table(leg)
    np.testing.assert_array_equal(fv[:, 0:4], asc[:, 0:4])
    mass = fv[:, headers.index("mass_kg")]
    v = fv[:, [headers.index(h) for h in ("vx_mps", "vy_mps", "vz_mps")]]
    np.testing.assert_allclose(asc[:, 8:11] / mass[:, None], v, rtol=1e-12, atol=1e-12)


def test_rocket_axis_is_the_quaternions_body_z(leg):
    headers, fv = flight_variables(leg)
    _, asc = ascent_table(leg)
    q0, q1, q2, q3 = (asc[:, 4 + k] for k in range(4))
    body_z = np.column_stack([2 * (q1 * q3 + q0 * q2), 2 * (q2 * q3 - q0 * q1), 1 - 2 * (q1 * q1 + q2 * q2)])
    i = headers.index("axis_x")
    np.testing.assert_allclose(fv[:, i : i + 3], body_z, atol=1e-6)


def test_ballistic_failure_has_an_empty_descent_and_a_full_ascent(ballistic_leg):
    headers, des = descent_table(ballistic_leg)
    assert headers == DESCENT_HEADERS and des.shape == (0, 7)
    _, asc = ascent_table(ballistic_leg)
    ground = ballistic_leg.event(EventKind.GROUND)
    np.testing.assert_allclose(asc[-1, 1:4], ground.position, atol=1e-9)


def test_acceleration_in_vacuum_coast_is_gravity(vacuum_leg):
    headers, fv = flight_variables(vacuum_leg)
    coast = np.flatnonzero((fv[:, headers.index("thrust_n")] == 0.0) & (fv[:, 0] > 5.0))
    assert coast.size > 10
    z = fv[coast, headers.index("z_m")]
    g = G0 * (R_EARTH / (R_EARTH + z)) ** 2
    acc = fv[coast][:, [headers.index(h) for h in ("ax_mps2", "ay_mps2", "az_mps2")]]
    np.testing.assert_allclose(acc[:, 0:2], 0.0, atol=1e-6)
    np.testing.assert_allclose(acc[:, 2], -g, atol=1e-6)
    assert fv[coast, headers.index("density_kgm3")].max() == 0.0


def test_angular_acceleration_matches_a_finite_difference_of_omega(dense_leg):
    # Central differences of the stored ω over the free flight after burnout, where ω is
    # smooth; the analytic ω̇ (from L̇ and the inertia) must agree to the difference's error.
    headers, fv = flight_variables(dense_leg)
    t = fv[:, 0]
    w = fv[:, headers.index("omega_x_radps") : headers.index("omega_x_radps") + 3]
    wdot = fv[:, headers.index("omega_dot_x_radps2") : headers.index("omega_dot_x_radps2") + 3]
    sel = np.flatnonzero((fv[:, headers.index("thrust_n")] == 0.0) & (t > 4.0))[1:-1]
    # Central differences need samples close enough to resolve ω: near apogee the stored
    # steps grow to ~0.4 s while the slow rocket weathercocks, and the O(Δt²) error of the
    # difference (not of ω̇) would dominate; keep the samples less than 0.2 s apart.
    sel = sel[(t[sel + 1] - t[sel - 1]) < 0.4]
    numeric = (w[sel + 1] - w[sel - 1]) / (t[sel + 1] - t[sel - 1])[:, None]
    scale = np.abs(wdot[sel]).max()
    assert scale > 0
    np.testing.assert_allclose(wdot[sel], numeric, atol=0.05 * scale)


def test_write_csv_round_trips_with_nine_digits(leg, tmp_path):
    headers, fv = flight_variables(leg)
    path = write_csv(tmp_path / "fv.csv", headers, fv)
    lines = path.read_text().splitlines()
    assert lines[0] == ",".join(headers)
    back = np.loadtxt(path, delimiter=",", skiprows=1)
    np.testing.assert_allclose(back, fv, rtol=1e-8, atol=1e-300)


def test_write_csv_of_an_empty_table_is_its_header(tmp_path):
    path = write_csv(tmp_path / "d.csv", DESCENT_HEADERS, np.zeros((0, 7)))
    assert path.read_text() == ",".join(DESCENT_HEADERS) + "\n"
