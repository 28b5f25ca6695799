"""Step-size convergence on the benchmark ride: the M113 holding 15 km/h over an ISO 8608 class D
road (seed 000's constant-speed rough-road ride), at the benchmark step and at half of it.

The benchmark step is the library ride scenario's (m113_iso_d: 1 ms). Halving it must change
the ride statistics by under 1 %: mean speed after the 2 s ramp, and the rms pitch (about its
mean) over the same window. Observed: ~1e-4 and ~0.4 %; between 2 ms and 1 ms the pitch changes
0.75 %, so 1 % does catch a step too coarse for the suspension's dynamics.
"""
import numpy as np
import pytest

import grouser

RAMP = 2.0


def _ride(step):
    sc = grouser.load_scenario({
        "vehicle": "m113", "track_model": "massless",
        "terrain": {"type": "iso8608", "class": "D", "seed": 1},
        "driver": {"type": "speed", "target": "15 km/h", "ramp": f"{RAMP} s"},
        "duration": 10.0, "step": step, "output_step": 0.01})
    r = grouser.simulate(sc)
    keep = r.time >= RAMP
    pitch = r["chassis.pitch"][keep]
    return np.mean(r["chassis.vel.x"][keep]), np.sqrt(np.mean((pitch - pitch.mean()) ** 2))


@pytest.fixture(scope="module")
def rides():
    step = grouser.load_scenario("m113_iso_d").step
    return _ride(step), _ride(step / 2)


def test_mean_speed_converges(rides):
    (v1, _), (v2, _) = rides
    assert v1 == pytest.approx(15 / 3.6, rel=0.01)      # and the controller holds the target
    assert v2 == pytest.approx(v1, rel=0.01)


def test_rms_pitch_converges(rides):
    (_, p1), (_, p2) = rides
    assert p1 > 1e-3                                     # class D does pitch the hull (~0.7 deg)
    assert p2 == pytest.approx(p1, rel=0.01)
