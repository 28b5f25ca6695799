"""What the console page draws, as plain JSON: the scene once (terrain mesh, hull box, wheels, the
soil grid's lattice) and each frame's poses (hull, wheel centres, shoes).

The terrain mesh is built from the compiled ground model itself (terrain/model.py), one rule per
kind, so what the page shows is what the wheels meet:

- plane: one quad over the region, with the plane's slope and bank;
- profile (profiles, stairs, steps, bumps, ditches): the polyline extruded across the region, so
  a repeated x stays a vertical riser;
- grid (heightmaps, ISO 8608 roads): the grid itself, every ``stride``-th sample where it is large;
- mesh: its ground faces, and a vertical wall under every open edge of them down to the mesh's
  lowest point. A mesh terrain holds ground faces only (a training scene's OBJ leaves its risers
  out, and terrain/mesh.py drops faces that do not face up): a jump between two ground faces is
  a vertical face to the contact (RobSim, section 3.2), so the page draws it as one, and stair
  risers and curb faces show.

Soil ruts (live): the scene names the soil grid's lattice over the drawn region (``ruts``); the
rut depth z_s of its cells goes to the page as the cells that changed (RutTracker), which shades
the ground by it.

The massless belt's outline is drawn by the page from the wheel centres it is sent (the convex
hull of the side's wheel circles in the hull's x-z plane, the GIF's rule, analysis/animate.py):
computing it here cost ~2.5 ms a side a frame, more than a 1 ms real-time frame holds.
"""
from __future__ import annotations

import math

import numpy as np

from ..terrain.model import GRID, MESH, PLANE, PROFILE

MAX_GRID_VERTS = 250_000   # above this a grid is drawn at every stride-th sample


def _r(a, nd=4):
    return np.round(np.asarray(a, dtype=np.float64), nd).ravel().tolist()


def terrain_mesh(t, region) -> dict:
    """Triangles of the ground model ``t`` over ``region`` (x0, x1, y0, y1): {"vertices": flat
    [x, y, z, ...], "faces": flat [i, j, k, ...]}, counter-clockwise seen from above; a mesh's
    also "ground", the number of its faces before the walls (mesh_with_walls)."""
    x0, x1, y0, y1 = region
    if t.kind == PLANE:
        xs, ys = np.array([x0, x1]), np.array([y0, y1])
        z = t.plane_z0 + t.plane_dzdx * xs[None, :] + t.plane_dzdy * ys[:, None]
        return _grid_mesh(xs, ys, z)
    if t.kind == PROFILE:
        px, pz = np.asarray(t.profile_x), np.asarray(t.profile_z)
        xs = np.concatenate([[min(x0, px[0] - 1.0)], px, [max(x1, px[-1] + 1.0)]])
        zs = np.concatenate([[pz[0]], pz, [pz[-1]]])
        return _grid_mesh(xs, np.array([y0, y1]), np.vstack([zs, zs]))
    if t.kind == GRID:
        g = np.asarray(t.grid_z)
        stride = max(1, math.ceil(math.sqrt(g.size / MAX_GRID_VERTS)))
        ny, nx = g.shape
        ix, iy = np.arange(0, nx, stride), np.arange(0, ny, stride)
        return _grid_mesh(t.grid_x0 + ix * t.grid_dx, t.grid_y0 + iy * t.grid_dy, g[np.ix_(iy, ix)])
    if t.kind == MESH:
        vert, face = mesh_with_walls(np.asarray(t.mesh_vert), np.asarray(t.mesh_face))
        # "ground": how many of the faces are the mesh's own; the rest are the walls.
        return {"vertices": _r(vert), "faces": face.ravel().tolist(), "ground": len(np.asarray(t.mesh_face))}
    raise ValueError(f"unknown terrain kind {t.kind}")


def _grid_mesh(xs, ys, z) -> dict:
    """Two triangles a cell of the grid z[j, i] at (xs[i], ys[j])."""
    nx, ny = len(xs), len(ys)
    X, Y = np.meshgrid(xs, ys)
    verts = np.stack([X, Y, z], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(nx - 1), np.arange(ny - 1))
    a = (j * nx + i).ravel()
    b, c, d = a + 1, a + nx + 1, a + nx
    faces = np.stack([a, b, c, a, c, d], -1).reshape(-1)
    return {"vertices": _r(verts), "faces": faces.tolist()}


def mesh_with_walls(vert: np.ndarray, face: np.ndarray, tol: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """Ground faces plus a vertical quad (two triangles) under every open edge, an edge of one
    face only once coincident corners are merged, down to the lowest vertex. Where two levels
    meet (a stair nose over the tread below) the upper wall is the riser; the lower edge's wall
    lies under its own ground, unseen."""
    key = np.round(vert / tol).astype(np.int64)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    vert = vert[first]
    face = inverse.reshape(-1)[face]
    edges = np.concatenate([face[:, [0, 1]], face[:, [1, 2]], face[:, [2, 0]]])
    undirected = np.sort(edges, axis=1)
    _, idx, counts = np.unique(undirected, axis=0, return_index=True, return_counts=True)
    open_edges = edges[idx[counts == 1]]
    base = float(vert[:, 2].min())
    open_edges = open_edges[(vert[open_edges, 2] > base + tol).any(axis=1)]
    if len(open_edges) == 0:
        return vert, face
    n = len(vert)
    a, b = open_edges[:, 0], open_edges[:, 1]
    feet = np.column_stack([vert[:, :2], np.full(n, base)])       # each vertex dropped to the base
    walls = np.concatenate([np.stack([a, b, b + n], 1), np.stack([a, b + n, a + n], 1)])
    out = np.concatenate([vert, feet])
    # A corner already at the base makes one of its edge's two triangles a sliver of no area.
    w = out[walls]
    walls = walls[np.linalg.norm(np.cross(w[:, 1] - w[:, 0], w[:, 2] - w[:, 0]), axis=1) > tol * tol]
    return out, np.concatenate([face, walls])


def rut_lattice(soil_grid, region) -> dict:
    """The soil grid's cells over ``region`` (x0, x1, y0, y1) as the page's rut texture: the
    global index of its first cell (i0, j0), its size (nx, ny), the cells' size and the world
    (x, y) of the first cell's low corner."""
    from ..model.soil import SOILGRID_DX, SOILGRID_DY, SOILGRID_X0, SOILGRID_Y0

    x0, x1, y0, y1 = region
    g = np.asarray(soil_grid, dtype=np.float64)
    dx, dy = float(g[SOILGRID_DX]), float(g[SOILGRID_DY])
    i0 = int(math.floor((x0 - g[SOILGRID_X0]) / dx))
    j0 = int(math.floor((y0 - g[SOILGRID_Y0]) / dy))
    nx = int(math.ceil((x1 - g[SOILGRID_X0]) / dx)) - i0
    ny = int(math.ceil((y1 - g[SOILGRID_Y0]) / dy)) - j0
    return {"i0": i0, "j0": j0, "nx": nx, "ny": ny, "dx": dx, "dy": dy,
            "x0": float(g[SOILGRID_X0] + i0 * dx), "y0": float(g[SOILGRID_Y0] + j0 * dy)}


RUT_UNIT = 1e-3        # m: the rut depth goes to the page in whole millimetres


class RutTracker:
    """What the page has been sent of the soil grid's rut depth, per cell of the lattice, and
    the cells that changed since (``changes``): a moving soil window (soil/grid.py) holds only
    the cells near the vehicle, the page keeps every cell it was ever sent."""

    def __init__(self, lattice: dict):
        self.lattice = lattice
        self.sent = np.zeros((lattice["nx"], lattice["ny"]), dtype=np.int32)

    def changes(self, depth, i_start: int, j_start: int) -> dict | None:
        """``depth`` (nx, ny) m, its cell [0, 0] at global index (i_start, j_start): the cells
        whose depth in mm differs from what was sent, as the page's ruts message (None: none)."""
        L = self.lattice
        a0, b0 = i_start - L["i0"], j_start - L["j0"]
        nx, ny = depth.shape
        ia, ib = max(0, a0), min(L["nx"], a0 + nx)
        ja, jb = max(0, b0), min(L["ny"], b0 + ny)
        if ia >= ib or ja >= jb:
            return None
        mm = np.rint(depth[ia - a0:ib - a0, ja - b0:jb - b0] / RUT_UNIT).astype(np.int32)
        old = self.sent[ia:ib, ja:jb]
        di, dj = np.nonzero(mm != old)
        if len(di) == 0:
            return None
        d = mm[di, dj]
        old[di, dj] = d
        return {"type": "ruts", "i": (di + ia).tolist(), "j": (dj + ja).tolist(), "mm": d.tolist()}

    def snapshot(self) -> dict | None:
        """Every cell sent so far that is not flat (for a page that connects later)."""
        i, j = np.nonzero(self.sent)
        if len(i) == 0:
            return None
        return {"type": "ruts", "i": i.tolist(), "j": j.tolist(), "mm": self.sent[i, j].tolist()}


def scene(bodies: dict, terrain, region, lattice=None, title: str = "") -> dict:
    """The scene message: ground, hull box and wheel sizes, the soil lattice; sent once."""
    wheels = [{"name": n, "radius": float(b["radius"]), "width": float(b.get("width", 0.1)), "side": b["side"]}
              for n, b in bodies.items() if b.get("kind") == "wheel"]
    return {"type": "scene", "title": title, "terrain": terrain_mesh(terrain, region),
            "ruts": lattice, "hull": {"box": [float(v) for v in bodies["chassis"]["box"]]},
            "wheels": wheels, "region": [float(v) for v in region]}


class FrameEncoder:
    """Turns poses (body name -> [x, y, z, qw, qx, qy, qz]) into the page's frame message."""

    def __init__(self, bodies: dict, pose_names):
        names = list(pose_names)
        self.wheels = [i for i, n in enumerate(names) if bodies.get(n, {}).get("kind") == "wheel"]
        self.shoes = [i for i, n in enumerate(names) if ".shoe" in n]
        self.hull = names.index("chassis")

    def frame(self, t: float, poses: np.ndarray, hud: dict) -> dict:
        """``poses`` (nbody, 7) in the order of ``pose_names``."""
        msg = {"type": "frame", "t": round(float(t), 4), "hull": _r(poses[self.hull], 4),
               "wheels": _r(poses[self.wheels, :3], 4), "hud": hud}
        if self.shoes:
            msg["shoes"] = _r(poses[self.shoes], 4)
        return msg
