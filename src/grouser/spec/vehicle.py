"""Vehicle description: hull, and per side sprocket, idler + tensioner, road wheels on suspension,
support rollers and the track.

Frame: ISO 8855 (x forward, y left, z up), positions relative to the hull reference point; the
components of one track are given as (x, z) points in that track's plane y = ``tracks.<side>.y``.
Road wheels are numbered from the front (road wheel 1 is the front one), as in the papers. The
positions are the *design* position; build/ settles the vehicle to its static ride height.
"""
from __future__ import annotations

import math
from typing import Annotated, Literal, Union

from pydantic import Field, field_validator, model_validator

from .base import (At, MAX_PART_SIZE, Friction, Inertia3, NonNegativeLength, NonNegativeMass, PlanePoint,
                   PositiveLength, PositiveMass, Spec, Vector3, bounded)
from .units import (Damping, Force, Length, Pressure, RotDamping, RotStiffness,
                    Stiffness, Torque)

NonNeg = Annotated[float, Field(ge=0)]
# Sanity bounds of spring, damper and load values: a main battle tank's torsion bar is ~1e6 N m/rad,
# a stiff track bushing ~1e9 N/m; three decades of margin either way.
MAX_STIFFNESS = 1e12
MAX_DAMPING = 1e10
MAX_FORCE = 1e8
#: Sprocket teeth: real sprockets have 9-15; a pin-wheel robot a few.
MAX_TEETH = 100
#: Shoes of one track: the M113 has 63, a long rubber track ~100 pitches.
MAX_SHOES = 1000
#: Track speed radius N p / (2 pi) against the sprocket radius: a chain that meets the teeth sits
#: near the pin circle (library vehicles: 0.76-1.0); beyond this factor the pitch or the tooth count
#: is a typo (a pitch of 1e6 m ran the track at 1.5e6 m/s).
TRACK_RADIUS_FACTOR = 1.5
#: Belt length over shoes * pitch: library vehicles lie within 1.2 %; a chain 10 % off cannot wrap.
MAX_STRETCH = 1.1
#: Overlap of two wheels' circles in the track plane allowed, as a fraction of the smaller radius.
WHEEL_OVERLAP = 0.1
Stiff = bounded(Stiffness, 0, MAX_STIFFNESS)
RotStiff = bounded(RotStiffness, 0, MAX_STIFFNESS)
Damp = bounded(Damping, 0, MAX_DAMPING)
RotDamp = bounded(RotDamping, 0, MAX_DAMPING)
#: Arm angles, rad: a half turn either way.
ArmAngle = bounded(float, -3.15, 3.15)
SlideTravel = bounded(Length, -MAX_PART_SIZE, MAX_PART_SIZE)


def _ordered(v, what):
    if not v[0] < v[1]:
        raise ValueError(f"{what} must be (lower, upper) with lower < upper; got {tuple(v)}")
    if not v[0] <= 0.0 <= v[1]:
        raise ValueError(f"{what} must include the design position 0; got {tuple(v)}")
    return v


class Hull(Spec):
    mass: PositiveMass
    cg: Vector3 = Field(description="centre of gravity in the hull frame, m")
    inertia: Inertia3 = Field(description="principal moments about the cg, kg m^2")


class Sprocket(Spec):
    position: PlanePoint
    radius: PositiveLength = Field(description="pitch (tip) radius the track wraps on, m")
    teeth: Annotated[int, Field(ge=3, le=MAX_TEETH)] = 10
    mass: PositiveMass
    inertia: Inertia3


class TorsionArm(Spec):
    """Trailing arm on a torsion bar (rotational spring-damper about the pivot's y axis)."""

    type: Literal["torsion_arm"] = "torsion_arm"
    pivot: PlanePoint = Field(description="arm's hull pivot, (x, z) in the track plane, m")
    stiffness: RotStiff
    damping: RotDamp = 0.0
    preload: bounded(Torque, -MAX_FORCE, MAX_FORCE) = Field(
        0.0, description="torque at the design angle pushing the wheel down, N m")
    mass: PositiveMass = Field(description="arm mass, kg")
    inertia: Inertia3 = (0.0, 0.0, 0.0)
    travel: tuple[ArmAngle, ArmAngle] = Field(
        (-0.6, 0.6), description="arm angle limits (rad, + lifts the wheel) where the bump stops act; "
                                 "bounds: lower < 0 < upper, within a half turn")

    @field_validator("travel")
    @classmethod
    def _travel(cls, v):
        return _ordered(v, "travel")


class LinearSpring(Spec):
    """Road wheel on a vertical slide with spring and damper (seed 000 model II)."""

    type: Literal["linear"] = "linear"
    stiffness: Stiff
    damping: Damp = 0.0
    preload: bounded(Force, -MAX_FORCE, MAX_FORCE) = Field(
        0.0, description="force at the design position pushing the wheel down, N")
    mass: NonNegativeMass = Field(0.0, description="unsprung mass beside the wheel, kg")
    travel: tuple[SlideTravel, SlideTravel] = Field(
        (-0.15, 0.15), description="wheel travel limits (m, + up) where the bump stops act; "
                                   "bounds: lower < 0 < upper")

    @field_validator("travel")
    @classmethod
    def _travel(cls, v):
        return _ordered(v, "travel")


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
    stiffness: Stiff
    preload: bounded(Force, 0, MAX_FORCE)
    damping: Damp = 0.0
    free_length: NonNegativeLength | None = None


class ConstantForceTensioner(Spec):
    type: Literal["constant_force"] = "constant_force"
    force: bounded(Force, 0, MAX_FORCE)
    damping: Damp = 0.0


class HydraulicTensioner(Spec):
    """Hydraulic tension adjuster (Kim et al., Fig. 6): a cylinder whose force set-point is an input
    (a constant, or a table of (time s, force N) held beyond its ends), the oil column a stiff spring
    about the set position, and a damping orifice. A tension controller drives ``set_point``."""

    type: Literal["hydraulic"] = "hydraulic"
    set_point: Union[bounded(Force, 0, MAX_FORCE), list[tuple[bounded(float, 0, 1e6), bounded(float, 0, MAX_FORCE)]]] = Field(
        description=f"force the adjuster pushes with, N; or [[t, F], ...] in s and N; bounds: "
                    f"0 <= F <= {MAX_FORCE:g}, 0 <= t <= 1e6")
    stiffness: Stiff = Field(0.0, description="oil-column stiffness about the design position, N/m")
    damping: Damp = 0.0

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
    direction: tuple[bounded(float, -1e3, 1e3), bounded(float, -1e3, 1e3)] = Field(
        (-1.0, 0.0), description="(x, z) direction the tensioner pushes (any length but zero)")
    carrier_mass: NonNegativeMass = 0.0
    travel: tuple[SlideTravel, SlideTravel] = Field(
        (-0.1, 0.1), description="carrier travel along direction, m; bounds: lower < 0 < upper (the "
                                 "design position inside it)")

    @field_validator("direction")
    @classmethod
    def _direction(cls, v):
        if not (v[0] * v[0] + v[1] * v[1]) > 1e-12:
            raise ValueError(f"direction must not be zero; got {tuple(v)}")
        return v

    @field_validator("travel")
    @classmethod
    def _travel(cls, v):
        return _ordered(v, "travel")


class ArmMount(Spec):
    """Idler on a pivot arm; the tensioner acts as a force at the wheel along the arm's tangent."""

    type: Literal["arm"] = "arm"
    pivot: PlanePoint
    mass: NonNegativeMass = 0.0
    inertia: Inertia3 = (0.0, 0.0, 0.0)
    travel: tuple[ArmAngle, ArmAngle] = Field(
        (-0.3, 0.3), description="arm angle limits, rad; bounds: lower < 0 < upper, within a half turn")

    @field_validator("travel")
    @classmethod
    def _travel(cls, v):
        return _ordered(v, "travel")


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
    mass: NonNegativeMass = 0.0


class MasslessContact(Spec):
    """Parameters of the massless track-terrain force law (RobSim, eqs. 1-3)."""

    stiffness: bounded(Pressure, gt=0, hi=1e12) = Field(
        description="kappa in F = kappa*S (S the penetration area), Pa, for the whole track")
    damping: bounded(float, 0, 1e4) = Field(
        0.5, description="Hunt-Crossley damping, s/m: F = kappa*S*(1 + damping*penetration rate)")
    planes: Annotated[int, Field(ge=1, le=8)] = Field(
        2, description="track planes per track (1: centre; 2: inner and outer edge, RobSim Fig. 11)")
    friction: Friction = Field(0.8, description="track-ground friction coefficient")
    stiction_displacement: bounded(Length, gt=0, hi=1.0) = Field(
        0.01, description="tangential displacement at which the friction anchor slides, m")
    rolling_resistance: bounded(float, 0, 1) = Field(
        0.03, description="internal track resistance as a fraction of the load carried (sprocket torque)")
    pretension: bounded(float, 0, MAX_FORCE) | None = Field(
        None, description="static track tension, N, whose pull T (d_out - d_in) on each wheel the belt "
                          "wraps loads the running gear, on the design belt. Left out: the tension the "
                          "segmented chain settles at parked with the same tensioner, chain and suspensions "
                          "(closed form, docs/tension.md), pulling on that static geometry; 0: none "
                          "(RobSim's track)")
    sample_spacing: bounded(Length, 1e-4, 1.0) | None = Field(
        None, description="terrain sampling along a track plane, m; default half the shoe pitch, "
                          "at most half the smallest wheel radius; bounds: >= 1e-4 and <= 1 m")


_Coef = bounded(float, 0, MAX_STIFFNESS)
Triple = tuple[_Coef, _Coef, _Coef]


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
    zero_torque_angle: ArmAngle = Field(
        0.0, description="relative rotation about the pin axis at which the bushing carries no torque, rad")
    pin_friction: bounded(Torque, 0, MAX_FORCE) = Field(0.0, description="Coulomb torque of a pin, N m")
    contact_stiffness: bounded(Stiffness, gt=0, hi=MAX_STIFFNESS) | None = Field(
        None, description="shoe against road wheels, idler, rollers and sprocket teeth, N/m")
    contact_damping: Damp | None = Field(
        None, description="largest damping of those contacts, N s/m (Madsen et al. 2010, eq. 5.1)")
    ground_stiffness: bounded(Stiffness, gt=0, hi=MAX_STIFFNESS) | None = Field(
        None, description="shoe against rigid ground, N/m for the whole shoe")
    ground_damping: Damp | None = None
    full_damping_depth: bounded(Length, gt=0, hi=1.0) = Field(
        2e-4, description="penetration at which the contact damping is fully on, m (eq. 5.1 d_max); "
                          "well inside the derived contacts' static 0.5 mm, so that a loaded contact "
                          "is fully damped")
    friction: Friction = Field(0.8, description="shoe-ground friction coefficient")
    stiction_displacement: bounded(Length, gt=0, hi=1.0) = Field(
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
    shoes: Annotated[int, Field(ge=3, le=MAX_SHOES)]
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


def _check_geometry(side: str, a: TrackAssembly) -> None:
    """Sense checks of one side's running gear in its track plane (grouser issue 17); raises At
    naming the field under tracks.<side>. Kept out of TrackAssembly so geometry code can still
    build odd assemblies on their own (tests of spec/derived.py)."""
    from .derived import belt_geometry, track_speed_radius

    sp = a.sprocket
    r_eff = track_speed_radius(a)
    if not sp.radius / TRACK_RADIUS_FACTOR <= r_eff <= sp.radius * TRACK_RADIUS_FACTOR:
        raise At(f"{side}.track.pitch",
                 f"track.pitch x sprocket.teeth / (2 pi) = {r_eff:.4g} m, the radius the chain runs at, "
                 f"must be within a factor {TRACK_RADIUS_FACTOR} of sprocket.radius ({sp.radius:.4g} m): "
                 f"check track.pitch ({a.track.pitch:g} m) and sprocket.teeth ({sp.teeth})")
    named = [("sprocket", sp.position, sp.radius), ("idler", a.idler.position, a.idler.radius)]
    named += [(f"roadwheels[{i}]", w.position, w.radius) for i, w in enumerate(a.roadwheels)]
    for i, (na, pa, ra) in enumerate(named):
        for nb, pb, rb in named[i + 1:]:
            gap = math.hypot(pa[0] - pb[0], pa[1] - pb[1]) - ra - rb
            # Chrono's M113 data put the right idler 8.75 mm (3.4 % of its radius) into the rear
            # road wheel's circle: parts may overlap a little in side view (they sit at different
            # y across the guide teeth), so only an overlap over WHEEL_OVERLAP is refused.
            if gap < -WHEEL_OVERLAP * min(ra, rb):
                raise At(f"{side}.{nb}.position", f"{na} and {nb} overlap by {-gap:.3g} m in the track "
                                                  f"plane (centre distance less than the sum of their radii)")
    try:
        belt = belt_geometry(a)
    except (ValueError, RuntimeError) as exc:
        raise At(side, f"the track cannot wrap the wheels: {exc}") from None
    stretch = belt["length"] / (a.track.shoes * a.track.pitch)
    if not 1.0 / MAX_STRETCH <= stretch <= MAX_STRETCH:
        raise At(f"{side}.track.shoes",
                 f"the belt round the wheels is {belt['length']:.4g} m, but track.shoes x track.pitch = "
                 f"{a.track.shoes * a.track.pitch:.4g} m: they must agree within a factor {MAX_STRETCH}")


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
        _check_geometry("left", self.left)
        _check_geometry("right", self.right)
        return self


class Vehicle(Spec):
    name: str = "vehicle"
    description: str = ""
    source: str = Field("", description="where the numbers come from")
    hull: Hull
    tracks: Tracks
