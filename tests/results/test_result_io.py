"""Result files: HDF5 round trip, channels CSV, summary JSON, run directories, atomic writes."""
import json

import h5py
import numpy as np
import pytest

import grouser
from grouser.errors import SpecError
from grouser.results import Result, write_run_dir
from grouser.results.io import FORMAT, atomic_path, save_csv
from grouser.results.result import load_result
from grouser.results.synthetic import synthetic_result


@pytest.fixture(scope="module")
def res():
    r = synthetic_result(duration=2.0, output_step=0.05)
    # A diverged sample and a non-finite stat must survive the round trip too.
    r.data["left.slip"][3] = np.nan
    r.stats["peak"] = float("inf")
    return r


def _assert_same(a: Result, b: Result):
    np.testing.assert_array_equal(a.time, b.time)
    assert a.channels == b.channels and a.units == b.units
    for n in a.channels:
        np.testing.assert_array_equal(a[n], b[n])
    assert list(a.poses) == list(b.poses)
    for n in a.poses:
        np.testing.assert_array_equal(a.poses[n], b.poses[n])
    np.testing.assert_array_equal(a.ground["x"], b.ground["x"])
    np.testing.assert_array_equal(a.ground["z"], b.ground["z"])
    assert (a.stats, a.meta, a.scenario, a.bodies, a.warnings) == (b.stats, b.meta, b.scenario, b.bodies, b.warnings)


@pytest.mark.parametrize("name", ["r.h5", "r.hdf5"])
def test_hdf5_round_trip_is_exact(res, tmp_path, name):
    path = res.save(tmp_path / name)
    back = grouser.load_result(path)
    _assert_same(res, back)
    with h5py.File(path) as f:
        assert f.attrs["format"] == FORMAT
        assert f["channels/chassis.vel.x"].attrs["unit"] == "m/s"
        assert f["poses/chassis"].shape == (len(res), 7)


def test_hdf5_round_trip_without_ground_and_with_long_runs(tmp_path):
    # Above 4096 samples datasets are compressed; the values must still come back bit for bit.
    t = np.linspace(0.0, 1.0, 5000)
    r = Result(t, {"a.pos.z": np.sin(t)}, {"a.pos.z": "m"}, {"chassis": np.tile([0, 0, 0, 1.0, 0, 0, 0], (5000, 1))})
    back = load_result(r.save(tmp_path / "long.h5"))
    np.testing.assert_array_equal(back["a.pos.z"], np.sin(t))
    assert back.ground is None and back.units == {"a.pos.z": "m"}


def test_load_result_errors_name_the_result(tmp_path):
    with pytest.raises(SpecError) as info:
        load_result(tmp_path / "missing.h5")
    assert info.value.path == "result" and "no such file" in str(info.value)
    (tmp_path / "text.h5").write_text("not hdf5")
    with pytest.raises(SpecError, match="not an HDF5 file"):
        load_result(tmp_path / "text.h5")
    with h5py.File(tmp_path / "other.h5", "w") as f:
        f["x"] = [1.0]
    with pytest.raises(SpecError, match="not a grouser result"):
        load_result(tmp_path / "other.h5")


def test_save_refuses_unknown_suffix(res, tmp_path):
    with pytest.raises(SpecError, match=".csv"):
        res.save(tmp_path / "r.xlsx")


def test_csv_has_time_first_units_in_header_and_exact_values(res, tmp_path):
    path = save_csv(res, tmp_path / "c.csv")
    header = path.read_text().splitlines()[0].split(",")
    assert header[0] == "time [s]"
    assert header[1:] == [f"{n} [{res.units[n]}]" for n in res.channels]
    table = np.loadtxt(path, delimiter=",", skiprows=1)
    assert table.shape == (len(res), 1 + len(res.channels))
    # Values are written with repr, the shortest text that reads back to the same float.
    np.testing.assert_array_equal(table[:, 0], res.time)
    i = res.channels.index("left.slip")
    np.testing.assert_array_equal(table[:, 1 + i], res["left.slip"])


def test_run_dir_files_and_summary(res, tmp_path):
    paths = write_run_dir(res, tmp_path / "run")
    assert {p.name for p in (tmp_path / "run").iterdir()} == {"result.h5", "channels.csv", "summary.json"}
    assert set(paths) == {"result", "channels", "summary"}

    def no_nan(name):
        raise AssertionError(f"summary.json holds {name}, which is not JSON")

    summary = json.loads(paths["summary"].read_text(), parse_constant=no_nan)
    assert summary["stats"]["rtf"] == 0.25 and summary["stats"]["peak"] is None
    assert summary["warnings"] == res.warnings and summary["meta"]["vehicle"] == "m113-like"
    v = summary["channels"]["chassis.vel.x"]
    assert v["unit"] == "m/s" and v["min"] == 0.0
    assert v["max"] == pytest.approx(res["chassis.vel.x"].max(), rel=1e-15)
    slip = res["left.slip"][np.isfinite(res["left.slip"])]
    assert summary["channels"]["left.slip"]["mean"] == pytest.approx(slip.mean(), rel=1e-15)
    assert load_result(tmp_path / "run").channels == res.channels


def test_atomic_write_keeps_the_old_file_when_writing_fails(tmp_path):
    target = tmp_path / "f.txt"
    target.write_text("old")
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("crash mid-write")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["f.txt"]
    with atomic_path(target) as tmp:
        assert tmp.parent == target.parent and tmp.suffix == ".txt"
        tmp.write_text("new")
    assert target.read_text() == "new" and [p.name for p in tmp_path.iterdir()] == ["f.txt"]
