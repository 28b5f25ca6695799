"""Regularized Coulomb friction with an elastic stick phase (contact/friction.py).

anchor_friction(s, k, mu_n, vt, vl, dt, s0, tau) advances the anchor s[k:k+2] by the slip
velocity over dt and returns the force (ft, fl): stick: F = -mu N (s + tau v) / s0 while
|s + tau v| < s0; slide: |F| = mu N against the slip.

Tolerances: the force is a few operations on the inputs: 1e-12 relative is round-off; a missing
damping term or a wrong normalization is O(1).
"""
import math

import numpy as np
import pytest

from grouser.contact.friction import anchor_friction

MU_N = 0.8 * 11e3       # N: one M113 road wheel's share at mu = 0.8
S0 = 0.01               # m
TAU = 0.05              # s
DT = 0.002


def _step(s, vt, vl=0.0, mu_n=MU_N, k=0):
    return anchor_friction(s, k, mu_n, vt, vl, DT, S0, TAU)


def test_stick_is_elastic_with_damping():
    s = np.zeros(4)
    s[2:] = (0.002, -0.001)              # the anchor of patch k = 2 (slots 2, 3)
    vt, vl = 0.01, 0.02
    ft, fl = anchor_friction(s, 2, MU_N, vt, vl, DT, S0, TAU)
    st, sl = 0.002 + vt * DT, -0.001 + vl * DT
    assert (s[2], s[3]) == pytest.approx((st, sl), rel=1e-12)
    assert ft == pytest.approx(-MU_N * (st + TAU * vt) / S0, rel=1e-12)
    assert fl == pytest.approx(-MU_N * (sl + TAU * vl) / S0, rel=1e-12)
    assert np.all(s[:2] == 0.0)          # the other patch's anchor untouched
    assert math.hypot(ft, fl) < MU_N


def test_stick_holds_a_constant_load_without_creep():
    # A parked vehicle: a force below the limit is held by a fixed anchor stretch, so at rest
    # (v = 0) repeated steps give the same force and no drift of s.
    s = np.array([0.004, 0.0])
    forces = [_step(s, 0.0)[0] for _ in range(100)]
    assert forces == pytest.approx([-MU_N * 0.4] * 100, rel=1e-12)
    assert s[0] == 0.004


def test_slide_saturates_at_mu_n_against_the_slip():
    s = np.zeros(2)
    for _ in range(200):                 # 0.4 s at 0.5 m/s: far past s0
        ft, fl = _step(s, 0.5, 0.2)
    assert math.hypot(ft, fl) == pytest.approx(MU_N, rel=1e-12)
    # Direction: against (s + tau v), which is along the slip once saturated.
    et = (s[0] + TAU * 0.5) / S0
    el = (s[1] + TAU * 0.2) / S0
    assert ft / fl == pytest.approx(et / el, rel=1e-9)
    assert ft < 0 and fl < 0
    # The anchor is dragged so that its spring alone sits on the limit.
    assert math.hypot(s[0], s[1]) == pytest.approx(S0, rel=1e-12)


def test_force_does_not_flip_when_sliding_stops():
    # Sliding fast (tau v = 10 s0), then the slip stops dead: the friction keeps its sign and its
    # magnitude mu N (the anchor spring was left on the limit), rather than the damping part's
    # removal throwing it to the other side.
    s = np.zeros(2)
    v = 2.0
    assert TAU * v > 2 * S0
    for _ in range(50):
        f_slide, _ = _step(s, v)
    assert f_slide == pytest.approx(-MU_N, rel=1e-12)
    after = [_step(s, 0.0)[0] for _ in range(20)]
    assert all(f < 0.0 for f in after)
    assert after == pytest.approx([-MU_N] * 20, rel=1e-12)
    # A small reversal unloads the spring smoothly, it does not jump.
    f_back, _ = _step(s, -0.01)
    assert f_back == pytest.approx(-MU_N * (S0 - 0.01 * DT - TAU * 0.01) / S0, rel=1e-12)


def test_no_normal_force_no_friction_and_anchor_reset():
    s = np.array([0.005, -0.003])
    assert _step(s, 1.0, 1.0, mu_n=0.0) == (0.0, 0.0)
    assert np.all(s == 0.0)
