"""The massless track's static pre-tension (track.massless.pretension, build/compile.py
``pretension_pulls``): the belt's tension T pulls each wheel it wraps by T (d_out - d_in), a
self-equilibrated set on the running gear. Parked, it moves load between the road wheels and
leaves their sum alone."""
import numpy as np
import pytest

import grouser
from grouser.track.massless import pretension_pulls
from grouser.spec.io import load_vehicle

T = 20e3


@pytest.mark.parametrize("name", ["m113", "hsv50", "farm40"])
def test_pulls_are_self_equilibrated_and_each_is_at_most_twice_the_tension(name):
    a = load_vehicle(name, overrides={"tracks.left.track.massless.pretension": T}).tracks.left
    pulls = pretension_pulls(a)
    fx = sum(p[0] for p in pulls.values())
    fz = sum(p[1] for p in pulls.values())
    # Unit directions round a closed belt sum to zero: so do the pulls (to rounding of T).
    assert abs(fx) < 1e-9 * T and abs(fz) < 1e-9 * T
    assert max(np.hypot(*p) for p in pulls.values()) <= 2 * T * (1 + 1e-12)
    # The sprocket and the idler are pulled into the belt (towards each other along x).
    assert pulls["sprocket"][0] * pulls["idler"][0] < 0


def test_left_out_there_is_no_pull():
    assert pretension_pulls(load_vehicle("m113").tracks.left) == {}


def test_parked_the_tension_moves_load_off_the_end_wheels_and_keeps_the_sum():
    def loads(pre):
        ov = {f"vehicle.tracks.{s}.track.massless.pretension": pre for s in ("left", "right")} if pre else {}
        r = grouser.simulate(grouser.load_scenario(
            {"vehicle": "m113", "track_model": "massless", "terrain": {"type": "plane"},
             "driver": {"type": "none"}, "duration": 0.3, "step": 0.002}, overrides=ov))
        return np.array([r[f"left.roadwheel{k}.load"][-1] for k in range(1, 6)])

    free, pulled = loads(0.0), loads(T)
    # The ground carries the weight either way (the pulls are internal): within 0.5 %.
    assert pulled.sum() == pytest.approx(free.sum(), rel=0.005)
    # The ramps' tension lifts the first and last road wheels off the ground...
    assert pulled[0] < free[0] and pulled[-1] < free[-1]
    # ... and the sprocket's and idler's pull down on the hull goes to the inner wheels.
    assert pulled[1:-1].sum() > free[1:-1].sum()
