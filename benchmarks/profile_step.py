"""Cost of each part of a massless-track step, by switching parts off (see README.md)."""
import sys
import time

import numpy as np

import grouser
from grouser.bench import CASES
from grouser.sim.run import build, _place, _settle
from grouser.sim.step import run_steps_entry
from grouser.model.layout import *  # noqa: F403
from grouser.model.massless import *  # noqa: F403
from grouser.model.segmented import *  # noqa: F403
CASE = sys.argv[1] if len(sys.argv) > 1 else "m113_iso_d_massless_2planes"
sc = grouser.load_scenario(dict(CASES[CASE]))
b = build(sc); _place(b, sc); _settle(b, b.dt)
m, ws, x0, T, inp = b.model, b.workspace, b.state.copy(), b.terrain, b.inputs
N = 3000
out = np.zeros((N, 200)); poses = np.zeros((N, 20, 7))
def run(model, label, terrain=T):
    ts = []
    for r in range(5):
        x = x0.copy(); ws.counter[0] = 0
        t0 = time.perf_counter(); run_steps_entry(model, terrain, inp, ws, x, b.dt, N, 3, 0, out, poses, False); ts.append((time.perf_counter()-t0)/N*1e6)
    print(f"{label:40s} {min(ts):6.2f} us/step")
run(m, "full")
ml = m.massless.copy(); ml[MASSLESS_FACTITIOUS] = 0
run(m._replace(massless=ml), "no factitious")
w = m.wheel.copy(); w[:, WHEEL_ACTIVE] = 0
run(m._replace(massless=ml, wheel=w), "no contacts (sampling + chassis)")
sd = m.side.copy(); sd[:, SIDE_NPLANE] = 0
run(m._replace(massless=ml, wheel=w, side=sd), "no planes (chassis only)")
from grouser.terrain import build_terrain
from grouser.spec.terrain import Plane
run(m, "full on a plane", build_terrain(Plane()))
