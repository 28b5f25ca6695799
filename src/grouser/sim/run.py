"""Run a scenario: build, place on the ground, settle to static equilibrium, step in chunks (so a
progress bar can show the running real-time factor), and return a Result.

A run that diverges raises SimulationError naming the time, the body and the likely cause; its
``result`` holds everything recorded up to then.
"""
from __future__ import annotations

import math
import time as _time
import warnings as _warnings

import numpy as np

from .._version import __version__
from ..errors import SimulationError
from ..model import layout as L, segmented as LS
from ..compiler.pack import SPEED_FLOOR, TORQUE_MARGIN
from ..spec.scenario import Scenario

SETTLE_MAX = 6.0        # s of simulated settling before giving up
SETTLE_TOL = 2e-3       # m/s and rad/s: at rest
SETTLE_RELEASE = 0.5    # s of settling first with the shoes' ground stick along the chain freed
SETTLE_RECORD = 0.01    # s: the finest interval settling is recorded at (kept if it diverges)
CHUNK_WALL = 0.25       # s of wall time between progress reports


def _as_scenario(scenario) -> Scenario:
    if isinstance(scenario, Scenario):
        return scenario
    from ..spec.io import load_scenario

    return load_scenario(scenario)


def build(scenario):
    from ..compiler.compile import compile_scenario
    from ..track.registry import check_supported, track_model

    scenario = _as_scenario(scenario)
    check_supported(scenario)
    return compile_scenario(scenario, track_model(scenario.track_model))


def channel_names(scenario) -> list[str]:
    from .recorder import channel_layout

    b = build(scenario)
    return [n for n, _ in channel_layout(b.wheel_names, b.link_names, b.chain_names, b.soil_names, b.band_names)]


def _place(b, scenario):
    """Hull pose at t = 0: at the initial (x, y, yaw), pitched and rolled to the plane that best
    fits the ground under the wheels, wheels just touching (or ``drop_height`` clear of it),
    every suspension at its design position. Settling then only has to take up the springs."""
    from ..chassis.rotation import quat_to_matrix
    from ..results.frames import quat_from_euler
    from ..terrain.query import height

    m, x = b.model, b.state
    ini = scenario.initial
    x[0], x[1] = ini.position
    c, s = math.cos(ini.yaw), math.sin(ini.yaw)
    centres = []
    for k, row in enumerate(m.wheel):
        if row[L.WHEEL_ACTIVE]:
            j = int(row[L.WHEEL_LINK])
            centres.append((k, m.link[j, L.LINK_WHEEL0:L.LINK_WHEEL0 + 3] if j >= 0 else row[L.WHEEL_C0:L.WHEEL_C0 + 3]))
    # Ground plane z = a + b*u + c*v in the heading frame (u forward, v left), least squares.
    rows, hs = [], []
    for k, (cx, cy, cz) in centres:
        wx, wy = x[0] + c * cx - s * cy, x[1] + s * cx + c * cy
        rows.append((1.0, cx, cy))
        hs.append(float(height(b.terrain, wx, wy, 1e6)))
    coef = np.linalg.lstsq(np.array(rows), np.array(hs), rcond=None)[0]
    pitch = -math.atan(coef[1])
    roll = math.atan(coef[2] * math.cos(pitch))
    if scenario.planar:
        roll = 0.0
    x[3:7] = quat_from_euler(roll, pitch, ini.yaw)
    R = np.eye(3)
    quat_to_matrix(x[3:7], R)
    lift = -np.inf
    for k, cen in centres:
        w = R @ np.asarray(cen)
        h = float(height(b.terrain, x[0] + w[0], x[1] + w[1], 1e6))
        # Lowest point of the wheel's circle in its tilted plane: centre minus r along hull z.
        lift = max(lift, h + (m.wheel[k, L.WHEEL_RADIUS] + b.ground_depth) / max(R[2, 2], 1e-6) - w[2])
    x[2] = lift + (0.0 if ini.settle else ini.drop_height)


def _run_chunk(b, settle, nsteps, out, poses, rec_index, rec_every, dt):
    from .step import run_steps_entry

    return run_steps_entry(b.model, b.terrain, b.inputs, b.workspace, b.state, dt, nsteps, rec_every, rec_index,
                     out, poses, settle)


def _settle(b, dt, scenario=None, layout=None):
    """Dynamic relaxation with the hull free only in heave, pitch and roll: the massless model's
    friction off; a segmented chain's on, but freed along the chain for its first SETTLE_RELEASE.
    Settling is recorded (at the scenario's output step, no finer than SETTLE_RECORD) so that a
    vehicle that diverges while settling keeps what it computed."""
    o, x = b.off, b.state
    every = max(1, int(round(max(SETTLE_RECORD, scenario.output_step if scenario else 0.0) / dt)))
    nrow = int((SETTLE_MAX + SETTLE_RELEASE + 0.2) / (every * dt)) + 2
    out = np.full((nrow, _nchannels(b)), np.nan)
    poses = np.full((nrow, 1 + o.nwheel + o.nshoe, 7), np.nan)
    n = max(1, int(round(0.1 / dt)))
    t = 0.0
    rec = 0
    steps = 0

    def chunk(count):
        nonlocal rec, steps
        status, done, rec, body = _run_chunk(b, True, count, out, poses, rec, every, dt)
        steps += done
        if status != 0:
            err = divergence(b, steps, body, dt, status, phase="settling")
            if scenario is not None:
                err.result = _result(b, scenario, layout, out[:rec], poses[:rec], every * dt, steps, dt,
                                     0.0, 0.0, steps * dt, float("nan"))
                err.result.meta["phase"] = "settling"
            raise err
        return done * dt

    if b.shoes and b.soil_names is None:
        # The chain first settles with its ground stick freed along the chain (damped only), so
        # the tensioner's pull spreads round the whole loop; with the stick on from the start it
        # stopped where the bottom run touched down, which locked in bottom-run tensions up to
        # half the top run's (hsv50) and put the M113's wheel loads 6.5 % off the massless
        # model's. Then the stick holds, and a slope's pull on the chain is friction's.
        b.workspace.chain_stick[0] = 0.0
        try:
            t += chunk(max(1, int(round(SETTLE_RELEASE / dt))))
        finally:
            b.workspace.chain_stick[0] = 1.0
    t0 = t
    while t < SETTLE_MAX:
        t += chunk(n)
        v = np.concatenate([x[o.V:o.V + 6], x[o.qd:o.qd + o.nlink], _shoe_velocities(b).ravel()])
        if t >= t0 + 0.3 and np.max(np.abs(v)) < SETTLE_TOL:
            break
    else:
        _warnings.warn(f"settling stopped after {SETTLE_MAX} s with residual velocity "
                       f"{np.max(np.abs(v)):.2g}")
    x[o.V:o.V + 6] = 0.0
    x[o.qd:o.qd + o.nlink] = 0.0
    _shoe_velocities(b)[:] = 0.0
    # The massless model's anchors restart; the shoes' keep the settled stick (segmented).
    x[o.anchor:o.shoe] = 0.0
    if b.soil_names is not None:
        # Soil shear restarts from the settled pose: settling holds the hull in place, so what
        # the shoes' settling motion sheared would push off the run (massless: friction is off
        # while settling anyway).
        x[o.soil_j:] = 0.0
    x[o.time] = 0.0
    x[o.ctrl:o.time] = 0.0
    return t


def _shoe_states(b):
    """(nshoe, 13) view of the shoe states in the state vector."""
    o = b.off
    return b.state[o.shoe:o.shoe + LS.SHOE_NSTATE * o.nshoe].reshape(o.nshoe, LS.SHOE_NSTATE)


def _shoe_velocities(b):
    return _shoe_states(b)[:, LS.SHOE_VEL:LS.SHOE_VEL + 6]


def _init_shoes(b):
    """Shoes on the design wrap, carried with the hull's pose, at rest."""
    from ..chassis.rotation import quat_to_matrix

    if not b.shoes:
        return
    x = b.state
    for j, lift in b.idler_lift:
        x[b.off.q + j] = lift * b.model.link[j, L.LINK_SIGN]
    R = np.eye(3)
    quat_to_matrix(x[3:7], R)
    qh = x[3:7].copy()
    states = _shoe_states(b)
    i = 0
    for centres, angles, _, _ in b.shoes:
        for c, a in zip(centres, angles):
            st = states[i]
            st[LS.SHOE_POS:LS.SHOE_POS + 3] = x[0:3] + R @ np.asarray(c)
            ca, sa = np.cos(a / 2), np.sin(a / 2)
            # q_hull * q_y(a)
            w0, x0, y0, z0 = qh
            st[LS.SHOE_QUAT:LS.SHOE_QUAT + 4] = (w0 * ca - y0 * sa, x0 * ca - z0 * sa, y0 * ca + w0 * sa,
                                            z0 * ca + x0 * sa)
            st[LS.SHOE_VEL:] = 0.0
            i += 1


def _nchannels(b):
    from .recorder import channel_layout

    return len(channel_layout(b.wheel_names, b.link_names, b.chain_names, b.soil_names, b.band_names))


def _start_shoes_rolling(b, speed):
    """Settled shoes set moving: the hull's velocity plus the belt's motion at the track speed,
    from the design wrap's kinematics (each shoe keeps the settled pose)."""
    from ..chassis.rotation import quat_to_matrix

    x = b.state
    R = np.eye(3)
    quat_to_matrix(x[3:7], R)
    v_hull = R @ x[b.off.V + 3:b.off.V + 6]
    states = _shoe_states(b)
    i = 0
    for _, _, vel, omega in b.shoes:
        for v, w in zip(vel, omega):
            states[i, LS.SHOE_VEL:LS.SHOE_VEL + 3] = v_hull + speed * (R @ np.asarray(v))
            states[i, LS.SHOE_W:LS.SHOE_W + 3] = (0.0, speed * w, 0.0)
            i += 1


def _body_name(b, body: int) -> str:
    if body <= -3:
        return f"{('left', 'right')[-3 - body]} sprocket"
    if body < 0:
        return "chassis"
    if body >= b.off.nlink:
        k = body - b.off.nlink
        side = 0 if not b.chain_names or k < b.chain_names[0][1] else 1
        k -= 0 if side == 0 else b.chain_names[0][1]
        return f"{b.chain_names[side][0]}.shoe{k + 1}"
    names = [b.wheel_names[k] for k, j in enumerate(b.link_of_body) if j == body]
    return names[0].replace("roadwheel", "arm") if names else f"link {body}"


def _cause(b, dt) -> str:
    return (f"the step {dt:g} s too large for the contact stiffness (largest stable estimate "
            f"{b.dt_max:.3g} s), or the vehicle left the terrain or was driven beyond reason")


def prepare(scenario):
    """The vehicle at t = 0 of the run: built, placed, settled and (``initial.speed``) rolling.
    Returns (build, settle_time, channel layout). simulate() and grouser.Simulation both start
    here, so a run stepped through Simulation is the run simulate() makes."""
    from .recorder import channel_layout

    b = build(scenario)
    o, x = b.off, b.state
    dt = b.dt
    layout = channel_layout(b.wheel_names, b.link_names, b.chain_names, b.soil_names, b.band_names)
    _place(b, scenario)
    _init_shoes(b)
    _energy_reference(b, 0.0)
    settle_time = _settle(b, dt, scenario, layout) if scenario.initial.settle else 0.0
    if scenario.initial.speed:
        # Rolling start: hull and tracks at the initial speed along the heading.
        x[o.V + 3] = scenario.initial.speed
        x[o.drive + 2:o.drive + 4] = scenario.initial.speed / b.model.side[:, L.SIDE_REFF]
        if b.shoes:
            _start_shoes_rolling(b, scenario.initial.speed)
    _energy_reference(b, 0.5 * scenario.initial.speed ** 2)
    b.workspace.counter[0] = 0
    return b, settle_time, layout


def _energy_reference(b, e0):
    """Where the energy check (sim/step.py _diverged) counts from: the hull where the phase
    starts, with ``e0`` J/kg of kinetic energy, no driver having fed it yet."""
    lim = b.model.limit
    lim[L.LIMIT_POS0:L.LIMIT_POS0 + 3] = b.state[0:3]
    lim[L.LIMIT_E0] = e0
    b.workspace.side[0, L.WS_SIDE_FED] = 0.0


def divergence(b, done, body, dt, status=L.RUNAWAY_VELOCITY, phase="run") -> SimulationError:
    """The SimulationError of a run that diverged or ran away (``status``, model/layout.py
    RUNAWAY_*) after ``done`` steps in ``body``, ``phase`` "run" or "settling"."""
    t_fail = done * dt
    name = _body_name(b, body)
    where = f"t = {t_fail:.4f} s" + (" of settling" if phase == "settling" else "")
    if status == L.RUNAWAY_VELOCITY:
        return SimulationError(f"the simulation diverged at {where} in {name}", time=t_fail, body=name,
                               cause=_cause(b, dt), quantity="velocity", phase=phase)
    quantity, value, limit, unit, why, cause = _runaway(b, status, body, dt)
    return SimulationError(f"the simulation ran away at {where}: {name}: {quantity} {value:.3g} {unit} over "
                           f"the {limit:.3g} {unit} limit ({why})", time=t_fail, body=name, cause=cause,
                           quantity=quantity, value=value, limit=limit, phase=phase)


def _runaway(b, status, body, dt):
    """(quantity, value, limit, unit, what the limit is, likely cause) of a runaway, read from
    the state it left (the step that passed the limit is the last one taken)."""
    from .drive import PATH, SPEED, SPEED_CONTROL, TORQUE

    m, x, o, ws = b.model, b.state, b.off, b.workspace
    lim = m.limit
    V = x[o.V:o.V + 6]
    step = _cause(b, dt)
    live_kind = ws.live[0]
    kind = b.inputs.kind if np.isnan(live_kind) else int(live_kind)
    cmd = lim[L.LIMIT_CMD]
    live = [abs(v * m.side[k, L.SIDE_REFF]) for k, v in enumerate(ws.live[1:3]) if kind == SPEED and not np.isnan(v)]
    if kind in (SPEED_CONTROL, PATH) and not np.isnan(ws.live[3]):
        live.append(abs(ws.live[3]))
    # A live command past the scenario's raised the driven limits (sim/step.py _diverged).
    raised = min(lim[L.LIMIT_CAP], L.DRIVE_MARGIN * max(live, default=0.0))
    cmd = max([cmd] + live)
    asked = (f"{L.DRIVE_MARGIN:g} x the {cmd:.3g} m/s the driver asks for, at least "
             f"{SPEED_FLOOR:g}, at most {lim[L.LIMIT_CAP]:g} m/s") if kind in (SPEED, SPEED_CONTROL, PATH) \
        else f"no vehicle comes near {lim[L.LIMIT_CAP]:g} m/s"
    if status == L.RUNAWAY_HULL_SPEED:
        return ("speed", float(np.linalg.norm(V[3:6])), max(lim[L.LIMIT_HULL_SPEED], raised), "m/s", asked,
                f"the driver, or {step}")
    if status == L.RUNAWAY_SPIN:
        return ("spin rate", float(np.linalg.norm(V[0:3])), lim[L.LIMIT_SPIN], "rad/s",
                f"{lim[L.LIMIT_CAP]:g} m/s at the tracks", step)
    if status == L.RUNAWAY_ENERGY:
        e = 0.5 * float(V[3:6] @ V[3:6])
        fell = float(m.gravity @ (x[0:3] - lim[L.LIMIT_POS0:L.LIMIT_POS0 + 3]))
        bound = lim[L.LIMIT_MASS_RATIO] * max(0.0, lim[L.LIMIT_E0] + fell) + lim[L.LIMIT_SLACK]
        return ("kinetic energy", e, bound, "J/kg",
                "what it started with and what gravity gave it since, with nothing driving it",
                f"energy from nowhere: {step}")
    if status == L.RUNAWAY_LINK:
        rate = float(abs(x[o.qd + body]))
        return ("joint rate", rate, lim[L.LIMIT_LINK_RATE], "rad/s" if b.model.link[body, L.LINK_TYPE] == 0 else "m/s",
                "a suspension arm swings at some 10 rad/s over a bump", step)
    if status == L.RUNAWAY_SHOE:
        st = _shoe_states(b)[body - o.nlink]
        v = float(np.abs(st[LS.SHOE_VEL:LS.SHOE_VEL + 3]).sum())
        w = float(np.abs(st[LS.SHOE_W:LS.SHOE_W + 3]).sum())
        if not w < lim[L.LIMIT_SHOE_SPIN]:
            return ("spin rate", w, lim[L.LIMIT_SHOE_SPIN], "rad/s", "a shoe turns some 30 rad/s round a wheel", step)
        return ("speed", v, lim[L.LIMIT_SHOE_SPEED], "m/s", "twice the hull's and the track's speed limits", step)
    s = -3 - body
    r = m.side[s, L.SIDE_REFF]
    ground = lim[L.LIMIT_TORQUE] / TORQUE_MARGIN
    if status == L.RUNAWAY_TORQUE:
        T = float(ws.side[s, L.WS_SIDE_TORQUE])
        return ("sprocket torque", abs(T), lim[L.LIMIT_TORQUE], "N m",
                f"{TORQUE_MARGIN:g} x the {ground:.3g} N m the ground can react: the whole weight at a friction "
                f"coefficient of 1 at the track's {r:.3g} m speed radius",
                f"the driver's torque, {abs(T) / ground:.3g} times what the ground can take")
    vt = float(abs(x[o.drive + 2 + s] * r))
    if kind == TORQUE:
        cause = (f"the sprocket torque ({abs(ws.side[s, L.WS_SIDE_TORQUE]):.3g} N m) spins the track up "
                 f"faster than the ground holds it back: the vehicle passes at most about {ground:.3g} N m "
                 f"to the ground")
    elif kind in (SPEED_CONTROL, PATH):
        cause = (f"the speed controller (gain {b.inputs.kp:g} 1/s per m/s) asks the track for {vt:.3g} m/s: "
                 f"ramp the target up or lower the gain")
    elif kind == SPEED:
        cause = f"the driver's sprocket speed ({x[o.drive + 2 + s]:.3g} rad/s)"
    else:
        cause = step
    return "track speed", vt, max(lim[L.LIMIT_TRACK_SPEED], raised), "m/s", asked, cause


def simulate(scenario, progress=None):
    scenario = _as_scenario(scenario)
    wall0 = _time.perf_counter()
    b, settle_time, layout = prepare(scenario)
    o, x = b.off, b.state
    dt = b.dt
    rec_every = max(1, int(round(scenario.output_step / dt)))
    nsteps = int(round(scenario.duration / dt))
    nrec = nsteps // rec_every + 1
    out = np.full((nrec, len(layout)), np.nan)
    poses = np.full((nrec, 1 + o.nwheel + o.nshoe, 7), np.nan)
    # Set-up: building, placing and settling, paid once per run, apart from the stepping's rtf.
    setup_time = _time.perf_counter() - wall0
    # A first short chunk compiles (cached after the first process) and times the kernel.
    done = 0
    rec = 0
    chunk = min(nsteps, 50)
    harvest, travel = _harvest(b, scenario)
    run_wall = 0.0
    error = None
    run_cpu = 0.0
    while done < nsteps:
        t0 = _time.perf_counter()
        c0 = _time.thread_time()
        status, n, rec, body = _run_chunk(b, False, chunk, out, poses, rec, rec_every, dt)
        run_cpu += _time.thread_time() - c0
        elapsed = _time.perf_counter() - t0
        run_wall += elapsed
        done += n
        if status != 0:
            error = divergence(b, done, body, dt, status)
            break
        if progress is not None:
            progress(done * dt, nsteps * dt, run_wall / max(done * dt, 1e-12))
        per_step = elapsed / max(n, 1)
        chunk = int(min(nsteps - done, max(50, CHUNK_WALL / max(per_step, 1e-9))))
        if harvest is not None:
            # Keep the cells the moving soil window leaves behind: take them before the hull
            # can have moved the window past them (sinkage map of the whole path).
            harvest.take(b.workspace, b.model, moved_only=True)
            V = x[o.V:o.V + 6]
            speed = math.hypot(*V[3:6]) + math.hypot(*V[0:3]) * travel[1]
            chunk = max(1, min(chunk, int(travel[0] / max(speed * dt, 1e-12))))
    if error is None and rec < nrec:
        # The last sample, at t = duration, after the final step.
        _record_final(b, out, poses, rec, dt)
        rec += 1
    wall = _time.perf_counter() - wall0
    result = _result(b, scenario, layout, out[:rec], poses[:rec], rec_every * dt, done, dt, run_wall,
                     wall, settle_time, run_cpu, harvest)
    result.stats["setup_time"] = setup_time
    if error is not None:
        error.result = result
        raise error
    return result


def peek_buffers(b):
    """Buffers for _record_final to keep the state in, allocated once (Simulation.step peeks
    every call)."""
    ws = b.workspace
    return b.state.copy(), ws.soil_cells.copy(), ws.soil_window.copy()


def _record_final(b, out, poses, rec, dt, keep=None):
    from .step import run_steps_entry as run_steps

    # The sample at the current time (simulate: t = duration): a step records before it
    # integrates, so run one step from a copy of the state and throw the step away.
    ws = b.workspace
    saved, cells, window = peek_buffers(b) if keep is None else keep
    scratch_counter = ws.counter[0]
    ws.counter[0] = 0
    saved[:] = b.state
    cells[:] = ws.soil_cells
    window[:] = ws.soil_window
    run_steps(b.model, b.terrain, b.inputs, ws, b.state, dt, 1, 1, rec, out, poses, False)
    b.state[:] = saved
    ws.soil_cells[:] = cells
    ws.soil_window[:] = window
    ws.counter[0] = scratch_counter


def _harvest(b, scenario):
    """(SinkageHarvest, (travel, radius)) for a moving soil window, else (None, None): the hull
    may travel ``travel`` m between two harvests, 0.9 of the gap between the tracks' footprint
    (a circle of ``radius`` m about the point the window follows) and the window's edge."""
    from ..compiler.soil import SinkageHarvest
    from ..soil.grid import SOILGRID_DX, SOILGRID_DY, SOILWIN_NX, SOILWIN_NY

    spec = scenario.terrain.soil_grid
    if b.model.layout[L.LAYOUT_SOIL] == 0 or (spec is not None and spec.extent is not None):
        return None, None
    g, w = b.model.soil_grid, b.workspace.soil_window
    box = b.body_geometry["chassis"]["box"]
    wheels = [v for v in b.body_geometry.values() if v.get("kind") == "wheel"]
    r = max(v["radius"] for v in wheels)
    half_w = max(v.get("width", 0.0) for v in wheels) / 2
    radius = math.hypot((box[1] - box[0]) / 2 + r, (box[3] - box[2]) / 2 + half_w)
    edge = min(w[SOILWIN_NX] * g[SOILGRID_DX], w[SOILWIN_NY] * g[SOILGRID_DY]) / 2
    return SinkageHarvest(), (max(0.9 * (edge - radius), min(g[SOILGRID_DX], g[SOILGRID_DY])), radius)


def _result(b, scenario, layout, out, poses, out_dt, steps, dt, run_wall, wall, settle_time, run_cpu,
            harvest=None):
    from ..results.result import Result

    t = np.arange(out.shape[0]) * out_dt
    data = {}
    units = {}
    for i, (name, unit) in enumerate(layout):
        col = out[:, i].copy()
        if name == "chassis.yaw":
            col = np.unwrap(col) if col.size else col
        data[name] = col
        units[name] = unit
    pose = {"chassis": poses[:, 0]}
    for k, name in enumerate(b.wheel_names):
        pose[name] = poses[:, 1 + k]
    i = 1 + len(b.wheel_names)
    for side, n, _ in b.chain_names or ():
        for k in range(n):
            pose[f"{side}.shoe{k + 1}"] = poses[:, i]
            i += 1
    sim_time = steps * dt
    stats = {"wall_time": wall, "run_wall_time": run_wall, "sim_time": sim_time, "steps": int(steps),
             "rtf": run_wall / sim_time if sim_time > 0 else float("nan"),
             "us_per_step": 1e6 * run_wall / max(steps, 1), "settle_time": settle_time,
             # CPU time of the stepping thread: what the stepping costs when it has the core to
             # itself, whatever else the machine runs.
             "run_cpu_time": run_cpu, "cpu_us_per_step": 1e6 * run_cpu / max(steps, 1)}
    meta = {"grouser": __version__, "track_model": scenario.track_model, "step": dt, "step_note": b.step_note,
            "output_step": out_dt, "vehicle": scenario.vehicle.name, "scenario": scenario.name,
            "created": _time.strftime("%Y-%m-%dT%H:%M:%S%z"), "planar": scenario.planar}
    ground = _ground(b, data)
    from ..compiler.soil import soil_map

    return Result(t, data, units=units, poses=pose, bodies=b.body_geometry,
                  scenario=scenario.model_dump(mode="json", by_alias=True), meta=meta, stats=stats,
                  warnings=[], ground=ground, soil=soil_map(b.workspace, b.model, harvest))


def _ground(b, data):
    from ..terrain.query import height

    if not data["chassis.pos.x"].size:
        return None
    x = data["chassis.pos.x"]
    y = data["chassis.pos.y"]
    lo, hi = np.nanmin(x) - 5.0, np.nanmax(x) + 5.0
    gx = np.linspace(lo, hi, 400)
    gy = np.interp(gx, np.sort(x), y[np.argsort(x)]) if x.size > 1 else np.full_like(gx, y[0])
    gz = height(b.terrain, gx, gy, 1e6)
    return {"x": gx, "z": gz}
