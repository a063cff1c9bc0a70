"""CLV2s1 + K660 against CRS's INTAB (reference/crs/designs/intab_summary.csv).

Parts from reference/crs/designs/README.md (body OD 0.076 m, K660 flush with the tail at
1.548 m). Tolerances state what differs from CRS and why; nothing is tuned to CRS.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from rocketsim.aero.barrowman import barrowman
from rocketsim.body import geometry
from rocketsim.body.mass import airframe_mass_properties
from rocketsim.values.motor import Motor, MotorMount
from rocketsim.values.parts import ConeTransition, FinSet, Nose, Parachute, PointMass, Tube
from rocketsim.body.timetable import time_table

PARTS = (
    Nose("conical", 0.470, 0.075, 0.025537, 0.0),
    Tube(1.650, 0.073, 0.076, 0.074224, 0.470),
    Tube(0.350, 0.054, 0.056, 0.007746, 1.770, surface=False),
    ConeTransition(0.075, 0.056, 0.035, 0.0, 2.085),
    FinSet(3, 0.140, 0.080, 0.030, 0.080, 0.00476, 0.0161, 1.860),
    PointMass(0.473499, 0.250),
    PointMass(0.936699, 0.724),
    PointMass(1.000000, 1.835),
    PointMass(0.750000, 1.090),
    PointMass(0.460000, 1.372),
    Parachute(0.6 * 0.1447, 0.0, 0.5, "drogue"),
    Parachute(1.2 * 1.766, 0.0, 0.6, "main"),
)


def _crs_row(reference: Path) -> dict[str, str]:
    with open(reference / "crs" / "designs" / "intab_summary.csv", newline="") as fh:
        return next(r for r in csv.DictReader(fh) if r["case"] == "clv2s1_k660_no-wind-isa")


def _k660(reference: Path) -> Motor:
    data = np.loadtxt(reference / "crs" / "motors" / "K660.csv", delimiter=",", skiprows=1)
    return Motor("K660", "Cesaroni", 0.054, 0.572, 1.948, 1.948 - 0.771, data[:, 0], data[:, 1], data[:, 2])


def test_geometry_matches_crs(reference: Path) -> None:
    row = _crs_row(reference)
    assert geometry.total_length(PARTS) == pytest.approx(float(row["length_m"]))
    assert geometry.reference_area(PARTS) == pytest.approx(float(row["ref_area_m2"]), rel=1e-3)


def test_barrowman_matches_crs(reference: Path) -> None:
    row = _crs_row(reference)
    res = barrowman(PARTS)
    # CRS: CNa 8.9576, Xcp 1.5274 m. We get 8.9456 and 1.5367 m. The differences, all from
    # deriving diameters from the geometry instead of the build file's typed-in 0.075 m:
    #  * nose CNa 2·(0.075/0.076)² = 1.9477 instead of 2 (the nose base is narrower than the
    #    reference diameter);
    #  * body Ø at the fins 0.076 (tube OD) instead of 0.075: K and fin CNa +0.2 %;
    #  * boattail CNa with d_ref 0.076: −0.8618 instead of −0.8850.
    # The hand calculation below checks that explanation: the same Barrowman formulas with
    # our diameters give our components, and with CRS's diameters give CRS's INTAB values.
    assert res.cna == pytest.approx(float(row["CNa"]), rel=2e-3)
    assert res.xcp == pytest.approx(float(row["Xcp_m"]), abs=0.012)

    ours = _hand_barrowman(d_ref=0.076, d_fin_body=0.076, d_ref_tail=0.076, nose_cna=2 * (0.075 / 0.076) ** 2)
    by_kind = {c.kind: c for c in res.components}
    for kind, (cna, xcp) in ours.items():
        assert by_kind[kind].cna == pytest.approx(cna, rel=1e-9), kind
        assert by_kind[kind].xcp == pytest.approx(xcp, rel=1e-9), kind
    crs = _hand_barrowman(d_ref=0.076, d_fin_body=0.075, d_ref_tail=0.075, nose_cna=2.0)
    cna_crs = sum(c for c, _ in crs.values())
    xcp_crs = sum(c * x for c, x in crs.values()) / cna_crs
    assert cna_crs == pytest.approx(float(row["CNa"]), abs=1e-4)  # CSV holds 4 decimals
    assert xcp_crs == pytest.approx(float(row["Xcp_m"]), abs=1e-4)


def _hand_barrowman(d_ref: float, d_fin_body: float, d_ref_tail: float, nose_cna: float) -> dict:
    """Barrowman (1967) components of CLV2s1, written out here (not rocketsim's code).

    * conical nose L 0.47: Xcp = 2L/3 = 0.31333 m; CNa as given (2 × (d_n/d_ref)²);
    * boattail 0.075 → 0.056 over 0.035 m at 2.085 m: CNa = 2[(d_d/d)² − (d_u/d)²] with
      d = ``d_ref_tail``; Xcp = X + (L/3)[1 + (1 − d_u/d_d)/(1 − (d_u/d_d)²)];
    * 3 fins c_r 0.14, c_t 0.08, s 0.08, sweep 0.03 at 1.86 m: l_m = √(s² + (x_s + c_t/2 −
      c_r/2)²) = 0.08, CNa = K·4N(s/d_ref)²/(1 + √(1 + (2 l_m/(c_r + c_t))²)),
      K = 1 + R/(s + R), R = ``d_fin_body``/2;
      Xcp = X + x_s(c_r + 2c_t)/(3(c_r + c_t)) + (c_r + c_t − c_r c_t/(c_r + c_t))/6.
    With CRS's diameters (d_ref 0.076 from the tube, fins on a 0.075 body, boattail
    normalised by 0.075, nose 2): 2 − 0.884978 + 7.842590 = 8.957612 and
    Xcp = (0.626667 − 1.859937 + 14.915200)/8.957612 = 1.52741 m.
    """
    du, dd, lt, xt = 0.075, 0.056, 0.035, 2.085
    q = du / dd
    tail = (2 * ((dd / d_ref_tail) ** 2 - (du / d_ref_tail) ** 2), xt + lt / 3 * (1 + (1 - q) / (1 - q * q)))
    n, cr, ct, s, xs, xf = 3, 0.14, 0.08, 0.08, 0.03, 1.86
    r = d_fin_body / 2
    lm = ((s ** 2) + (xs + ct / 2 - cr / 2) ** 2) ** 0.5
    fin_cna = 4 * n * (s / d_ref) ** 2 / (1 + (1 + (2 * lm / (cr + ct)) ** 2) ** 0.5) * (1 + r / (s + r))
    fins = (fin_cna, xf + xs * (cr + 2 * ct) / (3 * (cr + ct)) + (cr + ct - cr * ct / (cr + ct)) / 6)
    return {"nose": (nose_cna, 2 * 0.47 / 3), "transition": tail, "finset": fins}


def test_mass_properties_match_crs(reference: Path) -> None:
    row = _crs_row(reference)
    tt = time_table(airframe_mass_properties(PARTS), MotorMount(_k660(reference), 1.548))
    # Masses are sums: exact.
    assert tt.mass_kg[0] == pytest.approx(float(row["liftoff_mass_kg"]), abs=1e-4)
    assert tt.mass_kg[-1] == pytest.approx(float(row["burnout_mass_kg"]), abs=1e-4)
    # CG: the nose is a thin shell here (CG 2L/3) and a solid cone in CRS (3L/4): the
    # 0.0255 kg nose sits 0.039 m further forward, 0.2 mm on the rocket's CG.
    assert tt.cg_m[0] == pytest.approx(float(row["cg_liftoff_m"]), abs=5e-4)
    assert tt.cg_m[-1] == pytest.approx(float(row["cg_burnout_m"]), abs=5e-4)
    # Ixx: fins as plates (CRS: point masses) and the nose shell; 0.1 % apart (1.7866 vs
    # 1.7848, 1.4362 vs 1.4345).
    assert tt.ixx[0] == pytest.approx(float(row["Ixx_liftoff"]), rel=1.5e-3)
    assert tt.ixx[-1] == pytest.approx(float(row["Ixx_burnout"]), rel=1.5e-3)
    # Izz: the CSV gives 2 significant figures (0.00093, i.e. ±5e-6); ours is 0.000934.
    assert tt.izz[0] == pytest.approx(float(row["Izz_liftoff"]), abs=6e-6)
    assert len(tt.time_s) == int(row["thrust_points"])
