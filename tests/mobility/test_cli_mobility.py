"""``grouser mobility``: its files, and bad input as a message with exit code 2."""
import csv
import json

import pytest
from typer.testing import CliRunner

from grouser.cli import app

runner = CliRunner()


def test_unknown_test_is_refused():
    r = runner.invoke(app, ["mobility", "m113", "--soil", "dry_sand", "--test", "climb"])
    assert r.exit_code == 2
    assert "drawbar_pull" in r.output and "Traceback" not in r.output


def test_soil_is_needed_on_soil_tests():
    r = runner.invoke(app, ["mobility", "m113", "--test", "gradeability"])
    assert r.exit_code == 2 and "soil" in r.output


def test_motion_resistance_writes_its_table_plot_and_summary(tmp_path):
    r = runner.invoke(app, ["mobility", "m113", "--soil", "dry_sand", "--test", "motion_resistance",
                            "-o", str(tmp_path)])
    assert r.exit_code == 0, r.output
    for name in ("motion_resistance.csv", "motion_resistance.png", "motion_resistance.json"):
        assert (tmp_path / name).stat().st_size > 0
    rows = {row["quantity"]: row for row in csv.DictReader(open(tmp_path / "motion_resistance.csv"))}
    # Wong's compaction resistance for the M113 on dry sand (two uniform 0.379 x 2.667 m tracks):
    # 0.87 % of the weight, a 4.9 cm sinkage.
    assert float(rows["over_weight"]["closed_form"]) == pytest.approx(0.0087, abs=1e-4)
    assert float(rows["sinkage_m"]["closed_form"]) == pytest.approx(0.049, abs=1e-3)
    assert json.loads((tmp_path / "motion_resistance.json").read_text())["summary"]["ok"]
