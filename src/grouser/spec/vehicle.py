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

from .base import (At, INERTIA_BOUNDS, MAX_PART_SIZE, WheelRadius, WITHIN_VEHICLE, Friction, Inertia3, NonNegativeLength,
                   NonNegativeMass, PlanePoint, PositiveLength, PositiveMass, Spec, Vector3, bounded)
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
    """The sprung mass: the hull and all it carries."""

    mass: PositiveMass = Field(
        description="sprung mass: the hull with everything it carries (engine, crew, payload), without the "
                    "sprockets, idlers, wheels, arms and track listed below, which add their own, kg")
    cg: Vector3 = Field(description=f"centre of gravity of the hull mass, (x, y, z) in the hull frame, m; "
                                    f"{WITHIN_VEHICLE}")
    inertia: Inertia3 = Field(
        description=f"principal moments of inertia (Ixx roll, Iyy pitch, Izz yaw) of the hull mass about its "
                    f"cg, hull axes, kg m^2; {INERTIA_BOUNDS}")


class Sprocket(Spec):
    """The drive sprocket: its teeth move the track one pitch each."""

    position: PlanePoint = Field(
        description=f"axle centre, (x, z) in the track plane (hull frame), m; {WITHIN_VEHICLE}")
    radius: WheelRadius = Field(
        description="radius of the circle the track wraps round the sprocket (the pin circle on the library "
                    "vehicles), m: the belt's geometry and the massless ground contact use it; the track's "
                    "speed is pitch x teeth / (2 pi) per rad/s, which must lie within a factor "
                    f"{TRACK_RADIUS_FACTOR} of it")
    teeth: Annotated[int, Field(ge=3, le=MAX_TEETH)] = Field(
        10, description="number of teeth: the track advances one pitch per tooth, and the segmented chain's "
                        "pins seat between them; default 10 (the M113's)")
    mass: PositiveMass = Field(description="sprocket mass, kg")
    inertia: Inertia3 = Field(
        description=f"principal moments of inertia about the sprocket's centre, hull axes, kg m^2; Iyy, about "
                    f"the axle, adds to the drive's inertia; {INERTIA_BOUNDS}")


class TorsionArm(Spec):
    """Trailing arm on a torsion bar (rotational spring-damper about the pivot's y axis)."""

    type: Literal["torsion_arm"] = Field(
        "torsion_arm", description="selects a trailing (or leading) arm on a torsion bar")
    pivot: PlanePoint = Field(
        description=f"the arm's pivot on the hull, (x, z) in the track plane, m; the arm runs from it to the "
                    f"wheel centre, a pivot ahead of the wheel making a trailing arm; {WITHIN_VEHICLE}")
    stiffness: RotStiff = Field(description="torsion-bar rate about the pivot, N m/rad")
    damping: RotDamp = Field(
        0.0, description="rotary damping about the pivot (the shock absorber referred to the arm), N m s/rad; "
                         "default 0: undamped but for the bump stops")
    preload: bounded(Torque, -MAX_FORCE, MAX_FORCE) = Field(
        0.0, description="torque at the design angle pushing the wheel down, N m; the static load then turns "
                         "the arm until preload + stiffness x lift balances it; default 0: the bar is unloaded "
                         "at the design position")
    mass: PositiveMass = Field(description="arm mass, kg, at the middle of the arm (the wheel's own is "
                                           "roadwheels[].mass)")
    inertia: Inertia3 = Field(
        (0.0, 0.0, 0.0), description=f"the arm's principal moments of inertia about its own centre, kg m^2; "
                                     f"default 0: a point mass at mid-arm; {INERTIA_BOUNDS}")
    travel: tuple[ArmAngle, ArmAngle] = Field(
        (-0.6, 0.6), description="arm angle limits (lower, upper) from the design angle, rad, + lifting the "
                                 "wheel, beyond which the bump and rebound stops act; default (-0.6, 0.6), about "
                                 "34 deg either way; bounds: lower < 0 < upper, within a half turn")

    @field_validator("travel")
    @classmethod
    def _travel(cls, v):
        return _ordered(v, "travel")


class LinearSpring(Spec):
    """Road wheel on a vertical slide with spring and damper (seed 000 model II)."""

    type: Literal["linear"] = Field(
        "linear", description="selects a vertical slide with a linear spring and damper (Kim et al., model II)")
    stiffness: Stiff = Field(description="spring rate along the slide, N/m")
    damping: Damp = Field(0.0, description="viscous damping along the slide, N s/m; default 0: undamped but "
                                           "for the bump stops")
    preload: bounded(Force, -MAX_FORCE, MAX_FORCE) = Field(
        0.0, description="force at the design position pushing the wheel down, N; default 0: the spring is "
                         "relaxed at the design position")
    mass: NonNegativeMass = Field(0.0, description="unsprung mass moving with the wheel besides its own (hub, "
                                                   "slide), kg; default 0")
    travel: tuple[SlideTravel, SlideTravel] = Field(
        (-0.15, 0.15), description=f"wheel travel limits (lower, upper) from the design position, m, + up, "
                                   f"beyond which the bump and rebound stops act; default +-0.15 m; bounds: "
                                   f"lower < 0 < upper, each within {MAX_PART_SIZE:g} m")

    @field_validator("travel")
    @classmethod
    def _travel(cls, v):
        return _ordered(v, "travel")


class Rigid(Spec):
    """Wheel fixed to the hull (stiff rail of a small robot, seed 001 Fig. 10)."""

    type: Literal["rigid"] = Field("rigid", description="selects a wheel fixed to the hull, no suspension")


Suspension = Annotated[Union[TorsionArm, LinearSpring, Rigid], Field(discriminator="type")]


class RoadWheel(Spec):
    """A road wheel on its suspension; road wheel 1 is the front one."""

    position: PlanePoint = Field(
        description=f"wheel centre in the design position, (x, z) in the track plane (hull frame), m; the "
                    f"build settles the vehicle from there to its static ride height; {WITHIN_VEHICLE}")
    radius: WheelRadius = Field(description="radius of the rim the track (or, wheeled, the ground) runs on, m")
    width: PositiveLength = Field(0.2, description="wheel width across the track, m; drawn in pictures and the "
                                                   "console, no force depends on it; default 0.2 m")
    mass: PositiveMass = Field(description="road wheel mass (both halves of a twin wheel), kg")
    inertia: Inertia3 = Field(
        description=f"principal moments of inertia about the wheel centre, hull axes, kg m^2; Iyy, the spin, "
                    f"adds to the drive's inertia at the track's speed; {INERTIA_BOUNDS}")
    suspension: Suspension = Field(
        description="how the wheel hangs from the hull, chosen by its type: torsion_arm, linear (a slide) "
                    "or rigid")


class SpringTensioner(Spec):
    """A spring (and damper) pushing the idler out against the track: preload at the design
    position, plus stiffness times how far the track pushes the idler in."""

    type: Literal["spring"] = Field("spring", description="selects a spring tension adjuster")
    stiffness: Stiff = Field(description="spring rate along the push at the idler, N/m (on an arm mount, "
                                         "along the arm's tangent at the idler)")
    preload: bounded(Force, 0, MAX_FORCE) = Field(
        description="force the spring pushes the idler with at the design position, N; with the track's "
                    "pull it sets the static track tension")
    damping: Damp = Field(0.0, description="viscous damping of the idler's motion along the push, N s/m; "
                                           "default 0: undamped")
    free_length: NonNegativeLength | None = Field(
        None, description=f"the spring's free length, m, kept for the record: no part of grouser reads it "
                          f"(the force at the design position is preload); default none; bounds: >= 0 and <= "
                          f"{MAX_PART_SIZE:g} (m)")


class ConstantForceTensioner(Spec):
    """A tension adjuster that pushes the idler with the same force wherever it is in its travel."""

    type: Literal["constant_force"] = Field("constant_force", description="selects a constant-force adjuster")
    force: bounded(Force, 0, MAX_FORCE) = Field(
        description="push on the idler, N, the same over the whole travel (an ideal gas strut or a "
                    "pressure-held cylinder)")
    damping: Damp = Field(0.0, description="viscous damping of the idler's motion along the push, N s/m; "
                                           "default 0: undamped")


class HydraulicTensioner(Spec):
    """Hydraulic tension adjuster (Kim et al., Fig. 6): a cylinder whose force set-point is an input
    (a constant, or a table of (time s, force N) held beyond its ends), the oil column a stiff spring
    about the set position, and a damping orifice. A tension controller drives ``set_point``."""

    type: Literal["hydraulic"] = Field("hydraulic", description="selects a hydraulic tension adjuster "
                                                                 "(Kim et al., Fig. 6)")
    set_point: Union[bounded(Force, 0, MAX_FORCE), list[tuple[bounded(float, 0, 1e6), bounded(float, 0, MAX_FORCE)]]] = Field(
        description=f"force the adjuster pushes the idler with, N; or a table [[t, F], ...] in s and N, "
                    f"times increasing, linear between rows and held beyond the ends; a live input "
                    f"(<side>.tensioner.setpoint) overrides it; bounds: 0 <= F <= {MAX_FORCE:g}, 0 <= t <= 1e6")
    stiffness: Stiff = Field(0.0, description="oil-column stiffness about the design position, N/m; default 0: "
                                              "the cylinder holds the set-point force wherever the idler is")
    damping: Damp = Field(0.0, description="damping of the orifice, along the push, N s/m; default 0: undamped")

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

    type: Literal["slider"] = Field("slider", description="selects an idler on a sliding carrier")
    direction: tuple[bounded(float, -1e3, 1e3), bounded(float, -1e3, 1e3)] = Field(
        (-1.0, 0.0), description="(x, z) direction in the track plane in which the tensioner pushes the idler "
                                 "(any length but zero: only its direction counts); default (-1, 0): straight "
                                 "back, for a rear idler; bounds: each component within +-1000, not both 0")
    carrier_mass: NonNegativeMass = Field(0.0, description="mass of the sliding carrier besides the idler, kg; "
                                                           "default 0")
    travel: tuple[SlideTravel, SlideTravel] = Field(
        (-0.1, 0.1), description=f"carrier travel (lower, upper) from the design position along direction, "
                                 f"+ in the push direction, m; stops act beyond it; bounds: lower < 0 < upper "
                                 f"(the design position inside it), each within {MAX_PART_SIZE:g} m; default "
                                 f"+-0.1 m")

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

    type: Literal["arm"] = Field("arm", description="selects an idler on a pivoting arm")
    pivot: PlanePoint = Field(
        description=f"the idler arm's pivot on the hull, (x, z) in the track plane, m; the arm runs from it to "
                    f"the idler centre; {WITHIN_VEHICLE}")
    mass: NonNegativeMass = Field(0.0, description="arm mass, kg, at the middle of the arm; default 0")
    inertia: Inertia3 = Field(
        (0.0, 0.0, 0.0), description=f"the arm's principal moments of inertia about its own centre, kg m^2; "
                                     f"default 0: a point mass; {INERTIA_BOUNDS}")
    travel: tuple[ArmAngle, ArmAngle] = Field(
        (-0.3, 0.3), description="arm angle limits (lower, upper) from the design angle, rad, + turning the "
                                 "idler the way the tensioner pushes; stops act beyond them; default +-0.3 rad "
                                 "(17 deg); bounds: lower < 0 "
                                 "< upper, within a half turn")

    @field_validator("travel")
    @classmethod
    def _travel(cls, v):
        return _ordered(v, "travel")


IdlerMount = Annotated[Union[SliderMount, ArmMount], Field(discriminator="type")]


class Idler(Spec):
    """The idler wheel, carried on a slider or an arm and pushed against the track by the tension
    adjuster."""

    position: PlanePoint = Field(
        description=f"idler centre in the design position, (x, z) in the track plane (hull frame), m; the "
                    f"massless and wheeled models hold it there; {WITHIN_VEHICLE}")
    radius: WheelRadius = Field(description="radius of the rim the track wraps, m")
    width: PositiveLength = Field(0.2, description="idler width across the track, m; drawn in pictures and the "
                                                   "console, no force depends on it; default 0.2 m")
    mass: PositiveMass = Field(description="idler wheel mass, kg (its carrier or arm adds the mount's)")
    inertia: Inertia3 = Field(
        description=f"principal moments of inertia about the idler centre, hull axes, kg m^2; Iyy, the spin, "
                    f"adds to the drive's inertia; {INERTIA_BOUNDS}")
    mount: IdlerMount = Field(
        SliderMount(), description="how the idler is carried, chosen by its type: slider (default: a carrier "
                                   "pushed straight back) or arm")
    tensioner: Tensioner = Field(
        description="the tension adjuster pushing the idler out against the track, chosen by its type: "
                    "spring, constant_force or hydraulic; it moves the idler in the segmented model and sets "
                    "the massless model's default pre-tension")


class SupportRoller(Spec):
    """A roller on the hull carrying the track's top run."""

    position: PlanePoint = Field(
        description=f"roller centre, (x, z) in the track plane (hull frame), m, fixed to the hull; "
                    f"{WITHIN_VEHICLE}")
    radius: WheelRadius = Field(description="radius the top run of the track rests on, m")
    mass: NonNegativeMass = Field(0.0, description="roller mass, kg, carried by the hull; default 0")


class MasslessContact(Spec):
    """Parameters of the massless track-terrain force law (RobSim, eqs. 1-3)."""

    stiffness: bounded(Pressure, gt=0, hi=1e12) = Field(
        description="kappa in F = kappa*S (S the area by which a wheel's circle penetrates the ground in its "
                    "track plane, RobSim eq. 1), Pa, for the whole track (split among its planes); the "
                    "library's 1e7 Pa sinks an M113 wheel about 1 cm under its static load")
    damping: bounded(float, 0, 1e4) = Field(
        0.5, description="Hunt-Crossley damping, s/m: F = kappa*S*(1 + damping*penetration rate); default 0.5 s/m")
    planes: Annotated[int, Field(ge=1, le=8)] = Field(
        2, description="track planes per track, spread evenly across its width (1: the centre; 2, the default: "
                       "inner and outer edge, RobSim Fig. 11); the wheeled model always uses "
                       "1")
    friction: Friction = Field(0.8, description="track-ground friction coefficient of the massless and wheeled "
                                                "models on rigid ground, unless terrain.friction is set; default "
                                                "0.8 (rubber or steel on dry ground)")
    stiction_displacement: bounded(Length, gt=0, hi=1.0) = Field(
        0.01, description="tangential displacement at which the friction anchor under a wheel slides (the "
                          "regularised static friction), m; default 1 cm")
    rolling_resistance: bounded(float, 0, 1) = Field(
        0.03, description="internal track resistance as a fraction of the normal load the track carries, "
                          "acting as a torque against the sprocket at the track's radius (massless and wheeled "
                          "models; the chain's losses are its own); default 0.03")
    pretension: bounded(float, 0, MAX_FORCE) | None = Field(
        None, description=f"static track tension, N, whose pull T (d_out - d_in) on each wheel the belt "
                          f"wraps loads the running gear, on the design belt. Left out: the tension the "
                          f"segmented chain settles at parked with the same tensioner, chain and suspensions "
                          f"(closed form, docs/tension.md), pulling on that static geometry; 0: none "
                          f"(RobSim's track); the wheeled model has none; bounds: >= 0 and <= {MAX_FORCE:g} (N)")
    sample_spacing: bounded(Length, 1e-4, 1.0) | None = Field(
        None, description="spacing of the terrain samples along a track plane, m (the massless model looks "
                          "for irregularities between the wheels at these points); default half the shoe "
                          "pitch, at most half the smallest wheel radius; bounds: >= 0.0001 and <= 1 (m)")


_Coef = bounded(float, 0, MAX_STIFFNESS)
Triple = tuple[_Coef, _Coef, _Coef]


class SegmentedTrack(Spec):
    """Parameters of the segmented track (every shoe a rigid body). Shoe frame: x along the chain
    (from the shoe's rear pin to its front one in the sense the track runs), y the pin axis, z the
    outward normal. Anything left out is derived by the build from the vehicle's loads (a bushing
    that stretches 1 mm at 10 % of the vehicle's weight, contacts that sink 1 mm at twice the static
    load) and reported by ``grouser show``."""

    connection: Literal["bushing", "pin"] = Field(
        "bushing", description="how neighbouring shoes are joined: bushing (default), compliant in every "
                               "direction (Madsen et al. 2010, eq. 5.3); pin, free rotation about the pin "
                               "axis with optional pin_friction")
    bushing_stiffness: Triple | None = Field(
        None, description=f"translational stiffness (x, y, z) of the bushing between two shoes, shoe frame, N/m "
                          f"(Madsen et al. 2010, eq. 5.3; the farming vehicle paper, Table 1, for a rubber "
                          f"track); default: derived, each a stretch of 1 mm under a design tension of 10 % of "
                          f"the vehicle's weight; bounds: each >= 0 and <= {MAX_STIFFNESS:g}")
    bushing_damping: Triple | None = Field(
        None, description=f"translational damping (x, y, z) of the bushing, shoe frame, N s/m; default: 0.1 of "
                          f"critical for a shoe's mass on each stiffness; bounds: each >= 0 and <= "
                          f"{MAX_STIFFNESS:g}")
    rotational_stiffness: Triple | None = Field(
        None, description=f"rotational stiffness of the bushing about (x, y, z), shoe frame, N m/rad; y is the "
                          f"pin axis (a rubber band's bending stiffness). Default: twist and yaw (x, z) as the "
                          f"lateral bushing stiffness at a quarter of the track width, about the pin the design "
                          f"tension times the pitch (0 for a pin); bounds: each >= 0 and <= {MAX_STIFFNESS:g}")
    rotational_damping: Triple | None = Field(
        None, description=f"rotational damping of the bushing about (x, y, z), shoe frame, N m s/rad; default: "
                          f"0.1 of critical for the shoe's inertia on each stiffness; bounds: each >= 0 and <= "
                          f"{MAX_STIFFNESS:g}")
    zero_torque_angle: ArmAngle = Field(
        0.0, description="relative rotation of two shoes about the pin axis at which the bushing carries no "
                         "torque, rad; default 0: shoes in line (a flat band is relaxed)")
    pin_friction: bounded(Torque, 0, MAX_FORCE) = Field(
        0.0, description="Coulomb friction torque of a pin joint (connection: pin), N m; default 0: frictionless")
    contact_stiffness: bounded(Stiffness, gt=0, hi=MAX_STIFFNESS) | None = Field(
        None, description=f"penalty stiffness of a shoe against the road wheels, idler, rollers and sprocket "
                          f"teeth, N/m (Madsen et al. 2010, eq. 5.1); default: derived, a road wheel sinking "
                          f"2 mm into two shoes at twice its static load; bounds: > 0 and <= {MAX_STIFFNESS:g} (N/m)")
    contact_damping: Damp | None = Field(
        None, description=f"largest damping of those contacts, reached at full_damping_depth, N s/m (Madsen et "
                          f"al. 2010, eq. 5.1); default: 0.2 of critical for a shoe's mass on contact_stiffness; "
                          f"bounds: >= 0 and <= {MAX_DAMPING:g} (N s/m)")
    ground_stiffness: bounded(Stiffness, gt=0, hi=MAX_STIFFNESS) | None = Field(
        None, description=f"penalty stiffness of a shoe against rigid ground, N/m for the whole shoe (shared by "
                          f"its ground_points); default: derived, 1 mm of penetration under twice a road wheel's "
                          f"static load on two shoes; bounds: > 0 and <= {MAX_STIFFNESS:g} (N/m)")
    ground_damping: Damp | None = Field(
        None, description=f"largest damping of a shoe's ground contact, N s/m for the whole shoe; default: 0.2 "
                          f"of critical for a shoe's mass on ground_stiffness; bounds: >= 0 and <= "
                          f"{MAX_DAMPING:g} (N s/m)")
    full_damping_depth: bounded(Length, gt=0, hi=1.0) = Field(
        2e-4, description="penetration at which the contact damping is fully on, m (Madsen et al. 2010, "
                          "eq. 5.1 d_max); default 0.2 mm, well inside the derived contacts' static 0.5 mm, "
                          "so that a loaded contact is fully damped")
    friction: Friction = Field(0.8, description="shoe-ground friction coefficient of the segmented model on "
                                                "rigid ground, unless terrain.friction is set; default 0.8")
    stiction_displacement: bounded(Length, gt=0, hi=1.0) = Field(
        0.001, description="tangential displacement at which a shoe's ground contact slides under "
                           "its average share of the weight, m; default 1 mm (a rubber pad's shear; each "
                           "lift-off lets the pad spring back, so the track creeps by about this much a cycle)")
    grouser_height: NonNegativeLength = Field(
        0.0, description="height of the grousers below the shoe plate, m: the ground contact points sit at "
                         "their tips; default 0: a flat shoe")
    ground_points: tuple[Annotated[int, Field(ge=1, le=4)], Annotated[int, Field(ge=1, le=4)]] = Field(
        (2, 2), description="ground contact points per shoe, (along, across) the shoe, evenly spread (one "
                            "across in planar runs); default (2, 2): four points, two along and two across; "
                            "bounds: each >= 1 and <= 4")
    guide: Literal["tooth", "horns"] = Field(
        "tooth", description="tooth (default): a centre guide tooth, the wheels running either side of it; "
                             "horns: guide horns at the shoe's edges")
    guide_clearance: NonNegativeLength = Field(
        0.01, description="lateral play of a wheel on the guide before it meets it, m; default 1 cm")
    guide_height: PositiveLength | None = Field(
        None, description=f"how far the guide stands above the inner face: a wheel lifted less than "
                          f"this off a shoe is still held sideways, m; default 0.4 of the pitch; bounds: > 0 and "
                          f"<= {MAX_PART_SIZE:g} (m)")
    pin_radius: PositiveLength | None = Field(
        None, description=f"radius of the shoe's pin where the sprocket teeth meet it, m; default 0.15 of the "
                          f"pitch; bounds: > 0 and <= {MAX_PART_SIZE:g} (m)")
    tooth_clearance: NonNegativeLength = Field(
        0.008, description="backlash between a seated pin and each tooth flank, m; default 8 mm")


class Track(Spec):
    """The track of one side: its shoes, and the parameters of the massless and segmented models."""

    width: PositiveLength = Field(
        description="shoe width across the track, m: Bekker's plate width b on soft soil, the span of the "
                    "massless track planes and of a shoe's ground points")
    thickness: PositiveLength = Field(
        description="shoe height from the inner face the wheels run on to the ground face (grousers "
                    "excluded), m")
    pitch: PositiveLength = Field(
        description="pin-to-pin length of one shoe, m; with sprocket.teeth it sets the track's speed, "
                    "pitch x teeth / (2 pi) per rad/s of the sprocket")
    shoes: Annotated[int, Field(ge=3, le=MAX_SHOES)] = Field(
        description=f"number of shoes in the loop; shoes x pitch must match the belt round the wheels within a "
                    f"factor {MAX_STRETCH} (the M113 has 63)")
    shoe_mass: PositiveMass = Field(
        description="mass of one shoe with its pins and pads, kg; the massless and wheeled models add the "
                    "whole track's to the hull and to the drive's inertia")
    shoe_inertia: Inertia3 = Field(
        (0.0, 0.0, 0.0), description=f"one shoe's principal moments of inertia about its centre, shoe frame "
                                     f"(x along the chain, y the pin axis), kg m^2; default 0: those of a "
                                     f"uniform plate of pitch x width x thickness; {INERTIA_BOUNDS}")
    massless: MasslessContact = Field(
        description="parameters of the massless track model (RobSim), which the wheeled model also reads")
    segmented: SegmentedTrack = Field(
        SegmentedTrack(), description="parameters of the segmented track (every shoe a body); default: each "
                                      "field's own default, the stiffnesses and dampings derived from the "
                                      "vehicle's loads")


class TrackAssembly(Spec):
    """One side: a track plane and everything that runs in it."""

    y: Length = Field(description="lateral position of the track's centre plane in the hull frame, m "
                                  "(+ to the left); left.y must be greater than right.y")
    sprocket: Sprocket = Field(description="the drive sprocket of this side")
    idler: Idler = Field(description="the idler of this side, with its mount and tension adjuster")
    roadwheels: Annotated[list[RoadWheel], Field(min_length=1)] = Field(
        description="the road wheels with their suspensions, listed front to back (road wheel 1, the front "
                    "one, first; x decreasing); at least one")
    support_rollers: list[SupportRoller] = Field(
        [], description="rollers under the top run of the track, in any order; the segmented chain rests on "
                        "them, the other models carry their mass in the hull; default none")
    track: Track = Field(description="the track of this side: its shoes and the parameters of each track model")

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
    """The two sides; ``right: mirror`` copies the left one with y negated."""

    left: TrackAssembly = Field(description="the left running gear and track (y > 0)")
    right: TrackAssembly = Field(
        description="the right running gear and track (y < 0); `mirror` copies left with y negated")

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
    """A vehicle file: the hull and the two sides' running gear and tracks (ISO 8855 axes, metres from
    the hull reference point; see the module docstring)."""

    name: str = Field("vehicle", description="the vehicle's name, recorded in results and benchmarks; "
                                             "library files use their file's stem; default \"vehicle\"")
    description: str = Field("", description="one line saying what the vehicle is, shown by grouser list; "
                                             "default empty")
    source: str = Field("", description="where the numbers come from (papers, data sheets, grouser's own "
                                        "choices), for the record; default empty")
    hull: Hull = Field(description="the hull: the sprung mass and its inertia")
    tracks: Tracks = Field(description="the two sides' running gear and tracks, in their track planes")
