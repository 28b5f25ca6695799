"""Soft soil under a strip whose depth varies along it: the bottom run of a massless track
(track/massless_soil.py), integrated cell by cell over the soil grid (soil/grid.py).

The strip is a band of half width ``hw`` on the horizontal line from the world point (ox, oy)
along the unit heading (ux, uy); its sinkage z (m below the undisturbed surface, Madsen et al.
2010, eq. 4.1) is given at nodes k = 0..n-1 at distance s_k = k*hs behind (ox, oy), linear
between them. Each cell of the grid whose centre lies on the strip takes the sinkage there and
presses with the pressure of its memory (the virgin curve, eq. 4.1, or the unload-reload line
from its deepest sinkage, eqs. 4.4-4.5) over the part of its area inside the strip's width; the
force goes to the two nodes around the cell's centre in proportion to its distance from each
(the hat functions of the linear profile), so a node collects the pressure of the plate of
length 2*hs around it.

Why not one ``plate_force`` per node: a plate shorter than two cells has nearly every cell it
touches on its boundary, where the exact overlap costs ~60 ns, and neighbouring plates visit
the same cells again; a plate of 7.7 cm on 5 cm cells cost 1.7-4 us, 84 of them (the M113's
contact) 150-330 us a step against the massless model's 40 us budget. Here every cell is visited
once, with O(1) work. Along the strip nothing is cut: the cells are points of a profile that goes
to zero where the track leaves the soil. Across it a cell on the strip's edge counts with the
fraction of its extent across the strip (half extent et = (dx |u_y| + dy |u_x|) / 2) that lies
inside: exact for a strip along a grid axis, continuous as the strip turns, and within a few per
cent of the exact overlap for the edge cells at other headings (the strip's total area is then
right on average over the lattice's phase, not cell by cell).

Cells take their memory at their centres, as in plate_force: a commit sets z_u = max(z_u, z)
and the rut z_s = max(z_s, plastic part of z_u) of every cell whose centre lies inside the strip.
"""
from __future__ import annotations

import math

from .._jit import njit
from .grid import SOILCELL_ZS, SOILCELL_ZU, SOILCELL_ZUN, SOILGRID_DX, SOILGRID_DY, SOILGRID_X0, SOILGRID_Y0, SOILWIN_I0, SOILWIN_J0, SOILWIN_NX, SOILWIN_NY
from .params import SOIL_AU, SOIL_K0, SOIL_KC, SOIL_KPHI, SOIL_N
from .repetitive import rut_depth, unload_pressure


@njit
def strip_force(params, grid, window, cells, ox, oy, ux, uy, hw, hs, n, depth, b, commit, force, area,
                pv):
    """Soil force on the strip (module docstring), per node, added into ``force`` (N, vertical:
    the pressure over the horizontal area) and ``area`` (m^2 in contact, p > 0), arrays of at
    least n; ``pv`` (n,) scratch. depth (n,) the nodes' sinkage (m); b (m) Bekker's plate width;
    ``commit``: update the cells' memory. Returns the total force.

    The virgin pressure is linear between the nodes' (one power per node rather than per cell;
    for dry sand, n = 1.1, this differs from the power of the interpolated depth by 1e-4 of it
    between nodes 4 and 4.4 cm deep) and the unload-reload line reads p_u from the cell's stored
    z_u^n (grid.SOILCELL_ZUN), so a cell costs no power unless it is committed."""
    # The nodes in contact, and one on either side, where the profile comes out of the soil.
    k_lo, k_hi = n, -1
    for k in range(n):
        if depth[k] > 0.0:
            if k < k_lo:
                k_lo = k
            k_hi = k
    if k_hi < 0:
        return 0.0
    k_lo = max(k_lo - 1, 0)
    k_hi = min(k_hi + 1, n - 1)
    if k_hi == k_lo:
        return 0.0
    kb = params[SOIL_KC] / b + params[SOIL_KPHI]
    n_exp, k0, a_u = params[SOIL_N], params[SOIL_K0], params[SOIL_AU]
    for k in range(k_lo, k_hi + 1):
        pv[k] = kb * depth[k] ** n_exp if depth[k] > 0.0 else 0.0
    gx0, gy0, dx, dy = grid[SOILGRID_X0], grid[SOILGRID_Y0], grid[SOILGRID_DX], grid[SOILGRID_DY]
    nx, ny, i0, j0 = window[SOILWIN_NX], window[SOILWIN_NY], window[SOILWIN_I0], window[SOILWIN_J0]
    vx, vy = -uy, ux
    # Bounding box of the strip's part in contact; cells outside the window are virgin soil
    # that is never marked.
    s_a, s_b = k_lo * hs, k_hi * hs
    xa, xb = ox - s_a * ux, ox - s_b * ux
    ya, yb = oy - s_a * uy, oy - s_b * uy
    ex, ey = hw * abs(vx), hw * abs(vy)
    fa = math.floor((min(xa, xb) - ex - gx0) / dx)
    fb = math.floor((max(xa, xb) + ex - gx0) / dx)
    ga = math.floor((min(ya, yb) - ey - gy0) / dy)
    gb = math.floor((max(ya, yb) + ey - gy0) / dy)
    # A strip that is not finite, or absurdly long for its grid (a diverging run), presses nothing
    # rather than looping over billions of cells.
    if not ((fb - fa) * (gb - ga) < 1e7):
        return 0.0
    ia, ib, ja, jb = int(fa), int(fb), int(ga), int(gb)
    et = 0.5 * (dx * abs(uy) + dy * abs(ux))
    inv_2et = 0.5 / et
    inv_hs = 1.0 / hs
    cell_area = dx * dy
    reach = hw + et
    total = 0.0
    for i in range(ia, ib + 1):
        mx = gx0 + (i + 0.5) * dx - ox
        row = (i % nx) * ny if i0 <= i < i0 + nx else -1
        # The rows of this column that can lie on the strip: |t| < hw + et with
        # t = my ux - mx uy, and -k_hi hs <= s < -k_lo hs with s = mx ux + my uy (one cell of
        # margin; the tests below are exact).
        # (In floats, clamped to the box before any conversion: near a grid axis the bound
        # from a nearly zero component is huge.)
        lo_f, hi_f = float(ja), float(jb)
        if ux != 0.0:
            m1, m2 = (mx * uy - reach) / ux, (mx * uy + reach) / ux
            lo_f = max(lo_f, math.floor((min(m1, m2) + oy - gy0) / dy) - 1.0)
            hi_f = min(hi_f, math.floor((max(m1, m2) + oy - gy0) / dy) + 1.0)
        if uy != 0.0:
            m1, m2 = (-s_b - mx * ux) / uy, (-s_a - mx * ux) / uy
            lo_f = max(lo_f, math.floor((min(m1, m2) + oy - gy0) / dy) - 1.0)
            hi_f = min(hi_f, math.floor((max(m1, m2) + oy - gy0) / dy) + 1.0)
        if hi_f < lo_f:
            continue
        lo, hi = int(lo_f), int(hi_f)
        js = lo % ny - 1
        for j in range(lo, hi + 1):
            js += 1
            if js == ny:
                js = 0
            my = gy0 + (j + 0.5) * dy - oy
            t = my * ux - mx * uy
            if abs(t) >= reach:
                continue
            xi = -(mx * ux + my * uy) * inv_hs
            if xi < k_lo or xi >= k_hi:
                continue
            k = int(xi)
            f = xi - k
            z = depth[k] + f * (depth[k + 1] - depth[k])
            if z <= 0.0:
                continue
            p = pv[k] + f * (pv[k + 1] - pv[k])
            c = -1
            z_u = 0.0
            if row >= 0 and j0 <= j < j0 + ny:
                c = row + js
                z_u = cells[c, SOILCELL_ZU]
                if z < z_u:
                    # Eq. 4.4 from the cell's memory.
                    p = unload_pressure(kb * cells[c, SOILCELL_ZUN], k0, a_u, z_u, z)
            if p > 0.0:
                # The cell's share of the strip's width.
                a = cell_area
                if abs(t) > hw - et:
                    a *= (min(t + et, hw) - max(t - et, -hw)) * inv_2et
                fa = p * a
                force[k] += (1.0 - f) * fa
                force[k + 1] += f * fa
                area[k] += (1.0 - f) * a
                area[k + 1] += f * a
                total += fa
            if commit and c >= 0 and z > z_u and abs(t) <= hw:
                zn = z ** n_exp
                cells[c, SOILCELL_ZU] = z
                cells[c, SOILCELL_ZUN] = zn
                # The rut: where eq. 4.4 from z meets p = 0.
                z_p = rut_depth(kb * zn, k0, a_u, z)
                if z_p > cells[c, SOILCELL_ZS]:
                    cells[c, SOILCELL_ZS] = z_p
    return total


@njit(alloc=True)
def strip_force_entry(params, grid, window, cells, ox, oy, ux, uy, hw, hs, n, depth, b, commit, force,
                      area, pv):
    """``strip_force`` for callers in Python."""
    return strip_force(params, grid, window, cells, ox, oy, ux, uy, hw, hs, n, depth, b, commit, force,
                       area, pv)
