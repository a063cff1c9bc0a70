"""The project's domain exceptions.

Every error a user can cause (a bad mission file, a broken motor or weather file, an
impossible value) is an :class:`InputError` carrying one :class:`Problem` per fault, each
naming the file and the key path (or line) at fault. The CLI is the only place that turns
these into console lines and exit codes (docs/commands.md): ``InputError`` → 2,
``SimulationError`` → 3, ``DeliveryError`` → 4.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Problem:
    """One fault in one input.

    ``source`` is the file name (or another label for the input), ``where`` the TOML key
    path (``rocket.parts[3].span``) or a location such as ``line 12``; it may be empty when
    the whole file is at fault.
    """

    source: str
    where: str
    message: str

    def __str__(self) -> str:
        if self.where:
            return f"{self.source}: {self.where}: {self.message}"
        return f"{self.source}: {self.message}"


class RocketsimError(Exception):
    """Base of all errors the library raises on purpose."""


class InputError(RocketsimError):
    """One or more problems in user input; the CLI prints one line per problem, exit 2."""

    def __init__(self, problems: list[Problem] | tuple[Problem, ...] | Problem) -> None:
        if isinstance(problems, Problem):
            problems = (problems,)
        self.problems: tuple[Problem, ...] = tuple(problems)
        super().__init__("\n".join(str(p) for p in self.problems))

    @classmethod
    def single(cls, source: str, where: str, message: str) -> "InputError":
        """Shorthand for an error with a single problem."""
        return cls((Problem(source, where, message),))


class SimulationError(RocketsimError):
    """The flight could not be simulated (never leaves the rail, non-finite state); exit 3."""


class DeliveryError(RocketsimError):
    """The launch-angle optimiser did not reach the target; exit 4.

    ``best`` holds whatever the optimiser found closest (a ``DeliveryResult``), so the CLI
    can report the closest landing point and its rail setting.
    """

    def __init__(self, message: str, best: object | None = None) -> None:
        super().__init__(message)
        self.best = best
