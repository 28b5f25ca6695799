"""grouser.Simulation, the stepping API: stepping equals simulate() bit for bit, a restored state
replays bit for bit, live inputs move the vehicle as physics says, bad inputs are SpecErrors,
and steady stepping allocates no arrays."""
import math
import pickle
import tracemalloc

import numpy as np
import pytest

import grouser
from grouser.errors import SpecError

from ._vehicles import G, scenario, symmetric

RAMP = {"type": "sprocket_speed", "left": "3 rad/s", "right": "2 rad/s", "ramp": "0.2 s"}


def _m113(**kw):
    base = dict(driver=RAMP, duration=0.4, step=0.002, output_step=0.01)
    base.update(kw)
    return scenario("m113", **base)


def _hsv50(**kw):
    """Seed 000's off-line model, the planar hsv50 with its chain (bench step), briefly."""
    base = dict(track_model="segmented", planar=True, driver={"type": "speed", "target": "15 km/h"},
                initial={"speed": "15 km/h"}, duration=0.05, step=0.00033, output_step=0.00165)
    base.update(kw)
    return scenario("hsv50", **base)


def _assert_same_result(a, b):
    assert a.channels == b.channels
    np.testing.assert_array_equal(a.time, b.time)
    for name in a.channels:
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)
    for body in a.poses:
        np.testing.assert_array_equal(a.poses[body], b.poses[body], err_msg=body)


@pytest.mark.parametrize("make", [_m113, _hsv50], ids=["m113_massless", "hsv50_segmented"])
def test_step_equals_simulate_bit_for_bit(make):
    # The same start (run.prepare) and the same kernel into the same buffer: any difference,
    # even in the last bit, means the two paths diverged (a peek that leaks into the state,
    # a live input that is not NaN, a record at the wrong step).
    sc = make()
    ref = grouser.simulate(sc)
    sim = grouser.Simulation(sc)
    nsteps = int(round(sc.duration / sim.dt))
    rec_every = int(round(sc.output_step / sim.dt))
    chunks = [1, 7, rec_every, 13, 2 * rec_every + 1]
    i = 0
    while sim._steps < nsteps:
        n = min(chunks[i % len(chunks)], nsteps - sim._steps)
        out = sim.step(n)
        i += 1
        if sim._steps % rec_every == 0:
            # What step returns is the sample simulate records at that time.
            k = sim._steps // rec_every
            for name in ("chassis.pos.x", "chassis.acc.z", "left.sprocket.torque", sim.outputs[-1]):
                assert out[name] == ref[name][k], name
    assert sim.time == nsteps * sim.dt
    _assert_same_result(sim.result(), ref)


def test_restore_replays_bit_for_bit_and_pickles():
    sim = grouser.Simulation(_m113(duration=2.0))
    sim.step(40)
    state = pickle.loads(pickle.dumps(sim.save_state()))

    def branch():
        outs = [sim.step(5)]
        outs.append(sim.step(20, **{"left.sprocket.torque": 800.0, "right.sprocket.torque": 600.0}))
        outs.append(sim.step(3, speed=2.0, yaw_rate=0.1))
        outs.append(sim.step(17))
        return outs, sim.time

    first, t1 = branch()
    sim.restore_state(state)
    assert sim.time == pytest.approx(40 * 0.002, abs=1e-15)
    again, t2 = branch()
    assert t1 == t2
    assert first == again                     # every channel of every call, exactly
    # and a state of another scenario is refused, not silently mixed in
    other = grouser.Simulation(_m113(duration=2.0, step=0.001))
    with pytest.raises(SpecError):
        other.restore_state(state)


def test_sprocket_torque_step_accelerates_the_hull_by_torque_over_radius_and_mass():
    # Parked M113 on level ground (friction 0.8), then a torque T on both sprockets. The
    # ground's pull on the tracks is 2 T / r_eff less what spins the drive up: with the tracks
    # not slipping, (M + 2 J / r^2) a = 2 T / r - rolling resistance, M the whole vehicle's
    # mass, J each drive's inertia (sprocket plus the track's share, build SIDE_J), r the track's
    # speed radius (spec/derived.py). T = 1.5 kN m is 0.07 g, far under the friction limit.
    from grouser.model.layout import SIDE_J, SIDE_REFF, SIDE_RR
    from grouser.spec.derived import mass_properties

    sc = scenario(symmetric(), driver={"type": "none"}, duration=2.0, step=0.002, output_step=0.01)
    sim = grouser.Simulation(sc)
    side = sim._b.model.side
    r, J, rr = side[0, SIDE_REFF], side[0, SIDE_J], side[0, SIDE_RR]
    M = mass_properties(sc.vehicle).total_mass
    T = 1500.0
    a_expected = (2 * T / r - rr * M * G) / (M + 2 * J / r ** 2)
    v0 = sim.step(1, **{"left.sprocket.torque": T, "right.sprocket.torque": T})["chassis.vel.x"]
    # The first instants: 0.1 s to 0.3 s, after the track's ground springs have taken the load
    # up (their time constant is a few ms) and before the hull has pitched back far.
    sim.step(49)
    va = sim.step(1)["chassis.vel.x"]
    sim.step(99)
    vb = sim.step(1)["chassis.vel.x"]
    a = (vb - va) / (100 * sim.dt)
    assert v0 < 0.01
    # 10 %: the hull pitches back on its springs under the pull (squat), which stores part of
    # the work and shifts the loads, and the ground springs stretch; both fade into the mean.
    assert a == pytest.approx(a_expected, rel=0.10)
    # Torque on one side only turns the vehicle toward the other side (left pushes: yaw < 0).
    sim2 = grouser.Simulation(sc)
    out = sim2.step(200, **{"left.sprocket.torque": T})
    assert out["chassis.yaw"] < -2e-4 and out["right.sprocket.torque"] == 0.0


def _hydraulic(**kw):
    over = {"vehicle.tracks.left.idler.tensioner": {"type": "hydraulic", "set_point": 9.3e4,
                                                     "stiffness": 0.0, "damping": 2.0e4}}
    return _hsv50(**{"driver": {"type": "none"}, "initial": {}, "duration": 2.0, "overrides": over, **kw})


def test_tensioner_set_point_step_moves_the_adjuster_force_and_the_chain():
    # A pure force source (oil stiffness 0): at rest the adjuster force is the set-point; a
    # step from 93 kN to 120 kN pushes the idler out until the chain balances it, so the top
    # run's tension follows the set-point in proportion (the idler's geometry fixes their ratio,
    # tests/spec/test_library.py _track_tension), here after 0.6 s of the arm's motion.
    sim = grouser.Simulation(_hydraulic())
    assert "left.tensioner.setpoint" in sim.inputs
    n = int(round(0.3 / sim.dt))
    before = sim.step(n)
    after = sim.step(2 * n, **{"left.tensioner.setpoint": 1.2e5})
    span = next(c for c in sim.outputs if c.startswith("left.span.") and c.endswith(".tension"))
    assert before["left.tensioner.force"] == pytest.approx(9.3e4, rel=0.02)
    assert after["left.tensioner.force"] == pytest.approx(1.2e5, rel=0.02)
    assert after[span] / before[span] == pytest.approx(1.2e5 / 9.3e4, rel=0.1)


def test_bad_inputs_are_spec_errors():
    sim = grouser.Simulation(_m113())
    for bad in ({"left.sprocket.sped": 1.0}, {"left.sprocket.speed": "fast"},
                {"left.sprocket.speed": float("nan")}, {"speed": True},
                {"left.sprocket.speed": 1.0, "right.sprocket.torque": 5.0},
                {"left.tensioner.setpoint": 1e4}):      # the massless M113 has no adjuster
        with pytest.raises(SpecError):
            sim.step(1, **bad)
    for n in (-1, 1.5, "3"):
        with pytest.raises(SpecError):
            sim.step(n)
    with pytest.raises(SpecError):
        sim.restore_state({"not": "a state"})
    planar = grouser.Simulation(_hydraulic(duration=0.01))
    assert not any(name.startswith("right.") for name in planar.inputs)
    with pytest.raises(SpecError):
        planar.step(1, **{"right.sprocket.speed": 1.0})
    with pytest.raises(SpecError):
        planar.step(1, **{"left.tensioner.setpoint": -1.0})


def test_inputs_hold_until_changed_and_none_gives_back_the_scenario():
    sim = grouser.Simulation(_m113(duration=1.0))
    out = sim.step(10, **{"left.sprocket.speed": 1.0, "right.sprocket.speed": 1.5})
    assert (out["left.sprocket.speed"], out["right.sprocket.speed"]) == (1.0, 1.5)
    out = sim.step(10, **{"left.sprocket.speed": 0.5})
    assert (out["left.sprocket.speed"], out["right.sprocket.speed"]) == (0.5, 1.5)
    out = sim.step(100, **{"left.sprocket.speed": None, "right.sprocket.speed": None})
    assert out["left.sprocket.speed"] == 3.0 and out["right.sprocket.speed"] == 2.0   # ramp's end


def test_steady_stepping_allocates_no_arrays():
    # The planar hsv50's chain, whose row of 680 channels is 5.4 kB and its poses 4.9 kB: a call
    # that made (and freed) a row, a pose set or a state copy would raise tracemalloc's peak by
    # that much. What a call does allocate is numba's dispatch (the argument tuple, the returned
    # ints), under 3 kB measured and freed on return; its caches fill in the warm-up.
    sim = grouser.Simulation(_hsv50(duration=2.0))
    assert sim._out.shape[1] * 8 > 5000
    for _ in range(1000):
        sim.advance(1)
        sim.peek()
    tracemalloc.start()
    try:
        base, _ = tracemalloc.get_traced_memory()
        for _ in range(2000):
            sim.advance(1)
            sim.peek()
        current, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert current - base < 512       # bytes: nothing kept from call to call
    assert peak - base < 4096         # and nothing the size of a row made and freed
    assert math.isfinite(sim.step()["chassis.pos.x"])
