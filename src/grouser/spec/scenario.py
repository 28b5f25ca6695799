"""A scenario: vehicle, terrain, driver, track model and run settings (DESIGN.md "Public contract")."""
from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator

from . import budget
from .base import MAX_WORLD, WITHIN_VEHICLE, At, Spec, bounded
from .driver import Driver, NoDriver
from .terrain import Plane, Terrain
from .base import Vector3
from .units import Angle, Force, Length, Speed, Time
from .vehicle import Vehicle

TRACK_MODELS = ("wheeled", "m1", "m2", "m3", "massless", "band", "partial", "segmented")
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

    inputs: list[str] = Field(default_factory=list, description=(
        f"names of the live inputs the outside program sends, each once, in packet order, from "
        f"{', '.join(INPUT_UNITS)} (SI units); default none"))
    outputs: list[str] = Field(default_factory=list, description=(
        "names of the channels sent back, each once, in packet order (grouser channels SCENARIO lists them); "
        "default none"))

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
    """Where and how the vehicle starts."""

    position: tuple[bounded(Length, -MAX_WORLD, MAX_WORLD), bounded(Length, -MAX_WORLD, MAX_WORLD)] = Field(
        (0.0, 0.0), description=f"world (x, y) of the hull reference point at the start, m, the vehicle placed "
                                f"on the ground there; default (0, 0): the origin; bounds: within {MAX_WORLD:g} m "
                                f"of the origin")
    yaw: bounded(Angle, -100.0, 100.0) = Field(0.0, description="initial heading about z, rad (\"90 deg\"), + "
                                                                "turning left from +x; default 0: facing +x")
    # Wider than MAX_SPEED on purpose: a start past the kernels' own velocity sanity bound (1e3
    # m/s) is how tests/sim/test_divergence.py makes the first step diverge; the bound here only
    # keeps the number finite and the arithmetic in range.
    speed: bounded(Speed, -1e4, 1e4) = Field(
        0.0, description="initial forward speed, m/s, the tracks rolling with it; default 0: at rest")
    settle: bool = Field(True, description="true (default): start from static equilibrium, the vehicle settled "
                                           "on its suspension; false: drop it from drop_height at t = 0")
    drop_height: bounded(Length, 0, 100.0) = Field(
        0.0, description="clearance under the wheels at t = 0 when settle is false, m; default 0: touching")


class Drawbar(Spec):
    """A drawbar load (issue 15): the hull pulled back at a hitch point, along the ground (the
    heading projected on the terrain's tangent plane under the centre of mass), with a force that
    is constant (``force``), ramped from 0 to ``force`` over ``ramp``, or a (time, force) table;
    or ``speed``: towed back to that speed along the ground through a stiff viscous coupling
    (``damping``, default the vehicle's mass / 0.02 s), the slip-controlled test. It acts from
    the start of the run (not while settling); time is the run's."""

    force: Force | None = Field(None, description="drawbar pull, N, + pulling the vehicle back; with ramp, the "
                                                  "value the ramp ends at; give force, table or speed")
    ramp: Annotated[Time, Field(ge=0)] = Field(
        0.0, description="time to ramp the force or the tow speed up linearly from 0, s; default 0: applied at once")
    table: list[tuple[Time, Force]] | None = Field(
        None, description="(time s, force N) rows, increasing time, linear between, held beyond the ends; "
                          "give force, table or speed")
    speed: Speed | None = Field(None, description="tow: the speed the vehicle is held to along the ground, m/s "
                                                  "(slower than it drives: a slip-controlled pull test); give "
                                                  "force, table or speed")
    damping: Annotated[float, Field(gt=0)] | None = Field(
        None, description="tow: the coupling's damping, N s/m; default the vehicle's mass / 0.02 s; bounds: > 0")
    hitch: Vector3 | None = Field(
        None, description=f"hitch point, (x, y, z) in the hull frame, m; default the hull's centre of mass; "
                          f"{WITHIN_VEHICLE}")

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
    """A scenario file: the vehicle, the track model, the ground, the driver and the run's settings."""

    name: str = Field("scenario", description="the scenario's name, recorded in its results' metadata and its FMU; "
                                              "library scenarios use their file's stem; default \"scenario\"")
    description: str = Field("", description="one line saying what the scenario shows, shown by grouser list; "
                                             "default empty")
    vehicle: Vehicle = Field(description="the vehicle: a library name (m113), a path to a vehicle file, or the "
                                         "vehicle inline")
    track_model: Literal["wheeled", "m1", "m2", "m3", "massless", "band", "partial", "segmented"] = Field(
        "massless", description="the rung of the fidelity ladder (docs/ladder.md): wheeled (road wheels on the "
                                "ground, no track); m1, m2, m3 (Kim et al.'s reduced models, presets of wheeled: "
                                "m1 one road wheel a side at the cg, m2 road wheels on vertical slides and the "
                                "idler on a horizontal slide, m3 every road wheel on its arm); massless (the "
                                "default: RobSim's track as forces, real time and faster); band (the track as "
                                "one elastic belt: its tension and the tensioner at massless cost); partial (Kim "
                                "et al.'s M4: m3 plus the tension adjuster and links on the sprocket's and "
                                "idler's wraps); segmented (every shoe a rigid body: span tensions, bushing "
                                "loads; much slower)")
    terrain: Terrain = Field(Plane(), description="the ground, chosen by its type: plane, profile, heightmap, "
                                                  "mesh, stairs, step, bump, ditch or iso8608, optionally with "
                                                  "soft soil; default a level rigid plane")
    driver: Driver = Field(NoDriver(), description="what drives the sprockets, chosen by its type: "
                                                   "sprocket_speed, sprocket_torque, speed or none (the default: "
                                                   "sprockets held still)")
    duration: bounded(Time, gt=0, hi=1e6) = Field(
        10.0, description="simulated time of the run, s (settling before it not counted); default 10 s")
    step: Literal["auto"] | bounded(Time, 1e-6, 1.0) = Field(
        "auto", description="integration step, s (bounds: 1e-06 to 1), or auto: the largest step that "
                            "divides output_step into whole steps and is at most 0.9 of the build's "
                            "stable step for the chosen track model (integrator: implicit resolves the motion "
                            "instead, see integrator; the run says which step it took and what limits it); "
                            "default auto")
    integrator: Literal["explicit", "implicit"] = Field(
        "explicit", description="explicit (the default): semi-implicit Euler, its step bound by the stiffest "
                                "contact; implicit (massless and wheeled on rigid ground): RobSim's linearly "
                                "implicit step with analytic Jacobians of the wheels' ground contact and the "
                                "suspension, its step bound by the motion (auto: some 25 steps a period of the "
                                "hull's fastest heave, pitch or roll mode, capped by output_step)")
    output_step: bounded(Time, 1e-6, 1e4) = Field(
        0.01, description="time between recorded samples, s, at least step; default 10 ms (100 Hz)")
    initial: Initial = Field(Initial(), description="where and how the vehicle starts; default at the origin, "
                                                    "facing +x, at rest, settled")
    planar: bool = Field(False, description="restrict the motion to the x-z plane: the planar half-vehicle of "
                                            "Kim et al.; default false: full 3-D")
    gravity: bounded(float, 0.1, 100.0) = Field(
        9.81, description="magnitude of gravity, m/s^2, pointing down (-z); default 9.81, "
                                "the Earth's; the Moon's is 1.62")
    io: IO = Field(IO(), description="what an outside program (grouser realtime --udp, the FMU) sends and "
                                     "receives while the model runs; default nothing")
    drawbar: Drawbar | None = Field(None, description="a drawbar load pulling the hull back (mobility tests); "
                                                      "default none")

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
    def _delayed_road_is_planar(self):
        if self.terrain.road_input == "delayed" and not self.planar:
            raise At("terrain.road_input", "a delayed road input (each wheel's road a time signal along the "
                                           "half-vehicle's line of wheels) is for planar runs: set planar: true, "
                                           "or use road_input: geometric")
        return self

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
