"""Spec -> Model: the flat arrays the kernels read, the workspace they write, and the inputs.

Mirrors MuJoCo's mjModel/mjData split (STYLE.md): ``Model`` never changes during a run,
``Workspace`` is scratch allocated once, the state is one float vector (build/state.py layout).
Arrays are named <entity>_<attribute> with their shape in a comment.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np


class Model(NamedTuple):
    # Hull rigid body (the hull with everything fixed to it lumped in), hull frame at O.
    hull_mass: float
    hull_com: np.ndarray            # (3,)
    hull_I: np.ndarray              # (6, 6) spatial inertia about O
    gravity: np.ndarray             # (3,) world
    dof_mask: np.ndarray            # (6,) int: free hull DOFs (w; v) in a run
    settle_mask: np.ndarray         # (6,) int: free hull DOFs while settling
    settle_damping: np.ndarray      # (6,) hull damping while settling
    # Suspension links (arm + road wheel, or sliding wheel), one DOF each.
    link_type: np.ndarray           # (nlink,) int: 0 revolute about y, 1 prismatic
    link_pivot: np.ndarray          # (nlink, 3)
    link_axis: np.ndarray           # (nlink, 3) prismatic direction
    link_S: np.ndarray              # (nlink, 6) motion subspace about O
    link_mass: np.ndarray           # (nlink,)
    link_com0: np.ndarray           # (nlink, 3) at q = 0
    link_inertia0: np.ndarray       # (nlink, 3, 3) about the com at q = 0
    link_wheel0: np.ndarray         # (nlink, 3) wheel centre at q = 0
    link_lift_sign: np.ndarray      # (nlink,) +1/-1: q * sign = lift (wheel up)
    link_k: np.ndarray              # (nlink,) spring, per unit lift
    link_c: np.ndarray              # (nlink,) damper
    link_preload: np.ndarray        # (nlink,) force/torque pushing the wheel down at q = 0
    link_lo: np.ndarray             # (nlink,) lift limits (stops)
    link_hi: np.ndarray
    link_stop_k: np.ndarray         # (nlink,)
    link_stop_c: np.ndarray
    link_settle_damping: np.ndarray  # (nlink,)
    # Wheels of the track outline, per side front to back (sprocket/idler/road wheels).
    wheel_side: np.ndarray          # (nwheel,) int
    wheel_role: np.ndarray          # (nwheel,) int: 0 sprocket, 1 road wheel, 2 idler
    wheel_link: np.ndarray          # (nwheel,) int, -1 when fixed to the hull
    wheel_radius: np.ndarray        # (nwheel,)
    wheel_c0: np.ndarray            # (nwheel, 3) centre when fixed to the hull
    wheel_active: np.ndarray        # (nwheel,) int: takes ground contact in this track model
    side_wheel_start: np.ndarray    # (2,) int
    side_wheel_count: np.ndarray    # (2,) int
    # Track per side.
    side_y: np.ndarray              # (2,)
    side_nplane: np.ndarray         # (2,) int
    plane_offset: np.ndarray        # (2, max_planes) lateral offset of each plane from side_y
    side_kappa: np.ndarray          # (2,) per plane
    side_hc: np.ndarray             # (2,) Hunt-Crossley damping, s/m
    side_mu: np.ndarray             # (2,)
    side_s0: np.ndarray             # (2,) friction anchor slip distance
    side_tau: np.ndarray            # (2,) friction anchor damping time
    side_rr: np.ndarray             # (2,) rolling resistance coefficient
    side_r_eff: np.ndarray          # (2,) sprocket radius + track thickness
    side_J: np.ndarray              # (2,) drive inertia about the sprocket axle
    use_factitious: int
    sample_spacing: float
    max_planes: int
    max_patches: int
    # State layout (offsets into the state vector).
    off_q: int
    off_V: int
    off_qd: int
    off_drive: int
    off_ctrl: int
    off_time: int
    anchor_offset: int
    state_size: int


class Inputs(NamedTuple):
    """Driver inputs: per-side (time, value) tables; for speed control row 0 is the target."""

    kind: int
    t: np.ndarray                   # (2, m)
    v: np.ndarray                   # (2, m)
    n: np.ndarray                   # (2,) int used length of each row
    kp: float
    ki: float
    integral_limit: float
    yaw_rate: float


class Workspace(NamedTuple):
    Rh: np.ndarray
    R3: np.ndarray
    I3: np.ndarray
    L6: np.ndarray
    IA: np.ndarray
    pA: np.ndarray
    free6: np.ndarray
    y6: np.ndarray
    tmp6a: np.ndarray
    tmp6b: np.ndarray
    tmp6c: np.ndarray
    f_hull: np.ndarray
    a_hull: np.ndarray
    link_I: np.ndarray
    link_com: np.ndarray
    link_wheel: np.ndarray
    link_U: np.ndarray
    link_c: np.ndarray
    link_D: np.ndarray
    link_u: np.ndarray
    f_link: np.ndarray
    tau: np.ndarray
    qdd: np.ndarray
    wheel_c: np.ndarray
    wheel_v: np.ndarray
    wheel_force: np.ndarray
    wheel_load: np.ndarray
    wheel_delta: np.ndarray
    ug: np.ndarray
    wg: np.ndarray
    seg: np.ndarray
    side_vt: np.ndarray
    side_omega_prev: np.ndarray
    side_torque: np.ndarray
    side_track_force: np.ndarray
    side_normal: np.ndarray
    mu_scale: np.ndarray
    counter: np.ndarray


def make_workspace(model: Model, max_samples: int) -> Workspace:
    nl = model.link_type.shape[0]
    nw = model.wheel_radius.shape[0]
    z = np.zeros
    return Workspace(
        Rh=np.eye(3), R3=np.eye(3), I3=z((3, 3)), L6=z((6, 6)), IA=z((6, 6)), pA=z(6),
        free6=z(6, np.int64), y6=z(6), tmp6a=z(6), tmp6b=z(6), tmp6c=z(6), f_hull=z(6), a_hull=z(6),
        link_I=z((nl, 6, 6)), link_com=z((nl, 3)), link_wheel=z((nl, 3)), link_U=z((nl, 6)),
        link_c=z((nl, 6)), link_D=np.ones(nl), link_u=z(nl), f_link=z((nl, 6)), tau=z(nl), qdd=z(nl),
        wheel_c=z((nw, 3)), wheel_v=z((nw, 3)), wheel_force=z((nw, 3)), wheel_load=z(nw),
        wheel_delta=z(nw), ug=z(max_samples), wg=z(max_samples), seg=z((max_samples, 3)), side_vt=z(2), side_omega_prev=z(2),
        side_torque=z(2), side_track_force=z(2), side_normal=z(2), mu_scale=np.ones(1),
        counter=z(1, np.int64))
