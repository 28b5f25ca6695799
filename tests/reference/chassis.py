"""Slow, obvious NumPy reference for the chassis dynamics (hull floating base + one-DOF links).

Nothing here shares code with grouser.chassis: the geometry of each link is rebuilt from the
model's raw arrays (pivot, axis, mass, centre of mass and inertia at q = 0) with Rodrigues'
formula, the mass matrix comes from the kinetic energy of every body, and the velocity-product
(bias) forces from a finite-difference time derivative of every body's momentum in the world
frame along the motion with zero generalized acceleration. No spatial-algebra shortcuts.

Conventions, as the engine states them (chassis/dynamics.py): generalized velocity
u = (w, v_O, qd_1..qd_n), with (w, v_O) the hull's angular velocity and the velocity of the hull
reference point O, both in hull coordinates; spatial forces are (moment about O; force) in hull
coordinates; a link's joint force tau_j does work tau_j * qd_j.
"""
from __future__ import annotations

import numpy as np
from scipy.linalg import expm


def skew(a):
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def rot(axis, angle):
    """Rodrigues: rotation by ``angle`` about the unit ``axis``."""
    k = np.asarray(axis, float)
    k = k / np.linalg.norm(k)
    K = skew(k)
    return np.eye(3) + np.sin(angle) * K + (1.0 - np.cos(angle)) * K @ K


def joint_axis(model, j):
    """(axis direction, is_revolute): a revolute joint turns about hull y through its pivot."""
    if model.link_type[j] == 0:
        return np.array([0.0, 1.0, 0.0]), True
    return np.asarray(model.link_axis[j], float), False


def joint_twist(model, j):
    """Unit twist of joint j in hull coordinates, (angular; velocity of the point at O)."""
    axis, revolute = joint_axis(model, j)
    if revolute:
        p = np.asarray(model.link_pivot[j], float)
        # A point r of a body turning about an axis through p: v(r) = w x (r - p); at r = O:
        # v_O = -w x p = p x w.
        return np.concatenate([axis, np.cross(p, axis)])
    return np.concatenate([np.zeros(3), axis])


def link_frame(model, j, q):
    """(R, d): the link's displacement relative to the hull, r_hull = R r_link0 + d."""
    axis, revolute = joint_axis(model, j)
    if revolute:
        p = np.asarray(model.link_pivot[j], float)
        R = rot(axis, q)
        return R, p - R @ p
    return np.eye(3), axis * q


def bodies(model, q):
    """Every body at coordinates q: (mass, com, 3x3 inertia about the com), hull coordinates.

    Body 0 is the hull, body 1 + j link j."""
    hI = np.asarray(model.hull_I, float)
    m_h = float(model.hull_mass)
    c_h = np.asarray(model.hull_com, float)
    # The hull's rotational inertia about its com from its 6x6 spatial inertia about O:
    # the top-left block is I_c + m (c.c 1 - c c^T) (the parallel-axis theorem, undone here).
    Ic_h = hI[:3, :3] - m_h * (c_h @ c_h * np.eye(3) - np.outer(c_h, c_h))
    out = [(m_h, c_h, Ic_h)]
    for j in range(model.link_type.shape[0]):
        R, d = link_frame(model, j, q[j])
        c = R @ np.asarray(model.link_com0[j], float) + d
        Ic = R @ np.asarray(model.link_inertia0[j], float) @ R.T
        out.append((float(model.link_mass[j]), c, Ic))
    return out


def body_velocities(model, u):
    """(w, v_O) of every body in hull coordinates for the generalized velocity u."""
    V = np.asarray(u[:6], float)
    out = [V.copy()]
    for j in range(model.link_type.shape[0]):
        out.append(V + joint_twist(model, j) * u[6 + j])
    return out


def kinetic_energy(model, q, u):
    """Sum over bodies of 1/2 m |v_c|^2 + 1/2 w . I_c w, v_c = v_O + w x c."""
    T = 0.0
    for (m, c, Ic), Vb in zip(bodies(model, q), body_velocities(model, u)):
        w, vO = Vb[:3], Vb[3:]
        vc = vO + np.cross(w, c)
        T += 0.5 * m * vc @ vc + 0.5 * w @ Ic @ w
    return T


def mass_matrix(model, q):
    """M_ij from the kinetic energy of unit generalized velocities: M_ii = 2 T(e_i),
    M_ij = T(e_i + e_j) - T(e_i) - T(e_j)."""
    n = 6 + model.link_type.shape[0]
    E = np.eye(n)
    Ti = [kinetic_energy(model, q, E[i]) for i in range(n)]
    M = np.zeros((n, n))
    for i in range(n):
        M[i, i] = 2.0 * Ti[i]
        for j in range(i):
            M[i, j] = M[j, i] = kinetic_energy(model, q, E[i] + E[j]) - Ti[i] - Ti[j]
    return M


def _hull_pose(V, t):
    """Hull pose at time t for a constant body-frame twist V from the identity: exp(t V^)."""
    X = np.zeros((4, 4))
    X[:3, :3] = skew(V[:3])
    X[:3, 3] = V[3:]
    T = expm(t * X)
    return T[:3, :3], T[:3, 3]


def world_momenta(model, q0, u, t):
    """World-frame (angular momentum about the world origin; linear momentum) of every body at
    time t of the motion with zero generalized acceleration: the hull's body twist constant, the
    joints at constant rate (q = q0 + qd t). The hull frame coincides with the world at t = 0."""
    nl = model.link_type.shape[0]
    V = np.asarray(u[:6], float)
    qd = np.asarray(u[6:], float)
    Rh, ph = _hull_pose(V, t)
    q = q0 + qd * t
    out = []
    for (m, c, Ic), Vb in zip(bodies(model, q), body_velocities(model, np.concatenate([V, qd]))):
        w_b, vO_b = Vb[:3], Vb[3:]
        vc_b = vO_b + np.cross(w_b, c)
        # To the world: directions rotate with the hull; the com is placed by the hull's pose.
        cw = Rh @ c + ph
        ww = Rh @ w_b
        vcw = Rh @ vc_b
        Icw = Rh @ Ic @ Rh.T
        lin = m * vcw
        ang = Icw @ ww + np.cross(cw, lin)
        out.append(np.concatenate([ang, lin]))
    assert len(out) == nl + 1
    return out


def bias_forces(model, q, u, eps=None):
    """Generalized velocity-product forces C(q, u): the generalized force needed for zero
    generalized acceleration, from the rate of change of every body's world momentum (a
    five-point central difference in time) projected on each generalized velocity's body twist
    (virtual power).

    The difference's error is O((eps w)^4) for rotation rates w, round-off O(1e-16 / (eps w));
    eps = 2e-3 / max(w, 1) makes them ~1e-11 and ~1e-13 relative."""
    nl = model.link_type.shape[0]
    if eps is None:
        rate = max(1.0, float(np.max(np.abs(u[:3]))), float(np.max(np.abs(u[6:]), initial=0.0)))
        eps = 2e-3 / rate
    ts = np.array([-2.0, -1.0, 1.0, 2.0]) * eps
    wts = np.array([1.0, -8.0, 8.0, -1.0]) / (12.0 * eps)
    h = [world_momenta(model, q, u, t) for t in ts]
    C = np.zeros(6 + nl)
    for b in range(nl + 1):
        hdot = sum(wt * hk[b] for wt, hk in zip(wts, h))
        # At t = 0 the world and hull frames coincide, so hdot is already in hull coordinates:
        # a spatial force (moment about O; force). Body b moves with V (+ S_j for a link).
        C[:6] += hdot
        if b > 0:
            C[6 + b - 1] += joint_twist(model, b - 1) @ hdot
    return C


def generalized_forces(model, f_hull, f_link, tau):
    """Generalized forces of spatial forces on the hull and the links and the joint forces."""
    nl = model.link_type.shape[0]
    Q = np.zeros(6 + nl)
    Q[:6] = f_hull
    for j in range(nl):
        Q[:6] += f_link[j]
        Q[6 + j] = tau[j] + joint_twist(model, j) @ f_link[j]
    return Q


def accelerations(model, q, u, f_hull, f_link, tau, mask=None):
    """(hull spatial acceleration (6,), joint accelerations (nl,)) from M a = Q - C; hull DOFs
    with mask 0 are held (zero acceleration, their rows dropped)."""
    M = mass_matrix(model, q)
    rhs = generalized_forces(model, f_hull, f_link, tau) - bias_forces(model, q, u)
    n = M.shape[0]
    free = np.ones(n, bool)
    if mask is not None:
        free[:6] = np.asarray(mask, bool)
    a = np.zeros(n)
    a[free] = np.linalg.solve(M[np.ix_(free, free)], rhs[free])
    return a[:6], a[6:]


def link_com_world(model, q, pos, R):
    """World centres of mass of the hull and every link for the hull pose (pos, R)."""
    return [pos + R @ c for _, c, _ in bodies(model, q)]


def mechanical_energy_parts(model, q, u, pos, R, g):
    """(kinetic, gravitational potential m g z of every body) at the hull pose (pos, R)."""
    T = kinetic_energy(model, q, u)
    U = 0.0
    for (m, c, _), cw in zip(bodies(model, q), link_com_world(model, q, pos, R)):
        U += m * g * cw[2]
    return T, U
