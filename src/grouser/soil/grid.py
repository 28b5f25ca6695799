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
z_u, with b = min(L, W). A partly covered cell counts with its exactly covered area and first
moment, so the plate's total area and centroid are exact for any heading and cell size: a cell
cut by one edge only (most of them: a shoe's plate on cells of a third of its pitch covers ~32
cells, ~20 of them cut, ~4 near a corner) in closed form, from the spread of the cell's area
across that edge (a trapezoid: the convolution of its two sides' projections); a cell near a
corner as the cell less its parts beyond either edge plus its part beyond both (the cell's
corners clipped to the plate corner's outer quadrant, Green's theorem); and any other cell (a
plate narrower than a cell) by Green's theorem along the plate's edges. The plate being
flat, its sinkage and virgin pressure are one power per plate; a cell on the unload-reload line
reads p_u from its stored z_u^n, so pressing costs no power per cell.

A commit updates the cells whose centre lies under the plate (a cell's memory is the soil at
its centre; making it idempotent, so committing every step of a standing load changes nothing
after the first): z_u = max(z_u, z), z_s = max(z_s, plastic part of z_u). Cells should
be no larger than about half the plate's smaller dimension, or a plate may cover no centre.

Arrays (plain NumPy, part of the simulation state; kernels allocate nothing):
  grid (SOILGRID_NCOL,) float     SOILGRID_X0, SOILGRID_Y0 lattice anchor (m), SOILGRID_DX, SOILGRID_DY cell size (m)
  window (SOILWIN_NCOL,) int64 SOILWIN_NX, SOILWIN_NY cells held, SOILWIN_I0, SOILWIN_J0 global index of the first
  cells (nx*ny, SOILCELL_NCOL)    SOILCELL_ZU deepest sinkage reached (m), SOILCELL_ZS rut depth (m), SOILCELL_ZUN z_u^n
                          (kept so a kernel reads p_u = (k_c/b + k_phi) z_u^n without a power;
                          whatever writes z_u writes it too)
``params`` is the soil row of ``soil.params`` (SOIL_NCOL,).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from .._jit import njit
from .repetitive import rut_depth, unload_pressure
from ..model.soil import SOIL_AU, SOIL_K0, SOIL_KC, SOIL_KPHI, SOIL_N, SOILGRID_X0, SOILGRID_Y0, SOILGRID_DX, SOILGRID_DY, SOILGRID_NCOL, SOILWIN_NX, SOILWIN_NY, SOILWIN_I0, SOILWIN_J0, SOILWIN_NCOL, SOILCELL_ZU, SOILCELL_ZS, SOILCELL_ZUN, SOILCELL_NCOL  # noqa: F401 (columns, used and re-exported)


#: A cell's share of its area under a plate's edge below this is the round-off of a cell that
#: only touches the edge (its centre computed half a cell plus a few ulps away): none.
SLIVER = 1e-14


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
# Green's theorem: the overlap's area and first moments are -closed integrals of H dx along the
# plate's edges, H(x, y) the integral of (1, x, y) over the cell's column below the point (from
# the cell's bottom y0 up to min(y, y1)); only the edges' parts inside the cell's column
# [x0, x1] count, the column's sides having dx = 0. An edge is clipped to the column
# (``_edge_in_column``), and H integrated along the clipped part (``_edge_in_cell``) in closed
# form: along a straight edge H is piecewise linear (quadratic in its moments), with kinks where
# the edge crosses y0 and y1.

@njit(inline="always")
def _edge_in_column(xa, ya, xb, yb, bx0, bx1):
    # The part of the edge a->b inside the column [bx0, bx1]: (weight, x0, y0, x1, y1), where
    # weight = -(its run in x), so that a cell's share is weight times H's mean along the part;
    # weight 0 where there is none (outside the column, or a vertical edge).
    ddx, ddy = xb - xa, yb - ya
    if ddx == 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0
    lo, hi = (bx0 - xa) / ddx, (bx1 - xa) / ddx
    if lo > hi:
        lo, hi = hi, lo
    lo, hi = max(lo, 0.0), min(hi, 1.0)
    if hi <= lo:
        return 0.0, 0.0, 0.0, 0.0, 0.0
    return -ddx * (hi - lo), xa + lo * ddx, ya + lo * ddy, xa + hi * ddx, ya + hi * ddy


@njit(inline="always")
def _linear_terms(w, ga, gb, xa, xb, y0):
    # (H_area, H_x, H_y) integrated over a stretch of length w (in the part's parameter) along
    # which the column height g goes linearly from ga to gb and x from xa to xb.
    return (0.5 * w * (ga + gb), w * (xa * (2.0 * ga + gb) + xb * (ga + 2.0 * gb)) / 6.0,
            w * ((ga * ga + ga * gb + gb * gb) / 6.0 + 0.5 * y0 * (ga + gb)))


@njit(inline="always")
def _edge_in_cell(wt, x0, y0, x1, y1, by0, by1):
    # One clipped edge's share (``_edge_in_column``) of (area, x moment, y moment) of the
    # overlap with the cell [by0, by1] of its column.
    if wt == 0.0:
        return 0.0, 0.0, 0.0
    h = by1 - by0
    # Wholly below the cell: nothing; wholly above: the full column height h.
    if y0 <= by0 and y1 <= by0:
        return 0.0, 0.0, 0.0
    if y0 >= by1 and y1 >= by1:
        return wt * h, wt * h * (0.5 * (x0 + x1)), wt * (0.5 * h * h + by0 * h)
    # Kinks s1 <= s2 (in [0, 1] along the part) where it crosses the cell's bottom and top.
    ry, rx = y1 - y0, x1 - x0
    s1 = s2 = 0.0
    if ry != 0.0:
        s1, s2 = (by0 - y0) / ry, (by1 - y0) / ry
        if s1 > s2:
            s1, s2 = s2, s1
        s1, s2 = min(max(s1, 0.0), 1.0), min(max(s2, 0.0), 1.0)
    ga = min(max(y0 - by0, 0.0), h)
    gb = min(max(y0 + s1 * ry - by0, 0.0), h)
    gc = min(max(y0 + s2 * ry - by0, 0.0), h)
    gd = min(max(y1 - by0, 0.0), h)
    xb_, xc = x0 + s1 * rx, x0 + s2 * rx
    a1, m1, n1 = _linear_terms(s1, ga, gb, x0, xb_, by0)
    a2, m2, n2 = _linear_terms(s2 - s1, gb, gc, xb_, xc, by0)
    a3, m3, n3 = _linear_terms(1.0 - s2, gc, gd, xc, x1, by0)
    return wt * (a1 + a2 + a3), wt * (m1 + m2 + m3), wt * (n1 + n2 + n3)


@njit(inline="always")
def _cut_along(a, b, inv_8ab, w):
    # A cell cut by one straight edge of the plate at distance w from the cell's centre along
    # the edge's outward normal (w < 0: the centre lies beyond the edge): (share of the cell's
    # area inside, first moment of that share along the normal about the centre, per unit
    # area). Along the normal the cell's area is spread as the convolution of its two sides'
    # projections, half lengths a >= b: a trapezoid, flat over |u| <= a - b, whose distribution
    # and first moment are piecewise polynomials (inv_8ab = 1 / (8 a b), 0 where b = 0).
    c = a + b
    if w <= -c:
        return 0.0, 0.0
    if w >= c:
        return 1.0, 0.0
    if w <= b - a:
        r = w + c
        return r * r * inv_8ab, (r * r * r / 3.0 - 0.5 * c * r * r) * 2.0 * inv_8ab
    if w < a - b:
        return 0.5 + 0.5 * w / a, b * b / (6.0 * a) - 0.5 * b + 0.25 * (w * w - (a - b) * (a - b)) / a
    r = c - w
    return 1.0 - r * r * inv_8ab, -(0.5 * c * r * r - r * r * r / 3.0) * 2.0 * inv_8ab


@njit(inline="always")
def _across_moment(w, S, D, kappa, KU, G, P, Q0):
    # A cell cut by one side edge of the plate (normal n across the heading) at distance w from
    # its centre along n: the first moment along the heading, about the centre, of its part
    # inside (m^3). It is the integral over the cut lines n.p = c <= w of their chord's length
    # times its midpoint's offset along the heading: odd and linear in c over the middle, where
    # the chords join two parallel sides (kappa c), and cubic over the ramps at either end,
    # where they cut off a corner K (KU its offset along the heading, P = |n_x n_y|, G =
    # u_x/n_x + u_y/n_y); Q0 is the moment below the middle.
    if w <= -S or w >= S:
        return 0.0
    if w <= -D:
        r = w + S
        return (-0.5 * KU * r * r + G * r * r * r / 6.0) / P
    if w < D:
        return Q0 + 0.5 * kappa * (w * w - D * D)
    r = S - w
    return -(0.5 * KU * r * r - G * r * r * r / 6.0) / P


@njit(inline="always")
def _quadrant_edge(sa, ta, sb, tb):
    # One edge a->b's share of (area, first moment in s) of the overlap of a polygon with the
    # quadrant s, t >= 0 (Green's theorem as ``_edge_in_cell``, the column [0, inf) and the cell
    # [0, inf): one kink, where the edge crosses t = 0).
    ds = sb - sa
    if ds == 0.0 or (sa <= 0.0 and sb <= 0.0):
        return 0.0, 0.0
    lo, hi = 0.0, 1.0
    if sa < 0.0:
        lo = -sa / ds
    elif sb < 0.0:
        hi = -sa / ds
    dt = tb - ta
    s0, t0, s1, t1 = sa + lo * ds, ta + lo * dt, sa + hi * ds, ta + hi * dt
    if t0 <= 0.0 and t1 <= 0.0:
        return 0.0, 0.0
    w = -ds * (hi - lo)
    if t0 >= 0.0 and t1 >= 0.0:
        return w * 0.5 * (t0 + t1), w * (s0 * (2.0 * t0 + t1) + s1 * (t0 + 2.0 * t1)) / 6.0
    # Split where t = 0: only the part with t > 0 counts, t going linearly to 0.
    k = t0 / (t0 - t1)
    sk = s0 + k * (s1 - s0)
    if t0 > 0.0:
        return w * 0.5 * k * t0, w * k * (s0 * 2.0 * t0 + sk * t0) / 6.0
    return w * 0.5 * (1.0 - k) * t1, w * (1.0 - k) * (sk * t1 + s1 * 2.0 * t1) / 6.0


@njit(inline="always")
def _beyond_corner(bx0, by0, dx, dy, ex, ey, fx, fy, hl, hw):
    # (area, first moment along e about the corner) of the cell [bx0, bx0 + dx] x
    # [by0, by0 + dy] (relative to the plate's centre) beyond both edges of the plate's corner
    # hl e + hw f: the cell's corners in the frame (s, t) = (p.e - hl, p.f - hw), clipped to the
    # quadrant s, t >= 0. e, f are the heading and its normal, each turned to the corner's side;
    # where that mirrors the frame, the cell's corners run clockwise and the sums change sign.
    s0, t0 = bx0 * ex + by0 * ey - hl, bx0 * fx + by0 * fy - hw
    sx, tx, sy, ty = dx * ex, dx * fx, dy * ey, dy * fy
    a1, m1 = _quadrant_edge(s0, t0, s0 + sx, t0 + tx)
    a2, m2 = _quadrant_edge(s0 + sx, t0 + tx, s0 + sx + sy, t0 + tx + ty)
    a3, m3 = _quadrant_edge(s0 + sx + sy, t0 + tx + ty, s0 + sy, t0 + ty)
    a4, m4 = _quadrant_edge(s0 + sy, t0 + ty, s0, t0)
    turn = 1.0 if ex * fy - ey * fx > 0.0 else -1.0
    return turn * (a1 + a2 + a3 + a4), turn * (m1 + m2 + m3 + m4)


@njit
def cell_overlap(qx, qy, bx0, bx1, by0, by1):
    """(area m^2, int x dA, int y dA) of the overlap of the convex quadrilateral with corners
    (qx[k], qy[k]) (4-tuples, counter-clockwise) and the box [bx0, bx1] x [by0, by1]."""
    a = mx = my = 0.0
    for k in range(4):
        m = (k + 1) % 4
        wt, x0, y0, x1, y1 = _edge_in_column(qx[k], qy[k], qx[m], qy[m], bx0, bx1)
        da, dmx, dmy = _edge_in_cell(wt, x0, y0, x1, y1, by0, by1)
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
    z = z_ref - z_bottom
    # In the air: soil does not pull, and a plate above the undisturbed surface marks nothing.
    if z <= 0.0:
        return 0.0, 0.0, 0.0, 0.0
    hl, hw = 0.5 * length, 0.5 * width
    vx, vy = -uy, ux
    # Corners relative to the centre, counter-clockwise: front right, front left, rear left,
    # rear right.
    ax, ay, bx, by = hl * ux, hl * uy, hw * vx, hw * vy
    q0x, q0y, q1x, q1y = ax - bx, ay - by, ax + bx, ay + by
    q2x, q2y, q3x, q3y = -ax + bx, -ay + by, -ax - bx, -ay - by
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
    # The two halves of es, larger first (``_cut_along``).
    pa, pb = 0.5 * dx * abs(ux), 0.5 * dy * abs(uy)
    if pb > pa:
        pa, pb = pb, pa
    inv_8ab = 0.125 / (pa * pb) if pb > 0.0 else 0.0
    # Across the plate (the side edges, normal v): the halves of et, and the constants of
    # ``_across_moment`` for the left edge (the right one's are their negatives).
    ta, tb = 0.5 * dx * abs(vx), 0.5 * dy * abs(vy)
    # The middle's chords join the cell's sides y = +-dy/2 where ta >= tb, else x = +-dx/2.
    if ta >= tb:
        t_kappa = dy * ux / (abs(vx) * vx)
    else:
        t_kappa = dx * uy / (abs(vy) * vy)
        ta, tb = tb, ta
    inv_8ab_t = 0.125 / (ta * tb) if tb > 0.0 else 0.0
    tS, tD = ta + tb, ta - tb
    t_KU = t_G = t_Q0 = 0.0
    t_P = 1.0
    if tS - tD > 0.0:
        kx = 0.5 * dx if vx > 0.0 else -0.5 * dx
        ky = 0.5 * dy if vy > 0.0 else -0.5 * dy
        t_KU = ux * kx + uy * ky
        t_G = ux / vx + uy / vy
        t_P = abs(vx * vy)
        r = tS - tD
        t_Q0 = (-0.5 * t_KU * r * r + t_G * r * r * r / 6.0) / t_P
    # The plate is flat: one sinkage, so one power for the virgin curve (eq. 4.1) and for what a
    # commit writes; a cell on the unload-reload line reads its p_u from its stored z_u^n.
    kb = params[SOIL_KC] / b + params[SOIL_KPHI]
    n_exp, k0, a_u = params[SOIL_N], params[SOIL_K0], params[SOIL_AU]
    zn = z ** n_exp
    p_virgin = kb * zn
    z_p = 0.0
    if commit:
        # The rut unloading from z leaves.
        z_p = rut_depth(p_virgin, k0, a_u, z)
    force = moment = contact = sink = 0.0
    area_in = along_in = 0.0          # geometric area and first moment inside the window
    for i in range(ia, ib + 1):
        bx0 = gx0 + i * dx - cx
        bx1 = bx0 + dx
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
            elif abs(s) <= hl - es and abs(t) - et >= -hw:
                # Cut by one side edge only.
                f_in, _ = _cut_along(ta, tb, inv_8ab_t, hw - abs(t))
                if f_in <= SLIVER:
                    continue
                q = _across_moment(hw - abs(t), tS, tD, t_kappa, t_KU, t_G, t_P, t_Q0)
                a = dx * dy * f_in
                m_along = s * a + (q if t > 0.0 else -q)
            elif abs(t) <= hw - et and abs(s) - es >= -hl:
                # Cut by the front or the rear edge only (most of a shoe's cut cells): in
                # closed form from the cell's spread along the heading.
                if s > 0.0:
                    f_in, m_in = _cut_along(pa, pb, inv_8ab, hl - s)
                else:
                    f_in, m_in = _cut_along(pa, pb, inv_8ab, hl + s)
                    m_in = -m_in
                if f_in <= SLIVER:
                    continue
                a = dx * dy * f_in
                m_along = dx * dy * (s * f_in + m_in)
            elif abs(s) - es >= -hl and abs(t) - et >= -hw:
                # Near one corner: the cell less its parts beyond either edge (the closed forms
                # above), plus back its part beyond both, in the corner's outer quadrant.
                f_s, m_s = _cut_along(pa, pb, inv_8ab, hl - abs(s))
                f_t, _ = _cut_along(ta, tb, inv_8ab_t, hw - abs(t))
                q = _across_moment(hw - abs(t), tS, tD, t_kappa, t_KU, t_G, t_P, t_Q0)
                sg_s = 1.0 if s > 0.0 else -1.0
                sg_t = 1.0 if t > 0.0 else -1.0
                a_q, m_q = _beyond_corner(bx0, by0, dx, dy, sg_s * ux, sg_s * uy, sg_t * vx,
                                          sg_t * vy, hl, hw)
                a = dx * dy * (f_s + f_t - 1.0) + a_q
                if a <= SLIVER * dx * dy:
                    continue
                m_along = (dx * dy * (s * (f_s + f_t - 1.0) + sg_s * m_s) + sg_t * q
                           + sg_s * (hl * a_q + m_q))
            else:
                # Cut by opposite edges (a plate narrower or shorter than a cell): the exact
                # overlap by Green's theorem.
                a, amx, amy = cell_overlap((q0x, q1x, q2x, q3x), (q0y, q1y, q2y, q3y), bx0, bx1, by0,
                                           by0 + dy)
                if a <= 0.0:
                    continue
                m_along = amx * ux + amy * uy
            k = row + j % ny
            z_u = cells[k, SOILCELL_ZU]
            p = p_virgin
            if z < z_u:
                # Eq. 4.4 from the cell's memory.
                p = unload_pressure(kb * cells[k, SOILCELL_ZUN], k0, a_u, z_u, z)
            area_in += a
            along_in += m_along
            if p > 0.0:
                force += p * a
                moment += p * m_along
                contact += a
                sink += a * max(z - cells[k, SOILCELL_ZS], 0.0)
            if commit and z > z_u and abs(s) <= hl and abs(t) <= hw:
                cells[k, SOILCELL_ZU] = z
                cells[k, SOILCELL_ZS] = max(cells[k, SOILCELL_ZS], z_p)
                cells[k, SOILCELL_ZUN] = zn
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
