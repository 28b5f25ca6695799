"""What is recorded at each output step: the channels of DESIGN.md "Conventions" and body poses.

``channel_layout`` (Python) and ``record`` (kernel) list the channels in the same order; keep the
two side by side. Positions are world frame; chassis velocities and accelerations are in the
heading frame (x forward along the hull's heading, horizontal; y left; z up), which is what ride
and mobility engineers read. Accelerations are kinematic (gravity not included).
"""
from __future__ import annotations

import math

from .._jit import njit
from ..chassis.rotation import matrix_to_euler
from ..build.layout import (I_DRIVE, I_NLINK, I_Q, I_QD, I_V, K_C, K_QDD, K_WHEEL, L_S, L_SIGN, R_HULL,
                            S_Y, V_AHULL, V_T1, V_T2, X_C, X_LOAD, Y_NORMAL, Y_TORQUE, Y_VT)
from .drive import forward_speed

SLIP_MIN_SPEED = 0.1   # m/s of track speed below which slip is reported as 0 (0/0 at rest)

SIDES = ("left", "right")
CHASSIS = [
    ("chassis.pos.x", "m"), ("chassis.pos.y", "m"), ("chassis.pos.z", "m"),
    ("chassis.vel.x", "m/s"), ("chassis.vel.y", "m/s"), ("chassis.vel.z", "m/s"),
    ("chassis.acc.x", "m/s^2"), ("chassis.acc.y", "m/s^2"), ("chassis.acc.z", "m/s^2"),
    ("chassis.roll", "rad"), ("chassis.pitch", "rad"), ("chassis.yaw", "rad"),
    ("chassis.angvel.x", "rad/s"), ("chassis.angvel.y", "rad/s"), ("chassis.angvel.z", "rad/s"),
    ("chassis.speed", "m/s"),
]
SIDE = [("sprocket.speed", "rad/s"), ("sprocket.torque", "N m"), ("track.speed", "m/s"),
        ("slip", "1"), ("load", "N")]


def channel_layout(wheel_names, link_names):
    """[(name, unit)] in recording order. wheel_names: 'left.roadwheel1'...; link_names:
    [(coordinate channel, unit, acceleration channel)] per link."""
    out = list(CHASSIS)
    for side in SIDES:
        out += [(f"{side}.{n}", u) for n, u in SIDE]
    for w in wheel_names:
        out += [(f"{w}.pos.z", "m"), (f"{w}.load", "N")]
    for coord, unit, acc in link_names:
        out += [(coord, unit), (acc, "m/s^2")]
    return out


@njit
def _world(R, a, b, c):
    return (R[0, 0] * a + R[0, 1] * b + R[0, 2] * c, R[1, 0] * a + R[1, 1] * b + R[1, 2] * c,
            R[2, 0] * a + R[2, 1] * b + R[2, 2] * c)


@njit
def _point_accel(A, V, px, py, pz):
    """Classical acceleration (hull coords) of the body point p, from spatial accel A and vel V."""
    ax = A[3] + A[1] * pz - A[2] * py
    ay = A[4] + A[2] * px - A[0] * pz
    az = A[5] + A[0] * py - A[1] * px
    vx = V[3] + V[1] * pz - V[2] * py
    vy = V[4] + V[2] * px - V[0] * pz
    vz = V[5] + V[0] * py - V[1] * px
    return (ax + V[1] * vz - V[2] * vy, ay + V[2] * vx - V[0] * vz, az + V[0] * vy - V[1] * vx)


@njit
def record(model, ws, x, row, poses):
    lay = model.layout
    R = ws.m3[R_HULL]
    V = x[lay[I_V]:lay[I_V] + 6]
    c = model.hull_com
    px, py, pz = _world(R, c[0], c[1], c[2])
    row[0] = x[0] + px
    row[1] = x[1] + py
    row[2] = x[2] + pz
    roll, pitch, yaw = matrix_to_euler(R)
    ch, sh = math.cos(yaw), math.sin(yaw)
    vbx = V[3] + V[1] * c[2] - V[2] * c[1]
    vby = V[4] + V[2] * c[0] - V[0] * c[2]
    vbz = V[5] + V[0] * c[1] - V[1] * c[0]
    vx, vy, vz = _world(R, vbx, vby, vbz)
    row[3] = ch * vx + sh * vy
    row[4] = -sh * vx + ch * vy
    row[5] = vz
    a_hull = ws.v6[V_AHULL]
    ax, ay, az = _point_accel(a_hull, V, c[0], c[1], c[2])
    ax, ay, az = _world(R, ax, ay, az)
    row[6] = ch * ax + sh * ay
    row[7] = -sh * ax + ch * ay
    row[8] = az
    row[9] = roll
    row[10] = pitch
    row[11] = yaw
    row[12] = V[0]
    row[13] = V[1]
    row[14] = V[2]
    row[15] = math.sqrt(vx * vx + vy * vy)
    i = 16
    od = lay[I_DRIVE]
    v_fwd = forward_speed(R, V, c)
    _, _, yaw_rate = _world(R, V[0], V[1], V[2])
    for s in range(2):
        vt = ws.side[s, Y_VT]
        row[i] = x[od + 2 + s]
        row[i + 1] = ws.side[s, Y_TORQUE]
        row[i + 2] = vt
        v_side = v_fwd - yaw_rate * model.side[s, S_Y]
        # Slip i = 1 - v / v_t (farming-vehicle paper, eq. 10), read only once the track moves.
        row[i + 3] = 1.0 - v_side / vt if abs(vt) > SLIP_MIN_SPEED else 0.0
        row[i + 4] = ws.side[s, Y_NORMAL]
        i += 5
    ww = ws.wheel
    for k in range(model.wheel.shape[0]):
        wx, wy, wz = _world(R, ww[k, X_C], ww[k, X_C + 1], ww[k, X_C + 2])
        row[i] = x[2] + wz
        row[i + 1] = ww[k, X_LOAD]
        i += 2
        poses[1 + k, 0] = x[0] + wx
        poses[1 + k, 1] = x[1] + wy
        poses[1 + k, 2] = x[2] + wz
        for m in range(4):
            poses[1 + k, 3 + m] = x[3 + m]
    Aj = ws.v6[V_T1]
    Vj = ws.v6[V_T2]
    wl = ws.link
    for j in range(lay[I_NLINK]):
        row[i] = model.link[j, L_SIGN] * x[lay[I_Q] + j]
        qd = x[lay[I_QD] + j]
        for m in range(6):
            Sm = model.link[j, L_S + m]
            Aj[m] = a_hull[m] + Sm * wl[j, K_QDD] + wl[j, K_C + m]
            Vj[m] = V[m] + Sm * qd
        ax, ay, az = _point_accel(Aj, Vj, wl[j, K_WHEEL], wl[j, K_WHEEL + 1], wl[j, K_WHEEL + 2])
        _, _, azw = _world(R, ax, ay, az)
        row[i + 1] = azw
        i += 2
    for m in range(3):
        poses[0, m] = x[m]
    for m in range(4):
        poses[0, 3 + m] = x[3 + m]
