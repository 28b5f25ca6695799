"""Spec -> Model: the flat arrays the kernels read, the workspace they write, and the inputs.

Mirrors MuJoCo's mjModel/mjData split (STYLE.md): ``Model`` never changes during a run,
``Workspace`` is scratch allocated once, the state is one float vector whose layout is
``Model.layout``. Per-entity parameters are rows of packed arrays with named columns
(model/layout.py and its siblings): integer topology is kept as small whole numbers in float columns where it
sits beside the parameters it indexes, so a sweep replaces floats only.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .band import BAND_NCOL, BANDC_NCOL, MAX_CIRCLES, WS_BAND_NCOL, WS_BANDSIDE_NCOL
from .layout import KDRAWBAR, LIMIT_NCOL, NDRAWBAR, WS_LINK_NCOL, WS_M3_NROW, WS_M6_NROW, WS_SIDE_NCOL, WS_V6_NROW, WS_WHEEL_NCOL
from .massless import MASSLESS_NCOL, MSIDE_NCOL, MWHEEL_NCOL, WS_NODE_NROW, WS_SAMPLE_NROW, WS_SPAN_NCOL
from .segmented import CHAIN_NCOL, WS_CWHEEL_NCOL, WS_SHOE_NCOL
from .soil import SOIL_NCOL, SOILCELL_NCOL, SOILGRID_NCOL, SOILWIN_NCOL


class Model(NamedTuple):
    hull_mass: float
    hull_com: np.ndarray        # (3,) centre of mass of the hull body, hull frame
    hull_I: np.ndarray          # (6, 6) spatial inertia about O (hull reference point)
    gravity: np.ndarray         # (3,) world
    dof: np.ndarray             # (3, 6) DOF_RUN / DOF_SETTLE masks, DOF_DAMP settling damping
    link: np.ndarray            # (nlink, LINK_NCOL)
    link_inertia0: np.ndarray   # (nlink, 3, 3) about the link's centre of mass at q = 0
    wheel: np.ndarray           # (nwheel, WHEEL_NCOL)
    side: np.ndarray            # (2, SIDE_NCOL)
    plane_offset: np.ndarray    # (2, max_planes) lateral offsets of the track planes
    layout: np.ndarray          # (LAYOUT_NCOL,) int
    sample_spacing: float       # m between terrain samples along a track plane
    chain: np.ndarray           # (2, CHAIN_NCOL) segmented track per side (zeros otherwise)
    tables: np.ndarray          # (m, 2) (time, value) rows of the idlers' set-point tables
    # Soft soil (layout LAYOUT_SOIL; zeros on rigid ground): the soil row (soil/params.py), the grid's
    # lattice (soil/grid.py) and the hull-frame point its moving window is centred on.
    soil: np.ndarray = np.zeros(SOIL_NCOL)          # (SOIL_NCOL,)
    soil_grid: np.ndarray = np.ones(SOILGRID_NCOL)       # (SOILGRID_NCOL,)
    soil_follow: np.ndarray = np.zeros(3)        # (3,) hull frame, m
    # The drawbar load (chassis/drawbar.py's row; zeros: none).
    drawbar: np.ndarray = np.zeros(NDRAWBAR)     # (NDRAWBAR,)
    # The sanity limits a run is stopped at (layout.py LIMIT_*; inf: none).
    limit: np.ndarray = np.full(LIMIT_NCOL, np.inf)  # (LIMIT_NCOL,)
    # The band track (model/band.py; track/band/forces.py): per side its row, its loop of circles
    # and its top run's sag table (ln sag on a ln T grid); BAND_N = 0 where there is no band.
    band: np.ndarray = np.zeros((2, BAND_NCOL))                    # (2, BAND_NCOL)
    band_circle: np.ndarray = np.zeros((2, 1, BANDC_NCOL))         # (2, MAX_CIRCLES, BANDC_NCOL)
    band_sag: np.ndarray = np.zeros((2, 1))                        # (2, rows)
    # The massless track's own (model/massless.py; the wheeled, band and partial models step
    # through its kernels): its sizes, each wheel's static pull of the pre-tension, each side's
    # run on soft soil. Zeros for the segmented chain, which never reads them.
    massless: np.ndarray = np.zeros(MASSLESS_NCOL, np.int64)       # (MASSLESS_NCOL,) int
    massless_wheel: np.ndarray = np.zeros((1, MWHEEL_NCOL))         # (nwheel, MWHEEL_NCOL)
    massless_side: np.ndarray = np.zeros((2, MSIDE_NCOL))           # (2, MSIDE_NCOL)


class Inputs(NamedTuple):
    """Driver inputs: per-side (time, value) tables; for speed control and path following row 0
    is the target speed."""

    kind: int
    t: np.ndarray               # (2, m)
    v: np.ndarray               # (2, m)
    n: np.ndarray               # (2,) int, used length of each row
    kp: float
    ki: float
    integral_limit: float
    yaw_rate: float
    # Heading hold (speed driver): 1 on; the heading held at t = 0 (rad) and the PI's gains.
    hold: int = 0
    heading: float = 0.0
    hold_kp: float = 0.0
    hold_ki: float = 0.0
    # Path following: the polyline's (x, y) points (world, m), 1 for a loop, the look-ahead (m).
    path: np.ndarray = np.zeros((2, 2))     # (npoint, 2)
    path_closed: int = 0
    look_ahead: float = 1.0


class Workspace(NamedTuple):
    m3: np.ndarray              # (WS_M3_NROW, 3, 3) hull rotation, link rotation, rotated inertia
    m6: np.ndarray              # (WS_M6_NROW, 6, 6) Cholesky factor, articulated hull inertia
    v6: np.ndarray              # (WS_V6_NROW, 6) hull-level spatial vectors
    i6: np.ndarray              # (6,) int, free DOF indices
    link_I: np.ndarray          # (nlink, 6, 6) spatial inertia about O, current configuration
    link: np.ndarray            # (nlink, WS_LINK_NCOL)
    wheel: np.ndarray           # (nwheel, WS_WHEEL_NCOL)
    samples: np.ndarray         # (WS_SAMPLE_NROW, max_samples)
    side: np.ndarray            # (2, WS_SIDE_NCOL)
    # (1,) the friction switch: 0 while settling (the massless patches' friction and the soil's
    # shear off), else 1.
    mu_scale: np.ndarray
    counter: np.ndarray         # (1,) int, steps since the run started
    shoe: np.ndarray            # (nshoe, WS_SHOE_NCOL) segmented track scratch
    # Soft soil: the memory of the grid's cells is state (carried from settling into the run and
    # saved as the sinkage map); the window says which cells are held; the nodes are scratch.
    soil_window: np.ndarray = np.zeros(SOILWIN_NCOL, np.int64)   # (SOILWIN_NCOL,) int
    soil_cells: np.ndarray = np.zeros((1, SOILCELL_NCOL))          # (ncell, SOILCELL_NCOL)
    soil_nodes: np.ndarray = np.zeros((WS_NODE_NROW, 1))          # (WS_NODE_NROW, max_nodes)
    # (NLIVE,) live inputs from grouser.Simulation.step (sim/simulation.py), NaN where the
    # scenario's driver and set-point tables hold; columns LIVE_* below. make_workspace gives
    # every workspace its own (a NamedTuple default would be one array shared by all).
    live: np.ndarray = np.full(7, np.nan)
    drawbar: np.ndarray = np.zeros(KDRAWBAR)              # (KDRAWBAR,) chassis/drawbar.py
    band: np.ndarray = np.zeros((2, MAX_CIRCLES, WS_BAND_NCOL))   # the band's spans (model/band.py)
    band_side: np.ndarray = np.zeros((2, WS_BANDSIDE_NCOL))       # the band's tension per side
    # The massless belt's spans between adjacent wheels (model/massless.py WS_SPAN_*).
    span: np.ndarray = np.zeros((1, WS_SPAN_NCOL))                 # (nwheel, WS_SPAN_NCOL)
    # (1,) the segmented chain's ground stick along the chain: 0 in settling's first phase, which
    # frees it (sim/run.py _settle; track/segmented/forces.py ground_contacts), else 1.
    chain_stick: np.ndarray = np.ones(1)
    # The wheels as the segmented chain's shoes meet them (model/segmented.py WS_CWHEEL_*).
    chain_wheel: np.ndarray = np.zeros((1, WS_CWHEEL_NCOL))       # (nwheel, WS_CWHEEL_NCOL)
    # (nwheel,) the massless track on soft soil: the sinkage of the run under each wheel's centre
    # (track/massless/soil.py), recorded for the road wheels.
    wheel_sink: np.ndarray = np.zeros(1)


# Columns of Workspace.live. LIVE_KIND overrides the driver kind (sim/drive.py NONE, SPEED,
# TORQUE, SPEED_CONTROL); LIVE_SIDE + s is side s's sprocket speed (rad/s) or torque (N m) in that
# kind; LIVE_TARGET / LIVE_YAW the speed controller's target (m/s) and yaw rate (rad/s);
# LIVE_SET + s side s's hydraulic adjuster set-point force (N, along the adjuster).
LIVE_KIND, LIVE_SIDE, LIVE_TARGET, LIVE_YAW, LIVE_SET = 0, 1, 3, 4, 5
NLIVE = 7


def make_workspace(nlink: int, nwheel: int, max_samples: int, nshoe: int = 0, soil_window=None,
                   soil_cells=None, soil_nodes: int = 1) -> Workspace:
    z = np.zeros
    return Workspace(m3=z((WS_M3_NROW, 3, 3)), m6=z((WS_M6_NROW, 6, 6)), v6=z((WS_V6_NROW, 6)), i6=z(6, np.int64),
                     link_I=z((nlink, 6, 6)), link=z((nlink, WS_LINK_NCOL)), wheel=z((nwheel, WS_WHEEL_NCOL)),
                     samples=z((WS_SAMPLE_NROW, max_samples)), side=z((2, WS_SIDE_NCOL)), mu_scale=np.ones(1),
                     counter=z(1, np.int64), shoe=z((nshoe, WS_SHOE_NCOL)),
                     soil_window=z(SOILWIN_NCOL, np.int64) if soil_window is None else soil_window,
                     soil_cells=z((1, SOILCELL_NCOL)) if soil_cells is None else soil_cells,
                     soil_nodes=z((WS_NODE_NROW, max(1, soil_nodes))), live=np.full(NLIVE, np.nan), drawbar=z(KDRAWBAR),
                     band=z((2, MAX_CIRCLES, WS_BAND_NCOL)), band_side=z((2, WS_BANDSIDE_NCOL)),
                     span=z((nwheel, WS_SPAN_NCOL)), chain_stick=np.ones(1),
                     chain_wheel=z((nwheel, WS_CWHEEL_NCOL)), wheel_sink=z(nwheel))


def no_chain() -> np.ndarray:
    return np.zeros((2, CHAIN_NCOL))
