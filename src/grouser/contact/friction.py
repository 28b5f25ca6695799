"""Regularized Coulomb friction with an elastic stick phase (an anchor, or bristle).

Each contact patch keeps a 2-D tangential displacement s (longitudinal, lateral) between the
track material and the ground. While |s + tau v| < s0 the patch sticks elastically, so a vehicle
parked on a slope gentler than its friction holds with no creep; beyond it the anchor slides and
the force is mu N (Coulomb). s0 plays the part of the Janosi-Hanamoto shear modulus K on rigid
ground (Madsen et al. 2010, eq. 4.3); tau adds damping to the stick phase.
"""
from __future__ import annotations

import math

from .._jit import njit


@njit(inline="always")
def _advance(s, k, mu_n, vt, vl, dt):
    """The opening both laws share: off the ground (mu_n <= 0) the displacement s[k:k+2] is
    released to zero and (False, 0, 0) returned; else (True, st, sl), the trial displacement
    advanced by the slip velocity (vt, vl) over dt (not yet stored)."""
    if mu_n <= 0.0:
        s[k] = 0.0
        s[k + 1] = 0.0
        return False, 0.0, 0.0
    return True, s[k] + vt * dt, s[k + 1] + vl * dt


@njit
def anchor_friction(s, k, mu_n, vt, vl, dt, s0, tau):
    """Advance anchor s[k:k+2] by the slip velocity (vt, vl) over dt; return the force (ft, fl).

    The force opposes the slip of the track on the ground and is bounded by mu_n.
    """
    loaded, st, sl = _advance(s, k, mu_n, vt, vl, dt)
    if not loaded:
        return 0.0, 0.0
    et = (st + tau * vt) / s0
    el = (sl + tau * vl) / s0
    mag = math.sqrt(et * et + el * el)
    if mag > 1.0:
        et /= mag
        el /= mag
        # Sliding: the anchor is dragged along so its spring alone sits on the friction limit;
        # the damping part is dropped so the force cannot flip when the slip stops.
        st = s0 * et
        sl = s0 * el
    s[k] = st
    s[k + 1] = sl
    return -mu_n * et, -mu_n * el


@njit
def elastic_plastic_friction(s, k, mu_n, vt, vl, dt, kt, ct):
    """A contact point's tangential spring of fixed stiffness kt (N/m) and damping ct on the
    displacement s[k:k+2], capped at the Coulomb limit mu_n: the spring slides when it would
    exceed it. Returns the force (ft, fl), opposing the slip (vt, vl).

    Unlike anchor_friction, whose stick stiffness mu N / s0 follows the normal force, the
    stiffness here does not move with the normal load: on a rigid body standing on several
    points (a track shoe) a stick stiffness that does couples the normal and tangential
    motions and drives a rocking limit cycle."""
    loaded, st, sl = _advance(s, k, mu_n, vt, vl, dt)
    if not loaded:
        return 0.0, 0.0
    ft = -kt * st - ct * vt
    fl = -kt * sl - ct * vl
    mag = math.sqrt(ft * ft + fl * fl)
    if mag > mu_n:
        # Sliding: the force on the friction limit, along the trial force; the spring stretched
        # to carry that limit alone.
        ft *= mu_n / mag
        fl *= mu_n / mag
        st = -ft / kt
        sl = -fl / kt
    s[k] = st
    s[k + 1] = sl
    return ft, fl
