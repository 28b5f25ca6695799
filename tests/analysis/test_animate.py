"""Side/top animation in the hull's frame: real-time playback (frame count and delay), the
heading-frame projection in a pivot turn, turning wheels, every shoe drawn, MP4, bad input."""
import importlib

import numpy as np
import pytest
from PIL import Image

from grouser.analysis import animate
from grouser.errors import SpecError
from grouser.results import Result
from grouser.results.frames import to_world
from grouser.results.synthetic import synthetic_result

anim = importlib.import_module("grouser.analysis.animate")


@pytest.fixture(scope="module")
def res():
    return synthetic_result(duration=1.0, output_step=0.02)  # 51 samples


@pytest.fixture(scope="module")
def pivot():
    # Turning on the spot at up to 1 rad/s: the hull turns through ~130 deg in 3 s.
    return synthetic_result(duration=3.0, output_step=0.02, speed=0.0, yaw_rate=1.0, tau=0.5)


def _frames(path):
    with Image.open(path) as im:
        first = np.asarray(im.convert("RGB"))
        return im.n_frames, im.size, im.info["duration"], first


@pytest.mark.parametrize("speed, fps", [(1.0, 20), (2.0, 20), (1.0, 10)])
def test_playback_is_real_time_times_speed(res, tmp_path, speed, fps):
    out = animate(res, tmp_path / "a.gif", fps=fps, speed=speed)
    n, size, delay_ms, first = _frames(out)
    # (n - 1) frame delays on screen span duration / speed: 1 s of run in 1 s at speed 1.
    assert (n - 1) * delay_ms / 1000 == pytest.approx(res.duration / speed, abs=1e-9)
    assert delay_ms == 1000 / fps and size == (640, 512)
    # Not blank: the hull's green covers thousands of pixels, and the frame is far from uniform.
    hull = np.abs(first.astype(int) - [0x8F, 0xA3, 0x7A]).max(axis=2) <= 12
    assert hull.sum() > 5_000 and first.std() > 20
    assert [p.name for p in tmp_path.iterdir()] == ["a.gif"]


def test_frame_plan_speeds_up_playback_beyond_max_frames():
    times, delay, fps, speed = anim.frame_plan(10.0, fps=20, speed=1.0, max_frames=300)
    assert (len(times), delay, fps, speed) == (201, 0.05, 20, 1.0)
    # 60 s at 20 frames/s would be 1201 frames: 300 frames at 20 frames/s play the run at
    # 60 s / (299 x 0.05 s) = 4.01x real time and span the whole run.
    times, delay, fps, speed = anim.frame_plan(60.0, fps=20, speed=1.0, max_frames=300)
    assert (len(times), delay, fps) == (300, 0.05, 20)
    assert speed == pytest.approx(60.0 / 14.95) and times[-1] == pytest.approx(60.0)
    # GIF delays are whole centiseconds, and browsers slow delays under 2 cs: 50 frames/s at most.
    assert anim.frame_plan(1.0, fps=100)[1:3] == (0.02, 50)
    with pytest.raises(SpecError, match="speed"):
        anim.frame_plan(1.0, speed=0.0)


def test_the_title_says_the_playback_speed(res, tmp_path, monkeypatch):
    titles = []
    real = anim.Figure.suptitle
    monkeypatch.setattr(anim.Figure, "suptitle", lambda self, t, **kw: titles.append(t) or real(self, t, **kw))
    animate(res, tmp_path / "a.gif", speed=2.0, fps=10)
    animate(res, tmp_path / "b.gif", fps=10)
    assert "playback 2x real time" in titles[0] and "playback real time (1x)" in titles[1]


def test_pivot_turn_keeps_the_running_gear_on_the_hull(pivot):
    idx = np.arange(len(pivot))
    geo = anim.geometry(pivot, "chassis", idx)
    assert np.degrees(geo["yaw"][-1]) > 120
    hull_u = np.array([[h[:, 0].min(), h[:, 0].max()] for h in geo["side_hull"]])
    outside, slide = -np.inf, 0.0
    for w in geo["wheels"]:
        u = w["centre"][:, 0]
        # How far a rim pokes out of the hull's outline (m; < 0: inside), and how far the wheel
        # moves along the view.
        outside = max(outside, float(np.max(np.maximum(hull_u[:, 0] - (u - w["radius"]),
                                                        (u + w["radius"]) - hull_u[:, 1]))))
        slide = max(slide, float(np.ptp(u)))
    # In the heading frame every rim stays inside the hull's outline and a wheel moves along the
    # view only by the hull's pitching (+-0.03 rad at ~1 m from the box centre's height: < 5 cm);
    # projected on world x (the old view) it slid by metres as the hull turned.
    assert outside < -0.1 and slide < 0.05
    centre = anim.heading_frame(pivot, "chassis", idx)[0]
    world_u = pivot.poses["left.sprocket"][:, 0] - centre[:, 0]
    assert np.ptp(world_u) > 1.0


def test_extents_hold_every_body(pivot):
    geo = anim.geometry(pivot, "chassis", np.arange(len(pivot)))
    s, t = geo["side_box"], geo["top_box"]
    for outline in geo["side_hull"]:
        assert s[0] < outline[:, 0].min() and outline[:, 0].max() < s[1]
        assert s[2] < outline[:, 1].min() and outline[:, 1].max() < s[3]
    for outline in geo["top_hull"]:
        assert t[0] < outline[:, 0].min() and outline[:, 0].max() < t[1]
        assert t[2] < outline[:, 1].min() and outline[:, 1].max() < t[3]


def test_wheels_turn_with_the_track(res):
    idx = np.arange(len(res))
    geo = anim.geometry(res, "chassis", idx)
    wheel = next(w for w in geo["wheels"] if w["name"] == "right.roadwheel3")
    # Rolling on the belt: the spin is the track's travel over the radius, trapezoid rule.
    v = res["right.track.speed"]
    travel = np.sum(0.5 * (v[1:] + v[:-1]) * np.diff(res.time))
    spin = geo["tilt"] - wheel["angle"]
    turned = spin[-1] - spin[0]
    assert turned == pytest.approx(travel / 0.305, rel=1e-9)
    assert turned > np.pi  # visibly turns: more than half a revolution in 1 s
    # The hull's pitch in the view: nose down (pitch > 0) tilts its x axis below the horizontal.
    np.testing.assert_allclose(geo["tilt"], -res["chassis.pitch"], atol=1e-9)


def _with_shoes(result, n=40):
    """``result`` plus a chain of n shoes per side, fixed in the hull frame around an oval."""
    s = np.linspace(0, 2 * np.pi, n, endpoint=False)
    poses = dict(result.poses)
    chassis = result.poses["chassis"]
    for side, y in (("left", 1.0795), ("right", -1.0795)):
        for k, a in enumerate(s):
            p = to_world(chassis, np.array([[-2.0 + 2.1 * np.cos(a), y, 0.05 + 0.3 * np.sin(a)]]))[:, 0, :]
            poses[f"{side}.shoe{k + 1}"] = np.column_stack([p, chassis[:, 3:]])
    scenario = {"vehicle": {"tracks": {"left": {"track": {"pitch": 0.15, "width": 0.38}}, "right": "mirror"}}}
    return Result(result.time, result.data, result.units, poses, result.bodies, scenario, result.meta,
                  result.stats)


def test_every_shoe_is_drawn(res, tmp_path):
    chain = _with_shoes(res)
    geo = anim.geometry(chain, "chassis", np.array([0, 25]))
    # Side view: the 40 near (right) shoes; top view: both sides' 80, each a 4-corner plate.
    assert geo["shoe_side"].shape == (2, 40, 4, 2) and geo["shoe_top"].shape == (2, 80, 4, 2)
    top = geo["shoe_top"][0]
    lengths = np.linalg.norm(top[:, 1] - top[:, 0], axis=1)
    widths = np.linalg.norm(top[:, 2] - top[:, 1], axis=1)
    np.testing.assert_allclose(widths, 0.38, atol=1e-9)
    np.testing.assert_allclose(lengths[np.abs(lengths - 0.92 * 0.15) < 1e-6], 0.92 * 0.15)
    assert geo["track_side"] == [] and geo["tracks"] == []  # no smooth outline instead
    n, _, _, first = _frames(animate(chain, tmp_path / "c.gif"))
    shoe = np.abs(first.astype(int) - [0x3A, 0x3A, 0x3A]).max(axis=2) <= 8
    assert n == 21 and shoe.sum() > 1_000


def test_mp4(res, tmp_path):
    imageio = pytest.importorskip("imageio.v3")
    pytest.importorskip("imageio_ffmpeg")
    out = animate(res, tmp_path / "a.mp4", fps=20)
    frames = imageio.imread(out, index=None)
    meta = imageio.immeta(out, plugin="FFMPEG") if hasattr(imageio, "immeta") else {}
    assert frames.shape == (21, 512, 640, 3) and frames.std() > 20
    if "fps" in meta:
        assert meta["fps"] == pytest.approx(20)


def test_bad_suffix_and_needs_a_hull(res, tmp_path):
    with pytest.raises(SpecError, match=".gif"):
        animate(res, tmp_path / "a.avi")
    r = Result(np.arange(3.0), {"chassis.pos.x": np.zeros(3)})
    with pytest.raises(SpecError, match="hull"):
        animate(r, tmp_path / "a.gif")


def test_convex_hull_of_a_square_with_inner_points():
    pts = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.2, 0.7], [1, 0.5]], float)
    hull = anim._convex_hull(pts)
    assert sorted(map(tuple, hull)) == [(0, 0), (0, 1), (1, 0), (1, 1)]


def test_track_rectangles_span_the_wheels(res):
    geo = anim.geometry(res, "chassis", np.array([0]))
    left = geo["tracks"][0][0]
    # At t = 0 the hull is at the origin with zero yaw: the left track runs from the idler's rear
    # (-3.95 - 0.255) to the sprocket's front (0 + 0.2605), centred on y = 1.0795, 0.181 m wide;
    # the heading frame's origin is the hull box's centre (-1.975, 0).
    np.testing.assert_allclose(sorted(set(np.round(left[:, 0], 9))), np.array([-4.205, 0.2605]) + 1.975, atol=1e-6)
    np.testing.assert_allclose(sorted(set(np.round(left[:, 1], 9))), [1.0795 - 0.0905, 1.0795 + 0.0905], atol=1e-6)


def test_cli_animate_speed_and_bad_suffix(res, tmp_path):
    from typer.testing import CliRunner

    from grouser.cli import app

    path = res.save(tmp_path / "r.h5")
    runner = CliRunner()
    r = runner.invoke(app, ["animate", str(path), "-o", str(tmp_path / "a.gif"), "--speed", "2", "--fps", "10"])
    assert r.exit_code == 0, r.output
    n, _, delay_ms, _ = _frames(tmp_path / "a.gif")
    # 1 s at twice real time: 0.5 s on screen, 5 delays of 100 ms.
    assert (n, delay_ms) == (6, 100)
    r = runner.invoke(app, ["animate", str(path), "-o", str(tmp_path / "a.webm")])
    assert r.exit_code == 2 and ".mp4" in r.output and "Traceback" not in r.output
