"""Exceptions users catch: bad input (SpecError) and a run that went wrong (SimulationError)."""
from __future__ import annotations


class GrouserError(Exception):
    """Base of every error grouser raises on purpose."""


class SpecError(GrouserError, ValueError):
    """A scenario, vehicle or terrain description that cannot be used.

    ``path`` names the field (``vehicle.tracks.left.roadwheels[3].radius``), ``value`` is what was
    given and ``allowed`` says what would be accepted. Several problems found at once are joined in
    the message; ``problems`` keeps them as (path, value, allowed) tuples.
    """

    def __init__(self, path: str, value: object = None, allowed: str = "", problems=None):
        self.path = path
        self.value = value
        self.allowed = allowed
        self.problems = list(problems) if problems else [(path, value, allowed)]
        super().__init__(self._message())

    def _message(self) -> str:
        lines = []
        for path, value, allowed in self.problems:
            got = "" if value is None else f" got {value!r};"
            lines.append(f"{path or '<root>'}:{got} {allowed}".rstrip())
        return "\n".join(lines)


class ResultFileError(SpecError):
    """A result file that cannot be read back: damaged, not a grouser result, or one that asks for
    more than grouser reads (an oversized dataset, a link out of the file). ``path`` is the file
    (and the object inside it: ``out/result.h5:/channels/chassis.vel.x``)."""


class SimulationError(GrouserError, RuntimeError):
    """A run that diverged, ran away or was stopped; ``result`` holds what was computed up to
    ``time``. A runaway names the ``quantity`` that passed its limit (``"track speed"``), its
    ``value`` and the ``limit`` (SI, the quantity's unit); ``phase`` is ``"settling"`` where it
    happened while the vehicle settled, else ``"run"``."""

    def __init__(self, message: str, time: float = float("nan"), body: str = "", cause: str = "",
                 result=None, quantity: str = "", value: float = float("nan"), limit: float = float("nan"),
                 phase: str = "run"):
        self.time = time
        self.body = body
        self.cause = cause
        self.result = result
        self.quantity = quantity
        self.value = value
        self.limit = limit
        self.phase = phase
        super().__init__(message)
