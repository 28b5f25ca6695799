"""The strip integrator of the massless track on soft soil (soil/strip.py) against plate_force
(soil/grid.py) and the closed forms of Bekker's law and repetitive loading."""
import math

import numpy as np
import pytest

from grouser.soil.grid import SOILCELL_ZS, SOILCELL_ZU, SOILCELL_ZUN, fixed_grid
from grouser.soil.repetitive import soil_plastic_sinkage, soil_pressure
from grouser.soil.strip import strip_force_entry

from ._soil import SAND

B = 0.38                          # Bekker's b, m
CELL = 0.05
EXACT = 1e-12


def _strip(g, depth, origin=(1.0, 0.0), heading=(1.0, 0.0), hw=0.2, hs=0.1, commit=False):
    depth = np.asarray(depth, float)
    n = depth.size
    force, area, pv = np.zeros(n), np.zeros(n), np.zeros(n)
    ux, uy = heading
    norm = math.hypot(ux, uy)
    total = strip_force_entry(SAND, g.grid, g.window, g.cells, origin[0], origin[1], ux / norm, uy / norm,
                              hw, hs, n, depth, B, commit, force, area, pv)
    return total, force, area


def test_a_level_strip_along_the_grid_presses_like_the_plate_of_its_contact():
    # Nodes 0.1 m apart, 21 deep ones between two above the surface: the contact is the 2.1 m
    # from node 0 to node 22's neighbours, hat-weighted; with the depth constant under the 21
    # interior intervals the strip is a 2.0 m x 0.4 m plate plus the ramps at both ends.
    g = fixed_grid((-2.0, 2.0), (-1.0, 1.0), CELL)
    z = 0.04
    depth = np.r_[-0.01, np.full(21, z), -0.01]
    total, force, area = _strip(g, depth)
    p = soil_pressure(SAND, B, 0.0, z)
    # Interior: exactly p times the cells' area (the strip's edges lie on cell edges).
    assert force[2:-2] == pytest.approx(np.full(19, p * 0.4 * 0.1), rel=EXACT)
    assert area[2:-2] == pytest.approx(np.full(19, 0.4 * 0.1), rel=EXACT)
    # The whole: the plate of the 20 intervals at z, and two ramps from z to the surface.
    plate = g.plate_force(SAND, (0.0, 0.0), (1.0, 0.0), 2.0, 0.4, 0.0, -z)[0]
    assert plate < total < plate * 1.1
    assert total == pytest.approx(force.sum(), rel=EXACT)


def test_a_turned_strip_keeps_its_area_and_moves_smoothly():
    # At 30 deg to the grid the cells on the strip's edges count with their share across it:
    # the total is the strip's along the grid (exact, above) to within a few per cent, and moving
    # the strip by a hundredth of a cell changes it by far less than one cell's share (the depth
    # ramps to zero at both ends, so nothing is cut there either).
    g = fixed_grid((-3.0, 3.0), (-3.0, 3.0), CELL)
    z = 0.04
    depth = np.r_[0.0, np.full(29, z), 0.0]
    along = _strip(g, depth, origin=(1.5, 0.0))[0]
    heading = (math.cos(math.radians(30)), math.sin(math.radians(30)))
    ux, uy = heading
    totals = np.array([_strip(g, depth, origin=(1.5 + d * ux, 0.75 + d * uy), heading=heading)[0]
                       for d in np.linspace(0.0, CELL, 101)])
    p = soil_pressure(SAND, B, 0.0, z)
    assert np.allclose(totals, along, rtol=0.03)
    assert np.max(np.abs(np.diff(totals))) < 0.05 * p * CELL * CELL


def test_outside_a_fixed_grid_the_soil_is_virgin_and_unmarked():
    g = fixed_grid((5.0, 6.0), (5.0, 6.0), CELL)
    z = 0.04
    total = _strip(g, np.full(11, z), commit=True)[0]
    assert total == pytest.approx(soil_pressure(SAND, B, 0.0, z) * 1.0 * 0.4, rel=EXACT)
    assert not g.cells.any()


def test_committed_cells_remember_and_reload_along_eq_4_4():
    g = fixed_grid((-2.0, 2.0), (-1.0, 1.0), CELL)
    z_u = 0.05
    depth = np.full(11, z_u)
    first = _strip(g, depth, commit=True)[0]
    marked = g.cells[:, SOILCELL_ZU] > 0
    # The cells under the strip's 1.0 m x 0.4 m: 20 x 8.
    assert np.count_nonzero(marked) == 160
    assert set(g.cells[marked, SOILCELL_ZU]) == {z_u}
    assert g.cells[marked, SOILCELL_ZUN] == pytest.approx(z_u ** SAND[2], rel=EXACT)
    assert g.cells[marked, SOILCELL_ZS] == pytest.approx(soil_plastic_sinkage(SAND, B, z_u), rel=1e-12)
    # Shallower: the unload-reload line; as deep: the same force again.
    z = 0.049
    again = _strip(g, np.full(11, z))[0]
    assert again / first == pytest.approx(soil_pressure(SAND, B, z_u, z) / soil_pressure(SAND, B, 0.0, z_u),
                                          rel=1e-9)
    assert _strip(g, depth)[0] == pytest.approx(first, rel=EXACT)
    # Above the rut nothing presses.
    assert _strip(g, np.full(11, 0.99 * g.cells[marked, SOILCELL_ZS][0]))[0] == 0.0


def test_a_strip_a_hair_off_the_grid_axis_presses_as_on_it():
    # The bounds of a column's rows from a heading component of 1e-18 are ~1e18 cells away: they
    # must be clamped in floats, not overflow an integer (which once dropped every cell).
    g = fixed_grid((-2.0, 2.0), (-1.0, 1.0), CELL)
    depth = np.r_[0.0, np.full(15, 0.04), 0.0]
    on = _strip(g, depth)[0]
    for uy in (1e-18, -1e-18, 1e-300):
        assert _strip(g, depth, heading=(1.0, uy))[0] == pytest.approx(on, rel=1e-9)
        assert _strip(g, depth, origin=(0.0, 1.0), heading=(uy, -1.0))[0] == pytest.approx(on, rel=1e-9)
    # Not finite: nothing, at once.
    assert _strip(g, depth, origin=(float("nan"), 0.0))[0] == 0.0
