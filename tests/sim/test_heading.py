"""Drivers that hold a heading and follow a path (sim/drive.py): the speed driver's heading hold
keeps the M113 straight on a rough road, and pure pursuit converges onto a straight path offset
by 2 m and keeps a circle at the offset its steady state predicts (issue 17, item 6)."""
import math

import numpy as np
import pytest

import grouser
from grouser.model.layout import SIDE_Y
from grouser.sim.run import build

from ._vehicles import symmetric

ISO_D = {"type": "iso8608", "class": "D", "length": "140 m", "width": "6 m", "start": "-20 m", "seed": 0}


def _pi_gain_l1(kp, ki, eta, T=60.0, dt=1e-3):
    """The L1 norm (s) of the heading's impulse response to a yaw-rate disturbance d under the
    heading hold: psi' = eta u + d, u = kp e + ki int e, e = -psi, so psi = s / (s^2 + eta kp s +
    eta ki) d; |psi| <= this times max |d|. eta: the yaw rate the tracks give per yaw rate asked."""
    x1 = 1.0   # psi after a unit impulse of d
    x2 = 0.0   # int psi
    total = 0.0
    for _ in range(int(T / dt)):
        total += abs(x1) * dt
        x1 += -(eta * kp * x1 + eta * ki * x2) * dt
        x2 += x1 * dt
    return total


def test_heading_hold_keeps_the_m113_straight_on_a_rough_road():
    # The library M113 (right side staggered 0.085 m) at 15 km/h over 20 s of an ISO 8608 class D
    # road whose bumps turn it without the hold (|yaw| up to 0.020 rad, 0.88 m sideways; on seed
    # 0's road it now goes nearly straight by itself, 0.013 m, which shows nothing of the hold).
    def run(hold):
        d = {"type": "speed", "target": "15 km/h", **({"heading_hold": hold} if hold is not None else {})}
        return grouser.simulate(grouser.load_scenario(dict(
            vehicle="m113", track_model="massless", terrain={**ISO_D, "seed": 3}, driver=d,
            initial={"speed": "15 km/h"},
            duration=20.0, step=0.001, output_step=0.01)))

    free, held = run(None), run({})
    # The bound: the road's yaw disturbance is what turns the free vehicle, d = its yaw rate;
    # under the hold (gains 2 1/s, 0.5 1/s^2) |yaw| <= ||g||_1 max |d|, g the closed loop's
    # impulse response, taken at the worst of the tracks' yaw effectiveness from 0.5 (a skid
    # steer on a 20 m circle gives 0.65 of the asked yaw rate, test below) to 1.
    d = np.abs(free["chassis.angvel.z"]).max()
    l1 = max(_pi_gain_l1(2.0, 0.5, eta) for eta in (0.5, 0.75, 1.0))
    bound = l1 * d
    assert np.abs(held["chassis.yaw"]).max() < bound
    # and it is a real gain: the held heading stays well inside the free one's swing, and the
    # integral takes the end heading back to within a tenth of the free one's
    assert np.abs(held["chassis.yaw"]).max() < 0.6 * np.abs(free["chassis.yaw"]).max()
    assert abs(held["chassis.yaw"][-1]) < 0.2 * abs(free["chassis.yaw"][-1])
    assert abs(held["chassis.pos.y"][-1]) < 0.1 * abs(free["chassis.pos.y"][-1])


def test_heading_hold_follows_the_driver_yaw_rate_and_a_given_heading():
    # A held heading of 0.1 rad from a start at 0 is turned to (the error decays on the closed
    # loop's slow pole, 0.29 1/s: under 3 % left after 12 s, plus the track's slip)...
    sc = grouser.load_scenario(dict(vehicle=symmetric(), track_model="massless", terrain={"type": "plane"},
                                    driver={"type": "speed", "target": "10 km/h", "ramp": 1.0,
                                            "heading_hold": {"heading": 0.1}},
                                    duration=15.0, step=0.002, output_step=0.01))
    r = grouser.simulate(sc)
    assert r["chassis.yaw"][-1] == pytest.approx(0.1, abs=0.005)
    # ... and with a yaw rate the held heading turns at it.
    sc = sc.model_copy(update={"driver": sc.driver.model_copy(update={"yaw_rate": 0.05, "heading_hold":
                                                                      sc.driver.heading_hold.model_copy(
                                                                          update={"heading": None})})})
    r = grouser.simulate(sc)
    late = r.time > 8.0
    rate = np.polyfit(r.time[late], r["chassis.yaw"][late], 1)[0]
    assert rate == pytest.approx(0.05, rel=0.02)


def test_pure_pursuit_converges_onto_a_straight_path_2_m_to_the_side():
    # Kinematically pure pursuit takes an offset out on a length of a few look-aheads: within
    # 0.2 m after 8 s (33 m, 6.7 look-aheads), and it stays there.
    sc = grouser.load_scenario(dict(vehicle=symmetric(), track_model="massless", terrain={"type": "plane"},
                                    driver={"type": "path", "path": [[-10, 2.0], [500, 2.0]], "speed": "15 km/h",
                                            "ramp": 1.0, "look_ahead": 5.0},
                                    duration=20.0, output_step=0.01))
    r = grouser.simulate(sc)
    err = np.abs(r["chassis.pos.y"] - 2.0)
    assert err[0] == pytest.approx(2.0, abs=0.01)
    assert err[r.time >= 8.0].max() < 0.2
    assert err[-1] < 0.01


def test_pure_pursuit_on_a_circle_keeps_the_offset_its_steady_state_predicts():
    # A circle of R = 20 m at 10 km/h, look-ahead 5 m. On the circle pure pursuit asks exactly
    # the circle's curvature, but a skid-steered vehicle turns at only eta of the yaw rate its
    # track speeds ask (it slips), and it heads in by its sideslip beta: it settles outside, at
    # rho = R + e where eta * (the curvature of the circle tangent to its heading through the
    # goal) = 1 / rho. With eta and beta measured in the run, that closed form gives e.
    R, L = 20.0, 5.0
    a = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    pts = np.c_[R * np.sin(a), R * (1 - np.cos(a))].tolist()
    sc = grouser.load_scenario(dict(vehicle=symmetric(), track_model="massless", terrain={"type": "plane"},
                                    driver={"type": "path", "path": pts, "closed": True, "speed": "10 km/h",
                                            "ramp": 1.0, "look_ahead": L},
                                    duration=20.0, output_step=0.01))
    r = grouser.simulate(sc)
    t = r.time
    e = np.hypot(r["chassis.pos.x"], r["chassis.pos.y"] - R) - R
    late = t > 12.0
    asked_y = build(sc).model.side[:, SIDE_Y]
    asked = (r["right.track.speed"][late] - r["left.track.speed"][late]).mean() / (asked_y[0] - asked_y[1])
    turned = np.polyfit(t[late], np.unwrap(r["chassis.yaw"][late]), 1)[0]
    eta = turned / asked
    beta = -math.atan2(r["chassis.vel.y"][late].mean(), r["chassis.vel.x"][late].mean())
    phi = L / R

    def residual(ee):
        rho = R + ee
        gx, gy = R * math.sin(phi), rho - R * math.cos(phi)      # along the tangent, towards the centre
        lx = math.cos(beta) * gx + math.sin(beta) * gy
        ly = -math.sin(beta) * gx + math.cos(beta) * gy
        return eta * 2 * ly / (lx * lx + ly * ly) - 1 / rho

    lo, hi = -2.0, 2.0                           # the residual grows with e: outside, the goal is further in
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if residual(mid) > 0 else (mid, hi)
    predicted = 0.5 * (lo + hi)
    assert 0.5 < eta < 0.9                       # the skid is real: a wheeled model would give 1
    # 2 cm: the 200-point polygon's chords sag 2.5 mm inside the circle, the rest is what the
    # means over the late run leave.
    assert e[late].mean() == pytest.approx(predicted, abs=0.02)
    assert np.abs(e[late]).max() < predicted + 0.05


def test_the_followers_memory_is_state_so_a_replay_repeats_it_and_a_live_speed_keeps_the_path():
    # The path segment found nearest and the speed integral live in the state vector: a run
    # restored and stepped again is the same run to the last bit. A live speed target sets the
    # speed and leaves the follower on its path.
    sc = grouser.load_scenario(dict(vehicle=symmetric(), track_model="massless", terrain={"type": "plane"},
                                    driver={"type": "path", "path": [[-10, 2.0], [500, 2.0]], "speed": "10 km/h",
                                            "ramp": 1.0},
                                    duration=30.0, step=0.002, output_step=0.01))
    sim = grouser.Simulation(sc)
    sim.step(500)
    saved = sim.save_state()
    first = sim.step(1000, speed=4.0)
    sim.restore_state(saved)
    again = sim.step(1000, speed=4.0)
    assert first == again
    sim.step(3000)
    out = sim.step(1)
    assert out["chassis.vel.x"] == pytest.approx(4.0, abs=0.05)
    assert abs(out["chassis.pos.y"] - 2.0) < 0.05
