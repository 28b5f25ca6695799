"""Hull orientation as a unit quaternion (w, x, y, z); rotation matrices; ZYX Euler angles.

Euler angles follow ISO 8855: yaw about z, then pitch about y (positive nose down), then roll
about x.
"""
from __future__ import annotations

import math

from .._jit import njit


@njit(python=True)
def quat_to_matrix(q, out):
    w, x, y, z = q[0], q[1], q[2], q[3]
    out[0, 0] = 1.0 - 2.0 * (y * y + z * z)
    out[0, 1] = 2.0 * (x * y - w * z)
    out[0, 2] = 2.0 * (x * z + w * y)
    out[1, 0] = 2.0 * (x * y + w * z)
    out[1, 1] = 1.0 - 2.0 * (x * x + z * z)
    out[1, 2] = 2.0 * (y * z - w * x)
    out[2, 0] = 2.0 * (x * z - w * y)
    out[2, 1] = 2.0 * (y * z + w * x)
    out[2, 2] = 1.0 - 2.0 * (x * x + y * y)


@njit
def quat_integrate(q, wx, wy, wz, dt):
    """q <- q * exp(w dt / 2) for a body-frame angular velocity w; exact for constant w."""
    ang = math.sqrt(wx * wx + wy * wy + wz * wz) * dt
    if ang < 1e-12:
        c = 1.0
        s = 0.5 * dt
    else:
        c = math.cos(0.5 * ang)
        s = math.sin(0.5 * ang) / (ang / dt)
    dw, dx, dy, dz = c, s * wx, s * wy, s * wz
    w, x, y, z = q[0], q[1], q[2], q[3]
    nw = w * dw - x * dx - y * dy - z * dz
    nx = w * dx + x * dw + y * dz - z * dy
    ny = w * dy - x * dz + y * dw + z * dx
    nz = w * dz + x * dy - y * dx + z * dw
    n = math.sqrt(nw * nw + nx * nx + ny * ny + nz * nz)
    q[0] = nw / n
    q[1] = nx / n
    q[2] = ny / n
    q[3] = nz / n


@njit
def matrix_to_euler(R):
    """(roll, pitch, yaw) of a rotation matrix, ZYX convention."""
    sp = -R[2, 0]
    sp = min(1.0, max(-1.0, sp))
    pitch = math.asin(sp)
    roll = math.atan2(R[2, 1], R[2, 2])
    yaw = math.atan2(R[1, 0], R[0, 0])
    return roll, pitch, yaw
