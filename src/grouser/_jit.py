"""The one place numba.njit is applied, so every kernel is compiled the same way.

cache=True writes compiled kernels next to the sources (or NUMBA_CACHE_DIR), so the second
process start pays no compile time. fastmath is off: it may reorder sums and break the
bit-for-bit reproducibility that studies compare against.

Kernels run with Numba's reference counting off (``_nrt=False``). The step kernels never
allocate, and with counting on every call into a function that takes the Model or Workspace
tuples increments and decrements each of their arrays: ~6 us of a ~19 us step on the M113.
Code that allocates uses ``njit(alloc=True)``, and so do the entry points Python calls
(``run_steps_entry``, the terrain's ``height``): they own the arrays Python hands in and pass
them on to the kernels.
"""
from __future__ import annotations

import hashlib
import os
from pathlib import Path


# Packages no kernel reads: editing them must not throw the compiled kernels away.
_NOT_KERNELS = ("spec", "study", "analysis", "results", "library", "hil", "cli.py", "bench.py", "__init__.py")
# Files inside kernel packages that hold no kernel and that no kernel imports (the stepping API
# and the real-time pacing call the kernels from Python).
_NOT_KERNEL_FILES = ("sim/simulation.py", "sim/realtime.py")


def _cache_dir() -> str:
    # Numba invalidates a cached kernel only when its own file changes, not when a kernel it
    # calls in another module (or a constant it folds) does; keying the cache on every source
    # file the kernels can reach makes a stale kernel impossible at the cost of one recompile.
    root = Path(__file__).parent
    h = hashlib.sha1()
    for f in sorted(root.rglob("*.py")):
        rel = f.relative_to(root).parts
        if rel[0] in _NOT_KERNELS or "/".join(rel) in _NOT_KERNEL_FILES:
            continue
        h.update(str(f.relative_to(root)).encode())
        h.update(f.read_bytes())
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "grouser", "numba-" + h.hexdigest()[:12])


if not os.environ.get("NUMBA_CACHE_DIR"):
    os.environ["NUMBA_CACHE_DIR"] = _cache_dir()

import numba  # noqa: E402  (after NUMBA_CACHE_DIR is set)

OPTIONS = dict(cache=True, nogil=True, fastmath=False, error_model="numpy", boundscheck=False, _nrt=False)


def njit(fn=None, alloc=False, **overrides):
    opts = {**OPTIONS, **overrides}
    if alloc:
        opts["_nrt"] = True
    if fn is None:
        return lambda f: numba.njit(**opts)(f)
    return numba.njit(**opts)(fn)

