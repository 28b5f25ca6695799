"""The `grouser` command: exit codes, no tracebacks for bad input, files written, output formats."""
import json
import math

import pytest
import yaml
from PIL import Image
from typer.testing import CliRunner

import grouser
from grouser.cli import RunProgress, app
from grouser.errors import SimulationError
from grouser.results import load_result
from grouser.results.synthetic import synthetic_result

runner = CliRunner()


def invoke(*args):
    result = runner.invoke(app, [str(a) for a in args])
    assert "Traceback" not in result.output
    return result


@pytest.fixture
def scenario(tmp_path):
    path = tmp_path / "flat.yaml"
    path.write_text("vehicle: m113\ntrack_model: massless\nduration: 0.3 s\nstep: 1 ms\noutput_step: 10 ms\n")
    return path


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    d = tmp_path_factory.mktemp("run")
    synthetic_result(duration=1.0, output_step=0.05).save(d / "result.h5")
    return d / "result.h5"


def test_list_vehicles():
    r = invoke("list", "vehicles")
    assert r.exit_code == 0 and "m113" in r.stdout.split()


def test_list_unknown_kind_exits_2():
    r = invoke("list", "tanks")
    assert r.exit_code == 2 and "tanks" in r.output


def test_show_vehicle_yaml():
    r = invoke("show", "vehicle", "m113")
    assert r.exit_code == 0
    spec = yaml.safe_load(r.stdout)
    assert spec["name"] == "m113" and spec["hull"]["mass"] == 7819.24


def test_show_vehicle_json_with_mass_properties():
    pytest.importorskip("grouser.spec.derived")
    r = invoke("show", "vehicle", "m113", "--json")
    assert r.exit_code == 0
    data = json.loads(r.stdout)
    # shared/data/m113.md: the Chrono M113 totals 11325 kg with its 2 x 63 shoes; 1 kg covers the
    # rounding of the part masses in the YAML.
    assert data["total_mass"] == pytest.approx(11325.0, abs=1.0)
    assert len(data["cg"]) == 3 and data["hull"]["mass"] == 7819.24
    # 10 teeth, 0.154 m pitch: 1.54 m of track a sprocket turn.
    assert data["track_speed_radius"] == pytest.approx(1.54 / (2 * math.pi), rel=1e-12)


def test_bad_override_exits_2_naming_the_field(scenario, tmp_path):
    r = invoke("run", scenario, "-o", tmp_path / "out", "--set", "vehicle.hull.mass=-5")
    assert r.exit_code == 2
    assert "vehicle.hull.mass" in r.output and "-5" in r.output
    assert not (tmp_path / "out").exists()


def test_bad_time_and_missing_file_exit_2(scenario, tmp_path):
    r = invoke("run", scenario, "-o", tmp_path / "out", "--t-end", "5 parsecs")
    assert r.exit_code == 2 and "duration" in r.output
    r = invoke("run", tmp_path / "nope.yaml", "-o", tmp_path / "out")
    assert r.exit_code == 2 and "nope.yaml" in r.output


def test_simulation_error_saves_the_partial_result_and_exits_1(scenario, tmp_path, monkeypatch):
    partial = synthetic_result(duration=0.5, output_step=0.05)
    seen = []

    def diverge(spec, progress=None):
        seen.append((spec.duration, spec.step))
        raise SimulationError("left.roadwheel3 left the ground at t = 0.5 s", time=0.5,
                              body="left.roadwheel3", cause="step too large for the contact stiffness",
                              result=partial)

    monkeypatch.setattr(grouser, "simulate", diverge)
    out = tmp_path / "out"
    r = invoke("run", scenario, "-o", out, "--t-end", "250 ms", "--dt", "0.5 ms")
    assert r.exit_code == 1
    # --t-end and --dt are passed as strings with units; the spec converts them.
    assert seen == [(pytest.approx(0.25), pytest.approx(0.0005))]
    assert "left.roadwheel3" in r.output and "likely cause: step too large" in r.output
    assert len(load_result(out)) == len(partial)
    assert (out / "channels.csv").exists() and (out / "summary.json").exists()


def test_run_writes_the_run_directory(scenario, tmp_path):
    pytest.importorskip("grouser.sim.run")
    out = tmp_path / "out"
    r = invoke("run", scenario, "-o", out, "--set", "vehicle.hull.mass=8000")
    assert r.exit_code == 0, r.output
    summary = json.loads((out / "summary.json").read_text())
    # duration 0.3 s at 1 ms steps.
    assert summary["stats"]["sim_time"] == pytest.approx(0.3, abs=1e-9)
    assert summary["stats"]["steps"] == 300
    res = load_result(out)
    assert res.time[-1] == pytest.approx(0.3, abs=1e-9) and "chassis.vel.x" in res
    assert (out / "channels.csv").read_text().startswith("time [s],")


def test_channels_lists_names(scenario):
    pytest.importorskip("grouser.sim.run")
    r = invoke("channels", scenario)
    assert r.exit_code == 0
    names = r.stdout.split()
    assert "chassis.vel.x" in names and "left.roadwheel1.load" in names


def test_plot_overview_and_channels(saved, tmp_path):
    r = invoke("plot", saved, "-o", tmp_path / "o.png")
    assert r.exit_code == 0
    with Image.open(tmp_path / "o.png") as im:
        assert im.size == (1300, 1100)
    r = invoke("plot", saved, "left.roadwheel*.pos.z", "chassis.vel.x", "-o", tmp_path / "c.png")
    assert r.exit_code == 0
    with Image.open(tmp_path / "c.png") as im:
        assert im.size == (1000, 570)  # two units: 0.9 + 2 x 2.4 in at 100 dpi


def test_plot_errors_exit_2(saved, tmp_path):
    r = invoke("plot", saved, "chassis.vel.q", "-o", tmp_path / "c.png")
    assert r.exit_code == 2 and "chassis.vel.x" in r.output
    r = invoke("plot", tmp_path / "missing.h5")
    assert r.exit_code == 2 and "missing.h5" in r.output


def test_animate(saved, tmp_path):
    r = invoke("animate", saved, "-o", tmp_path / "a.gif", "--max-frames", 12, "--fps", 25)
    assert r.exit_code == 0
    with Image.open(tmp_path / "a.gif") as im:
        assert (im.n_frames, im.info["duration"]) == (12, 40)


def test_bench_json_and_table(monkeypatch):
    bench = pytest.importorskip("grouser.bench")
    rows = [{"case": "m113_flat", "vehicle": "m113", "track_model": "massless", "terrain": "plane",
             "dt": 0.001, "sim_time": 10.0, "wall_time": 0.12, "rtf": 0.012, "us_per_step": 12.0}]
    calls = []
    monkeypatch.setattr(bench, "run_bench", lambda cases, repeats=5, cold=False: calls.append((cases, repeats)) or rows)
    r = invoke("bench", "--json", "m113_flat", "--repeats", 3)
    assert r.exit_code == 0 and json.loads(r.stdout) == rows and calls[-1] == (["m113_flat"], 3)
    r = invoke("bench")
    assert r.exit_code == 0 and "m113_flat" in r.stdout and "0.012" in r.stdout and calls[-1] == (None, 5)


def test_demo_writes_plots_and_animation(tmp_path, monkeypatch):
    res = synthetic_result(duration=1.0, output_step=0.05)
    monkeypatch.setattr(grouser, "load_scenario", lambda name, **kw: name)
    monkeypatch.setattr(grouser, "simulate", lambda spec, progress=None: res)
    r = invoke("demo", "-o", tmp_path / "demo")
    assert r.exit_code == 0, r.output
    names = {p.name for p in (tmp_path / "demo").iterdir()}
    assert names == {"result.h5", "channels.csv", "summary.json", "overview.png", "animation.gif"}
    assert "real-time factor 0.25" in r.output and "4x faster" in r.output


def test_progress_bar_starts_only_after_the_delay():
    quiet = RunProgress(delay=60.0)
    quiet(0.5, 1.0, 0.1)
    assert quiet.bar is None
    with RunProgress(delay=0.0) as shown:
        shown(0.25, 1.0, 0.1)
        shown(0.5, 1.0, 0.2)
        task = shown.bar.tasks[0]
        assert (task.completed, task.total, task.fields["rtf"]) == (0.5, 1.0, 0.2)


def test_version():
    r = invoke("--version")
    assert r.exit_code == 0 and r.stdout.strip() == f"grouser {grouser.__version__}"


def test_list_every_kind_with_its_files_description():
    from grouser.spec.io import library_dir

    r = invoke("list")
    assert r.exit_code == 0
    for heading in ("vehicles:", "scenarios:", "soils:", "studies:", "terrains:"):
        assert heading in r.stdout.splitlines()
    # The m113 line carries the description field of its file, word for word.
    desc = yaml.safe_load((library_dir("vehicles") / "m113.yaml").read_text())["description"]
    assert any(line.split()[:1] == ["m113"] and line.endswith(desc) for line in r.stdout.splitlines())


def test_list_terrains_and_names_only():
    r = invoke("list", "terrains")
    assert r.exit_code == 0
    names = [line.split()[0] for line in r.stdout.splitlines()]
    assert names == ["bridge.obj", "hill.png", "washboard.csv"]
    assert "33 x 33 px" in r.stdout            # the image's size, read from the file
    r = invoke("list", "soils", "--names")
    assert r.exit_code == 0 and "dry_sand" in r.stdout.splitlines() and "  " not in r.stdout


@pytest.mark.parametrize("kind, name, text", [("vehicle", "farm40", "right: mirror"),
                                              ("scenario", "m113_flat", "270 deg/s"),
                                              ("soil", "dry_sand", "Table 2"),
                                              ("study", "m113_flat_suspension", "parameters:"),
                                              ("terrain", "washboard.csv", "washboard ripples")])
def test_show_prints_the_commented_library_file(kind, name, text):
    from grouser.spec.library import find

    r = invoke("show", kind, name)
    assert r.exit_code == 0, r.output
    path = find(kind, name).path
    first, rest = r.stdout.split("\n", 1)
    assert first == f"# {path}" and rest == path.read_text() and text in rest


def test_show_soil_json_and_unknown_name():
    r = invoke("show", "soil", "dry_sand", "--json")
    assert r.exit_code == 0 and json.loads(r.stdout)["bekker"]["n"] == 1.1   # Madsen et al. 2010, Table 2
    r = invoke("show", "terrain", "nowhere")
    assert r.exit_code == 2 and "hill.png" in r.output


@pytest.mark.parametrize("kind, source", [("vehicle", "farm40"), ("scenario", "m113_flat")])
def test_new_copies_the_library_file(tmp_path, kind, source):
    from grouser.cli import _load_kind
    from grouser.spec.library import find

    r = invoke("new", kind, "mine", "--from", source, "-o", tmp_path)
    assert r.exit_code == 0, r.output
    written = tmp_path / "mine.yaml"
    lib = find(kind, source).path
    # Every comment kept; the spec equal to the library's but for its name.
    assert all(line in written.read_text().splitlines() for line in lib.read_text().splitlines()
               if line.startswith("#"))
    mine, theirs = _load_kind(kind, str(written)), _load_kind(kind, source)
    assert mine.name == "mine" and mine == theirs.model_copy(update={"name": "mine"})
    r = invoke("new", kind, "mine", "--from", source, "-o", tmp_path)
    assert r.exit_code == 2 and "--force" in r.output
    written.write_text("changed")
    assert invoke("new", kind, "mine", "--from", source, "-o", tmp_path, "--force").exit_code == 0
    assert written.read_text() != "changed"


def test_new_needs_a_library_source(tmp_path):
    r = invoke("new", "vehicle", "mine", "-o", tmp_path)
    assert r.exit_code == 2 and "farm40" in r.output and not (tmp_path / "mine.yaml").exists()


def test_schema_writes_json_schema(tmp_path):
    from grouser.spec.scenario import Scenario

    r = invoke("schema", "scenario", "-o", tmp_path / "s.json")
    assert r.exit_code == 0
    schema = json.loads((tmp_path / "s.json").read_text())
    # Every field of the model, plus what the loader takes before validation.
    assert set(schema["properties"]) == set(Scenario.model_fields) | {"overrides"}
    duration = schema["properties"]["duration"]
    assert duration["x-unit"] == "s" and duration["anyOf"][1]["type"] == "string"
    assert duration["anyOf"][0]["exclusiveMinimum"] == 0
    assert invoke("schema", "tank").exit_code == 2


def test_run_labels_total_setup_and_stepping_times(tmp_path, monkeypatch):
    res = synthetic_result(duration=2.0, output_step=0.05)
    res.stats.update(wall_time=3.0, setup_time=2.5, run_wall_time=0.5, rtf=0.25, us_per_step=12.5)
    monkeypatch.setattr(grouser, "simulate", lambda spec, progress=None: res)
    monkeypatch.setattr(grouser, "load_scenario", lambda *a, **kw: "spec")
    r = invoke("run", "m113_flat", "-o", tmp_path / "run")
    assert r.exit_code == 0, r.output
    out = " ".join(r.stdout.split())
    # 3 s of wall time for 2 s simulated is slower than real time overall, though the stepping
    # alone runs 4x faster: both are printed, each labelled.
    assert "wall time, total 3 s (1.5x slower than real time)" in out
    assert "set-up 2.5 s (build, place on the ground, settle;" in out and "compiles the kernels" in out
    assert "stepping real-time factor 0.25 (stepping wall time / simulated time: 4x faster" in out


def test_track_model_switch_takes_an_auto_step_for_the_chosen_model(scenario):
    """One flag switches the fidelity: the scenario's 1 ms step is the massless model's choice
    and over the chain's stable step (~0.53 ms on the M113), so --track-model segmented without
    --dt takes step auto; with --dt the given step is checked and refused, naming the limit."""
    r = invoke("channels", scenario, "--track-model", "segmented")
    assert r.exit_code == 0, r.output
    assert "left.tensioner.force" in r.stdout.split()
    r = invoke("channels", scenario, "--track-model", "segmented", "--dt", "1 ms")
    assert r.exit_code == 2 and "at most" in r.output and "step" in r.output
