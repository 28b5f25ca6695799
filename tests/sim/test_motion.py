"""Driving and parking: straight running, the pivot turn, the track speed, and the Coulomb
limit on a slope."""
import math

import numpy as np
import pytest

from ._vehicles import G, run, scenario, symmetric

OMEGA = 5.0                 # rad/s


@pytest.fixture(scope="module")
def straight():
    return run(symmetric(), driver={"type": "sprocket_speed", "left": f"{OMEGA} rad/s",
                                    "right": f"{OMEGA} rad/s", "ramp": "1 s"}, duration=8.0)


def _last(r, name, seconds=1.0):
    return r[name][r.time >= r.time[-1] - seconds + 1e-9]


def test_symmetric_vehicle_drives_straight(straight):
    # Mirror-symmetric vehicle, equal sprocket speeds: nothing can turn it. Round-off in a
    # symmetric sum is ~1e-16; 1e-9 rad (1 nm of lateral offset over the run) catches any
    # left/right asymmetry in the force elements, which shows up at 1e-4 and more.
    assert np.max(np.abs(straight["chassis.yaw"])) < 1e-9
    assert np.max(np.abs(straight["chassis.pos.y"])) < 1e-9
    assert np.max(np.abs(straight["chassis.roll"])) < 1e-9
    assert straight["chassis.pos.x"][-1] > 6.5       # and it did drive (~7.2 m at 1.23 m/s)


def test_reaches_the_track_speed(straight):
    # Flat ground, no resistance on the hull (rolling resistance is internal to the track):
    # steady state needs no traction, so the vehicle runs at the track speed
    # v_t = omega N p / (2 pi) (spec/derived.py track_speed_radius). The pitch oscillation the
    # ramp starts decays over a few seconds, so take the mean of the last second of 8 s.
    from grouser.spec.derived import track_speed_radius

    v_track = OMEGA * track_speed_radius(scenario(symmetric()).vehicle.tracks.left)
    assert _last(straight, "left.track.speed")[-1] == pytest.approx(v_track, rel=1e-12)
    assert np.mean(_last(straight, "chassis.vel.x")) == pytest.approx(v_track, rel=0.02)
    for side in ("left", "right"):
        assert abs(np.mean(_last(straight, f"{side}.slip"))) < 0.05


def test_pivot_turn_on_the_spot():
    # Counter-rotating tracks (farming-vehicle paper: the vehicle turns about its centre, the
    # cg staying inside a 100 x 100 mm square). Left back, right forward: yaw positive (z up).
    r = run("m113", driver={"type": "sprocket_speed", "left": "-2 rad/s", "right": "2 rad/s",
                            "ramp": "1 s"}, duration=6.0)
    assert r["chassis.yaw"][-1] > 1.0
    x, y = r["chassis.pos.x"], r["chassis.pos.y"]
    assert np.ptp(x) < 0.1 and np.ptp(y) < 0.1
    assert np.max(np.hypot(x - x[0], y - y[0])) < 0.1


SLOPE_HOLD = 20.0           # deg, below atan(0.8) = 38.7 deg


@pytest.fixture(scope="module")
def parked():
    return run(symmetric(), terrain={"type": "plane", "slope": f"{SLOPE_HOLD} deg"}, duration=8.0)


def test_parked_on_a_slope_holds(parked):
    # tan(20 deg) = 0.36 < mu = 0.8: the anchors stick. Releasing the settled vehicle (held in x
    # while settling) starts an oscillation on the anchors that decays over several seconds, so
    # judge the last second of 8 s: it must not creep.
    a = math.radians(SLOPE_HOLD)
    x, z = _last(parked, "chassis.pos.x"), _last(parked, "chassis.pos.z")
    assert math.hypot(x[-1] - x[0], z[-1] - z[0]) < 1e-3
    assert np.mean(np.abs(_last(parked, "chassis.vel.x"))) / math.cos(a) < 1e-3
    # And over the whole run it moved no more than the anchors' stretch (a few s0 = 1 cm).
    px = parked["chassis.pos.x"]
    assert abs(px[-1] - px[0]) / math.cos(a) < 0.03


@pytest.mark.parametrize("slope, mu", [(30.0, 0.3), (45.0, 0.8)])
def test_steeper_than_friction_slides_with_coulomb_acceleration(slope, mu):
    # tan(slope) > mu: the whole vehicle slides with a = g (sin a - mu cos a) along the slope.
    # chassis.vel.x is horizontal, so the speed along the slope is vel.x / cos a; fit the
    # acceleration over 1-3 s (after the anchors have broken loose). 3 %: the brief's bound; a
    # friction force off by the normal's tilt or the anchor damping left in would miss it.
    a = math.radians(slope)
    r = run(symmetric(), terrain={"type": "plane", "slope": f"{slope} deg", "friction": mu},
            duration=3.0)
    t = r.time
    sel = (t >= 1.0) & (t <= 3.0)
    v = r["chassis.vel.x"][sel] / math.cos(a)
    acc = -np.polyfit(t[sel], v, 1)[0]               # downhill is -x on a slope rising in +x
    assert acc == pytest.approx(G * (math.sin(a) - mu * math.cos(a)), rel=0.03)
