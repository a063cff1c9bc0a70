"""Warnings as values: a code (docs/safety.md, docs/outputs.md), a message, and when.

Produced where the fact is known (the loader, a flight's events, the Monte Carlo runner),
carried by results, shown by the CLI and written to ``summary.json`` as ``{code,
message}``. The safety codes and their thresholds are in :mod:`rocketsim.flight.safety`.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class FlightWarning:
    """One warning: ``code`` (e.g. ``"low_rail_exit_speed"``), a sentence, and the flight
    time in s it refers to (None when it is about the design or the whole flight)."""

    code: str
    message: str
    time_s: float | None = None

    def as_dict(self) -> dict[str, str]:
        """The ``summary.json`` form: ``{"code": ..., "message": ...}``."""
        return {"code": self.code, "message": self.message}
