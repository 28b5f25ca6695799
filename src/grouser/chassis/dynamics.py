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
from ..model.layout import (WS_LINK_C, WS_LINK_COM, WS_LINK_D, WS_LINK_F, WS_LINK_QDD, WS_LINK_TAU, WS_LINK_U, WS_LINK_WHEEL, K_u, LINK_COM0, LINK_MASS, LINK_PIVOT, LINK_S, LINK_TYPE, LINK_WHEEL0, LINK_AXIS, WS_M6_IA, WS_M6_L, WS_M3_I, WS_M3_LINK, WS_M3_TMP, WS_V6_AHULL, WS_V6_FHULL, WS_V6_PA, WS_V6_T1, WS_V6_T2, WS_V6_T3, WS_V6_Y)
from .spatial import crf, crm, matvec6, spatial_inertia


@njit
def link_pose(row, qj, com_out, rot_out, wheel_out):
    """Centre of mass, rotation (about y for arms) and wheel centre of the link ``row`` at qj."""
    px, pz = row[LINK_PIVOT], row[LINK_PIVOT + 2]
    if row[LINK_TYPE] == 0.0:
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
        rx, rz = row[LINK_COM0] - px, row[LINK_COM0 + 2] - pz
        com_out[0] = px + c * rx + s * rz
        com_out[1] = row[LINK_COM0 + 1]
        com_out[2] = pz - s * rx + c * rz
        wx, wz = row[LINK_WHEEL0] - px, row[LINK_WHEEL0 + 2] - pz
        wheel_out[0] = px + c * wx + s * wz
        wheel_out[1] = row[LINK_WHEEL0 + 1]
        wheel_out[2] = pz - s * wx + c * wz
    else:
        for k in range(3):
            for m in range(3):
                rot_out[k, m] = 1.0 if k == m else 0.0
            d = row[LINK_AXIS + k] * qj
            com_out[k] = row[LINK_COM0 + k] + d
            wheel_out[k] = row[LINK_WHEEL0 + k] + d


@njit
def _solve_masked(A, b, mask, L, x, free, y):
    """Solve A x = b on the free DOFs (mask 1), x = 0 on the others; in-place Cholesky, 6x6.
    ``free`` (int, 6) and ``y`` (6) are scratch."""
    n = 0
    for i in range(6):
        if mask[i] != 0.0:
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
def articulated_accelerations(hull_I, link, link_I, wl, m6, v6, i6, V, qd, mask):
    """Hull spatial acceleration (into v6[WS_V6_AHULL]) and joint accelerations (wl[:, WS_LINK_QDD])
    (Featherstone 2008, Table 7.1, for a floating base whose children are all leaves).

    V (6,) hull velocity; qd (nlink,); external spatial forces about O, hull frame, in
    v6[WS_V6_FHULL] and wl[:, WS_LINK_F]; joint forces in wl[:, WS_LINK_TAU]; link_I (nlink, 6, 6) already
    filled for the current configuration; mask (6,) free hull DOFs.
    """
    IA = m6[WS_M6_IA]
    pA = v6[WS_V6_PA]
    Iv = v6[WS_V6_T1]
    bias = v6[WS_V6_T2]
    tmp = v6[WS_V6_T3]
    f_hull = v6[WS_V6_FHULL]
    for i in range(6):
        for k in range(6):
            IA[i, k] = hull_I[i, k]
    # Hull bias force: velocity-product term minus external forces.
    matvec6(hull_I, V, Iv)
    crf(V, Iv, bias)
    for i in range(6):
        pA[i] = bias[i] - f_hull[i]

    # Each side's links are summed apart and the two sums added last: a mirrored vehicle's
    # left and right terms are then exact negatives in the odd entries (roll, yaw, lateral) and
    # cancel to 0.0, where one running sum over both sides kept a rounding residue that the
    # segmented chain's rattle grew into a yaw (issue 17). The hull's own odd entries are 0.0
    # there, so adding a side's sum to them is exact. Scratch: L and Y, which the solve below
    # only writes before it reads.
    IA_side = m6[WS_M6_L]
    pA_side = v6[WS_V6_Y]
    for side in range(2):
        for i in range(6):
            pA_side[i] = 0.0
            for k in range(6):
                IA_side[i, k] = 0.0
        for j in range(link.shape[0]):
            # The side by the wheel's lateral position: left (y >= 0) first.
            if (link[j, LINK_WHEEL0 + 1] < 0.0) != (side == 1):
                continue
            S = link[j, LINK_S:LINK_S + 6]
            I = link_I[j]
            w = wl[j]
            # c_j = V x (S qd): the joint axis is fixed in the hull, so this is its only bias term.
            for i in range(6):
                tmp[i] = S[i] * qd[j]
            crm(V, tmp, w[WS_LINK_C:WS_LINK_C + 6])
            for i in range(6):
                tmp[i] += V[i]
            matvec6(I, tmp, Iv)
            crf(tmp, Iv, bias)
            # U = I S over S's non-zero entries only (three for an arm, one for a slide).
            for i in range(6):
                w[WS_LINK_U + i] = 0.0
            for k in range(6):
                sk = S[k]
                if sk != 0.0:
                    for i in range(6):
                        w[WS_LINK_U + i] += I[i, k] * sk
            D = 0.0
            for i in range(6):
                D += S[i] * w[WS_LINK_U + i]
            uj = w[WS_LINK_TAU]
            for i in range(6):
                uj -= S[i] * (bias[i] - w[WS_LINK_F + i])
            w[WS_LINK_D] = D
            w[K_u] = uj
            for i in range(6):
                s = 0.0
                for k in range(6):
                    ia = I[i, k] - w[WS_LINK_U + i] * w[WS_LINK_U + k] / D
                    IA_side[i, k] += ia
                    s += ia * w[WS_LINK_C + k]
                pA_side[i] += bias[i] - w[WS_LINK_F + i] + s + w[WS_LINK_U + i] * uj / D
        for i in range(6):
            pA[i] += pA_side[i]
            for k in range(6):
                IA[i, k] += IA_side[i, k]

    for i in range(6):
        tmp[i] = -pA[i]
    a_hull = v6[WS_V6_AHULL]
    _solve_masked(IA, tmp, mask, m6[WS_M6_L], a_hull, i6, v6[WS_V6_Y])

    for j in range(link.shape[0]):
        w = wl[j]
        s = 0.0
        for i in range(6):
            s += w[WS_LINK_U + i] * (a_hull[i] + w[WS_LINK_C + i])
        w[WS_LINK_QDD] = (w[K_u] - s) / w[WS_LINK_D]


@njit
def update_link_inertias(link, link_inertia0, link_I, wl, m3, q_links):
    """Spatial inertia of every link about O at its current coordinate (into link_I), and its
    centre of mass and wheel centre (wl[:, WS_LINK_COM], wl[:, WS_LINK_WHEEL])."""
    R = m3[WS_M3_LINK]
    I3 = m3[WS_M3_I]
    for j in range(link.shape[0]):
        w = wl[j]
        link_pose(link[j], q_links[j], w[WS_LINK_COM:WS_LINK_COM + 3], R, w[WS_LINK_WHEEL:WS_LINK_WHEEL + 3])
        # Rotate the link's inertia with the arm: R I0 R^T, as two 3x3 products.
        I0 = link_inertia0[j]
        A = m3[WS_M3_TMP]
        for a in range(3):
            for b in range(3):
                A[a, b] = R[a, 0] * I0[0, b] + R[a, 1] * I0[1, b] + R[a, 2] * I0[2, b]
        for a in range(3):
            for b in range(3):
                I3[a, b] = A[a, 0] * R[b, 0] + A[a, 1] * R[b, 1] + A[a, 2] * R[b, 2]
        spatial_inertia(link[j, LINK_MASS], w[WS_LINK_COM:WS_LINK_COM + 3], I3, link_I[j])
