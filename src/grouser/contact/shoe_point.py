"""Rigid-body kinematics of a point on a track shoe, shared by every kernel that applies a force
to a shoe (track/segmented.py's bushings, wheels, teeth and ground; soil/shoe.py's plates): the
point's velocity v + omega x p, and a force f at p adding f to the shoe's force and p x f to its
torque (world axes, p the world offset from the shoe's centre)."""
from __future__ import annotations

from .._jit import njit
from ..model.segmented import SHOE_VEL, WS_SHOE_F, WS_SHOE_T, WS_SHOE_WW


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
