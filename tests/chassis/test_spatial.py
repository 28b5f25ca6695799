"""Spatial-algebra helpers (chassis/spatial.py) against NumPy written the textbook way
(Featherstone 2008, ch. 2): 6x6 cross-product matrices, parallel-axis theorem, point forces.

Tolerance 1e-12 relative: each helper is a handful of products and sums, so only round-off of a
few ulps separates it from the NumPy form; a swapped index or sign is an O(1) difference.
"""
import numpy as np
import pytest

from grouser.chassis.spatial import (add_point_force, crf, crm, cross3, spatial_inertia,
                                     spatial_inertia_np)
from reference.chassis import skew

TOL = 1e-12


def _crm_matrix(v):
    """Featherstone eq. 2.31: v x = [[w x, 0], [u x, w x]] for v = (w; u)."""
    w, u = v[:3], v[3:]
    return np.block([[skew(w), np.zeros((3, 3))], [skew(u), skew(w)]])


@pytest.fixture
def rng():
    return np.random.default_rng(42)


def test_cross3(rng):
    for _ in range(5):
        a, b = rng.normal(size=3), rng.normal(size=3)
        out = np.zeros(3)
        cross3(a, b, out)
        np.testing.assert_allclose(out, np.cross(a, b), rtol=TOL, atol=TOL)


def test_motion_cross_product(rng):
    for _ in range(5):
        v, m = rng.normal(size=6), rng.normal(size=6)
        out = np.zeros(6)
        crm(v, m, out)
        np.testing.assert_allclose(out, _crm_matrix(v) @ m, rtol=TOL, atol=TOL)


def test_force_cross_product_is_minus_transpose(rng):
    # v x* = -(v x)^T (Featherstone eq. 2.32); and power is conserved: (v x m) . f + m . (v x* f) = 0.
    for _ in range(5):
        v, f, m = rng.normal(size=6), rng.normal(size=6), rng.normal(size=6)
        out = np.zeros(6)
        crf(v, f, out)
        np.testing.assert_allclose(out, -_crm_matrix(v).T @ f, rtol=TOL, atol=TOL)
        vm = np.zeros(6)
        crm(v, m, vm)
        assert abs(vm @ f + m @ out) < TOL * 10


def test_spatial_inertia_parallel_axis(rng):
    for _ in range(5):
        mass = rng.uniform(1.0, 100.0)
        c = rng.normal(size=3)
        A = rng.normal(size=(3, 3))
        Ic = A @ A.T + np.eye(3)
        out = np.zeros((6, 6))
        spatial_inertia(mass, c, Ic, out)
        # Parallel-axis theorem: I_O = I_c + m (|c|^2 1 - c c^T); coupling m [c]x.
        I_O = Ic + mass * (c @ c * np.eye(3) - np.outer(c, c))
        want = np.block([[I_O, mass * skew(c)], [mass * skew(c).T, mass * np.eye(3)]])
        np.testing.assert_allclose(out, want, rtol=TOL, atol=TOL * mass * 10)
        np.testing.assert_allclose(spatial_inertia_np(mass, c, Ic), want, rtol=TOL, atol=TOL * mass * 10)


def test_spatial_inertia_gives_momentum_and_energy(rng):
    # h = I V is (angular momentum about O; linear momentum) of a body moving with V = (w; v_O);
    # 1/2 V.I V its kinetic energy: checked from the com velocity v_c = v_O + w x c.
    mass, c = 7.5, rng.normal(size=3)
    A = rng.normal(size=(3, 3))
    Ic = A @ A.T + np.eye(3)
    I = spatial_inertia_np(mass, c, Ic)
    V = rng.normal(size=6)
    w, vO = V[:3], V[3:]
    vc = vO + np.cross(w, c)
    h = I @ V
    np.testing.assert_allclose(h[3:], mass * vc, rtol=TOL)
    np.testing.assert_allclose(h[:3], Ic @ w + np.cross(c, mass * vc), rtol=1e-11)
    assert 0.5 * V @ I @ V == pytest.approx(0.5 * mass * vc @ vc + 0.5 * w @ Ic @ w, rel=TOL)


def test_add_point_force_accumulates_moment_about_O(rng):
    f = rng.normal(size=6)
    start = f.copy()
    p, F = rng.normal(size=3), rng.normal(size=3)
    add_point_force(f, p[0], p[1], p[2], F[0], F[1], F[2])
    np.testing.assert_allclose(f - start, np.concatenate([np.cross(p, F), F]), rtol=TOL, atol=TOL)
