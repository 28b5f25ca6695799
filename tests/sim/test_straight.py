"""Straight runs go straight: with equal sprocket speeds on flat ground a mirrored vehicle keeps
its heading, on every track model, the reduced presets, the band and the partial track included
(issue 17, item 6). By symmetry its yaw moment is zero; what
is left is rounding, so the yaw rate bound, 1e-5 rad/s (a 36 m circle's worth of heading error
per hour, 2e-4 of the hsv50's pivot rate), is loose by many orders on the wheeled and massless
models (they reach 1e-16 to 1e-11) and holds the segmented chain to its rounding too.

The segmented chain is held tighter. Its steel shoes rattle on the rollers and the sprocket, and
that motion is chaotic: a difference between the two chains grows ten-fold every ~0.1 s, so the
1e-14 m that one running sum over both sides left after settling reached the hull's yaw at 1.5 s
and saturated, at 1e-4 rad/s, past 2 s. The kernels now sum each side apart and add the two last
(sim/step.py running_gear_forces, chassis/dynamics.py articulated_accelerations) and take the
right shoes' ground points in the mirror order of the left's (segmented/forces.py), so a mirrored
state's forces cancel exactly in the lateral force, roll and yaw, and the state stays its own
mirror image bit for bit: the hull's lateral offset, roll and yaw are 0.0 for the whole run. The
bound, 1e-12 rad/s, holds that: any rounding asymmetry, grown 1e50-fold over the 5 s, would
reach 1e-4.
"""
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
    # 10 km/h, as issue 17 drove the hsv50, for as long as the other models.
    r = _run(vehicle, "segmented", 5.0, 10 / 3.6)
    assert r["chassis.vel.x"][-1] > 2.0
    assert np.abs(r["chassis.angvel.z"]).max() < 1e-12
    assert np.abs(r["chassis.angvel.x"]).max() < 1e-12
    assert np.abs(r["chassis.pos.y"]).max() < 1e-12


def test_the_mirrored_m113_s_chain_keeps_its_heading_on_the_speed_driver():
    # The M113 made mirrored (its right side the left's image, not staggered), driven as
    # docs/how-to/drivers.md drives it: 15 km/h on the speed driver from a rolling start. Its
    # shoes roll on the ground at every point across them, where the hsv50's sit flat; the right
    # side's ground points are summed in the mirror order of the left's (track/segmented/forces.py
    # ground_contacts), without which this turned by 1e-16 a step, and 0.024 rad in 10 s.
    v = vehicle_dict("m113")
    v["tracks"]["right"] = "mirror"
    r = grouser.simulate(grouser.load_scenario(dict(
        vehicle=v, track_model="segmented", terrain={"type": "plane"},
        driver={"type": "speed", "target": "15 km/h"}, initial={"speed": "15 km/h"}, duration=5.0,
        output_step=0.01)))
    assert r["chassis.vel.x"][-1] > 4.0
    assert np.abs(r["chassis.angvel.z"]).max() < 1e-12
    assert np.abs(r["chassis.pos.y"]).max() < 1e-12
