"""The massless track model (RobSim, "Real-time model for simulation of tracked vehicles"): every
wheel of the outline meets the ground through the penetration-area law, with factitious
irregularities between the wheels and ``planes`` track planes per track; the shoes ride in the
hull (their weight carried, their inertia added to the hull and to the drive), the idler is held
at its design position, and the belt's pre-tension acts on the wheels it wraps; left to its
default, the tension is the segmented chain's parked one and the chain's weight goes to the road
wheels it lies on (docs/tension.md).

Its kernels: forces.py (rigid ground), soil.py (soft soil). This module is its build-time
interface (track/registry.py INTERFACE).
"""
from __future__ import annotations

import numpy as np

from ...compiler.bodies import track_ring_inertia
from ...contact.area_law import area_law_stiffness
from ...model.layout import ROLE_ROADWHEEL
from ...model.segmented import CHAIN_NCOL
from ...spec.derived import Circle, belt_geometry, loop_geometry

NAME = "massless"
CAPABILITIES = {"rigid": True, "soil": True, "planar": True}
FACTITIOUS = True        # irregularities between wheels (RobSim section 3.1)
HAS_SHOES = False        # the shoes are not bodies of their own


def friction(track) -> float:
    return track.massless.friction


def planes(contact) -> int:
    return contact.planes


def wheel_active(role: int) -> bool:
    return True


def rolling_resistance(contact) -> float:
    return contact.rolling_resistance


def lump(hull, a, y, r_eff) -> float:
    """Lump the sprocket, the held idler with its mount, the rollers and the shoes into the hull;
    returns their spin inertia about the sprocket axle at the track's speed ratio."""
    return lump_in_hull(hull, a, y, r_eff, idler=True)


def lump_in_hull(hull, a, y, r_eff, idler: bool) -> float:
    """lump's work, the idler and its mount left out where it is a link of its own (``idler``
    false: the band and partial tracks); the spin inertia is the same either way."""
    sp, idl, t = a.sprocket, a.idler, a.track
    hull.add(sp.mass, (sp.position[0], y, sp.position[1]), sp.inertia)
    if idler:
        hull.add(idl.mass, (idl.position[0], y, idl.position[1]), idl.inertia)
        mount = idl.mount
        if mount.type == "slider":
            hull.add(mount.carrier_mass, (idl.position[0], y, idl.position[1]))
        else:
            hull.add(mount.mass, ((mount.pivot[0] + idl.position[0]) / 2, y,
                                  (mount.pivot[1] + idl.position[1]) / 2), mount.inertia)
    for r in a.support_rollers:
        hull.add(r.mass, (r.position[0], y, r.position[1]))
    belt = belt_geometry(a)
    shoes_mass = t.shoes * t.shoe_mass
    cx, cz = belt["centroid"]
    hull.add(shoes_mass, (cx, y, cz), track_ring_inertia(shoes_mass, belt["loop"]))
    return sp.inertia[1] + idl.inertia[1] * (r_eff / idl.radius) ** 2 + shoes_mass * r_eff ** 2


def idler_link(link, a, y, sname) -> bool:
    """The idler is held: no link."""
    return False


def body_mass(sides) -> float:
    """Mass of bodies outside the hull and the links (none: the shoes are in the hull)."""
    return 0.0


def parameters(gear, scenario) -> dict:
    return {}


def contact_stiffness(gear, ctx, si, radius, f_design):
    """A wheel's ground contact at twice its static load, N/m, and how to name it ({wheel}, {k},
    {m}: the wheel, the stiffness, its effective unsprung mass)."""
    soil = ctx["soil"]
    if soil is not None:
        return soil.k_wheel[si], ("the {wheel} on the soil (about {k:.3g} N/m) with its {m:.3g} kg effective "
                                  "unsprung mass: " + soil.what[si].replace("{", "{{").replace("}", "}}"))
    kappa = gear.side_par["kappa"][si] * gear.nplane[si]
    return area_law_stiffness(f_design, kappa, radius), CONTACT_WHAT


CONTACT_WHAT = "the {wheel} contact (about {k:.3g} N/m at twice its static load) on its {m:.3g} kg effective unsprung mass"


def step_limits(gear, ctx, stable_omega_dt) -> list:
    return []


def soften(ctx) -> str:
    return "the soil (terrain.soil.repetitive.A_u)" if ctx["soil"] is not None else "tracks.<side>.track.massless.stiffness"


def settle_mask(run, planar):
    """Hull DOFs free while settling: heave and pitch (and roll in 3-D); held in x and yaw."""
    return np.array([0, 1, 0, 0, 0, 1] if planar else [1, 1, 0, 0, 0, 1], np.int64)


def bundle(gear, ctx, settle_time_constant) -> dict:
    """The massless track's own arrays: the pre-tension's pull on each wheel it wraps."""
    pulls = {}
    n_rw = sum(len(a.roadwheels) for a in gear.sides)
    done = {}
    for si, a in enumerate(gear.sides):
        key = a.model_dump_json(exclude={"y"})     # a mirrored side settles as its twin
        if key not in done:
            g = gear.weight / gear.total_mass
            tension, static = pretension(a, gear.weight, len(gear.sides), n_rw, gear.hull_com[0], g)
            done[key] = pretension_pulls(a, tension, static)
            if a.track.massless.pretension is None:
                from ..segmented import build      # lazy: the segmented package imports this one
                on = build.parked_on_wheels(a, gear.weight, len(gear.sides), n_rw, gear.hull_com[0], g)
                _add(done[key], chain_weight_pulls(a, static, on))
        p = done[key]
        for k in range(gear.nwheel):
            short = gear.wheel["name"][k].split(".", 1)[1]
            if gear.wheel["side"][k] == si and short in p:
                pulls[k] = p[short]
    return {"chain": np.zeros((2, CHAIN_NCOL)), "wheel_pull": pulls}


def soil_bodies(gear, bundle) -> list:
    """Bodies whose sinkage is recorded on soil: the road wheels."""
    w = gear.wheel
    return [w["name"][k] for k in range(gear.nwheel) if w["role"][k] == ROLE_ROADWHEEL]


def prepare(scenario):
    """The scenario this model runs: the vehicle as the file gives it."""
    return scenario


def pretension(a, weight, nsides, n_roadwheels, cg_x, g=9.81):
    """The static tension T, N, of side ``a``'s track and the assembly whose geometry it pulls
    on: track.massless.pretension on the design belt where a scenario sets it; else the tension
    the segmented chain settles at parked, from the same tensioner, chain and running gear
    (track/segmented/build.py static_geometry: the idler where the chain's stretch, with its top
    run's sag, balances the tensioner, the road wheels where their suspensions carry the side's
    share of the ``weight`` about the cg at ``cg_x`` and the belt's lift), on that static
    geometry. A closed form: no simulation."""
    if a.track.massless.pretension is not None:
        return a.track.massless.pretension, a
    from ..segmented import build      # lazy: the segmented package imports this one
    tension, _, static, _, _ = build.parked(a, weight, nsides, n_roadwheels, cg_x, g)
    return tension, static


def pretension_pulls(a, tension=None, static=None) -> dict:
    """{wheel name: (x, z)} pull of the track's static tension T on each wheel of the belt,
    T (d_i - d_{i-1}) (spec/derived.py loop_geometry): a self-equilibrated set on the running gear
    that lifts the end road wheels at the ramps and pulls the sprocket and idler in. ``tension``
    defaults to track.massless.pretension (None or 0: no pull); the directions are those of the
    design belt of ``a``, or where ``static`` (pretension's static geometry) is given those of
    the chain parked on it, its spans tangent to the wheels' faces (track/segmented/build.py
    face_loop: the links rest on the tyres and the sprocket's rim, not on the pins' circles).
    Support rollers, lumped in the hull here, pass theirs to the sprocket and the idler by the
    lever rule (the same force and moment on the hull); so does the idler's pull for the moment
    of its offset from the design position, where the hull carries it here."""
    T = a.track.massless.pretension if tension is None else tension
    if not T:
        return {}
    if static is None:
        g = belt_geometry(a)
        names, loop = g["names"], g["loop"]
    else:
        from ..segmented import build      # lazy: the segmented package imports this one
        names, faces = build.face_loop(static)
        loop = [Circle(*c) for c in faces]
        g = loop_geometry(loop)
    dirs = g["directions"]
    out = {n: [T * (dirs[i][0] - dirs[i - 1][0]), T * (dirs[i][1] - dirs[i - 1][1])]
           for i, n in enumerate(names)}
    xs, xi = a.sprocket.position[0], a.idler.position[0]
    circles = dict(zip(names, loop))
    for n in [n for n in out if n.startswith("roller")]:
        fx, fz = out.pop(n)
        w = (circles[n].x - xs) / (xi - xs)
        out["sprocket"][0] += fx
        out["sprocket"][1] += (1.0 - w) * fz
        out["idler"][1] += w * fz
    # Moment about +y of the idler's pull at its static centre less at its design one (z fx -
    # x fz), carried by a vertical couple f at the idler and -f at the sprocket.
    (dx, dz), (fx, fz) = (circles["idler"].x - xi, circles["idler"].z - a.idler.position[1]), out["idler"]
    f = (dz * fx - dx * fz) / (xs - xi)
    out["idler"][1] += f
    out["sprocket"][1] -= f
    return {n: tuple(v) for n, v in out.items()}


def chain_weight_pulls(a, static, on_wheels) -> dict:
    """{wheel name: (x, z)} that moves the chain's weight, lumped in the hull here, onto the
    road wheels it rests on in the segmented chain (``on_wheels``, N by road wheel:
    track/segmented/build.py parked_on_wheels, the bottom run and half of each ramp, the top run
    where it lies on a road wheel, as on the M113): down on each road wheel, and the same up on
    the hull at the wheel's x in ``static`` (pretension's static geometry), which the sprocket
    and the idler (in the hull) carry by the lever rule. The ground then carries it at that
    wheel, past its suspension, as it does under the segmented chain."""
    xs, xi = a.sprocket.position[0], a.idler.position[0]
    out = {"sprocket": [0.0, 0.0], "idler": [0.0, 0.0]}
    for k, w in enumerate(static.roadwheels):
        name = f"roadwheel{k + 1}"
        f = on_wheels.get(name, 0.0)
        if f:
            u = (w.position[0] - xs) / (xi - xs)
            out[name] = [0.0, -f]
            out["sprocket"][1] += (1.0 - u) * f
            out["idler"][1] += u * f
    return {n: tuple(v) for n, v in out.items()}


def _add(pulls, more):
    """Add the pulls ``more`` into ``pulls`` ({wheel name: (x, z)}), wheel by wheel."""
    for n, (fx, fz) in more.items():
        x, z = pulls.get(n, (0.0, 0.0))
        pulls[n] = (x + fx, z + fz)
