"""Sprocket drive: speed profiles (kinematic), torque profiles (a drive degree of freedom per side
with the track's effective inertia), a vehicle-speed PI controller with an optional heading hold
(a PI on the heading error that splits the sprocket speeds), and a path follower (pure pursuit:
Coulter 1992, the goal a look-ahead distance along the path, the vehicle steered on the circle
through it tangent to its heading).

The ground's tangential pull on the track is reacted at the sprocket, so the sprocket torque is
r_eff * (pull) + internal rolling resistance + J * d(omega)/dt, with r_eff = N p / (2 pi), the
track's speed per unit sprocket speed (spec/derived.py track_speed_radius), in both track models.

Live inputs (grouser.Simulation.step) sit in ``ws.live`` (build/model.py LIVE_*): where one is
set it replaces the scenario's table, and a live kind replaces the driver's kind; NaN everywhere
(what simulate() has) leaves the scenario's driver exactly as it was.
"""
from __future__ import annotations

import math

from .._jit import njit
from ..tables import profile_value
from ..model.layout import (CTRL_HEADING_I, CTRL_SEGMENT, CTRL_SPEED_I, CTRL_TURNED, LAYOUT_CTRL, LAYOUT_DRIVE, LAYOUT_TIME, LAYOUT_V, WS_M3_HULL, SIDE_J, SIDE_REFF, SIDE_RR, SIDE_Y, WS_SIDE_NORMAL,
                            WS_SIDE_OMEGA_PREV, WS_SIDE_PULL, WS_SIDE_TORQUE, WS_SIDE_VT)
from ..model.arrays import LIVE_KIND, LIVE_SIDE, LIVE_TARGET, LIVE_YAW

NONE, SPEED, TORQUE, SPEED_CONTROL, PATH = 0, 1, 2, 3, 4

HEADING_I_LIMIT = 1.0   # rad s: the heading integral's clamp (0.5 rad/s of yaw rate at the default gain)
PATH_WINDOW = 32        # segments searched either side of the last nearest one


@njit
def forward_speed(R, V, c):
    """Horizontal speed of the hull point c (hull frame) along the heading; V = (w; v_O)."""
    vbx = V[3] + V[1] * c[2] - V[2] * c[1]
    vby = V[4] + V[2] * c[0] - V[0] * c[2]
    vbz = V[5] + V[0] * c[1] - V[1] * c[0]
    vwx = R[0, 0] * vbx + R[0, 1] * vby + R[0, 2] * vbz
    vwy = R[1, 0] * vbx + R[1, 1] * vby + R[1, 2] * vbz
    hx, hy = R[0, 0], R[1, 0]
    return (vwx * hx + vwy * hy) / math.sqrt(hx * hx + hy * hy)


@njit
def drive_kind(inputs, ws):
    """The driver kind in force: a live one (Simulation.step) over the scenario's."""
    k = ws.live[LIVE_KIND]
    if math.isnan(k):
        return inputs.kind
    if int(k) == SPEED_CONTROL and inputs.kind == PATH:
        # A live speed target drives the path follower on its path.
        return PATH
    return int(k)


@njit
def side_value(inputs, ws, kind, s, t):
    """Side s's sprocket speed or torque: the live value, else the scenario's table while the
    kind is the scenario's, else 0 (a kind switched live starts from rest on the side not given)."""
    v = ws.live[LIVE_SIDE + s]
    if not math.isnan(v):
        return v
    if kind == inputs.kind:
        return profile_value(inputs.t[s], inputs.v[s], inputs.n[s], t)
    return 0.0


@njit
def speed_target(inputs, ws, t):
    """The speed controller's target: live, else the scenario's table (speed driver), else 0."""
    v = ws.live[LIVE_TARGET]
    if not math.isnan(v):
        return v
    if inputs.kind == SPEED_CONTROL or inputs.kind == PATH:
        return profile_value(inputs.t[0], inputs.v[0], inputs.n[0], t)
    return 0.0


@njit
def feed_yaw_rate(inputs, ws):
    """The yaw rate the driver asks for outright: live, else the scenario's."""
    yaw_rate = ws.live[LIVE_YAW]
    if math.isnan(yaw_rate):
        return inputs.yaw_rate
    return yaw_rate


@njit
def heading_error(inputs, x, lay, R):
    """Held heading less the hull's (its x axis on the ground), wrapped to [-pi, pi]."""
    e = inputs.heading + x[lay[LAYOUT_CTRL] + CTRL_TURNED] - math.atan2(R[1, 0], R[0, 0])
    return math.atan2(math.sin(e), math.cos(e))


@njit
def pursuit_yaw_rate(inputs, x, lay, R, c, v):
    """Pure pursuit: the yaw rate v * 2 y_g / d^2 that puts the centre of mass (hull point c) on
    the circle tangent to the heading through the goal, the point ``look_ahead`` along the path
    past the nearest one (y_g the goal's lateral offset in the heading frame, d its distance).
    The nearest segment is searched in a window about the last (all of them the first time), so
    a path that passes near itself is followed in its order."""
    P = inputs.path
    n = P.shape[0]
    closed = inputs.path_closed != 0
    nseg = n if closed else n - 1
    px = x[0] + R[0, 0] * c[0] + R[0, 1] * c[1] + R[0, 2] * c[2]
    py = x[1] + R[1, 0] * c[0] + R[1, 1] * c[1] + R[1, 2] * c[2]
    oseg = lay[LAYOUT_CTRL] + CTRL_SEGMENT
    last = int(x[oseg]) - 1
    lo, hi = (0, nseg) if last < 0 else (last - PATH_WINDOW, last + PATH_WINDOW + 1)
    best, bi, bu = math.inf, 0, 0.0
    for k in range(lo, hi):
        if closed:
            i = k % nseg
        elif k < 0 or k >= nseg:
            continue
        else:
            i = k
        ax, ay = P[i, 0], P[i, 1]
        dx, dy = P[(i + 1) % n, 0] - ax, P[(i + 1) % n, 1] - ay
        u = ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)
        # An open path's ends go on along their segments.
        if u < 0.0 and (closed or i > 0):
            u = 0.0
        if u > 1.0 and (closed or i < nseg - 1):
            u = 1.0
        ex, ey = ax + u * dx - px, ay + u * dy - py
        d2 = ex * ex + ey * ey
        if d2 < best:
            best, bi, bu = d2, i, u
    x[oseg] = bi + 1
    # Walk the look-ahead along the path from the nearest point.
    rest = inputs.look_ahead
    i, u = bi, bu
    gx, gy = P[i, 0], P[i, 1]
    for _ in range(nseg + 1):
        ax, ay = P[i, 0], P[i, 1]
        dx, dy = P[(i + 1) % n, 0] - ax, P[(i + 1) % n, 1] - ay
        ls = math.sqrt(dx * dx + dy * dy)
        left = (1.0 - u) * ls
        if rest <= left or (not closed and i == nseg - 1):
            f = u + rest / ls
            gx, gy = ax + f * dx, ay + f * dy
            break
        rest -= left
        i = (i + 1) % nseg if closed else i + 1
        u = 0.0
    h = math.atan2(R[1, 0], R[0, 0])
    ch, sh = math.cos(h), math.sin(h)
    lx = ch * (gx - px) + sh * (gy - py)
    ly = -sh * (gx - px) + ch * (gy - py)
    d2 = lx * lx + ly * ly
    return v * 2.0 * ly / d2 if d2 > 0.0 else 0.0


@njit
def drive_speeds(model, inputs, ws, x, settle):
    """Sprocket speeds for this step; track speed v_t = omega * r_eff per side into ws.side."""
    lay = model.layout
    t = x[lay[LAYOUT_TIME]]
    od = lay[LAYOUT_DRIVE]
    kind = drive_kind(inputs, ws)
    for s in range(2):
        ws.side[s, WS_SIDE_OMEGA_PREV] = x[od + 2 + s]
    if settle or kind == NONE:
        x[od + 2] = 0.0
        x[od + 3] = 0.0
    elif kind == SPEED:
        for s in range(2):
            x[od + 2 + s] = side_value(inputs, ws, kind, s, t)
    elif kind == SPEED_CONTROL or kind == PATH:
        R = ws.m3[WS_M3_HULL]
        target = speed_target(inputs, ws, t)
        v = forward_speed(R, x[lay[LAYOUT_V]:lay[LAYOUT_V] + 6], model.hull_com)
        cmd = target + inputs.kp * (target - v) + inputs.ki * x[lay[LAYOUT_CTRL] + CTRL_SPEED_I]
        if kind == PATH:
            yaw_rate = pursuit_yaw_rate(inputs, x, lay, R, model.hull_com, v)
        else:
            yaw_rate = feed_yaw_rate(inputs, ws)
            if inputs.hold != 0:
                yaw_rate += (inputs.hold_kp * heading_error(inputs, x, lay, R)
                             + inputs.hold_ki * x[lay[LAYOUT_CTRL] + CTRL_HEADING_I])
        for s in range(2):
            x[od + 2 + s] = (cmd - yaw_rate * model.side[s, SIDE_Y]) / model.side[s, SIDE_REFF]
    for s in range(2):
        ws.side[s, WS_SIDE_VT] = x[od + 2 + s] * model.side[s, SIDE_REFF]


@njit
def drive_torques(model, inputs, ws, x, dt, settle):
    """Sprocket torques; for torque drive, advance the sprocket speed (semi-implicit)."""
    lay = model.layout
    od = lay[LAYOUT_DRIVE]
    t = x[lay[LAYOUT_TIME]]
    kind = drive_kind(inputs, ws)
    for s in range(2):
        omega = x[od + 2 + s]
        r = model.side[s, SIDE_REFF]
        pull = -r * ws.side[s, WS_SIDE_PULL]
        resist = model.side[s, SIDE_RR] * ws.side[s, WS_SIDE_NORMAL] * r * math.tanh(omega / 0.05)
        J = model.side[s, SIDE_J]
        if kind == TORQUE and not settle:
            applied = side_value(inputs, ws, kind, s, t)
            x[od + 2 + s] = omega + (applied - pull - resist) / J * dt
            ws.side[s, WS_SIDE_TORQUE] = applied
        else:
            ws.side[s, WS_SIDE_TORQUE] = pull + resist + J * (omega - ws.side[s, WS_SIDE_OMEGA_PREV]) / dt
    if (kind == SPEED_CONTROL or kind == PATH) and not settle:
        oc = lay[LAYOUT_CTRL]
        target = speed_target(inputs, ws, t)
        err = target - forward_speed(ws.m3[WS_M3_HULL], x[lay[LAYOUT_V]:lay[LAYOUT_V] + 6], model.hull_com)
        # Clamp the integral so a stalled vehicle does not wind the controller up without bound.
        lim = inputs.integral_limit
        x[oc + CTRL_SPEED_I] = min(lim, max(-lim, x[oc + CTRL_SPEED_I] + err * dt))
        if kind == SPEED_CONTROL and inputs.hold != 0:
            # The held heading turns at the yaw rate asked for; the integral is clamped like the
            # speed's, for a vehicle held against a wall not to wind it up.
            e = heading_error(inputs, x, lay, ws.m3[WS_M3_HULL])
            x[oc + CTRL_HEADING_I] = min(HEADING_I_LIMIT, max(-HEADING_I_LIMIT, x[oc + CTRL_HEADING_I] + e * dt))
            x[oc + CTRL_TURNED] += feed_yaw_rate(inputs, ws) * dt
