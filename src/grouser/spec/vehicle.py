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


Tensioner = Annotated[Union[SpringTensioner, ConstantForceTensioner], Field(discriminator="type")]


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
    sample_spacing: Annotated[Length, Field(gt=0)] | None = Field(
        None, description="terrain sampling along a track plane, m; default half the shoe pitch, "
                          "at most half the smallest wheel radius")


class Track(Spec):
    width: PositiveLength
    thickness: PositiveLength = Field(description="shoe height; v_t = omega*(r_sprocket + thickness)")
    pitch: PositiveLength
    shoes: Annotated[int, Field(ge=3)]
    shoe_mass: PositiveMass
    shoe_inertia: Inertia3 = (0.0, 0.0, 0.0)
    massless: MasslessContact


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
