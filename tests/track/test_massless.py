"""Massless track forces (track/massless.py) at one frozen pose: the symmetric M113 lowered 1 cm
into the ground (every road wheel 1 cm deep), with a cosine bump of 5 cm x 0.2 m across the road
between left road wheels 2 and 3 (centres at x = -1.322 and -1.989 m, 0.667 m apart).

The bump never reaches the true circle of either wheel anywhere in the positions used here
(its foot is >= 0.14 m from each wheel centre, where the 1 cm-deep wheel's rim is 2.5 cm up and
rising faster than the bump), so what it adds is RobSim's factitious irregularity (seed 001,
Figs. 8-9): a force on the pair of wheels around it, more on the nearer wheel.
"""
import numpy as np
import pytest

import grouser
from grouser.model import layout as L
from grouser.sim.run import _place, build
from grouser.sim.step import kinematics
from grouser.track.massless.forces import massless_forces

from sim._vehicles import symmetric

W2, W3 = -1.322, -1.989           # left road wheels 2 and 3 (rows 2 and 3 of the wheel table)
MID = (W2 + W3) / 2
SINK = 0.01


def _loads(terrain, track_model="massless"):
    sc = grouser.load_scenario({"vehicle": symmetric(), "track_model": track_model, "terrain": terrain,
                                "duration": 1.0})
    b = build(sc)
    _place(b, sc)
    x = b.state
    x[2] -= SINK
    kinematics(b.model, b.workspace, x)
    massless_forces(b.model, b.terrain, b.workspace, x, b.dt)
    assert b.wheel_names[2:4] == ["left.roadwheel2", "left.roadwheel3"]
    return b.workspace.wheel[:, L.WS_WHEEL_LOAD].copy()


def _bump(centre):
    return {"type": "bump", "start": centre - 0.1, "height": 0.05, "length": 0.2}


@pytest.fixture(scope="module")
def flat():
    return {tm: _loads({"type": "plane"}, tm) for tm in ("massless", "wheeled")}


def test_flat_ground_loads_every_road_wheel_alike(flat):
    # Same radius, same 1 cm depth: kappa times the penetration area (the exact circular
    # segment, RobSim eq. 3 in the small-penetration limit) per plane, kappa split over the two
    # planes; no factitious load on flat ground (the track line lies on it) and the raised
    # sprocket and idler carry nothing.
    loads = flat["massless"]
    kappa, r = 1e7, 0.305                        # m113 massless stiffness, road wheel radius
    d = r - SINK
    want = kappa * (r ** 2 * np.arccos(d / r) - d * np.sqrt(r ** 2 - d ** 2))
    road = [k for k in range(14) if k % 7 not in (0, 6)]
    np.testing.assert_allclose(loads[road], want, rtol=1e-9)
    assert np.all(loads[[0, 6, 7, 13]] == 0.0)
    np.testing.assert_allclose(flat["wheeled"], loads, rtol=1e-12)


def test_bump_between_wheels_loads_only_that_pair(flat):
    extra = _loads(_bump(MID - 0.045)) - flat["massless"]
    others = [k for k in range(14) if k not in (2, 3, 9, 10)]   # the bump spans both tracks
    assert np.all(extra[others] == 0.0)
    assert extra[2] > 0.1 * flat["massless"][2] and extra[3] > 0.1 * flat["massless"][3]


def test_wheeled_model_ignores_ground_between_wheels(flat):
    # RobSim section 3.1: without the track, an irregularity between the wheels is not felt.
    np.testing.assert_array_equal(_loads(_bump(MID - 0.045), "wheeled"), flat["wheeled"])


@pytest.mark.parametrize("offset", [-0.045, 0.045])
def test_nearer_wheel_takes_more(flat, offset):
    # RobSim Fig. 8b: the irregularity's stiffness falls with the distance from each wheel.
    extra = _loads(_bump(MID + offset)) - flat["massless"]
    near, far = (3, 2) if offset < 0 else (2, 3)    # x decreases backwards: -offset is nearer w3
    assert extra[near] > 1.05 * extra[far]


def test_factitious_load_is_continuous_in_the_bump_position(flat):
    # RobSim: "using mean depth provides the smooth force model". Slide the bump in 1 cm steps
    # between the wheels: the pair's extra load may step when a terrain sample (0.077 m apart)
    # enters or leaves the bump (the mean of 2-3 samples: a factor ~2), never collapse. With the
    # former parabolic segment law a steep flank segment read ~0.2 m of wheel "sinkage" and the
    # load jumped between 15 N and 65 kN (max/min ~4400).
    totals = []
    for c in np.arange(-1.76, -1.549, 0.01):
        extra = _loads(_bump(c)) - flat["massless"]
        totals.append(extra[2] + extra[3])
    totals = np.array(totals)
    assert totals.min() > 0.0
    assert totals.max() / totals.min() < 4.0
