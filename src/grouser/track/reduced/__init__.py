"""Kim et al.'s reduced real-time models M1-M3 ("Real-time simulation of a high speed multibody
tracked vehicle", sections 2.1-2.3) as presets of the wheeled model: each of m1.py, m2.py,
m3.py *is* the wheeled model (track/wheeled/: road wheels on the ground, no track) run on a
vehicle that its ``prepare`` derives from the unchanged vehicle file as overrides by dotted
path, the same data a user could write under a scenario's ``overrides:``. No branch of the
compiler knows the presets.

What the three models keep of the vehicle (docs/ladder.md says it for users):

- M3 (section 2.3): hull, idler on its arm, every road wheel on its arm - the vehicle as it is.
- M2 (section 2.2): the road wheels on vertical slides and the idler on a horizontal slide.
  A trailing arm of lever l (the horizontal distance from its pivot to the wheel centre at the
  design angle) with torsion bar k, damper c and preload torque P moves the wheel vertically
  by l dtheta for small angles, so the slide of the same wheel rate has k / l^2, c / l^2 and
  preload P / l, and travel l times the arm's; the arm's inertia about its pivot I_p rides on
  the slide as I_p / l^2 (the same kinetic energy), the rest of its mass at the pivot, in the
  hull (mass, cg and principal moments; products of inertia of those point masses left out).
- M1 (section 2.1): one road wheel on its arm per side, standing for the side's road wheels:
  at the vehicle's cg (x), with their summed wheel rate, damping and preload force, their
  summed wheel and arm masses and the lever of road wheel 1's arm; the hull's pitch is held
  (its pitch inertia raised to the schema's largest, spec/base.py MAX_INERTIA), since one
  wheel under the cg gives pitch no stiffness - it is an inverted pendulum there.

The idler takes no ground and the wheeled model holds it on the hull, so its mount only says
where its mass is lumped. Kernels: the wheeled model's (track/massless/forces.py).
"""
from __future__ import annotations

import math

from ...errors import SpecError
from ..wheeled import (CAPABILITIES, FACTITIOUS, HAS_SHOES, body_mass, bundle, contact_stiffness,  # noqa: F401
                       friction, idler_link, lump, parameters, planes, rolling_resistance, settle_mask,
                       soften, soil_bodies, step_limits, wheel_active)

SIDES = ("left", "right")
#: Shortest lever a trailing arm may have for its wheel rate k / l^2 to mean anything, m.
MIN_LEVER = 1e-3


def lever(wheel, path: str) -> float:
    """The horizontal distance from a torsion arm's pivot to its wheel centre at the design
    angle, m: the lever of a vertical force on the wheel. ``path`` names the wheel in errors."""
    s = wheel.suspension
    lx = abs(wheel.position[0] - s.pivot[0])
    if lx < MIN_LEVER:
        raise SpecError(f"{path}.suspension.pivot", tuple(s.pivot),
                        f"a pivot at least {MIN_LEVER:g} m ahead of or behind the wheel centre "
                        f"{tuple(wheel.position)}: an arm standing upright has no vertical wheel rate")
    return lx


def derived_vehicle(vehicle, overrides: dict, name: str):
    """``vehicle`` patched by ``overrides`` ({dotted path rooted at the scenario: value}, as a
    scenario's ``overrides:``) and validated; a SpecError names the path and the preset ``name``."""
    from pydantic import ValidationError

    from ...spec.files import set_path, validation_to_spec_error
    from ...spec.vehicle import Vehicle

    data = {"vehicle": vehicle.model_dump(mode="json", by_alias=True)}
    for path, value in overrides.items():
        set_path(data, path, value)
    try:
        return Vehicle.model_validate(data["vehicle"])
    except ValidationError as exc:
        err = validation_to_spec_error(exc, "vehicle", data["vehicle"])
        raise SpecError(err.path, err.value, f"{err.allowed} (in the vehicle the track_model: {name} preset "
                                             f"derives from the file)") from None


def derive(scenario, overrides: dict, name: str):
    """``scenario`` with its vehicle patched by ``overrides`` (derived_vehicle)."""
    return scenario.model_copy(update={"vehicle": derived_vehicle(scenario.vehicle, overrides, name)})


def hull_with(hull, points) -> dict:
    """The hull spec's (mass, cg, inertia) with point masses ``points`` [(kg, (x, y, z) m)] added:
    principal moments about the new cg (parallel axes; products of inertia left out)."""
    m0 = hull.mass
    items = [(m0, tuple(hull.cg))] + [(m, p) for m, p in points if m > 0.0]
    mass = sum(m for m, _ in items)
    cg = [sum(m * p[i] for m, p in items) / mass for i in range(3)]
    inertia = list(hull.inertia)
    for m, p in items:
        d = [p[i] - cg[i] for i in range(3)]
        inertia[0] += m * (d[1] ** 2 + d[2] ** 2)
        inertia[1] += m * (d[0] ** 2 + d[2] ** 2)
        inertia[2] += m * (d[0] ** 2 + d[1] ** 2)
    return {"mass": mass, "cg": cg, "inertia": inertia}


def arm_split(mass: float, inertia_y: float, length: float, travel_lever: float) -> tuple[float, float]:
    """(mass moving with the wheel, mass left at the pivot), kg, of an arm (``mass`` kg, ``inertia_y``
    kg m^2 about its centre midway along its ``length`` m, as compiler/bodies.py add_link puts it)
    turned into a slide on which the wheel moves ``travel_lever`` m per radian of the arm: the
    arm's inertia about its pivot over travel_lever^2 gives the slide the arm's kinetic energy."""
    pivot_inertia = inertia_y + mass * length ** 2 / 4.0
    moving = min(mass, pivot_inertia / travel_lever ** 2)
    return moving, mass - moving


def arm_length(wheel) -> float:
    """Distance from a torsion arm's pivot to its wheel centre, m."""
    s = wheel.suspension
    return math.hypot(wheel.position[0] - s.pivot[0], wheel.position[1] - s.pivot[1])
