"""grouser.Simulation: a scenario stepped from outside, a few engine steps at a time, with live
inputs (DESIGN.md "Public contract"; grouser issue 12 item 1).

    sim = grouser.Simulation("examples/hsv50_ride.yaml")      # built, placed, settled
    out = sim.step(10, **{"left.sprocket.torque": 2e3})        # -> {channel: value}
    s = sim.save_state(); sim.restore_state(s)                 # bit-identical replay
    sim.result()                                               # the Result simulate() gives

It starts where simulate() starts (sim/run.py ``prepare``) and steps the same kernel
(``run_steps_entry``) into the same recording buffer, so stepping a scenario's own driver through
``step`` gives simulate()'s channels bit for bit (tests/sim/test_simulation.py proves it).

Live inputs go into the workspace's ``live`` row (build/model.py LIVE_*), which the drive and
the adjuster kernels read in place of the scenario's tables where a value is set (NaN: the
scenario's). Nothing is compiled per input value and a steady ``step`` allocates no arrays: the
outputs are computed into a row kept for the purpose.

What ``step`` returns is the value of every channel at ``sim.time``, after the n steps. The
engine records a sample at the start of a step, before it integrates, so these values come from
one more step run on a copy of the state and thrown away (what simulate() does for its final
sample, sim/run.py ``_record_final``): a call costs n + 1 steps of the kernel. The sample has
the inputs in force after the call; the recorded history (``result()``) takes its samples at
multiples of the scenario's ``output_step`` with the inputs of the step that records them.
"""
from __future__ import annotations

import math
import pickle
import time as _time
from dataclasses import dataclass

import numpy as np

from ..errors import SpecError
from ..spec.scenario import INPUT_UNITS, Scenario
from . import run as _run

NONE, SPEED, TORQUE, SPEED_CONTROL = 0, 1, 2, 3   # sim/drive.py's driver kinds

#: Live inputs: name -> (unit, the driver kind it drives in; None for the set-points). The
#: sprocket inputs switch the driver to that kind; a side not given then runs at the scenario's
#: value if the scenario drives in the same kind, else 0. ``speed``/``yaw_rate`` drive the speed
#: controller (with the scenario's gains, or the speed driver's defaults). The set-points act on
#: hydraulic adjusters. Names and units: spec/scenario.py INPUT_UNITS.
_KINDS = {"left.sprocket.speed": SPEED, "right.sprocket.speed": SPEED, "left.sprocket.torque": TORQUE,
          "right.sprocket.torque": TORQUE, "speed": SPEED_CONTROL, "yaw_rate": SPEED_CONTROL,
          "left.tensioner.setpoint": None, "right.tensioner.setpoint": None}
INPUTS = {name: (unit, _KINDS[name]) for name, unit in INPUT_UNITS.items()}


@dataclass(frozen=True)
class SimulationState:
    """A Simulation's state, from save_state(): everything stepping reads or carries (the state
    vector, the workspace, the live inputs, the step count). Plain arrays: it pickles."""

    scenario_key: str
    steps: int
    recorded: int
    arrays: tuple


class Simulation:
    """A scenario (a Scenario, a path or a library name) built, placed and settled as simulate()
    does, then stepped by the caller. See the module docstring for what ``step`` returns.

    ``record`` (default True) keeps the history for ``result()``, in a buffer that grows by
    doubling (sized for the scenario's duration first); ``record=False`` keeps none, for loops
    that run without end.
    """

    def __init__(self, scenario, record: bool = True):
        scenario = _run._as_scenario(scenario)
        self.scenario: Scenario = scenario
        self._wall0 = _time.perf_counter()
        b, settle_time, layout = _run.prepare(scenario)
        self._b = b
        self._settle_time = settle_time
        self._layout = layout
        self._names = tuple(n for n, _ in layout)
        self._index = {n: i for i, n in enumerate(self._names)}
        self._dt = float(b.dt)
        self._rec_every = max(1, int(round(scenario.output_step / self._dt)))
        nbody = 1 + b.off.nwheel + b.off.nshoe
        nch = len(layout)
        self._record = bool(record)
        cap = (int(round(scenario.duration / self._dt)) // self._rec_every + 2) if record else 1
        self._out = np.full((cap, nch), np.nan)
        self._poses = np.full((cap, nbody, 7), np.nan)
        self._rec = 0
        self._steps = 0
        self._row = np.full((1, nch), np.nan)
        self._pose_row = np.full((1, nbody, 7), np.nan)
        self._keep = _run.peek_buffers(b)
        self._run_wall = 0.0
        self._failed = None
        self._live = b.workspace.live
        self._planar = bool(scenario.planar)
        self._inputs = self._input_table()
        self._key = _scenario_key(scenario)
        self._args = (b.model, b.terrain, b.inputs, b.workspace, b.state, self._dt)
        self._kernel = _compiled(self._args, self._out, self._poses)

    # -- what it offers -------------------------------------------------------------------

    @property
    def time(self) -> float:
        """Simulated time since the run started (settling not counted), s."""
        return self._steps * self._dt

    @property
    def dt(self) -> float:
        """The engine step, s (the scenario's ``step``, or the one ``auto`` chose)."""
        return self._dt

    @property
    def outputs(self) -> list[str]:
        """The output channel names, in the order ``step`` returns them."""
        return list(self._names)

    @property
    def units(self) -> dict[str, str]:
        """Each output channel's unit."""
        return dict(self._layout)

    @property
    def inputs(self) -> dict[str, str]:
        """The live inputs this scenario takes, name -> unit."""
        return {name: INPUTS[name][0] for name in self._inputs}

    def _input_table(self) -> dict:
        """name -> live columns it writes. Planar: the right side mirrors the left (as the
        driver's tables do, build/inputs.py), so only left inputs are offered and they set both
        sides. Set-points only where the side's idler has a hydraulic adjuster."""
        from ..model.layout import LINK_KIND, LINK_KIND_IDLER, LINK_TABLE, WHEEL_LINK, WHEEL_SIDE
        from ..model.arrays import LIVE_SET, LIVE_SIDE, LIVE_TARGET, LIVE_YAW

        m = self._b.model
        hydraulic = set()
        for k in range(m.wheel.shape[0]):
            j = int(m.wheel[k, WHEEL_LINK])
            if j >= 0 and m.link[j, LINK_KIND] == LINK_KIND_IDLER and m.link[j, LINK_TABLE] >= 0:
                hydraulic.add(int(m.wheel[k, WHEEL_SIDE]))
        table = {}
        for name, (_, kind) in INPUTS.items():
            side = 0 if name.startswith("left.") else 1 if name.startswith("right.") else None
            if self._planar and side == 1:
                continue
            sides = (0, 1) if self._planar else (side,)
            if name.endswith(".setpoint"):
                if side not in hydraulic:
                    continue
                table[name] = tuple(LIVE_SET + s for s in sides)
            elif kind in (SPEED, TORQUE):
                table[name] = tuple(LIVE_SIDE + s for s in sides)
            else:
                table[name] = (LIVE_TARGET if name == "speed" else LIVE_YAW,)
        return table

    # -- stepping -----------------------------------------------------------------------------

    def step(self, n: int = 1, **inputs) -> dict[str, float]:
        """Apply ``inputs`` (held until changed; ``None`` gives a input back to the scenario),
        advance ``n`` engine steps and return every output channel at ``self.time``.

        Raises SpecError for an unknown input name, a value that is not a finite number (or a
        negative set-point), or inputs of two driver kinds in one call; SimulationError (with
        ``.result``) if the run diverges."""
        self.advance(n, **inputs)
        return dict(zip(self._names, self.peek().tolist()))

    def advance(self, n: int = 1, **inputs) -> None:
        """``step`` without computing the outputs (the real-time loop's inner call): apply the
        inputs and advance n steps."""
        if inputs:
            self.set_inputs(inputs)
        if self._failed is not None:
            raise self._failed
        if not isinstance(n, (int, np.integer)) or isinstance(n, bool) or n < 0:
            raise SpecError("step.n", n, "a whole number of steps >= 0")
        if n == 0:
            return
        rec = self._rec
        if self._record:
            if rec + n // self._rec_every + 2 > self._out.shape[0]:
                self._grow(rec + n // self._rec_every + 2)
        else:
            rec = 1    # past the one-row buffer: nothing is recorded
        t0 = _time.perf_counter()
        status, done, rec, body = self._kernel(*self._args, n, self._rec_every, rec, self._out,
                                               self._poses, False)
        self._run_wall += _time.perf_counter() - t0
        self._steps += done
        if self._record:
            self._rec = rec
        if status != 0:
            err = _run.divergence(self._b, self._steps, body, self._dt, status)
            err.result = self.result()
            self._failed = err
            raise err

    def peek(self) -> np.ndarray:
        """The output channels at ``self.time`` as one row (a view reused by the next call),
        in the order of ``outputs``: one step run from a copy of the state and thrown away,
        as sim/run.py ``_record_final`` does (here through the compiled entry point; the
        test that step equals simulate holds the two to the same samples)."""
        ws = self._b.workspace
        x = self._b.state
        saved, cells, window = self._keep
        counter = ws.counter[0]
        ws.counter[0] = 0
        saved[:] = x
        cells[:] = ws.soil_cells
        window[:] = ws.soil_window
        self._kernel(*self._args, 1, 1, 0, self._row, self._pose_row, False)
        x[:] = saved
        ws.soil_cells[:] = cells
        ws.soil_window[:] = window
        ws.counter[0] = counter
        return self._row[0]

    def set_inputs(self, inputs: dict) -> None:
        """Validate and apply live inputs (the ``**inputs`` of ``step``)."""
        live = self._live
        kinds = set()
        for name, value in inputs.items():
            if name not in self._inputs:
                raise SpecError(f"inputs.{name}", name, _allowed(self, name))
            unit, kind = INPUTS[name]
            if value is not None:
                if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)) \
                        or not math.isfinite(float(value)):
                    raise SpecError(f"inputs.{name}", value, f"a finite number in {unit} (or None)")
                if unit == "N" and value < 0:
                    raise SpecError(f"inputs.{name}", value, "a set-point force >= 0 N")
            if kind is not None:
                kinds.add(kind)
        if len(kinds) > 1:
            raise SpecError("inputs", sorted(inputs),
                            "inputs of one driver kind per call: sprocket speeds, sprocket torques, "
                            "or speed/yaw_rate")
        from ..model.arrays import LIVE_KIND, LIVE_SIDE

        if kinds:
            kind = kinds.pop()
            if live[LIVE_KIND] != kind:
                # A new kind: the other side's held value was in the old kind's units.
                live[LIVE_SIDE] = live[LIVE_SIDE + 1] = np.nan
                live[LIVE_KIND] = kind
        for name, value in inputs.items():
            v = np.nan if value is None else float(value)
            for col in self._inputs[name]:
                live[col] = v

    def _grow(self, need: int) -> None:
        cap = max(need, 2 * self._out.shape[0])
        out = np.full((cap,) + self._out.shape[1:], np.nan)
        poses = np.full((cap,) + self._poses.shape[1:], np.nan)
        out[:self._rec] = self._out[:self._rec]
        poses[:self._rec] = self._poses[:self._rec]
        self._out, self._poses = out, poses

    # -- state --------------------------------------------------------------------------------

    def _state_arrays(self):
        b = self._b
        return (b.state,) + tuple(b.workspace)

    def save_state(self) -> SimulationState:
        """A copy of everything stepping depends on (restore_state puts it back)."""
        return SimulationState(self._key, self._steps, self._rec,
                               tuple(a.copy() for a in self._state_arrays()))

    def restore_state(self, state: SimulationState) -> None:
        """Put back a saved state: stepping on from it repeats the outputs bit for bit. The
        recorded history is cut back to the state's time (a later state restored after an
        earlier one keeps the rows recorded since the earlier one)."""
        if not isinstance(state, SimulationState):
            raise SpecError("restore_state.state", type(state).__name__, "a SimulationState from save_state()")
        if state.scenario_key != self._key:
            raise SpecError("restore_state.state", "a state of another scenario",
                            "a state saved from a Simulation of this scenario")
        for dst, src in zip(self._state_arrays(), state.arrays):
            dst[...] = src
        self._steps = state.steps
        if self._record:
            self._rec = min(state.recorded, self._out.shape[0] - 2)
        self._failed = None

    # -- results ------------------------------------------------------------------------------

    def result(self):
        """The Result of everything stepped so far, as simulate() returns it for that time (with
        its final sample at ``time`` when that is a multiple of the output step)."""
        if not self._record:
            raise SpecError("Simulation.record", False, "record=True to keep a result")
        rec = self._rec
        if self._steps % self._rec_every == 0 and rec < self._out.shape[0]:
            _run._record_final(self._b, self._out, self._poses, rec, self._dt, self._keep)
            rec += 1
        return _run._result(self._b, self.scenario, self._layout, self._out[:rec], self._poses[:rec],
                            self._rec_every * self._dt, self._steps, self._dt, self._run_wall,
                            _time.perf_counter() - self._wall0, self._settle_time, float("nan"))


def _compiled(args, out, poses):
    """The compiled entry kernel of the model's kind (sim.step.step_kernel) for these arguments'
    types, called without numba's
    dispatch: typing the Model, Workspace and terrain tuples on every call costs ~12 us, the
    compiled entry point alone ~6 us (measured on the M113; bench.py step_overhead). The types
    never change over a Simulation's life (its arrays are filled in place, a grown buffer has
    the same type); the dispatcher itself where numba does not offer the entry point."""
    from .step import step_kernel

    k = step_kernel(args[0])
    try:
        sig = tuple(k.typeof_pyval(a) for a in (*args, 0, 1, 0, out, poses, False))
        if sig not in k.overloads:
            k.compile(sig)
        return k.overloads[sig].entry_point
    except Exception:      # another numba's internals: the dispatcher is always right
        return k


def _allowed(sim, name) -> str:
    if name in INPUTS:
        if name.endswith(".setpoint"):
            return ("a set-point needs a hydraulic tension adjuster on that side's idler (tensioner "
                    "type hydraulic) and the segmented track model")
        return "the left inputs (a planar model's right side mirrors its left)"
    return "one of " + ", ".join(sim._inputs)


def _scenario_key(scenario) -> str:
    import hashlib

    return hashlib.sha1(pickle.dumps(scenario.model_dump(mode="json"))).hexdigest()
