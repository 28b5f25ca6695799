"""Rigid-body kinematics of a point on a track shoe, shared by every kernel that applies a force
to a shoe (track/segmented.py's bushings, wheels, teeth and ground; soil/shoe.py's plates): the
point's velocity v + omega x p, and a force f at p adding f to the shoe's force and p x f to its
torque (world axes, p the world offset from the shoe's centre); and the tangent axes a shoe's
ground friction and soil shear act along."""
from __future__ import annotations

import math

from .._jit import njit
from ..model.segmented import SHOE_VEL, WS_SHOE_F, WS_SHOE_R, WS_SHOE_T, WS_SHOE_WW


@njit(inline="always")
def point_velocity(x, o, zs, i, px, py, pz):
    """World velocity of the body point of shoe i (state at x[o:]) at world offset p."""
    wx, wy, wz = zs[i, WS_SHOE_WW], zs[i, WS_SHOE_WW + 1], zs[i, WS_SHOE_WW + 2]
    return (x[o + SHOE_VEL] + wy * pz - wz * py, x[o + SHOE_VEL + 1] + wz * px - wx * pz,
            x[o + SHOE_VEL + 2] + wx * py - wy * px)


@njit(inline="always")
def add_force(zs, i, px, py, pz, fx, fy, fz):
    """Force f at world offset p from shoe i's centre."""
    zs[i, WS_SHOE_F] += fx
    zs[i, WS_SHOE_F + 1] += fy
    zs[i, WS_SHOE_F + 2] += fz
    zs[i, WS_SHOE_T] += py * fz - pz * fy
    zs[i, WS_SHOE_T + 1] += pz * fx - px * fz
    zs[i, WS_SHOE_T + 2] += px * fy - py * fx


@njit(inline="always")
def ground_axes(zs, i, nx, ny, nz):
    """Tangent axes of shoe i on ground of unit normal n: t1 its x axis projected on the ground,
    t2 = n x t1; (t1x, t1y, t1z, t2x, t2y, t2z)."""
    sx, sy, sz = zs[i, WS_SHOE_R], zs[i, WS_SHOE_R + 3], zs[i, WS_SHOE_R + 6]
    d = sx * nx + sy * ny + sz * nz
    t1x, t1y, t1z = sx - d * nx, sy - d * ny, sz - d * nz
    tl = math.sqrt(t1x * t1x + t1y * t1y + t1z * t1z)
    t1x, t1y, t1z = t1x / tl, t1y / tl, t1z / tl
    return t1x, t1y, t1z, ny * t1z - nz * t1y, nz * t1x - nx * t1z, nx * t1y - ny * t1x
