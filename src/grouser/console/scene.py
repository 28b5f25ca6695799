"""What the console page draws, as plain JSON: the scene once (terrain mesh, hull box, wheels) and
each frame's poses (hull, wheel centres, shoes, the massless belt's outline per side).

The terrain mesh is built from the compiled ground model itself (terrain/model.py), one rule per
kind, so what the page shows is what the wheels meet:

- plane: one quad over the region, with the plane's slope and bank;
- profile (profiles, stairs, steps, bumps, ditches): the polyline extruded across the region, so
  a repeated x stays a vertical riser;
- grid (heightmaps, ISO 8608 roads): the grid itself, every ``stride``-th sample where it is large;
- mesh: its ground faces as they are.

Soil ruts: where the run has a soil grid (Result.soil, build/soil.py soil_map) its cells' rut depth
z_s becomes a per-vertex shade on a separate overlay of the grid's cells.

The belt's outline is the convex hull of the side's wheel circles in the hull's x-z plane (the
same rule as the GIF, analysis/animate.py), drawn at the side's mean y: a massless track has no
shoes to draw, and the outline is where its bottom run lies when it is taut.
"""
from __future__ import annotations

import math

import numpy as np

from ..analysis.animate import _convex_hull
from ..results.frames import to_body, to_world
from ..terrain.model import GRID, MESH, PLANE, PROFILE

MAX_GRID_VERTS = 250_000   # above this a grid is drawn at every stride-th sample
_CIRCLE = np.linspace(0.0, 2 * np.pi, 20, endpoint=False)


def _r(a, nd=4):
    return np.round(np.asarray(a, dtype=np.float64), nd).ravel().tolist()


def terrain_mesh(t, region) -> dict:
    """Triangles of the ground model ``t`` over ``region`` (x0, x1, y0, y1): {"vertices": flat
    [x, y, z, ...], "faces": flat [i, j, k, ...]}, counter-clockwise seen from above."""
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
        return {"vertices": _r(t.mesh_vert), "faces": np.asarray(t.mesh_face).ravel().tolist()}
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


def soil_overlay(soil) -> dict | None:
    """The soil grid's cells as a mesh at the rut depth, with the depth per vertex (m) to shade by."""
    if not soil:
        return None
    x, y, zs = np.asarray(soil["x"]), np.asarray(soil["y"]), np.asarray(soil["z_s"])
    mesh = _grid_mesh(x, y, -zs.T)
    mesh["depth"] = _r(zs.T, 4)
    return mesh


def scene(bodies: dict, terrain, region, soil=None, title: str = "") -> dict:
    """The scene message: ground, soil overlay, hull box and wheel sizes, sent once."""
    wheels = [{"name": n, "radius": float(b["radius"]), "width": float(b.get("width", 0.1)), "side": b["side"]}
              for n, b in bodies.items() if b.get("kind") == "wheel"]
    return {"type": "scene", "title": title, "terrain": terrain_mesh(terrain, region),
            "soil": soil_overlay(soil), "hull": {"box": [float(v) for v in bodies["chassis"]["box"]]},
            "wheels": wheels, "region": [float(v) for v in region]}


def belt_outline(hull_pose, wheel_poses, radii) -> list[float]:
    """One side's belt: convex hull of its wheel circles in the hull's x-z plane, in world
    coordinates, as a flat [x, y, z, ...] list (closed by the page)."""
    local = to_body(hull_pose[None, :], wheel_poses[None, :, :3])[0]
    y = float(local[:, 1].mean())
    rims = (local[:, None, [0, 2]] + radii[:, None, None] * np.stack([np.cos(_CIRCLE), np.sin(_CIRCLE)], -1))
    ring = _convex_hull(rims.reshape(-1, 2))
    pts = np.column_stack([ring[:, 0], np.full(len(ring), y), ring[:, 1]])
    return _r(to_world(hull_pose[None, :], pts)[0], 3)


class FrameEncoder:
    """Turns poses (body name -> [x, y, z, qw, qx, qy, qz]) into the page's frame message."""

    def __init__(self, bodies: dict, pose_names):
        names = list(pose_names)
        self.wheels = [n for n in names if bodies.get(n, {}).get("kind") == "wheel"]
        self.shoes = [n for n in names if ".shoe" in n]
        self.sides = {}
        if not self.shoes:
            for side in ("left", "right"):
                idx = [n for n in self.wheels if bodies[n]["side"] == side]
                if idx:
                    self.sides[side] = (idx, np.array([bodies[n]["radius"] for n in idx]))

    def frame(self, t: float, poses: dict, hud: dict) -> dict:
        hull = np.asarray(poses["chassis"], dtype=np.float64)
        msg = {"type": "frame", "t": round(float(t), 4), "hull": _r(hull, 4),
               "wheels": _r(np.array([poses[n][:3] for n in self.wheels]), 4), "hud": hud}
        if self.shoes:
            msg["shoes"] = _r(np.array([poses[n] for n in self.shoes]), 4)
        else:
            msg["belts"] = [belt_outline(hull, np.array([poses[n] for n in idx]), r)
                            for idx, r in self.sides.values()]
        return msg
