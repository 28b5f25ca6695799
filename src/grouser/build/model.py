"""Spec -> Model: the flat arrays the kernels read, the workspace they write, and the inputs.

Mirrors MuJoCo's mjModel/mjData split (STYLE.md): ``Model`` never changes during a run,
``Workspace`` is scratch allocated once, the state is one float vector whose layout is
``Model.layout``. Per-entity parameters are rows of packed arrays with named columns
(build/layout.py): integer topology is kept as small whole numbers in float columns where it
sits beside the parameters it indexes, so a sweep replaces floats only.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..soil.grid import NCELL, NGRID, NWINDOW
from ..soil.params import NPARAM
from .layout import KLINK, KM3, KM6, KNODE, KSAMP, KSHOE, KSIDE, KV6, KWHEEL, NCHAIN


class Model(NamedTuple):
    hull_mass: float
    hull_com: np.ndarray        # (3,) centre of mass of the hull body, hull frame
    hull_I: np.ndarray          # (6, 6) spatial inertia about O (hull reference point)
    gravity: np.ndarray         # (3,) world
    dof: np.ndarray             # (3, 6) D_RUN / D_SETTLE masks, D_DAMP settling damping
    link: np.ndarray            # (nlink, NLINK)
    link_inertia0: np.ndarray   # (nlink, 3, 3) about the link's centre of mass at q = 0
    wheel: np.ndarray           # (nwheel, NWHEEL)
    side: np.ndarray            # (2, NSIDE)
    plane_offset: np.ndarray    # (2, max_planes) lateral offsets of the track planes
    layout: np.ndarray          # (NLAYOUT,) int
    sample_spacing: float       # m between terrain samples along a track plane
    chain: np.ndarray           # (2, NCHAIN) segmented track per side (zeros otherwise)
    tables: np.ndarray          # (m, 2) (time, value) rows of the idlers' set-point tables
    # Soft soil (layout I_SOIL; zeros on rigid ground): the soil row (soil/params.py), the grid's
    # lattice (soil/grid.py) and the hull-frame point its moving window is centred on.
    soil: np.ndarray = np.zeros(NPARAM)          # (NPARAM,)
    soil_grid: np.ndarray = np.ones(NGRID)       # (NGRID,)
    soil_follow: np.ndarray = np.zeros(3)        # (3,) hull frame, m


class Inputs(NamedTuple):
    """Driver inputs: per-side (time, value) tables; for speed control row 0 is the target."""

    kind: int
    t: np.ndarray               # (2, m)
    v: np.ndarray               # (2, m)
    n: np.ndarray               # (2,) int, used length of each row
    kp: float
    ki: float
    integral_limit: float
    yaw_rate: float


class Workspace(NamedTuple):
    m3: np.ndarray              # (KM3, 3, 3) hull rotation, link rotation, rotated inertia
    m6: np.ndarray              # (KM6, 6, 6) Cholesky factor, articulated hull inertia
    v6: np.ndarray              # (KV6, 6) hull-level spatial vectors
    i6: np.ndarray              # (6,) int, free DOF indices
    link_I: np.ndarray          # (nlink, 6, 6) spatial inertia about O, current configuration
    link: np.ndarray            # (nlink, KLINK)
    wheel: np.ndarray           # (nwheel, KWHEEL)
    samples: np.ndarray         # (KSAMP, max_samples)
    side: np.ndarray            # (2, KSIDE)
    # (2,) friction switches: [0] 0 while settling (the massless patches' friction and the soil's
    # shear off); [1] 0 in the first phase of settling, which frees the shoes' ground stick along
    # the chain (sim/run.py _settle).
    mu_scale: np.ndarray
    counter: np.ndarray         # (1,) int, steps since the run started
    shoe: np.ndarray            # (nshoe, KSHOE) segmented track scratch
    # Soft soil: the memory of the grid's cells is state (carried from settling into the run and
    # saved as the sinkage map); the window says which cells are held; the nodes are scratch.
    soil_window: np.ndarray = np.zeros(NWINDOW, np.int64)   # (NWINDOW,) int
    soil_cells: np.ndarray = np.zeros((1, NCELL))          # (ncell, NCELL)
    soil_nodes: np.ndarray = np.zeros((KNODE, 1))          # (KNODE, max_nodes)


def make_workspace(nlink: int, nwheel: int, max_samples: int, nshoe: int = 0, soil_window=None,
                   soil_cells=None, soil_nodes: int = 1) -> Workspace:
    z = np.zeros
    return Workspace(m3=z((KM3, 3, 3)), m6=z((KM6, 6, 6)), v6=z((KV6, 6)), i6=z(6, np.int64),
                     link_I=z((nlink, 6, 6)), link=z((nlink, KLINK)), wheel=z((nwheel, KWHEEL)),
                     samples=z((KSAMP, max_samples)), side=z((2, KSIDE)), mu_scale=np.ones(2),
                     counter=z(1, np.int64), shoe=z((nshoe, KSHOE)),
                     soil_window=z(NWINDOW, np.int64) if soil_window is None else soil_window,
                     soil_cells=z((1, NCELL)) if soil_cells is None else soil_cells,
                     soil_nodes=z((KNODE, max(1, soil_nodes))))


def no_chain() -> np.ndarray:
    return np.zeros((2, NCHAIN))
