"""The band's arrays from the vehicle file (model/band.py): the loop of circles per side, its rest
length and stretch stiffness, the top run's sag table, from the same closed form of the parked
chain the massless model's pre-tension comes from (track/segmented/build.py static_geometry),
so that a parked band holds the tension a parked segmented chain settles at.

The belt is the segmented chain's: it wraps the pins' circles (_wrap_loop: the sprocket's pitch
circle, every other wheel grown to carry the links' chords), stretches as its N bushings in
series (k_b c_0 per unit strain), and its top run sags under the shoes' weight (top_run_sag,
tabulated in tension at the parked geometry: the top run's supports are the hull's, and move
little). Its rest length is what that belt and sag take, unstretched, at the chain's parked
state (seg.parked: the links resting on the wheels' faces, not on the pins' circles), so that
parked it holds the tension the chain settles at.
"""
from __future__ import annotations

import math

import numpy as np

from ...errors import SpecError
from ...model import band as B
from ...model.layout import ROLE_IDLER
from ...spec.derived import belt_geometry, loop_geometry
from ..segmented import build as seg

#: Sag table: ln T from T_static / SAG_SPAN to T_static * SAG_SPAN in SAG_ROWS rows.
SAG_ROWS = 41
SAG_SPAN = 100.0


def side_rows(a, wheel_rows, weight, nsides, n_roadwheels, cg_x, g, r_eff, polygon):
    """Side ``a``'s (band row, circles, sag table). ``wheel_rows``: {'sprocket': row, ...} of its
    outline's wheels in Model.wheel; ``polygon``: the sprocket's and idler's wraps are links (partial)."""
    tension, q, static, kb, cb = seg.parked(a, weight, nsides, n_roadwheels, cg_x, g)
    p = a.track.pitch
    lo, hi = a.idler.mount.travel
    q0 = seg.tensioned_lift(a)
    c0 = p if -hi < q0 < -lo else seg.chain_pins(a, lift=q0)[1]
    names = belt_geometry(a)["names"]
    if len(names) > B.MAX_CIRCLES:
        raise SpecError("vehicle.tracks", len(names), f"the band wraps at most {B.MAX_CIRCLES} wheels a side")
    design_loop = seg._wrap_loop(a, 0.0)
    circ = np.zeros((B.MAX_CIRCLES, B.BANDC_NCOL))
    for i, (nm, (cx, cz, r)) in enumerate(zip(names, design_loop)):
        circ[i, B.BANDC_ROW] = wheel_rows.get(nm, -1)
        circ[i, B.BANDC_X], circ[i, B.BANDC_Z], circ[i, B.BANDC_R] = cx, cz, r
        if polygon and nm == "sprocket":
            circ[i, B.BANDC_PITCHES] = a.sprocket.teeth
            circ[i, B.BANDC_TRAVEL] = 1.0
        elif polygon and nm == "idler":
            step = 2.0 * math.asin(min(1.0, p / (2.0 * r)))
            circ[i, B.BANDC_PITCHES] = 2.0 * math.pi / step
            circ[i, B.BANDC_TRAVEL] = r_eff * step / p
    row = np.zeros(B.BAND_NCOL)
    row[B.BAND_N] = len(names)
    row[B.BAND_ORIENT] = -1.0                      # loop_geometry's wrap order runs clockwise
    # The belt round the pins' circles at the parked state, its sag and stretch there, is the
    # chain's path round the wheels' faces: unstretched, this long.
    wheels = static.model_copy(update={"idler": a.idler})         # the link's q counts from the design
    parked_length = loop_geometry(seg._wrap_loop(wheels, q))["length"] + seg.top_run_sag(wheels, q, tension, g)
    row[B.BAND_REST] = parked_length / (1.0 + tension / (kb * c0)) if tension > 0.0 else \
        loop_geometry(seg._wrap_loop(a, q0))["length"]
    row[B.BAND_K] = kb * c0
    row[B.BAND_TAU] = cb / kb
    row[B.BAND_MPRIME] = a.track.shoe_mass / p
    t_ref = max(tension, 1e-6 * kb * c0)     # a slack chain: its sag table about a small tension
    lnt = np.linspace(math.log(t_ref / SAG_SPAN), math.log(t_ref * SAG_SPAN), SAG_ROWS)
    sag = np.array([max(seg.top_run_sag(static, q, math.exp(u), g), 1e-12) for u in lnt])
    row[B.BAND_LNT0] = lnt[0]
    row[B.BAND_DLNT] = lnt[1] - lnt[0]
    row[B.BAND_NSAG] = SAG_ROWS
    row[B.BAND_LNT_START] = math.log(t_ref)
    return row, circ, np.log(sag), (tension, q, static)


def arrays(gear, polygon=False):
    """Model.band, band_circle, band_sag for every side of ``gear``, the parked states, and the
    channels' side names."""
    from ...compiler.gear import SIDES
    band = np.zeros((2, B.BAND_NCOL))
    circles = np.zeros((2, B.MAX_CIRCLES, B.BANDC_NCOL))
    sag = np.zeros((2, SAG_ROWS))
    n_rw = sum(len(a.roadwheels) for a in gear.sides)
    g = gear.weight / gear.total_mass
    parked = []
    for si, a in enumerate(gear.sides):
        rows = {}
        for k in range(gear.nwheel):
            if gear.wheel["side"][k] == si:
                rows[gear.wheel["name"][k].split(".", 1)[1]] = k
        band[si], circles[si], sag[si], state = side_rows(a, rows, gear.weight, len(gear.sides), n_rw,
                                                          gear.hull_com[0], g, gear.side_par["r_eff"][si], polygon)
        parked.append(state)
    return {"band": band, "band_circle": circles, "band_sag": sag}, parked, [SIDES[si] for si in range(len(gear.sides))]


def idler_rate(a, gear, si, band_row, sag_row, parked, with_tensioner=True):
    """(stiffness, inertia, lever) of the idler's link on the band and its tensioner, joint units,
    parked: dT/dL (dL/dq)^2 with dT/dL = 1 / (L0 / K - dsag/dT), plus the tensioner's rate; the
    lever turns a force at the idler into joint units (1 on a slide)."""
    tension, q, static = parked
    l0, k = band_row[B.BAND_REST], band_row[B.BAND_K]
    u = math.log(max(tension, 1e-9))
    x = (u - band_row[B.BAND_LNT0]) / band_row[B.BAND_DLNT]
    i = int(min(max(x, 0), SAG_ROWS - 2))
    slope = (sag_row[i + 1] - sag_row[i]) / band_row[B.BAND_DLNT]
    sag = math.exp(sag_row[i] + (x - i) * (sag_row[i + 1] - sag_row[i]))
    dtdl = 1.0 / (l0 / k - sag * slope / max(tension, 1e-9))
    lo, hi = a.idler.mount.travel
    h = 1e-4 * (hi - lo)
    dldq = (loop_geometry(seg._wrap_loop(static, q + h))["length"]
            - loop_geometry(seg._wrap_loop(static, q - h))["length"]) / (2 * h)
    j = gear.wheel["link"][gear.wheel_row(si, ROLE_IDLER)]
    mount, idl = a.idler.mount, a.idler
    if mount.type == "slider":
        inertia, lever = idl.mass + mount.carrier_mass, 1.0
    else:
        lever = math.hypot(idl.position[0] - mount.pivot[0], idl.position[1] - mount.pivot[1])
        inertia = idl.mass * lever ** 2 + mount.inertia[1] + mount.mass * (lever / 2) ** 2
    return dtdl * dldq ** 2 + (gear.link["k"][j] if with_tensioner else 0.0), inertia, lever
