"""Build the soft soil of a scenario (``terrain.soil``, ``terrain.soil_grid``): the packed soil
row, the grid with memory (soil/grid.py), the massless track's nodes along its bottom run, the
shear-displacement state, and the soil's stiffness for the build's step limit.

Defaults (each from the vehicle): cells of a third of the smallest track pitch for the segmented
track (a shoe then covers three cells along, so its plate always covers cell centres) and of the
sample spacing (half a pitch) for the massless track (the resolution of its bottom run: finer
cells cost time, ~15 ns a cell a step, and change nothing the nodes can carry); a window moving
with the vehicle, square, the footprint's diagonal plus 1 m on a side, centred on the footprint's
centre. Bekker's b is the track width: the contact patch is the track (the segmented model's
shoes are pieces of it).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..soil import closed_form
from ..soil.grid import SOILCELL_ZS, SOILCELL_ZU, SOILGRID_DX, SOILGRID_DY, SOILGRID_X0, SOILGRID_Y0, SOILWIN_I0, SOILWIN_J0, SOILWIN_NX, SOILWIN_NY, SoilGrid, fixed_grid, moving_grid
from ..soil.params import soil_params
from ..model import layout as L

WINDOW_MARGIN = 1.0      # m added to the footprint's diagonal for the default moving window
NODE_MARGIN = 0.5        # of the largest wheel radius beyond the run's ends (arms move the wheels)


@dataclass
class SoilBuild:
    params: np.ndarray            # (SOIL_NCOL,)
    grid: np.ndarray              # (SOILGRID_NCOL,)
    window: np.ndarray            # (SOILWIN_NCOL,) int64
    cells: np.ndarray             # (ncell, SOILCELL_NCOL)
    follow: np.ndarray            # (3,) hull-frame point the moving window is centred on
    moving: bool
    u0: list                      # massless: hull x of each side's first node
    u1: list                      # and of its last
    width: list                   # track width per side (Bekker's b)


@dataclass
class SoilStiffness:
    k_wheel: list                 # per side: soil stiffness under one road wheel, N/m
    k_shoe: list                  # per side: soil stiffness under one shoe, N/m
    what: list                    # per side: how k_wheel was found, for messages


def soil_stiffness(scenario, sides, weight) -> SoilStiffness | None:
    """The soil's stiffness under a road wheel and a shoe for the build's step limit
    (``_stiffness``); None on rigid ground. Refuses a track model without soil contact."""
    from ..track.registry import check_supported

    soil = scenario.terrain.soil
    if soil is None:
        return None
    check_supported(scenario)
    out = SoilStiffness([], [], [])
    for a in sides:
        kw, ks, text = _stiffness(soil, a, weight / len(sides))
        out.k_wheel.append(kw)
        out.k_shoe.append(ks)
        out.what.append(text)
    return out


def default_cell(scenario, sides, spacing) -> float:
    """Cell size when the scenario gives none (module docstring), m."""
    if scenario.track_model == "segmented":
        return min(a.track.pitch for a in sides) / 3.0
    return spacing


def build_soil(scenario, sides, wheels, planar, spacing) -> SoilBuild | None:
    """``wheels``: per side the outline wheels as (x, z, radius) in the hull frame, front to back;
    ``spacing`` the massless track's sample spacing (m). None on rigid ground."""
    soil = scenario.terrain.soil
    if soil is None:
        return None
    spec = scenario.terrain.soil_grid
    cell = spec.cell if spec is not None and spec.cell is not None else default_cell(scenario, sides, spacing)
    # The footprint of the tracks in the hull frame.
    ys = [(0.0 if planar else a.y) for a in sides]
    xlo = min(x - r for ws in wheels for x, _, r in ws)
    xhi = max(x + r for ws in wheels for x, _, r in ws)
    ylo = min(y - 0.5 * a.track.width for y, a in zip(ys, sides))
    yhi = max(y + 0.5 * a.track.width for y, a in zip(ys, sides))
    follow = np.array([0.5 * (xlo + xhi), 0.5 * (ylo + yhi), 0.0])
    if spec is not None and spec.extent is not None:
        g = fixed_grid(spec.extent[0], spec.extent[1], cell)
        moving = False
    else:
        size = spec.moving.size if spec is not None and spec.moving is not None else None
        if size is None:
            d = math.hypot(xhi - xlo, yhi - ylo) + WINDOW_MARGIN
            size = (d, d)
        g = moving_grid(size, cell)
        moving = True
    # Massless nodes: from ahead of the front wheel to behind the rear one.
    r_max = max(r for ws in wheels for _, _, r in ws)
    u0 = [max(x + r for x, _, r in ws) + NODE_MARGIN * r_max for ws in wheels]
    u1 = [min(x - r for x, _, r in ws) - NODE_MARGIN * r_max for ws in wheels]
    return SoilBuild(params=soil_params(soil), grid=g.grid, window=g.window, cells=g.cells, follow=follow,
                     moving=moving, u0=u0, u1=u1, width=[a.track.width for a in sides])


def _stiffness(soil, a, w_side):
    """Stiffness of the soil's unload-reload line (Madsen et al. 2010, eqs. 4.4-4.5) under one
    road wheel's share of the track and under one shoe, at the static sinkage: the track's
    closed-form sinkage (soil/closed_form.py) under its share of the weight over the road
    wheels' span. A wheel standing on soil it has pressed answers along that line, far stiffer
    than the virgin curve; the line reaches only down to the deepest sinkage, past which the
    soft virgin curve takes over, so unlike the rigid contacts' (taken at twice the static
    load) this is not doubled. Checked: the M113 on dry sand runs the same to 4 digits of speed
    at 4 and 5 ms and stays stable at 6 ms, against this estimate's 5.2 ms."""
    b = a.track.width
    xs = [w.position[0] for w in a.roadwheels]
    n_rw = len(xs)
    length = max(max(xs) - min(xs), 2.0 * a.roadwheels[0].radius * 0.5)
    bek = closed_form.bekker_args(soil)
    z2 = float(closed_form.track_sinkage(w_side, b, length, **bek))
    kb = bek["k_c"] / b + bek["k_phi"]
    p2 = kb * z2 ** bek["n"]
    k_u = max(soil.repetitive.k0 + soil.repetitive.A_u * z2, p2 / z2)
    k_wheel = k_u * b * length / n_rw
    k_shoe = k_u * b * a.track.pitch
    text = (f"the soil's unload-reload line (k_u = {k_u:.3g} N/m^3 at the static sinkage, "
            f"{1000 * z2:.3g} mm) under a road wheel's {b * length / n_rw:.3g} m^2 of track")
    return k_wheel, k_shoe, text


def node_count(soil: SoilBuild, spacing: float) -> int:
    """Massless: nodes per track plane, ``spacing`` (m) apart, covering every side's run."""
    return max(int(math.ceil((a - b) / spacing)) + 1 for a, b in zip(soil.u0, soil.u1))


class SinkageHarvest:
    """The sinkage map of the whole path: a moving window forgets the cells it leaves behind (a
    cell re-entering it is virgin soil again), so the run loop hands the window to ``take``
    between kernel chunks, often enough that no pressed cell leaves unseen (sim/run.py), and
    this keeps every cell seen, on the grid's global cell indices, growing as the window moves.

    A cell keeps the values of its latest visit unless an earlier visit pressed it deeper
    (larger z_u): within a visit z_u only grows, and a cell the window left and took back is
    reset to virgin, which must not erase the rut it had. The store grows by doubling, so a
    long drive costs amortized O(window) a take, not a copy of the whole map."""

    def __init__(self):
        self.lo = self.hi = None            # global (i, j) of the first cell seen, and past the last
        self._origin = (0, 0)               # global (i, j) of the store's [0, 0]
        self._store = None                  # (2, si, sj): z_u, z_s, m
        self._last = None                   # the window's (i0, j0) at the last take

    def take(self, workspace, model, moved_only: bool = False) -> None:
        """Merge the window's cells now into the map; with ``moved_only``, only if the window
        moved since the last take (cells that stay in the window can wait: they are taken
        before they leave it, or at the end)."""
        if model.layout[L.LAYOUT_SOIL] == 0:
            return
        w = workspace.soil_window
        i0, j0, nx, ny = int(w[SOILWIN_I0]), int(w[SOILWIN_J0]), int(w[SOILWIN_NX]), int(w[SOILWIN_NY])
        if moved_only and self._last == (i0, j0):
            return
        self._last = (i0, j0)
        # Both fields in window order at once ([a, b] is global cell (i0 + a, j0 + b); the
        # window's store is cyclic, as SoilGrid._field reads it).
        # (np.roll: [a] is [(a + i0) % nx], ~4x faster than fancy indexing.)
        both = np.roll(workspace.soil_cells.reshape(nx, ny, -1), (-i0, -j0), axis=(0, 1))
        z_u, z_s = both[:, :, SOILCELL_ZU], both[:, :, SOILCELL_ZS]
        lo = (i0, j0) if self.lo is None else (min(self.lo[0], i0), min(self.lo[1], j0))
        hi = (i0 + nx, j0 + ny) if self.hi is None else (max(self.hi[0], i0 + nx), max(self.hi[1], j0 + ny))
        self._reserve(lo, hi)
        self.lo, self.hi = lo, hi
        a, b = i0 - self._origin[0], j0 - self._origin[1]
        old_u, old_s = self._store[0, a:a + nx, b:b + ny], self._store[1, a:a + nx, b:b + ny]
        newer = z_u >= old_u
        old_u[newer], old_s[newer] = z_u[newer], z_s[newer]

    def _reserve(self, lo, hi) -> None:
        # Grow the store to hold [lo, hi), by at least its own size on each side that grows.
        if self._store is None:
            self._origin, self._store = lo, np.zeros((2, hi[0] - lo[0], hi[1] - lo[1]))
            return
        o, (si, sj) = self._origin, self._store.shape[1:]
        if lo[0] >= o[0] and lo[1] >= o[1] and hi[0] <= o[0] + si and hi[1] <= o[1] + sj:
            return
        new_lo = (o[0] - si if lo[0] < o[0] else o[0], o[1] - sj if lo[1] < o[1] else o[1])
        new_lo = (min(new_lo[0], lo[0]), min(new_lo[1], lo[1]))
        new_hi = (o[0] + 2 * si if hi[0] > o[0] + si else o[0] + si, o[1] + 2 * sj if hi[1] > o[1] + sj else o[1] + sj)
        new_hi = (max(new_hi[0], hi[0]), max(new_hi[1], hi[1]))
        store = np.zeros((2, new_hi[0] - new_lo[0], new_hi[1] - new_lo[1]))
        a, b = o[0] - new_lo[0], o[1] - new_lo[1]
        store[:, a:a + si, b:b + sj] = self._store
        self._origin, self._store = new_lo, store

    def map(self, model) -> dict | None:
        """The cells seen so far as ``soil_map`` returns them."""
        if self.lo is None:
            return None
        grid = model.soil_grid
        (i0, j0), (i1, j1) = self.lo, self.hi
        a, b = i0 - self._origin[0], j0 - self._origin[1]
        x = grid[SOILGRID_X0] + (np.arange(i0, i1) + 0.5) * grid[SOILGRID_DX]
        y = grid[SOILGRID_Y0] + (np.arange(j0, j1) + 0.5) * grid[SOILGRID_DY]
        sub = self._store[:, a:a + i1 - i0, b:b + j1 - j0]
        return {"x": x, "y": y, "z_u": sub[0].copy(), "z_s": sub[1].copy()}


def soil_map(workspace, model, harvest: SinkageHarvest | None = None) -> dict | None:
    """The grid's memory as the sinkage map a Result keeps: cell centres x (nx,), y (ny,) and
    z_u, z_s (nx, ny), the deepest sinkage and the rut depth (m, below the undisturbed surface).
    With ``harvest`` (the cells a moving window saw along the run), the whole path's map."""
    if model.layout[L.LAYOUT_SOIL] == 0:
        return None
    if harvest is not None:
        harvest.take(workspace, model)
        return harvest.map(model)
    g = SoilGrid(model.soil_grid, workspace.soil_window, workspace.soil_cells)
    x, y = g.cell_centres()
    return {"x": x, "y": y, "z_u": g._field(SOILCELL_ZU), "z_s": g._field(SOILCELL_ZS)}
