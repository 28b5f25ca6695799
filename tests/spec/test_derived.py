"""Derived quantities: the track loop, the belt's length and centroid, mass and cg."""
import math

import numpy as np

import pytest

import grouser
from grouser.spec.derived import Circle, belt_geometry, loop_geometry, mass_properties, track_loop
from grouser.spec.io import library_names, vehicle_dict
from grouser.spec.vehicle import TrackAssembly

WHEEL = {"radius": 0.05, "mass": 1.0, "inertia": [0, 0, 0], "suspension": {"type": "rigid"}}


def _assembly(sprocket, idler, wheels, rollers=()):
    """A TrackAssembly from (x, z, r) circles, wheels front to back."""
    return TrackAssembly.model_validate({
        "y": 1.0,
        "sprocket": {"position": sprocket[:2], "radius": sprocket[2], "mass": 1.0, "inertia": [0, 0, 0]},
        "idler": {"position": idler[:2], "radius": idler[2], "mass": 1.0, "inertia": [0, 0, 0],
                  "tensioner": {"type": "constant_force", "force": 1.0}},
        "roadwheels": [{**WHEEL, "position": w[:2], "radius": w[2]} for w in wheels],
        "support_rollers": [{"position": r[:2], "radius": r[2]} for r in rollers],
        "track": {"width": 0.3, "thickness": 0.05, "pitch": 0.1, "shoes": 40, "shoe_mass": 1.0,
                  "massless": {"stiffness": 1e6}},
    })


# --- belt length and centroid ---------------------------------------------------------------

def test_two_equal_pulleys_closed_form():
    # A road wheel hidden inside the loop is not on the hull; the belt is 2 C + 2 pi r.
    c, r = 3.7, 0.3
    a = _assembly((0.0, 0.0, r), (-c, 0.0, r), [(-1.0, 0.0, 0.1)])
    g = belt_geometry(a)
    assert g["names"] == ["sprocket", "idler"]
    assert g["length"] == pytest.approx(2 * c + 2 * math.pi * r, abs=1e-9)
    assert g["centroid"] == pytest.approx((-c / 2, 0.0), abs=1e-12)
    assert g["spans"] == pytest.approx([c, c], abs=1e-12)
    assert g["wrap"] == pytest.approx([math.pi, math.pi], abs=1e-12)


@pytest.mark.parametrize("r1, r2, c", [(0.3, 0.1, 2.0), (0.1, 0.45, 1.3), (0.26, 0.255, 3.95)])
def test_two_unequal_pulleys_closed_form(r1, r2, c):
    # Open belt: L = 2 sqrt(C^2 - (r1 - r2)^2) + pi (r1 + r2) + 2 (r1 - r2) asin((r1 - r2) / C).
    a = _assembly((0.0, 0.0, r1), (-c * math.cos(0.2), -c * math.sin(0.2), r2), [(-0.5, -0.1, 0.02)])
    exact = 2 * math.sqrt(c * c - (r1 - r2) ** 2) + math.pi * (r1 + r2) + 2 * (r1 - r2) * math.asin((r1 - r2) / c)
    g = belt_geometry(a)
    assert g["length"] == pytest.approx(exact, abs=1e-9)
    assert sum(g["wrap"]) == pytest.approx(2 * math.pi, abs=1e-12)
    big, small = (0, 1) if r1 > r2 else (1, 0)
    assert g["wrap"][big] == pytest.approx(math.pi + 2 * math.asin(abs(r1 - r2) / c), abs=1e-12)
    assert g["wrap"][small] == pytest.approx(math.pi - 2 * math.asin(abs(r1 - r2) / c), abs=1e-12)


def test_loop_geometry_on_circles_directly():
    # Three equal circles at the corners of a right triangle: 3 sides + one full turn of arc.
    g = loop_geometry([(0.0, 0.0, 0.1), (0.0, -0.3, 0.1), (-0.4, -0.3, 0.1)])
    assert g["length"] == pytest.approx(0.3 + 0.4 + 0.5 + 2 * math.pi * 0.1, abs=1e-12)
    assert g["spans"] == pytest.approx([0.3, 0.4, 0.5], abs=1e-12)
    assert g["directions"][0] == pytest.approx((0.0, -1.0), abs=1e-12)
    assert loop_geometry([Circle(1.0, 2.0, 0.5)]) == {
        "length": math.pi, "centroid": (1.0, 2.0), "spans": [], "directions": [], "wrap": [2 * math.pi]}


def _sampled_hull(circles, k=2000):
    """Reference: perimeter and boundary centroid of the convex hull of points on the circles."""
    pts = sorted({(c.x + c.r * math.cos(2 * math.pi * i / k), c.z + c.r * math.sin(2 * math.pi * i / k))
                  for c in circles for i in range(k)})

    def half(points):
        out = []
        for p in points:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (p[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    hull = half(pts) + half(pts[::-1])
    length = mx = mz = 0.0
    for p, q in zip(hull, hull[1:] + hull[:1]):
        s = math.hypot(q[0] - p[0], q[1] - p[1])
        length += s
        mx += s * (p[0] + q[0]) / 2
        mz += s * (p[1] + q[1]) / 2
    return length, (mx / length, mz / length)


@pytest.mark.parametrize("name", library_names("vehicles"))
def test_belt_matches_a_sampled_convex_hull(name):
    v = grouser.load_vehicle(name)
    a = v.tracks.left
    every = [Circle(*a.sprocket.position, a.sprocket.radius), Circle(*a.idler.position, a.idler.radius)]
    every += [Circle(*w.position, w.radius) for w in a.roadwheels]
    every += [Circle(*s.position, s.radius) for s in a.support_rollers]
    length, centroid = _sampled_hull(every)
    g = belt_geometry(a)
    assert g["length"] == pytest.approx(length, rel=2e-6)
    assert g["centroid"] == pytest.approx(centroid, abs=1e-5)


def test_symmetric_loop_centroid():
    g = belt_geometry(grouser.load_vehicle("crawler46").tracks.left)
    assert g["centroid"] == pytest.approx((1.625, 0.0), abs=1e-12)


# --- the loop: which circles, in which order --------------------------------------------------

def test_m113_loop_order_front_sprocket():
    g = belt_geometry(grouser.load_vehicle("m113").tracks.left)
    assert g["names"] == ["sprocket", "roadwheel1", "roadwheel2", "roadwheel3", "roadwheel4", "roadwheel5", "idler"]
    assert g["loop"][0] == (0.0, 0.0, 0.2605)
    assert sum(g["wrap"]) == pytest.approx(2 * math.pi, abs=1e-12)
    # The bottom run goes backward between the road wheels, flat on them.
    assert g["directions"][1] == pytest.approx((-1.0, 0.0), abs=1e-12)
    assert g["spans"][1] == pytest.approx(0.667, abs=1e-12)
    assert g["wrap"][2] == pytest.approx(0.0, abs=1e-12)


def test_rear_sprocket_loop_order_and_collinear_wheels_all_kept():
    # crawler46: the road wheels and top rollers all touch the straight runs (seed 002 Fig. 46).
    a = grouser.load_vehicle("crawler46").tracks.left
    assert belt_geometry(a)["names"] == [
        "sprocket", "roller3", "roller2", "roller1", "idler",
        "roadwheel1", "roadwheel2", "roadwheel3", "roadwheel4", "roadwheel5"]
    assert track_loop(a)[4] == Circle(3.25, 0.0, 0.79906)


def test_circles_inside_the_loop_are_left_out():
    a = _assembly((0.0, 0.0, 0.3), (-3.0, 0.0, 0.3), [(-1.0, -0.25, 0.1), (-2.0, -0.25, 0.1)],
                  rollers=[(-1.5, 0.1, 0.1), (-2.5, 0.35, 0.1)])
    g = belt_geometry(a)
    # Front sprocket: down the front, back along the bottom, forward along the top.
    assert g["names"] == ["sprocket", "roadwheel1", "roadwheel2", "idler", "roller2"]
    assert track_loop(a) == g["loop"]


def test_sprocket_inside_the_loop_is_an_error():
    a = _assembly((-1.0, 0.0, 0.05), (-2.0, 0.0, 0.3), [(0.0, 0.0, 0.3)])
    with pytest.raises(ValueError, match="sprocket lies inside the loop"):
        track_loop(a)


# --- mass and cg ---------------------------------------------------------------------------

def test_m113_total_mass_from_the_table():
    # shared/data/m113.md: hull + 2 x (sprocket + idler + carrier + 5 x (wheel + arm) + 63 shoes).
    by_hand = 7819.24 + 2 * (27.68 + 25.76 + 10 + 5 * (35.56 + 75.26) + 63 * 18.02)
    assert by_hand == pytest.approx(11324.84, abs=1e-9)
    mp = mass_properties(grouser.load_vehicle("m113"))
    assert mp.total_mass == pytest.approx(11324.8, rel=1e-3)
    assert mp.total_mass == pytest.approx(by_hand, abs=1e-9)
    assert sum(m for _, m, _ in mp.bodies) == pytest.approx(by_hand, abs=1e-9)


@pytest.mark.parametrize("name", library_names("vehicles"))
def test_symmetric_vehicles_have_cg_on_the_centre_line(name):
    mp = mass_properties(grouser.load_vehicle(name))
    assert mp.cg[1] == 0.0


def test_cg_is_the_mass_weighted_mean_of_the_bodies():
    mp = mass_properties(grouser.load_vehicle("hsv50"))
    for k in (0, 2):
        assert mp.cg[k] == pytest.approx(sum(m * p[k] for _, m, p in mp.bodies) / mp.total_mass, abs=1e-12)
    assert mp.total_mass == pytest.approx(50000.0, abs=1e-6)


def test_where_each_body_is_counted():
    v = grouser.load_vehicle("m113")
    bodies = {name: (m, p) for name, m, p in mass_properties(v).bodies}
    assert bodies["hull"] == (7819.24, (-2.006, 0.0, 0.406))
    assert bodies["left.sprocket"] == (27.68, (0.0, 1.0795, 0.0))
    assert bodies["right.idler_carrier"] == (10.0, (-3.95, -1.0795, -0.12))
    m, p = bodies["left.arm1"]          # midway between pivot (-0.367, -0.081) and wheel (-0.655, -0.215)
    assert m == 75.26 and p == pytest.approx((-0.511, 1.0795, -0.148), abs=1e-12)
    m, p = bodies["right.track"]
    cx, cz = belt_geometry(v.tracks.right)["centroid"]
    assert m == pytest.approx(63 * 18.02) and p == pytest.approx((cx, -1.0795, cz), abs=1e-12)
    assert "left.roller1" not in bodies  # the M113 has none
    assert len(bodies) == 1 + 2 * (3 + 2 * 5 + 1)


def test_idler_arm_linear_unsprung_and_rigid_wheels():
    d = vehicle_dict("hsv50")
    left = d["tracks"]["left"]
    left["roadwheels"][0]["suspension"] = {"type": "linear", "stiffness": 2e5, "mass": 40.0}
    left["roadwheels"][1]["suspension"] = {"type": "rigid"}
    v = grouser.load_vehicle(d)
    bodies = {name: (m, p) for name, m, p in mass_properties(v).bodies}
    assert bodies["left.unsprung1"] == (40.0, (4.92, 1.43, -0.42))
    assert "left.arm1" not in bodies and "left.arm2" not in bodies and "left.arm3" in bodies
    m, p = bodies["left.idler_arm"]     # midway between pivot (5.4543, 0.3107) and idler (5.54, -0.08)
    assert m == 80.0 and p == pytest.approx((5.49715, 1.43, 0.11535), abs=1e-12)
    assert bodies["right.roller2"] == (25.0, (2.95, -1.43, 0.23))
    # `right: mirror` copies the change: two arms fewer and one unsprung mass more per side.
    assert mass_properties(v).total_mass == pytest.approx(50000.0 - 4 * 150.0 + 2 * 40.0, abs=1e-6)


def test_mass_properties_are_frozen():
    mp = mass_properties(grouser.load_vehicle("robot"))
    with pytest.raises(AttributeError):
        mp.total_mass = 0.0


# --- the chain wrapped on the belt (issue 3 starts from it) -------------------------------------

def test_belt_points_lie_on_the_belt_of_two_equal_pulleys():
    # Two circles of radius r, centres C apart on the x axis: the spans are the lines z = +-r
    # between the centres, the arcs the outer half circles. Every point is on one of them to
    # rounding (1e-12 m).
    from grouser.spec.derived import belt_points

    r, C = 0.3, 2.0
    loop = [(0.0, 0.0, r), (-C, 0.0, r)]
    length = 2 * C + 2 * math.pi * r
    for x, z in belt_points(loop, np.linspace(0.0, length, 157, endpoint=False)):
        on_span = -C - 1e-12 <= x <= 1e-12 and abs(abs(z) - r) < 1e-12
        on_arc = min(math.hypot(x, z), math.hypot(x + C, z)) == pytest.approx(r, abs=1e-12)
        assert on_span or on_arc


def test_belt_points_advance_by_arc_length():
    # Along a straight span consecutive points are exactly the arc-length step apart; on an arc
    # the chord is 2 r sin(ds / 2r).
    from grouser.spec.derived import belt_points

    r, C = 0.3, 2.0
    pts = np.array(belt_points([(0.0, 0.0, r), (-C, 0.0, r)], [0.1, 0.2, C + 0.1, C + 0.2]))
    assert np.hypot(*(pts[1] - pts[0])) == pytest.approx(0.1, rel=1e-12)
    assert np.hypot(*(pts[3] - pts[2])) == pytest.approx(2 * r * math.sin(0.1 / (2 * r)), rel=1e-12)


@pytest.mark.parametrize("name", ["m113", "hsv50", "farm40", "crawler46", "robot"])
def test_chain_wraps_every_library_track(name):
    # n pins at equal arc length close the loop; every link's chord is within 3 % of the shoe
    # pitch (the belt check above: belt length = shoes x pitch within 1.2 %, less the chord's
    # shortening on the wheels, sin(x)/x for a pitch over a radius).
    from grouser.spec.derived import chain_wrap

    a = grouser.load_vehicle(name).tracks.left
    w = chain_wrap(a)
    pins = np.array(w["pins"])
    assert pins.shape == (a.track.shoes, 2)
    chords = np.hypot(*(np.roll(pins, -1, axis=0) - pins).T)
    assert np.all(np.abs(chords / a.track.pitch - 1.0) < 0.03)
    assert w["stretch"] == pytest.approx(belt_geometry(a)["length"] / (a.track.shoes * a.track.pitch))
    # Each shoe's angle points the hull x axis along its chord: (cos, -sin) = chord direction.
    d = (np.roll(pins, -1, axis=0) - pins) / chords[:, None]
    ang = np.array(w["angles"])
    np.testing.assert_allclose(np.c_[np.cos(ang), -np.sin(ang)], d, atol=1e-12)
