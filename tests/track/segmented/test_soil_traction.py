"""The segmented M113 chain holding on dry sand (issue 15, item 5; soil/shoe.py): at the
rigid-ground chain's bench step (0.1 ms, bench.py m113_iso_d_segmented) it runs and climbs at
steady speed on 0, 10 and 20 deg (at 3.3 % slip on 10 and 5.3 % on 20), where the shoes' first
law (a shear force capped at a falling strength) slipped 16 % on 10 deg and slid back on 20 deg.
Each point is the mobility tests' run (mobility/runs.py: sprockets ramped to a 1.5 m/s track
speed, 5 s, steady state over the last 1.5 s).

Towed on the level (benchmarks/chain_drawbar_table.py), drawbar pull / W against Wong's:

    slip         2.8 %   5.2 %   9.0 %   13.7 %   24.0 %   34.1 %
    chain        0.171   0.375   0.459   0.482    0.465    0.453
    Wong         0.469   0.502   0.519   0.527    0.533    0.536
    tractive effort / W, chain 0.226 0.432 0.515 0.538 0.520 0.508 (Wong 0.478-0.545)

(with the pressure's damping on the virgin curve, before: 0.163 at 2.9 %, 0.404 at 9.7 %, 0.413
at 24.6 %). Two gaps remain, measured by benchmarks/diag_chain_soil.py. The motion resistance,
5.5 % of W against the uniform load's 0.87 %: the road wheels' pressure peaks (~125 kPa under
the rear wheels against 55 kPa mean) leave a 103-105 mm rut against Bekker's 49 mm, whose compaction
work alone is 4.1-4.3 % of W; the remaining 1.3 % is the chain's own (its articulation over the
wheels). And the effort at low slip: at 2.9 % the shoes under the road wheels (72 % of the load)
slide at 0.029 m/s against the others' 0.040, their shear braking 30 % of the time as the chain
articulates over each wheel, and they deliver 0.37 of their strength: the slip a rigid plate
spreads evenly (j = i x) goes to the lightly loaded shoes between the wheels. Not met yet, kept
as strict expected failures so that meeting them shows: the gradeability within 2 deg of the
massless track's 27.4 deg (the chain climbs 23.25 deg at 24 % slip and stalls on 24; with
the damped virgin curve it stalled on 22.5), and the drawbar pull within 0.05 W of Wong's over
2-30 % slip (met at 13.7 % only)."""
import math

import pytest

import grouser
from grouser.mobility import closed_form as cf
from grouser.mobility.runs import (
    TRACK_SPEED,
    _climbs,
    ground_hitch,
    point_scenario,
    run_point,
)
from grouser.spec.soil import load_soil

BENCH_STEP = 1e-4            # s: bench.py m113_iso_d_segmented's
MASSLESS_GRADEABILITY = 27.4  # deg, the massless M113 on dry sand (docs/how-to/mobility.md)
SLOPES = (0.0, 10.0, 20.0)


def _point(**kw):
    return run_point(point_scenario("m113", "dry_sand", "segmented", step=BENCH_STEP, **kw))


def _towed(slip):
    """The M113 towed on the level at (1 - slip) of the track speed, hitched at the ground
    (mobility/runs.py drawbar_pull's point): its uniform-load Contact, the soil, the point."""
    vehicle = grouser.load_vehicle("m113")
    data = point_scenario("m113", "dry_sand", "segmented", tow=TRACK_SPEED * (1.0 - slip), step=BENCH_STEP)
    data["drawbar"]["hitch"] = ground_hitch(vehicle)
    p = run_point(data)
    assert p["ok"], p.get("error")
    return cf.Contact.of(vehicle), load_soil("dry_sand"), p


@pytest.fixture(scope="module")
def climbs():
    return {s: _point(slope=math.radians(s)) for s in SLOPES}


@pytest.mark.parametrize("slope", SLOPES)
def test_chain_runs_at_the_bench_step_and_climbs(climbs, slope):
    p = climbs[slope]
    assert p["ok"], p.get("error")
    assert _climbs(p), p
    # On its guides: no sideways drift of the hull worth the name.
    assert abs(p["v_lateral"]) < 0.02 * TRACK_SPEED, p


def test_slip_on_the_slopes_it_climbs(climbs):
    # Wong's slip at 10 and 20 deg is 0.3 and 1.1 % (uniform load). The chain carries its load
    # on the road wheels' pressure peaks and sinks deeper (its motion resistance 5.5 % of the
    # weight on the level against the formula's 0.9 %), and its shoes under the wheels mobilize
    # their strength late (module docstring), so it slips more: measured 3.3 % and 5.3 % (its
    # surge still rings at 5 s). The 20 deg bound fails the pressure damped on the virgin curve
    # (21 % there) and the first law (which slid back).
    for slope, bound in ((10.0, 0.06), (20.0, 0.10)):
        assert climbs[slope]["slip"] < bound, (slope, climbs[slope])


def test_tractive_effort_at_moderate_slip_follows_wong():
    # Towed to ~14 % slip on the level, where every loaded shoe has slipped many K (j = i x > 3 K
    # past the first 0.2 m of the contact) and rides its envelope: the shoes' shear sums to
    # Wong's tractive effort of the same load (measured 0.538 W against 0.536). The tolerance,
    # 0.03 W, is the closed form's spread over 9-24 % slip against the run's (0.515-0.538 W
    # against 0.528-0.542). With the Hunt-Crossley damping on the virgin curve, 12 % of the weight
    # rode on a damping force the strength did not see, and the effort was 0.06 W short.
    c, soil, p = _towed(0.20)
    expected = float(cf.tractive_effort(p["slip"], c, soil)) / c.weight
    assert p["tractive_effort"] / c.weight == pytest.approx(expected, abs=0.03), p


@pytest.mark.xfail(strict=True, reason="issue 15 item 5, open: the chain stalls on 24 deg")
def test_chain_climbs_within_2_deg_of_the_massless_track():
    p = _point(slope=math.radians(MASSLESS_GRADEABILITY - 2.0))
    assert p["ok"] and _climbs(p), p


@pytest.mark.xfail(strict=True, reason="issue 15 item 5, open: the pull is 0.06 W short of Wong's at 9 % slip, 0.3 W at 3 %")
def test_drawbar_pull_against_slip_follows_wong():
    c, soil, p = _towed(0.15)
    expected = float(cf.drawbar_pull(max(p["slip"], 1e-9), c, soil)) / c.weight
    assert p["drawbar"] / c.weight == pytest.approx(expected, abs=0.05), p
