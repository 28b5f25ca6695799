"""Driver inputs: per-side sprocket speed or torque as time profiles, or a vehicle-speed controller.

A profile is a constant, a constant reached by a linear ramp (``ramp`` seconds from 0), or a table
of (time, value) points interpolated linearly and held after the last point.
Positive sprocket speed drives the vehicle forward.
"""
from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import Field, model_validator

from .base import Spec
from .units import AngularSpeed, Speed, Time, Torque


class Table(Spec):
    table: Annotated[list[tuple[float, float]], Field(min_length=1)] = Field(
        description="(time s, value SI) points; linear between, held after the last")

    @model_validator(mode="after")
    def _increasing(self):
        ts = [t for t, _ in self.table]
        if any(b < a for a, b in zip(ts, ts[1:])):
            raise ValueError(f"table times must not decrease; got {ts}")
        return self


def profile_points(value, ramp: float) -> list[tuple[float, float]]:
    """(t, v) points for a constant or ramped value, or a table."""
    if isinstance(value, Table):
        return [tuple(p) for p in value.table]
    if ramp > 0:
        return [(0.0, 0.0), (ramp, float(value))]
    return [(0.0, float(value))]


class SprocketSpeed(Spec):
    type: Literal["sprocket_speed"] = "sprocket_speed"
    left: AngularSpeed | Table
    right: AngularSpeed | Table
    ramp: Annotated[Time, Field(ge=0)] = 0.0


class SprocketTorque(Spec):
    type: Literal["sprocket_torque"] = "sprocket_torque"
    left: Torque | Table
    right: Torque | Table
    ramp: Annotated[Time, Field(ge=0)] = 0.0


class SpeedControl(Spec):
    """Holds a target forward speed (seed 000 drives at a constant 15 km/h) with a PI law on the
    sprocket speed; ``yaw_rate`` adds a left/right speed difference for steering."""

    type: Literal["speed"] = "speed"
    target: Speed | Table
    ramp: Annotated[Time, Field(ge=0)] = 0.0
    yaw_rate: AngularSpeed = 0.0
    gain: Annotated[float, Field(ge=0)] = Field(2.0, description="proportional gain, 1/s per m/s error")
    integral_gain: Annotated[float, Field(ge=0)] = Field(1.0, description="integral gain, 1/s^2")


class NoDriver(Spec):
    """Sprockets held still (parked, brakes on)."""

    type: Literal["none"] = "none"


Driver = Annotated[Union[SprocketSpeed, SprocketTorque, SpeedControl, NoDriver], Field(discriminator="type")]
