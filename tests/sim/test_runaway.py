"""Runaways stop: a run past the physical sanity limits compiled from the vehicle (Model.limit,
compiler/pack.py limit_row) ends in a SimulationError naming the time, the body, the quantity,
its value and limit, and the likely cause, and keeps what it computed; so does a vehicle that
diverges while settling (issue 17, item 5)."""
import math

import numpy as np
import pytest

import grouser
from grouser.compiler.pack import SPEED_CAP, TORQUE_MARGIN
from grouser.model import layout as L
from grouser.sim import run as _run
from grouser.spec.derived import mass_properties, track_speed_radius

from ._vehicles import G, scenario


def _ground_torque(sc):
    """What the ground can react at one sprocket, N m: the whole weight at friction 1."""
    return mass_properties(sc.vehicle).total_mass * G * track_speed_radius(sc.vehicle.tracks.left)


def test_a_torque_far_past_what_the_ground_reacts_stops_at_once_naming_the_sprocket():
    # The massless M113 of issue 17 with the schema's largest torque, 1e7 N m, 370 times what
    # the ground can react: before the limit, the track ran at 1.6e5 m/s and the run passed.
    sc = scenario(driver={"type": "sprocket_torque", "left": 1e7, "right": 1e7}, duration=2.0, step=0.002)
    with pytest.raises(grouser.SimulationError) as info:
        grouser.simulate(sc)
    err = info.value
    assert err.body == "left sprocket" and err.quantity == "sprocket torque"
    assert err.value == pytest.approx(1e7)
    assert err.limit == pytest.approx(TORQUE_MARGIN * _ground_torque(sc), rel=1e-9)
    assert err.time == pytest.approx(0.002)
    assert "left sprocket: sprocket torque 1e+07 N m over the" in str(err)
    assert "driver's torque" in err.cause
    # What was computed is kept: the sample at t = 0, the vehicle still parked.
    assert len(err.result) == 1
    assert abs(err.result["chassis.vel.x"][0]) < 1e-6


def test_a_live_torque_of_1e8_stops_the_stepping_and_keeps_the_result():
    sim = grouser.Simulation(scenario(duration=2.0, step=0.002))
    sim.step(10)
    with pytest.raises(grouser.SimulationError) as info:
        sim.step(10, **{"left.sprocket.torque": 1e8})
    err = info.value
    assert err.quantity == "sprocket torque" and err.body == "left sprocket"
    assert err.time == pytest.approx(11 * 0.002)
    assert len(err.result) >= 2 and np.isfinite(err.result["chassis.pos.z"]).all()


def test_a_speed_controller_asking_the_track_for_thousands_of_metres_a_second_stops():
    # Issue 17's 1000 km/h target is refused by the schema (100 m/s at most) ...
    with pytest.raises(grouser.SpecError):
        scenario(driver={"type": "speed", "target": "1000 km/h", "gain": 50})
    # ... and given live it asks target + 50 (target - 0) = 1.4e4 m/s of the track in the first
    # step: past the cap (the live target's 10 x is 2800 m/s, the cap 100 m/s).
    sim = grouser.Simulation(scenario(driver={"type": "speed", "target": "15 km/h", "ramp": 1.0, "gain": 50},
                                      duration=2.0, step=0.002))
    sim.step(5)
    with pytest.raises(grouser.SimulationError) as info:
        sim.step(5, speed=1000 / 3.6)
    err = info.value
    assert err.quantity == "track speed" and err.body in ("left sprocket", "right sprocket")
    assert err.limit == SPEED_CAP
    target = 1000 / 3.6
    # The hull barely moves in 5 steps: the command is target (1 + gain) to within 0.1 %.
    assert err.value == pytest.approx(target * 51, rel=1e-3)
    assert "gain 50" in err.cause
    assert f"track speed {err.value:.3g} m/s over the 100 m/s limit" in str(err)


def test_the_schemas_fastest_target_with_gain_50_runs_away_in_its_first_step():
    sc = scenario(driver={"type": "speed", "target": 100.0, "gain": 50}, duration=1.0, step=0.002)
    with pytest.raises(grouser.SimulationError) as info:
        grouser.simulate(sc)
    err = info.value
    assert err.quantity == "track speed" and err.value == pytest.approx(5100.0, rel=1e-9)
    assert err.time == pytest.approx(0.002) and len(err.result) == 1


def test_limits_follow_the_driver():
    # A speed target of 15 km/h: the track and hull may go 10 times that (41.7 m/s); a
    # sprocket-speed pivot at 1 rad/s: the floor, 20 m/s; a torque driver or none: the cap.
    def limits(**kw):
        return _run.build(scenario(**kw)).model.limit

    lim = limits(driver={"type": "speed", "target": "15 km/h"})
    assert lim[L.LIMIT_TRACK_SPEED] == pytest.approx(10 * 15 / 3.6)
    assert lim[L.LIMIT_HULL_SPEED] == pytest.approx(10 * 15 / 3.6)
    lim = limits(driver={"type": "sprocket_speed", "left": -1.0, "right": 1.0})
    assert lim[L.LIMIT_TRACK_SPEED] == 20.0
    for d in ({"type": "sprocket_torque", "left": 1e3, "right": 1e3}, {"type": "none"}):
        assert limits(driver=d)[L.LIMIT_HULL_SPEED] == SPEED_CAP
    # A rolling start at 30 m/s with a 1 m/s target is not a runaway: twice the start.
    lim = limits(driver={"type": "speed", "target": 1.0}, initial={"speed": 30.0})
    assert lim[L.LIMIT_HULL_SPEED] == 60.0


def test_coasting_and_dropping_with_nothing_driving_do_not_trip_the_energy_check():
    # A rolling start on held sprockets skids to a stop (its energy falls), a drop from 0.3 m
    # lands (gravity's work): neither gains energy from nowhere, so both runs end.
    r = grouser.simulate(scenario(initial={"speed": 5.0}, duration=1.0))
    assert np.abs(r["chassis.vel.x"]).max() <= 5.0 + 1e-9 and abs(r["chassis.vel.x"][-1]) < 0.5
    r = grouser.simulate(scenario(initial={"settle": False, "drop_height": 0.3}, duration=1.0))
    # It fell: a free 0.3 m fall lands at 2.4 m/s; the springs' preload slows the hull first.
    assert r["chassis.vel.z"].min() < -0.5 * math.sqrt(2 * G * 0.3)


def test_a_divergence_while_settling_keeps_what_settling_computed(monkeypatch):
    # The hull thrown down at 50 m/s as settling starts: with nothing driving it, its kinetic
    # energy (1250 J/kg) is past what it started with (0) plus gravity's work and the slack.
    shoes = _run._init_shoes

    def thrown(b):
        shoes(b)
        b.state[b.off.V + 5] = -50.0
    monkeypatch.setattr(_run, "_init_shoes", thrown)
    with pytest.raises(grouser.SimulationError) as info:
        grouser.simulate(scenario(duration=1.0))
    err = info.value
    assert err.phase == "settling" and err.quantity == "kinetic energy" and err.body == "chassis"
    # One step of the wheels hitting the ground has taken some of it off already; the bound is
    # the slack (2 J/kg) and the few millimetres gravity had to act on.
    assert 0.5 * 40.0 ** 2 < err.value < 0.5 * 50.0 ** 2 and err.limit < 3.0
    assert "of settling" in str(err) and "energy from nowhere" in err.cause
    res = err.result
    assert res is not None and res.meta["phase"] == "settling"
    assert len(res) == 1 and res["chassis.vel.z"][0] == pytest.approx(-50.0, rel=1e-3)


def test_a_segmented_chain_stops_at_the_torque_limit_too():
    # The hsv50's chain: the same check in the segmented kernels' step.
    sc = grouser.load_scenario(dict(vehicle="hsv50", track_model="segmented", terrain={"type": "plane"},
                                    driver={"type": "none"}, duration=1.0, output_step=0.01))
    sim = grouser.Simulation(sc)
    with pytest.raises(grouser.SimulationError) as info:
        sim.step(5, **{"right.sprocket.torque": 1e8})
    err = info.value
    assert err.quantity == "sprocket torque" and err.body == "right sprocket" and err.value == 1e8
    assert err.limit == pytest.approx(TORQUE_MARGIN * _ground_torque(sc), rel=1e-9)
