"""``strict_failure``: which warnings fail a run under ``--strict`` (fly, monte, deliver)."""

from __future__ import annotations

from rocketsim.flight.safety import SAFETY_CODES
from rocketsim.output.exit_policy import strict_failure


def test_notes_pass_and_safety_codes_fail() -> None:
    assert strict_failure(None) is None and strict_failure([]) is None
    assert "motor_overhang" not in SAFETY_CODES
    assert strict_failure([{"code": "motor_overhang", "message": "the motor sticks out"}]) is None
    code = sorted(SAFETY_CODES)[0]
    message = strict_failure([{"code": code, "message": "…"}, {"code": "motor_overhang", "message": "…"}])
    assert message == f"--strict: 1 safety warning ({code}); the results are written"


def test_a_warning_without_a_code_is_not_waved_through() -> None:
    message = strict_failure(["something odd", {"code": sorted(SAFETY_CODES)[-1], "message": "…"}])
    assert message is not None and message.startswith("--strict: 2 safety warnings")
