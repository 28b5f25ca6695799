"""Step-size convergence on the benchmark ride: the M113 holding 15 km/h over an ISO 8608 class D
road (seed 000's constant-speed rough-road ride), at the benchmark step and at half of it.

The scenario and step are the benchmark case's (grouser.bench.CASES["m113_iso_d_massless"],
issue 2's speed target is measured there). Halving the step must change the ride statistics by
under 1 %: mean speed after the 2 s ramp, and the rms pitch (about its mean) over the same
window. Observed at 6 ms: ~3e-6 and ~0.4 %; at 7.5 ms the pitch already moves 2 %, so 1 % does
catch a step too coarse for the suspension's dynamics.
"""
import numpy as np
import pytest

import grouser
from grouser.bench import CASES

RAMP = 2.0


CASE = CASES["m113_iso_d_massless"]


def _ride(step):
    r = grouser.simulate(grouser.load_scenario(dict(CASE), step=step))
    keep = r.time >= RAMP
    pitch = r["chassis.pitch"][keep]
    return np.mean(r["chassis.vel.x"][keep]), np.sqrt(np.mean((pitch - pitch.mean()) ** 2))


@pytest.fixture(scope="module")
def rides():
    return _ride(CASE["step"]), _ride(CASE["step"] / 2)


def test_mean_speed_converges(rides):
    (v1, _), (v2, _) = rides
    assert v1 == pytest.approx(15 / 3.6, rel=0.01)      # and the controller holds the target
    assert v2 == pytest.approx(v1, rel=0.01)


def test_rms_pitch_converges(rides):
    (_, p1), (_, p2) = rides
    assert p1 > 1e-3                                     # class D does pitch the hull (~0.7 deg)
    assert p2 == pytest.approx(p1, rel=0.01)
