"""Linearly implicit step of the chassis in joint coordinates: RobSim's "implicit numerical
methods along with analytic expressions for Jacobian matrices of stiff forces" ("Real-time model
for simulation of tracked vehicles", section 3.1), which keep the step big where the explicit
step is bound by the wheels' ground contact on their unsprung masses.

The stiff forces are linearised about the step's start, F(q + dq, v + dv) = F - K dq - C dv,
with analytic Jacobians: the ground's normal stiffness and damping on each wheel
(contact/area_law.py area_law_rates, recorded per wheel as hull-frame x-z matrices by the track
model's force pass) and every link's spring, damper and stops (chassis/suspension.py
link_rates; the idler's is the tensioner where the idler is a link), plus the settling damping.
Everything else - gravity, the friction anchors, the drive, the factitious irregularities
between wheels, the velocity products - stays explicit, at the accelerations a of the
articulated-body pass (chassis/dynamics.py). A theta-method on the linearised forces (theta = 1:
linearly implicit, Rosenbrock-Euler) gives, with h the step,

    v+ = v + h a + d,   q+ = q + h (v + theta (h a + d)),
    (M + theta h C + theta^2 h^2 K) d = -theta h^2 [C a + K (v + theta h a)].

M is the joint-space mass matrix of the star tree (the hull and one-DOF leaf links): its hull
block is hull_I + sum I_j, its hull-joint columns I_j S_j and its joint diagonal S_j^T I_j S_j,
the last two the articulated-body pass's U_j and D_j. Every stiff force acts on the hull and on
at most one joint, so the iteration matrix is an arrow - a dense 6x6 hull block, one column per
joint and a diagonal - and the Schur complement onto the hull solves it exactly with one 6x6
Cholesky, O(nlink) like the articulated-body pass. So the whole coupling of the wheels with the
hull's heave, pitch and roll is kept (the ride is that coupling); what is dropped is the turning
of the contact normals with the wheel (a geometric stiffness F / R, a fraction delta / R of the
material one) and the factitious irregularities' dependence on the wheels' positions.
"""
from __future__ import annotations

from .._jit import njit
from ..model.layout import (DOF_DAMP, LAYOUT_NLINK, LAYOUT_Q, LAYOUT_QD, LAYOUT_V, LINK_S, LINK_SETTLE,
                            LINK_SIGN, WHEEL_LINK, WS_LINK_AHJ, WS_LINK_AJJ, WS_LINK_D, WS_LINK_QDD, WS_LINK_RJ,
                            WS_LINK_U, WS_M6_A, WS_M6_L, WS_V6_AHULL, WS_V6_DV, WS_V6_R, WS_V6_T1, WS_V6_T2,
                            WS_V6_Y, WS_WHEEL_C, WS_WHEEL_CN, WS_WHEEL_KN)
from .dynamics import _solve_masked
from .suspension import link_rates

#: The theta of the linearised theta-method in a run. 1 is the linearly implicit (Rosenbrock-)
#: Euler step, L-stable, but it damps every mode by about omega h / 2 of critical: at 24 ms on
#: the M113's class D ride (tests/sim/test_implicit.py) theta 0.6 took rms pitch 4.6 % low and
#: 0.55 2.4 %. 0.5, the linearised trapezoidal rule, adds no damping to the slow modes and
#: keeps any damped mode decaying (A-stable); the stiff modes decay by their own damping (the
#: contact's hc, some 0.2-0.3 of critical on the wheel hop, and the suspension's dampers).
#: Settling, dynamic relaxation, takes theta 1 (sim/step.py).
THETA = 0.5


@njit
def _wheel_rows(model, ws, k, gx, gz):
    """The generalized rows of wheel k's hull-frame x and z velocities: hull parts into gx, gz
    ((c x e; e) for e = x, z), and (link, its x entry, its z entry), link -1 for a hull wheel."""
    ww = ws.wheel
    cx, cy, cz = ww[k, WS_WHEEL_C], ww[k, WS_WHEEL_C + 1], ww[k, WS_WHEEL_C + 2]
    gx[0], gx[1], gx[2], gx[3], gx[4], gx[5] = 0.0, cz, -cy, 1.0, 0.0, 0.0
    gz[0], gz[1], gz[2], gz[3], gz[4], gz[5] = cy, -cx, 0.0, 0.0, 0.0, 1.0
    j = int(model.wheel[k, WHEEL_LINK])
    if j < 0:
        return j, 0.0, 0.0
    S = model.link[j, LINK_S:LINK_S + 6]
    # The joint's own motion at the wheel centre (as sim/step.py kinematics).
    return j, S[1] * cz - S[2] * cy + S[3], S[0] * cy - S[1] * cx + S[5]


@njit
def implicit_accelerations(model, ws, x, dt, mask, settle, theta):
    """Replace the explicit accelerations of the articulated-body pass (ws.v6[WS_V6_AHULL],
    ws.link[:, WS_LINK_QDD]) with the linearly implicit step's velocity change over dt: on
    return, v+ = v + dt * (those). ``mask`` (6,) the free hull DOFs."""
    lay = model.layout
    nl = lay[LAYOUT_NLINK]
    ov, oq, oqd = lay[LAYOUT_V], lay[LAYOUT_Q], lay[LAYOUT_QD]
    A = ws.m6[WS_M6_A]
    r = ws.v6[WS_V6_R]
    a = ws.v6[WS_V6_AHULL]
    gx, gz = ws.v6[WS_V6_T1], ws.v6[WS_V6_T2]
    wl, ww = ws.link, ws.wheel
    wc = theta * dt               # weight of C in the matrix
    wk = wc * wc                  # and of K
    rf = theta * dt * dt          # of the right-hand side
    # Hull block: the mass matrix, and the settling damping.
    for i in range(6):
        r[i] = 0.0
        for m in range(6):
            A[i, m] = model.hull_I[i, m]
        if settle:
            c = model.dof[DOF_DAMP, i]
            A[i, i] += wc * c
            r[i] -= rf * c * a[i]
    # Joints: their inertia, and their elements' spring, damper and stops.
    for j in range(nl):
        I = ws.link_I[j]
        w = wl[j]
        for i in range(6):
            w[WS_LINK_AHJ + i] = w[WS_LINK_U + i]
            for m in range(6):
                A[i, m] += I[i, m]
        row = model.link[j]
        k, c = link_rates(row, row[LINK_SIGN] * x[oq + j])
        if settle:
            c += row[LINK_SETTLE]
        qdd = w[WS_LINK_QDD]
        w[WS_LINK_AJJ] = w[WS_LINK_D] + wc * c + wk * k
        w[WS_LINK_RJ] = -rf * (c * qdd + k * (x[oqd + j] + theta * dt * qdd))
    # Wheels: the ground's stiffness and damping through each wheel's velocity rows.
    for k in range(ww.shape[0]):
        kxx, kxz, kzz = ww[k, WS_WHEEL_KN], ww[k, WS_WHEEL_KN + 1], ww[k, WS_WHEEL_KN + 2]
        cxx, cxz, czz = ww[k, WS_WHEEL_CN], ww[k, WS_WHEEL_CN + 1], ww[k, WS_WHEEL_CN + 2]
        if kxx + kzz <= 0.0 and cxx + czz <= 0.0:
            continue
        j, jx, jz = _wheel_rows(model, ws, k, gx, gz)
        # The wheel's velocity at v + theta h a and its acceleration a, x and z.
        ux = uz = ax = az = 0.0
        for i in range(6):
            ui = x[ov + i] + theta * dt * a[i]
            ux += gx[i] * ui
            uz += gz[i] * ui
            ax += gx[i] * a[i]
            az += gz[i] * a[i]
        if j >= 0:
            qdd = wl[j, WS_LINK_QDD]
            uj = x[oqd + j] + theta * dt * qdd
            ux += jx * uj
            uz += jz * uj
            ax += jx * qdd
            az += jz * qdd
        fx = kxx * ux + kxz * uz + cxx * ax + cxz * az
        fz = kxz * ux + kzz * uz + cxz * ax + czz * az
        exx, exz, ezz = wc * cxx + wk * kxx, wc * cxz + wk * kxz, wc * czz + wk * kzz
        # A += G^T E G, r -= theta h^2 G^T f, with G the wheel's two rows.
        for i in range(6):
            hx = exx * gx[i] + exz * gz[i]
            hz = exz * gx[i] + ezz * gz[i]
            r[i] -= rf * (gx[i] * fx + gz[i] * fz)
            for m in range(6):
                A[m, i] += gx[m] * hx + gz[m] * hz
        if j >= 0:
            hx = exx * jx + exz * jz
            hz = exz * jx + ezz * jz
            w = wl[j]
            for i in range(6):
                w[WS_LINK_AHJ + i] += gx[i] * hx + gz[i] * hz
            w[WS_LINK_AJJ] += jx * hx + jz * hz
            w[WS_LINK_RJ] -= rf * (jx * fx + jz * fz)
    # Schur complement onto the hull, the hull's correction, then each joint's.
    for j in range(nl):
        w = wl[j]
        inv = 1.0 / w[WS_LINK_AJJ]
        for i in range(6):
            b = w[WS_LINK_AHJ + i] * inv
            r[i] -= b * w[WS_LINK_RJ]
            for m in range(6):
                A[i, m] -= b * w[WS_LINK_AHJ + m]
    dv = ws.v6[WS_V6_DV]
    _solve_masked(A, r, mask, ws.m6[WS_M6_L], dv, ws.i6, ws.v6[WS_V6_Y])
    inv_dt = 1.0 / dt
    for i in range(6):
        a[i] += dv[i] * inv_dt
    for j in range(nl):
        w = wl[j]
        s = w[WS_LINK_RJ]
        for i in range(6):
            s -= w[WS_LINK_AHJ + i] * dv[i]
        w[WS_LINK_QDD] += s / w[WS_LINK_AJJ] * inv_dt
