"""Penetration-area normal force of a road wheel on a terrain segment (RobSim, eqs. 1-3).

F = kappa * S, with S the area of the wheel's circle below the segment. With the circle's bottom
approximated by the parabola z = x^2 / (2R) (the same small-penetration step that gives RobSim
eq. 2), the penetration depth at a distance x from the foot of the perpendicular is
delta - x^2 / (2R), and the area under a segment spanning [x0, x1] is

    S = delta (x1 - x0) - (x1^3 - x0^3) / (6R),

which over the whole chord |x| <= sqrt(2 R delta) is exactly RobSim eq. 3's
S = (4/3) sqrt(2R) delta^(3/2). Because the area is an integral, splitting a straight segment into
pieces gives the same total: sampling the terrain finer never double counts.
"""
from __future__ import annotations

import math

from .._jit import njit


@njit
def segment_area(ax, az, tx, tz, length, cx, cz, radius):
    """Area of the circle (centre c, ``radius``) below the segment from a along the unit tangent
    (tx, tz) for ``length``, and the penetration delta.

    Points are in a track plane's (u, w) coordinates; the segment's normal (tz, -tx) points out of
    the ground when the segment runs front to back (towards -u). Returns (area, delta); area 0
    when the circle does not reach the segment.
    """
    nx, nz = tz, -tx
    rx, rz = cx - ax, cz - az
    delta = radius - (rx * nx + rz * nz)
    if delta <= 0.0:
        return 0.0, delta
    foot = rx * tx + rz * tz
    half = math.sqrt(2.0 * radius * delta)
    x0 = max(-foot, -half)
    x1 = min(length - foot, half)
    if x1 <= x0:
        return 0.0, delta
    area = delta * (x1 - x0) - (x1 * x1 * x1 - x0 * x0 * x0) / (6.0 * radius)
    return area, delta


@njit
def flat_force(kappa, radius, delta):
    """RobSim eq. 3: F = (4/3) kappa sqrt(2R) delta^(3/2) for a penetration delta into a flat segment."""
    if delta <= 0.0:
        return 0.0
    return 4.0 / 3.0 * kappa * math.sqrt(2.0 * radius) * delta * math.sqrt(delta)
