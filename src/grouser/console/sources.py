"""What the console shows: a live drive (a grouser.Simulation paced frame by frame by
sim/realtime.py run_realtime, the pacer ``grouser realtime`` uses, with the operator's inputs) or
the replay of a saved Result. Both offer the same small interface to the server
(console/server.py): ``scene()``, ``frame()``, ``state()``, ``command(msg)``, ``ruts()``; a drive
also ``refresh()``, ``push_inputs()`` and ``apply_pending()``. Everything is called from the one
thread that paces the run and serves the page, so nothing here needs a lock.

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
from .scene import FrameEncoder, RutTracker, rut_lattice, scene

PAD = 10.0            # m of ground drawn beyond the region the run covers
AHEAD = 40.0          # m of ground drawn ahead of a live run's start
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


def tension_channels(names) -> dict:
    """Per side, the chain's bushing force channels (the HUD shows the largest)."""
    out = {}
    for side in ("left", "right"):
        keys = [k for k in names if k.startswith(f"{side}.shoe") and k.endswith("bushing.force")]
        if keys:
            out[side] = keys
    return out


def _hud(values: dict, extra: dict, tension: dict) -> dict:
    out = {k: round(float(values[k]), 4) for k in HUD_CHANNELS if k in values and math.isfinite(values[k])}
    for side, keys in tension.items():
        out[f"{side}.tension"] = round(float(max(values[k] for k in keys)), 1)
    out.update(extra)
    return out


def _state(t: float, values: dict) -> dict:
    """/api/state: time and the chassis channels."""
    out = {"time": round(float(t), 6)}
    out.update({k: float(v) for k, v in values.items() if k.startswith("chassis.")})
    return out


class LiveSource:
    """A scenario driven from the page; the server's pacer (sim/realtime.py) steps ``sim``."""

    mode = "drive"

    def __init__(self, scenario, record_dir: Path | None = None):
        self.record_dir = Path(record_dir) if record_dir else None
        self.saved = None        # the last Result written (save)
        #: the pacer's counts over the whole session (server.py adds each run_realtime's)
        self.pacer = {"frames": 0, "overruns": 0, "overruns_platform": 0, "steal": 0.0,
                      "lateness_p99": 0.0, "lateness_max": 0.0, "runs": 0}
        self.live_overruns = 0   # the running segment's overruns, for the HUD
        self.paused = False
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
        self.ruts_seen = None
        if r0.soil:
            self.ruts_seen = RutTracker(rut_lattice(self.sim._b.model.soil_grid, self.region))
        self.w_max = _top_speed(sc, self.sim)
        self.inputs = {"throttle": 0.0, "steer": 0.0, "brake": False}
        self.dirty = True
        self.pending = None
        self.names = self.sim.outputs
        self.tension = tension_channels(self.names)
        self._yaw = None
        self.values = self.sim.step(0)

    # -- the server's calls --------------------------------------------------------------------

    def scene(self) -> dict:
        msg = scene(self.bodies, self.terrain, self.region,
                    self.ruts_seen.lattice if self.ruts_seen else None, self.name)
        msg.update(mode=self.mode, scenes=training_scenes(), scenario=self.name)
        return msg

    def refresh(self) -> None:
        """The channels and poses at the current time (Simulation.peek: one step on a copy)."""
        self.values = dict(zip(self.names, self.sim.peek().tolist()))
        self._unwrap_yaw()

    def frame(self) -> dict:
        """The frame of the last ``refresh``."""
        sim = self.sim
        rtf = sim._run_wall / sim.time if sim.time > 0 else float("nan")
        return self.encoder.frame(sim.time, sim._pose_row[0], _hud(self.values, {
            "rtf": round(rtf, 3) if math.isfinite(rtf) else None,
            "overruns": self.pacer["overruns"] + self.live_overruns, "paused": self.paused,
            "throttle": self.inputs["throttle"], "steer": self.inputs["steer"], "brake": self.inputs["brake"]},
            self.tension))

    def ruts(self, everything: bool = False) -> dict | None:
        """The soil cells whose rut depth changed since the last call (``everything``: all the
        page should hold, for a page that has just connected); None when nothing changed."""
        if self.ruts_seen is None:
            return None
        if everything:
            return self.ruts_seen.snapshot()
        from ..model.soil import SOILCELL_ZS, SOILWIN_I0, SOILWIN_J0
        from ..soil.grid import SoilGrid

        ws = self.sim._b.workspace
        g = SoilGrid(self.sim._b.model.soil_grid, ws.soil_window, ws.soil_cells)
        return self.ruts_seen.changes(g._field(SOILCELL_ZS), int(ws.soil_window[SOILWIN_I0]),
                                      int(ws.soil_window[SOILWIN_J0]))

    def state(self) -> dict:
        out = _state(self.sim.time, self.values)
        out.update(paused=self.paused, overruns=self.pacer["overruns"] + self.live_overruns,
                   pacer=dict(self.pacer), scenario=self.name)
        return out

    def sprocket_inputs(self) -> dict:
        u = max(-1.0, min(1.0, float(self.inputs["throttle"])))
        s = max(-1.0, min(1.0, float(self.inputs["steer"])))
        if self.inputs["brake"]:
            u = s = 0.0
        w = self.w_max
        return {"left.sprocket.speed": w * (u - s), "right.sprocket.speed": w * (u + s)}

    def push_inputs(self) -> None:
        """The page's controls into the simulation's live inputs (held until they change)."""
        self.sim.set_inputs(_planar(self.sim, self.sprocket_inputs()))
        self.dirty = False

    def add_pacer(self, stats: dict) -> None:
        """One run_realtime's stats into the session's."""
        p = self.pacer
        p["frames"] += stats["frames"]
        p["overruns"] += stats["overruns"]
        # the overruns whose frame's work fitted its period in CPU time, and the CPU the
        # hypervisor took meanwhile (sim/realtime.py): what the machine, not the console, cost
        p["overruns_platform"] += stats.get("overruns_platform", 0)
        p["steal"] += stats.get("steal") or 0.0
        p["runs"] += 1
        if stats["frames"]:
            p["lateness_p99"] = max(p["lateness_p99"], stats["lateness_p99"])
            p["lateness_max"] = max(p["lateness_max"], stats["lateness_max"])
        self.live_overruns = 0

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
        """A message from the page. Inputs and pause act at once; a reset or a scene change
        waits in ``pending`` for the server to end the paced run (apply_pending)."""
        kind = msg.get("type")
        if kind == "input":
            for k in ("throttle", "steer"):
                if k in msg:
                    self.inputs[k] = max(-1.0, min(1.0, float(msg[k])))
            if "brake" in msg:
                self.inputs["brake"] = bool(msg["brake"])
            self.dirty = True
        elif kind == "pause":
            self.paused = True
        elif kind == "resume":
            self.paused = False
        elif kind == "reset":
            self.pending = ("reset", None)
        elif kind == "scene":
            from ..spec.io import library_names

            name = str(msg.get("name"))
            if name not in library_names("scenarios"):
                raise SpecError("scene", name, ", ".join(training_scenes()))
            self.pending = ("scene", name)
        return None

    def apply_pending(self):
        """Do the reset or scene change the page asked for (between paced runs: a scene change
        builds a Simulation). Returns "scene" when the scene changed."""
        what, self.pending = self.pending, None
        if what is None:
            return None
        if what[0] == "reset":
            self.sim.restore_state(self.start)
            self._yaw = None
            self.values = self.sim.step(0)
            self.inputs.update(throttle=0.0, steer=0.0, brake=False)
            self.dirty = True
            return None
        self.save()
        self.load(what[1])
        return "scene"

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
        self.tension = tension_channels(result.data)
        self._ruts = None
        soil = result.soil
        if soil:
            # The saved map's cell centres give its lattice; the whole map is one ruts message.
            x, y = np.asarray(soil["x"], float), np.asarray(soil["y"], float)
            dx = float(x[1] - x[0]) if len(x) > 1 else 1.0
            dy = float(y[1] - y[0]) if len(y) > 1 else 1.0
            lattice = {"i0": 0, "j0": 0, "nx": len(x), "ny": len(y), "dx": dx, "dy": dy,
                       "x0": float(x[0] - dx / 2), "y0": float(y[0] - dy / 2)}
            self._ruts = RutTracker(lattice)
            self._ruts.changes(np.asarray(soil["z_s"], float), 0, 0)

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
        msg = scene(r.bodies, self._ground(), _region_of(r["chassis.pos.x"], r["chassis.pos.y"]),
                    self._ruts.lattice if self._ruts else None, self.name)
        msg.update(mode=self.mode, scenes=[], scenario=self.name, duration=float(r.time[-1]))
        return msg

    def values(self) -> dict:
        i = self._index()
        return {k: float(v[i]) for k, v in self.result.data.items()}

    def frame(self) -> dict:
        i = self._index()
        poses = np.array([p[i] for p in self.result.poses.values()])
        return self.encoder.frame(self.result.time[i], poses, _hud(self.values(), {
            "paused": self.paused, "speed": self.speed, "duration": float(self.result.time[-1])},
            self.tension))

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

    def ruts(self, everything: bool = False) -> dict | None:
        """The saved rut map, all of it, to a page that has just connected."""
        return self._ruts.snapshot() if (everything and self._ruts) else None

    def save(self):
        return None
