"""Mechanical energy of a built model's state, from the reference's inertias and geometry.

kinetic (every body, reference/chassis.py) + gravity (m g z of every body's centre of mass)
+ torsion bars and slides (preload * lift + k lift^2 / 2, U' = the spring's force)
+ bump stops (stop_k (lift - limit)^2 / 2 beyond the travel)
+ ground contact on flat ground z = 0: per active wheel and track plane, F = kappa S with S
  the area of the circle below the ground line (contact/area_law.py; RobSim eq. 3 for small
  penetration), so U = kappa * int S d(delta). With d the centre's distance from the line
  (S(d) = R^2 acos(d/R) - d sqrt(R^2 - d^2), d = R - delta):
  U = -kappa [R^2 (d acos(d/R) - sqrt(R^2 - d^2)) + (R^2 - d^2)^(3/2) / 3],
  zero at d = R. The line is the ground's intersection with the track plane, d measured in it,
  as the massless model does.
"""
from __future__ import annotations

import math

import numpy as np

from grouser.chassis.rotation import quat_to_matrix
from reference import chassis as ref
from reference import engine


def _contact_potential(d, r):
    """int S d(delta) for a circle of radius r whose centre is d above a line (0 when d >= r)."""
    d = np.clip(d, -r, r)
    q = np.sqrt(r * r - d * d)
    return -(r * r * (d * np.arccos(d / r) - q) + q ** 3 / 3.0)


def energy_parts(b, x, g):
    """(kinetic, gravity, springs, stops, contact) in J for the state x of the built model b."""
    m = b.model
    o = engine.offsets(m)
    ch = engine.chassis(m)
    q = x[o.q:o.q + o.nl]
    u = np.concatenate([x[o.V:o.V + 6], x[o.qd:o.qd + o.nl]])
    R = np.zeros((3, 3))
    quat_to_matrix(np.ascontiguousarray(x[3:7]), R)
    pos = x[0:3]
    T, Ug = ref.mechanical_energy_parts(ch, q, u, pos, R, g)
    lift = ch.link_sign * q
    Us = float(np.sum(ch.link_preload * lift + 0.5 * ch.link_k * lift ** 2))
    over = np.maximum(lift - ch.link_hi, 0.0) ** 2 + np.minimum(lift - ch.link_lo, 0.0) ** 2
    Ustop = float(np.sum(0.5 * ch.link_stop_k * over))
    Uc = 0.0
    side = engine.sides(m)
    offs = m.plane_offset
    for s_idx, j, r, c0, active in engine.wheels(m):
        if not active:
            continue
        if j >= 0:
            Rl, d = ref.link_frame(ch, j, q[j])
            c = Rl @ ch.link_wheel0[j] + d
        else:
            c = c0
        y, nplane, kappa = side[s_idx]
        for p in range(nplane):
            yp = y + offs[s_idx, p]
            # Height above z = 0 of the in-plane point (c_x, yp, c_z), measured perpendicular to
            # the ground's trace in the plane: divide by the trace's slope factor.
            h = pos[2] + R[2, 0] * c[0] + R[2, 1] * yp + R[2, 2] * c[2]
            Uc += kappa * _contact_potential(h / math.hypot(R[2, 0], R[2, 2]), r)
    return T, Ug, Us, Ustop, Uc


def _quat_matrices(Q):
    w, x, y, z = Q[:, 0], Q[:, 1], Q[:, 2], Q[:, 3]
    R = np.empty((Q.shape[0], 3, 3))
    R[:, 0, 0] = 1 - 2 * (y * y + z * z)
    R[:, 0, 1] = 2 * (x * y - w * z)
    R[:, 0, 2] = 2 * (x * z + w * y)
    R[:, 1, 0] = 2 * (x * y + w * z)
    R[:, 1, 1] = 1 - 2 * (x * x + z * z)
    R[:, 1, 2] = 2 * (y * z - w * x)
    R[:, 2, 0] = 2 * (x * z - w * y)
    R[:, 2, 1] = 2 * (y * z + w * x)
    R[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def energy_series(b, X, g):
    """Total energy of each state row of X, the same terms as ``energy_parts`` vectorized over
    time (the tests check the two against each other on sampled states)."""
    m = b.model
    o = engine.offsets(m)
    ch = engine.chassis(m)
    q, V, qd = X[:, o.q:o.q + o.nl], X[:, o.V:o.V + 6], X[:, o.qd:o.qd + o.nl]
    pos = X[:, 0:3]
    R = _quat_matrices(X[:, 3:7])
    E = 0.5 * np.einsum("ni,ij,nj->n", V, ch.hull_I, V)
    E += ch.hull_mass * g * (pos[:, 2] + R[:, 2, :] @ ch.hull_com)
    link_R, link_d = [], []
    for j in range(o.nl):
        axis, revolute = ref.joint_axis(ch, j)
        if revolute:
            K = ref.skew(axis)
            s, c = np.sin(q[:, j]), np.cos(q[:, j])
            Rl = np.eye(3) + s[:, None, None] * K + (1 - c)[:, None, None] * (K @ K)
            p = ch.link_pivot[j]
            d = p - Rl @ p
        else:
            Rl = np.broadcast_to(np.eye(3), (X.shape[0], 3, 3))
            d = axis[None, :] * q[:, j:j + 1]
        link_R.append(Rl)
        link_d.append(d)
        com = Rl @ ch.link_com0[j] + d
        Ic = Rl @ ch.link_inertia0[j] @ np.swapaxes(Rl, 1, 2)
        Vj = V + ref.joint_twist(ch, j)[None, :] * qd[:, j:j + 1]
        w, vO = Vj[:, :3], Vj[:, 3:]
        vc = vO + np.cross(w, com)
        mj = ch.link_mass[j]
        E += 0.5 * mj * np.sum(vc * vc, 1) + 0.5 * np.einsum("ni,nij,nj->n", w, Ic, w)
        E += mj * g * (pos[:, 2] + np.sum(R[:, 2, :] * com, 1))
    lift = q * ch.link_sign[None, :]
    E += np.sum(ch.link_preload * lift + 0.5 * ch.link_k * lift ** 2, 1)
    over = np.maximum(lift - ch.link_hi, 0.0) ** 2 + np.minimum(lift - ch.link_lo, 0.0) ** 2
    E += np.sum(0.5 * ch.link_stop_k * over, 1)
    side = engine.sides(m)
    slope = np.hypot(R[:, 2, 0], R[:, 2, 2])
    for s_idx, j, r, c0, active in engine.wheels(m):
        if not active:
            continue
        c = link_R[j] @ ch.link_wheel0[j] + link_d[j] if j >= 0 else np.broadcast_to(c0, (X.shape[0], 3))
        y, nplane, kappa = side[s_idx]
        for p in range(nplane):
            yp = y + m.plane_offset[s_idx, p]
            h = pos[:, 2] + R[:, 2, 0] * c[:, 0] + R[:, 2, 1] * yp + R[:, 2, 2] * c[:, 2]
            E += kappa * _contact_potential(h / slope, r)
    return E
