"""Suspension force elements in joint coordinates: torsion-bar trailing arms and sliding wheels,
each a linear spring with preload and a viscous damper, plus bump and rebound stops.

The coordinate of an arm is its rotation about the hull's y axis; ``link_lift_sign`` maps it to
"lift" (positive raises the wheel) so that the preload always pushes the wheel down, for trailing
and leading arms alike. Stops are stiff one-sided springs with damping beyond the travel limits.
"""
from __future__ import annotations

from .._jit import njit
from ..build.layout import (K_TAU, L_C, L_HI, L_K, L_LO, L_PRELOAD, L_SIGN, L_STOP_C, L_STOP_K)


@njit
def suspension_forces(link, wl, q_links, qd_links):
    """Joint forces of the springs, dampers and stops into wl[:, K_TAU]."""
    for j in range(link.shape[0]):
        row = link[j]
        s = row[L_SIGN]
        lift = s * q_links[j]
        rate = s * qd_links[j]
        f = -(row[L_PRELOAD] + row[L_K] * lift) - row[L_C] * rate
        if lift > row[L_HI]:
            f -= row[L_STOP_K] * (lift - row[L_HI]) + row[L_STOP_C] * rate
        elif lift < row[L_LO]:
            f -= row[L_STOP_K] * (lift - row[L_LO]) + row[L_STOP_C] * rate
        wl[j, K_TAU] = s * f
