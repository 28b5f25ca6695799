"""Nanoseconds per terrain query for each kind: plane, profile, grid and a ~100k-triangle mesh.

Queries run inside one njit loop (as the vehicle kernels call them), after a warm-up call, at
points drawn uniformly over the terrain ("random": every query misses the caches the previous
one warmed) and along a wheel path advancing 1 mm per query ("path": what a simulation does).
"height" and "+normal" call terrain_height / terrain_height_normal once per point; "many" is
heights_slopes (heights and slopes) over all points in one call. The best of several repeats is reported.

    .venv/bin/python benchmarks/bench_terrain.py
"""
from __future__ import annotations

import time

import numpy as np

from grouser._jit import njit
from grouser.spec import terrain as ts
from grouser.terrain import (build_terrain, heightfield_mesh, heights_slopes, mesh_model,
                             terrain_height, terrain_height_normal)

N_QUERIES = 1_000_000
REPEATS = 5


@njit
def _loop_height(t, x, y, z):
    acc = 0.0
    for i in range(x.shape[0]):
        acc += terrain_height(t, x[i], y[i], z[i])
    return acc


@njit
def _loop_normal(t, x, y, z):
    acc = 0.0
    for i in range(x.shape[0]):
        h, nx, ny, nz = terrain_height_normal(t, x[i], y[i], z[i])
        acc += h + nx + ny + nz
    return acc


@njit(alloc=True)
def _loop_many(t, x, y, z):
    h, dhdx, dhdy = np.empty(x.shape[0]), np.empty(x.shape[0]), np.empty(x.shape[0])
    heights_slopes(t, x, y, z, x.shape[0], h, dhdx, dhdy)
    return h[0] + dhdx[0] + dhdy[0]


def _grid_mesh(n: int):
    """A heightfield of an ISO 8608 class D road, n x n vertices over 100 m x 100 m."""
    from grouser.terrain.generators import iso8608_grid

    x, y, z = iso8608_grid("D", 100.0, 100.0, 100.0 / (n - 1), seed=1)
    return mesh_model(*heightfield_mesh(x, y + 50.0, z))


def _ns_per_query(loop, t, x, y, z) -> float:
    loop(t, x[:10], y[:10], z[:10])
    best = np.inf
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        loop(t, x, y, z)
        best = min(best, time.perf_counter() - t0)
    return best / x.shape[0] * 1e9


def cases():
    iso = dict(road_class="D", length=200.0, start=0.0, seed=1)
    return {
        "plane": (build_terrain(ts.Plane(slope=0.1, bank=0.05)), (0, 200), (-3, 3)),
        "profile": (build_terrain(ts.ISO8608(lateral="extruded", **iso)), (0, 200), (-3, 3)),
        "grid": (build_terrain(ts.ISO8608(lateral="independent", **iso)), (0, 200), (-3, 3)),
        "mesh": (_grid_mesh(224), (0, 100), (0, 100)),
    }


def main():
    rng = np.random.default_rng(0)
    print("ns per query      random points              wheel path")
    print(f"{'kind':8s} {'size':>14s} {'height':>7s} {'+normal':>8s} {'many':>6s}"
          f" {'height':>7s} {'+normal':>8s} {'many':>6s}")
    for name, (t, (x0, x1), (y0, y1)) in cases().items():
        x = rng.uniform(x0, x1, N_QUERIES)
        y = rng.uniform(y0, y1, N_QUERIES)
        z = np.full(N_QUERIES, 10.0)
        xp = np.ascontiguousarray(x0 + (np.arange(N_QUERIES) * 1e-3) % (x1 - x0))
        yp = np.full(N_QUERIES, 0.5 * (y0 + y1) + 0.3)
        size = {"plane": "-", "profile": f"{t.profile_x.size} points",
                "grid": "x".join(map(str, t.grid_z.shape)), "mesh": f"{len(t.mesh_face)} faces"}[name]
        row = [_ns_per_query(loop, t, *pts) for pts in ((x, y, z), (xp, yp, z))
               for loop in (_loop_height, _loop_normal, _loop_many)]
        print(f"{name:8s} {size:>14s} " + " ".join(f"{v:{w}.1f}" for v, w in zip(row, (7, 8, 6) * 2)))


if __name__ == "__main__":
    main()
