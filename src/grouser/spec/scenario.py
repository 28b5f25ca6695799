"""A scenario: vehicle, terrain, driver, track model and run settings (DESIGN.md "Public contract")."""
from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator

from . import budget
from .base import MAX_WORLD, At, Spec, bounded
from .driver import Driver, NoDriver
from .terrain import Plane, Terrain
from .base import Vector3
from .units import Angle, Force, Length, Speed, Time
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


class Drawbar(Spec):
    """A drawbar load (issue 15): the hull pulled back at a hitch point, along the ground (the
    heading projected on the terrain's tangent plane under the centre of mass), with a force that
    is constant (``force``), ramped from 0 to ``force`` over ``ramp``, or a (time, force) table;
    or ``speed``: towed back to that speed along the ground through a stiff viscous coupling
    (``damping``, default the vehicle's mass / 0.02 s), the slip-controlled test. It acts from
    the start of the run (not while settling); time is the run's."""

    force: Force | None = Field(None, description="drawbar pull, N (rearward); the ramp's end value with ramp")
    ramp: Annotated[Time, Field(ge=0)] = Field(0.0, description="time to ramp the force or the tow speed up from 0, s")
    table: list[tuple[Time, Force]] | None = Field(
        None, description="(time s, force N) rows, increasing time, linear between, held beyond the ends")
    speed: Speed | None = Field(None, description="tow: the speed the vehicle is held to along the ground, m/s")
    damping: Annotated[float, Field(gt=0)] | None = Field(
        None, description="tow: the coupling's damping, N s/m; default the vehicle's mass / 0.02 s")
    hitch: Vector3 | None = Field(None, description="hitch point, hull frame, m; default the hull's centre of mass")

    @model_validator(mode="after")
    def _one_law(self):
        if sum(v is not None for v in (self.force, self.table, self.speed)) != 1:
            raise ValueError("give one of force (with an optional ramp), table or speed (a tow)")
        if self.damping is not None and self.speed is None:
            raise ValueError("damping goes with speed (a tow)")
        if self.table is not None:
            if not self.table:
                raise ValueError("table needs at least one (time, force) row")
            times = [t for t, _ in self.table]
            if any(b <= a for a, b in zip(times, times[1:])):
                raise ValueError("table times must increase")
        if self.ramp and self.table is not None:
            raise ValueError("ramp goes with force or speed, not with table")
        return self

    def profile(self) -> list[tuple[float, float]]:
        """The force law as (time, force) rows, linear between, held beyond the ends."""
        if self.table is not None:
            return [(float(t), float(f)) for t, f in self.table]
        if self.ramp > 0.0:
            return [(0.0, 0.0), (float(self.ramp), float(self.force))]
        return [(0.0, float(self.force))]


class Scenario(Spec):
    name: str = "scenario"
    description: str = ""
    vehicle: Vehicle
    track_model: Literal["wheeled", "massless", "band", "partial", "segmented"] = Field(
        "massless", description="the rung of the fidelity ladder the vehicle runs on (docs/ladder.md): wheeled "
                                "(road wheels on the ground, no track), massless (RobSim's track as forces, "
                                "no tension), band (the track as one elastic belt with tension and the "
                                "tensioner), partial (seed 000's M4: road wheels on the ground, the tension "
                                "adjuster, links on the sprocket and idler wraps), segmented (every shoe a "
                                "body on bushings)")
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
    drawbar: Drawbar | None = Field(None, description="a drawbar load pulling the hull back (mobility tests)")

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
