"""The band and partial track models (track/band/, track/partial/): the belt's geometry against
closed forms, the parked tension against the chain's closed form (track/segmented/build.py
static_geometry) on several vehicles, the tensioner's balance by virtual work, the tight side
under traction, and the partial track's chordal action at the tooth-passing frequency."""
from __future__ import annotations

import math

import numpy as np
import pytest

import grouser
from grouser.errors import SpecError
from grouser.spec.derived import loop_geometry
from grouser.spec.io import load_vehicle
from grouser.track.band.forces import _span, _support, _wrap_integral
from grouser.track.segmented import build as seg


def test_span_is_the_common_tangent():
    # Two circles 2 m apart, radii 0.3 and 0.1: the external tangent is sqrt(D^2 - (r1 - r2)^2)
    # long, its outward normal at (r1 - r2) / D to the line of centres, and it touches both.
    dx, dz, length, nx, nz = _span(0.0, 0.0, 0.3, 2.0, 0.0, 0.1, -1.0)
    assert length == pytest.approx(math.sqrt(4.0 - 0.04), rel=1e-12)
    assert nx == pytest.approx(0.1, rel=1e-12)                  # n . e = (r1 - r2) / D
    assert dx * nx + dz * nz == pytest.approx(0.0, abs=1e-12)   # the span is normal to n
    # Clockwise (orient -1): the outside is on the left of travel, here up.
    assert nz > 0.0


def test_support_of_a_polygon_of_pins():
    # 10 pins on r = 0.25: along a pin the support is r, half-way between two r cos(pi / 10).
    r, n = 0.25, 10
    assert _support(r, n, 0.0, 1.0, 0.0) == pytest.approx(r, rel=1e-12)
    a = math.pi / n
    assert _support(r, n, 0.0, math.cos(a), math.sin(a)) == pytest.approx(r * math.cos(a), rel=1e-12)
    assert _support(r, 0.0, 0.0, math.cos(a), math.sin(a)) == r          # smooth: the circle


def test_wrap_integral_is_the_arc_per_pitch_and_pulses_between():
    # Over whole pitches the wrap's measure is the pins' circle's arc (the rest length's); over
    # part of one it departs from the arc by at most r (1 - cos(pi / n)) pi / n times a few.
    r, n = 0.3, 12
    step = 2 * math.pi / n
    whole = _wrap_integral(r, n, 0.1, 0.2 + 3 * step) - _wrap_integral(r, n, 0.1, 0.2)
    assert whole == pytest.approx(3 * step * r, rel=1e-12)
    phis = np.linspace(0.0, step, 50)
    part = np.array([_wrap_integral(r, n, 0.0, 1.0 + p) - _wrap_integral(r, n, 0.0, 1.0) - r * p for p in phis])
    assert np.abs(part).max() < r * (1 - math.cos(math.pi / n)) * step
    assert np.abs(part).max() > 0.01 * r * (1 - math.cos(math.pi / n)) * step


def _parked(vehicle, model, planar=True, **kw):
    sc = grouser.load_scenario({"vehicle": vehicle, "track_model": model, "planar": planar,
                                "terrain": kw.pop("terrain", {"type": "plane"}), "driver": {"type": "none"},
                                "duration": kw.pop("duration", 0.5), "output_step": "10 ms", **kw})
    return grouser.simulate(sc)


def _closed_form(vehicle, planar=True):
    v = load_vehicle(vehicle)
    a = v.tracks.left
    mp = grouser.spec.derived.mass_properties(v)
    n_rw = len(a.roadwheels) * 2
    return seg.parked(a, 9.81 * mp.total_mass, 2, n_rw, mp.cg[0], 9.81)


@pytest.mark.parametrize("vehicle", ["hsv50", "m113", "farm40", "crawler46", "robot"])
def test_parked_band_holds_the_chains_closed_form_tension(vehicle):
    # The band is the chain's belt (same rest length, stretch and sag), so parked it must hold the
    # tension the closed form gives the chain, on five vehicles from a 40 kg robot (31 N) to a 50 t
    # tank (50 kN), with spring, constant-force and stop-held tensioners: its rest length is taken
    # at the chain's parked state (track/band/build.py). 5 %: the closed form puts the road wheels
    # where their linearised rates carry the loads and leaves out the idler's weight and any
    # ground under it; the run's area-law contact sinks the wheels a few mm and the arms' levers
    # change as they turn (measured: hsv50 -3.2 %, M113 -3.2 %, farm40 +0.2 %, crawler46 +0.1 %,
    # robot +0.3 %).
    r = _parked(vehicle, "band")
    tension = _closed_form(vehicle)[0]
    assert r["left.track.tension"][-1] == pytest.approx(tension, rel=0.05)


def test_tensioner_balances_the_band_by_virtual_work():
    # Parked, the idler is still: the tensioner's push equals T (-dL/dq), L the belt's loop
    # (spec/derived.py loop_geometry, an independent code) round the static wheels at the idler's
    # settled compression q. The farm40's idler slides horizontally, so its weight does no work
    # along the slide, and clears the ground. 1 %: the static wheels are the closed form's, not
    # the run's (a few mm apart), and dL/dq changes little over that.
    r = _parked("farm40", "band")
    q = r["left.tensioner.travel"][-1]
    T = r["left.track.tension"][-1]
    static = _closed_form("farm40")[2]
    h = 1e-5
    dldq = (loop_geometry(seg._wrap_loop(static, q + h))["length"]
            - loop_geometry(seg._wrap_loop(static, q - h))["length"]) / (2 * h)
    assert r["left.tensioner.force"][-1] == pytest.approx(T * -dldq, rel=0.01)
    assert r["left.tensioner.force"][-1] == pytest.approx(5100.0, rel=1e-3)      # its constant force


def test_band_and_partial_park_alike_and_carry_the_weight():
    # Both the band and the partial track hold the same belt round the same wheels: parked,
    # their tensions agree within 3 % (the partial's polygonal wraps shift it by the chordal
    # fraction, 1 - cos(pi / teeth) ~ 3 % of a pin's radius); and the ground carries the
    # weight of the half vehicle within 0.5 % (the belt's pulls are internal).
    band, part = _parked("hsv50", "band"), _parked("hsv50", "partial")
    assert part["left.track.tension"][-1] == pytest.approx(band["left.track.tension"][-1], rel=0.03)
    w = 9.81 * grouser.spec.derived.mass_properties(load_vehicle("hsv50")).total_mass / 2
    for r in (band, part):
        ground = sum(r[c][-1] for c in r.channels if c.startswith("left.") and c.endswith(".load")
                     and c.count(".") == 2 and c != "left.load")
        assert ground == pytest.approx(w, rel=5e-3)


def test_partial_tension_pulses_at_the_tooth_passing_frequency():
    # The partial track's wraps are polygons of pins: the tension pulses each time a pin leaves
    # a wrap, at track speed / pitch. The band's smooth wraps have no such line: at that
    # frequency the partial's spectrum stands at least 5 times the band's.
    def tension(model):
        sc = grouser.load_scenario({"vehicle": "hsv50", "track_model": model, "planar": True,
                                    "terrain": {"type": "plane"},
                                    "driver": {"type": "speed", "target": "10 km/h", "ramp": "0.5 s"},
                                    "duration": 4.0, "output_step": "5 ms"})
        r = grouser.simulate(sc)
        late = r.time > 1.5
        return r.time[late], r["left.track.tension"][late], float(np.mean(r["left.track.speed"][late]))

    t, part, v = tension("partial")
    _, band, _ = tension("band")
    pitch = load_vehicle("hsv50").tracks.left.track.pitch
    f_pin = abs(v) / pitch
    freqs = np.fft.rfftfreq(len(t), t[1] - t[0])
    spec = lambda y: np.abs(np.fft.rfft((y - y.mean()) * np.hanning(len(y))))
    sp, sb = spec(part), spec(band)
    near = np.abs(freqs - f_pin) < 0.05 * f_pin
    assert sp[near].max() > 5.0 * sb[near].max()
    # ... and it is the partial's strongest line above 2 Hz (the ride's own motions are slower).
    above = freqs > 2.0
    assert abs(freqs[above][np.argmax(sp[above])] - f_pin) < 0.05 * f_pin


def test_partial_has_no_soft_soil():
    sc = grouser.load_scenario({"vehicle": "m113", "track_model": "partial", "terrain": {"type": "plane", "soil": "dry_sand"},
                                "duration": 0.1})
    with pytest.raises(SpecError, match="band"):
        grouser.simulate(sc)


def test_band_on_soft_soil_sinks_as_the_massless_model_and_keeps_its_tension():
    # The band's ground contact is the massless model's, so on dry sand (Madsen et al. 2010's
    # Table 2) parked it sinks as deep within 10 % (the band's idler rides its own link and its
    # live tension moves a little load between wheels), and its tension is the one it holds on
    # rigid ground within 10 % (the wheels sit a sinkage lower, the same for all: the loop keeps
    # its length but for the ramps).
    def run(model, soil):
        terrain = {"type": "plane", **({"soil": "dry_sand"} if soil else {})}
        return _parked("m113", model, planar=False, terrain=terrain, duration=0.5)

    band, massless, rigid = run("band", True), run("massless", True), run("band", False)
    assert band["left.sinkage"][-1] == pytest.approx(massless["left.sinkage"][-1], rel=0.10)
    assert band["left.sinkage"][-1] > 0.01
    assert band["left.track.tension"][-1] == pytest.approx(rigid["left.track.tension"][-1], rel=0.10)


def test_the_band_turns_as_the_massless_model_does():
    # The classic super-element band has no lateral compliance and cannot steer (Madsen et al.
    # 2010, section 1.1); here the ground's lateral friction acts at the massless patches and the
    # band carries only the tension along each track, so the M113 on 270 and 135 deg/s at its
    # sprockets turns at the massless model's yaw rate: within 10 % (the band's idler rides its own
    # link, its live tension moves a little load between the end wheels), and it does turn
    # (a yaw rate of at least a tenth of the kinematic one, the sprockets' speed difference over
    # the track gauge).
    def yaw_rate(model):
        sc = grouser.load_scenario({"vehicle": "m113", "track_model": model, "terrain": {"type": "plane"},
                                    "driver": {"type": "sprocket_speed", "left": "135 deg/s", "right": "270 deg/s",
                                               "ramp": "0.5 s"},
                                    "duration": 3.0, "output_step": "10 ms"})
        r = grouser.simulate(sc)
        late = r.time > 2.0
        return float(np.polyfit(r.time[late], np.unwrap(r["chassis.yaw"][late]), 1)[0])

    band, massless = yaw_rate("band"), yaw_rate("massless")
    a = load_vehicle("m113").tracks
    r_eff = a.left.track.pitch * a.left.sprocket.teeth / (2 * math.pi)
    kinematic = math.radians(270 - 135) * r_eff / (a.left.y - a.right.y)
    assert band == pytest.approx(massless, rel=0.10)
    assert band > 0.1 * kinematic
