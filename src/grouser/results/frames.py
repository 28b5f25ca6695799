"""Quaternions of recorded poses: [qw, qx, qy, qz], body to world, ISO 8855 axes (x forward, y left,
z up). Euler angles are yaw (z), then pitch (y, positive nose down), then roll (x), intrinsic.
"""
from __future__ import annotations

import numpy as np


def quat_from_euler(roll, pitch, yaw) -> np.ndarray:
    """(n, 4) [qw, qx, qy, qz] of R = Rz(yaw) Ry(pitch) Rx(roll); arguments in rad, shape (n,)."""
    cr, sr = np.cos(np.asarray(roll) / 2), np.sin(np.asarray(roll) / 2)
    cp, sp = np.cos(np.asarray(pitch) / 2), np.sin(np.asarray(pitch) / 2)
    cy, sy = np.cos(np.asarray(yaw) / 2), np.sin(np.asarray(yaw) / 2)
    return np.stack([cr * cp * cy + sr * sp * sy,
                     sr * cp * cy - cr * sp * sy,
                     cr * sp * cy + sr * cp * sy,
                     cr * cp * sy - sr * sp * cy], axis=-1)


def rotate(q, v) -> np.ndarray:
    """Rotate body-frame vectors into the world frame.

    q: (n, 4) unit quaternions; v: (m, 3) points shared by all n, or (n, m, 3). Returns (n, m, 3).
    """
    q = np.asarray(q, dtype=np.float64)
    v = np.asarray(v, dtype=np.float64)
    v = v[None, :, :] if v.ndim == 2 else v
    w, u = q[:, None, :1], q[:, None, 1:]
    # v' = v + 2 w (u x v) + 2 u x (u x v), the expanded form of q v q*.
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def to_world(pose, points) -> np.ndarray:
    """Body-frame ``points`` (m, 3) at each pose (n, 7) -> (n, m, 3) world coordinates."""
    pose = np.asarray(pose, dtype=np.float64)
    return pose[:, None, :3] + rotate(pose[:, 3:], points)


def to_body(pose, points) -> np.ndarray:
    """World ``points`` (n, m, 3) into the body frame of ``pose`` (n, 7) -> (n, m, 3)."""
    pose = np.asarray(pose, dtype=np.float64)
    conj = pose[:, 3:] * np.array([1.0, -1.0, -1.0, -1.0])
    return rotate(conj, np.asarray(points) - pose[:, None, :3])
