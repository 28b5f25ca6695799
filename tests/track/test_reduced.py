"""Kim et al.'s reduced models M1-M3 (sections 2.1-2.3) as presets of the wheeled model
(track/reduced/): each derives its vehicle from the file's as data, the wheeled model runs it.

Closed forms: the M2 slide of a trailing arm of lever l has the arm's wheel rate k / l^2; M1's one
wheel per side carries the side's weight W, its spring travels (W - m_u g - sum P) / sum k at rest,
and the hull bounces on it at the two-mass model's lower natural frequency."""
import math

import numpy as np
import pytest

import grouser
from grouser.errors import SpecError
from grouser.model import layout as L
from grouser.sim.run import build
from grouser.spec.derived import mass_properties
from grouser.track import registry
from grouser.track.reduced import derived_vehicle, m1, m2, m3

G = 9.81


def _planar(track_model, vehicle="hsv50", **kw):
    return grouser.load_scenario({"vehicle": vehicle, "track_model": track_model, "planar": True,
                                  "terrain": {"type": "plane"}, **kw})


def _static_loads(track_model, vehicle="hsv50"):
    # 3 s of the file's dampers (damping ratio ~0.3 at ~1.2 Hz: e^-7 of what settling left).
    r = grouser.simulate(_planar(track_model, vehicle, duration=3.0))
    names = [f"left.roadwheel{k}" for k in range(1, len(r.scenario["vehicle"]["tracks"]["left"]["roadwheels"]) + 1)]
    return r, np.array([r[f"{n}.load"][-1] for n in names])


@pytest.mark.parametrize("preset", [m1, m2, m3])
def test_a_preset_is_the_wheeled_model_on_its_overrides(preset):
    """Data, not branches: track_model: wheeled with the preset's overrides compiles to the same
    arrays as the preset itself (left side only: the file mirrors its right side)."""
    over = {k: v for k, v in preset.overrides(grouser.load_vehicle("hsv50")).items() if ".right." not in k}
    a = build(_planar(preset.NAME, duration=1.0))
    b = build(_planar("wheeled", duration=1.0, overrides=over))
    for name in ("wheel", "link", "side", "dof", "hull_I"):
        np.testing.assert_array_equal(getattr(a.model, name), getattr(b.model, name), err_msg=name)
    assert a.wheel_names == b.wheel_names
    pkg = registry.track_model(preset.NAME)
    assert pkg.FACTITIOUS is False and pkg.HAS_SHOES is False and pkg.CAPABILITIES["soil"] is False


def test_m3_is_the_vehicle_as_it_is():
    sc = _planar("m3", duration=1.0)
    assert m3.prepare(sc) is sc


def test_m2_slide_rate_is_the_arm_rate_over_the_lever_squared():
    # hsv50: torsion bar 4.0e4 N m/rad, damper 3.0e3 N m s/rad, preload 1.5e4 N m at a 0.40 m
    # lever (pivot 0.40 m ahead of the wheel): 250 kN/m, 18.75 kN s/m, 37.5 kN (the file's header).
    for name, lever in (("hsv50", 0.40), ("m113", 0.288)):
        v = grouser.load_vehicle(name)
        over = m2.overrides(v)
        for i, w in enumerate(v.tracks.left.roadwheels):
            s, got = w.suspension, over[f"vehicle.tracks.left.roadwheels[{i}].suspension"]
            assert got["type"] == "linear"
            assert got["stiffness"] == pytest.approx(s.stiffness / lever ** 2, rel=1e-9)
            assert got["damping"] == pytest.approx(s.damping / lever ** 2, rel=1e-9)
            assert got["preload"] == pytest.approx(s.preload / lever, rel=1e-9)
            assert got["travel"] == pytest.approx([s.travel[0] * lever, s.travel[1] * lever], rel=1e-9)
    # The compiled slides carry that rate; the vehicle keeps its mass (the arms' rest at the pivots).
    b = build(_planar("m2", duration=1.0))
    slides = b.model.link[b.model.link[:, L.LINK_TYPE] == 1]
    np.testing.assert_allclose(slides[:, L.LINK_K], 4.0e4 / 0.40 ** 2, rtol=1e-9)
    v2 = derived_vehicle(grouser.load_vehicle("hsv50"), m2.overrides(grouser.load_vehicle("hsv50")), "m2")
    assert mass_properties(v2).total_mass == pytest.approx(50_000.0, rel=1e-12)
    assert v2.tracks.left.idler.mount.type == "slider" and v2.tracks.left.idler.mount.direction == (1.0, 0.0)


def test_m2_and_m3_static_loads_are_the_wheeled_models():
    """M3 is the wheeled model bit for bit. M2 keeps the design lever and the design wheel x,
    where an arm's wheel swings along its arc: hsv50's preload puts its arms within 0.06 rad of
    their design angle at rest (checked below), so its wheels sit within L sin(26.6 deg) 0.06 =
    1.2 cm of their design x and their levers within 3 % of l; that moves load between the wheels
    by under 1 % of a wheel's (the loads fall 14 % front to back). The sum is the weight in all."""
    rw, wheeled = _static_loads("wheeled")
    _, third = _static_loads("m3")
    _, second = _static_loads("m2")
    np.testing.assert_array_equal(third, wheeled)
    np.testing.assert_allclose(second, wheeled, rtol=0.01)
    angles = [rw[f"left.arm{k}.angle"][-1] for k in range(1, 7)]
    assert max(abs(a) for a in angles) < 0.06
    weight = 25_000.0 * G                        # the planar half of hsv50's 50 t
    for loads in (wheeled, second):
        assert loads.sum() == pytest.approx(weight, rel=1e-3)


def _bounce(vehicle_overrides, duration=5.0):
    """M1 of hsv50 with ``vehicle_overrides`` (left side), dampers and contact damping off, kicked
    upward at 0.02 m/s from rest: (result, bounce frequency Hz, window of whole periods)."""
    over = dict(vehicle_overrides)
    for i in range(6):
        over[f"vehicle.tracks.left.roadwheels[{i}].suspension.damping"] = 0.0
    over["vehicle.tracks.left.track.massless.damping"] = 0.0
    sim = grouser.Simulation(_planar("m1", duration=duration, output_step="5 ms", overrides=over))
    sim._b.state[sim._b.off.V + 5] += 0.02
    sim.step(int(round(duration / sim.dt)))
    r = sim.result()
    z = r["chassis.pos.z"] - r["chassis.pos.z"].mean()
    t = r.time
    i = np.flatnonzero((z[:-1] < 0) & (z[1:] >= 0))
    up = t[i] - z[i] * (t[i + 1] - t[i]) / (z[i + 1] - z[i])
    return r, 1.0 / np.mean(np.diff(up)), (t >= up[0]) & (t < up[-1])


def _contact(kappa, radius, load):
    """Static depth (m) and tangent stiffness (N/m) of the area law F = kappa S(d), S the circular
    segment a wheel of ``radius`` presses into flat ground (RobSim eq. 3): dS/dd is its chord."""
    def area(d):
        return radius ** 2 * math.acos((radius - d) / radius) - (radius - d) * math.sqrt(2 * radius * d - d * d)
    lo, hi = 0.0, radius
    for _ in range(200):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if kappa * area(mid) < load else (lo, mid)
    return lo, kappa * 2 * math.sqrt(2 * radius * lo - lo * lo)


def test_m1_on_slides_static_travel_and_two_mass_bounce():
    """hsv50's wheels on M2's slides, lumped by M1 into one a side: the wheel carries the side's
    weight W; its spring, sum k = 6 x 250 kN/m with preload sum P, travels (W - m_u g - sum P) /
    sum k up at rest (the mean of the free oscillation); the hull (m_s = W/g - m_u, pitch held)
    on the spring and the unsprung m_u on the contact (6 x kappa, linearised at the static load)
    bounce at the lower root of m_s m_u w^4 - (m_s (k + k_t) + m_u k) w^2 + k k_t = 0. The single
    mass on the spring alone, sqrt(k / m_s), is 2 % higher: the test tells them apart."""
    v = grouser.load_vehicle("hsv50")
    slides = {k: val for k, val in m2.overrides(v).items() if ".right." not in k}
    r, f, whole = _bounce(slides)
    a = derived_vehicle(v, m2.overrides(v), "m2").tracks.left
    m_u = sum(w.mass + w.suspension.mass for w in a.roadwheels)
    k = sum(w.suspension.stiffness for w in a.roadwheels)
    preload = sum(w.suspension.preload for w in a.roadwheels)
    side = 25_000.0
    W = side * G
    assert r["left.roadwheel1.load"][whole].mean() == pytest.approx(W, rel=1e-4)
    assert r["left.roadwheel1.travel"][whole].mean() == pytest.approx((W - m_u * G - preload) / k, rel=1e-3)
    _, k_t = _contact(6 * a.track.massless.stiffness, a.roadwheels[0].radius, W)
    m_s = side - m_u
    p, q = m_s * m_u, m_s * (k + k_t) + m_u * k
    w2 = (q - math.sqrt(q * q - 4 * p * k * k_t)) / (2 * p)
    assert f == pytest.approx(math.sqrt(w2) / (2 * math.pi), rel=2e-3)
    assert abs(f - math.sqrt(k / m_s) / (2 * math.pi)) > 0.01 * f
    assert np.abs(r["chassis.pitch"]).max() < 1e-5


def test_m1_on_arms_carries_the_side_on_the_summed_rate():
    """hsv50 as it is: one arm of road wheel 1's lever l = 0.40 m with the six bars summed,
    sum k_i / l_i^2 l^2 = 6 k, and preload 6 P. At rest the arm turns to where the bar's torque
    balances the ground's load W less the wheel's and half the arm's weight at the arm's lever,
    which grows as the arm turns: (W - m_w g - m_a g / 2) L cos(phi0 - theta) = 6 k theta + 6 P,
    L the arm's length and phi0 = atan(0.20 / 0.40) its design slope. (With the dampers: undamped,
    the arm's swing along the ground against the friction anchor feeds the hull's surge, and the
    wheel hops within seconds.)"""
    r = grouser.simulate(_planar("m1", duration=3.0))
    w = derived_vehicle(grouser.load_vehicle("hsv50"), m1.overrides(grouser.load_vehicle("hsv50")), "m1")
    (wheel,) = w.tracks.left.roadwheels
    s = wheel.suspension
    assert s.stiffness == pytest.approx(6 * 4.0e4, rel=1e-9) and s.preload == pytest.approx(6 * 1.5e4, rel=1e-9)
    assert wheel.position[0] == pytest.approx(mass_properties(w).cg[0], abs=1e-6)
    assert mass_properties(w).total_mass == pytest.approx(50_000.0, rel=1e-12)
    W = 25_000.0 * G
    assert r["left.roadwheel1.load"][-1] == pytest.approx(W, rel=1e-4)
    arm_l, phi0 = math.hypot(0.40, 0.20), math.atan2(0.20, 0.40)
    net = W - wheel.mass * G - s.mass * G / 2
    theta = 0.0
    for _ in range(50):
        theta = (net * arm_l * math.cos(phi0 - theta) - s.preload) / s.stiffness
    assert r["left.arm1.angle"][-1] == pytest.approx(theta, rel=5e-3)
    # The small-angle reading (W_s - sum P / l) / (sum k / l^2) = 6.2 mm of travel is the difference
    # of two nearly equal loads (the file's preload nearly carries the weight), so the lever's 1 %
    # growth at the static angle moves it by a fifth; the arc has to stay in the closed form.
    linear = (net - 6 * 1.5e4 / 0.40) / (6 * 4.0e4 / 0.40 ** 2)
    assert abs(0.40 * theta - linear) < 2e-3


def test_m1_keeps_one_wheel_and_arm_a_side_in_3d():
    b = build(grouser.load_scenario({"vehicle": "m113", "track_model": "m1", "duration": 1.0}))
    assert [n for n in b.wheel_names if "roadwheel" in n] == ["left.roadwheel1", "right.roadwheel1"]
    assert b.model.layout[L.LAYOUT_NLINK] == 2


def test_m1_refuses_wheels_it_cannot_sum():
    with pytest.raises(SpecError) as e:
        build(grouser.load_scenario({"vehicle": "robot", "track_model": "m1", "duration": 1.0}))
    assert "roadwheels[0].suspension.type" in e.value.path and "torsion_arm" in str(e.value)


@pytest.mark.parametrize("name", ["m1", "m2", "m3"])
def test_soil_is_refused_naming_the_models_that_support_it(name):
    with pytest.raises(SpecError) as e:
        build(grouser.load_scenario("m113_sand", track_model=name))
    msg = str(e.value)
    assert "terrain.soil" in msg and f"the {name} track model" in msg
    assert "massless" in msg and "segmented" in msg
