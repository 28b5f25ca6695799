"""Penetration-area normal force of a wheel on the terrain polyline (RobSim, eqs. 1-3).

RobSim: F = kappa * S, with S the area of the rigid wheel's penetration into the ground "by
vertical displacement of the wheel centre" (section 3.4). Here S is computed exactly, as the
area of the circle inside the ground region below the polyline, summed segment by segment as the
vertical integral of the overlap under each segment:

    S_k = integral over u in segment k of clamp(w_k(u) - b(u), 0, t(u) - b(u)) du,

b and t the circle's lower and upper arcs. On flat ground this is the circular segment
R^2 acos(d/R) - d sqrt(R^2 - d^2), which for small penetration delta is RobSim eq. 3,
S = (4/3) sqrt(2R) delta^(3/2). The direction of the force is the mean outward normal of the
ground surface inside the circle, sum_k L_k n_k (L_k the length of segment k inside the circle):
by the divergence theorem it is minus the integral of the circle's outward normal over the arc
buried in the ground, so it points from the buried arc to the centre - straight up on flat
ground, normal to a slope, and from the nose to the centre against a stair nose, where a
per-segment normal would turn the riser into a wall.
"""
from __future__ import annotations

import math

from .._jit import njit


@njit
def _arc(X, R):
    """Integral of sqrt(R^2 - X^2) dX from 0 to X."""
    s = math.sqrt(max(0.0, R * R - X * X))
    return 0.5 * (X * s + R * R * math.asin(min(1.0, max(-1.0, X / R))))


@njit
def segment_overlap(ua, wa, ub, wb, cx, cz, R):
    """Overlap of the circle (centre (cx, cz), radius R) with the ground below the segment a-b.

    Points are (u, w) in a track plane; the segment may run either way along u. Returns
    (area, length inside the circle, unit upward normal nx, nz).
    """
    if ub < ua:
        ua, wa, ub, wb = ub, wb, ua, wa
    du = ub - ua
    if du <= 0.0:
        return 0.0, 0.0, 0.0, 1.0
    m = (wb - wa) / du
    inv = 1.0 / math.sqrt(1.0 + m * m)
    nx, nz = -m * inv, inv
    x1 = max(ua - cx, -R)
    x2 = min(ub - cx, R)
    if x1 >= x2:
        return 0.0, 0.0, nx, nz
    # Line relative to the centre: W(X) = p + m X.
    p = wa + m * (cx - ua) - cz
    disc = R * R * (1.0 + m * m) - p * p
    if disc <= 0.0:
        if p <= 0.0:
            return 0.0, 0.0, nx, nz
        # The line passes above the whole circle: the full height is buried.
        return 2.0 * (_arc(x2, R) - _arc(x1, R)), 0.0, nx, nz
    root = math.sqrt(disc)
    r1 = (-p * m - root) / (1.0 + m * m)
    r2 = (-p * m + root) / (1.0 + m * m)
    area = 0.0
    # Inside the chord the line runs through the circle: overlap = W(X) + s(X).
    a, b = max(x1, r1), min(x2, r2)
    if b > a:
        area += p * (b - a) + 0.5 * m * (b * b - a * a) + _arc(b, R) - _arc(a, R)
    length = max(0.0, b - a) / inv
    # Beyond the chord the line is outside the circle: above it (all buried) or below (none).
    if x1 < r1 and p + m * r1 > 0.0:
        e = min(x2, r1)
        area += 2.0 * (_arc(e, R) - _arc(x1, R))
    if x2 > r2 and p + m * r2 > 0.0:
        s = max(x1, r2)
        area += 2.0 * (_arc(x2, R) - _arc(s, R))
    return area, length, nx, nz


@njit
def flat_force(kappa, radius, delta):
    """RobSim eq. 3: F = (4/3) kappa sqrt(2R) delta^(3/2) for a penetration delta into a flat segment."""
    if delta <= 0.0:
        return 0.0
    return 4.0 / 3.0 * kappa * math.sqrt(2.0 * radius) * delta * math.sqrt(delta)
