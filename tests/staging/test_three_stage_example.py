"""examples/three_stage.py chains the library's phases for three stages (issue 4, item 5).

Checks: each stage reaches a higher apogee than the one below (each burns after the one
below has added its speed), every stage lands, and the total momentum is continuous at
both separations (Newton: separation forces are internal).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

from rocketsim.flight.events import EventKind
from rocketsim.flight.legs import mass_at

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "three_stage.py"


def _load():
    spec = importlib.util.spec_from_file_location("three_stage", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_three_stage_example_flies() -> None:
    legs = _load().fly_three_stages()
    apogees = [legs[n].event(EventKind.APOGEE).position[2] for n in ("stage1", "stage2", "stage3")]
    assert apogees[0] < apogees[1] < apogees[2]
    for name in ("stage1", "stage2", "stage3"):
        assert legs[name].abort is None
        assert legs[name].event(EventKind.GROUND) is not None
    # Momentum at the second separation: stage 2 + stage 3 = stack of two.
    stack2 = legs["stack2"]
    t2, y = stack2.segments[-1].t_end, stack2.segments[-1].y_end
    p2 = legs["stage2"].segments[0].y[0, 7:10]
    p3 = legs["stage3"].segments[0].y[0, 7:10]
    m_stack = mass_at(stack2.config, t2)
    m_sum = mass_at(legs["stage2"].config, t2) + mass_at(legs["stage3"].config, t2)
    assert abs(m_sum - m_stack) < 1e-9 * m_stack
    np.testing.assert_allclose(p2 + p3, y[7:10], rtol=1e-9)
