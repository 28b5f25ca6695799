"""Agreement with terramechanics (issue 15): the massless track's drawbar pull against slip and
gradeability on soft soils against Wong's uniform-load closed forms (mobility/closed_form.py),
for the M113 and the hsv50."""

import numpy as np
import pytest

from grouser.mobility import run_test

SOILS = ("dry_sand", "lete_sand", "sandy_loam_lll_15")


@pytest.mark.parametrize("vehicle", ["m113", "hsv50"])
@pytest.mark.parametrize("soil", SOILS)
def test_drawbar_pull_against_slip_follows_wong(vehicle, soil):
    # Each point towed back to (1 - i) of the track speed, hitched at the ground (no load
    # transfer, as the uniform load assumes), held to steady state; the slip it runs at and its
    # pull against the closed form at that slip, within 0.05 of the weight (the bound)
    # from 2 to 30 % slip. Measured on the M113: at most 0.020 on dry sand (the model's motion
    # resistance 1.13 % of W against the formula's 0.87 %, its pull a little higher at a few
    # per cent of slip), 0.01 on LETE sand.
    res = run_test(vehicle, "drawbar_pull", soil=soil)
    slip = np.array(res.columns["slip"])
    err = np.abs(np.array(res.columns["dp_over_w"]) - np.array(res.columns["dp_over_w_closed_form"]))
    band = (slip >= 0.02) & (slip <= 0.30)
    assert band.sum() >= 2, res.columns
    assert err[band].max() < 0.05, res.columns
    assert not res.summary["failed_points"]


@pytest.mark.parametrize("vehicle", ["m113", "hsv50"])
def test_gradeability_on_dry_sand_follows_wong(vehicle):
    # The steepest slope climbed at steady speed against the closed form's (at full slip, where
    # the traction is spent), within 2 deg (the bound; the bisection's resolution 0.5).
    res = run_test(vehicle, "gradeability", soil="dry_sand")
    assert res.summary["gradeability_deg"] == pytest.approx(res.summary["closed_form_deg"], abs=2.0), res.columns
