"""Every examples/*.yaml runs, and each asserts one physically meaningful number (DESIGN.md:
"examples/ runnable scenarios, each also run by the tests, each asserting a number").

CHECKS maps an example's file name (without .yaml) to its check; an example without a check fails,
so a new example needs a number here too. examples/README.md lists the same numbers. Known engine
limitations are in XFAIL (strict: the day the engine is fixed, the test says so).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

import grouser
from grouser.spec.derived import track_speed_radius

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
FILES = sorted(EXAMPLES.glob("*.yaml"))


def _ground(scenario):
    from grouser.terrain import build_terrain

    return build_terrain(scenario.terrain)


def _height(terrain, x, y, z_hint):
    from grouser.terrain import height

    return height(terrain, x, y, z_hint)


def _steady(result, t_from):
    return result.time >= t_from - 1e-9


def track_speed(scenario, omega):
    """No-slip track speed v_t = omega N p / (2 pi): N pitches pass an N-tooth sprocket a turn."""
    return omega * track_speed_radius(scenario.vehicle.tracks.left)


def coulomb_pivot_rate(x, half_b, v):
    """Steady yaw rate of a pivot turn (tracks at -+v, centre planes at y = +-half_b) with
    isotropic Coulomb friction acting at contact points x (from the turn centre) on each track,
    all carrying the same load: the rate r at which the friction moments balance. A contact at x
    on the track at y = -+half_b slides at (+-(r half_b - v), r x); friction opposes the sliding,
    and the moment balance is

        sum_i (half_b (v - r half_b) - r x_i^2) / sqrt((v - r half_b)^2 + r^2 x_i^2) = 0.

    With all x_i = 0 nothing resists the turn and r is the no-slip rate v / half_b.
    """
    x = np.asarray(x, float)

    def moment(r):
        u = v - r * half_b
        return float(np.sum((half_b * u - r * x ** 2) / np.sqrt(u ** 2 + r ** 2 * x ** 2)))

    hi = v / half_b
    if moment(hi * (1 - 1e-12)) >= 0:
        return hi
    return brentq(moment, 1e-9 * hi, hi * (1 - 1e-12), xtol=1e-14)


def pivot_yaw_rate(scenario, omega):
    """coulomb_pivot_rate for a scenario's vehicle: the massless track puts its ground forces at the
    wheels (RobSim), so on flat ground the contact points are the road wheels, x measured from the
    mean x of all of them."""
    tracks = scenario.vehicle.tracks
    xs = np.array([w.position[0] for side in (tracks.left, tracks.right) for w in side.roadwheels])
    return coulomb_pivot_rate(xs - xs.mean(), (tracks.left.y - tracks.right.y) / 2,
                              track_speed(scenario, omega))


# The checks: each returns (observed, expected, relative tolerance, what); test_example compares.

def check_m113_flat(s, r):
    # After the 1 s ramp the hull runs at the track speed: on rigid ground with mu = 0.8 the slip
    # needed to overcome rolling resistance (3 % of the load, about 0.04 g) is a fraction of a
    # percent. 3 % covers that and the +-2 % surge oscillation left from the ramp, averaged over
    # the last second.
    omega = s.driver.left
    v = float(np.mean(r["chassis.vel.x"][_steady(r, s.duration - 1.0)]))
    return v, track_speed(s, omega), 0.03, "mean hull speed over the last 1 s, m/s"


def check_m113_pivot(s, r):
    # A pivot turns about its centre: the centre of mass may wander only by the stagger between the
    # left and right road wheels (0.085 m on the M113) and the regularized friction's creep.
    x, y = r["chassis.pos.x"], r["chassis.pos.y"]
    drift = float(np.max(np.hypot(x - x[0], y - y[0])))
    assert drift < 0.1, f"centre of mass wandered {drift:.3f} m from where the pivot turn began"
    # Yaw rate from the slope of the yaw over the steady part (1 s after the ramp): within 3 % of
    # the Coulomb-friction balance. The prediction takes equal wheel loads and the mean wheel x as
    # the turn centre; the M113's cg is 1.7 cm behind that mean and the sides are staggered by
    # 8.5 cm, which moves the balance by about 1 %.
    omega = s.driver.right
    steady = _steady(r, s.driver.ramp + 1.0)
    rate = float(np.polyfit(r.time[steady], r["chassis.yaw"][steady], 1)[0])
    return rate, pivot_yaw_rate(s, omega), 0.03, "steady yaw rate, rad/s"


def check_m113_iso_d(s, r):
    # The PI speed controller holds the target: its integral term removes the mean error, so what
    # is left is the ride's surge (a few per cent peak on class D) averaging out over 5 s; 2 %.
    v = float(np.mean(r["chassis.vel.x"]))
    return v, s.driver.target, 0.02, "mean hull speed, m/s"


def check_robot_stairs(s, r):
    # Up on the landing the robot rests on the same contact law as at the start, level again, so
    # its centre of mass is higher by exactly the steps climbed times the rise; 2 cm allows for the
    # last small pitch rocking after the climb.
    t = s.terrain
    rise = float(r["chassis.pos.z"][-1] - r["chassis.pos.z"][0])
    return rise, t.steps * t.rise, 0.02 / (t.steps * t.rise), "rise of the centre of mass, m"


def check_hsv50_ride(s, r):
    # Kim et al., Figs. 17-18: road wheel 6 meets the road road wheel 1 met, (x1 - x6) / v later.
    # The lag of the best cross-correlation of their heights (5 ms samples) against that delay,
    # within 3 % (a few samples; the arms' own dynamics shift the peak a little).
    a = s.vehicle.tracks.left
    v = float(np.mean(r["chassis.vel.x"]))
    delay = (a.roadwheels[0].position[0] - a.roadwheels[-1].position[0]) / v
    z1 = r["left.roadwheel1.pos.z"] - r["left.roadwheel1.pos.z"].mean()
    z6 = r["left.roadwheel6.pos.z"] - r["left.roadwheel6.pos.z"].mean()
    dt = r.time[1] - r.time[0]
    lags = np.arange(int(0.5 * delay / dt), int(1.5 * delay / dt))
    corr = [np.dot(z1[:-k], z6[k:]) for k in lags]
    return float(lags[int(np.argmax(corr))] * dt), delay, 0.03, "wheel 1 to wheel 6 delay, s"


def check_m113_sand(s, r):
    # Seed 002's acceleration run on its dry sand (massless track). The tracks sink: the mean of
    # both tracks' sinkage over the last second against Bekker's sinkage of a uniformly loaded
    # track of the M113's width over its road wheels' span under half the weight (soil/
    # closed_form.py). Parked it is 0.90 of that (the end wheels' arcs add contact); running,
    # the front meets virgin sand, every cell is pressed by the five road wheels in turn, and the
    # deepest point of each pitch and heave swing is remembered: 1.11 seen. 25 %.
    from grouser.soil import closed_form
    from grouser.spec.derived import mass_properties

    a = s.vehicle.tracks.left
    W = mass_properties(s.vehicle).total_mass * s.gravity / 2
    xs = [w.position[0] for w in a.roadwheels]
    z = float(closed_form.track_sinkage(W, a.track.width, max(xs) - min(xs), **closed_form.bekker_args(s.terrain.soil)))
    last = _steady(r, s.duration - 1.0)
    sink = float(np.mean(r["left.sinkage"][last] + r["right.sinkage"][last]) / 2)
    # On this sand (K = 10 mm) the 3 m contact mobilizes the ~0.6 kN a track of compaction
    # resistance at a slip of ~1e-4 (Janosi-Hanamoto): the hull runs at the track speed, and
    # the drawbar pull of a vehicle towing nothing is nil.
    v = float(np.mean(r["chassis.vel.x"][last]))
    assert v == pytest.approx(track_speed(s, s.driver.left), rel=0.01)
    mr = float(np.mean(r["left.motion_resistance"][last]))
    assert mr > 0 and abs(float(np.mean(r["left.drawbar_pull"][last]))) < 0.2 * mr
    return sink, z, 0.25, "mean track sinkage over the last 1 s, m"


def check_m113_hill(s, r):
    # The hull follows the heightmap: its centre of mass stays at its settled height above the
    # ground under its road wheels. Measured vertically, a hull pitched by theta over ground of
    # that slope stands c0 cos(theta) above the mean ground height at its wheels (c0 the settled
    # height on level ground). What is left is the suspension's response to the crest and hollow
    # at 15 km/h (v^2 kappa ~ 0.6 m/s^2, ~3 mm on the torsion bars) and the curvature under the
    # 2.7 m wheel base (~2 mm): 7 mm seen. 2 cm, 2 % of the hill's 1 m, leaves room for that and
    # still fails a hull that lags the ground or sinks into it.
    ground = _ground(s)
    wheels = [k for k in r.poses if ".roadwheel" in k]
    h = np.mean([_height(ground, r.poses[k][:, 0], r.poses[k][:, 1], r.poses[k][:, 2])
                 for k in wheels], axis=0)
    # The vehicle must actually have crossed the hill for this to mean anything.
    assert np.ptp(h) > 0.8, f"the road wheels saw only {np.ptp(h):.2f} m of the 1 m hill"
    clearance = r["chassis.pos.z"] - h
    dev = clearance - clearance[0] * np.cos(r["chassis.pitch"])
    worst = float(dev[np.argmax(np.abs(dev))])
    return worst, 0.0, 0.02, "largest deviation of the hull height above the ground at its wheels, m"


def check_robot_bridge(s, r):
    # Up the ramp and parked on the deck (z = 2 m in bridge.obj), the robot rests on the deck top
    # as it rested on the floor: same contact law, same load, rigid suspension, so its centre of
    # mass is exactly 2 m higher; 1 cm allows for the rocking after the stop.
    rise = float(r["chassis.pos.z"][-1] - r["chassis.pos.z"][0])
    deck = 2.0 + s.terrain.offset[2]
    return rise, deck, 0.01 / deck, "rise of the centre of mass onto the deck, m"


CHECKS = {
    "hsv50_ride": check_hsv50_ride,
    "m113_flat": check_m113_flat,
    "m113_pivot": check_m113_pivot,
    "m113_iso_d": check_m113_iso_d,
    "robot_stairs": check_robot_stairs,
    "m113_hill": check_m113_hill,
    "m113_sand": check_m113_sand,
    "robot_bridge": check_robot_bridge,
}

# Examples the engine cannot do yet: keep the check, expect the failure, say what was seen.
XFAIL: dict[str, str] = {}


def _param(path: Path):
    marks = []
    if path.stem in XFAIL:
        marks.append(pytest.mark.xfail(strict=True, reason=XFAIL[path.stem]))
    return pytest.param(path, id=path.stem, marks=marks)


@pytest.mark.parametrize("path", [_param(p) for p in FILES])
def test_example(path):
    check = CHECKS.get(path.stem)
    assert check is not None, (f"examples/{path.name} has no check: add one to CHECKS in "
                               f"{Path(__file__).name} and a row to examples/README.md")
    scenario = grouser.load_scenario(path)
    result = grouser.simulate(scenario)
    observed, expected, rel, what = check(scenario, result)
    tol = rel * abs(expected) if expected else rel
    assert abs(observed - expected) <= tol, (
        f"{path.name}: {what}: observed {observed:.4g}, expected {expected:.4g} "
        f"+- {tol:.3g} ({rel:.0%}{' of it' if expected else ' absolute'})")


def test_every_check_has_an_example():
    # A check whose example was renamed or deleted would silently stop running.
    assert set(CHECKS) <= {p.stem for p in FILES}
    assert set(XFAIL) <= set(CHECKS)


def test_readme_lists_every_example():
    readme = (EXAMPLES / "README.md").read_text()
    missing = [p.name for p in FILES if f"`{p.name}`" not in readme]
    assert not missing, f"examples/README.md has no row for {missing}"


def test_coulomb_pivot_rate_limits():
    # One contact point per track at the turn centre: nothing resists, the no-slip rate v / (B/2).
    assert coulomb_pivot_rate([0.0], 1.0, 0.5) == pytest.approx(0.5, rel=1e-9)
    # Longer contact resists more: slower turns, always between 0 and the no-slip rate.
    rates = [coulomb_pivot_rate([-a, a], 1.0, 0.5) for a in (0.5, 1.0, 2.0)]
    assert 0 < rates[2] < rates[1] < rates[0] < 0.5
    # The balance scales: doubling the track speed doubles the rate.
    assert coulomb_pivot_rate([-1.0, 1.0], 1.0, 1.0) == pytest.approx(2 * rates[1], rel=1e-9)
