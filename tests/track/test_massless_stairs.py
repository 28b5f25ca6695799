"""The small tracked robot (library robot, massless track) on RobSim's obstacles (seed 001,
sections 3.1 and 3.4, Figs. 2-3 and 8-9): the report's 6-stair flight (rise 0.17 m, run 0.28 m)
and curbs of 0.10-0.20 m (1.1-2.2 road wheel diameters), and, for contrast, the wheeled model on
the same curbs, which RobSim says fails once obstacles are the size of the road wheels.

What made the robot stall on the flight (it climbed to the third stair, then rocked there for
12 s): a stair nose just ahead of a road wheel's bottom sank ~2 cm into the 4.5 cm wheel, and
the area law's force, from the nose to the centre, pointed ~25 deg back down the stairs - the
wheel hooked on the nose as a bare wheel would. With a track the belt lies between wheel and
nose: track/massless.py now keeps the wheel's force inside the arc the belt wraps (the rail's
normal for a road wheel on the robot's rigid rail), and the nose's load along the spans is the
factitious irregularities'.

Each run is a few tenths of a second of stepping (rtf ~0.01)."""
import numpy as np
import pytest

import grouser

RISE, RUN, STEPS = 0.17, 0.28, 6
TRACK_SPEED = 3.0 * 14 * 0.04 / (2 * np.pi)      # 3 rad/s x N p / 2 pi: 0.267 m/s


def _run(track_model="massless", duration=10.0, terrain=None):
    over = {"terrain": terrain} if terrain else {}
    r = grouser.simulate(grouser.load_scenario("robot_stairs", duration=duration, track_model=track_model, **over))
    return r, r["chassis.pos.z"] - r["chassis.pos.z"][0]


def _gain(r, z):
    return float(z[r.time >= r.time[-1] - 1.0].mean())


@pytest.fixture(scope="module")
def flight():
    return _run(duration=20.0)


def test_robot_climbs_the_six_stair_flight(flight):
    r, z = flight
    # Up on the landing it rests level on the same contact law as at the start: the hull is
    # higher by the 6 rises exactly (1.02 m); 5 mm for the contact's settling.
    assert _gain(r, z) == pytest.approx(STEPS * RISE, abs=0.005)
    assert abs(np.degrees(r["chassis.pitch"][-1])) < 0.5


def test_robot_climbs_the_flight_without_stalling(flight):
    r, z = flight
    # From 5 cm up to 5 cm below the landing (0.92 m of height) the hull gains height in every
    # second: at least a quarter of the no-slip rate v_t sin(31.3 deg) = 0.139 m/s (the least
    # measured is 0.052 m in a second). The stall this replaces gained nothing for 12 s at the
    # third stair.
    start = r.time[np.argmax(z > 0.05)]
    end = r.time[np.argmax(z > STEPS * RISE - 0.05)]
    rate = TRACK_SPEED * RISE / np.hypot(RISE, RUN)
    assert end > start
    for t in np.arange(start, end - 1.0, 0.5):
        i, j = np.searchsorted(r.time, [t, t + 1.0])
        assert z[j] - z[i] > 0.25 * rate, f"stalled at t = {t:.1f} s, {z[i]:.3f} m up"
    # The whole flight in at most twice the no-slip time 0.92 m / 0.139 m/s = 6.6 s (the track
    # slips 20-50 % on the noses); measured 10.4 s, where the stall took 21 s to the 4th stair.
    assert end - start < 2.0 * (STEPS * RISE - 0.1) / rate


@pytest.mark.parametrize("height", [0.10, 0.17, 0.20])
def test_robot_climbs_curbs_up_to_020(height):
    r, z = _run(terrain={"type": "step", "start": "0.4 m", "height": f"{height} m"})
    # On top and level again: the curb's height, within 3 mm.
    assert _gain(r, z) == pytest.approx(height, abs=0.003)


@pytest.mark.parametrize("height", [0.17, 0.20])
def test_wheeled_robot_fails_curbs_its_track_climbs(height):
    # RobSim section 3.1, Fig. 3: a tracked robot modelled as a wheeled one (road wheels of
    # 0.09 m diameter on the ground, no track) cannot climb obstacles of about twice their size:
    # it climbs less than 3/4 of the curb, where the track (above) climbs all of it.
    r, z = _run(track_model="wheeled", terrain={"type": "step", "start": "0.4 m", "height": f"{height} m"})
    assert _gain(r, z) < 0.75 * height


@pytest.fixture(scope="module")
def course():
    r = grouser.simulate(grouser.load_scenario("robot_urban_course", duration=80.0))
    return r, r["chassis.pos.z"] - r["chassis.pos.z"][0]


def _level_height(r, z, x0, x1):
    """Hull height where its centre of mass is between x0 and x1 and it is level (|pitch| < 0.3 deg)."""
    x = r["chassis.pos.x"]
    sel = (x > x0) & (x < x1) & (np.abs(np.degrees(r["chassis.pitch"])) < 0.3)
    assert sel.any(), f"never level between x = {x0} and {x1} m"
    return z[sel]


def test_robot_drives_the_whole_urban_course(course):
    # The training scene's course (library/scenarios/robot_urban_course.obj): up the 0.10 m curb,
    # 4 stairs up to the 0.68 m landing, down again, over the 0.15 m obstacle, up the ramp onto
    # the 0.4 m bridge, over its 0.25 m gap, down and across the rubble. Level on each flat part
    # the hull is higher by that part's height (5 mm: the contact's settling).
    r, z = course
    np.testing.assert_allclose(_level_height(r, z, 1.6, 2.0), 0.10, atol=0.005)     # on the curb
    np.testing.assert_allclose(_level_height(r, z, 4.9, 5.3), 0.68, atol=0.005)     # the landing
    np.testing.assert_allclose(_level_height(r, z, 11.6, 11.9), 0.40, atol=0.005)   # the bridge
    np.testing.assert_allclose(_level_height(r, z, 12.9, 13.1), 0.40, atol=0.005)   # past the gap
    # Past the rubble and level on the ground again by 80 s.
    assert r["chassis.pos.x"][-1] > 18.5
    assert abs(z[-1]) < 0.005
    # Never stuck: at least 0.5 m forward in every 5 s (the no-slip track covers 1.33 m).
    x = r["chassis.pos.x"]
    k = int(round(5.0 / (r.time[1] - r.time[0])))
    assert np.min(x[k:] - x[:-k]) > 0.5
