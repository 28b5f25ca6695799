"""Ground height and normal under a point, for every terrain kind, as numba kernels.

- plane: z = z0 + tan(slope) x + tan(bank) y (DESIGN.md axes, ISO 8855).
- profile: piecewise-linear z(x) by binary search, constant beyond the ends; at a vertical riser
  (a repeated x) the upper of the riser's heights, with the slope of the tread on that side.
- grid: bilinear interpolation between the four surrounding samples (heightmaps after Madsen et
  al. 2010, section 4.3.1.3), clamped to the edge values outside; normal from the bilinear
  gradient (zero slope across a clamped direction).
- mesh: vertical ray through the box tree (RobSim section 3.2; see mesh.py for the overhang rule).

The normal is the unit upward normal (nz > 0). ``z_hint`` (m) is used by meshes only.

How the kernels are shaped, from measurements (benchmarks/bench_terrain.py):
- They allocate nothing, so they run without reference counting (grouser._jit: ``_nrt=False``).
  With it on, each call increfs and decrefs the model's ten arrays: ~150 ns a query.
- A call that LLVM does not inline copies its flattened arguments, ~90 words for the whole model
  (~40 ns). So the single-point kernels are a plane case small enough to inline into the caller
  plus one out-of-line call for the other kinds that is passed only the arrays it reads.
- ``heights_slopes`` branches on the kind once and loops inside, so the helpers inline into the
  loop: the fastest way to ask for many points (a vehicle's wheels, a plot).
"""
from __future__ import annotations

import math

import numpy as np

from .._jit import njit
from .mesh import mesh_hit
from .model import G_NX, G_NY, G_NZ, GRID, MESH, PLANE, PROFILE


@njit(inline="always")
def _profile(px, pz, x):
    """(z, dz/dx) of the profile (px, pz) at x."""
    n = px.shape[0]
    if x < px[0]:
        return pz[0], 0.0
    if x >= px[n - 1]:
        i = n - 1
        z, dzdx = pz[i], 0.0
    else:
        # Largest i with px[i] <= x, so px[i] <= x < px[i + 1] and the segment has length;
        # a fixed number of halvings with no early exit lets LLVM use conditional moves.
        i = 0
        m = n - 1
        while m > 1:
            half = m >> 1
            if px[i + half] <= x:
                i += half
            m -= half
        dzdx = (pz[i + 1] - pz[i]) / (px[i + 1] - px[i])
        z = pz[i] + dzdx * (x - px[i])
    # On a riser several points share this x: the vehicle meets its top edge.
    j = i
    while j > 0 and px[j - 1] == x:
        j -= 1
        if pz[j] > z:
            z = pz[j]
            dzdx = 0.0
            if j > 0 and px[j - 1] < x:
                dzdx = (pz[j] - pz[j - 1]) / (x - px[j - 1])
    return z, dzdx


@njit(inline="always")
def _grid(g, x0, y0, idx, idy, x, y):
    """(z, dz/dx, dz/dy) of the bilinear grid g (ny, nx) at (x, y); idx, idy are the reciprocal
    spacings (multiplying is several times cheaper than dividing in this hot loop)."""
    ny, nx = g.shape
    u = (x - x0) * idx
    v = (y - y0) * idy
    sx = 1.0
    sy = 1.0
    if u < 0.0:
        u, sx = 0.0, 0.0
    elif u > nx - 1:
        u, sx = nx - 1.0, 0.0
    if v < 0.0:
        v, sy = 0.0, 0.0
    elif v > ny - 1:
        v, sy = ny - 1.0, 0.0
    i = min(int(u), nx - 2)
    j = min(int(v), ny - 2)
    fu = u - i
    fv = v - j
    z00, z10 = g[j, i], g[j, i + 1]
    z01, z11 = g[j + 1, i], g[j + 1, i + 1]
    a = z00 + fu * (z10 - z00)
    b = z01 + fu * (z11 - z01)
    dzdx = sx * ((z10 - z00) + fv * (z11 - z01 - z10 + z00)) * idx
    return a + fv * (b - a), dzdx, sy * (b - a) * idy


@njit
def _unit_up(dzdx, dzdy):
    inv = 1.0 / math.sqrt(1.0 + dzdx * dzdx + dzdy * dzdy)
    return -dzdx * inv, -dzdy * inv, inv


@njit(python=True)
def _mesh(t, x, y, z_hint):
    return mesh_hit(t.tree_box, t.tree_skip, t.tree_first, t.tree_count, t.mesh_geom, x, y,
                    z_hint + t.mesh_margin)


@njit
def _other(k, px, pz, g, gx0, gy0, gdx, gdy, box, skip, first, count, geom, zlim, x, y, normal):
    """(z, nx, ny, nz) of a profile, grid or mesh; the normal only if ``normal``.

    Out of line, and given only the arrays it reads: see the module docstring."""
    nx, ny, nz = 0.0, 0.0, 1.0
    if k == PROFILE:
        z, dzdx = _profile(px, pz, x)
        if normal:
            nx, ny, nz = _unit_up(dzdx, 0.0)
    elif k == GRID:
        z, dzdx, dzdy = _grid(g, gx0, gy0, 1.0 / gdx, 1.0 / gdy, x, y)
        if normal:
            nx, ny, nz = _unit_up(dzdx, dzdy)
    else:
        z, f, _ = mesh_hit(box, skip, first, count, geom, x, y, zlim)
        if normal and f >= 0:
            nx, ny, nz = geom[f, G_NX], geom[f, G_NY], geom[f, G_NZ]
    return z, nx, ny, nz


@njit
def terrain_height(t, x, y, z_hint):
    """Ground height z (m) at world (x, y) m. Meshes: the highest ground at most
    ``t.mesh_margin`` above ``z_hint``, NO_GROUND if none."""
    if t.kind == PLANE:
        return t.plane_z0 + t.plane_dzdx * x + t.plane_dzdy * y
    return _other(t.kind, t.profile_x, t.profile_z, t.grid_z, t.grid_x0, t.grid_y0, t.grid_dx,
                  t.grid_dy, t.tree_box, t.tree_skip, t.tree_first, t.tree_count, t.mesh_geom,
                  z_hint + t.mesh_margin, x, y, False)[0]


@njit
def terrain_height_normal(t, x, y, z_hint):
    """(z, nx, ny, nz): ground height (m) and unit upward normal at world (x, y) m.

    Where a mesh has no ground, z is NO_GROUND and the normal (0, 0, 1)."""
    if t.kind == PLANE:
        nx, ny, nz = _unit_up(t.plane_dzdx, t.plane_dzdy)
        return t.plane_z0 + t.plane_dzdx * x + t.plane_dzdy * y, nx, ny, nz
    return _other(t.kind, t.profile_x, t.profile_z, t.grid_z, t.grid_x0, t.grid_y0, t.grid_dx,
                  t.grid_dy, t.tree_box, t.tree_skip, t.tree_first, t.tree_count, t.mesh_geom,
                  z_hint + t.mesh_margin, x, y, True)


@njit
def mesh_query_nodes(t, x, y, z_hint):
    """Box-tree nodes a mesh query at (x, y, z_hint) tests (0 for other kinds)."""
    if t.kind != MESH:
        return 0
    return _mesh(t, x, y, z_hint)[2]


def _flat(x, y, z_hint):
    x, y, z = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float),
                                  np.asarray(z_hint, float))
    return x.shape, [np.ascontiguousarray(a.ravel()) for a in (x, y, z)]


def height(model, x, y, z_hint=np.inf):
    """Heights (m) at broadcast arrays ``x``, ``y`` (m), for plots and tests (plain Python).

    The default ``z_hint`` (infinite) gives a mesh's topmost surface, as seen from above."""
    return height_normal(model, x, y, z_hint)[0]


def height_normal(model, x, y, z_hint=np.inf):
    """(heights, unit upward normals) of shapes s and s + (3,) for ``x``, ``y`` broadcast to s."""
    x, y, z = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float),
                                  np.asarray(z_hint, float))
    xs, ys, zs = (np.ascontiguousarray(a.ravel()) for a in (x, y, z))
    h, dhdx, dhdy = np.empty(xs.size), np.empty(xs.size), np.empty(xs.size)
    _heights_slopes_entry(model, xs, ys, zs, xs.size, h, dhdx, dhdy)
    normal = np.stack([-dhdx, -dhdy, np.ones_like(h)], axis=-1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    return h.reshape(x.shape), normal.reshape(x.shape + (3,))


@njit
def heights_slopes(t, x, y, z_hint, n, h, dhdx, dhdy):
    """Heights and slopes (dz/dx, dz/dy) at the first n points, into h, dhdx, dhdy.

    The kernels' batch query: one dispatch on the terrain kind per batch, then a tight loop of
    leaf calls. Calling a per-point dispatcher that takes the whole TerrainModel costs ~40 ns a
    point in argument passing alone; this costs that once per batch.
    """
    k = t.kind
    if k == PLANE:
        for i in range(n):
            h[i] = t.plane_z0 + t.plane_dzdx * x[i] + t.plane_dzdy * y[i]
            dhdx[i] = t.plane_dzdx
            dhdy[i] = t.plane_dzdy
    elif k == PROFILE:
        px, pz = t.profile_x, t.profile_z
        for i in range(n):
            h[i], dhdx[i] = _profile(px, pz, x[i])
            dhdy[i] = 0.0
    elif k == GRID:
        g, x0, y0, idx, idy = t.grid_z, t.grid_x0, t.grid_y0, 1.0 / t.grid_dx, 1.0 / t.grid_dy
        for i in range(n):
            h[i], dhdx[i], dhdy[i] = _grid(g, x0, y0, idx, idy, x[i], y[i])
    else:
        box, skip, first, count = t.tree_box, t.tree_skip, t.tree_first, t.tree_count
        geom = t.mesh_geom
        for i in range(n):
            z, f, _ = mesh_hit(box, skip, first, count, geom, x[i], y[i],
                               z_hint[i] + t.mesh_margin)
            h[i] = z
            if f >= 0:
                nz = geom[f, G_NZ]
                dhdx[i] = -geom[f, G_NX] / nz
                dhdy[i] = -geom[f, G_NY] / nz
            else:
                dhdx[i] = 0.0
                dhdy[i] = 0.0


@njit(alloc=True)
def _heights_slopes_entry(t, x, y, z_hint, n, h, dhdx, dhdy):
    """heights_slopes for callers in Python: kernels compiled without reference counting must
    only be called from other kernels (see grouser/_jit.py)."""
    heights_slopes(t, x, y, z_hint, n, h, dhdx, dhdy)
