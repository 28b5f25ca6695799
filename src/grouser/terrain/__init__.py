"""Rigid ground: a terrain spec compiles to a TerrainModel of flat arrays, and numba kernels give
the height and upward normal under a point for planes, profiles, heightmap grids and triangle
meshes (box tree, RobSim section 3.2).

    from grouser.terrain import build_terrain, terrain_height_normal
    t = build_terrain(scenario.terrain)
    z, nx, ny, nz = terrain_height_normal(t, x, y, z_hint)   # inside or outside njit code

Many points at once: heights_slopes(t, x, y, z_hint, n, h, dhdx, dhdy), the fastest path.
"""
from __future__ import annotations

from .build import build_terrain, grid_model, profile_model
from .mesh import heightfield_mesh, mesh_model
from .model import DELAYED, GEOMETRIC, GRID, MESH, NO_GROUND, PLANE, PROFILE, TerrainModel, make_model
from .query import (height, height_normal, heights_slopes, mesh_query_nodes, terrain_height,
                    terrain_height_normal)

__all__ = [
    "DELAYED", "GEOMETRIC", "GRID", "MESH", "NO_GROUND", "PLANE", "PROFILE", "TerrainModel", "build_terrain", "grid_model",
    "height", "height_normal", "heightfield_mesh", "heights_slopes", "make_model", "mesh_model",
    "mesh_query_nodes", "profile_model", "terrain_height", "terrain_height_normal",
]
