"""Cost of the segmented chain on soft soil, by part: the whole step, and each stage of the shoes'
forces looped on its own on a state taken 1.5 s into the dry-sand run, the soil's stage also
as its plates alone (plate_force_b per shoe, with and without committing the cells); then the
counts behind them (shoes facing down, plates pressing, cells in the plates' boxes, wholly
inside, cut by an edge, on the unload-reload line). See README.md.

    python benchmarks/profile_soil.py [case] [seconds before timing]

case: a `grouser bench` case (default m113_sand_segmented).
"""
import math
import sys
import time

import numpy as np

# grouser first: it points numba's cache at a folder keyed on every kernel source
# (grouser/_jit.py); with numba imported before it, kernels cache beside their sources, and a
# kernel whose own file did not change keeps serving the callees it was compiled with.
import grouser  # noqa: F401
import numba
from grouser.sim.run import build, _place, _init_shoes, _settle
from grouser.sim.step import run_steps_entry
from grouser.track.segmented import forces as S
from grouser.soil import shoe as SH
from grouser.soil.grid import plate_force_b
from grouser.model.segmented import CHAIN_FIRST, CHAIN_N, CHAIN_PTS, CHAIN_HALF_PITCH, CHAIN_WIDTH, SHOE_NSTATE, WS_SHOE_R
from grouser.model.layout import LAYOUT_SHOE
from grouser.model.soil import SOILGRID_X0, SOILGRID_Y0, SOILGRID_DX, SOILGRID_DY, SOILWIN_NX, SOILWIN_NY

from profile_segmented import STAGES as SEGMENTED_STAGES, _loop

CASE = sys.argv[1] if len(sys.argv) > 1 else "m113_sand_segmented"
WARM = float(sys.argv[2]) if len(sys.argv) > 2 else 1.5
N = 2000


@numba.njit
def _plates(model, terrain, ws, x, dt):
    _plates_c(model, terrain, ws, x, False)


@numba.njit
def _plates_commit(model, terrain, ws, x, dt):
    _plates_c(model, terrain, ws, x, True)


@numba.njit
def _plates_c(model, terrain, ws, x, commit):
    # shoes_on_soil's plates alone: the same plate calls on the same state (level ground: the
    # face's drop from the vertical), no shear, no forces.
    lay = model.layout
    zs = ws.shoe
    for s in range(2):
        ch = model.chain[s]
        first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
        face, seg, width = ch[CHAIN_PTS + 2], 2.0 * ch[CHAIN_HALF_PITCH], ch[CHAIN_WIDTH]
        for i in range(first, first + n):
            o = lay[LAYOUT_SHOE] + SHOE_NSTATE * i
            R9 = zs[i, WS_SHOE_R:WS_SHOE_R + 9]
            if -R9[8] < SH.MIN_NORMAL_Z:
                continue
            cx, cy, cz = x[o] + R9[2] * face, x[o + 1] + R9[5] * face, x[o + 2] + R9[8] * face
            zr = terrain.plane_z0 + terrain.plane_dzdx * cx + terrain.plane_dzdy * cy
            sl = math.sqrt(R9[0] * R9[0] + R9[3] * R9[3])
            drop = abs(R9[6]) * 0.5 * seg
            if zr - (cz - drop) > 0.0:
                plate_force_b(model.soil, model.soil_grid, ws.soil_window, ws.soil_cells, cx, cy,
                              R9[0] / sl, R9[3] / sl, seg * sl, width, width, zr, cz - drop, commit)


@numba.njit
def _counts(model, terrain, ws, x):
    # (shoes, facing down, plates pressing, cells in the plates' boxes, wholly inside, cut by an
    # edge, on the unload-reload line, of those cut)
    lay = model.layout
    zs = ws.shoe
    grid, window = model.soil_grid, ws.soil_window
    out = np.zeros(8)
    cells = ws.soil_cells
    nxw, nyw = window[SOILWIN_NX], window[SOILWIN_NY]
    for s in range(2):
        ch = model.chain[s]
        first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
        face, seg, width = ch[CHAIN_PTS + 2], 2.0 * ch[CHAIN_HALF_PITCH], ch[CHAIN_WIDTH]
        for i in range(first, first + n):
            out[0] += 1
            o = lay[LAYOUT_SHOE] + SHOE_NSTATE * i
            R9 = zs[i, WS_SHOE_R:WS_SHOE_R + 9]
            if -R9[8] < SH.MIN_NORMAL_Z:
                continue
            out[1] += 1
            cx, cy, cz = x[o] + R9[2] * face, x[o + 1] + R9[5] * face, x[o + 2] + R9[8] * face
            zr = terrain.plane_z0 + terrain.plane_dzdx * cx + terrain.plane_dzdy * cy
            sl = math.sqrt(R9[0] * R9[0] + R9[3] * R9[3])
            ux, uy = R9[0] / sl, R9[3] / sl
            drop = abs(R9[6]) * 0.5 * seg
            z = zr - (cz - drop)
            if z <= 0.0:
                continue
            out[2] += 1
            hl, hw = 0.5 * seg * sl, 0.5 * width
            ex, ey = hl * abs(ux) + hw * abs(uy), hl * abs(uy) + hw * abs(ux)
            gx0, gy0, dx, dy = grid[SOILGRID_X0], grid[SOILGRID_Y0], grid[SOILGRID_DX], grid[SOILGRID_DY]
            ia = int(math.floor((cx - ex - gx0) / dx))
            ib = int(math.floor((cx + ex - gx0) / dx))
            ja = int(math.floor((cy - ey - gy0) / dy))
            jb = int(math.floor((cy + ey - gy0) / dy))
            es = 0.5 * (dx * abs(ux) + dy * abs(uy))
            et = 0.5 * (dx * abs(uy) + dy * abs(ux))
            for ii in range(ia, ib + 1):
                for jj in range(ja, jb + 1):
                    out[3] += 1
                    mx, my = gx0 + (ii + 0.5) * dx - cx, gy0 + (jj + 0.5) * dy - cy
                    a, t = mx * ux + my * uy, -mx * uy + my * ux
                    if abs(a) >= hl + es or abs(t) >= hw + et:
                        continue
                    inside = abs(a) <= hl - es and abs(t) <= hw - et
                    if inside:
                        out[4] += 1
                    else:
                        out[5] += 1
                    k = (ii % nxw) * nyw + jj % nyw
                    if z < cells[k, 0]:
                        out[6] += 1
                        if not inside:
                            out[7] += 1
    return out


# The chain's stages from profile_segmented.py, the rigid ground's contacts replaced by the soil's.
STAGES = {k: v for k, v in SEGMENTED_STAGES.items() if k not in ("bushings (planar)", "ground contacts")}
STAGES.update({
    "shoes on soil (2 sides)": lambda m, t, w, x, dt: (SH.shoes_on_soil(m, t, w, x, dt, 0),
                                                       SH.shoes_on_soil(m, t, w, x, dt, 1)),
    "  their plates alone": _plates,
    "  the same, committing": _plates_commit,
    "integrate shoes": lambda m, t, w, x, dt: S.integrate_shoes(m, w, x, dt),
})


def _time_stage(fn, m, T, ws, x, dt):
    f = fn if isinstance(fn, numba.core.registry.CPUDispatcher) else numba.njit(fn)
    run = _loop(f)
    run(m, T, ws, x, dt, 10)
    ts = []
    for _ in range(5):
        t0 = time.thread_time()
        run(m, T, ws, x, dt, N)
        ts.append((time.thread_time() - t0) / N * 1e6)
    return min(ts)


def main():
    from grouser.bench import CASES
    sc = grouser.load_scenario(dict(CASES[CASE]))
    b = build(sc)
    _place(b, sc)
    _init_shoes(b)
    _settle(b, b.dt)
    m, ws, T = b.model, b.workspace, b.terrain
    nwarm = int(round(WARM / b.dt))
    out = np.zeros((N, 4000))
    poses = np.zeros((N + nwarm, 1 + b.off.nwheel + b.off.nshoe, 7))
    run_steps_entry(m, T, b.inputs, ws, b.state, b.dt, nwarm, 1 << 30, 0, out, poses, False)
    x0, cells0, win0 = b.state.copy(), ws.soil_cells.copy(), ws.soil_window.copy()
    ts = []
    for _ in range(5):
        x = x0.copy()
        ws.soil_cells[:] = cells0
        ws.soil_window[:] = win0
        t0 = time.thread_time()
        run_steps_entry(m, T, b.inputs, ws, x, b.dt, N, 1 << 30, 0, out, poses, False)
        ts.append((time.thread_time() - t0) / N * 1e6)
    print(f"{CASE} at t = {WARM} s, dt = {b.dt * 1e3:.2f} ms; thread CPU time, best of 5 x {N} steps")
    print(f"{'whole step':26s} {min(ts):7.2f} us/step")
    x = x0.copy()
    ws.soil_cells[:] = cells0
    ws.soil_window[:] = win0
    # One step's workspace (rotations, wheels) for the stages to start from.
    run_steps_entry(m, T, b.inputs, ws, x, b.dt, 1, 1 << 30, 0, out, poses, False)
    S.shoe_kinematics(m, ws, x, False)
    c = _counts(m, T, ws, x)
    for label, fn in STAGES.items():
        print(f"{label:26s} {_time_stage(fn, m, T, ws, x, b.dt):7.2f} us/step")
    print(f"shoes {c[0]:.0f}, facing down {c[1]:.0f}, plates pressing {c[2]:.0f}; cells in their boxes "
          f"{c[3]:.0f}, wholly inside {c[4]:.0f}, cut by an edge {c[5]:.0f} "
          f"({c[3] / max(c[2], 1):.1f} / {c[4] / max(c[2], 1):.1f} / {c[5] / max(c[2], 1):.1f} a plate); "
          f"on the unload-reload line {c[6]:.0f}, of them cut {c[7]:.0f}")


if __name__ == "__main__":
    main()
