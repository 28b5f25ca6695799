"""Channel plots and the overview dashboard: files written, sizes, which channels are drawn."""
import numpy as np
import pytest
from matplotlib.figure import Figure
from PIL import Image

from grouser.analysis.labels import axis_label, display_unit, relabel, unit_text
from grouser.analysis.plot import (DPI, channel_group, draw_channels, draw_wheel_loads, plot_channels,
                                   plot_overview, run_title, split_panels)
from grouser.errors import SpecError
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


def test_plot_channels_one_panel_per_unit_and_family(res, tmp_path):
    out = plot_channels(res, ["left.roadwheel*.pos.z", "chassis.pos.z", "*.sprocket.torque"], tmp_path / "p.png",
                        title="test")
    # Three panels (road wheel heights, hull height: both m; sprocket torques, N m): the figure
    # is 10 in wide and 0.9 + 2.4 in per panel high, at DPI.
    assert _size(out) == ((10 * DPI, round((0.9 + 3 * 2.4) * DPI)), "PNG")
    with Image.open(out) as im:
        assert np.asarray(im.convert("L")).std() > 10  # not blank
    assert out.stat().st_size > 10_000
    assert [p.name for p in tmp_path.iterdir()] == ["p.png"]


def test_plot_channels_unknown_channel(res, tmp_path):
    with pytest.raises(KeyError, match="did you mean"):
        plot_channels(res, ["chassis.vel.q"], tmp_path / "p.png")
    assert not (tmp_path / "p.png").exists()


def test_overview_dashboard(res, tmp_path):
    out = plot_overview(res, tmp_path / "o.png")
    assert _size(out) == ((13 * DPI, 11 * DPI), "PNG")
    with Image.open(out) as im:
        assert np.asarray(im.convert("L")).std() > 10  # not blank
    assert out.stat().st_size > 50_000


def test_overview_copes_with_missing_channels(tmp_path):
    t = np.linspace(0, 1, 11)
    r = Result(t, {"chassis.vel.x": t, "chassis.pos.x": t, "chassis.pos.y": 0 * t})
    assert _size(plot_overview(r, tmp_path / "o.png"))[0] == (13 * DPI, 11 * DPI)


def _travel_result():
    t = np.linspace(0, 2, 41)
    data = {"chassis.pos.x": t, "chassis.pos.z": 1 + 0 * t, "left.tensioner.travel": 1e-3 * np.sin(t),
            "right.tensioner.travel": 1e-3 * np.cos(t), "left.tensioner.force": 2e4 + t,
            "left.roadwheel1.load": 1e4 + t, "left.roadwheel2.load": 1e4 - t}
    return Result(t, data)


def test_channel_groups():
    assert channel_group("left.roadwheel3.load") == "roadwheel.load"
    assert channel_group("chassis.pos.z") == "chassis.pos"
    assert channel_group("right.tensioner.travel") == "tensioner.travel"
    assert channel_group("left.sprocket.speed") == channel_group("right.sprocket.speed")


def test_split_panels_by_group_unit_channel_and_explicitly():
    r = _travel_result()
    names = r.channels
    # 1 m of hull height apart from millimetres of tensioner travel, though both are metres.
    assert split_panels(r, names, "group") == [["chassis.pos.x", "chassis.pos.z"],
                                               ["left.tensioner.travel", "right.tensioner.travel"],
                                               ["left.tensioner.force"],
                                               ["left.roadwheel1.load", "left.roadwheel2.load"]]
    assert split_panels(r, names, "unit") == [names[:4], names[4:]]
    assert split_panels(r, names, "channel") == [[n] for n in names]
    assert split_panels(r, ["chassis.pos.x"], "chassis.pos.z;*.travel") == [
        ["chassis.pos.z"], ["left.tensioner.travel", "right.tensioner.travel"], ["chassis.pos.x"]]
    with pytest.raises(SpecError, match="one unit per panel"):
        split_panels(r, [], "chassis.pos.z,left.tensioner.force")


def test_cli_panels(tmp_path):
    from typer.testing import CliRunner

    from grouser.cli import app

    path = _travel_result().save(tmp_path / "r.h5")
    runner = CliRunner()
    res = runner.invoke(app, ["plot", str(path), "--panels", "chassis.pos.z;*.travel", "-o", str(tmp_path / "p.png")])
    assert res.exit_code == 0, res.output
    assert _size(tmp_path / "p.png")[0] == (10 * DPI, round((0.9 + 2 * 2.4) * DPI))
    res = runner.invoke(app, ["plot", str(path), "chassis.pos.z", "left.tensioner.force", "--panels",
                              "chassis.pos.z,left.tensioner.force", "-o", str(tmp_path / "q.png")])
    assert res.exit_code == 2 and "one unit per panel" in res.output and "Traceback" not in res.output


def test_units_are_spelt_one_way():
    assert unit_text("m/s^2") == "m/s²" and unit_text("N m") == "N·m" and unit_text("1") == "-"
    assert axis_label("slip", "1") == "slip [-]" and axis_label("time", "s") == "time [s]"
    assert relabel("torque [kN m]") == "torque [kN·m]" and relabel("slip [1]") == "slip [-]"
    assert display_unit("rad") == pytest.approx((180 / np.pi, "deg"))
    assert display_unit("N", [1e3, 2e3]) == (1.0, "N") and display_unit("N", [3e4]) == (1e-3, "kN")
    # The report's figures label the same way.
    from grouser.report.figures import timeseries

    fig = timeseries(_travel_result(), ["left.roadwheel1.load"], "slip [1]", "t")
    assert fig.axes[0].get_ylabel() == "slip [-]" and fig.axes[0].get_xlabel() == "time [s]"


def test_wheel_loads_heat_map(res):
    fig = Figure(layout="constrained")
    axes = list(fig.subplots(2, 1))
    draw_wheel_loads(fig, axes, res)
    image = axes[0].images[0].get_array()
    # Wheel by time, in kN: row k is left.roadwheel(k+1).load / 1000.
    assert image.shape == (5, len(res))
    np.testing.assert_allclose(image[2], res["left.roadwheel3.load"] / 1e3)
    assert axes[1].get_title() == "road wheel loads, right"
    from grouser.report.figures import wheel_loads

    assert len(wheel_loads(res, "loads").axes[0].images) == 1


def test_titles_tell_the_stepping_from_the_total():
    t = np.linspace(0, 2, 3)
    r = Result(t, {"chassis.pos.x": t}, meta={"vehicle": "m113", "track_model": "massless"},
               stats={"wall_time": 3.1, "run_wall_time": 0.12, "rtf": 0.06})
    assert run_title(r) == "m113 · massless · 2 s simulated · stepping 0.12 s (rtf 0.06) · 3.1 s in all"
