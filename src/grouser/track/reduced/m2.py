"""Kim et al.'s model M2 ("Real-time simulation of a high speed multibody tracked vehicle",
section 2.2): hull, idler on a horizontal slide, every road wheel on a vertical slide with a
spring and a damper of its arm's wheel rate, no track: the wheeled model on the vehicle with
each trailing arm turned into the slide of the same rate (track/reduced/__init__.py).

A wheel on an arm of lever l moves up l dtheta for a turn dtheta of its torsion bar k, so the
slide's spring is k / l^2, its damper c / l^2, its preload P / l and its travel l times the
arm's; the arm's kinetic energy, I_p theta'^2 / 2, is the slide's for a mass I_p / l^2 moving
with the wheel, and the rest of the arm's mass stays at the pivot, in the hull. The idler's arm
of length L becomes a slide along the horizontal, away from the sprocket, the same way.
"""
from __future__ import annotations

import math

from . import (CAPABILITIES, FACTITIOUS, HAS_SHOES, arm_length, arm_split, body_mass, bundle, contact_stiffness,  # noqa: F401
               derive, friction, hull_with, idler_link, lever, lump, parameters, planes, rolling_resistance,
               settle_mask, soften, soil_bodies, step_limits, wheel_active)
from ...errors import SpecError
from . import MIN_LEVER, SIDES

NAME = "m2"


def slide(wheel, path: str) -> tuple[dict, float, tuple]:
    """The linear suspension of the wheel rate of ``wheel``'s torsion arm, the arm's mass left at
    its pivot (kg) and that pivot (x, z)."""
    s = wheel.suspension
    lx = lever(wheel, path)
    moving, rest = arm_split(s.mass, s.inertia[1], arm_length(wheel), lx)
    return ({"type": "linear", "stiffness": s.stiffness / lx ** 2, "damping": s.damping / lx ** 2,
             "preload": s.preload / lx, "mass": moving, "travel": [s.travel[0] * lx, s.travel[1] * lx]},
            rest, tuple(s.pivot))


def overrides(vehicle) -> dict:
    """{scenario path: value} turning ``vehicle``'s arms into slides (road wheels vertical, the
    idler horizontal); linear and rigid road wheels and an idler already on a horizontal slide
    stay as they are."""
    out, points = {}, []
    for side in SIDES:
        a = getattr(vehicle.tracks, side)
        root = f"vehicle.tracks.{side}"
        for i, w in enumerate(a.roadwheels):
            if w.suspension.type == "torsion_arm":
                path = f"{root}.roadwheels[{i}]"
                out[f"{path}.suspension"], rest, (px, pz) = slide(w, path)
                points.append((rest, (px, a.y, pz)))
        idl, mount = a.idler, a.idler.mount
        away = math.copysign(1.0, idl.position[0] - a.sprocket.position[0])
        if mount.type == "arm":
            length = math.hypot(idl.position[0] - mount.pivot[0], idl.position[1] - mount.pivot[1])
            if length < MIN_LEVER:
                raise SpecError(f"{root}.idler.mount.pivot", tuple(mount.pivot),
                                f"a pivot at least {MIN_LEVER:g} m from the idler's centre: an arm of no length "
                                f"has no slide to become")
            moving, rest = arm_split(mount.mass, mount.inertia[1], length, length)
            out[f"{root}.idler.mount"] = {"type": "slider", "direction": [away, 0.0], "carrier_mass": moving,
                                          "travel": [mount.travel[0] * length, mount.travel[1] * length]}
            points.append((rest, (mount.pivot[0], a.y, mount.pivot[1])))
        elif mount.direction[1] != 0.0:
            out[f"{root}.idler.mount.direction"] = [math.copysign(1.0, mount.direction[0]) if mount.direction[0]
                                                    else away, 0.0]
    if points:
        out["vehicle.hull"] = hull_with(vehicle.hull, points)
    return out


def prepare(scenario):
    return derive(scenario, overrides(scenario.vehicle), NAME)
