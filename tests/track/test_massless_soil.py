"""Massless track on soft soil (track/massless_soil.py): the parked sinkage against Bekker's
closed form, heavier and wider tracks, ruts and a second pass, and the Janosi-Hanamoto traction
against its closed form (Madsen et al. 2010, eqs. 4.1-4.5; Wong's track formulas in
soil/closed_form.py). The M113 of the library, made symmetric, on the dry sand of seed 002.
"""
import math

import numpy as np
import pytest

import grouser
from grouser.model import layout as L, massless as LM
from grouser.errors import SpecError
from grouser.sim.run import _place, build
from grouser.sim.step import kinematics, soil_window
from grouser.soil import closed_form as cf
from grouser.track.massless.soil import MIN_NORMAL_Z, massless_soil_forces

from ._soil import SAND, parked_fixture, soil_scenario, track_closed_form


def _scenario(overrides=None, **kw):
    return soil_scenario(kw.pop("track_model", "massless"), kw.pop("step", 0.004), kw.pop("duration", 0.2),
                         overrides, **kw)


def _with_arcs(sc, z):
    """The same with the end wheels' arcs in the length: each adds sqrt(2 r z) of contact whose
    depth falls as a parabola to the surface, worth 2/3 of it at full depth (n ~ 1)."""
    arcs = 2 * (2 / 3) * math.sqrt(2 * sc.vehicle.tracks.left.roadwheels[0].radius * z)
    return track_closed_form(sc, arcs)[0]


parked = parked_fixture(_scenario)


def test_parked_sinkage_is_bekkers_for_the_track(parked):
    # Settled on the virgin curve, the track sinks to where its pressure carries the weight. The
    # contact is not the uniform plate of the closed form: the bottom run is flat between equal
    # road wheels, but the arcs of the front and rear wheels add sqrt(2 r z) = 0.16 m each of
    # shallower contact (r = 0.305 m, z = 4.5 cm), worth 2/3 of that at full depth, 8 % more
    # length than the 2.67 m span, so the track sinks 7 % less (z ~ L^(-1/n)): 0.90 of the
    # closed form seen. With the arcs' length added the closed form is within 5 % (what is left:
    # the hull's cg is not over the span's middle, so it pitches a little).
    sc, r = parked
    z_cf, W = track_closed_form(sc)
    z = r["left.sinkage"][-1]
    assert z == pytest.approx(z_cf, rel=0.12) and z < z_cf
    assert z == pytest.approx(_with_arcs(sc, z), rel=0.05)
    # The soil carries the weight (the run's normal along its normal; flat here).
    assert r["left.load"][-1] == pytest.approx(W, rel=5e-3)
    # Each road wheel stands about as deep as the track's mean.
    for k in range(1, 6):
        assert r[f"left.roadwheel{k}.sinkage"][-1] == pytest.approx(z_cf, rel=0.15)


def test_the_sinkage_map_holds_the_parked_footprint(parked):
    # Committed from the first step of the run: the cells under the track remember its depth.
    sc, r = parked
    zu = r.soil["z_u"]
    z = r["left.sinkage"][-1]
    deep = zu[zu > 0.5 * z]
    assert deep.size > 0 and np.median(deep) == pytest.approx(z, rel=0.1)
    # Across the track: its width (one cell either way for the cells on its edges).
    y = r.soil["y"]
    cols = np.flatnonzero((zu > 0.5 * z).any(axis=0))
    width = y[cols[-1]] - y[cols[0]] + (y[1] - y[0])
    assert abs(width - sc.vehicle.tracks.left.track.width) <= 2 * (y[1] - y[0])


def test_heavier_sinks_more_and_wider_sinks_less(parked):
    sc, r = parked
    base = r["left.sinkage"][-1]
    heavy_sc = _scenario({"vehicle.hull.mass": 1.3 * sc.vehicle.hull.mass})
    heavy = grouser.simulate(heavy_sc)["left.sinkage"][-1]
    wide_sc = _scenario({"vehicle.tracks.left.track.width": 1.3 * sc.vehicle.tracks.left.track.width})
    wide = grouser.simulate(wide_sc)["left.sinkage"][-1]
    assert heavy > base * 1.1 and wide < base / 1.1
    # By about as much as the closed form says: a little less (~5 % of the ratio), since the
    # deeper the run, the longer its ends' contact (the end wheels' arcs and the inclined track
    # to the sprocket and idler), which the uniform plate of the closed form leaves out.
    for s, z in ((heavy_sc, heavy), (wide_sc, wide)):
        assert z / base == pytest.approx(track_closed_form(s)[0] / track_closed_form(sc)[0], rel=0.07)


def test_a_second_pass_over_the_rut_sinks_less():
    # Forward about 7 m, then back over the same lane (a fixed grid, so nothing is forgotten). The
    # first pass presses virgin sand; the second finds it compacted to the depth the first
    # reached and reloads along the steep unload-reload line (eq. 4.4), so it deepens the rut
    # only where its own load peaks (the hull pitching as it reverses) go past that depth: by
    # about 30 % of what the first pass made (1.8 cm on 6.3 cm seen).
    omega = 5.2                 # rad/s: a track speed of 1.27 m/s
    table = [[0.0, 0.0], [1.0, omega], [6.0, omega], [7.0, -omega], [12.0, -omega], [13.0, 0.0]]
    driver = {"type": "sprocket_speed", "left": {"table": table}, "right": {"table": table}}
    terrain = {**SAND, "soil_grid": {"extent": [[-6.0, 10.0], [-0.5, 0.5]]}}
    first = grouser.simulate(_scenario(terrain=terrain, driver=driver, duration=6.5))
    both = grouser.simulate(_scenario(terrain=terrain, driver=driver, duration=13.5))
    travel = first["chassis.pos.x"][-1] - first["chassis.pos.x"][0]
    assert travel > 6.0
    # Cells the whole track passed over in the first pass, virgin before it: ahead of the
    # parked footprint's front (x = 0.26 m, the sprocket) and behind its rear (4.2 m behind the
    # sprocket) at the end of the pass.
    x = first.soil["x"]
    lane = (x > 0.5) & (x < travel - 4.5)
    assert lane.sum() >= 10
    zs1 = first.soil["z_s"][lane].max(axis=1)
    zs2 = both.soil["z_s"][lane].max(axis=1)
    assert np.all(zs2 >= zs1 - 1e-12)
    assert np.mean(zs1) > 0.02
    assert np.mean(zs2 - zs1) < 0.5 * np.mean(zs1)


def _frozen(slip, steps=800, nodes=False):
    """The M113 (planar) held at its parked sinkage while the hull moves at v and the track at
    v_t = v / (1 - slip) over the soil: the massless kernel stepped with the pose frozen, so
    the shear displacements reach their steady profile. Returns (tractive effort, motion
    resistance, vertical load, loaded contact length, result of the build)."""
    sc = _scenario()
    b = build(sc)
    _place(b, sc)
    z, W = track_closed_form(sc)
    x, ws, m = b.state, b.workspace, b.model
    x[2] -= z
    vt = 1.5
    x[b.off.V + 3] = vt * (1.0 - slip)
    kinematics(m, ws, x)
    soil_window(m, ws, x)
    for _ in range(steps):
        ws.side[0, L.WS_SIDE_VT] = vt
        massless_soil_forces(m, b.terrain, ws, x, b.dt)
    # The nodes are the last track plane's; both planes see the same run on flat ground.
    nd = ws.soil_nodes
    n = m.layout[L.LAYOUT_SOIL_NODES]
    loaded = np.flatnonzero(nd[LM.WS_NODE_F, :n] > 0.0)
    length = (loaded[-1] - loaded[0]) * m.sample_spacing
    fv = m.side[0, L.SIDE_NPLANE] * nd[LM.WS_NODE_F, :n].sum()
    if nodes:
        # The run's normal, for the stress normal to it (the hull is level: hull z is world z).
        nz = np.maximum(nd[LM.WS_NODE_NZ, :n], MIN_NORMAL_Z)
        return ws.side[0, L.WS_SIDE_TRACTION], nd[LM.WS_NODE_F, :n] / nz, nd[LM.WS_NODE_A, :n] / nz, m, sc
    return ws.side[0, L.WS_SIDE_TRACTION], ws.side[0, L.WS_SIDE_RESIST], fv, length, sc


@pytest.mark.parametrize("slip", [0.002, 0.01, 0.05])
def test_tractive_effort_follows_janosi_hanamoto_for_a_track(slip):
    # Steady slip i: the material at x behind the front of the contact has slipped j = i x
    # (Wong), and the track pulls F(i) = (A c + W tan phi)(1 - K/(iL) (1 - exp(-iL/K))). The
    # run's pressure is nearly uniform (flat between the wheels) but its ends are the wheels'
    # arcs, shallower and loaded less, where j is smallest (front) and largest (rear): 5 %.
    te, _, fv, length, sc = _frozen(slip)
    soil = sc.terrain.soil
    want = cf.tractive_effort(slip, fv, sc.vehicle.tracks.left.track.width, length, **cf.shear_args(soil))
    assert te == pytest.approx(float(want), rel=0.08)
    # Exactly (to the semi-Lagrangian advection's 1e-3): node k of the contact, k spacings
    # behind its first node, carries j = i (k + 1) h of slip (the first node's material has come
    # one spacing from the last unloaded one) and the shear of its own load and area, both
    # normal to the run (on the end wheels' arcs the run's area and normal force exceed the
    # cell's horizontal area and vertical force by 1 / n_z).
    te, force, area, m, sc = _frozen(slip, nodes=True)
    k = np.flatnonzero(force > 0.0)
    j = slip * (k - k[0] + 1) * m.sample_spacing
    strength = soil.mohr_coulomb.c * area[k] + force[k] * math.tan(soil.mohr_coulomb.phi)
    planes = m.side[0, L.SIDE_NPLANE]
    assert te == pytest.approx(planes * np.sum(strength * -np.expm1(-j / soil.shear_modulus)), rel=1e-3)


def test_drawbar_pull_against_slip_has_the_janosi_hanamoto_shape():
    slips = [0.0, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
    out = [_frozen(i) for i in slips]
    dp = np.array([te - mr for te, mr, *_ in out])
    mr = np.array([mr for _, mr, *_ in out])
    fv = out[0][2]
    soil = out[0][4].terrain.soil
    # At no slip nothing is sheared (the frozen run presses its two inclined ends alike, so the
    # resistance is nil too); then the pull rises, ever more slowly (concave), towards
    # A c + W tan(phi).
    assert out[0][0] == 0.0 and abs(mr[0]) < 1e-3 * fv
    assert np.all(np.diff(dp) > 0)
    gains = np.diff(dp) / np.diff(slips)
    assert np.all(np.diff(gains) < 0)
    area = out[0][3] * out[0][4].vehicle.tracks.left.track.width
    limit = fv * math.tan(soil.mohr_coulomb.phi) + soil.mohr_coulomb.c * area
    assert 0.9 * limit < dp[-1] < limit


def test_the_wheeled_model_has_no_soil_contact():
    with pytest.raises(SpecError) as info:
        build(_scenario(track_model="wheeled"))
    assert info.value.path == "terrain.soil"
    assert "massless" in str(info.value) and "segmented" in str(info.value)


def test_soil_channels(parked):
    _, r = parked
    for side in ("left", "right"):
        for name in ("sinkage", "tractive_effort", "motion_resistance", "drawbar_pull", "slip"):
            assert f"{side}.{name}" in r.channels
    assert r.units["left.sinkage"] == "m" and r.units["left.drawbar_pull"] == "N"
    np.testing.assert_allclose(r["left.drawbar_pull"], r["left.tractive_effort"] - r["left.motion_resistance"])
