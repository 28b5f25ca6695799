"""The one place numba.njit is applied, so every kernel is compiled the same way.

cache=True writes compiled kernels next to the sources (or NUMBA_CACHE_DIR), so the second
process start pays no compile time. fastmath is off: it may reorder sums and break the
bit-for-bit reproducibility that studies compare against.

Kernels run with Numba's reference counting off (``_nrt=False``). The step kernels never
allocate, and with counting on every call into a function that takes the Model or Workspace
tuples increments and decrements each of their ~100 arrays: measured at ~17 ns an array, that
was most of a step's cost. Build-time code that allocates uses ``njit(alloc=True)``.
"""
from __future__ import annotations

import numba

OPTIONS = dict(cache=True, nogil=True, fastmath=False, error_model="numpy", boundscheck=False, _nrt=False)


def njit(fn=None, alloc=False, **overrides):
    opts = {**OPTIONS, **overrides}
    if alloc:
        opts["_nrt"] = True
    if fn is None:
        return lambda f: numba.njit(**opts)(f)
    return numba.njit(**opts)(fn)

