"""Articulated-body accelerations (chassis/dynamics.py) against the slow reference of
tests/reference/chassis.py: M from kinetic energy, bias forces from the rate of change of every
body's world momentum, a = M^-1 (Q - C).

Tolerance 1e-8 relative (to the largest acceleration component): both sides are exact in exact
arithmetic, so the only differences are round-off (~1e-13 for these condition numbers) and the
reference's five-point time derivative, O((eps w)^4) ~ 1e-11 (eps scales with the spin, see
reference.chassis.bias_forces); 1e-8 leaves three orders of margin for that and fails on any
wrong term (a missing bias term on a 10 rad/s spin is ~1e-2 relative, a wrong parallel-axis sign
~1).

The engine's packed arrays are read and called through tests/reference/engine.py only.
"""
import numpy as np
import pytest

import grouser
from grouser.chassis.spatial import spatial_inertia_np
from grouser.sim.run import build
from grouser.spec.io import vehicle_dict
from reference import chassis as ref
from reference import engine

RTOL = 1e-8


def _nl(model):
    return engine.offsets(model).nl


def _built(vehicle="m113", **kw):
    return build(grouser.load_scenario({"vehicle": vehicle, "duration": 1.0, **kw}))


@pytest.fixture(scope="module")
def m113():
    return _built()


def _linear_vehicle():
    """m113 with every road wheel on a vertical slide (prismatic links), to cover link type 1."""
    d = vehicle_dict("m113")
    for side in ("left", "right"):
        for rw in d["tracks"][side]["roadwheels"]:
            rw["suspension"] = {"type": "linear", "stiffness": 3e5, "damping": 2e3, "preload": 5e3,
                                "mass": 40.0, "travel": [-0.15, 0.15]}
    return d


def _random_model(model, rng):
    """The same model with random full (non-diagonal) inertias, masses, centres, pivots and a
    mix of revolute and tilted prismatic joints: the library vehicles' diagonal inertias and
    common pivot heights would hide an index mistake in an off-diagonal term."""
    ch = engine.chassis(model)
    nl = ch.link_type.shape[0]

    def spd(scale):
        A = rng.normal(size=(3, 3))
        return scale * (A @ A.T + 3.0 * np.eye(3))

    ch.hull_mass = float(rng.uniform(2e3, 8e3))
    ch.hull_com = rng.normal(size=3)
    ch.hull_I = spatial_inertia_np(ch.hull_mass, ch.hull_com, spd(2e3))
    ch.link_type = rng.integers(0, 2, nl).astype(np.int64)
    ch.link_pivot = rng.normal(size=(nl, 3))
    axes = rng.normal(size=(nl, 3))
    ch.link_axis = axes / np.linalg.norm(axes, axis=1)[:, None]
    ch.link_mass = rng.uniform(20.0, 200.0, nl)
    ch.link_com0 = rng.normal(size=(nl, 3))
    ch.link_inertia0 = np.array([spd(1.0) for _ in range(nl)])
    ch.link_S = np.array([ref.joint_twist(ch, j) for j in range(nl)])
    return engine.with_chassis(model, ch)


def _state(rng, nl, vscale=1.0, fscale=1.0):
    q = rng.uniform(-0.6, 0.6, nl)
    V = rng.normal(size=6) * vscale
    qd = rng.normal(size=nl) * 3.0 * vscale
    f_hull = rng.normal(size=6) * 1e4 * fscale
    f_link = rng.normal(size=(nl, 6)) * 1e3 * fscale
    tau = rng.normal(size=nl) * 1e3 * fscale
    return q, V, qd, f_hull, f_link, tau


def _compare(b, model, q, V, qd, f_hull, f_link, tau, mask=(1, 1, 1, 1, 1, 1)):
    got = engine.accelerations(b, model, q, V, qd, f_hull, f_link, tau, mask)
    a, qdd = ref.accelerations(engine.chassis(model), q, np.concatenate([V, qd]), f_hull, f_link, tau, mask)
    want = np.concatenate([a, qdd])
    err = np.max(np.abs(got - want)) / np.max(np.abs(want))
    assert err < RTOL, f"relative error {err:.3g}\nengine {got}\nreference {want}"


def test_joint_axes_match_the_geometry(m113):
    # The engine's motion subspaces are data; the reference derives them from the pivots.
    ch = engine.chassis(m113.model)
    S = np.array([ref.joint_twist(ch, j) for j in range(ch.link_type.shape[0])])
    assert S.shape == (10, 6)
    np.testing.assert_allclose(ch.link_S, S, rtol=0, atol=1e-15)


@pytest.mark.parametrize("seed", range(4))
def test_m113_random_states_and_forces(m113, seed):
    rng = np.random.default_rng(seed)
    _compare(m113, m113.model, *_state(rng, _nl(m113.model)))


@pytest.mark.parametrize("seed", range(3))
def test_velocity_products_alone(m113, seed):
    # No forces at all, fast spin: every acceleration comes from the bias terms (Coriolis,
    # centrifugal, gyroscopic), so the comparison tests C(q, u) by itself.
    rng = np.random.default_rng(100 + seed)
    q, V, qd, *_ = _state(rng, _nl(m113.model), vscale=5.0)
    nl = q.size
    _compare(m113, m113.model, q, V, qd, np.zeros(6), np.zeros((nl, 6)), np.zeros(nl))


@pytest.mark.parametrize("seed", range(3))
def test_mass_matrix_alone(m113, seed):
    # At rest the bias vanishes: a = M^-1 Q tests the articulated inertias by themselves.
    rng = np.random.default_rng(200 + seed)
    q, V, qd, fh, fl, tau = _state(rng, _nl(m113.model))
    _compare(m113, m113.model, q, 0 * V, 0 * qd, fh, fl, tau)


@pytest.mark.parametrize("seed", range(4))
def test_random_full_inertia_model(m113, seed):
    rng = np.random.default_rng(300 + seed)
    model = _random_model(m113.model, rng)
    _compare(m113, model, *_state(rng, _nl(model), vscale=2.0))


def test_prismatic_links():
    b = build(grouser.load_scenario({"vehicle": _linear_vehicle(), "duration": 1.0}))
    assert set(engine.chassis(b.model).link_type.tolist()) == {1}
    rng = np.random.default_rng(7)
    q, V, qd, fh, fl, tau = _state(rng, _nl(b.model))
    _compare(b, b.model, q * 0.2, V, qd, fh, fl, tau)


@pytest.mark.parametrize("mask", [(0, 1, 0, 1, 0, 1), (1, 1, 0, 0, 0, 1)])
def test_held_hull_dofs(m113, mask):
    # Planar mode and settling hold some hull DOFs: their acceleration is zero and the others
    # solve the reduced system (the held rows carry the constraint forces).
    rng = np.random.default_rng(11)
    q, V, qd, fh, fl, tau = _state(rng, _nl(m113.model))
    got = engine.accelerations(m113, m113.model, q, V, qd, fh, fl, tau, mask)
    assert np.all(got[:6][np.asarray(mask) == 0] == 0.0)
    _compare(m113, m113.model, q, V, qd, fh, fl, tau, mask)


def test_reference_single_body_is_euler():
    # The reference itself on a case with a closed form: a free rigid body about its centre of
    # mass (no links), torque-free: I dw/dt = -w x I w (Euler's equations).
    class Body:
        hull_mass = 3.0
        hull_com = np.zeros(3)
        link_type = np.zeros(0, np.int64)

    I = np.diag([1.0, 2.0, 3.5])
    Body.hull_I = np.block([[I, np.zeros((3, 3))], [np.zeros((3, 3)), 3.0 * np.eye(3)]])
    w = np.array([0.3, -1.2, 2.0])
    a, _ = ref.accelerations(Body, np.zeros(0), np.concatenate([w, np.zeros(3)]), np.zeros(6),
                             np.zeros((0, 6)), np.zeros(0))
    np.testing.assert_allclose(a[:3], np.linalg.solve(I, -np.cross(w, I @ w)), rtol=1e-10)
    np.testing.assert_allclose(a[3:], 0.0, atol=1e-10)
