"""The drawbar load (issue 15, chassis/drawbar.py): its spec, and its balance against the tracks'
pull on soft soil in steady state (Wong 2008, section 2.5: drawbar pull = tractive effort -
motion resistance)."""
import pytest

import grouser
from grouser.errors import SpecError

from ._vehicles import scenario

F_DB = 20e3                 # N: about 0.18 of the M113's weight, a slip of a few per cent on sand


@pytest.mark.parametrize("bad", [{}, {"force": 1e3, "table": [[0, 1e3]]}, {"table": [[1, 0], [0, 1]]},
                                 {"table": [[0, 1e3]], "ramp": 1.0}, {"force": 1e3, "ramp": -1.0},
                                 {"force": 1e3, "speed": 1.0}, {"force": 1e3, "damping": 1e5},
                                 {"speed": 1.0, "damping": 0.0}])
def test_drawbar_spec_refuses_what_is_not_one_force_law(bad):
    with pytest.raises(SpecError):
        scenario(drawbar=bad)


def test_drawbar_profile():
    sc = scenario(drawbar={"force": "10 kN", "ramp": "2 s", "hitch": [-2.5, 0, 0.3]})
    assert sc.drawbar.profile() == [(0.0, 0.0), (2.0, 1e4)]
    assert scenario(drawbar={"force": 5e3}).drawbar.profile() == [(0.0, 5e3)]


def test_drawbar_pull_balances_the_tracks_pull_in_steady_state():
    # Level dry sand, sprockets at 270 deg/s, the drawbar ramped to 20 kN over 1 s: in steady
    # state nothing else pulls the hull along the ground (the track's rolling resistance is
    # internal, reacted at the sprocket), so the drawbar's force is the two tracks' tractive
    # effort less their motion resistance, to the hull's residual surge (1 %, the bound;
    # averaged over the last 1.5 s of 6).
    r = grouser.simulate(scenario(terrain={"type": "plane", "soil": "dry_sand"}, step=0.005, duration=6.0,
                                  driver={"type": "sprocket_speed", "left": "270 deg/s", "right": "270 deg/s",
                                          "ramp": "1 s"},
                                  drawbar={"force": F_DB, "ramp": "1 s", "hitch": [-2.0, 0.0, 0.2]}))
    last = r.time >= r.time[-1] - 1.5
    f = r["drawbar.force"][last]
    assert f == pytest.approx(F_DB, rel=1e-12)
    tracks = (r["left.tractive_effort"] - r["left.motion_resistance"]
              + r["right.tractive_effort"] - r["right.motion_resistance"])[last]
    assert tracks.mean() == pytest.approx(F_DB, rel=0.01)
    # The pull makes the tracks slip (Janosi-Hanamoto needs shear displacement): on this sand
    # (K = 1 cm, 2.7 m of contact) 0.18 of the weight takes 0.3 % by Wong's closed form
    # (mobility/closed_form.py; measured 0.25 %), and the power taken is the pull times the
    # speed along the ground.
    slip = 0.5 * (r["left.slip"] + r["right.slip"])[last].mean()
    assert 0.001 < slip < 0.01
    p = r["drawbar.power"][last].mean()
    assert p == pytest.approx(F_DB * r["chassis.vel.ground"][last].mean(), rel=0.01)
