"""A scenario: vehicle, terrain, driver, track model and run settings (DESIGN.md "Public contract")."""
from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_validator

from .base import Spec
from .driver import Driver, NoDriver
from .terrain import Plane, Terrain
from .units import Angle, Length, Speed, Time
from .vehicle import Vehicle

TRACK_MODELS = ("wheeled", "massless", "segmented")


class Initial(Spec):
    position: tuple[Length, Length] = Field((0.0, 0.0), description="hull reference (x, y) on the ground, m")
    yaw: Angle = 0.0
    speed: Speed = Field(0.0, description="initial forward speed, m/s (tracks rolling with it)")
    settle: bool = Field(True, description="start from static equilibrium; false drops from drop_height")
    drop_height: Annotated[Length, Field(ge=0)] = Field(0.0, description="clearance under the wheels at t=0 when settle is false, m")


class Scenario(Spec):
    name: str = "scenario"
    description: str = ""
    vehicle: Vehicle
    track_model: Literal["wheeled", "massless", "segmented"] = "massless"
    terrain: Terrain = Plane()
    driver: Driver = NoDriver()
    duration: Annotated[Time, Field(gt=0)] = 10.0
    step: Literal["auto"] | Annotated[Time, Field(gt=0)] = Field(
        "auto", description="integration step, s, or auto: the largest step that divides output_step "
                            "into whole steps and is at most 0.9 of the build's stable step for the "
                            "chosen track model (the run prints which step it took and what limits it)")
    output_step: Annotated[Time, Field(gt=0)] = 0.01
    initial: Initial = Initial()
    planar: bool = Field(False, description="restrict to the x-z plane (seed 000 half-vehicle)")
    gravity: float = 9.81

    @field_validator("step")
    @classmethod
    def _step_within_duration(cls, v, info):
        duration = info.data.get("duration")
        if v != "auto" and duration is not None and v > duration:
            raise ValueError(f"step ({v} s) is longer than duration ({duration} s)")
        return v

    @field_validator("output_step")
    @classmethod
    def _output_not_finer_than_step(cls, v, info):
        step = info.data.get("step")
        if step is not None and step != "auto" and v < step:
            raise ValueError(f"output_step ({v} s) must not be smaller than step ({step} s)")
        return v
