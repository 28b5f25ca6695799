"""The pieces that make the parked chain's closed form fast (track/segmented/build.py) give what
the plain code they replace gives, to the bit: the chain's tension is a finite difference of
the belt's length (static_tension), where one unit in the last place of a length moves T by
~5e-9 of itself, so "close" would not do. Each is checked against the obvious version, written
out here: np.interp on the sampled belt, spec/derived.py belt_points, the 40 halvings of the
pin walk, the masked loop over circles of the top run."""
import math

import numpy as np
import pytest

from grouser.spec.derived import belt_geometry, belt_points, loop_geometry
from grouser.spec.io import load_vehicle
from grouser.track.segmented import build as seg
from grouser.track.segmented.hull import upper_hull

VEHICLES = ["m113", "hsv50", "farm40", "crawler46", "robot"]


def _sampled(a, lift, samples=20000):
    loop = seg._wrap_loop(a, lift)
    length = loop_geometry(loop)["length"]
    s = np.linspace(0.0, length, samples + 1)
    return loop, length, s


@pytest.mark.parametrize("name", VEHICLES)
def test_belt_samples_and_their_interpolation_are_belt_points_and_np_interp(name):
    a = load_vehicle(name).tracks.right
    loop, length, s = _sampled(a, 0.3 * a.idler.mount.travel[1])
    pts = seg._belt_points(loop, s)
    # Bit for bit where numpy's cosine and sine are the C library's (this machine's); a numpy
    # with its own vectorised ones may differ in the last place, 1e-16 of a metre.
    np.testing.assert_allclose(pts, np.array(belt_points(loop, s.tolist())), rtol=0, atol=1e-13)
    belt = seg._SampledBelt(s, pts, length)
    rng = np.random.default_rng(1)
    # Arbitrary arc lengths, past the end (they wrap), and the samples themselves.
    si = np.concatenate([rng.uniform(0.0, 2.0 * length, 3000), s[::97], [0.0, length]])
    wrapped = si % length
    want = np.stack([np.interp(wrapped, s, pts[:, 0]), np.interp(wrapped, s, pts[:, 1])], axis=1)
    assert np.array_equal(np.array([belt.at(v) for v in si.tolist()]), want)


def _halvings(at, s0, c):
    """The pin walk's step as it was written: 40 halvings, every point measured."""
    px, pz = at(s0)
    lo, hi = s0 + 0.5 * c, s0 + 1.5 * c
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        qx, qz = at(mid)
        if math.hypot(qx - px, qz - pz) < c:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


@pytest.mark.parametrize("name", ["m113", "hsv50", "robot"])
def test_next_pin_takes_the_same_halvings_as_measuring_every_point(name):
    a = load_vehicle(name).tracks.left
    loop, length, s = _sampled(a, 0.0)
    belt = seg._SampledBelt(s, seg._belt_points(loop, s), length)
    c = length / a.track.shoes
    # From every sample of a few hundred, round the whole belt: spans, arcs, their joins, the end.
    for s0 in np.linspace(0.0, length, 301).tolist():
        for chord in (c, 0.99 * c, 1.01 * c):
            assert belt.next_pin(s0, chord) == _halvings(belt.at, s0, chord)


def _top_run_masked(wrap, lift, samples):
    """top_run_sag's circle tops as they were written: one masked update per circle."""
    loop = wrap.loop(lift)
    (sx, sz, sr), (ix, iz, ir) = loop[wrap.names.index("sprocket")], loop[wrap.k]
    x = np.linspace(min(sx, ix), max(sx, ix), samples)
    top = np.full(samples, -np.inf)
    for cx, cz, r in loop:
        inside = np.abs(x - cx) <= r
        top[inside] = np.maximum(top[inside], cz + np.sqrt(np.maximum(r * r - (x[inside] - cx) ** 2, 0.0)))
    top[0] = (sz + sr) if sx < ix else (iz + ir)
    top[-1] = (iz + ir) if sx < ix else (sz + sr)
    return x, top


def _wrap_loop_plain(a, lift):
    """_wrap_loop as it was written: the hull found again for every lift."""
    g, p = belt_geometry(a), a.track.pitch
    return [(*(seg.idler_at(a, lift) if name == "idler" else (c.x, c.z)),
             seg.pitch_radius(a) if name == "sprocket" else math.sqrt(c.r ** 2 + 0.25 * p * p))
            for name, c in zip(g["names"], g["loop"])]


@pytest.mark.parametrize("name", VEHICLES)
def test_the_pin_loop_is_wrap_loop_and_loop_geometry_at_every_lift(name):
    a = load_vehicle(name).tracks.right
    wrap = seg._PinLoop(a)
    lo, hi = a.idler.mount.travel
    for lift in np.linspace(-hi, -lo, 41).tolist():
        loop = _wrap_loop_plain(a, lift)
        assert wrap.loop(lift) == loop
        assert wrap.length(lift) == loop_geometry(loop)["length"]
        x, top = _top_run_masked(wrap, lift, 801)
        got = wrap.top_run(lift, 801)
        assert np.array_equal(got[0], x) and np.array_equal(got[1], top)
        taut = float(np.hypot(np.diff(x), np.diff(upper_hull(x, top))).sum())
        assert got[2] == taut


def test_upper_hull_reads_between_its_points_as_np_interp_does():
    # The least concave majorant, read at the samples by its own walk: np.interp's values to the
    # bit (nodes exactly, the same slope formula between, constant past the ends), and the hull
    # over every point (it is a majorant) touching the highest.
    from grouser.track.segmented.hull import _interp_sorted

    rng = np.random.default_rng(3)
    for n in (1, 2, 5, 40, 801):
        x = np.sort(rng.uniform(-2.0, 2.0, n))
        z = rng.normal(size=n)
        z[rng.uniform(size=n) < 0.2] = -np.inf
        if not np.isfinite(z).any():
            z[0] = 0.0
        hull = upper_hull(x, z)
        ok = np.isfinite(z)
        assert np.all(hull[ok] >= z[ok] - 1e-12) and hull[ok].max() == z[ok].max()
        xs = np.sort(np.concatenate([x, rng.uniform(-3.0, 3.0, 50)]))
        k = np.flatnonzero(ok)
        np.testing.assert_array_equal(_interp_sorted(xs, x[k], z[k], k.size), np.interp(xs, x[k], z[k]))
    with pytest.raises(ValueError, match="no point with a finite height"):
        upper_hull(np.arange(3.0), np.full(3, -np.inf))
