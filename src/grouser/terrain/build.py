"""Terrain spec -> TerrainModel: read profile CSVs, heightmap PNGs and OBJ/STL meshes, run the
generators, and check what was read, raising SpecError with the field's path.

Conventions:
- Profile CSV: two columns x, z (m), comma- or whitespace-separated; an optional header line;
  ``#`` starts a comment. x must not decrease; a repeated x is a vertical riser.
- Heightmap image (Madsen et al. 2010, section 4.3.1.3): black is height_range[0], white
  height_range[1], linear between; 8- or 16-bit grayscale, colour images are converted to
  luminance. The image is a map seen from above with +x to the right and +y up the page: pixel
  column 0 is x = origin[0], the *bottom* image row is y = origin[1] and image row 0 is the far
  +y edge. Samples sit at the pixel centres and span ``size`` exactly (spacing size / (n - 1)).
- Inline heightmap ``heights``: rows along y, heights[0] at y = origin[1] (not flipped), in m;
  height_range does not apply.
- Mesh: vertices * scale + offset. A closed solid is oriented outward; an open sheet wound
  clockwise seen from above as a whole is flipped (mesh.py: only upward faces are ground).
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from ..errors import SpecError
from ..spec import terrain as ts
from ..spec.budget import MAX_PIXELS
from . import generators as gen
from .mesh import mesh_model
from .model import DELAYED, GRID, PLANE, PROFILE, TerrainModel, make_model


#: Largest terrain file read, bytes (profile CSVs, meshes): a 1e6-row profile is ~20 MB.
MAX_TERRAIN_FILE = 256 * 2 ** 20
#: Most triangles of a terrain mesh: a 1 km x 1 km map at 0.5 m is 8e6.
MAX_FACES = 10_000_000


def build_terrain(spec, path: str = "terrain") -> TerrainModel:
    """The TerrainModel of a terrain spec (any of spec.terrain's types); ``path`` prefixes the
    field names in errors."""
    builder = _BUILDERS.get(type(spec))
    if builder is None:
        raise SpecError(path, type(spec).__name__, "a terrain spec: " + ", ".join(
            c.__name__ for c in _BUILDERS))
    model = builder(spec, path)
    if spec.road_input == "delayed":
        if model.kind != PROFILE:
            raise SpecError(f"{path}.road_input", spec.road_input, "a profile terrain (type: profile, stairs, step, "
                            "bump, ditch, or iso8608 with lateral: extruded)")
        model = model._replace(road_input=DELAYED)
    return model


def profile_model(x, z, friction=None, path: str = "terrain.points") -> TerrainModel:
    """A PROFILE model from points (x, z) m; x must not decrease."""
    x = np.asarray(x, dtype=float)
    z = np.asarray(z, dtype=float)
    if x.ndim != 1 or x.shape != z.shape or x.size < 2:
        raise SpecError(path, f"{x.size} points", "at least two (x, z) points")
    if not (np.isfinite(x).all() and np.isfinite(z).all()):
        raise SpecError(path, "non-finite value", "finite x and z")
    if not (np.abs(x).max() <= ts.MAX_WORLD and np.abs(z).max() <= ts.MAX_HEIGHT):
        raise SpecError(path, f"x up to {np.abs(x).max():.3g} m, z up to {np.abs(z).max():.3g} m",
                        f"|x| <= {ts.MAX_WORLD:g} m and |z| <= {ts.MAX_HEIGHT:g} m")
    bad = np.flatnonzero(np.diff(x) < 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise SpecError(f"{path}[{i}]", float(x[i]), f"x must not decrease (previous x is {x[i - 1]})")
    return make_model(PROFILE, friction, profile_x=x, profile_z=z)


def grid_model(heights, x0, y0, dx, dy, friction=None, path: str = "terrain.heights") -> TerrainModel:
    """A GRID model: heights (ny, nx) m, rows along y, sample (0, 0) at (x0, y0), spacing dx, dy."""
    z = _checked_grid(heights, path)
    return make_model(GRID, friction, grid_x0=x0, grid_y0=y0, grid_dx=dx, grid_dy=dy, grid_z=z)


def _checked_grid(heights, path: str) -> np.ndarray:
    z = np.asarray(heights, dtype=float)
    if z.ndim != 2 or min(z.shape) < 2:
        raise SpecError(path, f"shape {z.shape}", "a grid of at least 2 x 2 heights")
    if not np.isfinite(z).all():
        raise SpecError(path, "non-finite height", "finite heights")
    if not np.abs(z).max() <= ts.MAX_HEIGHT:
        raise SpecError(path, f"heights up to {np.abs(z).max():.3g} m", f"|z| <= {ts.MAX_HEIGHT:g} m")
    return z


def read_profile_csv(file: str, path: str = "terrain.file"):
    """(x, z) arrays from a profile CSV (see the module docstring)."""
    text = _read_text(file, path)
    rows = []
    for lineno, line in enumerate(text.splitlines(), 1):
        fields = [f for f in re.split(r"[,;\s]+", line.split("#", 1)[0].strip()) if f]
        if not fields:
            continue
        try:
            values = [float(f) for f in fields]
        except ValueError:
            if not rows:
                continue  # the header
            raise SpecError(path, f"{file}, line {lineno}: {line.strip()!r}",
                            "two numbers x, z (m) per line") from None
        if len(values) != 2:
            raise SpecError(path, f"{file}, line {lineno}: {line.strip()!r}",
                            "two columns x, z (m)")
        rows.append(values)
    if len(rows) < 2:
        raise SpecError(path, file, "a CSV of at least two (x, z) rows")
    a = np.array(rows)
    return a[:, 0], a[:, 1]


def read_heightmap_png(file: str, path: str = "terrain.file") -> np.ndarray:
    """Gray levels of an image in [0, 1], shape (ny, nx), flipped so row 0 is the image bottom."""
    from PIL import Image, UnidentifiedImageError

    p = _existing(file, path)
    try:
        with Image.open(p) as img:
            # The header gives the size: refuse before decoding (a 30000 x 30000 PNG of a few kB
            # decodes to 900 MB; Pillow's own bomb check stops only at twice its default limit).
            w, h = img.size
            if w * h > MAX_PIXELS:
                raise SpecError(path, f"{file}: {w} x {h} pixels",
                                f"a heightmap of at most {MAX_PIXELS} pixels (grouser.spec.budget.MAX_PIXELS); "
                                f"downsample the image")
            img.load()
            if img.mode in ("I;16", "I;16B", "I;16L", "I"):
                white = 65535.0     # 16-bit grayscale PNGs open as I;16 or I
                gray = np.asarray(img, dtype=float)
            elif img.mode == "F":
                raise SpecError(path, file, "an 8- or 16-bit grayscale image, not floating point")
            else:
                white = 255.0
                gray = np.asarray(img.convert("L"), dtype=float)
    except SpecError:
        raise
    except Image.DecompressionBombError as exc:   # Pillow's own check, at open, past 2x its limit
        raise SpecError(path, file, f"a heightmap of at most {MAX_PIXELS} pixels "
                                    f"(grouser.spec.budget.MAX_PIXELS): {exc}") from None
    except (UnidentifiedImageError, OSError, SyntaxError, ValueError, EOFError, MemoryError) as exc:
        # Pillow raises SyntaxError and ValueError for some damaged files, not only OSError.
        raise SpecError(path, file, f"a readable PNG image ({type(exc).__name__}: {exc})") from None
    return np.clip(gray / white, 0.0, 1.0)[::-1]


def _existing(file: str, path: str) -> Path:
    p = Path(file)
    if not p.is_file():
        raise SpecError(path, file, "an existing file (relative paths are relative to the scenario)")
    return p


def _read_text(file: str, path: str) -> str:
    from ..spec.io import read_text

    return read_text(_existing(file, path), path, MAX_TERRAIN_FILE)


def _checked_size(file: str, path: str) -> Path:
    p = _existing(file, path)
    size = p.stat().st_size
    if size > MAX_TERRAIN_FILE:
        raise SpecError(path, f"{file}: {size} bytes", f"a terrain file of at most {MAX_TERRAIN_FILE} bytes")
    return p


def _plane(s: ts.Plane, path: str) -> TerrainModel:
    for name in ("slope", "bank"):
        if not abs(getattr(s, name)) < math.pi / 2:
            raise SpecError(f"{path}.{name}", getattr(s, name), "an angle between -90 and 90 deg")
    return make_model(PLANE, s.friction, plane_z0=s.height, plane_dzdx=math.tan(s.slope),
                      plane_dzdy=math.tan(s.bank))


def _profile(s: ts.Profile, path: str) -> TerrainModel:
    if s.file is not None:
        x, z = read_profile_csv(s.file, f"{path}.file")
        return profile_model(x, z, s.friction, f"{path}.file")
    pts = np.asarray(s.points, dtype=float)
    return profile_model(pts[:, 0], pts[:, 1], s.friction, f"{path}.points")


def _heightmap(s: ts.Heightmap, path: str) -> TerrainModel:
    if s.file is not None:
        where = f"{path}.file"
        lo, hi = s.height_range
        z = lo + (hi - lo) * read_heightmap_png(s.file, where)
    else:
        where = f"{path}.heights"
        try:
            z = np.array(s.heights, dtype=float)
        except ValueError:
            raise SpecError(where, "rows of different lengths", "rows of equal length") from None
    z = _checked_grid(z, where)
    ny, nx = z.shape
    return grid_model(z, s.origin[0], s.origin[1], s.size[0] / (nx - 1), s.size[1] / (ny - 1),
                      s.friction, where)


def _mesh(s: ts.Mesh, path: str) -> TerrainModel:
    import trimesh

    where = f"{path}.file"
    p = _checked_size(s.file, where)
    if p.suffix.lower() not in (".obj", ".stl"):
        raise SpecError(where, s.file, "an OBJ or STL mesh (.obj, .stl)")
    try:
        m = trimesh.load(str(p), force="mesh")
        faces = np.asarray(getattr(m, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    except Exception as exc:  # trimesh raises many types for unreadable files
        raise SpecError(where, s.file, f"a readable OBJ or STL mesh ({type(exc).__name__}: {exc})") from None
    if len(faces) == 0:
        raise SpecError(where, s.file, "a mesh with at least one triangle")
    if len(faces) > MAX_FACES:
        raise SpecError(where, f"{s.file}: {len(faces)} triangles", f"a mesh of at most {MAX_FACES} triangles")
    if not np.isfinite(np.asarray(m.vertices, dtype=float)).all():
        raise SpecError(where, s.file, "finite vertex coordinates")
    closed = bool(m.is_watertight)
    if closed:
        m.fix_normals()  # outward, so ceilings face down
    vertices = np.asarray(m.vertices, dtype=float) * s.scale + np.asarray(s.offset)
    if not np.abs(vertices).max() <= ts.MAX_WORLD:
        raise SpecError(where, f"vertices up to {np.abs(vertices).max():.3g} m",
                        f"|coordinates| <= {ts.MAX_WORLD:g} m after scale and offset")
    return mesh_model(vertices, np.asarray(m.faces), s.friction, s.margin, auto_flip=not closed,
                      path=where)


def _stairs(s: ts.Stairs, path: str) -> TerrainModel:
    return profile_model(*gen.stairs(s.start, s.rise, s.run, s.steps, s.landing), s.friction, path)


def _step(s: ts.Step, path: str) -> TerrainModel:
    return profile_model(*gen.step(s.start, s.height), s.friction, path)


def _bump(s: ts.Bump, path: str) -> TerrainModel:
    return profile_model(*gen.bump(s.start, s.height, s.length), s.friction, path)


def _ditch(s: ts.Ditch, path: str) -> TerrainModel:
    if not 0.0 < s.wall_slope <= math.pi / 2:
        raise SpecError(f"{path}.wall_slope", s.wall_slope, "an angle in (0, 90] deg")
    try:
        x, z = gen.ditch(s.start, s.depth, s.width, s.wall_slope)
    except ValueError as exc:
        raise SpecError(f"{path}.width", s.width, f"{exc}: widen it, or steepen wall_slope") from None
    return profile_model(x, z, s.friction, path)


def _iso8608(s: ts.ISO8608, path: str) -> TerrainModel:
    if s.resolution > s.length / 4:
        raise SpecError(f"{path}.resolution", s.resolution, f"at most length / 4 = {s.length / 4} m")
    if s.lateral == "extruded":
        x, z = gen.iso8608_paths(s.road_class, s.length, s.resolution, s.seed)
        return profile_model(s.start + x, z[0], s.friction, path)
    x, y, z = gen.iso8608_grid(s.road_class, s.length, s.width, s.resolution, s.seed, s.gauge)
    return grid_model(z, s.start, y[0], x[1] - x[0], y[1] - y[0], s.friction, path)


_BUILDERS = {ts.Plane: _plane, ts.Profile: _profile, ts.Heightmap: _heightmap, ts.Mesh: _mesh,
             ts.Stairs: _stairs, ts.Step: _step, ts.Bump: _bump, ts.Ditch: _ditch,
             ts.ISO8608: _iso8608}
