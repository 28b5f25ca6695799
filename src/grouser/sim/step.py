"""The step pipeline, one named stage per line, and the loop over many steps in one kernel.

    kinematics -> drive -> [soil window] -> track forces (terrain queries inside; on soft soil
    the massless track's massless_soil; then the band's tension, where there is one) -> running-gear forces -> drawbar load -> chassis
    dynamics -> integrate -> record

Semi-implicit (symplectic) Euler: velocities first, then positions with the new velocities, so an
undamped system keeps its energy bounded rather than gaining it. With ``integrator: implicit``
(massless and wheeled on rigid ground) the chassis dynamics' accelerations are replaced by the
linearly implicit step's (chassis/implicit.py, RobSim section 3.1) before they are recorded and
integrated, positions then taken at v + theta dv. Nothing here allocates.
"""
from __future__ import annotations

import math

from .._jit import njit
from ..model.layout import (DB_ON, KIND_RIGID, KIND_SEGMENTED, KIND_SEGMENTED_SOIL, KIND_SOIL, DOF_DAMP, LAYOUT_IMPLICIT, DOF_RUN, DOF_SETTLE, LAYOUT_DRIVE, LAYOUT_NLINK, LAYOUT_NSHOE, LAYOUT_Q, LAYOUT_QD, LAYOUT_TIME, LAYOUT_V, WS_LINK_F, WS_LINK_COM, WS_LINK_QDD, WS_LINK_TAU, WS_LINK_WHEEL, LINK_MASS, LINK_S, LINK_SETTLE, WS_M3_HULL, WS_V6_AHULL, WS_V6_FHULL, WS_V6_T1, WHEEL_C0, WHEEL_LINK, WHEEL_SIDE, WS_WHEEL_C, WS_WHEEL_F, WS_WHEEL_V, LAYOUT_SOIL, LAYOUT_SOIL_MOVING,
                            DRIVE_MARGIN, LIMIT_CAP, LIMIT_E0, LIMIT_HULL_SPEED, LIMIT_LINK_RATE, LIMIT_MASS_RATIO, LIMIT_POS0,
                            LIMIT_SLACK, LIMIT_SPIN, LIMIT_TORQUE, LIMIT_TRACK_SPEED, LIMIT_UNDRIVEN, SIDE_REFF,
                            WS_SIDE_FED, WS_SIDE_TORQUE, RUNAWAY_ENERGY, RUNAWAY_HULL_SPEED, RUNAWAY_LINK,
                            RUNAWAY_SHOE, RUNAWAY_SPIN, RUNAWAY_TORQUE, RUNAWAY_TRACK_SPEED, RUNAWAY_VELOCITY)
from ..model.arrays import LIVE_SIDE, LIVE_TARGET
from ..model.band import BAND_N
from ..chassis.drawbar import drawbar_force
from ..chassis.dynamics import articulated_accelerations, update_link_inertias
from ..chassis.implicit import THETA, implicit_accelerations
from ..chassis.rotation import quat_integrate, quat_to_matrix
from ..chassis.spatial import add_point_force
from ..chassis.suspension import suspension_forces
from ..soil.grid import grid_follow
from ..track.band.forces import band_forces
from ..track.massless.forces import massless_forces
from ..track.massless.soil import massless_soil_forces
from ..track.segmented.forces import integrate_shoes, segmented_forces
from .drive import NONE, PATH, SPEED, SPEED_CONTROL, TORQUE, drive_kind, drive_speeds, drive_torques
from .recorder import record

OK, DIVERGED = 0, 1


@njit(inline="always")
def kinematics(model, ws, x):
    """Hull rotation, link poses and inertias, wheel centres and their velocities (hull frame)."""
    lay = model.layout
    nl = lay[LAYOUT_NLINK]
    quat_to_matrix(x[3:7], ws.m3[WS_M3_HULL])
    update_link_inertias(model.link, model.link_inertia0, ws.link_I, ws.link, ws.m3,
                         x[lay[LAYOUT_Q]:lay[LAYOUT_Q] + nl])
    ov, oqd = lay[LAYOUT_V], lay[LAYOUT_QD]
    wx, wy, wz, vx, vy, vz = x[ov], x[ov + 1], x[ov + 2], x[ov + 3], x[ov + 4], x[ov + 5]
    wheel, ww, wl, link = model.wheel, ws.wheel, ws.link, model.link
    for k in range(wheel.shape[0]):
        j = int(wheel[k, WHEEL_LINK])
        if j >= 0:
            cx, cy, cz = wl[j, WS_LINK_WHEEL], wl[j, WS_LINK_WHEEL + 1], wl[j, WS_LINK_WHEEL + 2]
        else:
            cx, cy, cz = wheel[k, WHEEL_C0], wheel[k, WHEEL_C0 + 1], wheel[k, WHEEL_C0 + 2]
        ww[k, WS_WHEEL_C] = cx
        ww[k, WS_WHEEL_C + 1] = cy
        ww[k, WS_WHEEL_C + 2] = cz
        ww[k, WS_WHEEL_V] = vx + wy * cz - wz * cy
        ww[k, WS_WHEEL_V + 1] = vy + wz * cx - wx * cz
        ww[k, WS_WHEEL_V + 2] = vz + wx * cy - wy * cx
        if j >= 0:
            qd = x[oqd + j]
            S = link[j, LINK_S:LINK_S + 6]
            # The joint's own motion S*qd seen at the wheel centre.
            ww[k, WS_WHEEL_V] += qd * (S[1] * cz - S[2] * cy + S[3])
            ww[k, WS_WHEEL_V + 1] += qd * (S[2] * cx - S[0] * cz + S[4])
            ww[k, WS_WHEEL_V + 2] += qd * (S[0] * cy - S[1] * cx + S[5])


@njit
def soil_window(model, ws, x):
    """Soft soil: a moving window re-centred on the vehicle (whole cells; soil/grid.py)."""
    if model.layout[LAYOUT_SOIL_MOVING] == 0:
        return
    R = ws.m3[WS_M3_HULL]
    c = model.soil_follow
    grid_follow(model.soil_grid, ws.soil_window, ws.soil_cells,
                x[0] + R[0, 0] * c[0] + R[0, 1] * c[1] + R[0, 2] * c[2],
                x[1] + R[1, 0] * c[0] + R[1, 1] * c[1] + R[1, 2] * c[2])


@njit(inline="always")
def running_gear_forces(model, ws, x, settle):
    """Gravity, wheel normal forces and suspension joint forces (ws.v6[WS_V6_FHULL], ws.link)."""
    lay = model.layout
    nl = lay[LAYOUT_NLINK]
    R = ws.m3[WS_M3_HULL]
    g = model.gravity
    f_hull = ws.v6[WS_V6_FHULL]
    wl = ws.link
    # Gravity in hull coordinates: R^T g.
    gbx = R[0, 0] * g[0] + R[1, 0] * g[1] + R[2, 0] * g[2]
    gby = R[0, 1] * g[0] + R[1, 1] * g[1] + R[2, 1] * g[2]
    gbz = R[0, 2] * g[0] + R[1, 2] * g[1] + R[2, 2] * g[2]
    m = model.hull_mass
    c = model.hull_com
    add_point_force(f_hull, c[0], c[1], c[2], m * gbx, m * gby, m * gbz)
    for j in range(nl):
        f = wl[j, WS_LINK_F:WS_LINK_F + 6]
        for i in range(6):
            f[i] = 0.0
        m = model.link[j, LINK_MASS]
        add_point_force(f, wl[j, WS_LINK_COM], wl[j, WS_LINK_COM + 1], wl[j, WS_LINK_COM + 2], m * gbx, m * gby, m * gbz)
    ww = ws.wheel
    # The hull-mounted wheels' forces summed per side, the sides added last, so that a mirrored
    # vehicle's cancel exactly in the lateral force, roll and yaw moments (issue 17; as the links'
    # in articulated_accelerations). Scratch: T1, which that reads only after writing.
    f_side = ws.v6[WS_V6_T1]
    for s in range(2):
        for i in range(6):
            f_side[i] = 0.0
        for k in range(model.wheel.shape[0]):
            if model.wheel[k, WHEEL_SIDE] != s:
                continue
            j = int(model.wheel[k, WHEEL_LINK])
            cx, cy, cz = ww[k, WS_WHEEL_C], ww[k, WS_WHEEL_C + 1], ww[k, WS_WHEEL_C + 2]
            fx, fy, fz = ww[k, WS_WHEEL_F], ww[k, WS_WHEEL_F + 1], ww[k, WS_WHEEL_F + 2]
            if j >= 0:
                add_point_force(wl[j, WS_LINK_F:WS_LINK_F + 6], cx, cy, cz, fx, fy, fz)
            else:
                add_point_force(f_side, cx, cy, cz, fx, fy, fz)
        for i in range(6):
            f_hull[i] += f_side[i]
    q = x[lay[LAYOUT_Q]:lay[LAYOUT_Q] + nl]
    qd = x[lay[LAYOUT_QD]:lay[LAYOUT_QD] + nl]
    suspension_forces(model, ws, q, qd, x[lay[LAYOUT_TIME]])
    if settle:
        # Dynamic relaxation towards static equilibrium: mass-proportional damping on every DOF.
        ov = lay[LAYOUT_V]
        for i in range(6):
            f_hull[i] -= model.dof[DOF_DAMP, i] * x[ov + i]
        for j in range(nl):
            wl[j, WS_LINK_TAU] -= model.link[j, LINK_SETTLE] * qd[j]


@njit(inline="always")
def integrate(model, ws, x, dt, mask, shoes, theta):
    """Semi-implicit Euler: v += a dt, then q += v dt with the new v; quaternion on the group.
    ``theta`` < 1 (the implicit step's theta-method) takes the positions at v + theta a dt and
    then finishes the velocities. Returns the first diverging shoe (integrate_shoes), else -1."""
    lay = model.layout
    nl = lay[LAYOUT_NLINK]
    ov, oq, oqd = lay[LAYOUT_V], lay[LAYOUT_Q], lay[LAYOUT_QD]
    a = ws.v6[WS_V6_AHULL]
    for i in range(6):
        if mask[i] != 0.0:
            x[ov + i] += a[i] * dt * theta
        else:
            x[ov + i] = 0.0
    for j in range(nl):
        x[oqd + j] += ws.link[j, WS_LINK_QDD] * dt * theta
        x[oq + j] += x[oqd + j] * dt
    R = ws.m3[WS_M3_HULL]
    vx, vy, vz = x[ov + 3], x[ov + 4], x[ov + 5]
    for i in range(3):
        x[i] += (R[i, 0] * vx + R[i, 1] * vy + R[i, 2] * vz) * dt
    quat_integrate(x[3:7], x[ov], x[ov + 1], x[ov + 2], dt)
    od = lay[LAYOUT_DRIVE]
    for s in range(2):
        x[od + s] += x[od + 2 + s] * dt
    if theta != 1.0:
        for i in range(6):
            if mask[i] != 0.0:
                x[ov + i] += a[i] * dt * (1.0 - theta)
        for j in range(nl):
            x[oqd + j] += ws.link[j, WS_LINK_QDD] * dt * (1.0 - theta)
    bad = integrate_shoes(model, ws, x, dt) if shoes else -1
    x[lay[LAYOUT_TIME]] += dt
    return bad


@njit(inline="always")
def _diverged(model, inputs, ws, x, bad_shoe, settle):
    """(RUNAWAY_* code, body) of the first sanity limit (Model.limit, compiler/pack.py
    limit_row) the step passed, else (0, -2): body -1 for the hull, j for link j, nlink + i for
    shoe i (the shoes' found while integrating them), -3 - s for side s's sprocket."""
    lay = model.layout
    lim = model.limit
    ov = lay[LAYOUT_V]
    for i in range(6):
        if not (abs(x[ov + i]) < 1e3):
            return RUNAWAY_VELOCITY, -1
    for j in range(lay[LAYOUT_NLINK]):
        if not (abs(x[lay[LAYOUT_QD] + j]) < lim[LIMIT_LINK_RATE]):
            return RUNAWAY_LINK, j
    if bad_shoe >= 0:
        return RUNAWAY_SHOE, lay[LAYOUT_NLINK] + bad_shoe
    kind = drive_kind(inputs, ws)
    # A live command past the scenario's raises the driven limits with it, up to the cap.
    cmd = 0.0
    if kind == SPEED:
        for s in range(2):
            if not math.isnan(ws.live[LIVE_SIDE + s]):
                cmd = max(cmd, abs(ws.live[LIVE_SIDE + s] * model.side[s, SIDE_REFF]))
    elif (kind == SPEED_CONTROL or kind == PATH) and not math.isnan(ws.live[LIVE_TARGET]):
        cmd = abs(ws.live[LIVE_TARGET])
    live_lim = min(lim[LIMIT_CAP], DRIVE_MARGIN * cmd)
    v2 = x[ov + 3] * x[ov + 3] + x[ov + 4] * x[ov + 4] + x[ov + 5] * x[ov + 5]
    vl = max(lim[LIMIT_HULL_SPEED], live_lim)
    if v2 > vl * vl:
        return RUNAWAY_HULL_SPEED, -1
    w2 = x[ov] * x[ov] + x[ov + 1] * x[ov + 1] + x[ov + 2] * x[ov + 2]
    if w2 > lim[LIMIT_SPIN] * lim[LIMIT_SPIN]:
        return RUNAWAY_SPIN, -1
    od = lay[LAYOUT_DRIVE]
    tl = max(lim[LIMIT_TRACK_SPEED], live_lim)
    for s in range(2):
        # The torque first: where it is past its limit, it is why the track ran away.
        if kind == TORQUE and not settle and not (abs(ws.side[s, WS_SIDE_TORQUE]) <= lim[LIMIT_TORQUE]):
            return RUNAWAY_TORQUE, -3 - s
        if not (abs(x[od + 2 + s] * model.side[s, SIDE_REFF]) <= tl):
            return RUNAWAY_TRACK_SPEED, -3 - s
    if kind != NONE and not settle:
        ws.side[0, WS_SIDE_FED] = 1.0
    elif settle or (lim[LIMIT_UNDRIVEN] > 0.5 and ws.side[0, WS_SIDE_FED] == 0.0):
        # Nothing feeds the vehicle energy: the hull's kinetic energy per kg stays under what it
        # had at the start plus what gravity gave the whole vehicle since, all of it put in the
        # hull (times the mass ratio).
        g = model.gravity
        p0 = LIMIT_POS0
        fell = g[0] * (x[0] - lim[p0]) + g[1] * (x[1] - lim[p0 + 1]) + g[2] * (x[2] - lim[p0 + 2])
        if 0.5 * v2 > lim[LIMIT_MASS_RATIO] * max(0.0, lim[LIMIT_E0] + fell) + lim[LIMIT_SLACK]:
            return RUNAWAY_ENERGY, -1
    return 0, -2


@njit(inline="always")
def run_steps(model, terrain, inputs, ws, x, dt, nsteps, rec_every, rec_index, out, poses, settle, kind, full):
    """Advance ``nsteps`` steps of ``dt``; record every ``rec_every`` steps into out[rec_index...].
    ``kind`` (model/layout.py KIND_*) and ``full`` are constants of each entry kernel below, so
    the branches they do not take are pruned and their kernels never compiled: ``full`` False
    leaves out the band, the drawbar and the implicit step, which a model without them skips at
    run time anyway (``needs_full``), and about a fifth of a first run's compile time with them.

    Returns (status, steps_done, next_rec_index, body): status 0, or what ran away
    (model/layout.py RUNAWAY_*); body -1 for the hull, a link index, nlink + a shoe index, or
    -3 - s for side s's sprocket.
    """
    lay = model.layout
    nl = lay[LAYOUT_NLINK]
    mask = model.dof[DOF_SETTLE] if settle else model.dof[DOF_RUN]
    ws.mu_scale[0] = 0.0 if settle else 1.0
    f_hull = ws.v6[WS_V6_FHULL]
    shoes = kind == KIND_SEGMENTED or kind == KIND_SEGMENTED_SOIL
    # The implicit step is compiled into the rigid-ground massless/wheeled kind only.
    implicit = full and kind == KIND_RIGID and lay[LAYOUT_IMPLICIT] != 0
    # Settling is dynamic relaxation, only its end state counts: there the L-stable theta = 1.
    theta = (1.0 if settle else THETA) if implicit else 1.0
    for n in range(nsteps):
        for i in range(6):
            f_hull[i] = 0.0
        kinematics(model, ws, x)
        drive_speeds(model, inputs, ws, x, settle)
        if kind == KIND_SOIL or kind == KIND_SEGMENTED_SOIL:
            soil_window(model, ws, x)
        if kind == KIND_SEGMENTED:
            segmented_forces(model, terrain, ws, x, dt, settle, False)
        elif kind == KIND_SEGMENTED_SOIL:
            segmented_forces(model, terrain, ws, x, dt, settle, True)
        elif kind == KIND_SOIL:
            massless_soil_forces(model, terrain, ws, x, dt)
        else:
            massless_forces(model, terrain, ws, x, dt)
        if full and (kind == KIND_RIGID or kind == KIND_SOIL):
            band_forces(model, ws, x)
        running_gear_forces(model, ws, x, settle)
        if full:
            drawbar_force(model, terrain, ws, x, settle)
        articulated_accelerations(model.hull_I, model.link, ws.link_I, ws.link, ws.m6, ws.v6, ws.i6,
                                  x[lay[LAYOUT_V]:lay[LAYOUT_V] + 6], x[lay[LAYOUT_QD]:lay[LAYOUT_QD] + nl], mask)
        if implicit:
            implicit_accelerations(model, ws, x, dt, mask, settle, theta)
        drive_torques(model, inputs, ws, x, dt, settle)
        if (ws.counter[0] % rec_every) == 0 and rec_index < out.shape[0]:
            record(model, terrain, ws, x, out[rec_index], poses[rec_index], kind, full)
            rec_index += 1
        bad_shoe = integrate(model, ws, x, dt, mask, shoes, theta)
        ws.counter[0] += 1
        what, body = _diverged(model, inputs, ws, x, bad_shoe, settle)
        if what != OK:
            return what, n + 1, rec_index, body
    return OK, nsteps, rec_index, -2


def _entry(kind, full):
    """The entry kernel for callers in Python of one ``kind`` and ``full`` (run_steps). Kernels
    run without reference counting and must only be called from other kernels; these, with it,
    own the arrays Python passes in."""
    def run_steps_kind(model, terrain, inputs, ws, x, dt, nsteps, rec_every, rec_index, out, poses, settle):
        return run_steps(model, terrain, inputs, ws, x, dt, nsteps, rec_every, rec_index, out, poses, settle,
                         kind, full)
    # One cache file each (numba names it after the function), besides the closure's own key.
    run_steps_kind.__qualname__ = run_steps_kind.__name__ = f"run_steps_{kind}_{'full' if full else 'lean'}"
    return njit(alloc=True)(run_steps_kind)


KINDS = (KIND_RIGID, KIND_SOIL, KIND_SEGMENTED, KIND_SEGMENTED_SOIL)
ENTRIES = {(k, full): _entry(k, full) for k in KINDS for full in (False, True)}


def kind_of(model) -> int:
    """The KIND_* a Model steps with."""
    lay = model.layout
    shoes, soil = lay[LAYOUT_NSHOE] > 0, lay[LAYOUT_SOIL] != 0
    return (KIND_SEGMENTED_SOIL if soil else KIND_SEGMENTED) if shoes else (KIND_SOIL if soil else KIND_RIGID)


def needs_full(model) -> bool:
    """Whether ``model`` has a band, a drawbar or the implicit step (run_steps' ``full``)."""
    return bool(model.layout[LAYOUT_IMPLICIT] != 0 or model.drawbar[DB_ON] != 0.0
                or (model.band[:, BAND_N] > 0).any())


def step_kernel(model):
    """The entry kernel for ``model``: call it as run_steps_entry is called, without the lookup."""
    return ENTRIES[kind_of(model), needs_full(model)]


def run_steps_entry(model, terrain, inputs, ws, x, dt, nsteps, rec_every, rec_index, out, poses, settle):
    """run_steps from Python, through the entry kernel of the model's kind."""
    return step_kernel(model)(model, terrain, inputs, ws, x, dt, nsteps, rec_every, rec_index, out, poses,
                              settle)
