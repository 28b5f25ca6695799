"""Chassis subsystem in joint coordinates: the hull as a floating base and each suspension link
(trailing arm + road wheel, or sliding wheel) as a one-degree-of-freedom child of it.

Kim et al. (seed 000, after Shabana) split a tracked vehicle into a chassis subsystem in joint
coordinates and a track subsystem; this module is the chassis half. Accelerations come from the
articulated-body algorithm (Featherstone 2008, ch. 7, floating base), O(n) in the number of links:
the tree is a star (hull + leaves), so each link folds into the hull with one rank-1 update and no
global mass-matrix solve.

Everything is expressed in the hull frame at the hull reference point O; the hull's spatial
velocity is (w; v_O) in body coordinates, so its time derivative is the spatial acceleration.
"""
from __future__ import annotations

import math

from .._jit import njit
from .spatial import crf, crm, spatial_inertia


@njit
def link_pose(model, j, qj, com_out, rot_out, wheel_out):
    """Centre of mass, rotation (about y for arms) and wheel centre of link ``j`` at coordinate qj."""
    px, py, pz = model.link_pivot[j, 0], model.link_pivot[j, 1], model.link_pivot[j, 2]
    if model.link_type[j] == 0:
        c, s = math.cos(qj), math.sin(qj)
        rot_out[0, 0] = c
        rot_out[0, 1] = 0.0
        rot_out[0, 2] = s
        rot_out[1, 0] = 0.0
        rot_out[1, 1] = 1.0
        rot_out[1, 2] = 0.0
        rot_out[2, 0] = -s
        rot_out[2, 1] = 0.0
        rot_out[2, 2] = c
        rx, rz = model.link_com0[j, 0] - px, model.link_com0[j, 2] - pz
        com_out[0] = px + c * rx + s * rz
        com_out[1] = model.link_com0[j, 1]
        com_out[2] = pz - s * rx + c * rz
        wx, wz = model.link_wheel0[j, 0] - px, model.link_wheel0[j, 2] - pz
        wheel_out[0] = px + c * wx + s * wz
        wheel_out[1] = model.link_wheel0[j, 1]
        wheel_out[2] = pz - s * wx + c * wz
    else:
        for k in range(3):
            for m in range(3):
                rot_out[k, m] = 1.0 if k == m else 0.0
            d = model.link_axis[j, k] * qj
            com_out[k] = model.link_com0[j, k] + d
            wheel_out[k] = model.link_wheel0[j, k] + d


@njit
def _solve_masked(A, b, mask, L, x, free, y):
    """Solve A x = b on the free DOFs (mask 1), x = 0 on the others; in-place Cholesky, 6x6.
    ``free`` (int, 6) and ``y`` (6) are scratch."""
    n = 0
    for i in range(6):
        if mask[i]:
            free[n] = i
            n += 1
    for i in range(n):
        for j in range(i + 1):
            s = A[free[i], free[j]]
            for k in range(j):
                s -= L[i, k] * L[j, k]
            if i == j:
                L[i, i] = math.sqrt(s) if s > 0.0 else 1e-300
            else:
                L[i, j] = s / L[j, j]
    for i in range(n):
        s = b[free[i]]
        for k in range(i):
            s -= L[i, k] * y[k]
        y[i] = s / L[i, i]
    for i in range(6):
        x[i] = 0.0
    for i in range(n - 1, -1, -1):
        s = y[i]
        for k in range(i + 1, n):
            s -= L[k, i] * y[k]
        y[i] = s / L[i, i]
        x[free[i]] = y[i]


@njit
def articulated_accelerations(model, ws, V, qd, f_hull, f_link, tau, mask, a_hull, qdd):
    """Hull spatial acceleration and link joint accelerations (Featherstone 2008, Table 7.1).

    V (6,) hull velocity; qd (nlink,); f_hull (6,) and f_link (nlink, 6) external spatial forces
    about O in the hull frame; tau (nlink,) joint forces; mask (6,) free hull DOFs.
    Uses ws.link_I (nlink, 6, 6), already filled for the current configuration.
    """
    IA = ws.IA
    pA = ws.pA
    for i in range(6):
        for k in range(6):
            IA[i, k] = model.hull_I[i, k]
    # Hull bias force: velocity-product term minus external forces.
    Iv = ws.tmp6a
    for i in range(6):
        s = 0.0
        for k in range(6):
            s += model.hull_I[i, k] * V[k]
        Iv[i] = s
    crf(V, Iv, ws.tmp6b)
    for i in range(6):
        pA[i] = ws.tmp6b[i] - f_hull[i]

    nl = model.link_type.shape[0]
    Vi = ws.tmp6c
    for j in range(nl):
        S = model.link_S[j]
        I = ws.link_I[j]
        for i in range(6):
            Vi[i] = V[i] + S[i] * qd[j]
        # c_j = V x (S qd): the joint axis is fixed in the hull, so this is its only bias term.
        for i in range(6):
            ws.tmp6a[i] = S[i] * qd[j]
        crm(V, ws.tmp6a, ws.link_c[j])
        for i in range(6):
            s = 0.0
            for k in range(6):
                s += I[i, k] * Vi[k]
            Iv[i] = s
        crf(Vi, Iv, ws.tmp6b)
        U = ws.link_U[j]
        D = 0.0
        for i in range(6):
            s = 0.0
            for k in range(6):
                s += I[i, k] * S[k]
            U[i] = s
            D += S[i] * s
        uj = tau[j]
        for i in range(6):
            uj -= S[i] * (ws.tmp6b[i] - f_link[j, i])
        ws.link_D[j] = D
        ws.link_u[j] = uj
        cj = ws.link_c[j]
        for i in range(6):
            s = 0.0
            for k in range(6):
                ia = I[i, k] - U[i] * U[k] / D
                IA[i, k] += ia
                s += ia * cj[k]
            pA[i] += ws.tmp6b[i] - f_link[j, i] + s + U[i] * uj / D

    for i in range(6):
        ws.tmp6a[i] = -pA[i]
    _solve_masked(IA, ws.tmp6a, mask, ws.L6, a_hull, ws.free6, ws.y6)

    for j in range(nl):
        U = ws.link_U[j]
        cj = ws.link_c[j]
        s = 0.0
        for i in range(6):
            s += U[i] * (a_hull[i] + cj[i])
        qdd[j] = (ws.link_u[j] - s) / ws.link_D[j]


@njit
def update_link_inertias(model, ws, q_links):
    """Spatial inertia of every link about O at its current coordinate (into ws.link_I)."""
    nl = model.link_type.shape[0]
    for j in range(nl):
        link_pose(model, j, q_links[j], ws.link_com[j], ws.R3, ws.link_wheel[j])
        # Rotate the link's inertia with the arm: R I0 R^T.
        R = ws.R3
        I0 = model.link_inertia0[j]
        for a in range(3):
            for b in range(3):
                s = 0.0
                for k in range(3):
                    for m in range(3):
                        s += R[a, k] * I0[k, m] * R[b, m]
                ws.I3[a, b] = s
        spatial_inertia(model.link_mass[j], ws.link_com[j], ws.I3, ws.link_I[j])
