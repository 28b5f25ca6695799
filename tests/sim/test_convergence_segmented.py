"""Step-size convergence of issue 3's benchmark cases (grouser.bench.CASES): the planar hsv50 of
seed 000 and the 3-D M113 with both segmented tracks, each holding 15 km/h over an ISO 8608
class D road at its benchmark step and at half of it.

Halving the step must change the mean speed, the rms pitch and the peak tensioner force by
under 2 % (issue 3). The peak is taken from the force recorded every millisecond: the bench's
20 ms output samples a force that carries the shoes' 24 Hz passing and its harmonics, and its
largest sample is a matter of where the samples fall. Statistics are taken after the 2 s speed
ramp, over the bench's 20 s (M113) or seed 000's 35 s (hsv50).

The M113 converges at its bench step, 0.1 ms, on every road tried (at 0.4 ms, where its ride has
long converged, its tensioner's peaks ran 5-8 % high). The hsv50's peak on one road scatters by
2-3 % under any perturbation (the slack the top run carries between its rollers wanders from
span to span), so its peak is checked as a mean over rides whose hull masses differ by 0.01-0.04 %.
"""
import numpy as np
import pytest

import grouser
from grouser.bench import CASES

RAMP = 2.0


def _ride(case, step, duration, seed=None, hull_mass_scale=None):
    d = dict(CASES[case])
    if seed is not None:
        d["terrain"] = dict(d["terrain"], seed=seed)
    overrides = {}
    if hull_mass_scale is not None:
        m = grouser.load_vehicle(d["vehicle"]).hull.mass
        overrides["vehicle.hull.mass"] = m * hull_mass_scale
    r = grouser.simulate(grouser.load_scenario(d, step=step, duration=duration, output_step=0.001,
                                               overrides=overrides))
    keep = r.time >= RAMP
    pitch = r["chassis.pitch"][keep]
    return (np.mean(r["chassis.vel.x"][keep]), np.sqrt(np.mean((pitch - pitch.mean()) ** 2)),
            np.max(r["left.tensioner.force"][keep]))


def _assert_converged(case, step, duration, seed=None):
    (v1, p1, f1), (v2, p2, f2) = _ride(case, step, duration, seed), _ride(case, step / 2, duration, seed)
    assert v1 == pytest.approx(15 / 3.6, rel=0.03)
    assert p1 > 1e-3
    assert v2 == pytest.approx(v1, rel=0.02)
    assert p2 == pytest.approx(p1, rel=0.02)
    assert f2 == pytest.approx(f1, rel=0.02)


def test_m113_halving_the_bench_step_changes_the_ride_and_the_peak_tension_by_under_2_percent():
    # Measured on the bench's road: mean speed 0.00 %, rms pitch -0.4 %, peak -0.6 %.
    _assert_converged("m113_iso_d_segmented", CASES["m113_iso_d_segmented"]["step"], 20.0)


@pytest.mark.parametrize("seed", [2, 4])
def test_m113_is_converged_on_other_roads_too(seed):
    # Measured: peak +0.5 and +0.05 %, rms pitch +0.7 and +0.1 %.
    _assert_converged("m113_iso_d_segmented", CASES["m113_iso_d_segmented"]["step"], 20.0, seed)


def test_hsv50_ride_is_converged_at_the_bench_step():
    case = "hsv50_ride_segmented"
    step = CASES[case]["step"]
    (v1, p1, _), (v2, p2, _) = _ride(case, step, 35.0), _ride(case, step / 2, 35.0)
    assert v1 == pytest.approx(15 / 3.6, rel=0.03)
    assert v2 == pytest.approx(v1, rel=0.02)
    assert p2 == pytest.approx(p1, rel=0.02)


def test_hsv50_peak_tension_is_converged_at_the_bench_step():
    # One ride's peak scatters by 2-3 % under any perturbation (a 0.01 % change of the hull's
    # mass moves it that much), so the converged quantity is the peak's mean over rides: eight
    # rides whose hull masses differ by up to 0.04 %. Measured: 60.45 kN at 0.33 ms, 60.33 kN at
    # 0.165 ms (-0.2 %; with eq. 5.1's d_max at 1 mm instead of 0.2 mm, -5.6 %).
    case = "hsv50_ride_segmented"
    step = CASES[case]["step"]
    scales = (1.0, 1.0001, 0.9999, 1.0002, 0.9998, 1.0003, 0.9997, 1.0004)
    f1 = np.mean([_ride(case, step, 35.0, hull_mass_scale=s)[2] for s in scales])
    f2 = np.mean([_ride(case, step / 2, 35.0, hull_mass_scale=s)[2] for s in scales])
    assert f2 == pytest.approx(f1, rel=0.02)
