"""A soil grid with memory (Madsen et al. 2010, section 5.2.1 and Fig. 13) and the force of soft
soil on a flat rectangular plate (eqs. 4.1, 4.4, 4.5).

Equally sized rectangular cells lie on a lattice anchored at the world point (SOILGRID_X0, SOILGRID_Y0); global
cell (i, j) spans x in [x0 + i dx, x0 + (i+1) dx), y likewise. Each cell remembers the deepest
sinkage it has reached, z_u (SOILCELL_ZU), and the depth of its surface below the undisturbed one, the
rut z_s (SOILCELL_ZS, the plastic part of z_u, repetitive.py); the cell's surface lies at z_ref - z_s.
Sinkage is measured down from the undisturbed surface, whose elevation z_ref the caller passes
(one value per plate: flat soil, or the rigid terrain's height under the plate's centre).

The window: the cells held are global (i0..i0+nx-1, j0..j0+ny-1), stored at row
(i mod nx) * ny + (j mod ny) of ``cells`` (a ring buffer). A fixed grid keeps i0 = j0 = 0 with
its lattice anchored at the extent's corner; a moving grid is re-centred on the vehicle
(``grid_follow``), whole cells at a time: moving copies nothing, and only the cells that enter
the window are reset, so they start virgin (cells that leave are forgotten). Outside the window
a plate sees virgin soil, which it never marks.

``plate_force`` integrates the pressure over a flat, horizontal plate of length L (along its
heading) and width W at elevation z_bottom: sinkage z = z_ref - z_bottom everywhere under it,
and in each cell the pressure of the virgin curve or of the unload-reload line from the cell's
z_u, with b = min(L, W). A partly covered cell counts with its exactly covered area (the
overlap of the cell with the rotated rectangle, and its first moments, by Green's theorem along
the plate's edges), so the plate's total area and centroid are exact for any heading and cell
size. A commit updates the cells whose centre lies under the plate (a cell's memory is the soil
at its centre; making it idempotent, so committing every step of a standing load changes
nothing after the first): z_u = max(z_u, z), z_s = max(z_s, plastic part of z_u). Cells should
be no larger than about half the plate's smaller dimension, or a plate may cover no centre.

Arrays (plain NumPy, part of the simulation state; kernels allocate nothing):
  grid (SOILGRID_NCOL,) float     SOILGRID_X0, SOILGRID_Y0 lattice anchor (m), SOILGRID_DX, SOILGRID_DY cell size (m)
  window (SOILWIN_NCOL,) int64 SOILWIN_NX, SOILWIN_NY cells held, SOILWIN_I0, SOILWIN_J0 global index of the first
  cells (nx*ny, SOILCELL_NCOL)    SOILCELL_ZU deepest sinkage reached (m), SOILCELL_ZS rut depth (m), SOILCELL_ZUN z_u^n
                          (kept so a kernel reads p_u = (k_c/b + k_phi) z_u^n without a power)
``params`` is the soil row of ``soil.params`` (SOIL_NCOL,).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .._jit import njit
from ..model.soil import SOIL_N, SOILGRID_X0, SOILGRID_Y0, SOILGRID_DX, SOILGRID_DY, SOILGRID_NCOL, SOILWIN_NX, SOILWIN_NY, SOILWIN_I0, SOILWIN_J0, SOILWIN_NCOL, SOILCELL_ZU, SOILCELL_ZS, SOILCELL_ZUN, SOILCELL_NCOL  # noqa: F401 (columns, used and re-exported)
from .repetitive import soil_plastic_sinkage, soil_pressure



# --- lookup ------------------------------------------------------------------------------------

@njit
def cell_of(grid, x, y):
    """Global lattice cell (i, j) holding the point (x, y), m."""
    return (int(math.floor((x - grid[SOILGRID_X0]) / grid[SOILGRID_DX])),
            int(math.floor((y - grid[SOILGRID_Y0]) / grid[SOILGRID_DY])))


@njit
def cell_slot(window, i, j):
    """Row of ``cells`` holding global cell (i, j), or -1 outside the window."""
    nx, ny = window[SOILWIN_NX], window[SOILWIN_NY]
    di, dj = i - window[SOILWIN_I0], j - window[SOILWIN_J0]
    if di < 0 or di >= nx or dj < 0 or dj >= ny:
        return -1
    return (i % nx) * ny + (j % ny)


@njit
def cell_index(grid, window, x, y):
    """Row of ``cells`` under the point (x, y) (m), or -1 outside the window; O(1)."""
    i, j = cell_of(grid, x, y)
    return cell_slot(window, i, j)


# --- moving the window -------------------------------------------------------------------------

@njit
def _reset(cells, k):
    cells[k, SOILCELL_ZU] = 0.0
    cells[k, SOILCELL_ZS] = 0.0
    cells[k, SOILCELL_ZUN] = 0.0


@njit
def grid_move(window, cells, i0, j0):
    """Move the window so that its first cell is global (i0, j0); cells entering it start
    virgin, cells staying keep their memory, nothing is copied."""
    nx, ny = window[SOILWIN_NX], window[SOILWIN_NY]
    oi, oj = window[SOILWIN_I0], window[SOILWIN_J0]
    di, dj = i0 - oi, j0 - oj
    if abs(di) >= nx or abs(dj) >= ny:
        for k in range(nx * ny):
            _reset(cells, k)
    else:
        # Entering columns (all their rows), then entering rows (all their columns).
        lo, hi = (oi + nx, i0 + nx) if di > 0 else (i0, oi)
        for i in range(lo, hi):
            for s in range(ny):
                _reset(cells, (i % nx) * ny + s)
        lo, hi = (oj + ny, j0 + ny) if dj > 0 else (j0, oj)
        for j in range(lo, hi):
            for r in range(nx):
                _reset(cells, r * ny + j % ny)
    window[SOILWIN_I0] = i0
    window[SOILWIN_J0] = j0


@njit
def grid_follow(grid, window, cells, x, y):
    """Centre the window on the point (x, y) (m), whole cells at a time (see ``grid_move``)."""
    i, j = cell_of(grid, x, y)
    grid_move(window, cells, i - window[SOILWIN_NX] // 2, j - window[SOILWIN_NY] // 2)


# --- exact overlap of a cell with the plate ----------------------------------------------------

@njit
def _edge_terms(xa, ya, ddx, ddy, t, y0, h):
    # (H_area, H_x, H_y) at parameter t of the edge: the y-integrals of 1, x and y over the
    # cell column below the point (Green's theorem, area = -closed integral of H dx).
    x = xa + t * ddx
    g = min(max(ya + t * ddy - y0, 0.0), h)
    return g, x * g, 0.5 * g * g + y0 * g


@njit
def _piece(xa, ya, ddx, ddy, t0, t1, y0, h):
    # Simpson's rule, exact: the terms are polynomials of degree <= 2 between breakpoints.
    w = t1 - t0
    if w <= 0.0:
        return 0.0, 0.0, 0.0
    a0, x0, y0_ = _edge_terms(xa, ya, ddx, ddy, t0, y0, h)
    am, xm, ym = _edge_terms(xa, ya, ddx, ddy, 0.5 * (t0 + t1), y0, h)
    a1, x1, y1 = _edge_terms(xa, ya, ddx, ddy, t1, y0, h)
    s = w / 6.0
    return s * (a0 + 4.0 * am + a1), s * (x0 + 4.0 * xm + x1), s * (y0_ + 4.0 * ym + y1)


@njit
def _edge(xa, ya, xb, yb, bx0, bx1, by0, by1):
    # One plate edge's share of (area, x moment, y moment) of the overlap with the cell
    # [bx0, bx1] x [by0, by1].
    ddx, ddy = xb - xa, yb - ya
    if ddx == 0.0:
        return 0.0, 0.0, 0.0
    lo, hi = (bx0 - xa) / ddx, (bx1 - xa) / ddx
    if lo > hi:
        lo, hi = hi, lo
    lo, hi = max(lo, 0.0), min(hi, 1.0)
    if hi <= lo:
        return 0.0, 0.0, 0.0
    h = by1 - by0
    # Wholly below the cell: nothing; wholly above: the full column height h, linear in t.
    if ya <= by0 and yb <= by0:
        return 0.0, 0.0, 0.0
    if ya >= by1 and yb >= by1:
        w = -ddx * (hi - lo)
        xm = xa + 0.5 * (lo + hi) * ddx
        return w * h, w * h * xm, w * (0.5 * h * h + by0 * h)
    # Kinks where the edge crosses the cell's bottom and top.
    t1, t2 = lo, lo
    if ddy != 0.0:
        t1, t2 = (by0 - ya) / ddy, (by1 - ya) / ddy
        if t1 > t2:
            t1, t2 = t2, t1
        t1, t2 = min(max(t1, lo), hi), min(max(t2, lo), hi)
    a1, m1, n1 = _piece(xa, ya, ddx, ddy, lo, t1, by0, h)
    a2, m2, n2 = _piece(xa, ya, ddx, ddy, t1, t2, by0, h)
    a3, m3, n3 = _piece(xa, ya, ddx, ddy, t2, hi, by0, h)
    return -ddx * (a1 + a2 + a3), -ddx * (m1 + m2 + m3), -ddx * (n1 + n2 + n3)


@njit
def cell_overlap(qx, qy, bx0, bx1, by0, by1):
    """(area m^2, int x dA, int y dA) of the overlap of the convex quadrilateral with corners
    (qx[k], qy[k]) (4-tuples, counter-clockwise) and the box [bx0, bx1] x [by0, by1]."""
    a = mx = my = 0.0
    for k in range(4):
        m = (k + 1) % 4
        da, dmx, dmy = _edge(qx[k], qy[k], qx[m], qy[m], bx0, bx1, by0, by1)
        a += da
        mx += dmx
        my += dmy
    return a, mx, my


# --- the plate ---------------------------------------------------------------------------------

@njit
def plate_force(params, grid, window, cells, cx, cy, ux, uy, length, width, z_ref, z_bottom, commit):
    """Soil force on a flat horizontal plate; optionally marks the soil under it.

    params (SOIL_NCOL,) soil row; grid, window, cells the soil grid (module docstring);
    (cx, cy) the plate's centre (m); (ux, uy) its heading, a unit vector; ``length`` (m) along
    it, ``width`` (m) across; z_ref the undisturbed surface's elevation (m); z_bottom the
    plate's bottom elevation (m); ``commit``: update the memory of the cells under it.

    Returns (force N, offset m, area m^2, sinkage m): the total normal force; the force-weighted
    centroid's offset from the centre along the heading (+ forward; 0 without force); the area
    in contact (p > 0); and the mean depth of the plate below the surface it met (z - z_s of
    each cell, virgin: z) over that area.
    """
    return plate_force_b(params, grid, window, cells, cx, cy, ux, uy, length, width,
                         min(length, width), z_ref, z_bottom, commit)


@njit
def plate_force_b(params, grid, window, cells, cx, cy, ux, uy, length, width, b, z_ref, z_bottom,
                  commit):
    """``plate_force`` with Bekker's b (m) given: a plate that is one piece of a larger contact
    patch (a track shoe, whose patch is the track) takes the patch's smaller dimension."""
    hl, hw = 0.5 * length, 0.5 * width
    z = z_ref - z_bottom
    vx, vy = -uy, ux
    # Corners relative to the centre, counter-clockwise: front right, front left, rear left,
    # rear right.
    ax, ay, bx, by = hl * ux, hl * uy, hw * vx, hw * vy
    qx = (ax - bx, ax + bx, -ax + bx, -ax - bx)
    qy = (ay - by, ay + by, -ay + by, -ay - by)
    ex, ey = hl * abs(ux) + hw * abs(uy), hl * abs(uy) + hw * abs(ux)
    gx0, gy0, dx, dy = grid[SOILGRID_X0], grid[SOILGRID_Y0], grid[SOILGRID_DX], grid[SOILGRID_DY]
    nx, ny, i0, j0 = window[SOILWIN_NX], window[SOILWIN_NY], window[SOILWIN_I0], window[SOILWIN_J0]
    ia = max(int(math.floor((cx - ex - gx0) / dx)), i0)
    ib = min(int(math.floor((cx + ex - gx0) / dx)), i0 + nx - 1)
    ja = max(int(math.floor((cy - ey - gy0) / dy)), j0)
    jb = min(int(math.floor((cy + ey - gy0) / dy)), j0 + ny - 1)
    # Half extents of a cell along and across the plate.
    es = 0.5 * (dx * abs(ux) + dy * abs(uy))
    et = 0.5 * (dx * abs(uy) + dy * abs(ux))
    p_virgin = soil_pressure(params, b, 0.0, z)
    force = moment = contact = sink = 0.0
    area_in = along_in = 0.0          # geometric area and first moment inside the window
    for i in range(ia, ib + 1):
        bx0 = gx0 + i * dx - cx
        row = (i % nx) * ny
        for j in range(ja, jb + 1):
            by0 = gy0 + j * dy - cy
            # The cell's centre in the plate's frame (s along, t across).
            mx, my = bx0 + 0.5 * dx, by0 + 0.5 * dy
            s, t = mx * ux + my * uy, mx * vx + my * vy
            if abs(s) >= hl + es or abs(t) >= hw + et:
                continue
            if abs(s) <= hl - es and abs(t) <= hw - et:
                a = dx * dy
                m_along = a * s
            else:
                a, amx, amy = cell_overlap(qx, qy, bx0, bx0 + dx, by0, by0 + dy)
                if a <= 0.0:
                    continue
                m_along = amx * ux + amy * uy
            k = row + j % ny
            z_u = cells[k, SOILCELL_ZU]
            p = p_virgin if z >= z_u else soil_pressure(params, b, z_u, z)
            area_in += a
            along_in += m_along
            if p > 0.0:
                force += p * a
                moment += p * m_along
                contact += a
                sink += a * max(z - cells[k, SOILCELL_ZS], 0.0)
            if commit and z > z_u and abs(s) <= hl and abs(t) <= hw:
                cells[k, SOILCELL_ZU] = z
                cells[k, SOILCELL_ZS] = max(cells[k, SOILCELL_ZS], soil_plastic_sinkage(params, b, z))
                cells[k, SOILCELL_ZUN] = z ** params[SOIL_N]
    # The part outside the window stands on virgin soil; its moment is what the inside lacks.
    a_out = length * width - area_in
    if a_out > 1e-12 * length * width and p_virgin > 0.0:
        force += p_virgin * a_out
        moment -= p_virgin * along_in
        contact += a_out
        sink += a_out * z
    offset = moment / force if force > 0.0 else 0.0
    mean = sink / contact if contact > 0.0 else 0.0
    return force, offset, contact, mean


# --- entry points for Python (kernels without reference counting are called from kernels) -----

@njit(alloc=True)
def plate_force_entry(params, grid, window, cells, cx, cy, ux, uy, length, width, z_ref, z_bottom,
                      commit):
    """``plate_force`` for callers in Python."""
    return plate_force(params, grid, window, cells, cx, cy, ux, uy, length, width, z_ref,
                       z_bottom, commit)


@njit(alloc=True)
def cell_indices_entry(grid, window, x, y, out):
    """out[k] = cell_index(grid, window, x[k], y[k]) for arrays x, y, out (int64)."""
    for k in range(x.shape[0]):
        out[k] = cell_index(grid, window, x[k], y[k])


@njit(alloc=True)
def grid_move_entry(window, cells, i0, j0):
    """``grid_move`` for callers in Python."""
    grid_move(window, cells, i0, j0)


@njit(alloc=True)
def grid_follow_entry(grid, window, cells, x, y):
    """``grid_follow`` for callers in Python."""
    grid_follow(grid, window, cells, x, y)


# --- building and reading from Python ----------------------------------------------------------

class SoilGrid(NamedTuple):
    """The three arrays of a soil grid, with Python conveniences (kernels take the arrays)."""

    grid: np.ndarray      # (SOILGRID_NCOL,) float
    window: np.ndarray    # (SOILWIN_NCOL,) int64
    cells: np.ndarray     # (nx * ny, SOILCELL_NCOL) float

    @property
    def shape(self) -> tuple[int, int]:
        return int(self.window[SOILWIN_NX]), int(self.window[SOILWIN_NY])

    def index(self, x, y) -> np.ndarray:
        """Rows of ``cells`` under the points (x, y) (broadcast), -1 outside the window."""
        x, y = np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float))
        out = np.empty(x.size, np.int64)
        cell_indices_entry(self.grid, self.window, np.ascontiguousarray(x.ravel()),
                           np.ascontiguousarray(y.ravel()), out)
        return out.reshape(x.shape)

    def plate_force(self, params, centre, heading, length, width, z_ref, z_bottom, commit=False):
        """``plate_force`` with centre (x, y) and heading (ux, uy) (normalized here)."""
        ux, uy = heading
        norm = math.hypot(ux, uy)
        return plate_force_entry(params, self.grid, self.window, self.cells, float(centre[0]),
                                 float(centre[1]), ux / norm, uy / norm, float(length),
                                 float(width), float(z_ref), float(z_bottom), bool(commit))

    def follow(self, x, y) -> None:
        grid_follow_entry(self.grid, self.window, self.cells, float(x), float(y))

    def move(self, i0, j0) -> None:
        grid_move_entry(self.window, self.cells, int(i0), int(j0))

    def _field(self, column) -> np.ndarray:
        # (nx, ny) in window order: [a, b] is global cell (i0 + a, j0 + b).
        nx, ny = self.shape
        i = (self.window[SOILWIN_I0] + np.arange(nx)) % nx
        j = (self.window[SOILWIN_J0] + np.arange(ny)) % ny
        return self.cells[:, column].reshape(nx, ny)[np.ix_(i, j)]

    def memory(self) -> np.ndarray:
        """Deepest sinkage z_u (m) of each cell, (nx, ny), window order."""
        return self._field(SOILCELL_ZU)

    def surface(self, z_ref=0.0) -> np.ndarray:
        """Elevation (m) of each cell's current surface, (nx, ny), window order."""
        return z_ref - self._field(SOILCELL_ZS)

    def cell_centres(self) -> tuple[np.ndarray, np.ndarray]:
        """World (x, y) of the cell centres along x (nx,) and y (ny,), window order."""
        nx, ny = self.shape
        g = self.grid
        x = g[SOILGRID_X0] + (self.window[SOILWIN_I0] + np.arange(nx) + 0.5) * g[SOILGRID_DX]
        y = g[SOILGRID_Y0] + (self.window[SOILWIN_J0] + np.arange(ny) + 0.5) * g[SOILGRID_DY]
        return x, y


def _cell_size(cell) -> tuple[float, float]:
    dx, dy = (cell, cell) if np.isscalar(cell) else cell
    if not (dx > 0 and dy > 0):
        raise ValueError(f"cell size must be > 0, got {cell!r}")
    return float(dx), float(dy)


def _make(x0, y0, dx, dy, nx, ny, i0, j0) -> SoilGrid:
    grid = np.array([x0, y0, dx, dy], float)
    window = np.array([nx, ny, i0, j0], np.int64)
    return SoilGrid(grid, window, np.zeros((nx * ny, SOILCELL_NCOL)))


def fixed_grid(x_range, y_range, cell) -> SoilGrid:
    """A grid over a fixed extent x_range = (x_min, x_max), y_range (m), cells of size
    ``cell`` (m, or (dx, dy)); the extent is rounded up to whole cells."""
    dx, dy = _cell_size(cell)
    nx = max(1, math.ceil((x_range[1] - x_range[0]) / dx - 1e-9))
    ny = max(1, math.ceil((y_range[1] - y_range[0]) / dy - 1e-9))
    return _make(x_range[0], y_range[0], dx, dy, nx, ny, 0, 0)


def moving_grid(size, cell, centre=(0.0, 0.0)) -> SoilGrid:
    """A window of ``size`` = (Lx, Ly) (m, rounded up to whole cells) on a lattice anchored at
    the world origin, centred on ``centre``; move it with ``follow`` or ``grid_follow``."""
    dx, dy = _cell_size(cell)
    nx = max(1, math.ceil(size[0] / dx - 1e-9))
    ny = max(1, math.ceil(size[1] / dy - 1e-9))
    g = _make(0.0, 0.0, dx, dy, nx, ny, 0, 0)
    i, j = math.floor(centre[0] / dx), math.floor(centre[1] / dy)
    g.window[SOILWIN_I0], g.window[SOILWIN_J0] = i - nx // 2, j - ny // 2
    return g
