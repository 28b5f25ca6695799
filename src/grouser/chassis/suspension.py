"""Suspension force elements in joint coordinates: torsion-bar trailing arms and sliding wheels,
each a linear spring with preload and a viscous damper, plus bump and rebound stops.

The coordinate of an arm is its rotation about the hull's y axis; ``link_lift_sign`` maps it to
"lift" (positive raises the wheel) so that the preload always pushes the wheel down, for trailing
and leading arms alike. Stops are stiff one-sided springs with damping beyond the travel limits.
"""
from __future__ import annotations

from .._jit import njit
from ..model.layout import (WS_LINK_TAU, LINK_C, LINK_HI, LINK_K, LINK_LO, LINK_PRELOAD, LINK_SIGN, LINK_STOP_C, LINK_STOP_K)


@njit
def suspension_forces(link, wl, q_links, qd_links):
    """Joint forces of the springs, dampers and stops into wl[:, WS_LINK_TAU]."""
    for j in range(link.shape[0]):
        row = link[j]
        s = row[LINK_SIGN]
        lift = s * q_links[j]
        rate = s * qd_links[j]
        f = -(row[LINK_PRELOAD] + row[LINK_K] * lift) - row[LINK_C] * rate
        if lift > row[LINK_HI]:
            f -= row[LINK_STOP_K] * (lift - row[LINK_HI]) + row[LINK_STOP_C] * rate
        elif lift < row[LINK_LO]:
            f -= row[LINK_STOP_K] * (lift - row[LINK_LO]) + row[LINK_STOP_C] * rate
        wl[j, WS_LINK_TAU] = s * f
