"""The step pipeline, one named stage per line, and the loop over many steps in one kernel.

    kinematics -> drive -> track forces (terrain queries inside) -> running-gear forces
    -> chassis dynamics -> integrate -> record

Semi-implicit (symplectic) Euler: velocities first, then positions with the new velocities, so an
undamped system keeps its energy bounded rather than gaining it. Nothing here allocates.
"""
from __future__ import annotations

import math

from .._jit import njit
from ..chassis.dynamics import articulated_accelerations, update_link_inertias
from ..chassis.rotation import quat_integrate, quat_to_matrix
from ..chassis.spatial import add_point_force
from ..chassis.suspension import suspension_forces
from ..track.massless import massless_forces
from .drive import drive_speeds, drive_torques
from .recorder import record

OK, DIVERGED = 0, 1


@njit
def kinematics(model, ws, x):
    """Hull rotation, link poses and inertias, wheel centres and their velocities (hull frame)."""
    nl = model.link_type.shape[0]
    quat_to_matrix(x[3:7], ws.Rh)
    update_link_inertias(model, ws, x[model.off_q:model.off_q + nl])
    V = x[model.off_V:model.off_V + 6]
    wx, wy, wz, vx, vy, vz = V[0], V[1], V[2], V[3], V[4], V[5]
    for k in range(model.wheel_radius.shape[0]):
        j = model.wheel_link[k]
        if j >= 0:
            cx, cy, cz = ws.link_wheel[j, 0], ws.link_wheel[j, 1], ws.link_wheel[j, 2]
        else:
            cx, cy, cz = model.wheel_c0[k, 0], model.wheel_c0[k, 1], model.wheel_c0[k, 2]
        ws.wheel_c[k, 0] = cx
        ws.wheel_c[k, 1] = cy
        ws.wheel_c[k, 2] = cz
        ws.wheel_v[k, 0] = vx + wy * cz - wz * cy
        ws.wheel_v[k, 1] = vy + wz * cx - wx * cz
        ws.wheel_v[k, 2] = vz + wx * cy - wy * cx
        if j >= 0:
            qd = x[model.off_qd + j]
            S = model.link_S[j]
            # The joint's own motion S*qd seen at the wheel centre.
            ws.wheel_v[k, 0] += qd * (S[1] * cz - S[2] * cy + S[3])
            ws.wheel_v[k, 1] += qd * (S[2] * cx - S[0] * cz + S[4])
            ws.wheel_v[k, 2] += qd * (S[0] * cy - S[1] * cx + S[5])


@njit
def running_gear_forces(model, ws, x, settle):
    """Gravity, wheel normal forces and suspension joint forces into f_hull, f_link, tau."""
    nl = model.link_type.shape[0]
    R = ws.Rh
    g = model.gravity
    # Gravity in hull coordinates: R^T g.
    gbx = R[0, 0] * g[0] + R[1, 0] * g[1] + R[2, 0] * g[2]
    gby = R[0, 1] * g[0] + R[1, 1] * g[1] + R[2, 1] * g[2]
    gbz = R[0, 2] * g[0] + R[1, 2] * g[1] + R[2, 2] * g[2]
    m = model.hull_mass
    c = model.hull_com
    add_point_force(ws.f_hull, c[0], c[1], c[2], m * gbx, m * gby, m * gbz)
    for j in range(nl):
        for i in range(6):
            ws.f_link[j, i] = 0.0
        m = model.link_mass[j]
        c = ws.link_com[j]
        add_point_force(ws.f_link[j], c[0], c[1], c[2], m * gbx, m * gby, m * gbz)
    for k in range(model.wheel_radius.shape[0]):
        j = model.wheel_link[k]
        fx, fy, fz = ws.wheel_force[k, 0], ws.wheel_force[k, 1], ws.wheel_force[k, 2]
        cx, cy, cz = ws.wheel_c[k, 0], ws.wheel_c[k, 1], ws.wheel_c[k, 2]
        if j >= 0:
            add_point_force(ws.f_link[j], cx, cy, cz, fx, fy, fz)
        else:
            add_point_force(ws.f_hull, cx, cy, cz, fx, fy, fz)
    q = x[model.off_q:model.off_q + nl]
    qd = x[model.off_qd:model.off_qd + nl]
    suspension_forces(model, q, qd, ws.tau)
    if settle:
        # Dynamic relaxation towards static equilibrium: mass-proportional damping on every DOF.
        V = x[model.off_V:model.off_V + 6]
        for i in range(6):
            ws.f_hull[i] -= model.settle_damping[i] * V[i]
        for j in range(nl):
            ws.tau[j] -= model.link_settle_damping[j] * qd[j]


@njit
def integrate(model, ws, x, dt, mask):
    """Semi-implicit Euler: v += a dt, then q += v dt with the new v; quaternion on the group."""
    nl = model.link_type.shape[0]
    ov, oq, oqd = model.off_V, model.off_q, model.off_qd
    for i in range(6):
        if mask[i]:
            x[ov + i] += ws.a_hull[i] * dt
        else:
            x[ov + i] = 0.0
    for j in range(nl):
        x[oqd + j] += ws.qdd[j] * dt
        x[oq + j] += x[oqd + j] * dt
    R = ws.Rh
    vx, vy, vz = x[ov + 3], x[ov + 4], x[ov + 5]
    for i in range(3):
        x[i] += (R[i, 0] * vx + R[i, 1] * vy + R[i, 2] * vz) * dt
    quat_integrate(x[3:7], x[ov], x[ov + 1], x[ov + 2], dt)
    od = model.off_drive
    for s in range(2):
        x[od + s] += x[od + 2 + s] * dt
    x[model.off_time] += dt


@njit
def _diverged(model, x):
    """-2 if fine, -1 for the hull, j for link j, when a velocity is not finite or absurd."""
    for i in range(6):
        v = x[model.off_V + i]
        if not (abs(v) < 1e3):
            return -1
    for j in range(model.link_type.shape[0]):
        v = x[model.off_qd + j]
        if not (abs(v) < 1e3):
            return j
    return -2


@njit
def run_steps(model, terrain, inputs, ws, x, dt, nsteps, rec_every, rec_index, out, poses, settle):
    """Advance ``nsteps`` steps of ``dt``; record every ``rec_every`` steps into out[rec_index...].

    Returns (status, steps_done, next_rec_index, body) with body -1 for the hull or a link index.
    """
    nl = model.link_type.shape[0]
    mask = model.settle_mask if settle else model.dof_mask
    ws.mu_scale[0] = 0.0 if settle else 1.0
    for n in range(nsteps):
        for i in range(6):
            ws.f_hull[i] = 0.0
        kinematics(model, ws, x)
        drive_speeds(model, inputs, ws, x, settle)
        massless_forces(model, terrain, ws, x, x[0:3], ws.Rh, x[model.off_V:model.off_V + 6], dt,
                        ws.f_hull)
        running_gear_forces(model, ws, x, settle)
        articulated_accelerations(model, ws, x[model.off_V:model.off_V + 6],
                                  x[model.off_qd:model.off_qd + nl], ws.f_hull, ws.f_link, ws.tau,
                                  mask, ws.a_hull, ws.qdd)
        drive_torques(model, inputs, ws, x, dt, settle)
        if (ws.counter[0] % rec_every) == 0 and rec_index < out.shape[0]:
            record(model, ws, x, out[rec_index], poses[rec_index])
            rec_index += 1
        integrate(model, ws, x, dt, mask)
        ws.counter[0] += 1
        bad = _diverged(model, x)
        if bad > -2:
            return DIVERGED, n + 1, rec_index, bad
    return OK, nsteps, rec_index, -2
