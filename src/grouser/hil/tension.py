"""Seed 000's tension-controller loop (Kim et al., "Real-time simulation of a high speed multibody
tracked vehicle": the real-time model exists to test a hydraulic track-tension adjuster's
controller in the loop, its Fig. 6): the planar hsv50 with a hydraulic adjuster on its idler arm,
at 15 km/h over a rough road, paced to the wall clock (sim/realtime.py); an outside controller
process reads the adjuster force from the model's UDP packets (hil/udp.py) and sends back the
adjuster's set-point, a PI law holding the force that gives the track a pre-tension of 10 % of
the vehicle's weight (the paper's section 3.2: "10 percent of the tracked vehicle weight is
usually used as pre-tension").

The force target follows from the idler's geometry: the adjuster pushes along the arm's tangent
and the two spans leaving the idler pull it along the difference of their directions, so
F = T |pull . along| (tests/spec/test_library.py ``_track_tension`` reads the same geometry the
other way). Without the controller the set-point is held at that force; with it, the set-point
moves so the measured force stays there while the oil column (a stiff spring about the set
position) and the chain's motion push it about.

    python -m grouser.hil.tension --controller --listen 25002 --model 127.0.0.1:25001 --target 9e4

runs the controller alone; examples/hil/tension_controller.py runs the whole loop.
"""
from __future__ import annotations

import argparse
import json
import math
import socket
import subprocess
import sys
import time

import numpy as np

G = 9.81
PRETENSION = 0.10                 # of the vehicle's weight (Kim et al., section 3.2)
KP, KI = 0.5, 20.0                # 1 and 1/s: the PI on the force error (a pure force path plus
                                  # the arm's slow drift: a loop of a few tens of ms)
ADJUSTER = {"type": "hydraulic", "set_point": 9.3e4, "stiffness": 2.0e6, "damping": 2.0e4}


def scenario_data(duration: float = 35.0) -> dict:
    """The scenario: hsv50's planar half with its chain, the hydraulic adjuster, 15 km/h from a
    rolling start over an ISO 8608 class D road (the paper's Profile IV is not published)."""
    return {"name": "hsv50_tension_hil", "vehicle": "hsv50", "track_model": "segmented", "planar": True,
            "description": "hsv50 with a hydraulic tension adjuster at 15 km/h over a class D road, "
                           "the adjuster's set-point from an outside controller (Kim et al., Fig. 6)",
            "terrain": {"type": "iso8608", "class": "D", "seed": 3, "length": 300.0, "start": -20.0},
            "driver": {"type": "speed", "target": "15 km/h"}, "initial": {"speed": "15 km/h"},
            "duration": duration, "step": 0.00033, "output_step": 0.005,
            "overrides": {"vehicle.tracks.left.idler.tensioner": dict(ADJUSTER)},
            "io": {"inputs": ["left.tensioner.setpoint"], "outputs": ["left.tensioner.force"]}}


def target_force(vehicle) -> float:
    """Adjuster force (N) for a pre-tension of PRETENSION of the weight of ``vehicle``."""
    from ..spec.derived import belt_geometry, mass_properties

    a = vehicle.tracks.left
    g = belt_geometry(a)
    k = g["names"].index("idler")
    pull = np.subtract(g["directions"][k - 1], g["directions"][k])
    arm = np.subtract(a.idler.position, a.idler.mount.pivot)
    along = np.array([-arm[1], arm[0]]) / np.hypot(*arm)
    weight = mass_properties(vehicle).total_mass * G
    return float(PRETENSION * weight * abs(pull @ along))


def controller(listen: int, model: tuple[str, int], target: float, kp: float = KP, ki: float = KI,
               timeout: float = 3.0) -> dict:
    """The outside controller: answer every output packet (the adjuster force) with a set-point,
    PI on the force error; stop after ``timeout`` s without a packet."""
    from .udp import UdpClient

    client = UdpClient(listen, model)
    integral, t_prev, n = 0.0, None, 0
    try:
        while True:
            p = client.receive(timeout)
            if p is None:
                break
            _, _, t, values = p
            err = target - float(values[0])
            dt = 0.0 if t_prev is None else max(0.0, t - t_prev)
            t_prev = t
            integral += err * dt
            client.send([max(0.0, target + kp * err + ki * integral)], t)
            n += 1
    finally:
        client.close()
    return {"answered": n}


def run_loop(duration: float = 35.0, period: float = 1e-3, status=None) -> dict:
    """Both runs: without the controller (set-point held at the target, stepped as fast as it
    goes) and with it (paced to the wall clock, the controller in another process over UDP on
    127.0.0.1). Returns the adjuster force of each, the rms errors and the loop's stats."""
    import grouser
    from ..sim.realtime import run_realtime
    from .udp import UdpLink

    data = scenario_data(duration)
    sc = grouser.load_scenario(data)
    target = target_force(sc.vehicle)
    held = grouser.load_scenario({**data, "overrides": {
        "vehicle.tracks.left.idler.tensioner": {**ADJUSTER, "set_point": target}}})
    free = grouser.simulate(held)
    sim = grouser.Simulation(held)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    link = UdpLink(sim, ("127.0.0.1", 0), ("127.0.0.1", port), None, None)
    proc = subprocess.Popen([sys.executable, "-m", "grouser.hil.tension", "--controller", "--listen", str(port),
                             "--model", f"127.0.0.1:{link.port}", "--target", repr(target)],
                            stdout=subprocess.PIPE, text=True)
    try:
        # Until the controller answers (its imports take a while), without stepping.
        for _ in range(10000):
            if link.receive():
                break
            link.send()
            time.sleep(0.002)
        state = sim.save_state()
        sim.advance(1)
        sim.peek()
        sim.restore_state(state)
        stats = run_realtime(sim, period, link=link, status=status)
    finally:
        link.close()
        out, _ = proc.communicate(timeout=60)
    ctl = sim.result()
    steady = lambda r: r.time >= 1.0    # after the first second (the rolling start settles)
    rms = lambda r: float(np.sqrt(np.mean((r["left.tensioner.force"][steady(r)] - target) ** 2)))
    return {"target": target, "without": free, "with": ctl, "rms_without": rms(free), "rms_with": rms(ctl),
            "stats": stats, "controller": json.loads(out.strip().splitlines()[-1]) if out.strip() else {},
            "scenario": data}


def main(argv=None) -> None:
    from .udp import parse_address

    ap = argparse.ArgumentParser(description="the outside tension controller (PI on the adjuster force)")
    ap.add_argument("--controller", action="store_true", help="run the controller process")
    ap.add_argument("--listen", type=int, required=True)
    ap.add_argument("--model", required=True, help="HOST:PORT the model listens on")
    ap.add_argument("--target", type=float, required=True, help="adjuster force to hold, N")
    ap.add_argument("--kp", type=float, default=KP)
    ap.add_argument("--ki", type=float, default=KI)
    args = ap.parse_args(argv)
    if not math.isfinite(args.target) or args.target < 0:
        ap.error("--target: a force >= 0 N")
    print(json.dumps(controller(args.listen, parse_address(args.model, "--model"), args.target, args.kp, args.ki)))


if __name__ == "__main__":
    main()
