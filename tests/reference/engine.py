"""The one place the physics tests read and call the engine's packed arrays (build/layout.py),
so a layout change touches this file only.

``chassis(model)`` gives the reference (reference/chassis.py) a plain description with named
attributes; ``accelerations`` calls the engine's articulated-body kernel on a built model;
``with_chassis`` writes a modified description back into a Model.
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from grouser.model import layout as L
from grouser.chassis.dynamics import articulated_accelerations, update_link_inertias


def chassis(model):
    link = model.link
    return SimpleNamespace(
        hull_mass=float(model.hull_mass), hull_com=np.array(model.hull_com, float),
        hull_I=np.array(model.hull_I, float),
        link_type=link[:, L.LINK_TYPE].astype(np.int64), link_pivot=link[:, L.LINK_PIVOT:L.LINK_PIVOT + 3].copy(),
        link_axis=link[:, L.LINK_AXIS:L.LINK_AXIS + 3].copy(), link_S=link[:, L.LINK_S:L.LINK_S + 6].copy(),
        link_mass=link[:, L.LINK_MASS].copy(), link_com0=link[:, L.LINK_COM0:L.LINK_COM0 + 3].copy(),
        link_wheel0=link[:, L.LINK_WHEEL0:L.LINK_WHEEL0 + 3].copy(),
        link_inertia0=np.array(model.link_inertia0, float),
        link_sign=link[:, L.LINK_SIGN].copy(), link_k=link[:, L.LINK_K].copy(), link_c=link[:, L.LINK_C].copy(),
        link_preload=link[:, L.LINK_PRELOAD].copy(), link_lo=link[:, L.LINK_LO].copy(),
        link_hi=link[:, L.LINK_HI].copy(), link_stop_k=link[:, L.LINK_STOP_K].copy(),
        link_stop_c=link[:, L.LINK_STOP_C].copy())


def with_chassis(model, ch):
    """A Model with the hull and link inertial/joint data of ``ch`` (a ``chassis`` namespace)."""
    link = model.link.copy()
    link[:, L.LINK_TYPE] = ch.link_type
    link[:, L.LINK_PIVOT:L.LINK_PIVOT + 3] = ch.link_pivot
    link[:, L.LINK_AXIS:L.LINK_AXIS + 3] = ch.link_axis
    link[:, L.LINK_S:L.LINK_S + 6] = ch.link_S
    link[:, L.LINK_MASS] = ch.link_mass
    link[:, L.LINK_COM0:L.LINK_COM0 + 3] = ch.link_com0
    return model._replace(hull_mass=float(ch.hull_mass), hull_com=np.ascontiguousarray(ch.hull_com, float),
                          hull_I=np.ascontiguousarray(ch.hull_I, float), link=link,
                          link_inertia0=np.ascontiguousarray(ch.link_inertia0, float))


def accelerations(b, model, q, V, qd, f_hull, f_link, tau, mask=(1, 1, 1, 1, 1, 1)):
    """Engine hull spatial acceleration and joint accelerations, concatenated."""
    ws = b.workspace
    c = np.ascontiguousarray
    update_link_inertias(model.link, model.link_inertia0, ws.link_I, ws.link, ws.m3, c(q, float))
    ws.v6[L.WS_V6_FHULL, :] = f_hull
    ws.link[:, L.WS_LINK_F:L.WS_LINK_F + 6] = f_link
    ws.link[:, L.WS_LINK_TAU] = tau
    articulated_accelerations(model.hull_I, model.link, ws.link_I, ws.link, ws.m6, ws.v6, ws.i6,
                              c(V, float), c(qd, float), np.asarray(mask, float))
    return np.concatenate([ws.v6[L.WS_V6_AHULL].copy(), ws.link[:, L.WS_LINK_QDD].copy()])


def offsets(model):
    """State-vector offsets: q (links), V (hull), qd (links)."""
    lay = model.layout
    return SimpleNamespace(nl=int(lay[L.LAYOUT_NLINK]), q=int(lay[L.LAYOUT_Q]), V=int(lay[L.LAYOUT_V]), qd=int(lay[L.LAYOUT_QD]))


def wheels(model):
    """Per wheel: (side, link index or -1, radius, centre when fixed to the hull, active)."""
    w = model.wheel
    return [(int(r[L.WHEEL_SIDE]), int(r[L.WHEEL_LINK]), float(r[L.WHEEL_RADIUS]), r[L.WHEEL_C0:L.WHEEL_C0 + 3].copy(),
             bool(r[L.WHEEL_ACTIVE])) for r in w]


def sides(model):
    """Per side: (y, number of planes, kappa per plane)."""
    s = model.side
    return [(float(r[L.SIDE_Y]), int(r[L.SIDE_NPLANE]), float(r[L.SIDE_KAPPA])) for r in s]
