"""Triangle-mesh ground: a box tree over the triangles and a vertical ray cast down through it.

RobSim ("Real-time model for simulation of tracked vehicles", section 3.2) finds the terrain
under a wheel through a hierarchy of axis-aligned boxes around the triangles, split until a leaf
holds only a few faces, so a query costs O(log n) box tests instead of a scan of every face.
Here the tree is binary, split at the median face centroid along the longer horizontal axis of
the node, and stored in depth-first preorder with a skip index per node (the first node after its
subtree). The traversal is then a single forward loop with no stack: enter a node whose box holds
the query, jump to its skip index otherwise. Nothing is allocated per query.

Only faces whose normal points up are ground; vertical walls are never hit by a vertical ray and
downward faces are ceilings (the underside of a bridge), which a vehicle cannot stand on.
Winding decides which way a face points: counter-clockwise seen from above is up.

The height at (x, y) with a hint z_hint is the highest ground face under (x, y) that lies at most
``margin`` above z_hint, so a vehicle under an overhang (z_hint near the floor) sees the floor and
one on the deck sees the deck. Where none qualifies the height is NO_GROUND.
"""
from __future__ import annotations

import numpy as np

from .._jit import njit
from ..errors import SpecError
from .model import (G_E1X, G_E1Y, G_E1Z, G_E2X, G_E2Y, G_E2Z, G_INVDET, G_NX, G_NZ, G_X0, G_Y0,
                    G_Z0, MESH, MESH_MARGIN, N_GEOM, NO_GROUND, make_model)

#: Faces a leaf may hold (RobSim: "a few"); 8 visited fewest cache lines on a 100k-face mesh.
LEAF_SIZE = 8

#: Barycentric slack so a ray through a shared edge hits one of its two faces, never neither.
EDGE_EPS = 1e-10

#: A face counts as ground when its unit normal has nz above this; walls and ceilings do not.
MIN_NZ = 1e-9

# Depth-first construction needs one pending entry per tree level; 64 levels cover 2**64 faces.
_BUILD_STACK = 128


def mesh_model(vertices, faces, friction=None, margin: float = MESH_MARGIN, auto_flip: bool = True,
               path: str = "terrain.file"):
    """A MESH TerrainModel from ``vertices`` (nvert, 3) m and ``faces`` (nface, 3) indices.

    ``auto_flip``: if the faces as a whole are wound clockwise seen from above (negative signed
    projected area), flip all of them; right for open terrain sheets, wrong for closed solids,
    whose signed projected area is zero (pass False after orienting them outward).
    Raises SpecError naming ``path`` if no face can carry a vehicle.
    """
    vert = np.ascontiguousarray(vertices, dtype=np.float64)
    face = np.ascontiguousarray(faces, dtype=np.int64)
    if vert.ndim != 2 or vert.shape[1] != 3:
        raise SpecError(path, f"vertices of shape {vert.shape}", "vertices of shape (nvert, 3)")
    if face.ndim != 2 or face.shape[1] != 3 or len(face) == 0:
        raise SpecError(path, f"faces of shape {face.shape}", "a mesh with at least one triangle")
    if face.min() < 0 or face.max() >= len(vert):
        raise SpecError(path, int(face.max()), f"face indices within the {len(vert)} vertices")
    if not np.isfinite(vert).all():
        raise SpecError(path, "non-finite vertex", "finite vertex coordinates")
    geom, det = face_geometry(vert, face)
    if auto_flip and det.sum() < 0:
        face = face[:, ::-1].copy()
        geom, det = face_geometry(vert, face)
    ground = geom[:, G_NZ] > MIN_NZ
    if not ground.any():
        raise SpecError(path, f"{len(face)} faces, none facing up",
                        "a mesh with upward faces (counter-clockwise seen from above)")
    face, geom = face[ground], geom[ground]
    corners = vert[face]                                   # (nface, 3 corners, 3)
    lo, hi = corners.min(axis=1), corners.max(axis=1)
    centre = corners[:, :, :2].mean(axis=1)
    order, box, skip, first, count = _build_tree(lo, hi, np.ascontiguousarray(centre), LEAF_SIZE)
    return make_model(MESH, friction, mesh_vert=vert, mesh_face=face[order], mesh_geom=geom[order],
                      mesh_margin=margin, tree_box=box, tree_skip=skip, tree_first=first,
                      tree_count=count)


def heightfield_mesh(x, y, z):
    """(vertices, faces) of a grid z (len(y), len(x)) at x (nx,), y (ny,): two counter-clockwise
    triangles per cell, for turning a heightmap into a mesh (tests, benchmarks, exports)."""
    x, y, z = np.asarray(x, float), np.asarray(y, float), np.asarray(z, float)
    xx, yy = np.meshgrid(x, y)
    idx = np.arange(z.size).reshape(z.shape)
    a, b = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel()
    c, d = idx[1:, 1:].ravel(), idx[1:, :-1].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    return np.stack([xx.ravel(), yy.ravel(), z.ravel()], 1), faces


def face_geometry(vert: np.ndarray, face: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-face rows of ``mesh_geom`` (see model.G_*) and det = (e1 x e2)_z, twice the signed
    area seen from above (positive: counter-clockwise, facing up)."""
    v0, v1, v2 = vert[face[:, 0]], vert[face[:, 1]], vert[face[:, 2]]
    e1, e2 = v1 - v0, v2 - v0
    n = np.cross(e1, e2)
    length = np.linalg.norm(n, axis=1)
    geom = np.empty((len(face), N_GEOM))
    geom[:, G_X0:G_Z0 + 1] = v0
    geom[:, G_E1X:G_E1Z + 1] = e1
    geom[:, G_E2X:G_E2Z + 1] = e2
    with np.errstate(divide="ignore", invalid="ignore"):
        geom[:, G_INVDET] = 1.0 / n[:, 2]
        geom[:, G_NX:G_NZ + 1] = n / length[:, None]
    # Degenerate faces (zero area) get a NaN normal; mark them not-ground.
    geom[~np.isfinite(geom[:, G_NZ]), G_NZ] = -1.0
    return geom, n[:, 2]


@njit(alloc=True)
def _build_tree(lo, hi, centre, leaf):
    """Median-split box tree in preorder: (face order, box, skip, first, count)."""
    nf = lo.shape[0]
    order = np.arange(nf)
    cap = 2 * nf
    box = np.empty((cap, 6))
    right = np.full(cap, -1, np.int64)
    first = np.zeros(cap, np.int64)
    count = np.zeros(cap, np.int64)
    st_s = np.empty(_BUILD_STACK, np.int64)
    st_e = np.empty(_BUILD_STACK, np.int64)
    st_parent = np.empty(_BUILD_STACK, np.int64)
    st_s[0], st_e[0], st_parent[0] = 0, nf, -1
    sp, nn = 1, 0
    while sp > 0:
        sp -= 1
        s, e, parent = st_s[sp], st_e[sp], st_parent[sp]
        node = nn
        nn += 1
        if parent >= 0:
            right[parent] = node
        for k in range(3):
            box[node, k] = np.inf
            box[node, k + 3] = -np.inf
        cxmin, cxmax, cymin, cymax = np.inf, -np.inf, np.inf, -np.inf
        for j in range(s, e):
            f = order[j]
            for k in range(3):
                box[node, k] = min(box[node, k], lo[f, k])
                box[node, k + 3] = max(box[node, k + 3], hi[f, k])
            cxmin, cxmax = min(cxmin, centre[f, 0]), max(cxmax, centre[f, 0])
            cymin, cymax = min(cymin, centre[f, 1]), max(cymax, centre[f, 1])
        if e - s <= leaf:
            first[node] = s
            count[node] = e - s
            continue
        axis = 0 if cxmax - cxmin >= cymax - cymin else 1
        seg = order[s:e].copy()
        # mergesort is stable: the same mesh always gives the same tree.
        perm = np.argsort(centre[seg, axis], kind="mergesort")
        order[s:e] = seg[perm]
        m = (s + e) // 2
        # Right child pushed first so the left one is built next: that is preorder.
        st_s[sp], st_e[sp], st_parent[sp] = m, e, node
        st_s[sp + 1], st_e[sp + 1], st_parent[sp + 1] = s, m, -1
        sp += 2
    skip = np.empty(nn, np.int64)
    for i in range(nn - 1, -1, -1):
        skip[i] = i + 1 if count[i] > 0 else skip[right[i]]
    return order, box[:nn].copy(), skip, first[:nn].copy(), count[:nn].copy()


@njit
def mesh_hit(box, skip, first, count, geom, x, y, zlim):
    """Highest ground face under (x, y) at or below ``zlim``: (z, face, nodes visited).

    Takes the model's tree_box, tree_skip, tree_first, tree_count and mesh_geom. z is NO_GROUND
    and face -1 where there is none. A node is skipped with its whole subtree when its box misses
    (x, y), lies wholly above zlim, or wholly below the best hit so far.
    """
    best = NO_GROUND
    hit = -1
    nodes = 0
    i = 0
    nn = box.shape[0]
    while i < nn:
        nodes += 1
        if (x < box[i, 0] or x > box[i, 3] or y < box[i, 1] or y > box[i, 4]
                or box[i, 2] > zlim or box[i, 5] <= best):
            i = skip[i]
            continue
        for f in range(first[i], first[i] + count[i]):
            dx = x - geom[f, G_X0]
            dy = y - geom[f, G_Y0]
            u = (dx * geom[f, G_E2Y] - dy * geom[f, G_E2X]) * geom[f, G_INVDET]
            v = (geom[f, G_E1X] * dy - geom[f, G_E1Y] * dx) * geom[f, G_INVDET]
            if u < -EDGE_EPS or v < -EDGE_EPS or u + v > 1.0 + EDGE_EPS:
                continue
            z = geom[f, G_Z0] + u * geom[f, G_E1Z] + v * geom[f, G_E2Z]
            if z <= zlim and z > best:
                best = z
                hit = f
        i += 1
    return best, hit, nodes
