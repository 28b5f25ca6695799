"""Driver inputs: per-side sprocket speed or torque as time profiles, a vehicle-speed controller
(optionally holding a heading), or a path follower (pure pursuit on a polyline).

A profile is a constant, a constant reached by a linear ramp (``ramp`` seconds from 0), or a table
of (time, value) points interpolated linearly and held after the last point.
Positive sprocket speed drives the vehicle forward.
"""
from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import Field, field_validator, model_validator

from .base import MAX_WORLD, At, Spec, bounded
from .units import Angle, AngularSpeed, Length, Speed, Time, Torque

#: Sanity bounds of driver inputs: a tank's sprocket turns at ~50 rad/s and takes ~1e5 N m.
MAX_SPROCKET_SPEED = 1000.0
MAX_SPROCKET_TORQUE = 1e7
MAX_SPEED = 100.0
MAX_TIME = 1e6
SprocketOmega = bounded(AngularSpeed, -MAX_SPROCKET_SPEED, MAX_SPROCKET_SPEED)
SprocketTau = bounded(Torque, -MAX_SPROCKET_TORQUE, MAX_SPROCKET_TORQUE)
TargetSpeed = bounded(Speed, -MAX_SPEED, MAX_SPEED)
Ramp = bounded(Time, 0, MAX_TIME)


class Table(Spec):
    """A time profile for any driver input, written ``{table: [[t, v], ...]}``."""

    table: Annotated[list[tuple[bounded(float, 0, MAX_TIME), bounded(float, -1e12, 1e12)]],
                     Field(min_length=1)] = Field(
        description=f"rows [t, v]: the run's time t in s, not decreasing (a repeated t is a jump), and the "
                    f"value in its input's SI unit (rad/s, N m or m/s); linear between rows, held beyond the "
                    f"first and last; bounds: 0 <= t <= {MAX_TIME:g}, each value within its input's bounds")

    @model_validator(mode="after")
    def _increasing(self):
        ts = [t for t, _ in self.table]
        if any(b < a for a, b in zip(ts, ts[1:])):
            raise ValueError(f"table times must not decrease; got {ts}")
        return self

    def within(self, lo: float, hi: float):
        """Raise ValueError unless every value lies in [lo, hi] (the input's own bounds)."""
        bad = [v for _, v in self.table if not lo <= v <= hi]
        if bad:
            raise ValueError(f"table values must lie in [{lo:g}, {hi:g}]; got {bad[0]:g}")
        return self


def _table_within(lo, hi):
    def check(v):
        return v.within(lo, hi) if isinstance(v, Table) else v
    return check


def profile_points(value, ramp: float) -> list[tuple[float, float]]:
    """(t, v) points for a constant or ramped value, or a table."""
    if isinstance(value, Table):
        return [tuple(p) for p in value.table]
    if ramp > 0:
        return [(0.0, 0.0), (ramp, float(value))]
    return [(0.0, float(value))]


class SprocketSpeed(Spec):
    """Each sprocket turned at a prescribed speed, whatever torque that takes."""

    type: Literal["sprocket_speed"] = Field("sprocket_speed", description="selects prescribed sprocket speeds")
    left: SprocketOmega | Table = Field(
        description=f"left sprocket speed, rad/s (\"270 deg/s\"), + driving forward; a constant or a "
                    f"{{table: [[t, v], ...]}}; the track runs at it times pitch x teeth / (2 pi); bounds: "
                    f"within +-{MAX_SPROCKET_SPEED:g} rad/s")
    right: SprocketOmega | Table = Field(
        description=f"right sprocket speed, rad/s, + driving forward; a constant or a table; opposite signs "
                    f"left and right turn the vehicle on the spot (a pivot turn); bounds: within "
                    f"+-{MAX_SPROCKET_SPEED:g} rad/s")
    ramp: Ramp = Field(0.0, description="time over which constant speeds rise linearly from 0, s (tables are "
                                        "used as written); default 0: at full speed from the start")
    check_table_bounds = field_validator("left", "right")(_table_within(-MAX_SPROCKET_SPEED, MAX_SPROCKET_SPEED))


class SprocketTorque(Spec):
    """Each sprocket driven by a prescribed torque; its speed follows from the track's resistance."""

    type: Literal["sprocket_torque"] = Field("sprocket_torque", description="selects prescribed sprocket torques")
    left: SprocketTau | Table = Field(
        description=f"torque on the left sprocket, N m (\"2 kN*m\"), + driving forward; a constant or a "
                    f"{{table: [[t, v], ...]}}; bounds: within +-{MAX_SPROCKET_TORQUE:g} N m")
    right: SprocketTau | Table = Field(
        description=f"torque on the right sprocket, N m, + driving forward; a constant or a table; bounds: "
                    f"within +-{MAX_SPROCKET_TORQUE:g} N m")
    ramp: Ramp = Field(0.0, description="time over which constant torques rise linearly from 0, s (tables are "
                                        "used as written); default 0: full torque from the start")
    check_table_bounds = field_validator("left", "right")(_table_within(-MAX_SPROCKET_TORQUE, MAX_SPROCKET_TORQUE))


#: The forward-speed PI law's gains (sim/drive.py), the same for the speed driver and the path
#: follower, which holds its speed the same way.
SpeedGain = Annotated[bounded(float, 0, 1e4), Field(
    description="proportional gain: m/s of track speed added per m/s of speed error, dimensionless (the "
                "track is commanded target + gain x error + integral_gain x its integral); default 2")]
SpeedIntegralGain = Annotated[bounded(float, 0, 1e4), Field(
    description="integral gain: m/s of track speed per metre of integrated speed error, 1/s (the integral "
                "is held within +-5 m); default 1 1/s")]


class HeadingHold(Spec):
    """A PI law on the heading error that splits the sprocket speeds (sim/drive.py
    heading_yaw_rate): the yaw rate asked for is the driver's ``yaw_rate`` plus ``gain`` times
    the error plus ``integral_gain`` times its integral, the held heading turning at the
    driver's (or a live) ``yaw_rate``. The integral takes out a steady yaw moment (a staggered
    running gear, a side slope); the defaults put the closed loop's poles at -0.29 and -1.71 1/s
    (overdamped, settling in some 10 s)."""

    heading: bounded(Angle, -100.0, 100.0) | None = Field(
        None, description="heading to hold at t = 0, rad (x forward, counter-clockwise); bounds: within "
                          "+-100 rad; default none: the initial yaw")
    gain: bounded(float, 0, 100.0) = Field(
        2.0, description="yaw rate asked per radian of heading error, 1/s; default 2 (with the default "
                         "integral gain an overdamped loop settling in some 10 s)")
    integral_gain: bounded(float, 0, 100.0) = Field(
        0.5, description="yaw rate asked per radian-second of the error's integral, 1/s^2; default 0.5, "
                         "which takes out a steady yaw moment (a staggered running gear, a side slope)")


class SpeedControl(Spec):
    """Holds a target forward speed (seed 000 drives at a constant 15 km/h) with a PI law on the
    sprocket speed; ``yaw_rate`` adds a left/right speed difference for steering; ``heading_hold``
    closes a loop on the heading so equal commands keep it (a staggered running gear, a rough
    road or a side slope turn the vehicle otherwise)."""

    type: Literal["speed"] = Field("speed", description="selects a forward-speed controller")
    target: TargetSpeed | Table = Field(
        description=f"forward speed to hold, m/s (\"15 km/h\"), + forward; a constant or a "
                    f"{{table: [[t, v], ...]}}; bounds: within +-{MAX_SPEED:g} m/s")
    ramp: Ramp = Field(0.0, description="time over which a constant target rises linearly from 0, s (tables are "
                                        "used as written); default 0: the target from the start")
    yaw_rate: bounded(AngularSpeed, -10.0, 10.0) = Field(
        0.0, description="yaw rate asked for, rad/s, + turning left: it sets the track speeds apart by yaw_rate "
                         "times each track's y (no feedback on the yaw); default 0: straight ahead")
    gain: SpeedGain = 2.0
    integral_gain: SpeedIntegralGain = 1.0
    heading_hold: HeadingHold | None = Field(
        None, description="hold the heading: a PI on the heading error that splits the sprocket speeds, the "
                          "held heading turning at yaw_rate; {} holds the initial heading with the default "
                          "gains; default none: no feedback on the heading")
    check_table_bounds = field_validator("target")(_table_within(-MAX_SPEED, MAX_SPEED))


#: Most points in a path (the follower searches a window of them each step).
MAX_PATH_POINTS = 100000


class PathFollow(Spec):
    """Follows a polyline of (x, y) points on the ground by pure pursuit: the goal is the point
    ``look_ahead`` metres along the path past the point nearest the vehicle's centre of mass,
    and the vehicle is steered on the circle through the goal tangent to its heading (curvature
    2 y_goal / d^2 in the vehicle's frame, d the distance to the goal), the yaw rate asked for
    being the forward speed times that curvature. The speed is held as the ``speed`` driver holds
    it. Past the last point of an open path the follower aims along its last segment."""

    type: Literal["path"] = Field("path", description="selects the path follower (pure pursuit)")
    path: Annotated[list[tuple[bounded(Length, -MAX_WORLD, MAX_WORLD), bounded(Length, -MAX_WORLD, MAX_WORLD)]],
                    Field(min_length=2, max_length=MAX_PATH_POINTS)] = Field(
        description=f"(x, y) points on the ground, world, m, in the order driven; 2 to {MAX_PATH_POINTS} "
                    f"points, no two in a row equal; bounds: each coordinate within +-{MAX_WORLD:g} m")
    closed: bool = Field(False, description="the path is a loop, its last point joined to its first; default "
                                            "false: an open path, followed along its last segment past its end")
    speed: TargetSpeed | Table = Field(
        description=f"forward speed to hold along the path, m/s (\"15 km/h\"), + forward; a constant or a "
                    f"{{table: [[t, v], ...]}}; bounds: within +-{MAX_SPEED:g} m/s")
    ramp: Ramp = Field(0.0, description="time over which a constant speed rises linearly from 0, s (tables are "
                                        "used as written); default 0: the speed from the start")
    look_ahead: bounded(Length, 0.1, 1e3) = Field(
        5.0, description="distance along the path to the goal point, m (about the vehicle's length or "
                         "the distance covered in 1 s, whichever is longer, follows a road well); default 5 m")
    gain: SpeedGain = 2.0
    integral_gain: SpeedIntegralGain = 1.0
    check_table_bounds = field_validator("speed")(_table_within(-MAX_SPEED, MAX_SPEED))

    @model_validator(mode="after")
    def _segments(self):
        pts = self.path + ([self.path[0]] if self.closed else [])
        for i, (a, b) in enumerate(zip(pts, pts[1:])):
            if a == b:
                j = (i + 1) % len(self.path)
                raise At(f"path[{j}]", f"path points {i} and {j} are both {list(a)}: a segment needs two "
                                       f"distinct points")
        return self


class NoDriver(Spec):
    """Sprockets held still (parked, brakes on)."""

    type: Literal["none"] = Field("none", description="selects no driver: sprockets held still (the default)")


Driver = Annotated[Union[SprocketSpeed, SprocketTorque, SpeedControl, PathFollow, NoDriver],
                   Field(discriminator="type")]
