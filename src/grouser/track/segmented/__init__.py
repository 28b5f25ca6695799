"""The segmented track model: every shoe a rigid body on compliant bushings (Madsen et al. 2010,
eq. 5.3), meeting the wheels, the sprocket's teeth and the ground through penalty contacts
(eq. 5.1); the idler's arm or slide is a chassis link whose spring is the tensioner. Every wheel of
the side (sprocket, road wheels, idler, support rollers) meets the shoes; the shoes alone meet
the ground.

Its kernels: forces.py; its build from the spec: build.py. This module is its build-time
interface (track/registry.py INTERFACE).
"""
from __future__ import annotations

import math

import numpy as np

from ...compiler.gear import SIDES
from ...model.layout import ROLE_IDLER, ROLE_SPROCKET
from ...model.segmented import CHAIN_NCOL
from ..massless import CONTACT_WHAT
from . import build

NAME = "segmented"
CAPABILITIES = {"rigid": True, "soil": True, "planar": True}
FACTITIOUS = False
HAS_SHOES = True


def friction(track) -> float:
    return track.segmented.friction


def planes(contact) -> int:
    return 1


def wheel_active(role: int) -> bool:
    return True


def rolling_resistance(contact) -> float:
    """None lumped: the chain's own losses (bushings, contacts) are in its bodies."""
    return 0.0


def lump(hull, a, y, r_eff) -> float:
    """Lump the sprocket and the rollers into the hull (the idler is a link, the shoes bodies).
    The idler and road wheels have no spin of their own here (their contacts with the shoes pass
    no torque), so their spin inertia rides on the sprocket at the chain's speed ratio, as in the
    massless model; the shoes' is in their own motion."""
    sp, idl = a.sprocket, a.idler
    hull.add(sp.mass, (sp.position[0], y, sp.position[1]), sp.inertia)
    for r in a.support_rollers:
        hull.add(r.mass, (r.position[0], y, r.position[1]))
    return sp.inertia[1] + idl.inertia[1] * (r_eff / idl.radius) ** 2


def idler_link(link, a, y, sname) -> bool:
    build.idler_link(link, a, y, sname)
    return True


def body_mass(sides) -> float:
    return sum(a.track.shoes * a.track.shoe_mass for a in sides)


def parameters(gear, scenario) -> dict:
    """The chain's parameters per side (build.defaults), its shoes and ground points."""
    sides = gear.sides
    n_rw = sum(len(a.roadwheels) for a in sides)
    npts = [len(build.ground_points(a.track, gear.planar)) for a in sides]
    return {"par": [build.defaults(a, gear.weight, len(sides), n_rw) for a in sides],
            "nshoe": sum(a.track.shoes for a in sides), "ground_points": max(npts),
            "samples": max(a.track.shoes for a in sides) * max(npts)}


def contact_stiffness(gear, ctx, si, radius, f_design):
    return 2.0 * ctx["par"][si]["kw"], CONTACT_WHAT     # on two shoes


def step_limits(gear, ctx, stable_omega_dt) -> list:
    """Each chain's shoe modes (build.stable_step) and, on soil, a shoe on the soil's
    unload-reload line between its bushings and a wheel."""
    out = []
    soil = ctx["soil"]
    for si, a in enumerate(gear.sides):
        par = ctx["par"][si]
        dt_c, what = build.stable_step(par, a, stable_omega_dt, gear.planar, gear.side_par["mu"][si])
        out.append((dt_c, f"the {SIDES[si]} track's {what}"))
        if soil is not None:
            w2 = (4 * par["kb"][2] + par["kw"] + soil.k_shoe[si]) / par["mass"]
            out.append((stable_omega_dt / math.sqrt(w2),
                        f"the {SIDES[si]} track's shoe on the soil ({soil.k_shoe[si]:.3g} N/m) "
                        f"between its bushings and a wheel"))
    return out


def soften(ctx) -> str:
    return "tracks.<side>.track.segmented"


def settle_mask(run, planar):
    """The shoes' friction stays on while settling, so the hull can be free in every direction:
    held in x, it would end with a force on it that springs it back and forth on the chain once
    released."""
    return run.copy()


def bundle(gear, ctx, settle_time_constant) -> dict:
    """Model.chain (one row per side, build.chain_row) and the design shoes the run places."""
    chain = np.zeros((2, CHAIN_NCOL))
    shoes, chain_names, idler_lift = [], [], []
    first = 0
    for si, a in enumerate(gear.sides):
        w0, wn = gear.wheel_range[si]
        design = build.design_shoes(a, gear.side_par["y"][si])
        chain[si] = build.chain_row(a, ctx["par"][si], design, first, gear.wheel_row(si, ROLE_SPROCKET), w0, wn,
                                    gear.planar, 1.0 / settle_time_constant, gear.side_par["mu"][si])
        shoes.append(design[:4])
        idler_lift.append((gear.wheel["link"][gear.wheel_row(si, ROLE_IDLER)], design[6]))
        chain_names.append((SIDES[si], a.track.shoes, [name for name, _ in build.free_spans(a)]))
        first += a.track.shoes
    return {"chain": chain, "shoes": shoes, "chain_names": chain_names, "idler_lift": idler_lift,
            "ground_depth": max(build.ground_depth(a) for a in gear.sides)}


def soil_bodies(gear, bundle) -> list:
    """Bodies whose sinkage is recorded on soil: the shoes."""
    return [f"{side}.shoe{k + 1}" for side, n, _ in bundle["chain_names"] for k in range(n)]


def prepare(scenario):
    """The scenario this model runs: the vehicle as the file gives it."""
    return scenario
