"""spec/derived.py loop_length_moving: the belt's length with one circle moved, found from the
two spans and three arcs that touch it, is loop_geometry's length of the moved loop to the bit
(track/segmented/build.py static_tension takes a finite difference of it, where one unit in the
last place moves the chain's tension by ~5e-9 of itself)."""
import numpy as np
import pytest

from grouser.spec.derived import belt_geometry, loop_geometry, loop_length_moving
from grouser.spec.io import load_vehicle


@pytest.mark.parametrize("name", ["m113", "hsv50", "farm40", "crawler46", "robot"])
def test_moving_any_circle_gives_loop_geometrys_length(name):
    loop = [tuple(c) for c in belt_geometry(load_vehicle(name).tracks.right)["loop"]]
    rng = np.random.default_rng(2)
    for k in range(len(loop)):
        length = loop_length_moving(loop, k)
        x, z, r = loop[k]
        for dx, dz in rng.uniform(-0.3 * r, 0.3 * r, (50, 2)).tolist():
            assert _outcome(length, x + dx, z + dz) == _outcome(
                lambda x_, z_: loop_geometry(loop[:k] + [(x_, z_, r)] + loop[k + 1:])["length"], x + dx, z + dz)


def _outcome(length, x, z):
    """The length, or "overlap" where a neighbour then holds the moved circle (crawler46's
    wheels stand close: a third of a radius takes one inside the next)."""
    try:
        return length(x, z)
    except ValueError:
        return "overlap"


def test_two_and_three_circle_loops():
    # A belt round two pulleys (every piece touches the moved one) and round a triangle.
    for loop in ([(0.0, 0.0, 0.3), (-2.0, 0.0, 0.2)], [(0.0, 0.0, 0.1), (0.0, -0.3, 0.1), (-0.4, -0.3, 0.1)]):
        for k in range(len(loop)):
            x, z, r = loop[k]
            moved = loop[:k] + [(x + 0.01, z - 0.02, r)] + loop[k + 1:]
            assert loop_length_moving(loop, k)(x + 0.01, z - 0.02) == loop_geometry(moved)["length"]


def test_a_circle_moved_inside_its_neighbour_is_refused():
    loop = [(0.0, 0.0, 0.3), (-2.0, 0.0, 0.2), (-1.0, -0.5, 0.1)]
    with pytest.raises(ValueError, match="overlaps"):
        loop_length_moving(loop, 2)(-2.0, -0.05)
