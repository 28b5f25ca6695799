"""The compiled terrain: one flat NamedTuple of arrays and scalars that numba kernels take as is.

Every terrain kind fills the same fields (MuJoCo's mjModel idea, DESIGN.md "Data flow"): the
fields a kind does not use hold size-0 arrays of the right dtype and number of dimensions, so a
kernel compiled once serves plane, profile, grid and mesh alike. Arrays are C-contiguous and
read-only; a model never changes during a run.

Frame: ISO 8855, x forward, y left, z up; metres.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

#: Kind codes stored in ``TerrainModel.kind``.
PLANE = 0
PROFILE = 1
GRID = 2
MESH = 3
KIND_NAMES = ("plane", "profile", "grid", "mesh")

#: Codes stored in ``TerrainModel.road_input`` (spec/terrain.py road_input): each wheel meets the
#: surface's shape where it is, or (a profile) level ground at the profile's height at its design
#: station - the road as a time signal delayed along the wheels (Kim et al., section 3.1, Fig. 8).
GEOMETRIC = 0
DELAYED = 1

#: Height a mesh query returns where no ground lies under (x, y) at or below z_hint + margin.
#: Far below anything a vehicle reaches, so a contact law sees no penetration, and finite, so
#: arithmetic on it never makes NaN.
NO_GROUND = -1.0e9

#: Default for ``mesh_margin``: how far above z_hint a mesh surface may lie and still be ground.
MESH_MARGIN = 0.5

#: Columns of ``mesh_geom``: first vertex (x0, y0, z0), edges e1 = v1 - v0 and e2 = v2 - v0,
#: 1 / (e1 x e2)_z for the barycentric test in xy, and the unit upward normal.
G_X0, G_Y0, G_Z0 = 0, 1, 2
G_E1X, G_E1Y, G_E1Z = 3, 4, 5
G_E2X, G_E2Y, G_E2Z = 6, 7, 8
G_INVDET = 9
G_NX, G_NY, G_NZ = 10, 11, 12
N_GEOM = 13

#: Columns of ``tree_box``: the node's bounds (xmin, ymin, zmin, xmax, ymax, zmax).
N_BOX = 6


class TerrainModel(NamedTuple):
    """Rigid ground for the kernels. Shapes in parentheses; n* are counts."""

    kind: int                  # PLANE, PROFILE, GRID or MESH
    friction: float            # track-ground coefficient; NaN: use the vehicle's track friction
    road_input: int            # GEOMETRIC or DELAYED (a profile only)
    # plane: z = plane_z0 + plane_dzdx * x + plane_dzdy * y
    plane_z0: float
    plane_dzdx: float          # tan(slope)
    plane_dzdy: float          # tan(bank)
    # profile z(x), extruded across y; x non-decreasing, a repeated x is a vertical riser
    profile_x: np.ndarray      # (nprofile,) float64, m
    profile_z: np.ndarray      # (nprofile,) float64, m
    # grid: grid_z[j, i] is the height at (grid_x0 + i * grid_dx, grid_y0 + j * grid_dy)
    grid_x0: float
    grid_y0: float
    grid_dx: float
    grid_dy: float
    grid_z: np.ndarray         # (ny, nx) float64, m; rows along y, columns along x
    # mesh: ground faces only (upward normals), in box-tree leaf order
    mesh_vert: np.ndarray      # (nvert, 3) float64, m
    mesh_face: np.ndarray      # (nface, 3) int64, vertex indices, counter-clockwise seen from above
    mesh_geom: np.ndarray      # (nface, N_GEOM) float64, per-face data for the vertical ray test
    mesh_margin: float         # m; see terrain_height
    # box tree over the faces' extents, nodes in depth-first preorder (RobSim section 3.2)
    tree_box: np.ndarray       # (nnode, N_BOX) float64
    tree_skip: np.ndarray      # (nnode,) int64, first node after this node's subtree
    tree_first: np.ndarray     # (nnode,) int64, a leaf's first face
    tree_count: np.ndarray     # (nnode,) int64, a leaf's number of faces; 0 for inner nodes

    @property
    def kind_name(self) -> str:
        return KIND_NAMES[self.kind]


def _frozen(a, dtype, ndim: int) -> np.ndarray:
    out = np.ascontiguousarray(np.asarray(a, dtype=dtype))
    if out.ndim != ndim:
        raise ValueError(f"expected a {ndim}-D array, got shape {out.shape}")
    if out is a:
        out = out.copy()
    out.setflags(write=False)
    return out


_EMPTY_FIELDS = dict(
    plane_z0=0.0, plane_dzdx=0.0, plane_dzdy=0.0,
    profile_x=((0,), np.float64), profile_z=((0,), np.float64),
    grid_x0=0.0, grid_y0=0.0, grid_dx=1.0, grid_dy=1.0, grid_z=((0, 0), np.float64),
    mesh_vert=((0, 3), np.float64), mesh_face=((0, 3), np.int64),
    mesh_geom=((0, N_GEOM), np.float64), mesh_margin=MESH_MARGIN,
    tree_box=((0, N_BOX), np.float64), tree_skip=((0,), np.int64),
    tree_first=((0,), np.int64), tree_count=((0,), np.int64),
)


def make_model(kind: int, friction: float | None = None, road_input: int = GEOMETRIC, **fields) -> TerrainModel:
    """A TerrainModel of ``kind`` with ``fields`` given and every other field empty.

    Arrays are converted to the field's dtype, made contiguous and read-only, so every model has
    the same numba type and compiled kernels are shared.
    """
    if kind not in (PLANE, PROFILE, GRID, MESH):
        raise ValueError(f"unknown terrain kind {kind}")
    unknown = set(fields) - set(_EMPTY_FIELDS)
    if unknown:
        raise TypeError(f"unknown TerrainModel fields: {sorted(unknown)}")
    values = {}
    for name, default in _EMPTY_FIELDS.items():
        if isinstance(default, tuple):
            shape, dtype = default
            values[name] = _frozen(fields.get(name, np.zeros(shape, dtype)), dtype, len(shape))
        else:
            values[name] = float(fields.get(name, default))
    fr = math.nan if friction is None else float(friction)
    if road_input not in (GEOMETRIC, DELAYED) or (road_input == DELAYED and kind != PROFILE):
        raise ValueError(f"road input {road_input} on a {KIND_NAMES[kind]}: delayed is for a profile only")
    return TerrainModel(kind=int(kind), friction=fr, road_input=int(road_input), **values)
