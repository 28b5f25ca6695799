"""Driver inputs from the spec: every profile (constant, ramp, table) becomes a (time, value)
table per side that the drive kernel interpolates (sim/drive.py); the heading hold's gains and
held heading, and the path follower's polyline, as arrays and numbers."""
from __future__ import annotations

import numpy as np

from ..spec.driver import SpeedControl, profile_points
from ..model.arrays import Inputs

KINDS = {"none": 0, "sprocket_speed": 1, "sprocket_torque": 2, "speed": 3, "path": 4}


def driver_inputs(scenario) -> Inputs:
    d = scenario.driver
    kind = KINDS[d.type]
    if kind in (1, 2):
        rows = [profile_points(d.left, d.ramp), profile_points(d.right, d.ramp)]
        if scenario.planar:
            rows[1] = rows[0]
    elif kind == 3:
        rows = [profile_points(d.target, d.ramp)] * 2
    elif kind == 4:
        rows = [profile_points(d.speed, d.ramp)] * 2
    else:
        rows = [[(0.0, 0.0)], [(0.0, 0.0)]]
    m = max(len(r) for r in rows)
    t = np.zeros((2, m))
    v = np.zeros((2, m))
    for s, r in enumerate(rows):
        t[s, :len(r)] = [p[0] for p in r]
        v[s, :len(r)] = [p[1] for p in r]
    # Gains of the speed controller; a driver of another kind carries the controller's defaults,
    # for a speed target given live (grouser.Simulation.step) to have a controller to drive.
    gains = d if kind in (3, 4) else SpeedControl.model_construct()
    hold = getattr(d, "heading_hold", None) if kind == 3 else None
    extra = {}
    if hold is not None:
        extra.update(hold=1, heading=float(scenario.initial.yaw if hold.heading is None else hold.heading),
                     hold_kp=float(hold.gain), hold_ki=float(hold.integral_gain))
    if kind == 4:
        extra.update(path=np.array(d.path, float).reshape(-1, 2), path_closed=int(d.closed),
                     look_ahead=float(d.look_ahead))
    return Inputs(kind=kind, t=t, v=v, n=np.array([len(rows[0]), len(rows[1])], np.int64),
                  kp=float(gains.gain), ki=float(gains.integral_gain),
                  integral_limit=5.0, yaw_rate=float(getattr(d, "yaw_rate", 0.0)), **extra)
