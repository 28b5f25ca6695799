"""The one place numba.njit is applied, so every kernel is compiled the same way.

cache=True writes compiled kernels next to the sources (or NUMBA_CACHE_DIR), so the second
process start pays no compile time. fastmath is off: it may reorder sums and break the
bit-for-bit reproducibility that studies compare against.
"""
from __future__ import annotations

import numba

OPTIONS = dict(cache=True, nogil=True, fastmath=False, error_model="numpy", boundscheck=False)


def njit(fn=None, **overrides):
    opts = {**OPTIONS, **overrides}
    if fn is None:
        return lambda f: numba.njit(**opts)(f)
    return numba.njit(**opts)(fn)
