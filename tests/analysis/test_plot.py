"""Channel plots and the overview dashboard: files written, sizes, which channels are drawn."""
import numpy as np
import pytest
from matplotlib.figure import Figure
from PIL import Image

from grouser.analysis.plot import DPI, draw_channels, plot_channels, plot_overview
from grouser.results import Result, expand
from grouser.results.synthetic import synthetic_result


@pytest.fixture(scope="module")
def res():
    return synthetic_result(duration=3.0, output_step=0.05)


def _size(path):
    with Image.open(path) as im:
        return im.size, im.format


def test_glob_selects_the_left_road_wheels(res):
    names = expand(["left.roadwheel*.pos.z"], res.channels)
    assert names == [f"left.roadwheel{i}.pos.z" for i in range(1, 6)]
    fig = Figure()
    ax = fig.subplots()
    draw_channels(ax, res, names)
    assert [line.get_label() for line in ax.lines] == names
    np.testing.assert_array_equal(ax.lines[2].get_ydata(), res["left.roadwheel3.pos.z"])
    assert ax.get_ylabel() == "pos.z [m]"


def test_plot_channels_one_panel_per_unit(res, tmp_path):
    out = plot_channels(res, ["left.roadwheel*.pos.z", "chassis.pos.z", "*.sprocket.torque"], tmp_path / "p.png",
                        title="test")
    # Two units (m, N m): the figure is 10 in wide and 0.9 + 2.4 in per panel high, at DPI.
    assert _size(out) == ((10 * DPI, round((0.9 + 2 * 2.4) * DPI)), "PNG")
    assert out.stat().st_size > 10_000
    assert [p.name for p in tmp_path.iterdir()] == ["p.png"]


def test_plot_channels_unknown_channel(res, tmp_path):
    with pytest.raises(KeyError, match="did you mean"):
        plot_channels(res, ["chassis.vel.q"], tmp_path / "p.png")
    assert not (tmp_path / "p.png").exists()


def test_overview_dashboard(res, tmp_path):
    out = plot_overview(res, tmp_path / "o.png")
    assert _size(out) == ((13 * DPI, 11 * DPI), "PNG")
    assert out.stat().st_size > 50_000


def test_overview_copes_with_missing_channels(tmp_path):
    t = np.linspace(0, 1, 11)
    r = Result(t, {"chassis.vel.x": t, "chassis.pos.x": t, "chassis.pos.y": 0 * t})
    assert _size(plot_overview(r, tmp_path / "o.png"))[0] == (13 * DPI, 11 * DPI)
