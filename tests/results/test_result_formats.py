"""Output formats users ask for: channels as Parquet (Result.to_parquet / from_parquet, and
`grouser run`'s channels.parquet), a study's table as Parquet, and Result.to_xarray."""
import numpy as np
import pytest

from grouser.results.result import Result
from grouser.results.synthetic import synthetic_result

pq = pytest.importorskip("pyarrow.parquet")


@pytest.fixture(scope="module")
def res():
    return synthetic_result(duration=1.0, output_step=0.01)


def test_parquet_round_trips_exactly(res, tmp_path):
    path = res.to_parquet(tmp_path / "channels.parquet")
    back = Result.from_parquet(path)
    np.testing.assert_array_equal(back.time, res.time)
    assert back.channels == res.channels and back.units == res.units
    for name in res.channels:
        np.testing.assert_array_equal(back[name], res[name])
    assert back.meta == res.meta and back.stats == res.stats
    # A plain Arrow table for other tools: time first, float64 columns, units in field metadata.
    table = pq.read_table(path)
    assert table.column_names == ["time"] + res.channels
    assert table.schema.field("chassis.vel.x").metadata[b"unit"] == b"m/s"
    assert [p.name for p in tmp_path.iterdir()] == ["channels.parquet"]


def test_pandas_reads_the_parquet_file(res, tmp_path):
    pd = pytest.importorskip("pandas")
    df = pd.read_parquet(res.to_parquet(tmp_path / "c.parquet"))
    np.testing.assert_array_equal(df["left.roadwheel3.load"].to_numpy(), res["left.roadwheel3.load"])


def test_to_xarray(res):
    xr = pytest.importorskip("xarray")
    ds = res.to_xarray()
    assert isinstance(ds, xr.Dataset) and list(ds.data_vars) == res.channels
    np.testing.assert_array_equal(ds["time"].values, res.time)
    assert ds["time"].attrs["units"] == "s"
    for name in res.channels:
        np.testing.assert_array_equal(ds[name].values, res[name])
        assert ds[name].attrs["units"] == res.units[name] and ds[name].dims == ("time",)
    # Selecting by time works as xarray users expect.
    assert float(ds["chassis.vel.x"].sel(time=0.5, method="nearest")) == res["chassis.vel.x"][50]


def test_study_table_parquet(tmp_path):
    from grouser.study.result import StudyResult

    data = _study_data()
    study = StudyResult(data)
    path = study.to_parquet(tmp_path / "study.parquet")
    table = pq.read_table(path)
    df = study.to_pandas()
    assert table.column_names == ["sample"] + list(df.columns)
    np.testing.assert_array_equal(table.column("sample").to_numpy(), np.arange(len(study)))
    for name in study.parameter_names + list(study.scalars):
        np.testing.assert_array_equal(table.column(name).to_numpy(), df[name].to_numpy())
    assert table.column("status").to_pylist() == study.status


def _study_data():
    from grouser.study.store import StudyData

    n = 4
    values = np.array([[9000.0, 0.5], [10000.0, 0.6], [11000.0, 0.7], [12000.0, 0.8]])
    return StudyData(name="t", spec_hash="h", text="", names=["vehicle.hull.mass", "terrain.mu"],
                     base_values=values[0].copy(), unit=values / values.max(0), values=values, nominal=False,
                     time=np.linspace(0, 1, 3), status=np.array([1, 1, 2, 0], np.int8),
                     scalars={"v_max": np.array([3.0, 3.5, np.nan, np.nan])}, scalar_specs={}, envelopes={},
                     wall_time=np.array([1.0, 1.1, 0.2, np.nan]), started=np.full(n, np.nan),
                     strings={"error_type": ["", "", "SimulationError", ""], "error": ["", "", "diverged", ""],
                              "worker": ["a:1", "a:2", "b:1", ""], "warnings": [""] * n})


def test_cli_run_format_parquet(tmp_path, monkeypatch):
    import grouser
    from typer.testing import CliRunner

    from grouser.cli import app

    res = synthetic_result(duration=0.5, output_step=0.05)
    monkeypatch.setattr(grouser, "load_scenario", lambda name, **kw: name)
    monkeypatch.setattr(grouser, "simulate", lambda spec, progress=None: res)
    runner = CliRunner()
    r = runner.invoke(app, ["run", "m113_flat", "-o", str(tmp_path / "p"), "--format", "parquet"])
    assert r.exit_code == 0, r.output
    back = Result.from_parquet(tmp_path / "p" / "channels.parquet")
    np.testing.assert_array_equal(back["chassis.vel.x"], res["chassis.vel.x"])
    assert (tmp_path / "p" / "channels.csv").is_file()
    r = runner.invoke(app, ["run", "m113_flat", "-o", str(tmp_path / "c")])
    assert r.exit_code == 0 and not (tmp_path / "c" / "channels.parquet").exists()
    r = runner.invoke(app, ["run", "m113_flat", "-o", str(tmp_path / "x"), "--format", "xlsx"])
    assert r.exit_code == 2 and "csv | parquet" in r.output and "Traceback" not in r.output
