"""Height and normal kernels: closed forms per kind, and one surface in four representations."""
import math

import numba
import numpy as np
import pytest
from PIL import Image

from grouser.spec import terrain as ts
from grouser.terrain import query
from grouser.terrain.mesh import mesh_hit
from grouser.terrain import (GRID, NO_GROUND, PLANE, PROFILE, build_terrain, grid_model, height,
                             height_normal, heightfield_mesh, mesh_model, profile_model,
                             terrain_height, terrain_height_normal)

# Double-precision round-off of a few operations on O(10) m coordinates.
EXACT = 1e-12


def _points(n=400, x=(0.0, 10.0), y=(-2.0, 2.0), seed=0):
    rng = np.random.default_rng(seed)
    return rng.uniform(*x, n), rng.uniform(*y, n)


def _unit(dzdx, dzdy):
    n = np.stack([-np.broadcast_to(dzdx, np.shape(dzdx)), -np.broadcast_to(dzdy, np.shape(dzdx)),
                  np.ones(np.shape(dzdx))], axis=-1)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def test_plane_height_and_normal_follow_slope_and_bank():
    slope, bank, h0 = math.radians(10), math.radians(-4), 0.3
    t = build_terrain(ts.Plane(slope=slope, bank=bank, height=h0))
    x, y = _points()
    z, n = height_normal(t, x, y)
    np.testing.assert_allclose(z, h0 + math.tan(slope) * x + math.tan(bank) * y, rtol=0, atol=EXACT)
    np.testing.assert_allclose(n, _unit(np.full_like(x, math.tan(slope)), math.tan(bank)), atol=EXACT)
    # 10 deg up in +x: the normal leans back toward -x by the slope angle.
    assert math.degrees(math.atan2(-n[0, 0], n[0, 2])) == pytest.approx(10.0, abs=1e-9)


def test_single_point_kernels_match_the_batch_one():
    x, y = _points(50)
    models = [build_terrain(ts.Plane(slope=0.1)), build_terrain(ts.Bump()),
              build_terrain(ts.ISO8608(length=20.0, width=4.0, start=0.0))]
    models.append(mesh_model(*heightfield_mesh(np.linspace(0, 10, 11), np.linspace(-2, 2, 5),
                                               np.random.default_rng(1).random((5, 11)))))
    for t in models:
        z, n = height_normal(t, x, y, 10.0)
        for i in range(len(x)):
            zi, *ni = terrain_height_normal(t, x[i], y[i], 10.0)
            assert terrain_height(t, x[i], y[i], 10.0) == zi == z[i]
            # The batch kernel returns slopes; the normal rebuilt from them is equal to round-off.
            np.testing.assert_allclose(ni, n[i], rtol=0, atol=1e-15)


def test_profile_interpolates_and_is_constant_beyond_its_ends():
    t = profile_model([0.0, 2.0, 4.0], [1.0, 2.0, 0.0])
    z, n = height_normal(t, [-5.0, 0.0, 1.0, 3.5, 4.0, 9.0], 0.0)
    np.testing.assert_allclose(z, [1.0, 1.0, 1.5, 0.5, 0.0, 0.0], atol=EXACT)
    np.testing.assert_allclose(n[2], _unit(0.5, 0.0), atol=EXACT)
    np.testing.assert_allclose(n[3], _unit(-1.0, 0.0), atol=EXACT)
    np.testing.assert_allclose(n[[0, 5]], [[0, 0, 1], [0, 0, 1]], atol=EXACT)


def test_profile_riser_gives_its_upper_edge_either_way():
    up = profile_model([0.0, 2.0, 2.0, 5.0], [0.0, 0.0, 0.3, 0.3])
    down = profile_model([0.0, 2.0, 2.0, 5.0], [0.3, 0.3, 0.0, 0.0])
    assert height(up, 2.0, 0.0) == 0.3 and height(down, 2.0, 0.0) == 0.3
    assert height(up, 2.0 - 1e-9, 0.0) == 0.0 and height(down, 2.0 + 1e-9, 0.0) == 0.0
    # A riser at the last point: beyond it the profile stays at the last height.
    end = profile_model([0.0, 1.0, 1.0], [0.0, 0.0, 0.2])
    assert height(end, 1.0, 0.0) == 0.2 and height(end, 3.0, 0.0) == 0.2


def test_grid_is_exact_for_bilinear_surfaces_and_clamps_outside():
    # Bilinear interpolation reproduces a + b x + c y + d x y exactly, gradient included.
    a, b, c, d = 0.2, 0.05, -0.03, 0.01
    xs, ys = np.linspace(0, 10, 11), np.linspace(-2, 2, 9)
    zs = a + b * xs[None, :] + c * ys[:, None] + d * xs[None, :] * ys[:, None]
    t = grid_model(zs, 0.0, -2.0, 1.0, 0.5)
    x, y = _points()
    z, n = height_normal(t, x, y)
    np.testing.assert_allclose(z, a + b * x + c * y + d * x * y, atol=EXACT)
    np.testing.assert_allclose(n, _unit(b + d * y, c + d * x), atol=EXACT)
    # Outside, the edge values extend and the slope across the clamped direction is zero.
    z, n = height_normal(t, [-3.0, 14.0], [1.0, 7.0])
    np.testing.assert_allclose(z, [a + c * 1.0, a + b * 10 + c * 2 + d * 20], atol=EXACT)
    np.testing.assert_allclose(n[0], _unit(0.0, c), atol=EXACT)
    np.testing.assert_allclose(n[1], [0, 0, 1], atol=EXACT)


# A surface every representation holds exactly: piecewise linear in x with kinks on the grid
# columns, flat across y.
KINK_X = np.array([0.0, 2.0, 4.0, 6.0, 7.0, 10.0])
KINK_Z = np.array([0.0, 0.0, 0.5, 0.5, 0.2, 0.2])
GX, GY = np.linspace(0.0, 10.0, 21), np.linspace(-2.0, 2.0, 5)


def _four_representations(tmp_path):
    zs = np.broadcast_to(np.interp(GX, KINK_X, KINK_Z), (GY.size, GX.size))
    png = tmp_path / "surface.png"
    # Image row 0 is the far (+y) edge; this surface is flat across y, orientation is tested in
    # test_build.py.
    Image.fromarray(np.round(zs[::-1] / 0.5 * 255).astype(np.uint8), mode="L").save(png)
    return {
        "profile": profile_model(KINK_X, KINK_Z),
        "grid": build_terrain(ts.Heightmap(heights=zs.tolist(), size=(10.0, 4.0), origin=(0.0, -2.0))),
        "png": build_terrain(ts.Heightmap(file=str(png), size=(10.0, 4.0), origin=(0.0, -2.0),
                                          height_range=(0.0, 0.5))),
        "mesh": mesh_model(*heightfield_mesh(GX, GY, zs)),
    }


def test_one_surface_gives_the_same_heights_and_normals_in_every_representation(tmp_path):
    models = _four_representations(tmp_path)
    assert [models[k].kind for k in ("profile", "grid", "png")] == [PROFILE, GRID, GRID]
    x, y = _points(1000, x=(0.01, 9.99), y=(-1.99, 1.99))
    z0 = np.interp(x, KINK_X, KINK_Z)
    slope = (np.diff(KINK_Z) / np.diff(KINK_X))[np.searchsorted(KINK_X, x, side="right") - 1]
    n0 = _unit(slope, 0.0)
    inside = np.min(np.abs(x[:, None] - KINK_X[None, :]), axis=1) > 1e-6   # off the kinks
    # 8-bit levels are range/255 apart, so each sample is off by at most half of that; bilinear
    # weights sum to one, so heights are too, and a slope from two samples dx apart by range/255/dx.
    q = 0.5 / 255
    tol = {"profile": (EXACT, EXACT), "grid": (EXACT, EXACT), "mesh": (EXACT, EXACT),
           "png": (q / 2 + EXACT, q / (GX[1] - GX[0]))}
    for name, t in models.items():
        z, n = height_normal(t, x, y)
        np.testing.assert_allclose(z, z0, rtol=0, atol=tol[name][0], err_msg=name)
        np.testing.assert_allclose(n[inside], n0[inside], rtol=0, atol=tol[name][1], err_msg=name)


def test_a_banked_plane_is_the_same_as_grid_and_mesh():
    slope, bank = 0.12, -0.07
    zs = slope * GX[None, :] + bank * GY[:, None]
    models = [build_terrain(ts.Plane(slope=math.atan(slope), bank=math.atan(bank))),
              grid_model(zs, 0.0, -2.0, GX[1] - GX[0], GY[1] - GY[0]),
              mesh_model(*heightfield_mesh(GX, GY, zs))]
    x, y = _points()
    for t in models:
        z, n = height_normal(t, x, y)
        np.testing.assert_allclose(z, slope * x + bank * y, atol=EXACT)
        np.testing.assert_allclose(n, _unit(np.full_like(x, slope), bank), atol=EXACT)


def test_mesh_without_ground_under_the_point_reports_no_ground():
    t = mesh_model(*heightfield_mesh(GX, GY, np.zeros((GY.size, GX.size))))
    assert terrain_height_normal(t, 50.0, 0.0, 0.0) == (NO_GROUND, 0.0, 0.0, 1.0)
    # Ground more than mesh_margin above the hint is not ground either.
    assert terrain_height(t, 5.0, 0.0, -0.6) == NO_GROUND
    assert terrain_height(t, 5.0, 0.0, -0.4) == 0.0


def test_every_kind_has_one_numba_type_and_no_reference_counting():
    # One type: kernels compile once for all kinds. No reference counting (grouser._jit): with it,
    # every call increfs and decrefs the model's arrays (~150 ns, module docstring of query.py).
    models = [build_terrain(ts.Plane()), build_terrain(ts.Step()),
              build_terrain(ts.ISO8608(length=10.0, width=2.0, resolution=0.5)),
              mesh_model(*heightfield_mesh(GX, GY, np.zeros((GY.size, GX.size))))]
    assert len({numba.typeof(t) for t in models}) == 1
    assert models[0].kind == PLANE
    kernels = [getattr(query, name) for name in dir(query)] + [mesh_hit]
    kernels = [k for k in kernels if isinstance(k, numba.core.registry.CPUDispatcher)]
    # Entry points called from Python keep reference counting: they own what Python hands in.
    entries = [k for k in kernels if k.py_func.__name__.endswith("_entry")]
    kernels = [k for k in kernels if k not in entries]
    assert len(kernels) >= 10
    assert all(k.targetoptions.get("_nrt") is False for k in kernels)
    assert entries and all(k.targetoptions.get("_nrt") is True for k in entries)
