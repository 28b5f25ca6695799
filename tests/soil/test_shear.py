"""Mohr-Coulomb strength and Janosi-Hanamoto shear (Madsen et al. 2010, eqs. 4.2-4.3), and the
tractive effort of a uniformly loaded track (Wong, Theory of Ground Vehicles)."""
import math

import numpy as np
import pytest

from grouser.soil import closed_form
from grouser.soil.shear import shear_strength, shear_stress
from grouser.spec.soil import load_soil

EXACT = 1e-12


def _shear(name):
    s = load_soil(name)
    return s.mohr_coulomb.c, math.tan(s.mohr_coulomb.phi), s.shear_modulus


def test_mohr_coulomb_is_eq_4_2():
    c, tp, _ = _shear("dry_sand")
    for p in (0.0, 1e3, 5e4, 3e5):
        assert shear_strength(c, tp, p) == pytest.approx(c + p * tp, rel=EXACT)
    assert shear_strength(c, tp, -1e4) == c        # no tension: a negative pressure counts as 0


def test_janosi_hanamoto_is_eq_4_3_and_odd_in_j():
    c, tp, K = _shear("dry_sand")
    p = 4e4
    tmax = c + p * tp
    assert shear_stress(c, tp, K, p, 0.0) == 0.0
    assert shear_stress(c, tp, K, p, K) == pytest.approx(tmax * (1 - math.exp(-1)), rel=EXACT)
    assert shear_stress(c, tp, K, p, 3 * K) == pytest.approx(tmax * (1 - math.exp(-3)), rel=EXACT)
    assert shear_stress(c, tp, K, p, 1.0) == pytest.approx(tmax, rel=EXACT)   # 100 K: e^-100
    assert shear_stress(c, tp, K, p, -2 * K) == -shear_stress(c, tp, K, p, 2 * K)


@pytest.mark.parametrize("name", ["dry_sand", "lean_clay_22", "snow"])
def test_shear_along_a_track_integrates_to_the_tractive_effort(name):
    # Track b x L under W, pressure uniform; the soil at x from the front of the contact has
    # been sheared by j = i x. Midpoint rule over N strips: its error is about
    # (h^2 / 24) (tau'(L) - tau'(0)) ~ (h^2 / 24) tau_max i / K, relative (h^2/24)(i/K)/L <= 2e-6
    # at i = 0.5, K = 6 mm (h = 1.5 mm), so 1e-5 is a tight check of the kernel against
    # closed_form.tractive_effort (the brief asks for 3 %).
    s = load_soil(name)
    c, tp, K = _shear(name)
    b, L, W, N = 0.5, 3.0, 60e3, 2000
    p = W / (b * L)
    h = L / N
    x = (np.arange(N) + 0.5) * h
    for slip in (0.02, 0.05, 0.1, 0.2, 0.5):
        F = b * h * sum(shear_stress(c, tp, K, p, slip * xi) for xi in x)
        expected = closed_form.tractive_effort(slip, W, b, L, **closed_form.shear_args(s))
        assert F == pytest.approx(expected, rel=1e-5)
    assert closed_form.tractive_effort(0.0, W, b, L, **closed_form.shear_args(s)) == 0.0
    # Full slip: the whole contact at its strength, A c + W tan(phi), to within K / (i L).
    full = closed_form.tractive_effort(1e3, W, b, L, **closed_form.shear_args(s))
    assert full == pytest.approx(b * L * c + W * tp, rel=1e-5)


def test_a_shoe_dragged_at_a_fixed_slip_over_sand_follows_janosi_hanamoto_under_any_load():
    # One M113 shoe's face (0.154 m x 0.379 m) pressed into dry sand on the soil grid and
    # dragged back at a fixed slip, its sinkage rising and falling as it passes under a road
    # wheel, off it and under the next (soil/shoe.py's law, soil/shear.py shoe_shear, at the
    # shoe's stiffness: STICK_STIFFNESS tau_max / K at the mean load, critically damped for 18 kg). The
    # shear force is Janosi-Hanamoto's (c A + F tan(phi)) (1 - exp(-j / K)) at that step's
    # normal force F with j the distance dragged since first contact (Wong's j), to rounding,
    # wherever the load is falling or steady; where it rises the spring catches up within a
    # slip of K / STICK_STIFFNESS or so, and over the whole drag the force's mean is within 1 % of eq. 4.3's.
    from grouser.soil.grid import fixed_grid
    from grouser.soil.params import soil_params
    from grouser.soil.shear import shoe_shear
    from grouser.soil.shoe import STICK_STIFFNESS

    s = load_soil("dry_sand")
    params = soil_params(s)
    c, tp, K = _shear("dry_sand")
    L, W, dt, v = 0.154, 0.379, 1e-4, -0.2                 # 20 % slip at 1 m/s
    g = fixed_grid((-2.0, 1.0), (-0.5, 0.5), L / 3)
    F_mean = g.plate_force(params, (0.9, 0.0), (1.0, 0.0), L, W, 0.0, -0.02)[0]
    k = STICK_STIFFNESS * (c * L * W + F_mean * tp) / K
    state = np.zeros(3)
    x = 0.5
    on = falling = 0
    sums = np.zeros(2)
    for step in range(8000):
        t = step * dt
        z = 0.02 + 0.015 * math.cos(2 * math.pi * t / 0.3)      # a wheel every 0.3 s
        F, _, area, _ = g.plate_force(params, (x, 0.0), (1.0, 0.0), L, W, 0.0, -z, commit=True)
        x += v * dt
        if F <= 0.0:
            continue              # off the soil on its rebound: the shoe's law holds the state
        tmax = c * area + F * tp
        f1, f2 = shoe_shear(state, 0, tmax, v, 0.0, dt, K, k, 2.0 * math.sqrt(k * 18.0))
        jh = tmax * -math.expm1(-state[2] / K)
        assert f2 == 0.0 and 0.0 <= f1 <= jh * (1 + 1e-12)        # forward, never past eq. 4.3
        on += 1
        sums += (f1, jh)
        if math.sin(2 * math.pi * t / 0.3) > 0.05:              # sinkage falling
            falling += 1
            assert f1 == pytest.approx(jh, rel=1e-9)
    assert on > 4000 and falling > 1000
    assert sums[0] == pytest.approx(sums[1], rel=0.01)
