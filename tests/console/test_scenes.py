"""The console's ground (issue 16 item 1): a mesh terrain's risers and curb faces are drawn (the
mesh holds ground faces only, scene.py mesh_with_walls), and soil ruts are sent as the cells that
changed (scene.py RutTracker). The closed cases here need no browser; test_ground.py looks."""
import numpy as np
import pytest

from grouser.console.scene import RutTracker, mesh_with_walls, terrain_mesh
from grouser.terrain.build import build_terrain
from grouser.spec.io import load_scenario


def _normals(vert, face):
    n = np.cross(vert[face[:, 1]] - vert[face[:, 0]], vert[face[:, 2]] - vert[face[:, 0]])
    return n / np.linalg.norm(n, axis=1)[:, None]


def test_a_step_between_two_ground_quads_gets_its_riser():
    # Two 1 m quads, the second 0.2 m up, each with its own corners (as an OBJ has them).
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                  [1, 0, .2], [2, 0, .2], [2, 1, .2], [1, 1, .2]], float)
    f = np.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]])
    vert, face = mesh_with_walls(v, f)
    walls = face[4:]
    # The upper quad's 4 open edges stand above the base: 8 triangles, every one vertical.
    assert len(walls) == 8
    assert np.allclose(_normals(vert, walls)[:, 2], 0.0, atol=1e-12)
    # The riser: the wall at x = 1 spans the step's 0.2 m over the quads' 1 m width.
    at1 = walls[np.all(np.isclose(vert[walls][:, :, 0], 1.0), axis=1)]
    area = 0.5 * np.linalg.norm(np.cross(vert[at1[:, 1]] - vert[at1[:, 0]], vert[at1[:, 2]] - vert[at1[:, 0]]), axis=1)
    assert area.sum() == pytest.approx(0.2 * 1.0, rel=1e-12)
    # The ground faces are the mesh's own, first, unchanged in position.
    assert np.allclose(vert[face[:4]], v[f])


def test_a_flat_sheet_gets_no_walls():
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    vert, face = mesh_with_walls(v, f)
    assert len(face) == 2


def test_the_urban_course_draws_its_stair_risers():
    t = build_terrain(load_scenario("robot_urban_course").terrain)
    m = terrain_mesh(t, (-5, 30, -2, 2))
    vert = np.array(m["vertices"]).reshape(-1, 3)
    face = np.array(m["faces"]).reshape(-1, 3)
    walls = face[m["ground"]:]
    assert np.allclose(_normals(vert, walls)[:, 2], 0.0, atol=1e-6)
    # The 4 stairs up (robot_urban_course.obj: from x = 3.5, rise 0.17 m, run 0.28 m): a wall
    # at each riser's x reaches that stair's tread across the course's 3 m.
    for k in range(4):
        x = 3.5 + 0.28 * k
        at = walls[np.all(np.abs(vert[walls][:, :, 0] - x) < 1e-4, axis=1)]
        assert len(at), f"no riser at x = {x}"
        z = vert[at][:, :, 2]
        assert z.max() == pytest.approx(0.17 * (k + 1), abs=1e-4)
        y = vert[at][:, :, 1]
        assert y.max() - y.min() == pytest.approx(3.0, abs=1e-4)


def test_ruts_are_sent_as_the_cells_that_changed():
    lattice = {"i0": 10, "j0": -5, "nx": 20, "ny": 10, "dx": 0.1, "dy": 0.1, "x0": 1.0, "y0": -0.5}
    r = RutTracker(lattice)
    depth = np.zeros((4, 3))
    assert r.changes(depth, 12, -4) is None               # nothing but flat ground
    depth[1, 2] = 0.0304                                  # 30 mm at global cell (13, -2)
    msg = r.changes(depth, 12, -4)
    assert msg == {"type": "ruts", "i": [3], "j": [3], "mm": [30]}
    assert r.changes(depth, 12, -4) is None               # sent once
    depth[1, 2] = 0.0298                                  # the same whole mm: not news
    assert r.changes(depth, 12, -4) is None
    # The window moves on (soil/grid.py): the cell it left keeps its rut on the page.
    moved = np.zeros((4, 3))
    moved[0, 0] = 0.012
    msg = r.changes(moved, 14, -4)
    assert msg == {"type": "ruts", "i": [4], "j": [1], "mm": [12]}
    assert r.snapshot() == {"type": "ruts", "i": [3, 4], "j": [3, 1], "mm": [30, 12]}
    # A window wholly outside the lattice sends nothing.
    assert r.changes(moved + 1.0, 100, 100) is None
