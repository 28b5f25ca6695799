"""Suspension force elements in joint coordinates: torsion-bar trailing arms and sliding wheels,
each a linear spring with preload and a viscous damper, plus bump and rebound stops; and the
idler's arm or slide, whose element is the tension adjuster (a spring, a constant force or a
hydraulic cylinder holding a set-point, Kim et al. Fig. 6), compressed by the track.

The coordinate of an arm is its rotation about the hull's y axis; ``link_lift_sign`` maps it to
"lift" (positive raises the wheel) so that the preload always pushes the wheel down, for trailing
and leading arms alike. Stops are stiff one-sided springs with damping beyond the travel limits.
"""
from __future__ import annotations

from .._jit import njit
from ..tables import profile_value
from ..model.layout import (LAYOUT_Q, LAYOUT_QD, LAYOUT_TIME, LINK_C, LINK_HI, LINK_K, LINK_LO, LINK_PRELOAD,
                            LINK_SIGN, LINK_STOP_C, LINK_STOP_K, LINK_TABLE, LINK_TABLE_N, WS_LINK_TAU)


@njit(inline="always")
def link_force(row, lift, rate, t, tables):
    """Force of a link's element along its lift (joint units; negative pushes the wheel down, or
    the idler out against the track): spring with preload, damper, stops beyond the travel, and
    a hydraulic adjuster's set-point from its table at time t."""
    f = -(row[LINK_PRELOAD] + row[LINK_K] * lift) - row[LINK_C] * rate
    if lift > row[LINK_HI]:
        f -= row[LINK_STOP_K] * (lift - row[LINK_HI]) + row[LINK_STOP_C] * rate
    elif lift < row[LINK_LO]:
        f -= row[LINK_STOP_K] * (lift - row[LINK_LO]) + row[LINK_STOP_C] * rate
    first = int(row[LINK_TABLE])
    if first >= 0:
        n = int(row[LINK_TABLE_N])
        f -= profile_value(tables[first:first + n, 0], tables[first:first + n, 1], n, t)
    return f


@njit
def suspension_forces(link, wl, q_links, qd_links, t, tables):
    """Joint forces of every link's element into wl[:, WS_LINK_TAU]."""
    for j in range(link.shape[0]):
        row = link[j]
        s = row[LINK_SIGN]
        wl[j, WS_LINK_TAU] = s * link_force(row, s * q_links[j], s * qd_links[j], t, tables)


@njit(inline="always")
def tensioner_force(model, x, j, lever):
    """The tension adjuster's force along the idler's push, N, for link j (the idler's)."""
    lay = model.layout
    row = model.link[j]
    s = row[LINK_SIGN]
    return -link_force(row, s * x[lay[LAYOUT_Q] + j], s * x[lay[LAYOUT_QD] + j], x[lay[LAYOUT_TIME]],
                       model.tables) / lever
