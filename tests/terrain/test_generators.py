"""Generated terrains against their closed forms, and ISO 8608 roads against the standard's PSD."""
import math

import numpy as np
import pytest
from scipy.signal import welch

from grouser.spec import terrain as ts
from grouser.terrain import build_terrain, height, height_normal
from grouser.terrain import generators as gen


def test_stairs_heights_are_whole_rises_on_each_tread():
    s = ts.Stairs(start=2.0, rise=0.17, run=0.28, steps=6, landing=3.0)
    t = build_terrain(s)
    k = np.arange(6)
    tread_mid = s.start + (k + 0.5) * s.run
    tread_mid[-1] = s.start + 5 * s.run + 0.5 * s.landing    # the top step is the landing
    np.testing.assert_allclose(height(t, tread_mid, 0.0), (k + 1) * s.rise, atol=1e-15)
    # On each riser the upper edge, before the flight the ground, beyond it the top.
    np.testing.assert_allclose(height(t, s.start + k * s.run, 0.0), (k + 1) * s.rise, atol=1e-15)
    np.testing.assert_allclose(height(t, [0.0, 50.0], 0.0), [0.0, 6 * s.rise], atol=1e-15)
    np.testing.assert_allclose(height_normal(t, tread_mid, 0.0)[1], [[0, 0, 1]] * 6, atol=1e-15)


@pytest.mark.parametrize("h", [0.1, -0.15])
def test_step_goes_from_zero_to_its_height_at_start(h):
    t = build_terrain(ts.Step(start=2.0, height=h))
    np.testing.assert_allclose(height(t, [1.999, 2.0, 2.001, 9.0], 0.0), [0.0, max(h, 0.0), h, h],
                               atol=1e-15)


def test_bump_follows_its_cosine():
    b = ts.Bump(start=2.0, height=0.1, length=0.5)
    t = build_terrain(b)
    x = np.random.default_rng(0).uniform(1.0, 3.0, 500)
    s = np.clip((x - b.start) / b.length, 0.0, 1.0)
    # Chord error of BUMP_SEGMENTS linear pieces: h pi^2 / (4 * 512^2) < 1e-5 h.
    np.testing.assert_allclose(height(t, x, 0.0), 0.5 * b.height * (1 - np.cos(2 * np.pi * s)),
                               rtol=0, atol=1e-5 * b.height)


def test_ditch_walls_and_bottom():
    d = ts.Ditch(start=2.0, depth=0.3, width=1.0, wall_slope="60 deg")
    t = build_terrain(d)
    wall = d.depth / math.tan(d.wall_slope)
    x = np.array([1.0, 2.0 + wall / 2, 2.5, 3.0 - wall / 2, 4.0])
    z, n = height_normal(t, x, 0.0)
    np.testing.assert_allclose(z, [0.0, -d.depth / 2, -d.depth, -d.depth / 2, 0.0], atol=1e-15)
    # The walls lean at wall_slope: the normal tilts from vertical by that angle.
    assert math.atan2(-n[1, 0], n[1, 2]) == pytest.approx(-d.wall_slope, abs=1e-12)
    assert math.atan2(-n[3, 0], n[3, 2]) == pytest.approx(d.wall_slope, abs=1e-12)


def test_iso8608_class_values_follow_the_standard():
    # ISO 8608:1995 Table 1 geometric means, m^3, and the PSD's n^-2 law.
    assert gen.ISO_GD0["A"] == pytest.approx(16e-6) and gen.ISO_GD0["D"] == pytest.approx(1024e-6)
    assert gen.ISO_GD0["H"] == pytest.approx(4 ** 7 * 16e-6)
    assert gen.iso8608_psd("D", [0.1, 0.2]) == pytest.approx([1024e-6, 256e-6])


def test_iso8608_road_variance_equals_the_band_integral():
    # Each cosine carries its bin's integral of Gd, so the variance is the band integral; what is
    # left is the last sample closing the period (1 in 4000) and the mean removed: 1 % is ample.
    for seed in range(3):
        _, z = gen.iso8608_paths("D", 200.0, 0.05, seed=seed, paths=2)
        np.testing.assert_allclose(z.var(axis=1), gen.iso8608_variance("D"), rtol=0.01)


def test_iso8608_welch_psd_matches_class_d():
    # Welch segments of 4096 samples (205 m) averaged over a 2 km road: the band power between
    # 0.1 and 1 cycles/m within 15 % of the integral of Gd (the estimate's leakage and scatter are
    # a few per cent; seed 3 gives 0.03 %), and the log-log slope within 0.05 of -2.
    x, z = gen.iso8608_paths("D", 2000.0, 0.05, seed=3)
    n, psd = welch(z[0], fs=1.0 / (x[1] - x[0]), nperseg=4096)
    band = (n >= 0.1) & (n <= 1.0)
    power = np.trapezoid(psd[band], n[band])
    assert power == pytest.approx(gen.iso8608_variance("D", n[band][0], n[band][-1]), rel=0.15)
    assert np.polyfit(np.log(n[band]), np.log(psd[band]), 1)[0] == pytest.approx(-2.0, abs=0.05)


def test_iso8608_road_is_reproducible_and_classes_scale_by_two():
    a = build_terrain(ts.ISO8608(road_class="D", seed=7, length=50.0))
    b = build_terrain(ts.ISO8608(road_class="D", seed=7, length=50.0))
    c = build_terrain(ts.ISO8608(road_class="D", seed=8, length=50.0))
    e = build_terrain(ts.ISO8608(road_class="E", seed=7, length=50.0))
    np.testing.assert_array_equal(a.grid_z, b.grid_z)
    assert abs(np.corrcoef(a.grid_z[0], c.grid_z[0])[0, 1]) < 0.9
    # Same phases, Gd four times larger: the heights exactly double.
    np.testing.assert_allclose(e.grid_z, 2.0 * a.grid_z, rtol=1e-12, atol=1e-15)


def test_iso8608_wheel_paths_are_independent_and_every_lane_has_the_class_variance():
    s = ts.ISO8608(road_class="C", length=2000.0, width=4.0, gauge=2.0, resolution=0.1, start=0.0)
    t = build_terrain(s)
    x, paths = gen.iso8608_paths("C", s.length, s.resolution, s.seed, paths=2)
    y = t.grid_y0 + t.grid_dy * np.arange(t.grid_z.shape[0])
    left, right = np.flatnonzero(np.isclose(y, 1.0))[0], np.flatnonzero(np.isclose(y, -1.0))[0]
    # cos(pi/2) is 6e-17, not 0: equal to round-off.
    np.testing.assert_allclose(t.grid_z[left], paths[0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(t.grid_z[right], paths[1], rtol=0, atol=1e-15)
    # Independent phases over 2 km: the sample correlation is within a few hundredths of zero.
    assert abs(np.corrcoef(paths[0], paths[1])[0, 1]) < 0.1
    # cos^2 + sin^2 = 1 across the blend, so every row keeps the class variance; 2 %: between the
    # paths the blend adds 2 cos sin cov(left, right), and two independent 2 km lanes have a sample
    # correlation of about 1 %.
    np.testing.assert_allclose(t.grid_z.var(axis=1), gen.iso8608_variance("C"), rtol=0.02)
    # Beyond the paths the nearer one extends; x before start is the flat lead-in at 0.
    np.testing.assert_allclose(t.grid_z[0], paths[1], rtol=0, atol=1e-15)
    assert height(t, -5.0, 0.3) == 0.0
