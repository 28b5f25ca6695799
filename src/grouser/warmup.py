"""Compile every step kernel into the on-disk cache now: ``python -m grouser.warmup [--jobs N]``.

A first run of each track kind (massless or wheeled on rigid ground, on soft soil, the segmented
chain on each), lean or full (with a band, a drawbar or the implicit step: sim/step.py
run_steps), compiles its kernel, up to a minute apiece; later runs load it from the cache
(grouser/_jit.py). ``make test`` warms the cache this way before the tests start, so that the
test workers and the processes they start (study workers, the HIL controller's loop, the FMU)
load the kernels instead of each compiling them at once on a small machine.
"""
from __future__ import annotations

import argparse
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context

#: (label, track model, soil, full): one tiny run per step kernel (sim/step.py ENTRIES), longest
#: first; the full kernels (with a drawbar, here of 0 N) after the lean ones, whose kernels they
#: call from the cache.
KINDS = tuple((label + (" (full)" if full else ""), model, soil, full) for full in (False, True)
              for label, model, soil in (("rigid", "massless", False), ("segmented", "segmented", False),
                                         ("soil", "massless", True), ("segmented on soil", "segmented", True)))


def warm(kind: tuple) -> tuple[str, float]:
    """Build and run a 20 ms planar farm40 of ``kind``; returns (label, wall time s)."""
    import grouser

    label, track_model, soil, full = kind
    t0 = time.perf_counter()
    terrain = {"type": "plane", **({"soil": "dry_sand"} if soil else {})}
    grouser.simulate(grouser.load_scenario({"vehicle": "farm40", "track_model": track_model, "planar": True,
                                            "terrain": terrain, "duration": 0.02,
                                            **({"drawbar": {"force": 0.0}} if full else {})}))
    return label, time.perf_counter() - t0


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(prog="python -m grouser.warmup", description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=1, help="processes compiling side by side (default 1)")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=max(1, args.jobs), mp_context=get_context("spawn")) as pool:
        for label, wall in pool.map(warm, KINDS):
            print(f"grouser.warmup: {label} kernel ready ({wall:.1f} s)", flush=True)
    print(f"grouser.warmup: all kernels in the cache ({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
