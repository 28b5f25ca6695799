"""Mobility tests of a tracked vehicle (issue 15): drawbar pull against slip, gradeability, motion
resistance, side-slope holding, step and gap crossing, each beside Wong's closed form where one
exists (mobility/closed_form.py). Python API::

    from grouser.mobility import run_test, write
    res = run_test("m113", "drawbar_pull", soil="dry_sand")
    write(res, "out/m113_dp")      # drawbar_pull.csv, drawbar_pull_closed_form.csv, .png, .json

CLI: ``grouser mobility VEHICLE --soil SOIL --test TEST -o DIR``.
"""
from .output import write
from .runs import TESTS, MobilityResult, run_test

__all__ = ["TESTS", "MobilityResult", "run_test", "write"]
