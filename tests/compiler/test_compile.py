"""Build-time guards: the step-size limit, unknown track models, and the planar mode's DOFs."""
import numpy as np
import pytest

import grouser
from grouser.sim.run import build


def _scenario(**kw):
    return grouser.load_scenario({"vehicle": "m113", "duration": 1.0, **kw})


def test_step_larger_than_dt_max_is_refused_naming_the_stiffest_element():
    dt_max = build(_scenario()).dt_max
    assert 1e-4 < dt_max < 0.1
    step = 1.5 * dt_max
    with pytest.raises(grouser.SpecError) as info:
        grouser.simulate(_scenario(step=step, output_step=2 * step))
    e = info.value
    assert e.path == "step"
    assert e.value == pytest.approx(step)
    msg = str(e)
    assert "stiffest element" in msg
    # The M113's stiffest element is a road wheel's contact (all ten share one kappa).
    assert "roadwheel" in msg and "contact" in msg and "kg" in msg
    assert f"{dt_max:.3g}" in msg


def test_step_just_below_dt_max_builds():
    dt_max = build(_scenario()).dt_max
    b = build(_scenario(step=0.99 * dt_max, output_step=dt_max))
    assert b.dt_max == pytest.approx(dt_max)


def test_softer_contact_allows_a_larger_step():
    # dt_max ~ 1/omega with omega^2 ~ k_contact/m: softening kappa 100x raises dt_max.
    soft = {f"vehicle.tracks.{s}.track.massless.stiffness": 1e5 for s in ("left", "right")}
    stiff = build(_scenario()).dt_max
    assert build(grouser.load_scenario({"vehicle": "m113", "duration": 1.0, "overrides": soft})).dt_max > 2 * stiff


def test_unknown_track_model_names_the_field():
    with pytest.raises(grouser.SpecError) as info:
        _scenario(track_model="rubber_band")
    assert info.value.path == "track_model"
    assert "massless" in str(info.value)


def test_unknown_track_model_is_a_spec_error_listing_the_models():
    with pytest.raises(grouser.SpecError) as info:
        grouser.simulate(_scenario(track_model="tracked"))
    assert info.value.path == "track_model"
    assert all(m in str(info.value) for m in ("wheeled", "massless", "segmented"))


@pytest.fixture(scope="module")
def planar():
    # Driven forward with unequal sprocket requests: planar mode takes the left side only, so
    # nothing can yaw it even then.
    return grouser.simulate(_scenario(planar=True, duration=2.0, driver={
        "type": "sprocket_speed", "left": "5 rad/s", "right": "2 rad/s", "ramp": "0.5 s"}))


def test_planar_mode_keeps_y_roll_yaw_exactly(planar):
    r = planar
    for name in ("chassis.roll", "chassis.yaw", "chassis.vel.y", "chassis.angvel.x", "chassis.angvel.z"):
        assert np.all(r[name] == 0.0), name
    # The hull reference point never leaves y = 0; the centre of mass channel sits at the
    # half-vehicle's lumped cg (hull plus the left running gear) and never moves laterally.
    assert np.all(r.poses["chassis"][:, 1] == 0.0)
    assert np.ptp(r["chassis.pos.y"]) == 0.0


def test_planar_mode_frees_x_z_pitch(planar):
    r = planar
    assert r["chassis.pos.x"][-1] - r["chassis.pos.x"][0] > 1.0
    assert np.ptp(r["chassis.pitch"]) > 1e-3
    assert np.ptp(r["chassis.pos.z"]) > 1e-4


@pytest.mark.parametrize("track_model", ["massless", "segmented"])
def test_drive_inertia_carries_every_spinning_part_at_the_tracks_speed_ratio(track_model):
    # Rolling with the track at v = omega r (r = N p / 2 pi), a part of spin inertia I and radius
    # r_i turns at v / r_i, so it adds I (r / r_i)^2 to the sprocket's inertia. The massless
    # belt's shoes move with it at r (m r^2); the segmented shoes are bodies of their own.
    from grouser.model.layout import SIDE_J
    from grouser.spec.derived import track_speed_radius

    sc = _scenario(track_model=track_model, step=0.0004 if track_model == "segmented" else 0.002)
    a = sc.vehicle.tracks.left
    r = track_speed_radius(a)
    J = a.sprocket.inertia[1] + a.idler.inertia[1] * (r / a.idler.radius) ** 2
    J += sum(w.inertia[1] * (r / w.radius) ** 2 for w in a.roadwheels)
    if track_model == "massless":
        J += a.track.shoes * a.track.shoe_mass * r ** 2
    assert build(sc).model.side[0, SIDE_J] == pytest.approx(J, rel=1e-12)
