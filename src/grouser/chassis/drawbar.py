"""A drawbar load on the hull (issue 15): the classic terramechanics test pulls the vehicle back
at its hitch with a known force and reads the slip it runs at (Wong, Theory of Ground Vehicles,
4th ed., 2008, section 2.5: drawbar pull = tractive effort - motion resistance).

The force acts at the hitch (hull frame) along the ground, backwards: the hull's heading
projected on the rigid terrain's tangent plane under the centre of mass (``ground_heading``, the
direction the slip channel measures speed along, sim/recorder.py). Its size is a (time, force)
table in Model.tables (sim/drive.py profile_value: constant, a ramp, or any table), or, to tow
the vehicle at a speed v_tow (a slip-controlled drawbar test), a stiff viscous coupling to a
towing point moving at v_tow along the line of pull: F = c (v - v_tow), v the hitch's speed
along it (v_tow ramped up from 0 over the spec's ramp, with the sprockets), c = the vehicle's
mass / TOW_TIME unless given, so the speed is held to F / c (the
reported slip is the one the vehicle runs at, whatever the error). It is off
while settling, so the static equilibrium is the unloaded vehicle's. Channels: ``drawbar.force``
(the pull, N, positive rearward) and ``drawbar.power`` (the power the vehicle delivers to the load,
force times the hitch's speed along the line of pull, W).
"""
from __future__ import annotations

import math

import numpy as np

from .._jit import njit
from ..model.layout import (DB_DAMP, DB_FORCE, DB_HITCH, DB_ON, DB_RAMP, DB_SPEED, DB_TABLE, DB_TABLE_N, DB_TOW,
                            LAYOUT_TIME, LAYOUT_V, NDRAWBAR, WB_FORCE, WB_POWER, WS_M3_HULL, WS_V6_FHULL)
from ..tables import profile_value
from ..terrain.query import terrain_height_normal
from .spatial import add_point_force

#: s: the tow coupling's time constant with the vehicle's mass, c = m / TOW_TIME; explicit in the
#: step, it is stable for steps below 2 TOW_TIME (the massless track's 5 ms on soil is 1/8 of it).
TOW_TIME = 0.02


def drawbar_row(drawbar, hull_com, first_table_row: int, total_mass: float) -> tuple[np.ndarray, list]:
    """(Model.drawbar row, table rows to append to Model.tables) of a spec.scenario.Drawbar or
    None; total_mass (kg) sets the tow coupling's default damping."""
    row = np.zeros(NDRAWBAR)
    if drawbar is None:
        return row, []
    row[DB_HITCH:DB_HITCH + 3] = hull_com if drawbar.hitch is None else drawbar.hitch
    if drawbar.speed is not None:
        row[DB_ON] = DB_TOW
        row[DB_SPEED] = drawbar.speed
        row[DB_DAMP] = drawbar.damping if drawbar.damping is not None else total_mass / TOW_TIME
        row[DB_RAMP] = drawbar.ramp
        return row, []
    table = drawbar.profile()
    row[DB_ON] = DB_FORCE
    row[DB_TABLE] = first_table_row
    row[DB_TABLE_N] = len(table)
    return row, table


@njit
def ground_heading(terrain, R, px, py, pz):
    """Unit vector along the hull's heading in the ground's tangent plane under the world point
    (px, py, pz), and the ground's unit upward normal: (ex, ey, ez, nx, ny, nz). Where there is
    no ground (a mesh's hole) the ground is taken level."""
    _, nx, ny, nz = terrain_height_normal(terrain, px, py, pz)
    hx, hy, hz = R[0, 0], R[1, 0], R[2, 0]
    d = hx * nx + hy * ny + hz * nz
    ex, ey, ez = hx - d * nx, hy - d * ny, hz - d * nz
    e = math.sqrt(ex * ex + ey * ey + ez * ez)
    if e < 1e-9:
        return 1.0, 0.0, 0.0, nx, ny, nz
    return ex / e, ey / e, ez / e, nx, ny, nz


@njit
def drawbar_force(model, terrain, ws, x, settle):
    """Add the drawbar's force at the hitch to the hull's spatial force (ws.v6[WS_V6_FHULL]) and
    store its size and power in ws.drawbar."""
    d = model.drawbar
    out = ws.drawbar
    out[WB_FORCE] = 0.0
    out[WB_POWER] = 0.0
    if d[DB_ON] == 0.0 or settle:
        return
    lay = model.layout
    R = ws.m3[WS_M3_HULL]
    c = model.hull_com
    px = x[0] + R[0, 0] * c[0] + R[0, 1] * c[1] + R[0, 2] * c[2]
    py = x[1] + R[1, 0] * c[0] + R[1, 1] * c[1] + R[1, 2] * c[2]
    pz = x[2] + R[2, 0] * c[0] + R[2, 1] * c[1] + R[2, 2] * c[2]
    ex, ey, ez, _, _, _ = ground_heading(terrain, R, px, py, pz)
    # The line of pull in hull coordinates: R^T e.
    bx = R[0, 0] * ex + R[1, 0] * ey + R[2, 0] * ez
    by = R[0, 1] * ex + R[1, 1] * ey + R[2, 1] * ez
    bz = R[0, 2] * ex + R[1, 2] * ey + R[2, 2] * ez
    hx, hy, hz = d[DB_HITCH], d[DB_HITCH + 1], d[DB_HITCH + 2]
    V = x[lay[LAYOUT_V]:lay[LAYOUT_V] + 6]
    vx = V[3] + V[1] * hz - V[2] * hy
    vy = V[4] + V[2] * hx - V[0] * hz
    vz = V[5] + V[0] * hy - V[1] * hx
    v = vx * bx + vy * by + vz * bz
    if d[DB_ON] == DB_TOW:
        t = x[lay[LAYOUT_TIME]]
        v_tow = d[DB_SPEED] * (min(1.0, t / d[DB_RAMP]) if d[DB_RAMP] > 0.0 else 1.0)
        f = d[DB_DAMP] * (v - v_tow)
    else:
        first, n = int(d[DB_TABLE]), int(d[DB_TABLE_N])
        f = profile_value(model.tables[first:first + n, 0], model.tables[first:first + n, 1], n, x[lay[LAYOUT_TIME]])
    add_point_force(ws.v6[WS_V6_FHULL], hx, hy, hz, -f * bx, -f * by, -f * bz)
    out[WB_FORCE] = f
    out[WB_POWER] = f * v
