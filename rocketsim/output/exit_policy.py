"""Which results make a command fail after its files are written (docs/safety.md).

``--strict`` turns a safety warning into a failure (the CLI's exit 5): a warning whose code
is one of :data:`rocketsim.flight.safety.SAFETY_CODES`, or a plain-text warning (its code
unknown, so it is not waved through). Other notes (``motor_overhang``, …) pass. ``fly``,
``monte`` and ``deliver`` judge their summary's ``warnings`` with :func:`strict_failure`.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from rocketsim.flight.safety import SAFETY_CODES


def safety_warnings(warnings: Iterable[Mapping[str, Any] | str] | None) -> list[Mapping[str, Any] | str]:
    """The entries of a summary's ``warnings`` (``{code, message}`` dicts or plain strings)
    that are safety warnings."""
    return [w for w in (warnings or ()) if not isinstance(w, dict) or w.get("code") in SAFETY_CODES]


def strict_failure(warnings: Iterable[Mapping[str, Any] | str] | None) -> str | None:
    """The ``--strict`` failure message for a summary's ``warnings``, or None when they hold
    no safety warning: how many there are and their codes."""
    found = safety_warnings(warnings)
    if not found:
        return None
    codes = sorted({w.get("code") for w in found if isinstance(w, dict) and w.get("code")})
    named = f" ({', '.join(codes)})" if codes else ""
    return f"--strict: {len(found)} safety warning{'s' if len(found) != 1 else ''}{named}; the results are written"
