"""Energy of an undriven, undamped drop: the M113 released 0.1 m above flat ground with every
damper at zero (torsion bars, the massless contact's Hunt-Crossley term) and no friction, so
nothing but the bump stops' built-in damping can take energy out, and nothing may put it in.

The energy is computed from the state after every step (tests/sim/_energy.py: kinetic energy of
every body from the reference's inertias, m g z of every body, the torsion bars' and stops'
strain energy and the penetration-area contact's potential), stepping the kernel directly.

What happens: in the air the preloaded torsion arms (1e4 N m at the design angle, free
equilibrium at -0.4 rad) snap down, ~19 kJ of arm kinetic energy in 0.02 s, and the wheels strike
the ground at several m/s before the hull lands. Semi-implicit Euler's energy error in that
stiff impact is first order in the step.
"""
import numpy as np
import pytest

import grouser
from grouser.sim.recorder import channel_layout
from grouser.sim.run import _place, build
from grouser.sim.step import step_kernel

from ._energy import energy_parts, energy_series
from ._vehicles import G, symmetric

DURATION = 2.0


def _undamped(wide_travel=False):
    d = symmetric()
    a = d["tracks"]["left"]                  # the right side mirrors it
    a["track"]["massless"]["damping"] = 0.0
    a["track"]["massless"]["pretension"] = 0.0   # the belt's pull is no term of the energy balance
    for rw in a["roadwheels"]:
        rw["suspension"]["damping"] = 0.0
        if wide_travel:
            rw["suspension"]["travel"] = [-1.5, 1.5]     # the bump stops never engage
    return d


def _drop(step, wide_travel=False):
    """Total mechanical energy after every step of the drop, J."""
    sc = grouser.load_scenario({
        "vehicle": _undamped(wide_travel), "track_model": "massless",
        "terrain": {"type": "plane", "friction": 0.0}, "driver": {"type": "none"},
        "duration": DURATION, "step": step, "output_step": step,
        "initial": {"settle": False, "drop_height": 0.1}})
    b = build(sc)
    x = b.state
    _place(b, sc)
    out = np.zeros((1, len(channel_layout(b.wheel_names, b.link_names))))
    poses = np.zeros((1, 1 + len(b.wheel_names), 7))
    n = int(round(DURATION / step))
    X = np.empty((n + 1, x.size))
    X[0] = x
    for i in range(n):
        status, *_ = step_kernel(b.model)(b.model, b.terrain, b.inputs, b.workspace, x, step, 1, 1 << 30, 0, out,
                                          poses, False)
        assert status == 0
        X[i + 1] = x
    E = energy_series(b, X, G)
    # The vectorized energy against the obvious per-state one, on a few states (1e-9: the two
    # sum the same terms in a different order).
    for i in np.linspace(0, n, 7).astype(int):
        assert E[i] == pytest.approx(sum(energy_parts(b, X[i], G)), rel=1e-9)
    return E


@pytest.fixture(scope="module")
def drops():
    return {dt: _drop(dt) for dt in (0.002, 0.001, 0.0005)}


@pytest.mark.xfail(strict=True, reason=(
    "engine integrator (sim/step.py integrate): at the default 2 ms step the undamped drop's "
    "energy rises 2623 J above its initial 95116 J (2.76 %, at t = 0.03 s when the snapped-down "
    "arms strike the ground); expected <= 1 %. First-order error of semi-implicit Euler in the "
    "stiff wheel impact (1.35 % at 1 ms, 0.66 % at 0.5 ms), not a non-conservative force"))
def test_energy_never_rises_above_initial_at_default_step(drops):
    E = drops[0.002]
    assert np.max(E) - E[0] <= 0.01 * E[0]


def test_energy_never_rises_above_initial_at_fine_step(drops):
    # 1 % of the initial energy (datum: the ground, E0 = m g z of the dropped vehicle ~95 kJ).
    E = drops[0.0005]
    assert np.max(E) - E[0] <= 0.01 * E[0]


def test_energy_error_is_first_order_in_the_step(drops):
    # Halving the step halves the peak gain (a consistent first-order integrator; a force that
    # does work it should not would leave a step-independent part). Observed ratios 0.488, 0.491.
    gain = {dt: np.max(E) - E[0] for dt, E in drops.items()}
    assert gain[0.001] / gain[0.002] == pytest.approx(0.5, abs=0.1)
    assert gain[0.0005] / gain[0.001] == pytest.approx(0.5, abs=0.1)


def test_without_stops_the_drop_conserves_energy():
    # With the stops out of reach nothing dissipates: the energy must come back to E0 within the
    # integrator's O(dt) envelope, in both directions, over the whole 2 s of bouncing.
    # Observed at 0.5 ms: +629 / -568 J on 95 kJ (0.66 %); a leak or a source of 1 % fails.
    E = _drop(0.0005, wide_travel=True)
    assert np.max(np.abs(E - E[0])) <= 0.01 * E[0]
