"""Crash-safe run folders (results/rundir.py, grouser issue 17): a run killed while writing leaves
the old folder whole, its leftovers are cleaned at the next run, and -o problems are found first."""
import json
import os
import signal
import subprocess
import sys
import time

import pytest

from grouser.errors import SpecError
from grouser.results.result import load_result
from grouser.results.rundir import PREFIX, check_out_dir, clean_leftovers, write_run_dir
from grouser.results.synthetic import synthetic_result


def _run(tag: str):
    r = synthetic_result(duration=0.5, output_step=0.05)
    r.meta["tag"] = tag
    return r


def _tags(d):
    # Which run each of the three files belongs to.
    return (load_result(d).meta["tag"], json.loads((d / "summary.json").read_text())["meta"]["tag"],
            len((d / "channels.csv").read_text().splitlines()) - 1)


def test_replaces_the_files_together_and_keeps_other_files(tmp_path):
    d = tmp_path / "run"
    write_run_dir(_run("a"), d)
    (d / "notes.txt").write_text("mine")
    paths = write_run_dir(_run("b"), d)
    assert set(paths) == {"result", "channels", "summary"} and paths["result"] == d / "result.h5"
    assert _tags(d) == ("b", "b", 11)
    assert (d / "notes.txt").read_text() == "mine"
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(PREFIX)]


_KILLED_WRITER = r"""
import sys, time
from pathlib import Path
from grouser.results import io
from grouser.results.rundir import write_run_dir
from grouser.results.synthetic import synthetic_result

def slow(result, folder):
    # The HDF5 file is complete, the CSV half-written when the parent kills us.
    io.save_hdf5(result, Path(folder) / "result.h5")
    (Path(folder) / "channels.csv").write_text("time [s],half")
    Path(sys.argv[2]).write_text("now")
    time.sleep(60)

r = synthetic_result(duration=0.5, output_step=0.05)
r.meta["tag"] = "killed"
write_run_dir(r, sys.argv[1], writer=slow)
"""


def test_sigkill_mid_write_leaves_the_old_run_whole(tmp_path):
    d = tmp_path / "run"
    write_run_dir(_run("old"), d)
    marker = tmp_path / "marker"
    p = subprocess.Popen([sys.executable, "-c", _KILLED_WRITER, str(d), str(marker)])
    try:
        t0 = time.time()
        while not marker.exists():
            assert p.poll() is None and time.time() - t0 < 120, "the writer did not start"
            time.sleep(0.05)
        p.send_signal(signal.SIGKILL)
        p.wait(30)
    finally:
        if p.poll() is None:
            p.kill()
    assert _tags(d) == ("old", "old", 11)
    left = [q for q in tmp_path.iterdir() if q.name.startswith(PREFIX)]
    assert len(left) == 1 and (left[0] / "result.h5").exists()
    # The next run into the same parent removes it (its process is gone).
    write_run_dir(_run("next"), d)
    assert _tags(d) == ("next", "next", 11)
    assert not [q for q in tmp_path.iterdir() if q.name.startswith(PREFIX)]


def test_a_folder_set_aside_by_a_killed_run_is_put_back(tmp_path):
    d = tmp_path / "run"
    write_run_dir(_run("old"), d)
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True,
                          text=True).stdout.strip()
    aside = tmp_path / f"{PREFIX}{dead}-old-0123abcd-run"
    os.rename(d, aside)
    clean_leftovers(d)
    assert _tags(d) == ("old", "old", 11) and not aside.exists()


def test_old_hidden_temp_files_are_removed(tmp_path):
    d = tmp_path / "run"
    write_run_dir(_run("a"), d)
    junk = d / ".result.deadbeef.tmp.h5"
    junk.write_bytes(b"\0" * 100)
    write_run_dir(_run("b"), d)
    assert not junk.exists()


def test_out_dir_problems_are_spec_errors(tmp_path, monkeypatch):
    f = tmp_path / "afile"
    f.write_text("x")
    for bad, why in [(f, "not a folder"), (f / "run", "not a folder"), ("/dev/null/run", "not a folder")]:
        with pytest.raises(SpecError, match=why) as info:
            check_out_dir(bad)
        assert info.value.path == "-o"
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        if not os.access(ro, os.W_OK):   # root may write anywhere
            with pytest.raises(SpecError, match="not writable"):
                check_out_dir(ro / "run")
    finally:
        ro.chmod(0o700)
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SpecError, match="current folder"):
        check_out_dir(".")
    assert check_out_dir("new/run") == tmp_path / "new" / "run"


def test_cli_refuses_a_bad_out_dir_before_running(tmp_path):
    from typer.testing import CliRunner

    from grouser.cli import app

    f = tmp_path / "afile"
    f.write_text("x")
    t0 = time.perf_counter()
    r = CliRunner().invoke(app, ["run", "m113_flat", "-o", str(f), "--t-end", "1000"])
    assert r.exit_code == 2 and "-o" in r.output and "not a folder" in r.output
    assert "Traceback" not in r.output
    # Refused before a 1000 s run is computed (which takes minutes).
    assert time.perf_counter() - t0 < 60
    r = CliRunner().invoke(app, ["run", "m113_flat", "-o", "/dev/null/run"])
    assert r.exit_code == 2 and "/dev/null" in r.output
