"""A scenario: vehicle, terrain, driver, track model and run settings (DESIGN.md "Public contract")."""
from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator

from .base import Spec
from .driver import Driver, NoDriver
from .terrain import Plane, Terrain
from .base import Vector3
from .units import Angle, Force, Length, Speed, Time
from .vehicle import Vehicle

TRACK_MODELS = ("wheeled", "massless", "segmented")


class Initial(Spec):
    position: tuple[Length, Length] = Field((0.0, 0.0), description="hull reference (x, y) on the ground, m")
    yaw: Angle = 0.0
    speed: Speed = Field(0.0, description="initial forward speed, m/s (tracks rolling with it)")
    settle: bool = Field(True, description="start from static equilibrium; false drops from drop_height")
    drop_height: Annotated[Length, Field(ge=0)] = Field(0.0, description="clearance under the wheels at t=0 when settle is false, m")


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
    track_model: Literal["wheeled", "massless", "segmented"] = "massless"
    terrain: Terrain = Plane()
    driver: Driver = NoDriver()
    duration: Annotated[Time, Field(gt=0)] = 10.0
    step: Annotated[Time, Field(gt=0)] = 0.002
    output_step: Annotated[Time, Field(gt=0)] = 0.01
    initial: Initial = Initial()
    planar: bool = Field(False, description="restrict to the x-z plane (seed 000 half-vehicle)")
    gravity: float = 9.81
    drawbar: Drawbar | None = Field(None, description="a drawbar load pulling the hull back (mobility tests)")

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
