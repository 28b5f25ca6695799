"""Suspension force elements in joint coordinates: torsion-bar trailing arms and sliding wheels,
each a linear spring with preload and a viscous damper, plus bump and rebound stops.

The coordinate of an arm is its rotation about the hull's y axis; ``link_lift_sign`` maps it to
"lift" (positive raises the wheel) so that the preload always pushes the wheel down, for trailing
and leading arms alike. Stops are stiff one-sided springs with damping beyond the travel limits.
"""
from __future__ import annotations

from .._jit import njit


@njit
def suspension_forces(model, q_links, qd_links, tau):
    """Joint forces of the springs, dampers and stops into ``tau`` (nlink,)."""
    for j in range(model.link_type.shape[0]):
        s = model.link_lift_sign[j]
        lift = s * q_links[j]
        rate = s * qd_links[j]
        f = -(model.link_preload[j] + model.link_k[j] * lift) - model.link_c[j] * rate
        if lift > model.link_hi[j]:
            f -= model.link_stop_k[j] * (lift - model.link_hi[j]) + model.link_stop_c[j] * rate
        elif lift < model.link_lo[j]:
            f -= model.link_stop_k[j] * (lift - model.link_lo[j]) + model.link_stop_c[j] * rate
        tau[j] = s * f
