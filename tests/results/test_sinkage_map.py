"""The sinkage map of a run on soft soil: kept by the Result, written to HDF5 and read back
exactly, plotted by analysis.plot.plot_sinkage_map and by `grouser plot --sinkage-map`."""
import numpy as np
import pytest
from PIL import Image
from typer.testing import CliRunner

from grouser.analysis.plot import plot_sinkage_map
from grouser.cli import app
from grouser.results import load_result
from grouser.results.result import Result
from grouser.results.synthetic import synthetic_result


def _with_map(result):
    x = np.linspace(-2.0, 2.0, 41)
    y = np.linspace(-1.0, 1.0, 21)
    z_u = 0.05 * np.exp(-(y[None, :] / 0.3) ** 2) * (x[:, None] < 1.0)
    soil = {"x": x, "y": y, "z_u": z_u, "z_s": 0.9 * z_u}
    return Result(result.time, result.data, result.units, result.poses, result.bodies, result.scenario,
                  result.meta, result.stats, result.warnings, result.ground, soil=soil)


@pytest.fixture
def mapped(tmp_path):
    r = _with_map(synthetic_result(duration=1.0, output_step=0.05))
    path = r.save(tmp_path / "result.h5")
    return r, path


def test_the_map_round_trips_through_hdf5(mapped):
    r, path = mapped
    back = load_result(path)
    for key in ("x", "y", "z_u", "z_s"):
        np.testing.assert_array_equal(back.soil[key], r.soil[key])
    assert load_result(synthetic_result(duration=0.2).save(path.with_name("rigid.h5"))).soil is None


def test_a_map_of_the_wrong_shape_is_refused():
    r = synthetic_result(duration=0.2)
    with pytest.raises(ValueError, match="soil.z_u"):
        Result(r.time, r.data, soil={"x": np.zeros(3), "y": np.zeros(2), "z_u": np.zeros((2, 3)),
                                     "z_s": np.zeros((3, 2))})


def test_plot_sinkage_map(mapped, tmp_path):
    r, _ = mapped
    out = plot_sinkage_map(r, tmp_path / "map.png")
    with Image.open(out) as im:
        assert im.size[0] == 1100 and im.size[1] > 300
    with pytest.raises(ValueError, match="soft soil"):
        plot_sinkage_map(synthetic_result(duration=0.2), tmp_path / "none.png")


def test_cli_plot_sinkage_map(mapped, tmp_path):
    _, path = mapped
    runner = CliRunner()
    res = runner.invoke(app, ["plot", str(path), "--sinkage-map", "-o", str(tmp_path / "m.png")])
    assert res.exit_code == 0 and (tmp_path / "m.png").is_file()
    rigid = synthetic_result(duration=0.2).save(tmp_path / "rigid.h5")
    res = runner.invoke(app, ["plot", str(rigid), "--sinkage-map", "-o", str(tmp_path / "r.png")])
    assert res.exit_code == 2 and "soft soil" in res.output and "Traceback" not in res.output


def _press(g, x, y, z):
    """Set the cell under (x, y) to deepest sinkage z and rut depth 0.9 z (as a plate would)."""
    from grouser.soil.grid import SOILCELL_ZS, SOILCELL_ZU

    k = int(g.index(x, y))
    assert k >= 0
    g.cells[k, SOILCELL_ZU], g.cells[k, SOILCELL_ZS] = z, 0.9 * z


def test_the_harvest_keeps_the_cells_a_moving_window_leaves():
    from types import SimpleNamespace

    from grouser.model import layout as L
    from grouser.compiler.soil import SinkageHarvest, soil_map
    from grouser.soil.grid import moving_grid

    # A 2 m x 1 m window of 0.1 m cells, moved 5 m along x in 0.5 m steps, pressing a cell
    # at the window's centre before each move.
    g = moving_grid((2.0, 1.0), 0.1)
    layout = np.zeros(32, np.int64)
    layout[L.LAYOUT_SOIL] = 1
    model = SimpleNamespace(layout=layout, soil_grid=g.grid)
    ws = SimpleNamespace(soil_window=g.window, soil_cells=g.cells)
    harvest = SinkageHarvest()
    for k in range(11):
        x = 0.5 * k
        _press(g, x + 0.05, 0.05, 0.01 * (k + 1))
        harvest.take(ws, model)
        g.follow(x + 0.5, 0.0)
    whole = soil_map(ws, model, harvest)
    window = soil_map(ws, model)
    # The window ends over 4.5..6.5 m, holding the last 2 presses; the harvest holds all 11, each
    # at its place and depth, over the 7.5 m the window swept (-1..6.5 m: 75 cells).
    assert np.count_nonzero(window["z_u"]) == 2
    i, j = np.nonzero(whole["z_u"])
    np.testing.assert_allclose(whole["x"][i], 0.5 * np.arange(11) + 0.05, atol=1e-9)
    np.testing.assert_allclose(whole["y"][j], 0.05, atol=1e-9)
    np.testing.assert_allclose(whole["z_u"][i, j], 0.01 * np.arange(1, 12), atol=1e-12)
    np.testing.assert_allclose(whole["z_s"], 0.9 * whole["z_u"], atol=1e-12)
    assert whole["x"].size == 75 and whole["y"].size == 10
    # A cell the window left and takes back is virgin there; the harvest keeps the deeper visit.
    g.follow(0.0, 0.0)
    harvest.take(ws, model)
    assert soil_map(ws, model, harvest)["z_u"][i[0], j[0]] == pytest.approx(0.01)


def test_the_map_is_drawn_where_the_vehicle_drove(tmp_path):
    from grouser.analysis.plot import sinkage_extent

    r = synthetic_result(duration=1.0, output_step=0.05)
    x = np.linspace(-20.0, 20.0, 401)
    y = np.linspace(-5.0, 5.0, 101)
    # Pressed only along the first 4 m: the view is those cells and the path, 0.5 m around.
    z_u = 0.05 * ((np.abs(y[None, :]) < 1.15) & (x[:, None] > 0) & (x[:, None] < 4.0))
    soil = {"x": x, "y": y, "z_u": z_u, "z_s": 0.9 * z_u}
    mapped = Result(r.time, r.data, r.units, r.poses, r.bodies, soil=soil)
    lo_x, hi_x, lo_y, hi_y = sinkage_extent(mapped)
    path = r.poses["chassis"]
    assert lo_x == pytest.approx(min(0.1, path[:, 0].min()) - 0.5)
    assert hi_x == pytest.approx(max(3.9, path[:, 0].max()) + 0.5)
    assert (lo_y, hi_y) == pytest.approx((-1.1 - 0.5, 1.1 + 0.5))
    out = plot_sinkage_map(mapped, tmp_path / "m.png")
    with Image.open(out) as im:
        pixels = np.asarray(im.convert("L"))
    assert pixels.std() > 20
