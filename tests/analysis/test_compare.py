"""``grouser compare``: one scenario on every rung of the ladder. On seed 000's hsv50 ride the
rungs with a track must agree on what the parked road wheels carry, and the band's and the
partial track's tension must be the segmented chain's (issue 13's tests)."""
from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

import grouser
from grouser.analysis.compare import compare, write
from grouser.cli import app
from grouser.report.seed000 import road_profile
from grouser.spec.io import load_vehicle
from grouser.track.segmented import build as seg


@pytest.fixture(scope="module")
def hsv50_ride(tmp_path_factory):
    d = tmp_path_factory.mktemp("road")
    road = d / "road.csv"
    road.write_text("x,z\n" + "\n".join(f"{a:.2f},{b:.5f}" for a, b in road_profile()) + "\n")
    # 12 s: the ramp to 15 km/h (2 s) and the road's undulations from x = 8 m on.
    sc = grouser.load_scenario({"vehicle": "hsv50", "planar": True, "terrain": {"type": "profile", "file": str(road)},
                                "driver": {"type": "speed", "target": "15 km/h", "ramp": "2 s"},
                                "duration": 12.0, "output_step": "10 ms"})
    return compare(sc, ["wheeled", "massless", "band", "partial", "segmented"])


def _row(cmp, model):
    return next(r for r in cmp.rows if r["model"] == model)


def test_rungs_with_a_track_carry_the_same_parked_loads(hsv50_ride):
    # Every road wheel carries, parked, within 5 % of the same load on every rung with a track:
    # the massless model's pre-tension is the chain's closed form, the band's and the partial's
    # belt is the chain's (docs/tension.md).
    rows = [_row(hsv50_ride, m) for m in ("massless", "band", "partial", "segmented")]
    loads = np.array([r["loads"] for r in rows])
    assert np.max(np.abs(loads / loads.mean(axis=0) - 1.0)) < 0.05


def test_the_track_adds_its_tensions_lift_to_what_the_road_wheels_carry(hsv50_ride):
    # The wheeled model has no track: its road wheels carry the (half) vehicle's weight and no
    # more. On every rung with a track the end road wheels also carry the belt's pull at the
    # ramps, T (d_out - d_in), balanced by its pull down on the sprocket and the idler: the road
    # wheels' sum rises by the closed form's sum of those pulls (44.5 kN on the hsv50). 20 %: the
    # chain's ramps are polygons of links that rest partly on the ground by the end wheels
    # (measured: massless +1 %, band +4 %, segmented -17 %).
    from grouser.track.massless import pretension_pulls

    v = load_vehicle("hsv50")
    a, mp = v.tracks.left, grouser.spec.derived.mass_properties(v)
    tension, _, static, *_ = seg.parked(a, 9.81 * mp.total_mass, 2, 12, mp.cg[0], 9.81)
    lift = sum(z for name, (_, z) in pretension_pulls(a, tension, static).items() if name.startswith("roadwheel"))
    wheeled = sum(_row(hsv50_ride, "wheeled")["loads"])
    assert wheeled == pytest.approx(9.81 * mp.total_mass / 2, rel=5e-3)
    for m in ("massless", "band", "partial", "segmented"):
        assert sum(_row(hsv50_ride, m)["loads"]) - wheeled == pytest.approx(lift, rel=0.20)


def test_band_and_partial_tension_is_the_chains(hsv50_ride):
    # The mean tension over the ride within 10 % of the segmented chain's mean over its spans.
    seg = _row(hsv50_ride, "segmented")["tension"]
    for m in ("band", "partial"):
        assert _row(hsv50_ride, m)["tension"] == pytest.approx(seg, rel=0.10)
    assert np.isnan(_row(hsv50_ride, "massless")["tension"])


def test_rungs_ride_alike(hsv50_ride):
    # The same driver holds every rung at 15 km/h (within 2 %: the speed controller's error on
    # the bumps) and the ride's rms pitch is the same order on every rung with arms (within a
    # factor 2: the models differ in the track's bridging, which is their point).
    v = [r["mean_speed"] for r in hsv50_ride.rows]
    assert np.allclose(v, 15 / 3.6, rtol=0.02)
    seg = _row(hsv50_ride, "segmented")["rms_pitch"]
    for r in hsv50_ride.rows:
        assert 0.5 * seg < r["rms_pitch"] < 2.0 * seg


def test_write_makes_the_table_and_the_figure(hsv50_ride, tmp_path):
    paths = write(hsv50_ride, tmp_path)
    table = paths["table"].read_text()
    assert all(m in table for m in hsv50_ride.models)
    lines = paths["csv"].read_text().splitlines()
    assert len(lines) == 1 + len(hsv50_ride.models)
    from PIL import Image
    assert Image.open(paths["figure"]).size[0] > 800


def test_cli_names_a_bad_model():
    r = CliRunner().invoke(app, ["compare", "m113_flat", "--models", "massless,tank"])
    assert r.exit_code == 2
    assert "--models" in r.output and "tank" in r.output
