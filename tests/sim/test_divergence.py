"""A run that blows up stops with a SimulationError naming the time and the body, and keeps what
it computed (DESIGN.md "Public contract")."""
import numpy as np
import pytest

import grouser


def test_divergence_names_time_body_cause_and_keeps_the_result():
    # 1500 m/s is past the kernel's sanity bound on velocities (1e3), so the first step trips it.
    sc = grouser.load_scenario({"vehicle": "m113", "terrain": {"type": "plane"}, "duration": 1.0,
                                "step": 0.004, "output_step": 0.004, "initial": {"speed": 1500.0}})
    with pytest.raises(grouser.SimulationError) as info:
        grouser.simulate(sc)
    err = info.value
    assert err.time == pytest.approx(0.004)
    assert err.body == "chassis"
    assert "step" in err.cause and "stable" in err.cause
    # What was computed is kept: the one recorded sample, at t = 0, with the initial speed along
    # the hull axis (the settled hull pitches by well under 1e-3 rad: cos > 1 - 5e-7).
    assert len(err.result) == 1
    assert err.result["chassis.vel.x"][0] == pytest.approx(1500.0, rel=1e-6)
    assert np.isfinite(err.result["chassis.pos.z"][0])
