"""Slip along the ground (issue 15): on a rigid slope a track that rolls without slipping reads
slip 0 and ``chassis.vel.ground`` the track speed, up and down the slope; the horizontal speed
``chassis.vel.x`` is the ground speed times cos(slope)."""
import math

import pytest

from ._vehicles import run, symmetric

OMEGA = 5.0                 # rad/s
SLOPE = 15.0                # deg: 1 - cos(15 deg) = 3.4 %, the old horizontal slip's bias


@pytest.mark.parametrize("direction", [1.0, -1.0], ids=["up", "down"])
def test_no_slip_up_and_down_a_rigid_slope(direction):
    # Rigid ground with the track's stick phase (contact/friction.py's anchors): in steady state
    # the anchors hold the slope's pull elastically, nothing slides, so the hull moves along the
    # ground at the track speed and the slip is 0. 0.2 % (the tolerance) is well inside
    # the 3.4 % the horizontal speed would read; what is left is the pitch rocking the ramp
    # starts, averaged over the last second.
    veh = symmetric()
    w = direction * OMEGA
    r = run(veh, terrain={"type": "plane", "slope": f"{SLOPE} deg", "friction": 0.8},
            driver={"type": "sprocket_speed", "left": f"{w} rad/s", "right": f"{w} rad/s", "ramp": "1 s"},
            duration=6.0)
    last = r.time >= r.time[-1] - 1.0
    v_t = r["left.track.speed"][-1]
    v_g = r["chassis.vel.ground"][last].mean()
    assert v_g == pytest.approx(v_t, rel=0.002)
    for side in ("left", "right"):
        assert abs(r[f"{side}.slip"][last].mean()) < 0.002
    # The horizontal channel keeps its meaning: the ground speed's horizontal part.
    assert r["chassis.vel.x"][last].mean() == pytest.approx(v_g * math.cos(math.radians(SLOPE)), rel=1e-3)
