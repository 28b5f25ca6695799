"""Straight runs go straight: with equal sprocket speeds on flat ground a mirrored vehicle keeps
its heading, on every track model, the reduced presets, the band and the partial track included
(issue 17, item 6). By symmetry its yaw moment is zero; what
is left is rounding, so the yaw rate bound, 1e-5 rad/s (a 36 m circle's worth of heading error
per hour, 2e-4 of the hsv50's pivot rate), is loose by many orders on the wheeled and massless
models (they reach 1e-16 to 1e-11) and holds the segmented chain to its rounding too.

The segmented runs are 1.5 s: the hsv50's steel chain rattles on its rollers and sprocket, and
that motion is chaotic, so a difference between the chains grows ten-fold every ~0.1 s at any
step; from the 1e-14 m that rounding leaves after settling it reaches the hull's yaw (2e-9
rad/s) at 1.5 s and saturates, at 1e-4 rad/s, past 2 s (docs/how-to/drivers.md, "Why the M113
drifts"). The mirrored farm40's rubber band and the others' chains hold 1e-13."""
import numpy as np
import pytest

import grouser
from grouser.spec.derived import track_speed_radius
from grouser.spec.io import vehicle_dict

def _mirrored():
    from importlib import resources

    names = []
    for f in sorted(resources.files("grouser.library").joinpath("vehicles").iterdir()):
        if f.name.endswith(".yaml") and vehicle_dict(f.name[:-5])["tracks"]["right"] == "mirror":
            names.append(f.name[:-5])
    return names


VEHICLES = _mirrored()
YAW_RATE = 1e-5


def test_the_library_s_mirrored_vehicles_are_the_ones_the_test_drives():
    # The M113 is not mirrored (its right road wheels sit 0.085 m back); the others are.
    assert VEHICLES == ["crawler46", "farm40", "hsv50", "robot"]


def _run(vehicle, model, duration, speed):
    sc0 = grouser.load_scenario(dict(vehicle=vehicle, track_model=model, duration=0.1))
    w = speed / track_speed_radius(sc0.vehicle.tracks.left)
    return grouser.simulate(grouser.load_scenario(dict(
        vehicle=vehicle, track_model=model, terrain={"type": "plane"},
        driver={"type": "sprocket_speed", "left": w, "right": w, "ramp": 0.5}, duration=duration,
        output_step=0.01)))


@pytest.mark.parametrize("model", ["wheeled", "m1", "m2", "m3", "massless", "band", "partial"])
@pytest.mark.parametrize("vehicle", VEHICLES)
def test_equal_sprocket_speeds_keep_the_heading(vehicle, model):
    if model == "m1" and any(w["suspension"]["type"] == "rigid" for w in vehicle_dict(vehicle)["tracks"]["left"]["roadwheels"]):
        # M1's one wheel stands for the side's suspensions, which rigid wheels have not: refused.
        with pytest.raises(grouser.SpecError):
            _run(vehicle, model, 5.0, 2.0)
        return
    r = _run(vehicle, model, 5.0, 2.0)
    assert r["chassis.vel.x"][-1] > 1.5              # it drives: the test is not of a parked vehicle
    assert np.abs(r["chassis.angvel.z"]).max() < YAW_RATE
    # Turning at most YAW_RATE, it is off its line by at most v YAW_RATE t^2 / 2 (here doubled).
    assert abs(r["chassis.pos.y"][-1]) < 2.0 * YAW_RATE * 5.0 ** 2


@pytest.mark.parametrize("vehicle", VEHICLES)
def test_equal_sprocket_speeds_keep_the_segmented_chain_s_heading(vehicle):
    # 10 km/h, as issue 17 drove the hsv50.
    r = _run(vehicle, "segmented", 1.5, 10 / 3.6)
    assert r["chassis.vel.x"][-1] > 2.0
    assert np.abs(r["chassis.angvel.z"]).max() < YAW_RATE
