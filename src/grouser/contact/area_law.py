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

The same identity gives the force's analytic Jacobian, which RobSim's implicit step needs
(section 3.1): moving the centre by dc changes the overlap by -(sx, sz).dc, so along the
normal the area law F = kappa S (1 + hc rate) has the stiffness kappa (1 + hc rate) |s| (on
flat ground |s| is the chord, 2 sqrt(2 R delta), the derivative of eq. 3) and the damping
kappa S hc (area_law_rates). The turning of the normal with the wheel (a geometric stiffness of
order F / R) is left out: it is a fraction delta / R of the material stiffness.
"""
from __future__ import annotations

import math

from .._jit import njit
from ..model.layout import WS_WHEEL_CN, WS_WHEEL_KN


@njit
def _arc(X, R):
    """Integral of sqrt(R^2 - X^2) dX from 0 to X."""
    s = math.sqrt(max(0.0, R * R - X * X))
    return 0.5 * (X * s + R * R * math.asin(min(1.0, max(-1.0, X / R))))


@njit(inline="always")
def segment_pieces(ua, wa, ub, wb, cx, cz, R):
    """The overlap under segment a-b split into a polynomial part and arc integrals.

    Returns (poly, length, nx, nz, l0, l1, i0, i1, h0, h1): the overlap area is
    poly + 2 (arc(l1) - arc(l0)) + (arc(i1) - arc(i0)) + 2 (arc(h1) - arc(h0)), with
    arc(X) = integral of sqrt(R^2 - X^2) from 0 to X and X = u - cx; empty intervals have
    end <= start. [l0, l1] and [h0, h1] are where the segment passes above the whole circle
    (every height buried), [i0, i1] where it runs through it. ``length`` is the length of the
    segment inside the circle, (nx, nz) its upward unit normal. Kept apart from the arcs so a
    wheel's consecutive segments can share them: arcsines are the dear part.
    """
    if ub < ua:
        ua, wa, ub, wb = ub, wb, ua, wa
    du = ub - ua
    x1 = max(ua - cx, -R)
    x2 = min(ub - cx, R)
    if du <= 0.0 or x1 >= x2:
        return 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    m = (wb - wa) / du
    # Line relative to the centre: W(X) = p + m X.
    p = wa + m * (cx - ua) - cz
    q = 1.0 + m * m
    disc = R * R * q - p * p
    if disc <= 0.0 and p <= 0.0:
        return 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    inv = 1.0 / math.sqrt(q)
    nx, nz = -m * inv, inv
    if disc <= 0.0:
        return 0.0, 0.0, nx, nz, x1, x2, 0.0, 0.0, 0.0, 0.0
    root = math.sqrt(disc)
    iq = inv * inv
    r1 = (-p * m - root) * iq
    r2 = (-p * m + root) * iq
    # Inside the chord the line runs through the circle: overlap = W(X) + s(X).
    a, b = max(x1, r1), min(x2, r2)
    poly = 0.0
    if b > a:
        poly = p * (b - a) + 0.5 * m * (b * b - a * a)
    length = max(0.0, b - a) * q * inv
    # Beyond the chord the line is outside the circle: above it (all buried) or below (none).
    l0 = l1 = h0 = h1 = 0.0
    if x1 < r1 and p + m * r1 > 0.0:
        l0, l1 = x1, min(x2, r1)
    if x2 > r2 and p + m * r2 > 0.0:
        h0, h1 = max(x1, r2), x2
    return poly, length, nx, nz, l0, l1, a, b, h0, h1


@njit
def segment_overlap(ua, wa, ub, wb, cx, cz, R):
    """Overlap of the circle (centre (cx, cz), radius R) with the ground below the segment a-b.

    Points are (u, w) in a track plane; the segment may run either way along u. Returns
    (area, length inside the circle, unit upward normal nx, nz).
    """
    poly, length, nx, nz, l0, l1, i0, i1, h0, h1 = segment_pieces(ua, wa, ub, wb, cx, cz, R)
    area = poly
    if l1 > l0:
        area += 2.0 * (_arc(l1, R) - _arc(l0, R))
    if i1 > i0:
        area += _arc(i1, R) - _arc(i0, R)
    if h1 > h0:
        area += 2.0 * (_arc(h1, R) - _arc(h0, R))
    return area, length, nx, nz


@njit
def polyline_overlap(ug, wg, i0, i1, cx, cz, R):
    """Overlap of the circle with the ground below the polyline points i0..i1 (u decreasing).

    Returns (area, sx, sz, delta, length): the area, the length-weighted sum of the ground
    normals inside the circle (the force direction), the deepest penetration of the ground into
    the circle (R less the centre's distance to the nearest segment) and the length of ground
    inside it (|(sx, sz)| / length < 1 says how much the normals spread: an edge). Arc integrals
    of consecutive segments are merged into runs, so a wheel on a dip costs two arcsines, not two
    a segment.
    """
    area = 0.0
    sx = 0.0
    sz = 0.0
    total = 0.0
    dmax = 0.0
    run_a = 0.0
    run_b = 0.0
    run_f = 0.0
    for i in range(i0, i1):
        poly, length, nx, nz, l0, l1, a0, a1, h0, h1 = segment_pieces(ug[i], wg[i], ug[i + 1], wg[i + 1],
                                                                      cx, cz, R)
        if l1 <= l0 and a1 <= a0 and h1 <= h0:
            continue
        area += poly
        sx += length * nx
        sz += length * nz
        total += length
        # Depth of the deepest ground point inside the circle: R less the centre's distance to
        # the segment itself, not to its line. The line would do on flat ground, but at a stair
        # nose the tread's and the riser's lines run on under the wheel, and a wheel resting on
        # the nose would seem sunk by R (1 - cos(pitch)) and more, which the factitious
        # irregularities beside it then lose (track/massless.py subtracts the wheels' sinkage).
        ex, ez = ug[i + 1] - ug[i], wg[i + 1] - wg[i]
        gx, gz = cx - ug[i], cz - wg[i]
        tt = min(1.0, max(0.0, (gx * ex + gz * ez) / max(ex * ex + ez * ez, 1e-300)))
        qx, qz = gx - tt * ex, gz - tt * ez
        dist = math.sqrt(qx * qx + qz * qz)
        delta = R - dist if gx * nx + gz * nz >= 0.0 else R + dist
        if delta > dmax:
            dmax = delta
        # Pieces in decreasing X (the segments run front to back), merged while contiguous.
        for k in range(3):
            if k == 0:
                lo, hi, f = h0, h1, 2.0
            elif k == 1:
                lo, hi, f = a0, a1, 1.0
            else:
                lo, hi, f = l0, l1, 2.0
            if hi <= lo:
                continue
            if f == run_f and abs(hi - run_a) <= 1e-12 * R:
                run_a = lo
            else:
                if run_f > 0.0:
                    area += run_f * (_arc(run_b, R) - _arc(run_a, R))
                run_a, run_b, run_f = lo, hi, f
    if run_f > 0.0:
        area += run_f * (_arc(run_b, R) - _arc(run_a, R))
    return area, sx, sz, dmax, total


@njit
def flat_force(kappa, radius, delta):
    """RobSim eq. 3: F = (4/3) kappa sqrt(2R) delta^(3/2) for a penetration delta into a flat segment."""
    if delta <= 0.0:
        return 0.0
    return 4.0 / 3.0 * kappa * math.sqrt(2.0 * radius) * delta * math.sqrt(delta)


@njit(inline="always")
def area_law_rates(kappa, area, chord, hc, rate):
    """Normal stiffness dF/d(penetration), N/m, and damping dF/d(rate), N s/m, of the area law
    F = kappa S (1 + hc rate) at overlap ``area`` whose ground inside the circle has the
    length-weighted normal sum of magnitude ``chord`` (polyline_overlap's |(sx, sz)|)."""
    return max(0.0, kappa * (1.0 + hc * rate) * chord), kappa * area * hc


@njit(inline="always")
def add_normal_rates(ww, k, stiffness, damping, nx, nz):
    """Add a contact's stiffness and damping along the unit normal (nx, nz) to wheel k's
    hull-frame x-z matrices ws.wheel[k, WS_WHEEL_KN:], [k, WS_WHEEL_CN:] (xx, xz, zz), read by the
    implicit step (chassis/implicit.py). Any track model whose ground forces act on the wheels
    calls it beside adding the force."""
    ww[k, WS_WHEEL_KN] += stiffness * nx * nx
    ww[k, WS_WHEEL_KN + 1] += stiffness * nx * nz
    ww[k, WS_WHEEL_KN + 2] += stiffness * nz * nz
    ww[k, WS_WHEEL_CN] += damping * nx * nx
    ww[k, WS_WHEEL_CN + 1] += damping * nx * nz
    ww[k, WS_WHEEL_CN + 2] += damping * nz * nz


def area_law_stiffness(f_design: float, kappa: float, radius: float) -> float:
    """Tangent stiffness of the area-law contact (RobSim eq. 3, F = kappa (4/3) sqrt(2R)
    delta^(3/2)) at the load f_design: 1.5 F / delta."""
    delta = (f_design / (4 / 3 * kappa * math.sqrt(2 * radius))) ** (2 / 3)
    return 1.5 * f_design / delta
