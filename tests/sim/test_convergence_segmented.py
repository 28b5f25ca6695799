"""Step-size convergence of issue 3's benchmark cases (grouser.bench.CASES): the planar hsv50 of
seed 000 and the 3-D M113 with both segmented tracks, each holding 15 km/h over an ISO 8608
class D road at its benchmark step and at half of it.

Halving the step must change the mean speed, the rms pitch and the peak tensioner force by
under 2 % (issue 3). The peak is taken from the force recorded every millisecond: the bench's
20 ms output samples a force that carries the shoes' 24 Hz passing and its harmonics, and its
largest sample is a matter of where the samples fall. Statistics are taken after the 2 s speed
ramp, over the bench's 20 s (M113) or seed 000's 35 s (hsv50).

The M113 converges at its bench step, 0.1 ms, on every road tried (at 0.4 ms, where its ride has
long converged, its tensioner's peaks ran 5-8 % high). The hsv50's ride converges at 0.33 ms but
its tensioner's peaks do not: they run ~5 % high there, and only at 0.165 ms (twice the bench
case's cost) are they within the scatter that any perturbation gives them (a 0.01 % change of
the hull's mass moves one road's peak by 1-2 %: the slack the top run carries between its
rollers wanders from span to span).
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
    # Measured on the bench's road: mean speed 0.00 %, rms pitch -0.8 %, peak -0.3 %.
    _assert_converged("m113_iso_d_segmented", CASES["m113_iso_d_segmented"]["step"], 20.0)


@pytest.mark.parametrize("seed", [2, 4])
def test_m113_is_converged_on_other_roads_too(seed):
    # Measured: peak +0.1 and +0.3 %, rms pitch -0.1 and -0.4 % (road 3: -0.9 and +1.7 %).
    _assert_converged("m113_iso_d_segmented", CASES["m113_iso_d_segmented"]["step"], 20.0, seed)


def test_hsv50_ride_is_converged_at_the_bench_step():
    case = "hsv50_ride_segmented"
    step = CASES[case]["step"]
    (v1, p1, _), (v2, p2, _) = _ride(case, step, 35.0), _ride(case, step / 2, 35.0)
    assert v1 == pytest.approx(15 / 3.6, rel=0.03)
    assert v2 == pytest.approx(v1, rel=0.02)
    assert p2 == pytest.approx(p1, rel=0.02)


@pytest.mark.xfail(strict=True, reason=(
    "segmented track: at the hsv50's bench step (0.33 ms) the tensioner's peaks run ~5 % high: "
    "over five rides whose hull mass differs by up to 0.02 % (each ride's peak scattering by "
    "1-3 %) the mean peak drops 5.6 % when the step is halved, while the ride (mean speed, rms "
    "pitch) moves under 1 %. At 0.165 ms and 0.0825 ms the mean peaks agree within their "
    "scatter (59.5 and 61.0 kN), but 0.165 ms costs twice the bench case (rtf ~0.09 against "
    "the 0.05 target)"))
def test_hsv50_peak_tension_is_converged_at_the_bench_step():
    case = "hsv50_ride_segmented"
    step = CASES[case]["step"]
    scales = (1.0, 1.0001, 0.9999, 1.0002, 0.9998)
    f1 = np.mean([_ride(case, step, 35.0, hull_mass_scale=s)[2] for s in scales])
    f2 = np.mean([_ride(case, step / 2, 35.0, hull_mass_scale=s)[2] for s in scales])
    assert f2 == pytest.approx(f1, rel=0.02)
