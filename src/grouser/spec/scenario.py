"""A scenario: vehicle, terrain, driver, track model and run settings (DESIGN.md "Public contract")."""
from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator

from . import budget
from .base import MAX_WORLD, At, Spec, bounded
from .driver import Driver, NoDriver
from .terrain import Plane, Terrain
from .units import Angle, Length, Speed, Time
from .vehicle import Vehicle

TRACK_MODELS = ("wheeled", "massless", "segmented")
#: Fastest speed a scenario may ask for, m/s (360 km/h: no tracked vehicle comes near).
MAX_SPEED = 100.0
#: Recorded values per sample, upper estimate: hull channels, and per body its pose (7) and its
#: channels (sim/recorder.py records about 10 a wheel).
_VALUES_FIXED, _VALUES_PER_BODY = 40, 27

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
    position: tuple[bounded(Length, -MAX_WORLD, MAX_WORLD), bounded(Length, -MAX_WORLD, MAX_WORLD)] = Field(
        (0.0, 0.0), description=f"hull reference (x, y) on the ground, m; bounds: within {MAX_WORLD:g} m of the origin")
    yaw: bounded(Angle, -100.0, 100.0) = 0.0
    # Wider than MAX_SPEED on purpose: a start past the kernels' own velocity sanity bound (1e3
    # m/s) is how tests/sim/test_divergence.py makes the first step diverge; the bound here only
    # keeps the number finite and the arithmetic in range.
    speed: bounded(Speed, -1e4, 1e4) = Field(
        0.0, description="initial forward speed, m/s (tracks rolling with it)")
    settle: bool = Field(True, description="start from static equilibrium; false drops from drop_height")
    drop_height: bounded(Length, 0, 100.0) = Field(
        0.0, description="clearance under the wheels at t=0 when settle is false, m")


class Scenario(Spec):
    name: str = "scenario"
    description: str = ""
    vehicle: Vehicle
    track_model: Literal["wheeled", "massless", "segmented"] = "massless"
    terrain: Terrain = Plane()
    driver: Driver = NoDriver()
    duration: bounded(Time, gt=0, hi=1e6) = Field(10.0, description="simulated time, s")
    step: Literal["auto"] | bounded(Time, 1e-6, 1.0) = Field(
        "auto", description="integration step, s (bounds: 1e-06 to 1), or auto: the largest step that "
                            "divides output_step into whole steps and is at most 0.9 of the build's "
                            "stable step for the chosen track model (the run says which step it took and "
                            "what limits it)")
    output_step: bounded(Time, 1e-6, 1e4) = Field(0.01, description="time between recorded samples, s")
    initial: Initial = Initial()
    planar: bool = Field(False, description="restrict to the x-z plane (seed 000 half-vehicle)")
    gravity: bounded(float, 0.1, 100.0) = Field(
        9.81, description="magnitude of gravity, m/s^2, pointing down (-z); the Moon's is 1.62")
    io: IO = IO()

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

    @model_validator(mode="after")
    def _sizes(self):
        # Steps and recorded samples, estimated before the run allocates its record.
        # (step: auto is counted by the compiler, which knows the step: compiler/steplimit.py.)
        steps = 0.0 if self.step == "auto" else self.duration / self.step
        if steps > budget.MAX_STEPS:
            raise At("step", f"duration / step = {steps:.3g} steps, over {budget.MAX_STEPS:.3g} "
                             f"(grouser.spec.budget.MAX_STEPS); shorten duration or raise step")
        samples = self.duration / self.output_step + 2
        bodies = 1 + sum(len(a.roadwheels) + 2 + len(a.support_rollers)
                         + (a.track.shoes if self.track_model == "segmented" else 0)
                         for a in (self.vehicle.tracks.left, self.vehicle.tracks.right))
        nbytes = 8.0 * samples * (_VALUES_FIXED + _VALUES_PER_BODY * bodies)
        budget.check_bytes("output_step", self.output_step, nbytes,
                           f"recording {samples:.3g} samples of {bodies} bodies",
                           "raise output_step or shorten duration")
        return self
