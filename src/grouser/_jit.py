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

The other kernels are compiled without numba's CPython and C wrappers (``Kernel``), which only
a call from Python needs; ``njit(python=True)`` keeps the wrapper of a kernel that the compiler
or the reports call from Python.
"""
from __future__ import annotations

import hashlib
import os
import re
from pathlib import Path


_IMPORT = re.compile(r"^\s*from (\.*)([\w.]*) import ([\w, ()]+)", re.M)


def _kernel_sources(root: Path) -> list[Path]:
    """The files kernels can reach: every module that defines one (an @njit function) and, again
    and again, the grouser modules those import from (constants numba folds, such as the
    model/ columns). Editing anything else (the compiler, the CLI, specs, reports) keeps the
    compiled kernels."""
    texts = {f: f.read_text() for f in root.rglob("*.py")}
    todo = [f for f, t in texts.items() if re.search(r"^\s*@njit", t, re.M)]
    seen = set(todo)
    while todo:
        f = todo.pop()
        pkg = f.parent if f.name != "__init__.py" else f.parent
        for dots, mod, names in _IMPORT.findall(texts[f]):
            if not dots:
                continue
            base = pkg
            for _ in range(len(dots) - 1):
                base = base.parent
            target = base.joinpath(*mod.split(".")) if mod else base
            cands = [target.with_suffix(".py"), target / "__init__.py"]
            cands += [target / (n.strip(" ()") + ".py") for n in names.split(",")]
            for c in cands:
                if c in texts and c not in seen:
                    seen.add(c)
                    todo.append(c)
    return sorted(seen)


def _cache_dir() -> str:
    # Numba invalidates a cached kernel only when its own file changes, not when a kernel it
    # calls in another module (or a constant it folds) does; keying the cache on every source
    # file the kernels can reach makes a stale kernel impossible at the cost of one recompile.
    root = Path(__file__).parent
    h = hashlib.sha1()
    for f in _kernel_sources(root):
        h.update(str(f.relative_to(root)).encode())
        h.update(f.read_bytes())
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "grouser", "numba-" + h.hexdigest()[:12])


if not os.environ.get("NUMBA_CACHE_DIR"):
    os.environ["NUMBA_CACHE_DIR"] = _cache_dir()

import numba  # noqa: E402  (after NUMBA_CACHE_DIR is set)
from numba.core.registry import CPUDispatcher  # noqa: E402

OPTIONS = dict(cache=True, nogil=True, fastmath=False, error_model="numpy", boundscheck=False, _nrt=False)


class Kernel(CPUDispatcher):
    """A kernel compiled without numba's CPython and C wrappers, for other kernels to call.

    A wrapper unboxes each array of each tuple argument (the Model, Terrain and Workspace hold
    ~70 between them) and was about a quarter of a first run's compile time. Called from Python (the
    tests do), a Kernel goes through ``python_call``, an entry kernel with reference counting."""

    def __call__(self, *args, **kwargs):
        if kwargs:
            raise TypeError(f"{self.py_func.__name__}: a kernel called from Python takes positional arguments")
        return python_call(self, *args)


def njit(fn=None, alloc=False, python=False, **overrides):
    """numba.njit with grouser's options. ``alloc``: code that allocates, and the entry points
    Python calls, with reference counting; ``python``: a kernel that Python code calls too (its
    wrapper compiled with it); otherwise a Kernel, or numba's own inlining where asked."""
    opts = {**OPTIONS, **overrides}
    if alloc or python or opts.get("inline", "never") != "never":
        if alloc:
            opts["_nrt"] = True
        return (lambda f: numba.njit(**opts)(f)) if fn is None else numba.njit(**opts)(fn)

    def kernel(f):
        options = dict(opts)
        cache = options.pop("cache")
        disp = Kernel(py_func=f, locals={}, targetoptions={**options, "nopython": True, "no_cpython_wrapper": True,
                                                           "no_cfunc_wrapper": True})
        if cache:
            disp.enable_caching()
        return disp

    return kernel if fn is None else kernel(fn)


@numba.njit(nogil=True, error_model="numpy")
def python_call(kernel, *args):
    """A Kernel called from Python (compiled per kernel and argument types, not cached: numba
    keys its cache on the kernel's identity, new in every process)."""
    return kernel(*args)

