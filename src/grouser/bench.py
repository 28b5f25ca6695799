"""Performance cases behind ``grouser bench`` and ``make bench``.

Each case is a scenario; a case is run once short to warm the JIT up (kernels are cached on disk
after the first process), then ``repeats`` times in full. Reported per case (DESIGN.md):
``wall_time`` the median wall time of the stepping, ``rtf`` = wall_time / sim_time and
``us_per_step``; ``cpu_rtf`` the same from the stepping thread's CPU time (what it costs with a
core to itself, when the machine is shared) and ``load`` the 1-minute load average; ``setup_time`` (build, placing and settling) is reported beside it since it is
paid once per run whatever the duration. ``cold_start`` runs a case in a fresh process with an
empty kernel cache (the first-run cost a new user sees, compilation included) and then a second
time on that cache (loading the kernels only), each with its wall and CPU time.
"""
from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ISO_D_15KMH = {"type": "speed", "target": "15 km/h", "ramp": "2 s"}
SAND_RUN = {"type": "sprocket_speed", "left": "270 deg/s", "right": "270 deg/s", "ramp": "1 s"}


def _iso_d_ride(vehicle: str, track_model: str, step: float, **extra) -> dict:
    """Seed 000's ride: a held 15 km/h over a rough road (ISO 8608 class D here), 20 s."""
    return {"vehicle": vehicle, "track_model": track_model,
            "terrain": {"type": "iso8608", "class": "D", "seed": 1},
            "driver": ISO_D_15KMH, "duration": 20.0, "step": step, "output_step": 0.02, **extra}


#: name -> scenario dict. The M113 ride cases run at 6 ms, inside the build's stability limit
#: (7.9 ms) and checked converged by tests/sim/test_convergence.py (halving the step changes
#: mean speed and rms pitch by under 1 %).
CASES: dict[str, dict] = {
    # Issue 2's target case. One track plane per track: on this road (laterally smooth wheel
    # paths) the second plane changes rms pitch by 0.3 % and doubles the track's cost; the
    # two-plane case below keeps that cost in view. Planes are a fidelity choice the scenario
    # makes (RobSim Fig. 11: more planes where edges and obstacles matter).
    "m113_iso_d_massless": _iso_d_ride(
        "m113", "massless", 0.006,
        overrides={"vehicle.tracks.left.track.massless.planes": 1,
                   "vehicle.tracks.right.track.massless.planes": 1}),
    # Issue 13 item 4: the same ride with RobSim's implicit step (chassis/implicit.py) at 25 ms,
    # 3.2 times the explicit step's 7.9 ms limit; recorded every 50 ms (a whole number of steps).
    # tests/sim/test_implicit.py checks it against a 1 ms explicit reference.
    "m113_iso_d_massless_implicit": _iso_d_ride(
        "m113", "massless", 0.025, integrator="implicit", output_step=0.05,
        overrides={"vehicle.tracks.left.track.massless.planes": 1,
                   "vehicle.tracks.right.track.massless.planes": 1}),
    "m113_iso_d_massless_2planes": _iso_d_ride("m113", "massless", 0.006),
    "m113_iso_d_wheeled": _iso_d_ride("m113", "wheeled", 0.006),
    # Issue 13's targets: the band (its tension at massless cost: at most twice
    # m113_iso_d_massless's RTF, one plane a track like it; 4 ms, since its idler rides its own
    # link on its ground contact, its tensioner and the band's stretch, a 36 kg body where the
    # massless model holds it in the hull: the build's limit is 5.1 ms) and seed 000's M4, the
    # partial track, on the planar hsv50 at its own step as the chain runs at its own (5 ms, 0.9 of
    # the build's limit: at most a tenth of hsv50_ride_segmented's RTF), and at the paper's 0.5 ms
    # (Table 1's real-time model: 27.3 s for 35 s).
    "m113_iso_d_band": _iso_d_ride(
        "m113", "band", 0.004,
        overrides={"vehicle.tracks.left.track.massless.planes": 1,
                   "vehicle.tracks.right.track.massless.planes": 1}),
    "hsv50_ride_partial": _iso_d_ride("hsv50", "partial", 0.005, planar=True),
    "hsv50_ride_partial_0.5ms": _iso_d_ride("hsv50", "partial", 0.0005, planar=True),
    "m113_flat_massless": {
        "vehicle": "m113", "track_model": "massless", "terrain": {"type": "plane"},
        "driver": {"type": "sprocket_speed", "left": "270 deg/s", "right": "270 deg/s", "ramp": "1 s"},
        "duration": 10.0, "step": 0.004, "output_step": 0.02},
    "hsv50_iso_d_massless": _iso_d_ride("hsv50", "massless", 0.004),
    # Issue 3's targets: seed 000's off-line model (the planar half hsv50, 76 shoes + 20 chassis
    # bodies) and the full 3-D M113 with both segmented tracks. The hsv50 runs at 70 % of the
    # largest step the build allows for its stiffest element (the shoe pitching on its bushings).
    # The M113 runs at 0.1 ms, a fifth of its limit, where halving the step moves the ride and
    # the tensioner's peak by under 2 % on four roads (at 0.4 ms the peaks run 5-8 % high).
    # Checked by tests/sim/test_convergence_segmented.py.
    "hsv50_ride_segmented": _iso_d_ride("hsv50", "segmented", 0.00033, planar=True),
    "m113_iso_d_segmented": _iso_d_ride("m113", "segmented", 0.0001),
    # Soft soil (issue 4): seed 002's acceleration run on its dry sand (Madsen et al. 2010, section
    # 5.5), the sprocket ramped to 270 deg/s in 1 s. Massless at 5 ms (the build's soil limit for
    # the M113 is 5.2 ms), 10 s; segmented at 0.4 ms (75 % of the chain's limit; the soil's
    # plates, not the tensioner's peaks, are what this case times), the paper's 5 s.
    "m113_sand_massless": {
        "vehicle": "m113", "track_model": "massless", "terrain": {"type": "plane", "soil": "dry_sand"},
        "driver": SAND_RUN, "duration": 10.0, "step": 0.005, "output_step": 0.02},
    "m113_sand_segmented": {
        "vehicle": "m113", "track_model": "segmented", "terrain": {"type": "plane", "soil": "dry_sand"},
        "driver": SAND_RUN, "duration": 5.0, "step": 0.0004, "output_step": 0.01},
    "robot_stairs_massless": {
        "vehicle": "robot", "track_model": "massless",
        "terrain": {"type": "stairs", "start": 1.0, "steps": 4},
        "driver": {"type": "speed", "target": "0.5 m/s", "ramp": "1 s"},
        "duration": 10.0, "step": 0.001, "output_step": 0.01},
    # Issue 15 (not run by default; name them): the segmented M113 on dry sand at the rigid-ground
    # bench step (0.1 ms, m113_iso_d_segmented's), level and on a 15 deg slope, and a drawbar-pull
    # sweep as one run: the massless M113 on dry sand with its drawbar stepped through 0.1 to 0.5 of
    # its weight (111 kN), 3 s a load (chassis/drawbar.py; the mobility test runs each point alone).
    "m113_sand_segmented_level": {
        "vehicle": "m113", "track_model": "segmented", "terrain": {"type": "plane", "soil": "dry_sand"},
        "driver": SAND_RUN, "duration": 3.0, "step": 0.0001, "output_step": 0.01},
    "m113_sand_segmented_15deg": {
        "vehicle": "m113", "track_model": "segmented",
        "terrain": {"type": "plane", "slope": "15 deg", "soil": "dry_sand"},
        "driver": SAND_RUN, "duration": 3.0, "step": 0.0001, "output_step": 0.01},
    "m113_sand_drawbar_sweep": {
        "vehicle": "m113", "track_model": "massless", "terrain": {"type": "plane", "soil": "dry_sand"},
        "driver": SAND_RUN, "duration": 16.0, "step": 0.005, "output_step": 0.02,
        "drawbar": {"table": [[1.0, 0.0], [1.5, 11e3], [4.0, 11e3], [4.5, 22e3], [7.0, 22e3], [7.5, 33e3],
                              [10.0, 33e3], [10.5, 44e3], [13.0, 44e3], [13.5, 55e3]]}},
}
#: Cases that ``grouser bench`` with no names leaves out (long, or for one issue's question).
NOT_DEFAULT = ("m113_sand_segmented_level", "m113_sand_segmented_15deg", "m113_sand_drawbar_sweep")


#: Real-time targets (grouser issue 12), NOT in the default set: each runs its scenario paced to
#: the wall clock (sim/realtime.py) for 30-60 s. name -> (scenario, frame period s). The road
#: is 300 m, so 60 s at 15 km/h stays on it.
_LONG_ROAD = {"type": "iso8608", "class": "D", "seed": 1, "length": 300.0}
REALTIME_CASES: dict[str, tuple[dict, float]] = {
    # The massless M113 at 1 ms steps, one frame one step; 60 s.
    "realtime_m113_iso_d_massless": (
        {**CASES["m113_iso_d_massless"], "terrain": _LONG_ROAD, "step": 0.001, "duration": 60.0}, 1e-3),
    # Seed 000's off-line model, the planar hsv50 chain at its bench step (0.33 ms: 3 steps a
    # frame, 4 every third); 60 s.
    "realtime_hsv50_segmented": (
        {**CASES["hsv50_ride_segmented"], "terrain": _LONG_ROAD, "duration": 60.0}, 1e-3),
    # The 3-D M113 with both chains at 0.1 ms, 10 steps a frame; 30 s.
    "realtime_m113_segmented": ({**CASES["m113_iso_d_segmented"], "duration": 30.0}, 1e-3),
}
#: Overheads, also not in the default set: Simulation.step's Python cost per call over the
#: kernel's, the UDP round trip on loopback, and the machine's own stalls (the floor under the
#: real-time cases' overruns).
EXTRA_CASES = ("step_overhead", "udp_round_trip", "platform_stalls")


#: The real-time cases run under SCHED_FIFO at this priority where the OS allows it (root or
#: CAP_SYS_NICE); each row's ``scheduling`` says what it ran under.
REALTIME_PRIORITY = 80


def run_realtime_case(name: str) -> dict:
    """Run a REALTIME_CASES case paced to the wall clock; the row says what was run, the frame
    stats (sim/realtime.py) and the load average before and after."""
    from .sim.realtime import run_realtime
    from .sim.simulation import Simulation
    from .spec.io import load_scenario

    spec, period = REALTIME_CASES[name]
    load0 = os.getloadavg()[0]
    sim = Simulation(load_scenario(dict(spec)))
    state = sim.save_state()
    sim.advance(1)          # the dispatch warmed up before the clock starts
    sim.peek()
    sim.restore_state(state)
    stats = run_realtime(sim, period, priority=REALTIME_PRIORITY)
    sc = sim.scenario
    return {"case": name, "vehicle": sc.vehicle.name, "track_model": sc.track_model,
            "terrain": sc.terrain.type, "dt": sim.dt, **stats, "load_before": load0}


def step_overhead(calls: int = 20000) -> list[dict]:
    """Python's cost per Simulation call over the kernel's own: N calls of advance(1) against
    one kernel call of N steps (the same steps, from the same state), and what peek() and a
    whole step(1) (advance, peek, the dict of every channel) cost. Median of 5, in us of the
    thread's CPU time."""
    from .sim.simulation import Simulation
    from .spec.io import load_scenario

    rows = []
    for name in ("m113_flat_massless", "hsv50_ride_segmented"):
        spec = dict(CASES[name])
        sim = Simulation(load_scenario({**spec, "duration": 4 * calls * spec["step"]}), record=False)
        sim.advance(10)
        sim.peek()
        state = sim.save_state()
        # The stepping thread's CPU time: on a shared machine the wall clock counts what the
        # other processes took as well.
        clock = time.thread_time
        res = {"batch": [], "advance": [], "peek": [], "step": []}
        for _ in range(5):
            sim.restore_state(state)
            t0 = clock()
            sim.advance(calls)
            res["batch"].append((clock() - t0) / calls)
            sim.restore_state(state)
            t0 = clock()
            for _ in range(calls):
                sim.advance(1)
            res["advance"].append((clock() - t0) / calls)
            t0 = clock()
            for _ in range(calls // 10):
                sim.peek()
            res["peek"].append((clock() - t0) / (calls // 10))
            sim.restore_state(state)
            t0 = clock()
            for _ in range(calls // 10):
                sim.step(1)
            res["step"].append((clock() - t0) / (calls // 10))
        med = {k: 1e6 * statistics.median(v) for k, v in res.items()}
        rows.append({"case": f"step_overhead_{name}", "channels": len(sim.outputs),
                     "us_per_step_batch": med["batch"], "us_per_advance_call": med["advance"],
                     "advance_overhead_us": med["advance"] - med["batch"], "us_per_peek": med["peek"],
                     "us_per_step_call": med["step"],
                     "step_overhead_us": med["step"] - 2 * med["batch"], "load": os.getloadavg()[0]})
    return rows


def udp_round_trip(seconds: float = 10.0) -> dict:
    """The UDP round trip on loopback: the sample client (examples/hil/client.py, another
    process) answers each output packet; the time from its input's send to the first output
    whose ack shows it applied, with the model paced at 1 ms frames (so up to a frame of the
    wait is the frame's own)."""
    import socket
    from pathlib import Path

    from .hil.udp import UdpLink
    from .sim.realtime import run_realtime
    from .sim.simulation import Simulation
    from .spec.io import load_scenario

    spec, period = REALTIME_CASES["realtime_m113_iso_d_massless"]
    sim = Simulation(load_scenario({**spec, "duration": seconds + 5.0}), record=False)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        client_port = s.getsockname()[1]
    inputs = ["left.sprocket.speed", "right.sprocket.speed"]
    link = UdpLink(sim, ("127.0.0.1", 0), ("127.0.0.1", client_port), inputs, ["chassis.pos.x"])
    client = Path(__file__).resolve().parents[2] / "examples" / "hil" / "client.py"
    proc = subprocess.Popen([sys.executable, str(client), "--listen", str(client_port), "--model",
                             f"127.0.0.1:{link.port}", "--frames", str(10 ** 9)], stdout=subprocess.PIPE, text=True)
    try:
        for _ in range(5000):        # until the client is up and answering (bounded)
            if link.receive():
                break
            link.send()
            time.sleep(0.002)
        stats = run_realtime(sim, period, seconds, link=link)
    finally:
        link.close()
        out, _ = proc.communicate(timeout=60)
    c = json.loads(out.strip().splitlines()[-1])
    return {"case": "udp_round_trip", "period": period, "seconds": seconds, "round_trips": c["round_trips"],
            "rtt_p50": c["rtt_p50"], "rtt_p99": c["rtt_p99"], "overruns": stats["overruns"],
            "udp": stats["udp"], "load": os.getloadavg()[0]}


def platform_stalls(seconds: float = 30.0, priority: int = 99) -> dict:
    """What the machine takes from a thread that never yields: a loop reading the clock under
    SCHED_FIFO at ``priority`` (no process of this OS can preempt it; 99 is the highest), pinned
    to one CPU, spinning 0.8 s in every 1 s (so Linux's real-time throttling, 95 % of a core,
    never acts) for ``seconds`` of spinning. Any gap between two clock reads over 0.1 ms is time
    the core was taken: interrupts, or on a virtual machine the hypervisor (its steal time, which
    /proc/stat counts). A pacer's frames cannot be more punctual than this loop: a gap of g
    seconds costs about g / period overruns, however fast the model is."""
    import gc

    from .sim.realtime import _enter_fifo, steal_seconds

    affinity = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None
    cpu = max(affinity) if affinity else None
    if cpu is not None:
        os.sched_setaffinity(0, {cpu})
    restore, scheduling = _enter_fifo(priority)
    gc_was = gc.isenabled()
    gc.disable()
    clock = time.perf_counter
    bounds = (1e-4, 5e-4, 1e-3, 1e-2)
    counts = [0] * len(bounds)
    lost = longest = spun = 0.0
    steal0 = steal_seconds()
    try:
        while spun < seconds:
            start = prev = clock()
            end = start + min(0.8, seconds - spun)
            while prev < end:
                t = clock()
                gap = t - prev
                prev = t
                if gap > bounds[0]:
                    lost += gap
                    longest = max(longest, gap)
                    for i, b in enumerate(bounds):
                        counts[i] += gap > b
            spun += prev - start
            time.sleep(0.2)
    finally:
        if gc_was:
            gc.enable()
        restore()
        if affinity is not None:
            os.sched_setaffinity(0, affinity)
    steal1 = steal_seconds()
    return {"case": "platform_stalls", "seconds": spun, "cpu": cpu, "scheduling": scheduling,
            "gaps_over_0.1ms": counts[0], "gaps_over_0.5ms": counts[1], "gaps_over_1ms": counts[2],
            "gaps_over_10ms": counts[3], "longest_gap": longest, "lost": lost,
            "steal": None if steal0 is None or steal1 is None else steal1 - steal0,
            "load": os.getloadavg()[0]}


def _scenario(name: str, **settings):
    from .errors import SpecError
    from .spec.io import load_scenario

    if name not in CASES:
        raise SpecError("bench case", name, f"allowed: {', '.join([*CASES, *REALTIME_CASES, *EXTRA_CASES])}")
    return load_scenario(dict(CASES[name]), **settings)


def run_case(name: str, repeats: int = 5) -> dict:
    from .sim.run import simulate

    from .errors import SimulationError

    sc = _scenario(name)
    simulate(_scenario(name, duration=min(1.0, sc.duration)))  # warm-up: compile or load kernels
    walls, cpus, setups, steps = [], [], [], 0
    diverged = ""
    for _ in range(max(1, repeats)):
        t0 = time.perf_counter()
        try:
            r = simulate(sc)
        except SimulationError as e:
            # A case that diverges still reports what it cost up to then, and says so.
            r, diverged = e.result, f"diverged at t = {e.time:.3f} s in {e.body}"
        total = time.perf_counter() - t0
        walls.append(r.stats["run_wall_time"])
        cpus.append(r.stats["run_cpu_time"])
        setups.append(total - r.stats["run_wall_time"])
        steps = r.stats["steps"]
    wall = statistics.median(walls)
    dt = r.meta["step"]
    sim_time = steps * dt
    terrain = sc.terrain.type + (f" class {sc.terrain.road_class}" if sc.terrain.type == "iso8608" else "")
    return {"case": name, "vehicle": sc.vehicle.name, "track_model": sc.track_model, "terrain": terrain,
            "dt": dt, "sim_time": sim_time, "wall_time": wall, "rtf": wall / sim_time,
            "us_per_step": 1e6 * wall / steps, "setup_time": statistics.median(setups),
            "cpu_rtf": statistics.median(cpus) / sim_time, "load": os.getloadavg()[0],
            "repeats": len(walls), **({"diverged": diverged} if diverged else {})}


def cold_start(name: str) -> dict:
    """A new user's first run of case ``name`` and their second: two fresh processes on one empty
    kernel cache. Each reports its wall and CPU time to import grouser and run the case, and the
    stepping's share; the first includes compiling the kernels the case reaches, the second
    only loading them."""
    code = ("import time, resource, json; t0 = time.perf_counter(); import grouser.bench as b; "
            "from grouser.sim.run import simulate; r = simulate(b._scenario({name!r})); "
            "ru = resource.getrusage(resource.RUSAGE_SELF); "
            "print(json.dumps([time.perf_counter() - t0, ru.ru_utime + ru.ru_stime, r.stats['run_wall_time']]))")
    out = {}
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "NUMBA_CACHE_DIR": cache}
        for run in ("cold", "warm"):
            p = subprocess.run([sys.executable, "-c", code.format(name=name)], env=env, capture_output=True,
                               text=True, check=True)
            wall, cpu, stepping = json.loads(p.stdout.strip().splitlines()[-1])
            out.update({f"{run}_start": wall, f"{run}_start_cpu": cpu, f"{run}_start_stepping": stepping})
    return out


def run_bench(cases: list[str] | None = None, repeats: int = 5, cold: bool = False) -> list[dict]:
    """Run the named cases (all but NOT_DEFAULT when None); with ``cold`` add each case's ``cold_start`` (s)."""
    names = list(cases) if cases else [n for n in CASES if n not in NOT_DEFAULT]
    for n in names:
        if n not in REALTIME_CASES and n not in EXTRA_CASES:
            _scenario(n)  # validate every name before spending time
    rows = []
    for n in names:
        if n in REALTIME_CASES:
            rows.append(run_realtime_case(n))
            continue
        if n == "step_overhead":
            rows.extend(step_overhead())
            continue
        if n == "udp_round_trip":
            rows.append(udp_round_trip())
            continue
        if n == "platform_stalls":
            rows.append(platform_stalls())
            continue
        row = run_case(n, repeats)
        if cold:
            row.update(cold_start(n))
        rows.append(row)
    return rows


if __name__ == "__main__":
    print(json.dumps(run_bench(sys.argv[1:] or None), indent=2))
