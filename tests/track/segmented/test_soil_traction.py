"""The segmented M113 chain holding on dry sand (issue 15, item 5; soil/shoe.py): at the
rigid-ground chain's bench step (0.1 ms, bench.py m113_iso_d_segmented) it runs and climbs at
steady speed on 0, 10 and 20 deg, where the shoes' first law (a shear force capped at a falling
strength) slipped 16 % on 10 deg and slid back on 20 deg. Each point is the mobility tests' run
(mobility/runs.py: sprockets ramped to a 1.5 m/s track speed, 5 s, steady state over the last
1.5 s).

Not met yet, kept as strict expected failures so that meeting them shows: the gradeability
within 2 deg of the massless track's 27.4 deg (the chain stalls on 25.4 deg), and the drawbar
pull within 0.05 of the weight of Wong's closed form (measured: 0.16 W at 2.9 % slip against
0.47, 0.40 at 9.7 % against 0.52, 0.41 at 24.6 % against 0.53)."""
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
    # on the road wheels' pressure peaks and sinks deeper (its motion resistance 5.6 % of the
    # weight on the level against the formula's 0.9 %), so it slips more: measured ~5 % and
    # 17-21 % (its surge still rings at 5 s). Bounds the first law fails.
    for slope, bound in ((10.0, 0.10), (20.0, 0.30)):
        assert climbs[slope]["slip"] < bound, (slope, climbs[slope])


@pytest.mark.xfail(strict=True, reason="issue 15 item 5, open: the chain stalls on 25.4 deg")
def test_chain_climbs_within_2_deg_of_the_massless_track():
    p = _point(slope=math.radians(MASSLESS_GRADEABILITY - 2.0))
    assert p["ok"] and _climbs(p), p


@pytest.mark.xfail(strict=True, reason="issue 15 item 5, open: the pull is 0.12 W short of Wong's at 10-25 % slip")
def test_drawbar_pull_against_slip_follows_wong():
    c, soil = cf.Contact.of(grouser.load_vehicle("m113")), load_soil("dry_sand")
    data = point_scenario("m113", "dry_sand", "segmented", tow=TRACK_SPEED * (1.0 - 0.15), step=BENCH_STEP)
    data["drawbar"]["hitch"] = ground_hitch(grouser.load_vehicle("m113"))
    p = run_point(data)
    assert p["ok"], p.get("error")
    expected = float(cf.drawbar_pull(max(p["slip"], 1e-9), c, soil)) / c.weight
    assert p["drawbar"] / c.weight == pytest.approx(expected, abs=0.05), p
