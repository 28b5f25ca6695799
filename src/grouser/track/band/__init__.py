"""The band track model: the track as one continuous elastic belt with tension (Madsen et al.
2010, section 1.1, the super-element track), on the massless track's ground contact (RobSim's
penetration-area law with factitious irregularities between the wheels, track/massless/). The
idler rides its arm or slide against the tensioner, a link of the chassis as in the segmented
model; the belt's one elastic coordinate, its stretch, sets its tension from where the wheels are
(forces.py), and that tension pulls on every wheel it wraps and on the tensioner.

So it steers as the massless model does: the classic super-element band has no lateral
flexibility and cannot turn (Madsen et al. 2010, section 1.1); here the ground acts on the wheels
through the massless contact, whose friction takes the lateral slip, and the band carries only
the tension along the track, the same on both sides of a turn but for their traction.

This module is its build-time interface (track/registry.py INTERFACE); forces.py its kernel;
build.py its arrays.
"""
from __future__ import annotations

import math

import numpy as np

from ...compiler.gear import SIDES
from ...model.layout import ROLE_IDLER
from ...model.segmented import CHAIN_NCOL
from .. import massless
from ..massless import (body_mass, contact_stiffness, friction, planes, prepare, rolling_resistance,  # noqa: F401
                        settle_mask, soften, soil_bodies, wheel_active)
from ..segmented import idler_link  # noqa: F401  (the idler on its tensioner, a chassis link)
from . import build

NAME = "band"
CAPABILITIES = {"rigid": True, "soil": True, "planar": True}
FACTITIOUS = massless.FACTITIOUS
HAS_SHOES = False
POLYGON = False          # the sprocket's and idler's wraps smooth (partial: links)


def lump(hull, a, y, r_eff) -> float:
    """The sprocket, the rollers and the shoes ride in the hull (the idler is a link); returns the
    spin inertia about the sprocket axle at the track's speed ratio, as the massless model's."""
    return massless.lump_in_hull(hull, a, y, r_eff, idler=False)


def parameters(gear, scenario) -> dict:
    """The band's arrays (build.arrays), made here so the step limit can read them."""
    arrays, parked, names = build.arrays(gear, polygon=POLYGON)
    return {"band": arrays, "band_parked": parked, "band_names": names}


def step_limits(gear, ctx, stable_omega_dt) -> list:
    """The idler on its tensioner, its ground contact and the band's stretch together, in
    parallel on its link (build.idler_rate; the compiler's own limit takes the first two alone).
    With ``ctx["implicit"]`` (integrator: implicit linearises the contact and the tensioner) the
    band's stretch alone, which stays explicit."""
    from ...compiler.steplimit import design_load

    out = []
    arrays = ctx["band"]
    implicit = ctx.get("implicit", False)
    for si, a in enumerate(gear.sides):
        k, inertia, lever = build.idler_rate(a, gear, si, arrays["band"][si], arrays["band_sag"][si],
                                             ctx["band_parked"][si], with_tensioner=not implicit)
        if not implicit and wheel_active(ROLE_IDLER):
            k += contact_stiffness(gear, ctx, si, a.idler.radius, design_load(gear))[0] * lever ** 2
        if k > 0.0 and inertia > 0.0:
            out.append((stable_omega_dt / math.sqrt(k / inertia),
                        f"the {SIDES[si]} idler on " + ("the band's stretch" if implicit else
                                                        "its tensioner, its ground contact and the band's stretch")
                        + f" ({k / lever ** 2:.3g} N/m at the idler)"))
    return out


def bundle(gear, ctx, settle_time_constant) -> dict:
    """No static pulls (the band's tension is live) and no chain; the band's arrays."""
    return {"chain": np.zeros((2, CHAIN_NCOL)), "wheel_pull": {}, "band": ctx["band"],
            "band_names": ctx["band_names"]}
