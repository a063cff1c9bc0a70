"""Body profile: lengths, diameters, boattail, side area (hand-computed values)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rocketsim.body import geometry as g
from rocketsim.values.parts import ConeTransition, FinSet, Nose, Tube

# A simple rocket: 0.3 m cone (Ø 0.1), 1.0 m tube (OD 0.1), 0.1 m boattail 0.1 → 0.08,
# fins (root 0.15) whose trailing edge reaches 0.05 m past the boattail's end.
NOSE = Nose("conical", 0.3, 0.1, 0.1, 0.0)
TUBE = Tube(1.0, 0.098, 0.1, 0.5, 0.3)
TAIL = ConeTransition(0.1, 0.08, 0.1, 0.02, 1.3)
FINS = FinSet(4, 0.15, 0.05, 0.1, 0.07, 0.003, 0.1, 1.3)
PARTS = (NOSE, TUBE, TAIL, FINS)


def test_lengths() -> None:
    assert g.body_length(PARTS) == pytest.approx(1.4)
    assert g.total_length(PARTS) == pytest.approx(1.45)  # fins end at 1.3 + 0.15
    assert g.nose_length(PARTS) == pytest.approx(0.3)


def test_diameters_and_reference_area() -> None:
    assert g.max_diameter(PARTS) == pytest.approx(0.1)
    assert g.reference_area(PARTS) == pytest.approx(math.pi * 0.01 / 4)
    assert g.diameter_at(PARTS, 0.15) == pytest.approx(0.05)  # half way along the cone
    assert g.diameter_at(PARTS, 0.8) == pytest.approx(0.1)
    assert g.diameter_at(PARTS, 1.35) == pytest.approx(0.09)  # half way along the boattail
    assert g.diameter_at(PARTS, 2.0) == 0.0


def test_boattail_detected_only_as_last_narrowing_transition() -> None:
    bt = g.boattail(PARTS)
    assert bt is not None and bt.length == pytest.approx(0.1) and bt.base_diameter == pytest.approx(0.08)
    assert g.base_diameter(PARTS) == pytest.approx(0.08)
    shoulder = ConeTransition(0.08, 0.1, 0.1, 0.0, 1.3)  # widening: not a boattail
    assert g.boattail((NOSE, TUBE, shoulder)) is None
    assert g.boattail((NOSE, TUBE)) is None and g.base_diameter((NOSE, TUBE)) == pytest.approx(0.1)


def test_side_area_by_hand() -> None:
    # cone 0.3·0.1/2 = 0.015; tube 1.0·0.1 = 0.1; boattail 0.1·0.09 = 0.009 → 0.124 m²;
    # fins: 4 × (0.15 + 0.05)/2 × 0.07 = 0.028 m² × 2/π (mean |cos φ| over the roll angle)
    expected = 0.124 + 0.028 * 2 / math.pi
    assert g.side_area(PARTS) == pytest.approx(expected, rel=1e-5)


@pytest.mark.parametrize("shape", ["conical", "ogive", "parabolic", "elliptical", "von_karman", "haack", "power"])
def test_nose_profiles_run_from_tip_to_base(shape: str) -> None:
    r = g.nose_profile_radius(shape, 0.4, 0.05, np.array([0.0, 0.5, 1.0]), exponent=0.7)
    assert r[0] == pytest.approx(0.0, abs=1e-12)
    assert r[2] == pytest.approx(0.05, rel=1e-9)
    assert 0.0 < r[1] < 0.05
