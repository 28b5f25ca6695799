"""Spatial (6-D) vector algebra after Featherstone, "Rigid Body Dynamics Algorithms" (2008), ch. 2.

Motion vectors are (angular; linear) = (w; v_O) and force vectors (moment about O; force), both
expressed in the hull frame with O at the hull reference point. Plain functions on length-6 arrays
written out by hand, so numba turns them into straight-line code with no temporaries.
"""
from __future__ import annotations

import numpy as np

from .._jit import njit


@njit
def cross3(a, b, out):
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]


@njit
def crm(v, m, out):
    """Motion cross product v x m (Featherstone eq. 2.31)."""
    w0, w1, w2, u0, u1, u2 = v[0], v[1], v[2], v[3], v[4], v[5]
    a0, a1, a2, b0, b1, b2 = m[0], m[1], m[2], m[3], m[4], m[5]
    out[0] = w1 * a2 - w2 * a1
    out[1] = w2 * a0 - w0 * a2
    out[2] = w0 * a1 - w1 * a0
    out[3] = w1 * b2 - w2 * b1 + u1 * a2 - u2 * a1
    out[4] = w2 * b0 - w0 * b2 + u2 * a0 - u0 * a2
    out[5] = w0 * b1 - w1 * b0 + u0 * a1 - u1 * a0


@njit
def crf(v, f, out):
    """Force cross product v x* f (Featherstone eq. 2.32)."""
    w0, w1, w2, u0, u1, u2 = v[0], v[1], v[2], v[3], v[4], v[5]
    n0, n1, n2, f0, f1, f2 = f[0], f[1], f[2], f[3], f[4], f[5]
    out[0] = w1 * n2 - w2 * n1 + u1 * f2 - u2 * f1
    out[1] = w2 * n0 - w0 * n2 + u2 * f0 - u0 * f2
    out[2] = w0 * n1 - w1 * n0 + u0 * f1 - u1 * f0
    out[3] = w1 * f2 - w2 * f1
    out[4] = w2 * f0 - w0 * f2
    out[5] = w0 * f1 - w1 * f0


@njit
def matvec6(A, x, out):
    """out = A x for a 6x6 matrix (a spatial inertia times a motion vector gives a momentum)."""
    for i in range(6):
        s = 0.0
        for k in range(6):
            s += A[i, k] * x[k]
        out[i] = s


@njit(python=True)
def spatial_inertia(mass, com, inertia_com, out):
    """6x6 spatial inertia about O of a body with ``mass``, centre ``com`` and 3x3 inertia about it."""
    cx, cy, cz = com[0], com[1], com[2]
    # I_O = I_c + m (c.c 1 - c c^T): the parallel-axis theorem.
    cc = cx * cx + cy * cy + cz * cz
    for i in range(3):
        for j in range(3):
            out[i, j] = inertia_com[i, j] - mass * com[i] * com[j]
        out[i, i] += mass * cc
    # Off-diagonal blocks m [c]x and its transpose.
    out[0, 3] = 0.0
    out[0, 4] = -mass * cz
    out[0, 5] = mass * cy
    out[1, 3] = mass * cz
    out[1, 4] = 0.0
    out[1, 5] = -mass * cx
    out[2, 3] = -mass * cy
    out[2, 4] = mass * cx
    out[2, 5] = 0.0
    for i in range(3):
        for j in range(3):
            out[3 + i, j] = out[j, 3 + i]
            out[3 + i, 3 + j] = mass if i == j else 0.0


@njit
def add_point_force(f_out, px, py, pz, fx, fy, fz):
    """Accumulate a force (fx, fy, fz) applied at point p as a spatial force about O."""
    f_out[0] += py * fz - pz * fy
    f_out[1] += pz * fx - px * fz
    f_out[2] += px * fy - py * fx
    f_out[3] += fx
    f_out[4] += fy
    f_out[5] += fz


def spatial_inertia_np(mass, com, inertia_com):
    """NumPy twin used at build time and by tests."""
    out = np.zeros((6, 6))
    spatial_inertia(float(mass), np.asarray(com, float), np.asarray(inertia_com, float), out)
    return out
