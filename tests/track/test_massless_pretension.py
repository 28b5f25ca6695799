"""The massless track's static pre-tension (track.massless.pretension, track/massless
``pretension``, ``pretension_pulls``): the belt's tension T pulls each wheel it wraps by
T (d_out - d_in), a self-equilibrated set on the running gear. Parked, it moves load between the
road wheels and leaves their sum alone. Left out, T is the tension the segmented chain settles at
with the same tensioner (track/segmented/build.py static_tension, static_geometry)."""
import numpy as np
import pytest

import grouser
from grouser.track.massless import chain_weight_pulls, pretension, pretension_pulls
from grouser.track.segmented import build as seg
from grouser.spec.derived import belt_geometry, mass_properties
from grouser.spec.io import load_vehicle

T = 20e3


@pytest.mark.parametrize("name", ["m113", "hsv50", "farm40"])
def test_pulls_are_self_equilibrated_and_each_is_at_most_twice_the_tension(name):
    a = load_vehicle(name, overrides={"tracks.left.track.massless.pretension": T}).tracks.left
    pulls = pretension_pulls(a)
    fx = sum(p[0] for p in pulls.values())
    fz = sum(p[1] for p in pulls.values())
    # Unit directions round a closed belt sum to zero: so do the pulls (to rounding of T).
    assert abs(fx) < 1e-9 * T and abs(fz) < 1e-9 * T
    assert max(np.hypot(*p) for p in pulls.values()) <= 2 * T * (1 + 1e-12)
    # The sprocket and the idler are pulled into the belt (towards each other along x).
    assert pulls["sprocket"][0] * pulls["idler"][0] < 0


def test_set_to_zero_there_is_no_pull():
    a = load_vehicle("m113", overrides={"tracks.left.track.massless.pretension": 0.0}).tracks.left
    assert pretension_pulls(a) == {}


def _chain_path(wheels, lift, link):
    """The chain's path round the wheels' faces, m, written out: the belt round the sprocket's
    rim, the idler's, rollers' and road wheels' tyres (spec/derived.py belt_geometry, not the
    closed form's _FaceLoop), and per wheel the links' corners over its wrap (polygon_excess)."""
    faced = wheels.model_copy(update={
        "sprocket": wheels.sprocket.model_copy(update={"radius": seg.rim_radius(wheels)}),
        "idler": wheels.idler.model_copy(update={"position": seg.idler_at(wheels, lift)})})
    g = belt_geometry(faced)
    return g["length"] + sum(seg.polygon_excess(c.r, phi, link) for c, phi in zip(g["loop"], g["wrap"]))


@pytest.mark.parametrize("name", ["m113", "hsv50", "farm40", "crawler46", "robot"])
def test_left_out_the_tension_balances_the_tensioner_and_the_chain(name):
    # The two conditions static_tension solves, checked on its answer (here without the
    # contacts' sink): the tensioner's push equals the chain's pull on the idler, T (-dL/dq)
    # (over the arm's lever), and the chain's N links stretched by T / kb fill its path round
    # the wheels' faces and its top run's sag.
    v = load_vehicle(name)
    a = v.tracks.left
    w = mass_properties(v).total_mass * 9.81
    kb = seg.defaults(a, w, 2, 2 * len(a.roadwheels))["kb"][0]
    T, q, b = seg.static_geometry(a, kb, w / 2, mass_properties(v).cg[0], iterations=8)
    assert T > 0
    lo, hi = a.idler.mount.travel
    assert -hi < q < -lo                                   # inside the travel: no stop
    wheels = b.model_copy(update={"idler": a.idler})       # the loop's wheels, idler at design
    p = a.track.pitch
    link = p + T / kb
    h = 1e-6
    lever = 1.0 if a.idler.mount.type == "slider" else np.hypot(*np.subtract(a.idler.position, a.idler.mount.pivot))
    pull = T * -(_chain_path(wheels, q + h, link) - _chain_path(wheels, q - h, link)) / (2 * h) / lever
    assert pull == pytest.approx(seg.tensioner_push(a, q), rel=1e-3)
    sag = seg.top_run_sag(wheels, q, T, wrap=seg._FaceLoop(wheels, link=link))
    # 1e-5 m: static_geometry's last round stretched the links at the round before's T.
    assert _chain_path(wheels, q, link) + sag == pytest.approx(a.track.shoes * link, abs=1e-5)
    # And the massless model takes parked's T (the same, with the contacts' sink), pulling on
    # its static geometry.
    Tm, static = pretension(a, w, 2, 2 * len(a.roadwheels), mass_properties(v).cg[0])
    assert Tm == pytest.approx(seg.parked(a, w, 2, 2 * len(a.roadwheels), mass_properties(v).cg[0])[0], rel=1e-12)


def test_a_constant_force_sets_the_tension_by_the_idlers_wrap():
    # farm40's 5100 N pushes along the slide against the belt's pull on the idler, T (d_out -
    # d_in) . push: the tension is the force over the idler's wrap factor, whatever the chain.
    v = load_vehicle("farm40")
    a = v.tracks.left
    w = mass_properties(v).total_mass * 9.81
    T, q, b = seg.static_geometry(a, 1e7, w / 2, mass_properties(v).cg[0])
    gb = seg.belt_geometry(b)
    i = gb["names"].index("idler")
    d_in, d_out = gb["directions"][i - 1], gb["directions"][i]
    push = np.array(a.idler.mount.direction) / np.hypot(*a.idler.mount.direction)
    factor = -float(np.dot(np.subtract(d_out, d_in), push))
    assert T * factor == pytest.approx(5100.0, rel=0.01)


def test_parked_the_tension_moves_load_off_the_end_wheels_and_keeps_the_sum():
    def loads(pre):
        ov = {f"vehicle.tracks.{s}.track.massless.pretension": pre for s in ("left", "right")}
        r = grouser.simulate(grouser.load_scenario(
            {"vehicle": "m113", "track_model": "massless", "terrain": {"type": "plane"},
             "driver": {"type": "none"}, "duration": 0.3, "step": 0.002}, overrides=ov))
        return np.array([r[f"left.roadwheel{k}.load"][-1] for k in range(1, 6)])

    free, pulled = loads(0.0), loads(T)
    # The ground carries the weight either way (the pulls are internal): within 0.5 %.
    assert pulled.sum() == pytest.approx(free.sum(), rel=0.005)
    # The ramps' tension lifts the first and last road wheels off the ground...
    assert pulled[0] < free[0] and pulled[-1] < free[-1]
    # ... and the sprocket's and idler's pull down on the hull goes to the inner wheels.
    assert pulled[1:-1].sum() > free[1:-1].sum()


def test_polygon_excess_is_one_corner_below_a_links_turn_and_a_polygon_above():
    # Links of pitch p tangent to a face of radius rho: one pin turning them by phi stands
    # rho / cos(phi / 2) off the centre, the two half-links to the tangent points rho tan(phi / 2)
    # each; a whole turn 2 atan(p / 2 rho) is then exactly one link, p, where the arc is rho phi.
    rho, p = 0.3, 0.175
    turn = 2 * np.arctan(p / (2 * rho))
    assert seg.polygon_excess(rho, turn, p) == pytest.approx(p - rho * turn, rel=1e-12)
    assert seg.polygon_excess(rho, 0.1, p) == pytest.approx(rho * 0.1 ** 3 / 12, rel=1e-2)
    assert seg.polygon_excess(rho, 3 * turn, p) == pytest.approx(3 * (p - rho * turn), rel=1e-12)
    assert seg.polygon_excess(rho, 0.0, p) == 0.0


@pytest.mark.parametrize("name", ["m113", "hsv50", "farm40"])
def test_the_chains_weight_on_the_wheels_moves_load_and_keeps_the_sum(name):
    # chain_weight_pulls moves what chain_on_wheels puts on each road wheel from the hull onto
    # the wheel: its vertical forces cancel, and no more than the chain's weight is moved.
    v = load_vehicle(name)
    a = v.tracks.left
    mp = mass_properties(v)
    w = mp.total_mass * 9.81
    n_rw = 2 * len(a.roadwheels)
    T, static = pretension(a, w, 2, n_rw, mp.cg[0])
    on = seg.parked_on_wheels(a, w, 2, n_rw, mp.cg[0])
    pulls = chain_weight_pulls(a, static, on)
    assert abs(sum(fz for _, fz in pulls.values())) < 1e-9 * w
    assert all(pulls[f"roadwheel{k + 1}"][1] < 0.0 for k in range(len(a.roadwheels)))
    chain = a.track.shoes * a.track.shoe_mass * 9.81
    assert 0.0 < sum(on.values()) < chain


def test_the_m113s_top_run_rests_on_road_wheels_3_and_4():
    # With no return rollers the M113's top run lies on its road wheels. As a string (no bending
    # stiffness) at the closed form's tension it rests on wheels 2 to 5; as the beam its rubber
    # bushings make it (1.7 kN m/rad about the pin), on wheels 3 and 4, as the settled segmented
    # chain does (docs/tension.md: about 0.8 and 0.2 kN there, none on 2). The contacts carry
    # part of the run's weight, w times its 4 m, and the tension's turn over them.
    v = load_vehicle("m113")
    a = v.tracks.left
    mp = mass_properties(v)
    w = mp.total_mass * 9.81
    T, q, static, kb, _ = seg.parked(a, w, 2, 10, mp.cg[0])
    wheels = static.model_copy(update={"idler": a.idler})
    ei = seg.bending_stiffness(a, seg.defaults(a, w, 2, 10))
    assert ei == pytest.approx(11.1e3 * 0.154 * 0.154, rel=0.01)
    string = seg.top_run_contacts(wheels, q, T)
    beam = seg.top_run_contacts(wheels, q, T, ei=ei)
    assert {"roadwheel2", "roadwheel3", "roadwheel4", "roadwheel5"} <= set(string)
    assert set(beam) == {"roadwheel3", "roadwheel4"}
    run_weight = a.track.shoe_mass * 9.81 / a.track.pitch * 3.95
    assert 0.0 < sum(beam.values()) < run_weight
    # A beam of vanishing stiffness is the string again (within the grids' difference).
    soft = seg.top_run_contacts(wheels, q, T, ei=1e-6)
    assert sum(soft.values()) == pytest.approx(sum(string.values()), rel=0.05)
