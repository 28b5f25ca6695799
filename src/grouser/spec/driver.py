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
    table: Annotated[list[tuple[bounded(float, 0, MAX_TIME), bounded(float, -1e12, 1e12)]],
                     Field(min_length=1)] = Field(
        description=f"(time s, value SI) points; linear between, held after the last; bounds: "
                    f"0 <= time <= {MAX_TIME:g}, each value within its input's bounds")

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
    type: Literal["sprocket_speed"] = "sprocket_speed"
    left: SprocketOmega | Table
    right: SprocketOmega | Table
    ramp: Ramp = 0.0
    check_table_bounds = field_validator("left", "right")(_table_within(-MAX_SPROCKET_SPEED, MAX_SPROCKET_SPEED))


class SprocketTorque(Spec):
    type: Literal["sprocket_torque"] = "sprocket_torque"
    left: SprocketTau | Table
    right: SprocketTau | Table
    ramp: Ramp = 0.0
    check_table_bounds = field_validator("left", "right")(_table_within(-MAX_SPROCKET_TORQUE, MAX_SPROCKET_TORQUE))


class SpeedControl(Spec):
    """Holds a target forward speed (seed 000 drives at a constant 15 km/h) with a PI law on the
    sprocket speed; ``yaw_rate`` adds a left/right speed difference for steering."""

    type: Literal["speed"] = "speed"
    target: TargetSpeed | Table
    ramp: Ramp = 0.0
    yaw_rate: bounded(AngularSpeed, -10.0, 10.0) = 0.0
    gain: bounded(float, 0, 1e4) = Field(2.0, description="proportional gain, 1/s per m/s error")
    integral_gain: bounded(float, 0, 1e4) = Field(1.0, description="integral gain, 1/s^2")
    check_table_bounds = field_validator("target")(_table_within(-MAX_SPEED, MAX_SPEED))


class NoDriver(Spec):
    """Sprockets held still (parked, brakes on)."""

    type: Literal["none"] = "none"


Driver = Annotated[Union[SprocketSpeed, SprocketTorque, SpeedControl, NoDriver], Field(discriminator="type")]
