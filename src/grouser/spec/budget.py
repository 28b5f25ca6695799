"""The memory a scenario asks for, estimated from the spec before anything is allocated.

A run holds a few arrays whose size the user sets: the output record (samples x recorded values),
a generated road (length / resolution, times width / resolution for a grid), a heightmap, a
soil grid. Each is checked against MEMORY_BUDGET where its field is defined, so a typo such as
``resolution: 1e-6`` is a SpecError giving the estimate, not a MemoryError after minutes (or a
machine swapping). The estimates are upper bounds to within a small factor; they count 8 bytes a
value and the temporaries the builders make (a complex FFT row per road path, for instance).
"""
from __future__ import annotations

#: What one run may allocate for the arrays the spec sizes, bytes.
MEMORY_BUDGET = 2 * 2 ** 30
#: Most integration steps of one run: at 10 µs a step (the segmented M113) that is ~3 h of wall time.
MAX_STEPS = 1e9
#: Most pixels of a heightmap image (a 5000 x 4000 map at 2 cm covers 100 m x 80 m).
MAX_PIXELS = 25_000_000


def gib(nbytes: float) -> str:
    return f"{nbytes / 2 ** 30:.3g} GiB"


def check_bytes(path: str, value, nbytes: float, what: str, fix: str = "") -> None:
    """Raise when ``nbytes`` (the estimate for ``what``) is over the budget: called from a model's
    validator, ``path`` is the field relative to that model (spec.base.At), so the SpecError the
    loader makes names it."""
    from .base import At

    if not nbytes <= MEMORY_BUDGET:
        raise At(path, f"got {value!r}: {what} would take about {gib(nbytes)}, over the "
                       f"{gib(MEMORY_BUDGET)} budget (grouser.spec.budget.MEMORY_BUDGET)"
                 + (f"; {fix}" if fix else ""))
