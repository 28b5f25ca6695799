"""The FMU of ``grouser fmu`` (hil/fmu.py): it passes fmpy's validation, and fmpy.simulate_fmu
gives, bit for bit, the outputs grouser.Simulation gives on the same inputs; a parameter
reaches the model."""
import numpy as np
import pytest

import grouser
from grouser.errors import SpecError

fmpy = pytest.importorskip("fmpy")       # the test extra installs it (pyproject.toml)
from fmpy.validation import validate_fmu  # noqa: E402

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


@pytest.fixture(scope="module")
def instance(fmu_file):
    """One instance of the FMU for every run of this module, reset between runs: pythonfmu 0.7.0
    crashes the process when a second instance is made after the first was freed (its embedded
    interpreter state goes with the first; PythonFMU issue 228, fixed in its PR 213 but not
    released), so each run reuses this one, as fmpy's author advises for repeated runs."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    unzipped = extract(str(fmu_file))
    md = read_model_description(unzipped)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="grouser")
    fmu.instantiate()
    fmu.first = True
    return unzipped, md, fmu       # not freed: the process's exit ends it


def _run(instance, **kw):
    unzipped, md, fmu = instance
    if not fmu.first:
        fmu.reset()
    fmu.first = False
    u = np.array([(0.0, *TORQUE)], dtype=[("time", "f8")] + [(n, "f8") for n in INPUTS])
    return fmpy.simulate_fmu(unzipped, model_description=md, fmu_instance=fmu, stop_time=0.2, output_interval=H,
                             input=u, output=OUTPUTS, **kw)


def test_fmu_passes_fmpy_validation(fmu_file):
    assert validate_fmu(str(fmu_file)) == []
    md = fmpy.read_model_description(str(fmu_file))
    causes = {v.name: v.causality for v in md.modelVariables}
    assert all(causes[n] == "input" for n in INPUTS) and all(causes[n] == "output" for n in OUTPUTS)
    assert causes["vehicle.hull.mass"] == "parameter"


def test_fmu_in_fmpy_equals_simulation(instance):
    r = _run(instance)
    sim = grouser.Simulation(_scenario(), record=False)
    rows = [sim.step(0)]
    n = int(round(H / sim.dt))
    for _ in range(len(r) - 1):
        rows.append(sim.step(n, **dict(zip(INPUTS, TORQUE))))
    np.testing.assert_allclose(r["time"], np.arange(len(r)) * H, atol=1e-12)
    for name in OUTPUTS:
        np.testing.assert_array_equal(r[name], [row[name] for row in rows], err_msg=name)
    assert r["chassis.vel.x"][-1] > 0.05      # it did drive (the torques push it forward)


def test_fmu_parameter_reaches_the_model(instance):
    # A hull 50 % heavier under the same torques: less speed after 0.2 s (a = F / m; the hull
    # is 70 % of the M113's mass, so the whole vehicle is ~35 % heavier).
    base = _run(instance)
    heavy = _run(instance, start_values={"vehicle.hull.mass": 1.5 * _scenario().vehicle.hull.mass})
    assert heavy["chassis.vel.x"][-1] < 0.85 * base["chassis.vel.x"][-1]


def test_bad_fmu_requests_are_spec_errors(tmp_path):
    with pytest.raises(SpecError):
        build_fmu(_scenario(), tmp_path / "m113.zip")
    with pytest.raises(SpecError):
        build_fmu(_scenario(), tmp_path / "m113.fmu", parameters=["vehicle.hull.nope"])
    with pytest.raises(SpecError):
        build_fmu(_scenario(), tmp_path / "m113.fmu", outputs=["chassis.warp"])
