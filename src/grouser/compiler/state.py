"""Compiler stage 5, the state layout: where each part of the one state vector lies
(Model.layout), and how long the scratch buffers must be.

    [hull pose (3 + quaternion 4) | link q | hull velocity (6) | link qd | sprocket angles (2) and
     speeds (2) | the driver's memory (CONTROL) | time | friction anchors | shoe states | shoes'
     ground anchors | soil shear]
"""
from __future__ import annotations

from dataclasses import dataclass

from ..model.segmented import SHOE_NSTATE, SHOE_SOIL_NSTATE
from .gear import MAX_PLANES

HULL_POSE = 7          # position (3) and orientation quaternion (4)
HULL_VELOCITY = 6      # (w; v_O), body frame
DRIVE = 4              # two sprocket angles, then their speeds
CONTROL = 4            # the driver's memory (model/layout.py CTRL_*): state, so a replay repeats it
ANCHORS_PER_PATCH = 2  # friction anchors (x, y) of a contact patch


@dataclass
class StateLayout:
    q: int
    V: int
    qd: int
    drive: int
    ctrl: int
    time: int
    anchor: int
    shoe: int
    ganchor: int
    soil_j: int
    size: int
    nshoe: int
    max_patches: int
    soil_nodes: int


def state_layout(gear, nshoe: int, ground_points: int, soil, soil_nodes: int) -> StateLayout:
    """Stage 5. ``nshoe`` shoe bodies with ``ground_points`` ground anchors each (segmented);
    ``soil_nodes`` nodes per track plane of the massless track's bottom run on soil."""
    nl = gear.nlink
    max_patches = 2 * max(gear.side_count) - 1     # a patch per wheel and per span between wheels
    q = HULL_POSE
    V = q + nl
    qd = V + HULL_VELOCITY
    drive = qd + nl
    ctrl = drive + DRIVE
    time = ctrl + CONTROL
    anchor = time + 1
    shoe = anchor + ANCHORS_PER_PATCH * MAX_PLANES * max_patches * 2     # 2 sides
    ganchor = shoe + SHOE_NSTATE * nshoe
    size = ganchor + 2 * ground_points * nshoe
    soil_j = size
    if soil is not None:
        # Shear displacements: 2 per node of each track plane (massless); the shear state of
        # each shoe (segmented, model/segmented.py SHOE_SOIL_NSTATE).
        size += SHOE_SOIL_NSTATE * nshoe if nshoe else 2 * 2 * MAX_PLANES * soil_nodes
    return StateLayout(q, V, qd, drive, ctrl, time, anchor, shoe, ganchor, soil_j, size, nshoe,
                       max_patches, soil_nodes)
