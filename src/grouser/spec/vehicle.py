"""Vehicle description: hull, and per side sprocket, idler + tensioner, road wheels on suspension,
support rollers and the track.

Frame: ISO 8855 (x forward, y left, z up), positions relative to the hull reference point; the
components of one track are given as (x, z) points in that track's plane y = ``tracks.<side>.y``.
Road wheels are numbered from the front (road wheel 1 is the front one), as in the papers. The
positions are the *design* position; build/ settles the vehicle to its static ride height.
"""
from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import Field, field_validator, model_validator

from .base import Inertia3, NonNegativeLength, PlanePoint, PositiveLength, PositiveMass, Spec, Vector3
from .units import (Damping, Force, Length, Pressure, RotDamping, RotStiffness,
                    Stiffness, Torque)

NonNeg = Annotated[float, Field(ge=0)]


class Hull(Spec):
    mass: PositiveMass
    cg: Vector3 = Field(description="centre of gravity in the hull frame, m")
    inertia: Inertia3 = Field(description="principal moments about the cg, kg m^2")


class Sprocket(Spec):
    position: PlanePoint
    radius: PositiveLength = Field(description="pitch (tip) radius the track wraps on, m")
    teeth: Annotated[int, Field(ge=3)] = 10
    mass: PositiveMass
    inertia: Inertia3


class TorsionArm(Spec):
    """Trailing arm on a torsion bar (rotational spring-damper about the pivot's y axis)."""

    type: Literal["torsion_arm"] = "torsion_arm"
    pivot: PlanePoint = Field(description="arm's hull pivot, (x, z) in the track plane, m")
    stiffness: Annotated[RotStiffness, Field(ge=0)]
    damping: Annotated[RotDamping, Field(ge=0)] = 0.0
    preload: Torque = Field(0.0, description="torque at the design angle pushing the wheel down, N m")
    mass: PositiveMass = Field(description="arm mass, kg")
    inertia: Inertia3 = (0.0, 0.0, 0.0)
    travel: tuple[float, float] = Field(
        (-0.6, 0.6), description="arm angle limits (rad, + lifts the wheel) where the bump stops act")


class LinearSpring(Spec):
    """Road wheel on a vertical slide with spring and damper (seed 000 model II)."""

    type: Literal["linear"] = "linear"
    stiffness: Annotated[Stiffness, Field(ge=0)]
    damping: Annotated[Damping, Field(ge=0)] = 0.0
    preload: Force = Field(0.0, description="force at the design position pushing the wheel down, N")
    mass: Annotated[float, Field(ge=0)] = Field(0.0, description="unsprung mass beside the wheel, kg")
    travel: tuple[Length, Length] = Field(
        (-0.15, 0.15), description="wheel travel limits (m, + up) where the bump stops act")


class Rigid(Spec):
    """Wheel fixed to the hull (stiff rail of a small robot, seed 001 Fig. 10)."""

    type: Literal["rigid"] = "rigid"


Suspension = Annotated[Union[TorsionArm, LinearSpring, Rigid], Field(discriminator="type")]


class RoadWheel(Spec):
    position: PlanePoint = Field(description="wheel centre in the design position, (x, z), m")
    radius: PositiveLength
    width: PositiveLength = 0.2
    mass: PositiveMass
    inertia: Inertia3
    suspension: Suspension


class SpringTensioner(Spec):
    type: Literal["spring"] = "spring"
    stiffness: Annotated[Stiffness, Field(ge=0)]
    preload: Annotated[Force, Field(ge=0)]
    damping: Annotated[Damping, Field(ge=0)] = 0.0
    free_length: NonNegativeLength | None = None


class ConstantForceTensioner(Spec):
    type: Literal["constant_force"] = "constant_force"
    force: Annotated[Force, Field(ge=0)]
    damping: Annotated[Damping, Field(ge=0)] = 0.0


class HydraulicTensioner(Spec):
    """Hydraulic tension adjuster (Kim et al., Fig. 6): a cylinder whose force set-point is an input
    (a constant, or a table of (time s, force N) held beyond its ends), the oil column a stiff spring
    about the set position, and a damping orifice. A tension controller drives ``set_point``."""

    type: Literal["hydraulic"] = "hydraulic"
    set_point: Union[Annotated[Force, Field(ge=0)], list[tuple[float, float]]] = Field(
        description="force the adjuster pushes with, N; or [[t, F], ...] in s and N")
    stiffness: Annotated[Stiffness, Field(ge=0)] = Field(
        0.0, description="oil-column stiffness about the design position, N/m")
    damping: Annotated[Damping, Field(ge=0)] = 0.0

    @field_validator("set_point")
    @classmethod
    def _table(cls, v):
        if isinstance(v, list):
            if not v:
                raise ValueError("a set-point table needs at least one (time, force) row")
            ts = [r[0] for r in v]
            if any(b <= a for a, b in zip(ts, ts[1:])):
                raise ValueError(f"set-point table times must increase; got {ts}")
            if any(r[1] < 0 for r in v):
                raise ValueError("set-point forces must be >= 0 (the adjuster pushes)")
        return v


Tensioner = Annotated[Union[SpringTensioner, ConstantForceTensioner, HydraulicTensioner],
                      Field(discriminator="type")]


class SliderMount(Spec):
    """Idler on a carrier sliding along ``direction`` (in the track plane), pushed by the tensioner."""

    type: Literal["slider"] = "slider"
    direction: tuple[float, float] = Field((-1.0, 0.0), description="(x, z) direction the tensioner pushes")
    carrier_mass: Annotated[float, Field(ge=0)] = 0.0
    travel: tuple[Length, Length] = (-0.1, 0.1)


class ArmMount(Spec):
    """Idler on a pivot arm; the tensioner acts as a force at the wheel along the arm's tangent."""

    type: Literal["arm"] = "arm"
    pivot: PlanePoint
    mass: Annotated[float, Field(ge=0)] = 0.0
    inertia: Inertia3 = (0.0, 0.0, 0.0)
    travel: tuple[float, float] = (-0.3, 0.3)


IdlerMount = Annotated[Union[SliderMount, ArmMount], Field(discriminator="type")]


class Idler(Spec):
    position: PlanePoint
    radius: PositiveLength
    width: PositiveLength = 0.2
    mass: PositiveMass
    inertia: Inertia3
    mount: IdlerMount = SliderMount()
    tensioner: Tensioner


class SupportRoller(Spec):
    position: PlanePoint
    radius: PositiveLength
    mass: Annotated[float, Field(ge=0)] = 0.0


class MasslessContact(Spec):
    """Parameters of the massless track-terrain force law (RobSim, eqs. 1-3)."""

    stiffness: Annotated[Pressure, Field(gt=0)] = Field(
        description="kappa in F = kappa*S (S the penetration area), Pa, for the whole track")
    damping: Annotated[float, Field(ge=0)] = Field(
        0.5, description="Hunt-Crossley damping, s/m: F = kappa*S*(1 + damping*penetration rate)")
    planes: Annotated[int, Field(ge=1, le=8)] = Field(
        2, description="track planes per track (1: centre; 2: inner and outer edge, RobSim Fig. 11)")
    friction: Annotated[float, Field(ge=0)] = Field(0.8, description="track-ground friction coefficient")
    stiction_displacement: Annotated[Length, Field(gt=0)] = Field(
        0.01, description="tangential displacement at which the friction anchor slides, m")
    rolling_resistance: Annotated[float, Field(ge=0)] = Field(
        0.03, description="internal track resistance as a fraction of the load carried (sprocket torque)")
    pretension: Annotated[float, Field(ge=0)] | None = Field(
        None, description="static track tension, N, whose pull T (d_out - d_in) on each wheel the belt "
                          "wraps loads the running gear, on the design belt. Left out: the tension the "
                          "segmented chain settles at parked with the same tensioner, chain and suspensions "
                          "(closed form, docs/tension.md), pulling on that static geometry; 0: none "
                          "(RobSim's track)")
    sample_spacing: Annotated[Length, Field(gt=0)] | None = Field(
        None, description="terrain sampling along a track plane, m; default half the shoe pitch, "
                          "at most half the smallest wheel radius")


Triple = tuple[Annotated[float, Field(ge=0)], Annotated[float, Field(ge=0)], Annotated[float, Field(ge=0)]]


class SegmentedTrack(Spec):
    """Parameters of the segmented track (every shoe a rigid body). Shoe frame: x along the chain
    (from the shoe's rear pin to its front one in the sense the track runs), y the pin axis, z the
    outward normal. Anything left out is derived by the build from the vehicle's loads (a bushing
    that stretches 1 mm at 10 % of the vehicle's weight, contacts that sink 1 mm at twice the static
    load) and reported by ``grouser show``."""

    connection: Literal["bushing", "pin"] = Field(
        "bushing", description="bushing: compliant in every direction (Madsen et al. 2010, eq. 5.3); "
                               "pin: free rotation about the pin axis, optional friction")
    bushing_stiffness: Triple | None = Field(None, description="translational (x, y, z) N/m, shoe frame")
    bushing_damping: Triple | None = Field(None, description="translational (x, y, z) N s/m")
    rotational_stiffness: Triple | None = Field(
        None, description="about (x, y, z) N m/rad; y is the pin axis (a rubber band's bending stiffness)")
    rotational_damping: Triple | None = Field(None, description="about (x, y, z) N m s/rad")
    zero_torque_angle: float = Field(
        0.0, description="relative rotation about the pin axis at which the bushing carries no torque, rad")
    pin_friction: Annotated[Torque, Field(ge=0)] = Field(0.0, description="Coulomb torque of a pin, N m")
    contact_stiffness: Annotated[Stiffness, Field(gt=0)] | None = Field(
        None, description="shoe against road wheels, idler, rollers and sprocket teeth, N/m")
    contact_damping: Annotated[Damping, Field(ge=0)] | None = Field(
        None, description="largest damping of those contacts, N s/m (Madsen et al. 2010, eq. 5.1)")
    ground_stiffness: Annotated[Stiffness, Field(gt=0)] | None = Field(
        None, description="shoe against rigid ground, N/m for the whole shoe")
    ground_damping: Annotated[Damping, Field(ge=0)] | None = None
    full_damping_depth: Annotated[Length, Field(gt=0)] = Field(
        2e-4, description="penetration at which the contact damping is fully on, m (eq. 5.1 d_max); "
                          "well inside the derived contacts' static 0.5 mm, so that a loaded contact "
                          "is fully damped")
    friction: Annotated[float, Field(ge=0)] = Field(0.8, description="shoe-ground friction coefficient")
    stiction_displacement: Annotated[Length, Field(gt=0)] = Field(
        0.001, description="tangential displacement at which a shoe's ground contact slides under "
                           "its average share of the weight, m (a rubber pad's shear; each lift-off "
                           "lets the pad spring back, so the track creeps by about this much a cycle)")
    grouser_height: NonNegativeLength = Field(0.0, description="grouser below the shoe plate, m")
    ground_points: tuple[Annotated[int, Field(ge=1, le=4)], Annotated[int, Field(ge=1, le=4)]] = Field(
        (2, 2), description="ground contact points per shoe, along and across the shoe")
    guide: Literal["tooth", "horns"] = Field(
        "tooth", description="centre guide tooth (wheels run either side) or guide horns at the edges")
    guide_clearance: NonNegativeLength = Field(0.01, description="lateral play of a wheel on the guide, m")
    guide_height: PositiveLength | None = Field(
        None, description="how far the guide stands above the inner face: a wheel lifted less than "
                          "this off a shoe is still held sideways, m (default 0.4 pitch)")
    pin_radius: PositiveLength | None = Field(None, description="radius the sprocket teeth meet, m")
    tooth_clearance: NonNegativeLength = Field(
        0.008, description="backlash between a seated pin and each tooth flank, m")


class Track(Spec):
    width: PositiveLength
    thickness: PositiveLength = Field(description="shoe height, m")
    pitch: PositiveLength
    shoes: Annotated[int, Field(ge=3)]
    shoe_mass: PositiveMass
    shoe_inertia: Inertia3 = (0.0, 0.0, 0.0)
    massless: MasslessContact
    segmented: SegmentedTrack = SegmentedTrack()


class TrackAssembly(Spec):
    """One side: a track plane and everything that runs in it."""

    y: Length = Field(description="lateral position of the track centre plane, m (left +)")
    sprocket: Sprocket
    idler: Idler
    roadwheels: Annotated[list[RoadWheel], Field(min_length=1)]
    support_rollers: list[SupportRoller] = []
    track: Track

    @field_validator("roadwheels")
    @classmethod
    def _front_to_back(cls, wheels):
        # A field validator, so the error names tracks.<side>.roadwheels.
        xs = [w.position[0] for w in wheels]
        if any(a <= b for a, b in zip(xs, xs[1:])):
            raise ValueError(
                f"roadwheels must be listed front to back (x decreasing, road wheel 1 the front "
                f"one); got x = {xs}")
        return wheels


class Tracks(Spec):
    left: TrackAssembly
    right: TrackAssembly

    @model_validator(mode="before")
    @classmethod
    def _mirror(cls, data):
        # `right: mirror` copies the left side with y negated (symmetric vehicles).
        if isinstance(data, dict) and data.get("right") == "mirror" and isinstance(data.get("left"), dict):
            left = dict(data["left"])
            y = left.get("y", 0.0)
            from .units import to_si

            left["y"] = -to_si(y, "m")
            data = {**data, "right": left}
        return data

    @model_validator(mode="after")
    def _sides(self):
        if not self.left.y > self.right.y:
            raise ValueError(f"tracks.left.y ({self.left.y}) must be greater than tracks.right.y "
                             f"({self.right.y}): y points to the left (ISO 8855)")
        return self


class Vehicle(Spec):
    name: str = "vehicle"
    description: str = ""
    source: str = Field("", description="where the numbers come from")
    hull: Hull
    tracks: Tracks
