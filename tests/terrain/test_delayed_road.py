"""Kim et al.'s delayed road input (section 3.1, Fig. 8; terrain road_input: delayed): each wheel
meets the profile at its design station, the hull's x plus the wheel's design x, on level ground
at that height. So at a steady speed v wheel k meets a bump d_k / v after the front wheel (d_k its
design distance behind it) whatever its arm does, at the bump's own height, and the ground pushes
it straight up.

The wheels are swept over one cosine bump at the hull's poses of a run at v, one output step
apart, with the front arm swung 0.35 rad down (its wheel 9 cm ahead of its design x, where the
geometric profile meets it two output steps early): the massless kernel's own contact query
(track/massless/forces.py) on a frozen pose, as tests/track/test_massless.py does.
"""
import numpy as np
import pytest

import grouser
from grouser.errors import SpecError
from grouser.model import layout as L
from grouser.sim.run import _place, build
from grouser.sim.step import kinematics
from grouser.terrain import DELAYED
from grouser.track.massless.forces import massless_forces

DT = 0.01                 # s, the output step
SPACING = 0.84            # m, hsv50's road wheel spacing
V = SPACING / (20 * DT)   # 4.2 m/s (15.1 km/h): each spacing is 20 output steps, so all wheels are sampled alike
BUMP = {"type": "bump", "start": 12.0, "height": 0.05, "length": 0.5}
CREST = 12.25


def _sweep(road_input, track_model="m3"):
    """(times s, ground height z m met by each road wheel, x force / z force on each)."""
    sc = grouser.load_scenario({"vehicle": "hsv50", "track_model": track_model, "planar": True, "duration": 1.0,
                                "terrain": {**BUMP, "road_input": road_input}})
    b = build(sc)
    _place(b, sc)
    m, ws, x = b.model, b.workspace, b.state
    road = [k for k in range(m.wheel.shape[0]) if m.wheel[k, L.WHEEL_ROLE] == L.ROLE_ROADWHEEL]
    front_x = m.wheel[road[0], L.WHEEL_C0]
    j = int(m.wheel[road[0], L.WHEEL_LINK])
    x[b.off.q + j] = -0.35 * m.link[j, L.LINK_SIGN]
    kinematics(m, ws, x)
    bottoms = ws.wheel[road, L.WS_WHEEL_C + 2] - m.wheel[road, L.WHEEL_RADIUS]
    x[2] -= x[2] + bottoms.max() + 0.01       # every wheel 1 cm or more into the flat ground
    # The front wheel's design station reaches the crest at sample 40.
    x0 = CREST - front_x - 40 * V * DT
    times = np.arange(40 + 5 * 20 + 40) * DT
    ground, ratio = np.zeros((times.size, len(road))), np.zeros((times.size, len(road)))
    for i, t in enumerate(times):
        x[0] = x0 + V * t
        kinematics(m, ws, x)
        massless_forces(m, b.terrain, ws, x, DT)
        w = ws.wheel[road]
        ground[i] = x[2] + w[:, L.WS_WHEEL_DELTA] + w[:, L.WS_WHEEL_C + 2] - m.wheel[road, L.WHEEL_RADIUS]
        ratio[i] = w[:, L.WS_WHEEL_F] / w[:, L.WS_WHEEL_F + 2]
    return times, ground, ratio, m.wheel[road, L.WHEEL_C0]


def test_each_wheel_meets_the_bump_delayed_by_its_distance_over_the_speed():
    t, ground, ratio, design_x = _sweep("delayed")
    t1 = 40 * DT
    d = design_x[0] - design_x
    assert np.allclose(d, SPACING * np.arange(6), atol=1e-12)
    peak_t = t[np.argmax(ground, axis=0)]
    assert np.all(np.abs(peak_t - (t1 + d / V)) < DT)
    # Identical peaks, the bump's height, and level ground under every wheel (no slope force).
    np.testing.assert_allclose(ground.max(axis=0), BUMP["height"], atol=1e-9)
    np.testing.assert_allclose(ground.min(axis=0), 0.0, atol=1e-9)
    assert np.abs(ratio).max() < 1e-12


def test_the_geometric_profile_meets_the_swung_wheel_where_it_is():
    # The contrast: where the front arm put its wheel, 9 cm ahead, the bump's shape comes two
    # output steps early, and its flanks push the wheel back and forth.
    t, ground, ratio, design_x = _sweep("geometric")
    front = t[np.argmax(ground[:, 0])]
    assert front <= 40 * DT - 2 * DT
    assert np.abs(ratio).max() > 0.1


@pytest.mark.parametrize("terrain, planar, where", [
    ({"type": "plane", "road_input": "delayed"}, True, "terrain.road_input"),
    ({"type": "iso8608", "road_input": "delayed"}, True, "terrain.road_input"),
    ({**BUMP, "road_input": "delayed", "soil": "dry_sand"}, True, "terrain.road_input"),
    ({**BUMP, "road_input": "delayed"}, False, "terrain.road_input"),
])
def test_delayed_needs_a_rigid_profile_and_a_planar_run(terrain, planar, where):
    with pytest.raises(SpecError) as e:
        grouser.load_scenario({"vehicle": "hsv50", "track_model": "m2", "planar": planar, "terrain": terrain})
    assert e.value.path == where


def test_an_extruded_random_road_takes_a_delayed_input():
    sc = grouser.load_scenario({"vehicle": "hsv50", "track_model": "m2", "planar": True, "duration": 1.0,
                                "terrain": {"type": "iso8608", "lateral": "extruded", "road_input": "delayed"}})
    assert build(sc).terrain.road_input == DELAYED


@pytest.mark.parametrize("track_model", ["massless", "segmented"])
def test_a_track_between_the_wheels_refuses_it_naming_the_models_that_take_it(track_model):
    sc = grouser.load_scenario({"vehicle": "hsv50", "track_model": track_model, "planar": True, "duration": 1.0,
                                "terrain": {**BUMP, "road_input": "delayed"}})
    with pytest.raises(SpecError) as e:
        build(sc)
    assert e.value.path == "terrain.road_input"
    assert "wheeled | m1 | m2 | m3" in str(e.value)
