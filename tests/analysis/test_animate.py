"""Side/top animation: frame count, frame size and timing, what is drawn, and bad input."""
import importlib

import numpy as np
import pytest
from PIL import Image

from grouser.analysis import animate
from grouser.errors import SpecError
from grouser.results import Result
from grouser.results.synthetic import synthetic_result

anim = importlib.import_module("grouser.analysis.animate")


@pytest.fixture(scope="module")
def res():
    return synthetic_result(duration=2.0, output_step=0.02)  # 101 samples


def _frames(path):
    with Image.open(path) as im:
        first = np.asarray(im.convert("RGB"))
        return im.n_frames, im.size, im.info["duration"], first


@pytest.mark.parametrize("max_frames, expected", [(25, 25), (500, 101)])
def test_frame_count(res, tmp_path, max_frames, expected):
    out = animate(res, tmp_path / "a.gif", fps=10, max_frames=max_frames)
    n, size, duration, first = _frames(out)
    # At most max_frames frames, never more than the samples; 8 x 6.4 in at 80 dpi; 1000 / fps ms.
    assert (n, size, duration) == (expected, (640, 512), 100)
    hull = np.abs(first.astype(int) - [0x8F, 0xA3, 0x7A]).max(axis=2) <= 12
    # The hull (4.85 m x 1.8 m side, 4.85 m x 2.7 m top) covers thousands of pixels at ~66 px/m.
    assert hull.sum() > 5_000
    assert [p.name for p in tmp_path.iterdir()] == ["a.gif"]


def test_needs_a_hull(tmp_path):
    r = Result(np.arange(3.0), {"chassis.pos.x": np.zeros(3)})
    with pytest.raises(SpecError, match="hull"):
        animate(r, tmp_path / "a.gif")


def test_convex_hull_of_a_square_with_inner_points():
    pts = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0.5], [0.2, 0.7], [1, 0.5]], float)
    hull = anim._convex_hull(pts)
    assert sorted(map(tuple, hull)) == [(0, 0), (0, 1), (1, 0), (1, 1)]


def test_track_rectangles_span_the_wheels(res):
    geo = anim._geometry(res, "chassis", np.array([0]))
    left = geo["tracks"][0][0] + geo["cam_top"][0]
    # At t = 0 the hull is at the origin with zero yaw: the left track runs from the idler's rear
    # (-3.95 - 0.255) to the sprocket's front (0 + 0.2605), centred on y = 1.0795, 0.181 m wide.
    np.testing.assert_allclose(sorted(set(np.round(left[:, 0], 9))), [-4.205, 0.2605], atol=1e-6)
    np.testing.assert_allclose(sorted(set(np.round(left[:, 1], 9))), [1.0795 - 0.0905, 1.0795 + 0.0905], atol=1e-6)
