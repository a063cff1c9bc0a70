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
from rocketsim.rocket import geometry
from rocketsim.rocket.mass import airframe_mass_properties
from rocketsim.rocket.motor import Motor, MotorMount
from rocketsim.rocket.parts import ConeTransition, FinSet, Nose, Parachute, PointMass, Tube
from rocketsim.rocket.timetable import time_table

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
    # Recomputing with CRS's diameters gives 8.9576 / 1.5274 exactly (checked by hand).
    assert res.cna == pytest.approx(float(row["CNa"]), rel=2e-3)
    assert res.xcp == pytest.approx(float(row["Xcp_m"]), abs=0.012)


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
    # Ixx: fins as plates (CRS: point masses) and the nose shell; 0.1 % apart.
    assert tt.ixx[0] == pytest.approx(float(row["Ixx_liftoff"]), rel=3e-3)
    assert tt.ixx[-1] == pytest.approx(float(row["Ixx_burnout"]), rel=3e-3)
    assert tt.izz[0] == pytest.approx(float(row["Izz_liftoff"]), rel=0.05)
    assert len(tt.time_s) == int(row["thrust_points"])
