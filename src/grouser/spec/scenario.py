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

#: The live inputs grouser.Simulation.step takes (sim/simulation.py), name -> SI unit.
INPUT_UNITS = {
    "left.sprocket.speed": "rad/s", "right.sprocket.speed": "rad/s",
    "left.sprocket.torque": "N m", "right.sprocket.torque": "N m",
    "speed": "m/s", "yaw_rate": "rad/s",
    "left.tensioner.setpoint": "N", "right.tensioner.setpoint": "N",
}


class IO(Spec):
    """What an outside program exchanges with the running model (``grouser realtime --udp``, the
    FMU): the inputs it sends and the output channels it gets, by name and in packet order
    (hil/udp.py). Output names are checked against the scenario's channels when it is built."""

    inputs: list[str] = Field(default_factory=list, description="live inputs, in packet order")
    outputs: list[str] = Field(default_factory=list, description="output channels, in packet order")

    @field_validator("inputs")
    @classmethod
    def _known_inputs(cls, v):
        for name in v:
            if name not in INPUT_UNITS:
                raise ValueError(f"unknown input {name!r}; inputs are {', '.join(INPUT_UNITS)}")
        return _unique(v)

    @field_validator("outputs")
    @classmethod
    def _named_outputs(cls, v):
        for name in v:
            if not name or name != name.strip():
                raise ValueError(f"an output channel name, not {name!r}")
        return _unique(v)


def _unique(names):
    seen = set()
    for name in names:
        if name in seen:
            raise ValueError(f"{name!r} is named twice")
        seen.add(name)
    return names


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
    step: Annotated[Time, Field(gt=0)] = 0.002
    output_step: Annotated[Time, Field(gt=0)] = 0.01
    initial: Initial = Initial()
    planar: bool = Field(False, description="restrict to the x-z plane (seed 000 half-vehicle)")
    gravity: float = 9.81
    io: IO = IO()

    @field_validator("step")
    @classmethod
    def _step_within_duration(cls, v, info):
        duration = info.data.get("duration")
        if duration is not None and v > duration:
            raise ValueError(f"step ({v} s) is longer than duration ({duration} s)")
        return v

    @field_validator("output_step")
    @classmethod
    def _output_not_finer_than_step(cls, v, info):
        step = info.data.get("step")
        if step is not None and v < step:
            raise ValueError(f"output_step ({v} s) must not be smaller than step ({step} s)")
        return v
