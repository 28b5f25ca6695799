"""The FMU of ``grouser fmu`` (hil/fmu.py): it passes fmpy's validation, and fmpy.simulate_fmu
gives, bit for bit, the outputs grouser.Simulation gives on the same inputs; a parameter
reaches the model."""
import numpy as np
import pytest

import grouser
from grouser.errors import SpecError

pytest.importorskip("fmpy")       # the test extra installs it (pyproject.toml)

from grouser.hil.fmu import build_fmu  # noqa: E402

INPUTS = ["left.sprocket.torque", "right.sprocket.torque"]
OUTPUTS = ["chassis.pos.x", "chassis.vel.x", "chassis.yaw", "left.sprocket.speed"]
TORQUE = (1500.0, 1000.0)
H = 0.01                      # communication step, s: 5 engine steps


def _scenario():
    return grouser.load_scenario(dict(
        vehicle="m113", track_model="massless", terrain={"type": "plane"}, driver={"type": "none"},
        duration=1.0, step=0.002, output_step=0.01, io={"inputs": INPUTS, "outputs": OUTPUTS}))


@pytest.fixture(scope="module")
def fmu_file(tmp_path_factory):
    return build_fmu(_scenario(), tmp_path_factory.mktemp("fmu") / "m113.fmu", parameters=["vehicle.hull.mass"])


# fmpy loads the FMU, and with it pythonfmu's binary, in a child process. pythonfmu 0.7.0 leaves
# the interpreter that loads it damaged: a second instance after the first was freed crashes it
# (PythonFMU issue 228; fixed in its PR 213, not released), and even one instance kept alive
# made pytest's process crash later in a garbage collection (seen here). The child makes one
# instance, resets it between runs, as fmpy's author advises for repeated runs, writes what it
# got and leaves by os._exit, before any finalization.
CHILD = """
import json, os, sys
import numpy as np, fmpy
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

fmu_file, out, inputs, outputs, torque, h, heavy = json.loads(sys.argv[1])
problems = validate_fmu(fmu_file)
unzipped = extract(fmu_file)
md = read_model_description(unzipped)
fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName="grouser")
fmu.instantiate()
u = np.array([(0.0, *torque)], dtype=[("time", "f8")] + [(n, "f8") for n in inputs])
runs = {}
for key, start in (("base", {}), ("heavy", {"vehicle.hull.mass": heavy})):
    if runs:
        fmu.reset()
    r = fmpy.simulate_fmu(unzipped, model_description=md, fmu_instance=fmu, stop_time=0.2, output_interval=h,
                          input=u, output=outputs, start_values=start)
    runs[key] = {name: r[name].tolist() for name in r.dtype.names}
causes = {v.name: v.causality for v in md.modelVariables}
with open(out, "w") as f:
    json.dump({"problems": problems, "causes": causes, "runs": runs}, f)
sys.stdout.flush()
os._exit(0)
"""


@pytest.fixture(scope="module")
def fmpy_runs(fmu_file, tmp_path_factory):
    import json
    import subprocess
    import sys

    out = tmp_path_factory.mktemp("fmpy") / "runs.json"
    heavy = 1.5 * _scenario().vehicle.hull.mass
    args = json.dumps([str(fmu_file), str(out), INPUTS, OUTPUTS, TORQUE, H, heavy])
    p = subprocess.run([sys.executable, "-c", CHILD, args], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0 and out.exists(), p.stderr[-3000:]
    return json.loads(out.read_text())


def test_fmu_passes_fmpy_validation(fmpy_runs):
    assert fmpy_runs["problems"] == []
    causes = fmpy_runs["causes"]
    assert all(causes[n] == "input" for n in INPUTS) and all(causes[n] == "output" for n in OUTPUTS)
    assert causes["vehicle.hull.mass"] == "parameter"


def test_fmu_in_fmpy_equals_simulation(fmpy_runs):
    r = fmpy_runs["runs"]["base"]
    sim = grouser.Simulation(_scenario(), record=False)
    rows = [sim.step(0)]
    n = int(round(H / sim.dt))
    for _ in range(len(r["time"]) - 1):
        rows.append(sim.step(n, **dict(zip(INPUTS, TORQUE))))
    np.testing.assert_allclose(r["time"], np.arange(len(r["time"])) * H, atol=1e-12)
    for name in OUTPUTS:
        np.testing.assert_array_equal(r[name], [row[name] for row in rows], err_msg=name)
    assert r["chassis.vel.x"][-1] > 0.05      # it did drive (the torques push it forward)


def test_fmu_parameter_reaches_the_model(fmpy_runs):
    # A hull 50 % heavier under the same torques: less speed after 0.2 s (a = F / m; the hull
    # is 70 % of the M113's mass, so the whole vehicle is ~35 % heavier).
    base, heavy = fmpy_runs["runs"]["base"], fmpy_runs["runs"]["heavy"]
    assert heavy["chassis.vel.x"][-1] < 0.85 * base["chassis.vel.x"][-1]


def test_bad_fmu_requests_are_spec_errors(tmp_path):
    with pytest.raises(SpecError):
        build_fmu(_scenario(), tmp_path / "m113.zip")
    with pytest.raises(SpecError):
        build_fmu(_scenario(), tmp_path / "m113.fmu", parameters=["vehicle.hull.nope"])
    with pytest.raises(SpecError):
        build_fmu(_scenario(), tmp_path / "m113.fmu", outputs=["chassis.warp"])
