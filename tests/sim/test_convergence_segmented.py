"""Step-size convergence of issue 3's benchmark cases (grouser.bench.CASES): the planar hsv50 of
seed 000 and the 3-D M113 with both segmented tracks, each holding 15 km/h over an ISO 8608
class D road at its benchmark step and at half of it.

Halving the step must change the mean speed, the rms pitch and the peak tensioner force by
under 2 % (issue 3). On the bench cases' road it does; on other roads the peak does not (the
last test). The runs are the bench cases' own (the M113's 20 s) or seed 000's (the
hsv50's 35 s): over a few seconds the statistics of a rough-road ride move by a few per cent
with any perturbation. They are taken after the 2 s speed ramp.
"""
import numpy as np
import pytest

import grouser
from grouser.bench import CASES

RAMP = 2.0


def _ride(case, step, duration, seed=None):
    d = dict(CASES[case])
    if seed is not None:
        d["terrain"] = dict(d["terrain"], seed=seed)
    r = grouser.simulate(grouser.load_scenario(d, step=step, duration=duration))
    keep = r.time >= RAMP
    pitch = r["chassis.pitch"][keep]
    return (np.mean(r["chassis.vel.x"][keep]), np.sqrt(np.mean((pitch - pitch.mean()) ** 2)),
            np.max(r["left.tensioner.force"][keep]))


@pytest.mark.parametrize("case, duration", [("hsv50_ride_segmented", 35.0), ("m113_iso_d_segmented", 20.0)])
def test_halving_the_step_changes_the_ride_by_under_2_percent(case, duration):
    step = CASES[case]["step"]
    (v1, p1, f1), (v2, p2, f2) = _ride(case, step, duration), _ride(case, step / 2, duration)
    assert v1 == pytest.approx(15 / 3.6, rel=0.03)
    assert p1 > 1e-3
    assert v2 == pytest.approx(v1, rel=0.02)
    assert p2 == pytest.approx(p1, rel=0.02)
    assert f2 == pytest.approx(f1, rel=0.02)


@pytest.mark.xfail(strict=True, reason=(
    "segmented track: the peak tensioner force is not converged in general: on three other class "
    "D roads (seeds 2-4) halving the hsv50's step moves it by 11.5, 5.6 and 8.7 % (the M113's "
    "by 5.6, 3.9 and 5.7 %) while mean speed moves under 0.03 % and rms pitch 0.5-2.4 %; on the "
    "bench's road (seed 1) it moves under 2 %. The peak of a 35 s rough-road ride is one sample "
    "of a chaotic response: its extremes shift with any perturbation"))
@pytest.mark.parametrize("seed", [2, 3, 4])
def test_the_peak_tension_is_converged_on_other_roads(seed):
    case = "hsv50_ride_segmented"
    step = CASES[case]["step"]
    f1 = _ride(case, step, 35.0, seed)[2]
    f2 = _ride(case, step / 2, 35.0, seed)[2]
    assert f2 == pytest.approx(f1, rel=0.02)
