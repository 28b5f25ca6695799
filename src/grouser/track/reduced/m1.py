"""Kim et al.'s model M1 ("Real-time simulation of a high speed multibody tracked vehicle",
section 2.1): hull, idler with its arm, one road wheel with its arm, no track - the wheeled
model on a vehicle whose side's road wheels are lumped into one (track/reduced/__init__.py).

The paper names the bodies only; grouser's reading: the one road wheel stands for all of its
side's, so the vehicle keeps its mass and its heave. It sits under the vehicle's cg (x), so it
carries the side's weight W at rest, on an arm of road wheel 1's geometry (lever l1) whose
torsion bar, damper and preload give the summed wheel rate K = sum k_i / l_i^2, damping
sum c_i / l_i^2 and preload force sum P_i / l_i of the side's arms (linear slides: sum k_i,
sum c_i, sum P_i); wheel and arm masses are summed, the arm's inertia about its pivot so that
it moves with the wheel as all the arms did (sum I_p,i / l_i^2 at l1). At rest the wheel
travels (W - m_unsprung g - sum P) / K up from its design position, and hull heave over the one
contact is the two-mass model's bounce. Its ground contact is theirs side by side: the track's
stiffness kappa (RobSim eq. 3, for the whole track) times the number of road wheels n, so under
n times the load it sinks as deep as each of them did.

One wheel under the cg gives pitch no stiffness (the hull would topple about it), so pitch is
held: the hull's pitch inertia is the schema's largest (spec/base.py MAX_INERTIA, 1e10 kg m^2),
so far above the vehicle's (~2e5 kg m^2 for a 50 t tank) that pitch moves by micro-radians on
flat ground (0.37 mrad rms in 35 s of hsv50 on seed 000's rough road at 15 km/h; M3: 16 mrad).
The track's shoes are re-counted for the belt round the one wheel, their total mass kept (the
wheeled model carries them in the hull).
"""
from __future__ import annotations

from ...errors import SpecError
from ...spec.base import MAX_INERTIA
from . import (CAPABILITIES, FACTITIOUS, HAS_SHOES, arm_length, arm_split, body_mass, bundle,  # noqa: F401
               contact_stiffness, derive, derived_vehicle, friction, idler_link, lever, lump, parameters, planes,
               rolling_resistance, settle_mask, soften, soil_bodies, step_limits, wheel_active)
from . import SIDES

NAME = "m1"
#: cg iterations: the wheel moved under the cg moves the cg by its share of the mass (a few %).
CG_TOL, CG_ITER = 1e-7, 30


def equivalent_wheel(a, root: str, x: float) -> dict:
    """The one road wheel (a RoadWheel mapping) standing for side ``a``'s, its centre at hull x
    ``x``; ``root`` is the side's path, for errors."""
    wheels = a.roadwheels
    kinds = {w.suspension.type for w in wheels}
    if len(kinds) != 1 or kinds & {"rigid"}:
        i = next(i for i, w in enumerate(wheels) if w.suspension.type != wheels[0].suspension.type
                 or w.suspension.type == "rigid")
        raise SpecError(f"{root}.roadwheels[{i}].suspension.type", wheels[i].suspension.type,
                        "track_model: m1 sums the road wheels' rates into one wheel: every road wheel on a "
                        "torsion_arm, or every one on a linear slide")
    w1 = wheels[0]
    # The bottom of the new wheel at the side's mean design bottom.
    z = sum(w.position[1] - w.radius for w in wheels) / len(wheels) + w1.radius
    inertia = [sum(w.inertia[c] for w in wheels) for c in range(3)]
    wheel = {"position": [x, z], "radius": w1.radius, "width": w1.width,
             "mass": sum(w.mass for w in wheels), "inertia": inertia}
    s1 = w1.suspension
    if s1.type == "linear":
        wheel["suspension"] = {"type": "linear", "stiffness": sum(w.suspension.stiffness for w in wheels),
                               "damping": sum(w.suspension.damping for w in wheels),
                               "preload": sum(w.suspension.preload for w in wheels),
                               "mass": sum(w.suspension.mass for w in wheels), "travel": list(s1.travel)}
        return wheel
    levers = [lever(w, f"{root}.roadwheels[{i}]") for i, w in enumerate(wheels)]
    l1 = levers[0]
    rate = sum(w.suspension.stiffness / lx ** 2 for w, lx in zip(wheels, levers))
    damping = sum(w.suspension.damping / lx ** 2 for w, lx in zip(wheels, levers))
    preload = sum(w.suspension.preload / lx for w, lx in zip(wheels, levers))
    # Arm mass moving with the wheel per unit wheel travel, summed; at lever l1 about the pivot.
    moving = sum(arm_split(w.suspension.mass, w.suspension.inertia[1], arm_length(w), lx)[0]
                 for w, lx in zip(wheels, levers))
    arm_mass = sum(w.suspension.mass for w in wheels)
    half = arm_length(w1) / 2.0
    iyy = max(0.0, moving * l1 ** 2 - arm_mass * half ** 2)
    wheel["suspension"] = {
        "type": "torsion_arm", "pivot": [x + s1.pivot[0] - w1.position[0], z + s1.pivot[1] - w1.position[1]],
        "stiffness": rate * l1 ** 2, "damping": damping * l1 ** 2, "preload": preload * l1,
        "mass": arm_mass, "travel": list(s1.travel),
        "inertia": [sum(w.suspension.inertia[0] for w in wheels), iyy, sum(w.suspension.inertia[2] for w in wheels)]}
    return wheel


def _overrides_at(vehicle, x: float) -> dict:
    from ...spec.derived import belt_geometry
    from ...spec.vehicle import TrackAssembly

    out = {}
    for side in SIDES:
        a = getattr(vehicle.tracks, side)
        root = f"vehicle.tracks.{side}"
        out[f"{root}.roadwheels"] = [equivalent_wheel(a, root, x)]
        # The belt round one wheel is shorter: as many shoes as it takes, the track's mass kept.
        lumped = a.model_dump(mode="json")
        lumped["roadwheels"] = out[f"{root}.roadwheels"]
        t = a.track
        try:
            shoes = max(3, round(belt_geometry(TrackAssembly.model_validate(lumped))["length"] / t.pitch))
        except (ValueError, RuntimeError):
            shoes = t.shoes         # a side the one wheel cannot make: derived_vehicle says why
        out[f"{root}.track.shoes"] = shoes
        out[f"{root}.track.shoe_mass"] = t.shoe_mass * t.shoes / shoes
        # The road wheels' ground contacts side by side: the one wheel sinks as deep as each did.
        out[f"{root}.track.massless.stiffness"] = t.massless.stiffness * len(a.roadwheels)
    h = vehicle.hull.inertia
    out["vehicle.hull.inertia"] = [h[0], MAX_INERTIA, h[2]]
    return out


def overrides(vehicle) -> dict:
    """{scenario path: value} lumping each side's road wheels of ``vehicle`` into one under the
    cg (x) of the vehicle it makes, and holding pitch."""
    from ...spec.derived import mass_properties

    x = mass_properties(vehicle).cg[0]
    for _ in range(CG_ITER):
        out = _overrides_at(vehicle, x)
        cg = mass_properties(derived_vehicle(vehicle, out, NAME)).cg[0]
        if abs(cg - x) < CG_TOL:
            break
        x = cg
    return _overrides_at(vehicle, x)


def prepare(scenario):
    return derive(scenario, overrides(scenario.vehicle), NAME)
