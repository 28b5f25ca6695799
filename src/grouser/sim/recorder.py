"""What is recorded at each output step: the channels of DESIGN.md "Conventions" and body poses.

``channel_layout`` (Python) and ``record`` (kernel) list the channels in the same order; keep the
two side by side. A track model's own channels are its package's (``track/<model>/channels.py``:
a list of names and the kernel that fills them, in the same order). Positions are world frame; chassis velocities and accelerations are in the
heading frame (x forward along the hull's heading, horizontal; y left; z up), which is what ride
and mobility engineers read. Accelerations are kinematic (gravity not included).

Slip and the speed over the ground are taken along the terrain's surface, not the horizontal
(issue 15): ``chassis.vel.ground`` is the centre of mass's velocity along the heading projected
on the ground's tangent plane under it (the rigid terrain's, also under soft soil), so on a
slope theta it reads v, not v cos(theta), and slip i = 1 - v_ground / v_t (the farming vehicle
paper's eq. 10 with v measured along the ground) is 0 for a track that rolls without slipping,
up or down any slope.
"""
from __future__ import annotations

import math

from .._jit import njit
from ..chassis.rotation import matrix_to_euler
from ..model.layout import (LAYOUT_DRIVE, LAYOUT_NLINK, LAYOUT_NSHOE, LAYOUT_Q, LAYOUT_QD, LAYOUT_V, WS_LINK_C, WS_LINK_QDD, WS_LINK_WHEEL, LINK_S, LINK_SIGN, WS_M3_HULL, SIDE_Y, WS_V6_AHULL, WS_V6_T1, WS_V6_T2, WS_WHEEL_C, WS_WHEEL_F, WS_WHEEL_LOAD, WS_SIDE_NORMAL, WS_SIDE_TORQUE, WS_SIDE_VT)
from ..model.layout import (KIND_SEGMENTED, KIND_SEGMENTED_SOIL, KIND_SOIL, ROLE_ROADWHEEL, WHEEL_ROLE, WS_SIDE_RESIST, WS_SIDE_SINK, WS_SIDE_TRACTION)
from ..model.segmented import WS_SHOE_SINK
from ..chassis.drawbar import ground_heading
from ..model.layout import WB_FORCE, WB_POWER
from ..track.band.channels import band_channels, record_band
from ..track.segmented.channels import chain_channels, record_chain

SLIP_MIN_SPEED = 0.1   # m/s of track speed below which slip is reported as 0 (0/0 at rest)

SIDES = ("left", "right")
CHASSIS = [
    ("chassis.pos.x", "m"), ("chassis.pos.y", "m"), ("chassis.pos.z", "m"),
    ("chassis.vel.x", "m/s"), ("chassis.vel.y", "m/s"), ("chassis.vel.z", "m/s"),
    ("chassis.acc.x", "m/s^2"), ("chassis.acc.y", "m/s^2"), ("chassis.acc.z", "m/s^2"),
    ("chassis.roll", "rad"), ("chassis.pitch", "rad"), ("chassis.yaw", "rad"),
    ("chassis.angvel.x", "rad/s"), ("chassis.angvel.y", "rad/s"), ("chassis.angvel.z", "rad/s"),
    ("chassis.speed", "m/s"), ("chassis.vel.ground", "m/s"),
]
SIDE = [("sprocket.speed", "rad/s"), ("sprocket.torque", "N m"), ("track.speed", "m/s"),
        ("slip", "1"), ("load", "N")]
# Soft soil, per side: mean sinkage over the loaded contact, the soil's forward shear force, its
# normal forces' backward part, and their difference (what the track can pull).
# The drawbar load (chassis/drawbar.py; 0 without one): its pull and the power it takes.
DRAWBAR = [("drawbar.force", "N"), ("drawbar.power", "W")]
SOIL_SIDE = [("sinkage", "m"), ("tractive_effort", "N"), ("motion_resistance", "N"),
             ("drawbar_pull", "N")]


def channel_layout(wheel_names, link_names, chain=None, soil=None, band=None):
    """[(name, unit)] in recording order. wheel_names: 'left.roadwheel1'...; link_names:
    [(coordinate channel, unit, acceleration channel)] per link; chain (segmented track): per side
    (side name, shoes, span names); soil (soft soil): the bodies whose sinkage is recorded, road
    wheels (massless) or shoes (segmented), in wheel-row or shoe order; band (band and partial
    tracks): the side names, in side order."""
    out = list(CHASSIS)
    for side in SIDES:
        out += [(f"{side}.{n}", u) for n, u in SIDE]
    out += DRAWBAR
    for w in wheel_names:
        out += [(f"{w}.pos.z", "m"), (f"{w}.load", "N"), (f"{w}.force", "N")]
    for coord, unit, acc in link_names:
        out += [(coord, unit), (acc, "m/s^2")]
    for side, nshoe, spans in chain or ():
        out += chain_channels(side, nshoe, spans)
    for side in band or ():
        out += band_channels(side)
    if soil is not None:
        for side in SIDES:
            out += [(f"{side}.{n}", u) for n, u in SOIL_SIDE]
        out += [(f"{body}.sinkage", "m") for body in soil]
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


@njit(inline="always")
def record(model, terrain, ws, x, row, poses, kind, full):
    """One row of every channel (channel_layout's order) and the bodies' poses. ``kind`` is the
    step's compile-time track kind (model/layout.py KIND_*): the chain's and the soil's channels
    are compiled only into the kinds that have them, the band's only where ``full``
    (sim/step.py run_steps)."""
    i = _record_common(model, terrain, ws, x, row, poses)
    if kind == KIND_SEGMENTED or kind == KIND_SEGMENTED_SOIL:
        record_chain(model, ws, x, row, i, poses, 1 + model.wheel.shape[0])
    elif full:
        record_band(model, ws, x, row, i)
    if kind == KIND_SOIL or kind == KIND_SEGMENTED_SOIL:
        _record_soil(model, ws, row)


@njit
def _record_common(model, terrain, ws, x, row, poses):
    """The channels of every model: chassis, sides, drawbar, wheels, links; returns the next column."""
    lay = model.layout
    R = ws.m3[WS_M3_HULL]
    V = x[lay[LAYOUT_V]:lay[LAYOUT_V] + 6]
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
    a_hull = ws.v6[WS_V6_AHULL]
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
    # Along the ground: the heading projected on the tangent plane under the centre of mass; the
    # turn rate is the hull's about the ground's normal, so a side's speed over the ground is the
    # centre's less that rate times the side's lateral offset.
    ex, ey, ez, nx, ny, nz = ground_heading(terrain, R, row[0], row[1], row[2])
    v_fwd = vx * ex + vy * ey + vz * ez
    row[16] = v_fwd
    i = 17
    od = lay[LAYOUT_DRIVE]
    owx, owy, owz = _world(R, V[0], V[1], V[2])
    yaw_rate = owx * nx + owy * ny + owz * nz
    for s in range(2):
        vt = ws.side[s, WS_SIDE_VT]
        row[i] = x[od + 2 + s]
        row[i + 1] = ws.side[s, WS_SIDE_TORQUE]
        row[i + 2] = vt
        v_side = v_fwd - yaw_rate * model.side[s, SIDE_Y]
        # Slip i = 1 - v / v_t (farming-vehicle paper, eq. 10), v along the ground (module
        # docstring), read only once the track moves.
        row[i + 3] = 1.0 - v_side / vt if abs(vt) > SLIP_MIN_SPEED else 0.0
        row[i + 4] = ws.side[s, WS_SIDE_NORMAL]
        i += 5
    row[i] = ws.drawbar[WB_FORCE]
    row[i + 1] = ws.drawbar[WB_POWER]
    i += 2
    ww = ws.wheel
    for k in range(model.wheel.shape[0]):
        wx, wy, wz = _world(R, ww[k, WS_WHEEL_C], ww[k, WS_WHEEL_C + 1], ww[k, WS_WHEEL_C + 2])
        row[i] = x[2] + wz
        row[i + 1] = ww[k, WS_WHEEL_LOAD]
        fx, fy, fz = ww[k, WS_WHEEL_F], ww[k, WS_WHEEL_F + 1], ww[k, WS_WHEEL_F + 2]
        row[i + 2] = math.sqrt(fx * fx + fy * fy + fz * fz)
        i += 3
        poses[1 + k, 0] = x[0] + wx
        poses[1 + k, 1] = x[1] + wy
        poses[1 + k, 2] = x[2] + wz
        for m in range(4):
            poses[1 + k, 3 + m] = x[3 + m]
    Aj = ws.v6[WS_V6_T1]
    Vj = ws.v6[WS_V6_T2]
    wl = ws.link
    for j in range(lay[LAYOUT_NLINK]):
        row[i] = model.link[j, LINK_SIGN] * x[lay[LAYOUT_Q] + j]
        qd = x[lay[LAYOUT_QD] + j]
        for m in range(6):
            Sm = model.link[j, LINK_S + m]
            Aj[m] = a_hull[m] + Sm * wl[j, WS_LINK_QDD] + wl[j, WS_LINK_C + m]
            Vj[m] = V[m] + Sm * qd
        ax, ay, az = _point_accel(Aj, Vj, wl[j, WS_LINK_WHEEL], wl[j, WS_LINK_WHEEL + 1], wl[j, WS_LINK_WHEEL + 2])
        _, _, azw = _world(R, ax, ay, az)
        row[i + 1] = azw
        i += 2
    for m in range(3):
        poses[0, m] = x[m]
    for m in range(4):
        poses[0, 3 + m] = x[3 + m]
    return i


@njit
def _record_soil(model, ws, row):
    """The soil channels, the last of the row (channel_layout's ``soil``): per side, then the
    sinkage of each road wheel (massless) or shoe (segmented)."""
    nshoe = model.layout[LAYOUT_NSHOE]
    nbody = nshoe
    if nshoe == 0:
        for k in range(model.wheel.shape[0]):
            if model.wheel[k, WHEEL_ROLE] == ROLE_ROADWHEEL:
                nbody += 1
    i = row.shape[0] - 8 - nbody
    for s in range(2):
        te, mr = ws.side[s, WS_SIDE_TRACTION], ws.side[s, WS_SIDE_RESIST]
        row[i] = ws.side[s, WS_SIDE_SINK]
        row[i + 1] = te
        row[i + 2] = mr
        row[i + 3] = te - mr
        i += 4
    if nshoe > 0:
        for k in range(nshoe):
            row[i] = ws.shoe[k, WS_SHOE_SINK]
            i += 1
    else:
        for k in range(model.wheel.shape[0]):
            if model.wheel[k, WHEEL_ROLE] == ROLE_ROADWHEEL:
                row[i] = ws.wheel_sink[k]
                i += 1
