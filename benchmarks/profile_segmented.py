"""Cost of each stage of a segmented-track step, each stage looped on its own (see README.md).

    python benchmarks/profile_segmented.py [hsv50_planar|m113]
"""
import sys
import time

import numpy as np

# grouser before numba: it keys numba's cache on every kernel source (grouser/_jit.py); imported
# after numba, the kernels cache beside their sources and go stale when a callee changes.
import grouser  # noqa: F401
import numba
from grouser.sim.run import build, _place, _init_shoes, _settle
from grouser.sim.step import run_steps_entry
from grouser.track.segmented import forces as S

CASE = sys.argv[1] if len(sys.argv) > 1 else "hsv50_planar"


def _loop(stage):
    @numba.njit(nogil=True)
    def run(model, terrain, ws, x, dt, n):
        for _ in range(n):
            stage(model, terrain, ws, x, dt)
    return run


STAGES = {
    "shoe kinematics": lambda m, t, w, x, dt: S.shoe_kinematics(m, w, x, False),
    "bushings": lambda m, t, w, x, dt: S.bushings(m, w, x),
    "bushings (planar)": lambda m, t, w, x, dt: S.bushings_planar(m, w, x),
    "wheel contacts": lambda m, t, w, x, dt: S.wheel_contacts(m, w, x),
    "sprocket teeth": lambda m, t, w, x, dt: S.sprocket_teeth(m, w, x),
    "ground contacts": lambda m, t, w, x, dt: S.ground_contacts(m, t, w, x, dt),
}


def main():
    from grouser.bench import CASES
    name = {"hsv50_planar": "hsv50_ride_segmented", "m113": "m113_iso_d_segmented"}.get(CASE, CASE)
    sc = grouser.load_scenario(dict(CASES[name]))
    b = build(sc)
    _place(b, sc)
    _init_shoes(b)
    _settle(b, b.dt)
    m, ws, x0, T = b.model, b.workspace, b.state.copy(), b.terrain
    N = 2000
    out = np.zeros((N, 4000))
    poses = np.zeros((N, 1 + b.off.nwheel + b.off.nshoe, 7))
    ts = []
    for _ in range(5):
        x = x0.copy()
        t0 = time.thread_time()
        run_steps_entry(m, T, b.inputs, ws, x, b.dt, N, 1 << 30, 0, out, poses, False)
        ts.append((time.thread_time() - t0) / N * 1e6)
    print(f"{'whole step':20s} {min(ts):7.2f} us/step")
    for label, fn in STAGES.items():
        f = numba.njit(fn)
        run = _loop(f)
        x = x0.copy()
        run(m, T, ws, x, b.dt, 10)
        ts = []
        for _ in range(5):
            t0 = time.thread_time()
            run(m, T, ws, x, b.dt, N)
            ts.append((time.thread_time() - t0) / N * 1e6)
        print(f"{label:20s} {min(ts):7.2f} us/step")


if __name__ == "__main__":
    main()
