"""A made-up but plausible Result (an M113-sized vehicle accelerating into a gentle left turn), built
from closed-form signals without the engine: for tests of I/O, plots and animation, and for trying
the analysis tools before a real run exists.

Speed follows v(t) = V (1 - exp(-t / tau)) and yaw rate r(t) = R (1 - exp(-t / tau)); the path is
their integral (trapezoid rule). Suspension, loads and torques are small sinusoids about the
static values. The numbers are not physics; their shapes and units are those of a real run.
"""
from __future__ import annotations

import numpy as np

from .frames import quat_from_euler, rotate, to_world
from .result import Result

# M113-like layout in the hull frame (x forward, y left, z up; origin at the sprocket axle).
_WHEEL_X = (-0.655, -1.322, -1.989, -2.656, -3.322)
_WHEEL_Z, _WHEEL_R, _WHEEL_W = -0.215, 0.305, 0.181
_SPROCKET = (0.0, 0.0, 0.2605)
_IDLER = (-3.95, -0.12, 0.255)
_TRACK_Y = 1.0795
_HULL_BOX = [-4.4, 0.45, -1.35, 1.35, -0.25, 1.55]
_MASS, _G = 11000.0, 9.81


def synthetic_result(duration: float = 4.0, output_step: float = 0.02, speed: float = 4.0,
                     yaw_rate: float = 0.15, tau: float = 1.0) -> Result:
    """Result of ``duration`` s sampled every ``output_step`` s; ``speed`` (m/s) and ``yaw_rate``
    (rad/s) are the values approached with time constant ``tau`` (s)."""
    t = np.arange(round(duration / output_step) + 1) * output_step
    ramp = 1.0 - np.exp(-t / tau)
    v, r = speed * ramp, yaw_rate * ramp
    yaw = _integral(r, t)
    x, y = _integral(v * np.cos(yaw), t), _integral(v * np.sin(yaw), t)
    z = 0.52 + 0.01 * np.sin(2 * np.pi * 1.3 * t)
    pitch = -0.02 * ramp + 0.01 * np.sin(2 * np.pi * 0.9 * t)
    roll = 0.004 * np.sin(2 * np.pi * 0.7 * t)
    chassis = np.column_stack([x, y, z, quat_from_euler(roll, pitch, yaw)])

    data = {"chassis.pos.x": x, "chassis.pos.y": y, "chassis.pos.z": z, "chassis.vel.x": v,
            "chassis.acc.z": -0.01 * (2 * np.pi * 1.3) ** 2 * np.sin(2 * np.pi * 1.3 * t),
            "chassis.pitch": pitch, "chassis.roll": roll, "chassis.yaw": yaw}
    poses = {"chassis": chassis}
    bodies = {"chassis": {"kind": "hull", "box": list(_HULL_BOX)}}
    # Suspension travel is along the hull's z axis.
    up = rotate(chassis[:, 3:], np.array([[0.0, 0.0, 1.0]]))[:, 0, :]
    for k, side in enumerate(("left", "right")):
        sy = _TRACK_Y if side == "left" else -_TRACK_Y
        wheels = {f"{side}.sprocket": (_SPROCKET[0], _SPROCKET[1], _SPROCKET[2], 0.0),
                  f"{side}.idler": (_IDLER[0], _IDLER[1], _IDLER[2], 0.0)}
        for i, wx in enumerate(_WHEEL_X, start=1):
            phase = 0.8 * i + np.pi * k
            bob = 0.02 * np.sin(2 * np.pi * 1.1 * t + phase)
            wheels[f"{side}.roadwheel{i}"] = (wx, _WHEEL_Z, _WHEEL_R, bob)
            data[f"{side}.roadwheel{i}.load"] = _MASS * _G / 10 * (1 + 0.2 * np.sin(2 * np.pi * 1.1 * t + phase))
            data[f"{side}.arm{i}.angle"] = bob / 0.318
        for name, (bx, bz, radius, bob) in wheels.items():
            pos = to_world(chassis, np.array([[bx, sy, bz]]))[:, 0, :] + up * np.reshape(bob, (-1, 1))
            poses[name] = np.column_stack([pos, chassis[:, 3:]])
            bodies[name] = {"kind": "wheel", "radius": radius, "width": _WHEEL_W, "side": side}
            if ".roadwheel" in name:
                data[f"{name}.pos.z"] = pos[:, 2]
        turn = 1.0 if side == "right" else -1.0
        data[f"{side}.tensioner.force"] = 2.0e4 + 3.0e3 * ramp + 5e2 * np.sin(2 * np.pi * 0.5 * t + k)
        data[f"{side}.sprocket.torque"] = 4.0e3 * np.exp(-t / tau) + 1.5e3 + turn * 8e2 * ramp
        data[f"{side}.sprocket.speed"] = v / (_SPROCKET[2] + 0.06) * (1 + 0.05 * turn * ramp)
        data[f"{side}.track.speed"] = data[f"{side}.sprocket.speed"] * (_SPROCKET[2] + 0.06)
        data[f"{side}.slip"] = 0.05 * np.exp(-t / tau) + 0.02 * ramp * (1 + turn * 0.5)

    gx = np.linspace(-10.0, float(x.max()) + 10.0, 400)
    steps = round(duration / 0.001)
    return Result(
        t, data, poses=poses, bodies=bodies,
        scenario={"name": "synthetic", "vehicle": "m113-like", "duration": duration},
        meta={"grouser": "synthetic", "track_model": "synthetic", "step": 0.001, "output_step": output_step,
              "vehicle": "m113-like", "created": "1970-01-01T00:00:00+00:00"},
        stats={"wall_time": 0.25 * duration, "sim_time": duration, "steps": steps, "rtf": 0.25,
               "us_per_step": 0.25 * duration / steps * 1e6},
        warnings=["synthetic result: closed-form signals, not a simulation"],
        ground={"x": gx, "z": np.zeros_like(gx)},
    )


def _integral(f, t) -> np.ndarray:
    return np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(t))])
