"""``grouser realtime`` and ``grouser fmu`` from the command line: the --json line, and bad
input as a clear message with exit 2, never a traceback."""
import json

import pytest
from typer.testing import CliRunner

from grouser.cli import app

runner = CliRunner()
SCENARIO = "m113_flat"


def test_realtime_json_is_the_last_line(tmp_path):
    r = runner.invoke(app, ["realtime", SCENARIO, "--duration", "0.3 s", "--period", "2 ms", "--json",
                            "-o", str(tmp_path / "rt")])
    assert r.exit_code == 0, r.output
    stats = json.loads(r.output.strip().splitlines()[-1])
    for key in ("frames", "period", "overruns", "lateness_p50", "lateness_p99", "lateness_max", "rtf"):
        assert key in stats
    assert stats["frames"] == 150 and stats["period"] == 0.002
    # paced: the wall time is the simulated time, give or take what the shared machine took
    assert 0.95 < stats["rtf"] < 1.5
    assert (tmp_path / "rt" / "result.h5").exists()


@pytest.mark.parametrize("args", [
    ["realtime", SCENARIO, "--period", "fast"],
    ["realtime", SCENARIO, "--period", "-1 ms"],
    ["realtime", SCENARIO, "--period", "1 us"],             # shorter than the engine step
    ["realtime", SCENARIO, "--send", "127.0.0.1:9"],         # --send without --udp
    ["realtime", SCENARIO, "--udp", "0", "--send", "nohost"],
    ["realtime", SCENARIO, "--udp", "0", "--inputs", "left.sprocket.sped"],
    ["realtime", SCENARIO, "--priority", "0"],               # SCHED_FIFO priorities are 1-99
    ["realtime", SCENARIO, "--priority", "100"],
    ["fmu", SCENARIO, "-o", "x.zip"],
    ["fmu", SCENARIO, "-o", "x.fmu", "--parameter", "vehicle.nothing"],
])
def test_bad_input_is_a_message_and_exit_2(args, tmp_path):
    r = runner.invoke(app, args + (["-o", str(tmp_path / "o")] if args[0] == "realtime" else []))
    assert r.exit_code == 2, r.output
    assert "Traceback" not in r.output and "error" in r.output


def test_priority_runs_under_sched_fifo_and_puts_the_policy_back(tmp_path):
    """--priority switches the loop to SCHED_FIFO where the OS allows it (root, as CI runs) and
    says so; where it is refused the run goes on and the stats say why. Either way the process's
    policy afterwards is the one it had."""
    import os
    import subprocess
    import sys

    before = os.sched_getscheduler(0), os.sched_getparam(0).sched_priority
    r = runner.invoke(app, ["realtime", SCENARIO, "--duration", "0.2 s", "--period", "2 ms", "--json",
                            "--priority", "50", "-o", str(tmp_path / "rt")])
    assert r.exit_code == 0, r.output
    stats = json.loads(r.output.strip().splitlines()[-1])
    # Whether this machine grants SCHED_FIFO, asked of a throwaway child process.
    allowed = subprocess.run([sys.executable, "-c", "import os; os.sched_setscheduler(0, os.SCHED_FIFO, "
                              "os.sched_param(1))"], capture_output=True).returncode == 0
    assert stats["scheduling"] == "SCHED_FIFO 50" if allowed else "refused" in stats["scheduling"]
    assert stats["frames"] == 100
    assert (os.sched_getscheduler(0), os.sched_getparam(0).sched_priority) == before
