"""Penetration-area normal force law (contact/area_law.py) against RobSim, eqs. 1-3.

segment_overlap(ua, wa, ub, wb, cx, cz, R) -> (area, length inside the circle, nx, nz): the
area of the circle inside the ground below the segment a-b (track-plane (u, w) coordinates,
ground below the polyline), computed exactly; RobSim eq. 3, S = (4/3) sqrt(2R) delta^1.5, is its
small-penetration limit. flat_force is eq. 3 itself.

Tolerances: the closed forms are a few dozen floating-point operations, so 1e-12 relative is
round-off (asin near +-1 loses a little more: 1e-10 there); sums over n pieces accumulate ~n
ulps: 1e-11 for n <= 200; scipy's adaptive quadrature is trusted to 1e-9. Any wrong coefficient
(2/3 vs 4/3, sqrt(R) vs sqrt(2R)) or a lost piece is an O(1) error.
"""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from grouser.contact.area_law import flat_force, segment_overlap

R = 0.305          # M113 road wheel radius, m


def _circular_segment(d, radius=R):
    """Area of the part of a circle beyond a line at distance d from its centre."""
    return radius ** 2 * math.acos(d / radius) - d * math.sqrt(radius ** 2 - d ** 2)


def _eq3(delta, radius=R):
    return 4.0 / 3.0 * math.sqrt(2.0 * radius) * delta ** 1.5


def _flat(delta, u0=-5.0, u1=5.0, radius=R):
    """Level ground w = 0 from u0 to u1 under a circle at u = 0 whose bottom is delta deep."""
    return segment_overlap(u0, 0.0, u1, 0.0, 0.0, radius - delta, radius)


def _overlap_quad(ua, wa, ub, wb, cx, cz, radius):
    """The definition by quadrature: the buried height clamp(w(u) - b(u), 0, t(u) - b(u)) of the
    circle's vertical chord at u (b, t its lower and upper arcs), integrated over the segment."""
    m = (wb - wa) / (ub - ua)

    def buried(u):
        s = math.sqrt(max(0.0, radius ** 2 - (u - cx) ** 2))
        w = wa + m * (u - ua)
        return min(max(w - (cz - s), 0.0), 2 * s)

    lo, hi = max(min(ua, ub), cx - radius), min(max(ua, ub), cx + radius)
    if hi <= lo:
        return 0.0
    return quad(buried, lo, hi, epsabs=1e-15, epsrel=1e-12, limit=400)[0]


@pytest.mark.parametrize("delta", [1e-5, 1e-3, 0.01, 0.03, 0.2])
def test_flat_segment_is_the_circular_segment(delta):
    area, length, nx, nz = _flat(delta)
    assert area == pytest.approx(_circular_segment(R - delta), rel=1e-10)
    assert length == pytest.approx(2 * math.sqrt(2 * R * delta - delta ** 2), rel=1e-10)
    assert (nx, nz) == (pytest.approx(0.0, abs=1e-15), pytest.approx(1.0, rel=1e-15))


@pytest.mark.parametrize("delta", [1e-6, 1e-4, 1e-3])
def test_small_penetration_is_robsim_eq3(delta):
    # RobSim eq. 2-3 is the small-penetration form: S = (4/3) sqrt(2R) delta^1.5 (1 + O(delta/R)).
    # The exact area falls below it by (3/20) delta/R to first order: check the order and its
    # coefficient, which no other approximation shares.
    area, *_ = _flat(delta)
    phi = math.sqrt(2.0 * delta / R)
    assert _eq3(delta) == pytest.approx(2.0 / 3.0 * R ** 2 * phi ** 3, rel=1e-12)   # eq. 2 form
    rel = 1.0 - area / _eq3(delta)
    assert rel == pytest.approx(0.15 * delta / R, rel=0.01)


@pytest.mark.parametrize("slope", [0.0, 0.3, -1.1, 2.5])
def test_tilted_ground_same_area_as_level(slope):
    # The area depends only on the circle and the line: a line at distance d from the centre cuts
    # off the same circular segment whatever its slope, and the normal is the line's upward one.
    d = R - 0.012
    m = math.tan(slope)
    # Line w = m u + c through the point at distance d below the centre along its normal.
    n = np.array([-m, 1.0]) / math.hypot(m, 1.0)
    cx, cz = 0.3, 0.7
    foot = np.array([cx, cz]) - d * n
    c = foot[1] - m * foot[0]
    ua, ub = cx - 2.0, cx + 2.0
    area, length, nx, nz = segment_overlap(ua, m * ua + c, ub, m * ub + c, cx, cz, R)
    assert area == pytest.approx(_circular_segment(d), rel=1e-10)
    assert length == pytest.approx(2 * math.sqrt(R ** 2 - d ** 2), rel=1e-10)
    assert (nx, nz) == (pytest.approx(n[0], rel=1e-12, abs=1e-15), pytest.approx(n[1], rel=1e-12))


def test_segment_direction_does_not_matter():
    a = segment_overlap(-0.1, 0.05, 0.2, -0.02, 0.0, 0.28, R)
    b = segment_overlap(0.2, -0.02, -0.1, 0.05, 0.0, 0.28, R)
    assert a == pytest.approx(b, rel=1e-15)


@pytest.mark.parametrize("n", [2, 7, 200])
def test_splitting_a_straight_segment_keeps_the_area(n):
    # The area is an integral along the ground: pieces sum to the whole, whatever the cuts, so
    # sampling the terrain finer never double counts.
    rng = np.random.default_rng(n)
    m, c = 0.4, -0.05
    cx, cz = 0.02, R - 0.07
    whole, wlen, *_ = segment_overlap(-1.0, m * -1.0 + c, 1.0, m * 1.0 + c, cx, cz, R)
    edges = np.concatenate([[-1.0], np.sort(rng.uniform(-1.0, 1.0, n - 1)), [1.0]])
    parts = [segment_overlap(a, m * a + c, b, m * b + c, cx, cz, R) for a, b in zip(edges[:-1], edges[1:])]
    assert sum(p[0] for p in parts) == pytest.approx(whole, rel=1e-11)
    assert sum(p[1] for p in parts) == pytest.approx(wlen, rel=1e-11)


@pytest.mark.parametrize("ua, ub", [(-0.5, 0.03), (0.07, 0.2), (-0.07, -0.02), (0.01, 0.05), (-0.2, 0.31)])
def test_partial_chord_is_the_partial_integral(ua, ub):
    # A segment covering part of the chord: the integral of the buried height over its extent.
    delta = 0.01
    area, *_ = _flat(delta, ua, ub)
    want = _overlap_quad(ua, 0.0, ub, 0.0, 0.0, R - delta, R)
    assert area == pytest.approx(want, rel=1e-9)
    assert 0.0 < area < _circular_segment(R - delta)


def test_steep_segment_beside_the_wheel_against_quadrature():
    # A coarsely sampled bump flank just ahead of a wheel (the case that once gave a wheel the
    # bump did not touch a spurious load): the exact overlap is the quadrature's, zero when the
    # segment passes clear of the circle.
    cx, cz = 0.0, R - 0.01
    for ua, wa, ub, wb in [(0.15, 0.0, 0.227, 0.045), (0.10, 0.0, 0.177, 0.05), (0.25, 0.05, 0.327, 0.0)]:
        area, *_ = segment_overlap(ua, wa, ub, wb, cx, cz, R)
        assert area == pytest.approx(_overlap_quad(ua, wa, ub, wb, cx, cz, R), rel=1e-9, abs=1e-14)
    # Clear of the circle (its rim at u = 0.2 is ~7 cm up): nothing.
    assert segment_overlap(0.2, 0.0, 0.277, 0.05, cx, cz, R)[0] == 0.0


def test_no_area_when_circle_is_above_or_beside():
    assert _flat(-0.001)[0] == 0.0
    assert _flat(0.0)[0] == 0.0
    # Penetrating the ground's line but beyond the segment's end, or a zero-length segment.
    assert _flat(0.01, 0.31, 1.0)[0] == 0.0
    assert _flat(0.01, -1.0, -0.31)[0] == 0.0
    assert _flat(0.01, 0.1, 0.1)[0] == 0.0


def test_fully_buried_circle():
    # Ground far above the wheel: the whole disc is inside, pi R^2, with no ground line inside.
    area, length, *_ = segment_overlap(-1.0, 2.0, 1.0, 2.0, 0.0, 0.0, R)
    assert area == pytest.approx(math.pi * R ** 2, rel=1e-12)
    assert length == 0.0


@pytest.mark.parametrize("delta", [1e-4, 0.005, 0.02])
def test_flat_force_is_robsim_eq3(delta):
    kappa = 1e7
    f = flat_force(kappa, R, delta)
    assert f == pytest.approx(4.0 / 3.0 * kappa * math.sqrt(2 * R) * delta ** 1.5, rel=1e-12)
    # RobSim eq. 1, F = kappa S, with S -> the exact area as delta/R -> 0 (3/20 delta/R apart).
    area, *_ = _flat(delta)
    assert f == pytest.approx(kappa * area, rel=0.2 * delta / R)


def test_flat_force_exponent_is_hertzian():
    # RobSim notes the 3/2 exponent of Hertz contact: doubling delta multiplies F by 2^1.5.
    assert flat_force(1e6, R, 0.02) / flat_force(1e6, R, 0.01) == pytest.approx(2 ** 1.5, rel=1e-12)


def test_flat_force_zero_without_penetration():
    assert flat_force(1e7, R, 0.0) == 0.0
    assert flat_force(1e7, R, -0.01) == 0.0


def test_polyline_overlap_equals_the_sum_of_its_segments():
    # polyline_overlap merges the arc integrals of consecutive segments; merging is exact
    # algebra, so it must agree with segment-by-segment sums to rounding (1e-12 relative).
    from grouser.contact.area_law import polyline_overlap

    rng = np.random.default_rng(7)
    for _ in range(200):
        u = np.linspace(0.4, -0.4, 12)
        w = rng.normal(0.0, 0.05, 12) - 0.25 + 0.1 * rng.random()
        cx, R = rng.normal(0.0, 0.05), 0.3
        area, sx, sz, _, _ = polyline_overlap(u, w, 0, 11, cx, 0.0, R)
        parts = [segment_overlap(u[i], w[i], u[i + 1], w[i + 1], cx, 0.0, R) for i in range(11)]
        assert area == pytest.approx(sum(p[0] for p in parts), rel=1e-12, abs=1e-15)
        assert sx == pytest.approx(sum(p[1] * p[2] for p in parts), abs=1e-12)
        assert sz == pytest.approx(sum(p[1] * p[3] for p in parts), abs=1e-12)
