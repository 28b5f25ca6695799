"""Segmented track on soft soil (soil/shoe.py through track/segmented.py's ground_contacts): each
shoe's face a plate on the soil grid, Bekker pressure and Janosi-Hanamoto shear (Madsen et al.
2010, eqs. 4.1-4.5). The planar half M113 on seed 002's dry sand, parked; the 3-D M113 driving
seed 002's acceleration run."""
import numpy as np
import pytest

import grouser
from grouser.chassis.rotation import quat_to_matrix

from ._segmented import hull_frame_shoes
from ._soil import SAND, parked_fixture, soil_scenario, track_closed_form


def _scenario(overrides=None):
    return soil_scenario("segmented", 0.00022, 0.05, overrides)


parked = parked_fixture(_scenario)


def test_parked_shoes_sink_to_bekkers_track_sinkage(parked):
    # The shoes under and between the road wheels carry the weight at about the closed-form
    # sinkage of the track. Less uniformly than the massless run: the chain between two wheels
    # is held up by its tension and bushings, so the shoes under the wheels press deeper and
    # those between them less, and the shoes on the arcs of the end wheels add shallow area; the
    # mean over the loaded contact is within 20 % of the uniform plate's.
    sc, r = parked
    z_cf, W = track_closed_form(sc)
    assert r["left.sinkage"][-1] == pytest.approx(z_cf, rel=0.20)
    # The shoes still tremble on their bushings after settling: the load over the 50 ms, to 3 %.
    assert np.mean(r["left.load"]) == pytest.approx(W, rel=0.03)
    deep = [r[f"left.shoe{k}.sinkage"][-1] for k in range(1, sc.vehicle.tracks.left.track.shoes + 1)]
    loaded = [z for z in deep if z > 0.0]
    # The bottom run only: some 20 shoes of the 63, none on the top run.
    assert 15 <= len(loaded) <= 30
    assert max(loaded) < 2.5 * z_cf


def test_a_heavier_vehicle_sinks_more(parked):
    sc, r = parked
    heavy_sc = _scenario({"vehicle.hull.mass": 1.3 * sc.vehicle.hull.mass})
    heavy = grouser.simulate(heavy_sc)["left.sinkage"][-1]
    assert heavy > 1.1 * r["left.sinkage"][-1]


def test_soil_channels_and_map(parked):
    sc, r = parked
    assert "left.shoe1.sinkage" in r.channels and "left.tractive_effort" in r.channels
    assert r.soil is not None and r.soil["z_u"].max() > 0.0
    # Parked: nothing slips but the trembling shoes, so the soil pulls little.
    assert np.max(np.abs(r["left.tractive_effort"])) < 0.05 * track_closed_form(sc)[1]


def test_3d_m113_drives_seed_002s_run_on_sand_with_every_shoe_on_its_wheels():
    # The full M113 in 3-D, seed 002's acceleration (sprocket to 270 deg/s in 1 s), 2 s. Sideways
    # only the shoes' own soil holds the bottom run: the shear carried as a force (soil/shear.py)
    # and the roll moment of the pressure across the face (soil/shoe.py). Without either, the
    # bottom run rolled a few degrees and was walked off its guides within 1-5 s.
    from grouser.bench import SAND_RUN

    sc = grouser.load_scenario({"vehicle": "m113", "track_model": "segmented", "terrain": SAND,
                                "driver": SAND_RUN, "duration": 2.0, "step": 0.00025, "output_step": 0.02})
    r = grouser.simulate(sc)
    clear = 0.01       # the M113's guide clearance (the spec default)
    for side in ("left", "right"):
        y_track = getattr(sc.vehicle.tracks, side).y
        n = sc.vehicle.tracks.left.track.shoes
        for i in range(0, len(r.time), 10):
            # Past the clearance a wheel meets its guide's stiffness: a few mm more at most.
            assert np.abs(hull_frame_shoes(r, side, i)[:, 1] - y_track).max() < clear + 0.005
        R = np.eye(3)
        rolls = []
        for k in range(1, n + 1):
            quat_to_matrix(r.poses[f"{side}.shoe{k}"][-1, 3:7], R)
            if R[2, 2] < -0.9:                   # facing the ground: the bottom run
                rolls.append(abs(R[2, 1]))
        assert max(rolls) < np.radians(0.5)
    # Underway at ~the track speed 270 deg/s x 0.26 m (slip on this sand is small).
    assert 0.8 < np.mean(r["chassis.vel.x"][r.time > 1.0]) < 1.6
