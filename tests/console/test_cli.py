"""grouser drive / view from the command line: bad input is a message and exit 2, never a
traceback, and never starts a server."""
from typer.testing import CliRunner

from grouser.cli import app
from grouser.results.result import Result

runner = CliRunner()


def test_drive_an_unknown_scenario_is_exit_2():
    r = runner.invoke(app, ["drive", "no_such_scene", "--no-open"])
    assert r.exit_code == 2 and "Traceback" not in r.output
    assert "no_such_scene" in r.output


def test_view_a_missing_file_is_exit_2(tmp_path):
    r = runner.invoke(app, ["view", str(tmp_path / "nothing.h5"), "--no-open"])
    assert r.exit_code == 2 and "Traceback" not in r.output


def test_view_a_result_without_poses_is_exit_2(tmp_path):
    path = tmp_path / "bare.h5"
    Result([0.0, 0.1], {"chassis.pos.x": [0.0, 0.1]}).save(path)
    r = runner.invoke(app, ["view", str(path), "--no-open"])
    assert r.exit_code == 2 and "Traceback" not in r.output and "poses" in r.output
