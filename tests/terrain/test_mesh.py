"""Triangle meshes: the box tree against a scan of every face, its O(log n) cost, the overhang
rule, face orientation, and mesh files."""
import math
from importlib import resources

import numpy as np
import pytest
import trimesh

from grouser.errors import SpecError
from grouser.spec import terrain as ts
from grouser.terrain import (MESH, NO_GROUND, build_terrain, height, height_normal,
                             heightfield_mesh, mesh_model, mesh_query_nodes, terrain_height)

BRIDGE = str(resources.files("grouser") / "library" / "terrains" / "bridge.obj")


def _naive_height(vert, face, x, y, zlim):
    """Highest upward face under (x, y) at or below zlim by scanning every face (slow, obvious)."""
    a, b, c = vert[face[:, 0]], vert[face[:, 1]], vert[face[:, 2]]
    out = np.full(len(x), NO_GROUND)
    for i in range(len(x)):
        p = np.array([x[i], y[i]])
        det = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
        u = ((p[0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (p[1] - a[:, 1]) * (c[:, 0] - a[:, 0])) / det
        v = ((b[:, 0] - a[:, 0]) * (p[1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (p[0] - a[:, 0])) / det
        z = a[:, 2] + u * (b[:, 2] - a[:, 2]) + v * (c[:, 2] - a[:, 2])
        ok = (det > 0) & (u >= 0) & (v >= 0) & (u + v <= 1) & (z <= zlim[i])
        if ok.any():
            out[i] = z[ok].max()
    return out


def _layered_mesh(n, seed=0):
    """A bumpy floor with a second bumpy sheet 1 m above it over half the area (an overhang)."""
    rng = np.random.default_rng(seed)
    x, y = np.linspace(0, 10, n), np.linspace(0, 10, n)
    v1, f1 = heightfield_mesh(x, y, 0.2 * rng.random((n, n)))
    v2, f2 = heightfield_mesh(x[: n // 2], y, 1.0 + 0.2 * rng.random((n, n // 2)))
    return np.concatenate([v1, v2]), np.concatenate([f1, f2 + len(v1)])


def test_tree_query_equals_a_scan_of_every_face():
    vert, face = _layered_mesh(12)
    t = mesh_model(vert, face)
    rng = np.random.default_rng(1)
    x, y = rng.uniform(-1, 11, 500), rng.uniform(-1, 11, 500)
    z_hint = rng.uniform(-0.8, 1.6, 500)
    np.testing.assert_allclose(height(t, x, y, z_hint), _naive_height(vert, face, x, y, z_hint + 0.5),
                               rtol=0, atol=1e-12)


@pytest.mark.parametrize("n", [33, 65, 129, 257])
def test_query_visits_logarithmically_many_tree_nodes(n):
    # 2k, 8k, 32k and 128k faces. A descent tests both children of each node on the path, so
    # about 2 log2(nfaces / LEAF_SIZE) nodes; a scan would visit all nfaces / LEAF_SIZE leaves.
    x = y = np.linspace(0, 100, n)
    z = np.sin(x[None, :] / 7) + np.cos(y[:, None] / 5)
    t = mesh_model(*heightfield_mesh(x, y, z))
    nf = len(t.mesh_face)
    rng = np.random.default_rng(n)
    nodes = [mesh_query_nodes(t, a, b, 3.0) for a, b in rng.uniform(0, 100, (300, 2))]
    assert nf == 2 * (n - 1) ** 2
    assert max(nodes) <= 2 * math.log2(nf)
    # Against the 2k-face mesh, 64 times more faces cost at most twice the nodes (a scan: 64x).
    if n == 257:
        small = mesh_model(*heightfield_mesh(x[::8], y[::8], z[::8, ::8]))
        base = max(mesh_query_nodes(small, a, b, 3.0) for a, b in rng.uniform(0, 100, (300, 2)))
        assert max(nodes) <= 2 * base


def test_under_an_overhang_the_floor_is_ground_and_on_it_the_deck():
    t = build_terrain(ts.Mesh(file=BRIDGE))
    assert t.kind == MESH and t.mesh_margin == 0.5
    # Deck top z = 2, underside 1.8 (a ceiling, never ground), floor z = 0.
    assert terrain_height(t, 10.0, 4.0, 0.1) == 0.0       # under the deck
    assert terrain_height(t, 10.0, 4.0, 1.4) == 0.0       # 1.4 + 0.5 < 2: the deck is too high
    assert terrain_height(t, 10.0, 4.0, 1.6) == 2.0       # within the margin: on the deck
    assert terrain_height(t, 10.0, 4.0, 2.0) == 2.0
    assert terrain_height(t, 40.0, 0.0, 0.0) == NO_GROUND  # off the mesh
    # Up the ramp (z = (x - 4) / 2): height and the normal leaning back by atan(1/2).
    z, n = height_normal(t, 6.0, 0.0, 1.0)
    assert z == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(n, np.array([-0.5, 0.0, 1.0]) / math.sqrt(1.25), atol=1e-12)


def test_a_closed_solid_is_oriented_outward_and_its_bottom_is_a_ceiling(tmp_path):
    box = trimesh.creation.box(extents=(2.0, 2.0, 2.0))
    box.invert()                                            # wound inside out on purpose
    path = tmp_path / "box.stl"
    box.export(path)
    t = build_terrain(ts.Mesh(file=str(path), scale=2.0, offset=(1.0, 2.0, 5.0)))
    # Scaled to 4 m, centred at (1, 2, 5): top at 7, bottom at 3.
    assert terrain_height(t, 1.5, 2.5, 10.0) == pytest.approx(7.0, abs=1e-12)
    assert terrain_height(t, 1.5, 2.5, 2.8) == NO_GROUND   # the bottom (3.0 <= 3.3) is no floor
    np.testing.assert_allclose(height_normal(t, 1.5, 2.5, 10.0)[1], [0, 0, 1], atol=1e-12)


def test_an_open_sheet_wound_clockwise_is_flipped_to_face_up():
    vert, face = heightfield_mesh([0.0, 1.0, 2.0], [0.0, 1.0], np.zeros((2, 3)))
    t = mesh_model(vert, face[:, ::-1])
    assert terrain_height(t, 0.5, 0.5, 0.0) == 0.0
    assert (t.mesh_geom[:, -1] > 0).all()


def test_meshes_that_carry_nothing_are_refused(tmp_path):
    vert = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # a vertical wall
    with pytest.raises(SpecError, match="none facing up") as info:
        mesh_model(vert, np.array([[0, 1, 2]]), auto_flip=False)
    assert info.value.path == "terrain.file"
    with pytest.raises(SpecError, match="at least one triangle"):
        mesh_model(vert, np.zeros((0, 3), int))
    with pytest.raises(SpecError, match="within the 3 vertices"):
        mesh_model(vert, np.array([[0, 1, 3]]))
    empty = tmp_path / "empty.obj"
    empty.write_text("# nothing\nv 0 0 0\n")
    with pytest.raises(SpecError, match="at least one triangle") as info:
        build_terrain(ts.Mesh(file=str(empty)))
    assert info.value.path == "terrain.file"
    with pytest.raises(SpecError, match="an existing file") as info:
        build_terrain(ts.Mesh(file=str(tmp_path / "missing.obj")))
    assert info.value.path == "terrain.file"
