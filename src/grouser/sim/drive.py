"""Sprocket drive: speed profiles (kinematic), torque profiles (a drive degree of freedom per side
with the track's effective inertia) and a vehicle-speed PI controller.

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
from ..model.layout import (LAYOUT_CTRL, LAYOUT_DRIVE, LAYOUT_TIME, LAYOUT_V, WS_M3_HULL, SIDE_J, SIDE_REFF, SIDE_RR, SIDE_Y, WS_SIDE_NORMAL,
                            WS_SIDE_OMEGA_PREV, WS_SIDE_PULL, WS_SIDE_TORQUE, WS_SIDE_VT)
from ..model.arrays import LIVE_KIND, LIVE_SIDE, LIVE_TARGET, LIVE_YAW

NONE, SPEED, TORQUE, SPEED_CONTROL = 0, 1, 2, 3


@njit
def profile_value(t_tab, v_tab, n, t):
    """Linear interpolation in a (time, value) table, held constant beyond its ends."""
    if n == 1 or t <= t_tab[0]:
        return v_tab[0]
    if t >= t_tab[n - 1]:
        return v_tab[n - 1]
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if t_tab[mid] <= t:
            lo = mid
        else:
            hi = mid
    span = t_tab[hi] - t_tab[lo]
    if span <= 0.0:
        return v_tab[hi]
    return v_tab[lo] + (v_tab[hi] - v_tab[lo]) * (t - t_tab[lo]) / span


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


@njit(inline="always")
def drive_kind(inputs, ws):
    """The driver kind in force: a live one (Simulation.step) over the scenario's."""
    k = ws.live[LIVE_KIND]
    if math.isnan(k):
        return inputs.kind
    return int(k)


@njit(inline="always")
def side_value(inputs, ws, kind, s, t):
    """Side s's sprocket speed or torque: the live value, else the scenario's table while the
    kind is the scenario's, else 0 (a kind switched live starts from rest on the side not given)."""
    v = ws.live[LIVE_SIDE + s]
    if not math.isnan(v):
        return v
    if kind == inputs.kind:
        return profile_value(inputs.t[s], inputs.v[s], inputs.n[s], t)
    return 0.0


@njit(inline="always")
def speed_target(inputs, ws, t):
    """The speed controller's target: live, else the scenario's table (speed driver), else 0."""
    v = ws.live[LIVE_TARGET]
    if not math.isnan(v):
        return v
    if inputs.kind == SPEED_CONTROL:
        return profile_value(inputs.t[0], inputs.v[0], inputs.n[0], t)
    return 0.0


@njit(inline="always")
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
    elif kind == SPEED_CONTROL:
        target = speed_target(inputs, ws, t)
        v = forward_speed(ws.m3[WS_M3_HULL], x[lay[LAYOUT_V]:lay[LAYOUT_V] + 6], model.hull_com)
        cmd = target + inputs.kp * (target - v) + inputs.ki * x[lay[LAYOUT_CTRL]]
        yaw_rate = ws.live[LIVE_YAW]
        if math.isnan(yaw_rate):
            yaw_rate = inputs.yaw_rate
        for s in range(2):
            x[od + 2 + s] = (cmd - yaw_rate * model.side[s, SIDE_Y]) / model.side[s, SIDE_REFF]
    for s in range(2):
        ws.side[s, WS_SIDE_VT] = x[od + 2 + s] * model.side[s, SIDE_REFF]


@njit(inline="always")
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
    if kind == SPEED_CONTROL and not settle:
        target = speed_target(inputs, ws, t)
        err = target - forward_speed(ws.m3[WS_M3_HULL], x[lay[LAYOUT_V]:lay[LAYOUT_V] + 6], model.hull_com)
        # Clamp the integral so a stalled vehicle does not wind the controller up without bound.
        lim = inputs.integral_limit
        x[lay[LAYOUT_CTRL]] = min(lim, max(-lim, x[lay[LAYOUT_CTRL]] + err * dt))
