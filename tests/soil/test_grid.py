"""The soil grid with memory (Madsen et al. 2010, section 5.2.1) and the force on a plate:
exact footprints, equilibrium and work against Wong's closed forms, repetitive loading through
the cells, and the moving window."""
import math
import time

import numpy as np
import pytest

from grouser.soil import closed_form
from grouser.soil.grid import (SOILCELL_ZS, SOILCELL_ZU, SOILCELL_ZUN, SOILCELL_NCOL, SOILGRID_NCOL, SOILWIN_NCOL, SOILWIN_I0, SOILWIN_J0, SOILWIN_NX, cell_indices_entry,
                               cell_overlap, fixed_grid, moving_grid)
from grouser.soil.params import SOIL_AU, SOIL_K0, SOIL_N
from grouser.soil.repetitive import soil_plastic_sinkage, soil_pressure, unload_slope

from ._soil import SAND, SAND_SPEC

# Sums of a few hundred products of O(1) numbers: round-off well below 1e-12 relative.
EXACT = 1e-12
BEK = closed_form.bekker_args(SAND_SPEC)
L, B = 0.6, 0.2          # plate length and width, m: b = 0.2 m
W = 6000.0               # load, N: 50 kPa, a tracked vehicle's ground pressure


def _heading(deg):
    return math.cos(math.radians(deg)), math.sin(math.radians(deg))


def _equilibrium(g, params, load, centre=(0.0, 0.0), heading=(1.0, 0.0), length=L, width=B,
                 commit=False):
    """Sinkage (m, below z_ref = 0) at which the plate carries ``load``: bisection on z_bottom
    to the last bit (the force grows monotonically with depth)."""
    lo, hi = -1.0, 0.0
    while True:
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if g.plate_force(params, centre, heading, length, width, 0.0, mid)[0] > load:
            lo = mid
        else:
            hi = mid
    if commit:
        g.plate_force(params, centre, heading, length, width, 0.0, hi, commit=True)
    return -hi


# --- exact footprints --------------------------------------------------------------------------

def _clip_reference(poly, x0, x1, y0, y1):
    """Area and first moments of a convex polygon clipped to a box: Sutherland-Hodgman, shoelace."""
    for axis, bound, keep_low in ((0, x0, False), (0, x1, True), (1, y0, False), (1, y1, True)):
        out = []
        for k in range(len(poly)):
            a, b = poly[k], poly[(k + 1) % len(poly)]
            ina = a[axis] <= bound if keep_low else a[axis] >= bound
            inb = b[axis] <= bound if keep_low else b[axis] >= bound
            if ina:
                out.append(a)
            if ina != inb:
                t = (bound - a[axis]) / (b[axis] - a[axis])
                out.append(a + t * (b - a))
        poly = out
        if not poly:
            return 0.0, 0.0, 0.0
    p = np.array(poly)
    q = np.roll(p, -1, axis=0)
    cr = p[:, 0] * q[:, 1] - q[:, 0] * p[:, 1]
    return 0.5 * cr.sum(), ((p[:, 0] + q[:, 0]) * cr).sum() / 6, ((p[:, 1] + q[:, 1]) * cr).sum() / 6


def test_cell_overlap_matches_polygon_clipping():
    rng = np.random.default_rng(3)
    cases = []
    for _ in range(300):
        th = rng.uniform(0, 2 * np.pi) if rng.random() < 0.7 else rng.integers(4) * np.pi / 2
        u, v = np.array([np.cos(th), np.sin(th)]), np.array([-np.sin(th), np.cos(th)])
        hl, hw = rng.uniform(0.05, 0.5, 2)
        quad = [hl * u - hw * v, hl * u + hw * v, -hl * u + hw * v, -hl * u - hw * v]
        x0, y0 = rng.uniform(-0.6, 0.5, 2)
        d = rng.uniform(0.02, 0.4)
        cases.append((quad, x0, x0 + d, y0, y0 + d))
    # Edges on the cell's lines, both ways round, and a cell sharing only an edge.
    sq = [np.array(p, float) for p in ((0.5, -0.5), (0.5, 0.5), (-0.5, 0.5), (-0.5, -0.5))]
    cases += [(sq, -0.5, 0.0, -0.5, 0.0), (sq, 0.5, 1.0, -0.2, 0.2), (sq, -0.5, 0.5, -0.5, 0.5),
              (sq, -1.0, 1.0, -1.0, 1.0), (sq, 0.2, 0.5, 0.5, 0.9)]
    for quad, x0, x1, y0, y1 in cases:
        qx, qy = tuple(float(p[0]) for p in quad), tuple(float(p[1]) for p in quad)
        got = cell_overlap(qx, qy, x0, x1, y0, y1)
        ref = _clip_reference([np.asarray(p, float) for p in quad], x0, x1, y0, y1)
        np.testing.assert_allclose(got, ref, rtol=0, atol=EXACT)


@pytest.mark.parametrize("length, width, cell", [(0.154, 0.38, 0.154 / 3), (L, B, 0.07), (0.1, 0.3, 0.13)])
def test_a_plate_on_soil_with_memory_sums_its_cells_clipped_one_by_one(length, width, cell):
    # plate_force takes a cell cut by one edge in closed form and one near a corner by Green's
    # theorem; every cell clipped as a polygon (Sutherland-Hodgman) and pressed from its own
    # memory must give the same force, centroid, area and sinkage to round-off. Headings on and
    # next to the grid's axes (the chain's shoes), and any; shoes' cells (a third of the pitch),
    # coarse cells, and cells longer than the plate.
    g = fixed_grid((-1.0, 1.0), (-1.0, 1.0), cell)
    rng = np.random.default_rng(11)
    pressed = rng.random(len(g.cells)) < 0.7
    g.cells[pressed, SOILCELL_ZU] = rng.uniform(0.0, 0.06, pressed.sum())
    g.cells[:, SOILCELL_ZUN] = g.cells[:, SOILCELL_ZU] ** SAND[SOIL_N]
    b_bekker = min(length, width)                  # plate_force's Bekker b
    g.cells[:, SOILCELL_ZS] = [soil_plastic_sinkage(SAND, b_bekker, z) for z in g.cells[:, SOILCELL_ZU]]
    xs, ys = g.cell_centres()
    dx = dy = cell
    for th in (0.0, 0.5 * math.pi, 1e-9, 1e-4, -0.05, math.pi + 0.3, *rng.uniform(0, 2 * math.pi, 6)):
        centre, z = rng.uniform(-0.5, 0.5, 2), rng.uniform(0.0, 0.06)
        u, v = np.array([math.cos(th), math.sin(th)]), np.array([-math.sin(th), math.cos(th)])
        hl, hw = 0.5 * length, 0.5 * width
        quad = [hl * u - hw * v, hl * u + hw * v, -hl * u + hw * v, -hl * u - hw * v]
        force = moment = area = sink = 0.0
        for a, x in enumerate(xs):
            for b, y in enumerate(ys):
                x0, y0 = x - 0.5 * dx - centre[0], y - 0.5 * dy - centre[1]
                if abs(x0) > 1.0 or abs(y0) > 1.0:
                    continue
                c_area, c_mx, c_my = _clip_reference(quad, x0, x0 + dx, y0, y0 + dy)
                if c_area <= 0.0:
                    continue
                k = a * len(ys) + b
                p = soil_pressure(SAND, b_bekker, g.cells[k, SOILCELL_ZU], z)
                if p > 0.0:
                    force += p * c_area
                    moment += p * (c_mx * u[0] + c_my * u[1])
                    area += c_area
                    sink += c_area * max(z - g.cells[k, SOILCELL_ZS], 0.0)
        got = g.plate_force(SAND, centre, u, length, width, 0.0, -z)
        ref = (force, moment / force if force > 0 else 0.0, area, sink / area if area > 0 else 0.0)
        np.testing.assert_allclose(got, ref, rtol=EXACT, atol=EXACT * length)


@pytest.mark.parametrize("cell", [0.05, 0.13, (0.03, 0.11)])
def test_the_plate_sees_its_whole_area_and_its_centroid_on_virgin_soil(cell):
    # Overlaps are exact, so the footprint is L*B and the virgin centroid the centre, whatever
    # the heading, position and cell size (here cells up to 2/3 of the plate's width).
    g = fixed_grid((-2.0, 2.0), (-2.0, 2.0), cell)
    rng = np.random.default_rng(7)
    z = 0.03
    p = soil_pressure(SAND, B, 0.0, z)
    for _ in range(40):
        centre, heading = rng.uniform(-1, 1, 2), _heading(rng.uniform(0, 360))
        force, offset, area, sink = g.plate_force(SAND, centre, heading, L, B, 0.0, -z)
        assert area == pytest.approx(L * B, rel=EXACT)
        assert force == pytest.approx(p * L * B, rel=EXACT)
        assert abs(offset) < EXACT
        assert sink == pytest.approx(z, rel=EXACT)
    assert g.plate_force(SAND, (0, 0), (1, 0), L, B, 0.0, 0.001) == (0.0, 0.0, 0.0, 0.0)   # in the air


# --- equilibrium and work against the closed forms ---------------------------------------------

@pytest.mark.parametrize("cell, centre, heading_deg", [
    (0.02, (0.0, 0.0), 0.0),            # cells fine beside the plate, edges on cell lines
    (0.07, (0.31, -0.17), 30.0),        # coarse cells, rotated: many partly covered cells
    (0.05, (1.9, 0.4), 0.0),            # half the plate off the fixed grid (virgin there)
])
def test_a_loaded_plate_sinks_to_the_closed_form_sinkage(cell, centre, heading_deg):
    # Exact footprints and bisection to the last bit leave only the round-off of the power law
    # (~1e-15, times 1/n); the brief asks for 1 %, 1e-9 checks the integration is exact.
    g = fixed_grid((-2.0, 2.0), (-1.0, 1.0), cell)
    z = _equilibrium(g, SAND, W, centre, _heading(heading_deg))
    expected = closed_form.track_sinkage(W, B, L, **BEK)
    assert z == pytest.approx(expected, rel=1e-9)
    assert 0.040 < expected < 0.050                        # 44.5 mm in Table 2's dry sand


def test_the_work_of_pressing_a_plate_is_the_compaction_resistance_times_its_length():
    # int_0^z F dz = b L (k_c/b + k_phi) z^(n+1)/(n+1) = R_c L (Wong). With z = z_W u^2 the
    # integrand 2 z_W u F(z_W u^2) ~ u^(2n+1) is smooth; 24-point Gauss-Legendre leaves < 1e-9
    # (measured: 3e-12), so 1e-8 checks the force at every depth.
    g = fixed_grid((-1.0, 1.0), (-1.0, 1.0), 0.04)
    z_w = closed_form.track_sinkage(W, B, L, **BEK)
    u, wq = np.polynomial.legendre.leggauss(24)
    u, wq = 0.5 * (u + 1), 0.5 * wq
    work = sum(w * 2 * z_w * ui * g.plate_force(SAND, (0.1, 0.05), _heading(20), L, B, 0.0,
                                                -z_w * ui * ui)[0] for ui, w in zip(u, wq))
    assert work == pytest.approx(closed_form.compaction_resistance(W, B, L, **BEK) * L, rel=1e-8)
    assert not g.cells.any()                     # nothing committed


def test_heavier_sinks_more_and_wider_sinks_less():
    g = fixed_grid((-1.0, 1.0), (-1.0, 1.0), 0.025)
    base = _equilibrium(g, SAND, W)
    heavy = _equilibrium(g, SAND, 1.5 * W)
    wide = _equilibrium(g, SAND, W, width=0.3)
    assert heavy > base > wide
    # By exactly the closed form's amounts: (1.5)^(1/n) heavier; wider, both p and k_c/b fall.
    assert heavy / base == pytest.approx(1.5 ** (1 / SAND_SPEC.bekker.n), rel=1e-9)
    assert wide == pytest.approx(closed_form.track_sinkage(W, 0.3, L, **BEK), rel=1e-9)


# --- repetitive loading through the cells ------------------------------------------------------

def _unload_line(z_u, z, b=B):
    p_u = soil_pressure(SAND, b, 0.0, z_u)
    return p_u - unload_slope(SAND[SOIL_K0], SAND[SOIL_AU], z_u) * (z_u - z)


def test_unloading_and_reloading_a_committed_plate_follow_eq_4_4():
    g = fixed_grid((-1.0, 1.0), (-1.0, 1.0), 0.05)
    z_u = 0.05
    g.plate_force(SAND, (0, 0), (1, 0), L, B, 0.0, -z_u, commit=True)
    z_p = soil_plastic_sinkage(SAND, B, z_u)
    for z in np.linspace(z_p, z_u, 11):
        force, _, area, _ = g.plate_force(SAND, (0, 0), (1, 0), L, B, 0.0, -z)
        p_u = soil_pressure(SAND, B, 0.0, z_u)
        assert force / (L * B) == pytest.approx(_unload_line(z_u, z), rel=EXACT, abs=EXACT * p_u)
    for z in (1.05 * z_u, 1.5 * z_u):             # past z_u: the virgin curve again
        force = g.plate_force(SAND, (0, 0), (1, 0), L, B, 0.0, -z)[0]
        assert force == pytest.approx(soil_pressure(SAND, B, 0.0, z) * L * B, rel=EXACT)
    assert g.plate_force(SAND, (0, 0), (1, 0), L, B, 0.0, -(z_p - 1e-4))[0] == 0.0   # above the rut
    # The 12 x 4 cells under the plate remember z_u and the rut; the others are virgin.
    zu, zs = g.cells[:, SOILCELL_ZU], g.cells[:, SOILCELL_ZS]
    assert np.count_nonzero(zu) == 48 and set(zu[zu > 0]) == {z_u} and set(zs[zu > 0]) == {z_p}
    assert g.surface(0.0).min() == -z_p


def test_a_second_pass_sinks_only_by_the_rebound():
    # First pass: 44.5 mm into virgin sand, committed. Released, the soil springs back
    # p_u / k_u (2.2 mm at k_u = A_u z_u = 2.2e7 N/m^3) and leaves a 42.3 mm rut. The same load
    # again reloads along eq. 4.4 and stops exactly at z_u (p = p_u there): measured from the
    # surface it meets it sinks only the rebound, p_u / k_u, 5 % of the first pass.
    g = fixed_grid((-1.0, 1.0), (-1.0, 1.0), 0.025)
    z1 = _equilibrium(g, SAND, W, commit=True)
    sink1 = z1                                               # the first pass met the virgin surface
    z2 = _equilibrium(g, SAND, W)
    force, _, area, sink2 = g.plate_force(SAND, (0, 0), (1, 0), L, B, 0.0, -z2)
    p_u = W / (L * B)
    rebound = p_u / unload_slope(SAND[SOIL_K0], SAND[SOIL_AU], z1)
    assert z2 == pytest.approx(z1, rel=1e-9)                 # same depth below the virgin surface
    assert sink2 == pytest.approx(rebound, rel=1e-6)
    assert sink2 < 0.06 * sink1
    assert rebound == pytest.approx(2.23e-3, rel=0.01)
    # A heavier second load goes past z_u onto the virgin curve: the closed form again.
    z3 = _equilibrium(g, SAND, 1.5 * W)
    assert z3 == pytest.approx(closed_form.track_sinkage(1.5 * W, B, L, **BEK), rel=1e-9)


def test_the_centroid_moves_toward_the_virgin_half():
    # A plate half over the first one's rut: rear half on the reload line, front half virgin.
    # Halves of area A/2 at -L/4 and +L/4: offset = (L/4)(p_v - p_r)/(p_v + p_r), exactly.
    g = fixed_grid((-1.0, 1.0), (-1.0, 1.0), 0.05)
    z_u = 0.045
    g.plate_force(SAND, (0, 0), (1, 0), L, B, 0.0, -z_u, commit=True)
    z = 0.98 * z_u
    force, offset, area, _ = g.plate_force(SAND, (L / 2, 0), (1, 0), L, B, 0.0, -z)
    p_v, p_r = soil_pressure(SAND, B, 0.0, z), _unload_line(z_u, z)
    assert 0 < p_r < p_v
    assert force == pytest.approx(0.5 * L * B * (p_v + p_r), rel=EXACT)
    assert offset == pytest.approx(0.25 * L * (p_v - p_r) / (p_v + p_r), rel=1e-9, abs=EXACT)
    # Driving backwards (heading -x) the same plate sees the rut ahead: the offset changes sign.
    assert g.plate_force(SAND, (L / 2, 0), (-1, 0), L, B, 0.0, -z)[1] == pytest.approx(-offset, rel=1e-9)


def test_commit_marks_the_cells_whose_centre_is_under_the_plate_and_is_idempotent():
    g = fixed_grid((-1.0, 1.0), (-1.0, 1.0), 0.04)
    centre, heading, z = (0.013, -0.021), _heading(35), 0.03
    g.plate_force(SAND, centre, heading, L, B, 0.0, -z, commit=True)
    first = g.cells.copy()
    g.plate_force(SAND, centre, heading, L, B, 0.0, -z, commit=True)
    np.testing.assert_array_equal(g.cells, first)
    xs, ys = g.cell_centres()
    X, Y = np.meshgrid(xs - centre[0], ys - centre[1], indexing="ij")
    s, t = X * heading[0] + Y * heading[1], -X * heading[1] + Y * heading[0]
    under = (np.abs(s) <= L / 2) & (np.abs(t) <= B / 2)
    np.testing.assert_array_equal(g.memory() > 0, under)
    assert np.all(g.memory()[under] == z)
    # A shallower commit changes nothing; a deeper one deepens the memory and the rut.
    g.plate_force(SAND, centre, heading, L, B, 0.0, -0.5 * z, commit=True)
    np.testing.assert_array_equal(g.cells, first)
    g.plate_force(SAND, centre, heading, L, B, 0.0, -2 * z, commit=True)
    assert np.all(g.memory()[under] == 2 * z)
    assert np.all(g.cells[:, SOILCELL_ZS][g.cells[:, SOILCELL_ZU] > 0] == soil_plastic_sinkage(SAND, B, 2 * z))


def test_outside_a_fixed_grid_the_plate_stands_on_virgin_soil_it_never_marks():
    g = fixed_grid((0.0, 2.0), (0.0, 1.0), 0.05)
    z = 0.03
    force, offset, area, _ = g.plate_force(SAND, (-3.0, 0.5), (1, 0), L, B, 0.0, -z, commit=True)
    assert force == pytest.approx(soil_pressure(SAND, B, 0.0, z) * L * B, rel=EXACT)
    assert not g.cells.any()
    # Straddling the edge x = 0 over a rut on the inside: the outside (rear) half is virgin and
    # pushes harder, so the centroid lies (L/4)(p_v - p_r)/(p_v + p_r) behind the centre.
    z_u, z = 0.04, 0.039
    g.plate_force(SAND, (0.3, 0.5), (1, 0), L, B, 0.0, -z_u, commit=True)
    force, offset, area, _ = g.plate_force(SAND, (0.0, 0.5), (1, 0), L, B, 0.0, -z)
    p_v, p_r = soil_pressure(SAND, B, 0.0, z), _unload_line(z_u, z)
    assert force == pytest.approx(0.5 * L * B * (p_v + p_r), rel=EXACT)
    assert offset == pytest.approx(-0.25 * L * (p_v - p_r) / (p_v + p_r), rel=1e-9)
    assert area == pytest.approx(L * B, rel=EXACT)


# --- the window --------------------------------------------------------------------------------

def test_arrays_and_shapes():
    g = moving_grid((2.0, 1.0), 0.05)
    assert g.grid.shape == (SOILGRID_NCOL,) and g.window.shape == (SOILWIN_NCOL,) and g.window.dtype == np.int64
    assert g.shape == (40, 20) and g.cells.shape == (800, SOILCELL_NCOL)
    f = fixed_grid((0.0, 1.0), (0.0, 0.5), 0.1)
    assert f.shape == (10, 5)


def test_a_moving_grid_keeps_what_stays_and_forgets_what_leaves():
    g = moving_grid((2.0, 1.0), 0.05, centre=(0.0, 0.0))
    z_u, z = 0.05, 0.049
    g.plate_force(SAND, (0, 0), (1, 0), L, B, 0.0, -z_u, commit=True)
    reload = _unload_line(z_u, z) * L * B
    virgin = soil_pressure(SAND, B, 0.0, z) * L * B

    def force():
        return g.plate_force(SAND, (0, 0), (1, 0), L, B, 0.0, -z)[0]

    assert force() == pytest.approx(reload, rel=EXACT)
    g.follow(0.2, -0.1)                        # 4 cells forward, 2 right: the plate stays inside
    assert force() == pytest.approx(reload, rel=EXACT)
    g.follow(1.1, 0.0)                         # window x in [0.1, 2.1): the rear 0.4 m leaves
    g.follow(0.0, 0.0)                         # ... and comes back virgin
    xs, _ = g.cell_centres()
    mem = g.memory()
    assert not mem[xs < 0.1].any() and mem[(xs > 0.1) & (xs < 0.3)].max() == z_u
    # Rear 0.4 m virgin, front 0.2 m on the reload line (and virgin outside the 1 m-wide window:
    # none, the plate is 0.2 m wide).
    assert force() == pytest.approx((virgin * 0.4 + reload * 0.2) / 0.6, rel=EXACT)
    g.follow(-5.0, 3.0)                        # far away: every cell leaves
    g.follow(0.0, 0.0)
    assert not g.cells.any()
    assert force() == pytest.approx(virgin, rel=EXACT)


def test_moving_by_whole_rows_resets_only_entering_cells():
    g = moving_grid((0.5, 0.5), 0.1)           # 5 x 5 cells, window global (-2..2, -2..2)
    g.cells[:, SOILCELL_ZU] = 1.0
    g.move(-1, -4)                              # to (-1..3, -4..0): 1 column and 2 rows enter
    mem = g.memory()                            # [a, b] = global (-1 + a, -4 + b)
    assert mem[:4, 2:].min() == 1.0             # kept: i in -1..2, j in -2..0
    assert not mem[4, :].any() and not mem[:, :2].any()
    assert np.count_nonzero(mem) == 4 * 3


def test_lookup_matches_the_lattice_and_is_constant_time():
    g = moving_grid((2.0, 1.0), 0.05, centre=(10.3, -7.2))
    rng = np.random.default_rng(5)
    x, y = rng.uniform(8.0, 12.5, 5000), rng.uniform(-8.5, -6.0, 5000)
    got = g.index(x, y)
    i, j = np.floor(x / 0.05).astype(int), np.floor(y / 0.05).astype(int)
    nx, ny = g.shape
    i0, j0 = g.window[SOILWIN_I0], g.window[SOILWIN_J0]
    inside = (i >= i0) & (i < i0 + nx) & (j >= j0) & (j < j0 + ny)
    np.testing.assert_array_equal(got[~inside], -1)
    np.testing.assert_array_equal(got[inside], (i[inside] % nx) * ny + j[inside] % ny)
    # Constant time: 1e6 lookups cost the same on a 10 x 10 window and a 1e6 x 1e6 one (a search
    # would cost 1e10 times more); the cells are not touched, so no memory is needed for them.
    pts = rng.uniform(-40.0, 40.0, (2, 1_000_000))
    out = np.empty(pts.shape[1], np.int64)

    def best(window):
        grid = np.array([-50.0, -50.0, 0.05, 0.05])
        cell_indices_entry(grid, window, pts[0], pts[1], out)
        ts = []
        for _ in range(5):
            t = time.perf_counter()
            cell_indices_entry(grid, window, pts[0], pts[1], out)
            ts.append(time.perf_counter() - t)
        return min(ts)

    small = best(np.array([10, 10, 0, 0], np.int64))
    large = best(np.array([1_000_000, 1_000_000, 0, 0], np.int64))
    assert large < 3 * small
    assert g.window[SOILWIN_NX] == 40
