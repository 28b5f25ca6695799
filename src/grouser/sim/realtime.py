"""A Simulation paced to the wall clock (``grouser realtime``; grouser issue 12 item 2).

Time is cut into frames of ``period`` seconds. Frame k brings the simulation to (k + 1) period:
it reads the inputs that arrived (UDP), runs as many engine steps as fit (period / step; where
the period is not a whole number of steps, the count varies by one so simulated time never drifts
from the wall clock), then waits for its deadline, t0 + (k + 1) period: it sleeps until
``spin`` before it, then spins on the clock. At the deadline it sends its outputs (UDP) and the
next frame begins. Deadlines are absolute: a late frame does not push the later ones back, the
loop catches up when it can.

Measured per frame: its *lateness*, how long after its deadline the frame was released (0 to a
few microseconds when the frame's computing fits, the whole overshoot when it does not), and
its *overrun*, a frame whose computing finished after its deadline. ``rtf`` = wall time /
simulated time as in ``grouser bench`` (1.0 when the pacing holds).

Whose overrun: each frame's computing is timed twice, on the wall clock and on the thread's CPU
clock (``time.thread_time``), which leaves out the time the thread was off its core. An overrun
whose frame needed less CPU than its period (``overruns_platform``) is one the machine made: the
frame's work fitted, but the core was taken during it, or the frame began late because it was
taken before (frames after a stall run back to back to catch up, each past its deadline; a run of
overruns with one frame over its period in CPU is counted the loop's own, whole). Under
SCHED_FIFO no ordinary process can take the core, so what is left is interrupts and, on a
virtual machine, the hypervisor running another guest on the physical core: its *steal* time,
which Linux counts in /proc/stat (``steal``, the machine's stolen CPU seconds during the loop,
summed over its CPUs; None where there is no /proc/stat).

What is guaranteed: soft real time. On a general-purpose OS the scheduler, other processes,
interrupts and Python's garbage collector can take the core for longer than a frame; the loop
counts such frames and goes on. What helps: a core to itself (``taskset``/``isolcpus``), a
real-time kernel (PREEMPT_RT), a frequency governor fixed at ``performance``, and the
real-time scheduling class: ``priority`` (``--priority`` on the command line) runs the loop under
SCHED_FIFO at that priority, so no ordinary process can take the core while a frame computes
(measured on this project's 2-core VM: the massless M113's overruns fell from 85 to 2-33 per
15 000 frames, its lateness p99 from 0.31 to 0.01-0.05 ms). It needs root or CAP_SYS_NICE; where
it is refused the loop runs as before and the stats say why. A frame that never sleeps cannot
lock the machine up: Linux lets real-time tasks have 95 % of a core (``sched_rt_runtime_us``), and
the loop sleeps in every frame that fits. The collector is paused during the loop
(``gc.disable``): nothing in it makes reference cycles.
"""
from __future__ import annotations

import gc
import math
import os
import time as _time

import numpy as np

from ..errors import SpecError

SPIN = 3e-4          # s before a deadline where sleeping stops and spinning starts
STATUS_EVERY = 0.5   # s of wall time between status reports


def run_realtime(sim, period: float = 1e-3, duration: float | None = None, link=None, status=None,
                 spin: float = SPIN, slack=None, priority: int | None = None) -> dict:
    """Run ``sim`` (a grouser.Simulation) paced to the wall clock for ``duration`` simulated
    seconds (default: the scenario's), ``period`` seconds a frame. ``link`` (hil/udp.UdpLink)
    exchanges packets each frame; ``status(stats)`` is called about every STATUS_EVERY s, in
    a frame's slack. ``slack(k, deadline, overruns)`` (the console, console/server.py) is called
    every frame after its steps, to do its own work before ``deadline - spin``; that work counts
    in the frame's compute time and overruns, and a true return ends the loop (the stats say
    ``stopped``). ``priority`` (1-99) runs the loop under SCHED_FIFO and puts the thread's
    policy back afterwards; the stats' ``scheduling`` says what it ran under. Ctrl-C
    (KeyboardInterrupt) ends the loop cleanly: the stats say ``interrupted``. Returns the stats
    (module docstring; times in s)."""
    if not (isinstance(period, (int, float)) and math.isfinite(period) and period > 0):
        raise SpecError("--period", period, "a frame period > 0 s, e.g. '1 ms'")
    if period < sim.dt:
        raise SpecError("--period", period, f"at least one engine step ({sim.dt:g} s)")
    duration = sim.scenario.duration if duration is None else duration
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration > 0):
        raise SpecError("--duration", duration, "a duration > 0 s")
    check_priority(priority)
    nframes = max(1, int(round(duration / period)))
    lateness = np.zeros(nframes)
    compute = np.zeros(nframes)
    compute_cpu = np.zeros(nframes)
    steps0 = sim._steps
    per_step = period / sim.dt
    dt = sim.dt
    clock = _time.perf_counter
    cpu_clock = _time.thread_time
    sleep = _time.sleep
    overruns = own = 0
    # A run of consecutive overruns is the loop's own if one of its frames needed more CPU than
    # its period (the others were catching up after it), else the machine's.
    chain, chain_own = 0, False
    frames = 0
    interrupted = stopped = False
    gc_was = gc.isenabled()
    restore, scheduling = _enter_fifo(priority)
    gc.disable()
    steal0 = steal_seconds()
    t0 = clock()
    next_status = t0 + STATUS_EVERY
    status_cost = 0.5 * period
    try:
        for k in range(nframes):
            deadline = t0 + (k + 1) * period
            start = clock()
            start_cpu = cpu_clock()
            if link is not None:
                link.receive()
            # Steps to bring the simulation to (k + 1) period; the 1e-9 keeps a whole ratio whole.
            target = int(math.floor((k + 1) * per_step + 1e-9))
            n = steps0 + target - sim._steps
            if n > 0:
                sim.advance(n)
            if slack is not None and slack(k, deadline, overruns):
                stopped = True
                break
            done = clock()
            compute[k] = done - start
            compute_cpu[k] = cpu_clock() - start_cpu
            if done > deadline:
                overruns += 1
                chain += 1
                chain_own = chain_own or compute_cpu[k] > period
            else:
                if chain:
                    own += chain if chain_own else 0
                    chain, chain_own = 0, False
                # A status report only where the frame's slack holds what the last one cost.
                if status is not None and done >= next_status and deadline - done > status_cost + spin:
                    status(_stats(sim, period, frames, overruns, lateness, compute, t0, done, steps0, dt, link))
                    now = clock()
                    status_cost = now - done
                    next_status = now + STATUS_EVERY
                rest = deadline - clock() - spin
                if rest > 0:
                    sleep(rest)
                while clock() < deadline:
                    pass
            lateness[k] = clock() - deadline
            frames = k + 1
            if link is not None:
                link.send()
    except KeyboardInterrupt:
        interrupted = True
    finally:
        if gc_was:
            gc.enable()
        restore()
    stats = _stats(sim, period, frames, overruns, lateness, compute, t0, clock(), steps0, dt, link)
    steal1 = steal_seconds()
    own += chain if chain_own else 0
    stats["overruns_platform"] = max(0, overruns - own)
    stats["compute_cpu_p99"] = float(np.percentile(compute_cpu[:frames], 99)) if frames else float("nan")
    stats["steal"] = None if steal0 is None or steal1 is None else steal1 - steal0
    stats["interrupted"] = interrupted
    stats["stopped"] = stopped
    stats["scheduling"] = scheduling
    return stats


def steal_seconds() -> float | None:
    """CPU seconds the hypervisor has stolen from this machine since boot, summed over its
    CPUs (/proc/stat's ``steal``, in USER_HZ ticks); None where it cannot be read."""
    try:
        with open("/proc/stat") as f:
            fields = f.readline().split()
        return int(fields[8]) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return None


def check_priority(priority) -> None:
    """A SpecError unless ``priority`` is None or a SCHED_FIFO priority (1-99 on Linux)."""
    if priority is None:
        return
    lo, hi = ((os.sched_get_priority_min(os.SCHED_FIFO), os.sched_get_priority_max(os.SCHED_FIFO))
              if hasattr(os, "SCHED_FIFO") else (1, 99))
    if isinstance(priority, bool) or not isinstance(priority, int) or not lo <= priority <= hi:
        raise SpecError("--priority", priority, f"a SCHED_FIFO priority, an integer {lo}-{hi}")


def _enter_fifo(priority: int | None):
    """Switch this thread to SCHED_FIFO at ``priority``; returns (a function that puts the old
    policy back, a line saying what the loop runs under)."""
    if priority is None:
        return (lambda: None), "normal (no --priority)"
    if not hasattr(os, "sched_setscheduler"):
        return (lambda: None), f"normal (SCHED_FIFO {priority} asked; this OS has no sched_setscheduler)"
    policy, param = os.sched_getscheduler(0), os.sched_getparam(0)
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))
    except OSError as err:
        return (lambda: None), (f"normal (SCHED_FIFO {priority} refused: {err.strerror}; it needs root, "
                                "CAP_SYS_NICE or an rtprio limit, `ulimit -r`)")
    return (lambda: os.sched_setscheduler(0, policy, param)), f"SCHED_FIFO {priority}"


def _stats(sim, period, frames, overruns, lateness, compute, t0, now, steps0, dt, link) -> dict:
    late = lateness[:frames]
    busy = compute[:frames]
    sim_time = (sim._steps - steps0) * dt
    q = (lambda a, p: float(np.percentile(a, p))) if frames else (lambda a, p: float("nan"))
    out = {"frames": frames, "period": period, "overruns": overruns,
           "lateness_p50": q(late, 50), "lateness_p99": q(late, 99),
           "lateness_max": float(late.max()) if frames else float("nan"),
           "rtf": (now - t0) / sim_time if sim_time > 0 else float("nan"),
           "sim_time": sim_time, "wall_time": now - t0, "steps": sim._steps - steps0,
           "compute_p50": q(busy, 50), "compute_p99": q(busy, 99),
           "compute_max": float(busy.max()) if frames else float("nan"),
           "load_average": os.getloadavg()[0]}
    if link is not None:
        out["udp"] = dict(link.counts)
    return out
