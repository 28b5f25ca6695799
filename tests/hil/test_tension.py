"""Seed 000's tension-controller loop (hil/tension.py) in short: the planar hsv50 with its
hydraulic adjuster in real time, the PI controller in another process over 127.0.0.1. The target
force is the 10 % pre-tension through the idler's geometry, and the controller holds the
adjuster force nearer it than the held set-point does."""
import numpy as np
import pytest

import grouser
from grouser.hil.tension import PRETENSION, run_loop, scenario_data, target_force


def test_target_force_is_ten_percent_pretension_through_the_idler():
    # hsv50's spring adjuster was sized for ~10 % pre-tension at its preload, 9.3e4 N
    # (library/vehicles/hsv50.yaml), with the same geometry: the target lands near it.
    v = grouser.load_scenario(scenario_data(1.0)).vehicle
    assert PRETENSION == 0.10
    assert target_force(v) == pytest.approx(9.3e4, rel=0.15)


def test_controller_in_another_process_holds_the_adjuster_force():
    res = run_loop(duration=2.5)
    s = res["stats"]
    assert s["frames"] == 2500 and s["udp"]["malformed"] == 0 and s["udp"]["applied"] > 500
    assert res["controller"]["answered"] > 500
    f = res["with"]["left.tensioner.force"]
    assert np.all(np.isfinite(f))
    # The controller at least halves the rms error the held set-point leaves (measured: see
    # the seed000_hil report page); a loop that did nothing would leave them equal.
    assert res["rms_with"] < 0.5 * res["rms_without"]
