"""Driver inputs: per-side sprocket speed or torque as time profiles, or a vehicle-speed controller.

A profile is a constant, a constant reached by a linear ramp (``ramp`` seconds from 0), or a table
of (time, value) points interpolated linearly and held after the last point.
Positive sprocket speed drives the vehicle forward.
"""
from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import Field, field_validator, model_validator

from .base import Spec, bounded
from .units import AngularSpeed, Speed, Time, Torque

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


class SpeedControl(Spec):
    """Holds a target forward speed (seed 000 drives at a constant 15 km/h) with a PI law on the
    sprocket speed; ``yaw_rate`` adds a left/right speed difference for steering."""

    type: Literal["speed"] = Field("speed", description="selects a forward-speed controller")
    target: TargetSpeed | Table = Field(
        description=f"forward speed to hold, m/s (\"15 km/h\"), + forward; a constant or a "
                    f"{{table: [[t, v], ...]}}; bounds: within +-{MAX_SPEED:g} m/s")
    ramp: Ramp = Field(0.0, description="time over which a constant target rises linearly from 0, s (tables are "
                                        "used as written); default 0: the target from the start")
    yaw_rate: bounded(AngularSpeed, -10.0, 10.0) = Field(
        0.0, description="yaw rate asked for, rad/s, + turning left: it sets the track speeds apart by yaw_rate "
                         "times each track's y (no feedback on the yaw); default 0: straight ahead")
    gain: bounded(float, 0, 1e4) = Field(
        2.0, description="proportional gain: m/s of track speed added per m/s of speed error, dimensionless "
                         "(the track is commanded target + gain x error + integral_gain x its integral); "
                         "default 2")
    integral_gain: bounded(float, 0, 1e4) = Field(
        1.0, description="integral gain: m/s of track speed per metre of integrated speed error, 1/s (the "
                         "integral is held within +-5 m); default 1 1/s")
    check_table_bounds = field_validator("target")(_table_within(-MAX_SPEED, MAX_SPEED))


class NoDriver(Spec):
    """Sprockets held still (parked, brakes on)."""

    type: Literal["none"] = Field("none", description="selects no driver: sprockets held still (the default)")


Driver = Annotated[Union[SprocketSpeed, SprocketTorque, SpeedControl, NoDriver], Field(discriminator="type")]
