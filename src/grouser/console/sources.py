"""What the console shows: a live drive (a grouser.Simulation stepped at the wall clock's pace with
the operator's inputs) or the replay of a saved Result. Both offer the same small interface to
the server (console/server.py): ``scene()``, ``frame()``, ``state()``, ``command(msg)`` and
``advance(wall_dt)``, called from the server's one asyncio loop, so nothing here needs a lock.

The operator's controls become the stepping API's own inputs (sim/simulation.py INPUTS): throttle
u and steering s in [-1, 1] give the sprocket speeds

    left = w_max (u - s),   right = w_max (u + s),

so steering with no throttle counter-rotates the tracks (a pivot turn, positive s turns left);
the brake holds both sprockets at 0. w_max is the scenario's own top sprocket speed if it has
one (its driver's largest), else the speed that gives 1 m/s of track.
"""
from __future__ import annotations

import math
import time as _time
from pathlib import Path

import numpy as np

from ..errors import SpecError
from .scene import FrameEncoder, scene

PAD = 10.0            # m of ground drawn beyond the region the run covers
AHEAD = 40.0          # m of ground drawn ahead of a live run's start
MAX_CATCH_UP = 0.1    # s of simulated time one tick may run to catch up after a stall
HUD_CHANNELS = ("chassis.speed", "chassis.pitch", "chassis.roll", "left.slip", "right.slip")

#: Training scenes the scene picker lists (library/scenarios), in RobSim's order of difficulty.
TRAINING_SCENES = ("robot_urban_course", "robot_stairs", "robot_curb", "m113_hill_course", "m113_soft_soil",
                   "m113_flat")


def training_scenes() -> list[str]:
    from ..spec.io import library_names

    have = set(library_names("scenarios"))
    return [n for n in TRAINING_SCENES if n in have]


def _region_of(x, y, pad=PAD):
    x, y = np.asarray(x), np.asarray(y)
    return (float(np.nanmin(x) - pad), float(np.nanmax(x) + pad), float(np.nanmin(y) - pad),
            float(np.nanmax(y) + pad))


def _hud(values: dict, extra: dict) -> dict:
    out = {k: round(float(values[k]), 4) for k in HUD_CHANNELS if k in values and math.isfinite(values[k])}
    for side in ("left", "right"):
        tension = [values[k] for k in values if k.startswith(f"{side}.shoe") and k.endswith("bushing.force")]
        if tension:
            out[f"{side}.tension"] = round(float(max(tension)), 1)
    out.update(extra)
    return out


def _state(t: float, values: dict) -> dict:
    """/api/state: time and the chassis channels."""
    out = {"time": round(float(t), 6)}
    out.update({k: float(v) for k, v in values.items() if k.startswith("chassis.")})
    return out


class LiveSource:
    """A scenario driven from the page. ``advance`` steps the simulation by the wall time elapsed
    (whole engine steps), so simulated time keeps the wall clock's pace."""

    mode = "drive"

    def __init__(self, scenario, record_dir: Path | None = None):
        self.record_dir = Path(record_dir) if record_dir else None
        self.overruns = 0
        self.saved = None        # the last Result written (save)
        self.load(scenario)

    def load(self, scenario):
        from ..sim.simulation import Simulation
        from ..spec.io import load_scenario

        sc = scenario if not isinstance(scenario, (str, Path)) else load_scenario(scenario)
        self.name = sc.name
        self.sim = Simulation(sc)
        self.start = self.sim.save_state()
        r0 = self.sim.result()
        self.bodies = r0.bodies
        self.pose_names = list(r0.poses)
        self.encoder = FrameEncoder(self.bodies, self.pose_names)
        self.terrain = self.sim._b.terrain
        x0, y0 = float(r0["chassis.pos.x"][0]), float(r0["chassis.pos.y"][0])
        self.region = (x0 - PAD, x0 + AHEAD, y0 - PAD - 5.0, y0 + PAD + 5.0)
        self.soil = r0.soil
        self.w_max = _top_speed(sc, self.sim)
        self.inputs = {"throttle": 0.0, "steer": 0.0, "brake": False}
        self.paused = False
        self.names = self.sim.outputs
        self._yaw = None
        self.values = self.sim.step(0)
        self.backlog = 0.0
        self.rtf_wall = 0.0
        self.rtf_sim = 0.0

    # -- the server's calls --------------------------------------------------------------------

    def scene(self) -> dict:
        msg = scene(self.bodies, self.terrain, self.region, self.soil, self.name)
        msg.update(mode=self.mode, scenes=training_scenes(), scenario=self.name)
        return msg

    def frame(self) -> dict:
        row = self.sim._pose_row[0]       # the poses of the last peek (advance's, or step(0)'s)
        poses = {n: row[i] for i, n in enumerate(self.pose_names)}
        rtf = self.rtf_wall / self.rtf_sim if self.rtf_sim > 0 else float("nan")
        return self.encoder.frame(self.sim.time, poses, _hud(self.values, {
            "rtf": round(rtf, 3) if math.isfinite(rtf) else None, "overruns": self.overruns,
            "paused": self.paused, "throttle": self.inputs["throttle"], "steer": self.inputs["steer"],
            "brake": self.inputs["brake"]}))

    def state(self) -> dict:
        out = _state(self.sim.time, self.values)
        out.update(paused=self.paused, overruns=self.overruns, scenario=self.name)
        return out

    def sprocket_inputs(self) -> dict:
        u = max(-1.0, min(1.0, float(self.inputs["throttle"])))
        s = max(-1.0, min(1.0, float(self.inputs["steer"])))
        if self.inputs["brake"]:
            u = s = 0.0
        w = self.w_max
        return {"left.sprocket.speed": w * (u - s), "right.sprocket.speed": w * (u + s)}

    def advance(self, wall_dt: float) -> None:
        """Step by the wall time since the last tick. An overrun is a tick whose steps took longer
        to compute than the simulated time they cover (the run fell behind the clock); a backlog
        beyond MAX_CATCH_UP (the process was stalled) is dropped, not made up."""
        if self.paused:
            return
        self.backlog += wall_dt
        if self.backlog > MAX_CATCH_UP:
            self.overruns += 1
            self.backlog = MAX_CATCH_UP
        n = int(self.backlog / self.sim.dt)
        if n <= 0:
            return
        self.backlog -= n * self.sim.dt
        t0 = _time.perf_counter()
        self.sim.advance(n, **_planar(self.sim, self.sprocket_inputs()))
        self.values = dict(zip(self.names, self.sim.peek().tolist()))
        self._unwrap_yaw()
        spent = _time.perf_counter() - t0
        if spent > n * self.sim.dt:
            self.overruns += 1
        self.rtf_wall += spent
        self.rtf_sim += n * self.sim.dt

    def _unwrap_yaw(self):
        """chassis.yaw continuous across +-pi, as a Result has it (sim/run.py unwraps it)."""
        y = self.values.get("chassis.yaw")
        if y is None or not math.isfinite(y):
            return
        if self._yaw is not None:
            y = self._yaw + math.remainder(y - self._yaw, 2 * math.pi)
        self._yaw = y
        self.values["chassis.yaw"] = y

    def command(self, msg: dict):
        kind = msg.get("type")
        if kind == "input":
            for k in ("throttle", "steer"):
                if k in msg:
                    self.inputs[k] = max(-1.0, min(1.0, float(msg[k])))
            if "brake" in msg:
                self.inputs["brake"] = bool(msg["brake"])
        elif kind == "pause":
            self.paused = True
        elif kind == "resume":
            self.paused = False
        elif kind == "reset":
            self.sim.restore_state(self.start)
            self._yaw = None
            self.values = self.sim.step(0)
            self.inputs.update(throttle=0.0, steer=0.0, brake=False)
        elif kind == "scene":
            from ..spec.io import library_names

            name = str(msg.get("name"))
            if name not in library_names("scenarios"):
                raise SpecError("scene", name, ", ".join(training_scenes()))
            self.save()
            self.load(name)
            return "scene"
        return None

    def save(self) -> Path | None:
        """Write what was driven (inputs included: the sprocket speed channels) like grouser run."""
        if self.record_dir is None or self.sim.time <= 0.0:
            return None
        self.record_dir.mkdir(parents=True, exist_ok=True)
        path = self.record_dir / f"{self.name}-{_time.strftime('%Y%m%d-%H%M%S')}.h5"
        self.sim.result().save(path)
        self.saved = path
        return path


def _planar(sim, inputs: dict) -> dict:
    """A planar scenario offers the left inputs only (they drive both sides)."""
    return {k: v for k, v in inputs.items() if k in sim.inputs}


def _top_speed(sc, sim) -> float:
    from ..spec.driver import SprocketSpeed

    d = sc.driver
    if isinstance(d, SprocketSpeed):
        vals = [abs(float(v)) for v in (d.left, d.right) if isinstance(v, (int, float))]
        vals += [abs(float(p[1])) for v in (d.left, d.right) if hasattr(v, "table") for p in v.table]
        if vals and max(vals) > 0:
            return max(vals)
    from ..model.layout import SIDE_REFF

    return 1.0 / float(sim._b.model.side[0, SIDE_REFF])


class ReplaySource:
    """A saved Result played back: play, pause, speed and seek (the timeline)."""

    mode = "view"

    def __init__(self, result, name: str = ""):
        self.result = result
        self.name = name or result.meta.get("scenario", "replay")
        self.time = float(result.time[0]) if len(result) else 0.0
        self.speed = 1.0
        self.paused = False
        self.encoder = FrameEncoder(result.bodies, list(result.poses))
        self._terrain = None

    def _ground(self):
        """The run's ground model, rebuilt from its scenario; a result whose scenario no longer
        loads (a synthetic one, a file moved) gets the ground profile it recorded, else z = 0."""
        if self._terrain is None:
            from ..spec.io import load_scenario
            from ..terrain.build import build_terrain, profile_model
            from ..terrain.model import PLANE, make_model

            try:
                self._terrain = build_terrain(load_scenario(self.result.scenario).terrain)
            except (SpecError, FileNotFoundError, ValueError, TypeError, KeyError):
                g = self.result.ground
                self._terrain = profile_model(g["x"], g["z"]) if g else make_model(PLANE)
        return self._terrain

    def _index(self) -> int:
        t = self.result.time
        return int(min(len(t) - 1, max(0, np.searchsorted(t, self.time + 1e-9) - 1)))

    def scene(self) -> dict:
        r = self.result
        msg = scene(r.bodies, self._ground(), _region_of(r["chassis.pos.x"], r["chassis.pos.y"]), r.soil, self.name)
        msg.update(mode=self.mode, scenes=[], scenario=self.name, duration=float(r.time[-1]))
        return msg

    def values(self) -> dict:
        i = self._index()
        return {k: float(v[i]) for k, v in self.result.data.items()}

    def frame(self) -> dict:
        i = self._index()
        poses = {n: p[i] for n, p in self.result.poses.items()}
        return self.encoder.frame(self.result.time[i], poses, _hud(self.values(), {
            "paused": self.paused, "speed": self.speed, "duration": float(self.result.time[-1])}))

    def state(self) -> dict:
        out = _state(self.result.time[self._index()], self.values())
        out.update(paused=self.paused, speed=self.speed, scenario=self.name)
        return out

    def advance(self, wall_dt: float) -> None:
        if not self.paused:
            end = float(self.result.time[-1])
            self.time = min(end, self.time + wall_dt * self.speed)

    def command(self, msg: dict):
        kind = msg.get("type")
        if kind == "pause":
            self.paused = True
        elif kind in ("resume", "play"):
            if self.time >= float(self.result.time[-1]):
                self.time = float(self.result.time[0])
            self.paused = False
        elif kind == "reset":
            self.time = float(self.result.time[0])
        elif kind == "speed":
            self.speed = max(0.05, min(20.0, float(msg.get("value", 1.0))))
        elif kind == "seek":
            self.time = max(float(self.result.time[0]), min(float(self.result.time[-1]), float(msg.get("time", 0.0))))
        return None

    def save(self):
        return None
