"""Suspension force elements in joint coordinates: torsion-bar trailing arms and sliding wheels,
each a linear spring with preload and a viscous damper, plus bump and rebound stops; and the
idler's arm or slide, whose element is the tension adjuster (a spring, a constant force or a
hydraulic cylinder holding a set-point, Kim et al. Fig. 6), compressed by the track.

The coordinate of an arm is its rotation about the hull's y axis; ``link_lift_sign`` maps it to
"lift" (positive raises the wheel) so that the preload always pushes the wheel down, for trailing
and leading arms alike. Stops are stiff one-sided springs with damping beyond the travel limits. link_rates is their
analytic Jacobian, which the implicit step (chassis/implicit.py) linearises them with.
"""
from __future__ import annotations

import math

from .._jit import njit
from ..model.arrays import LIVE_SET
from ..model.layout import (LAYOUT_Q, LAYOUT_QD, LAYOUT_TIME, LINK_C, LINK_HI, LINK_K, LINK_LO, LINK_PIVOT,
                            LINK_PRELOAD, LINK_SIGN, LINK_STOP_C, LINK_STOP_K, LINK_TABLE, LINK_TABLE_N, LINK_TYPE,
                            LINK_WHEEL0, WHEEL_LINK, WHEEL_SIDE, WS_LINK_TAU, LAYOUT_NLINK, LINK_KIND,
                            LINK_KIND_IDLER)
from ..tables import profile_value


@njit(inline="always")
def link_force(row, lift, rate, set_point):
    """Force of a link's element along its lift (joint units; negative pushes the wheel down, or
    the idler out against the track): spring with preload, damper, stops beyond the travel, and
    a hydraulic adjuster's ``set_point`` (joint units; 0 for every other link)."""
    f = -(row[LINK_PRELOAD] + row[LINK_K] * lift) - row[LINK_C] * rate
    if lift > row[LINK_HI]:
        f -= row[LINK_STOP_K] * (lift - row[LINK_HI]) + row[LINK_STOP_C] * rate
    elif lift < row[LINK_LO]:
        f -= row[LINK_STOP_K] * (lift - row[LINK_LO]) + row[LINK_STOP_C] * rate
    return f - set_point


@njit(inline="always")
def link_rates(row, lift):
    """The element's stiffness -d f / d lift and damping -d f / d rate (joint units) at ``lift``:
    spring and damper, and the stop's beyond the travel (link_force's analytic Jacobian, for the
    implicit step). The same in q and qd, since lift = sign q and sign^2 = 1."""
    k, c = row[LINK_K], row[LINK_C]
    if lift > row[LINK_HI] or lift < row[LINK_LO]:
        k += row[LINK_STOP_K]
        c += row[LINK_STOP_C]
    return k, c


@njit
def link_wheel(model, j):
    """The wheel row link j carries."""
    for k in range(model.wheel.shape[0]):
        if int(model.wheel[k, WHEEL_LINK]) == j:
            return k
    return 0


@njit
def link_lever(model, j):
    """Joint units per unit of force at the wheel: the arm's length (1 for a slide)."""
    lk = model.link[j]
    if lk[LINK_TYPE] != 0.0:
        return 1.0
    dx = lk[LINK_WHEEL0] - lk[LINK_PIVOT]
    dz = lk[LINK_WHEEL0 + 2] - lk[LINK_PIVOT + 2]
    return math.sqrt(dx * dx + dz * dz)


@njit
def adjuster_set_point(model, ws, j, t):
    """Link j's hydraulic adjuster set-point in joint units (force times lever, as the tables
    hold it): the live one of grouser.Simulation (ws.live LIVE_SET + side, N along the adjuster,
    NaN where the table holds), else its table's at time t; 0 for a link without an adjuster."""
    first = int(model.link[j, LINK_TABLE])
    if first < 0:
        return 0.0
    f = ws.live[LIVE_SET + int(model.wheel[link_wheel(model, j), WHEEL_SIDE])]
    if not math.isnan(f):
        return f * link_lever(model, j)
    n = int(model.link[j, LINK_TABLE_N])
    return profile_value(model.tables[first:first + n, 0], model.tables[first:first + n, 1], n, t)


@njit
def suspension_forces(model, ws, q_links, qd_links, t):
    """Joint forces of every link's element into ws.link[:, WS_LINK_TAU]."""
    link, wl = model.link, ws.link
    for j in range(link.shape[0]):
        row = link[j]
        s = row[LINK_SIGN]
        wl[j, WS_LINK_TAU] = s * link_force(row, s * q_links[j], s * qd_links[j], adjuster_set_point(model, ws, j, t))


@njit
def tensioner_force(model, ws, x, j):
    """The tension adjuster's force along the idler's push, N, for link j (the idler's)."""
    lay = model.layout
    row = model.link[j]
    s = row[LINK_SIGN]
    t = x[lay[LAYOUT_TIME]]
    return -link_force(row, s * x[lay[LAYOUT_Q] + j], s * x[lay[LAYOUT_QD] + j],
                       adjuster_set_point(model, ws, j, t)) / link_lever(model, j)


@njit
def side_tensioner_force(model, ws, x, s):
    """The tensioner's force along its push on side s's idler link (0 without one)."""
    f_ten = 0.0
    for j in range(model.layout[LAYOUT_NLINK]):
        if model.link[j, LINK_KIND] == LINK_KIND_IDLER and int(model.wheel[link_wheel(model, j), WHEEL_SIDE]) == s:
            f_ten = tensioner_force(model, ws, x, j)
    return f_ten
