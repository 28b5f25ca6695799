"""The band's tension and its pull on every wheel it wraps: the track as one continuous elastic
belt (Madsen et al. 2010, section 1.1: the super-element track, "a continuous flexible band"), on
top of the massless track's ground contact (track/massless/forces.py, RobSim).

Per side, each step:
1. the loop round the current wheel centres: between consecutive circles of the wrap (sprocket,
   support rollers, idler, road wheels) the common tangent with the loop's inside on one side,
   whose length is sqrt(D^2 - (r_i - r_j)^2), and round each circle the arc r theta the belt turns
   through; L the sum. theta is signed: a road wheel pressed up by a bump above its neighbours'
   line bends the belt the other way, and shortens the loop;
2. the band's one elastic coordinate, its stretch: a belt of rest length L0 and stretch stiffness
   K (the chain's bushings in series) whose top run sags under its own weight must fill the loop,
   L + sag(T) = L0 (1 + T / K), sag(T) the top run's extra length at tension T (a table from the
   chain's own closed form, track/segmented/build.py top_run_sag). Massless, it takes that
   tension at once: Newton's method in ln T, from the static tension, so the tension is a function
   of the state alone. Kelvin-Voigt damping of the stretch adds (c_b / k_b) dT/dt;
3. every circle takes T (d_out - d_in) (d the unit direction of each span along the loop):
   -T times the gradient of L, a self-equilibrated set that lifts the end road wheels at the
   ramps, pulls the sprocket and the idler in and pushes the idler's tensioner. One tension all
   round: the traction's tight side (a chain's spans from the ground to the sprocket carry the
   drive on top of it) is not in the band; it reaches the hull at the ground's patches, as in
   the massless model. (Loading the tight side with the patches' instantaneous friction, which
   moves with the hull, fed the idler's motion back into its own force and made it flutter.)

The partial track (seed 000's M4, "Real-time simulation of a high speed multibody tracked
vehicle", Kim et al., section 2.4) adds links on the sprocket's and the idler's wraps: there the
belt is a polygon of pins a pitch apart that turns with the wheel, so where a span leaves the wrap
it leaves from the pin nearest its tangent (the support radius r cos(delta), delta the angle from
that pin to the tangent's normal, at most pi / n): the chordal action that makes a chain's
tension pulse at the tooth-passing frequency, which a smooth belt has not. Links enter the wrap at
one tangent and leave at the other as the wheel turns.

In both, the belt's mass m' per metre going round the loop at the track's speed v takes m' v^2
of the tension as the centripetal force of its wraps, the same all round (a closed loop), so the
wheels feel T - m' v^2.
"""
from __future__ import annotations

import math

from ..._jit import njit
from ...chassis.spatial import add_point_force
from ...model.band import (BAND_DLNT, BAND_K, BAND_LNT0, BAND_LNT_START, BAND_MPRIME, BAND_N, BAND_NSAG, BAND_ORIENT,
                           BAND_REST, BAND_TAU, BANDC_PITCHES, BANDC_R, BANDC_ROW,
                           BANDC_TRAVEL, BANDC_X, BANDC_Z, WS_BAND_CX, WS_BAND_CZ, WS_BAND_DX, WS_BAND_DZ, WS_BAND_L,
                           WS_BAND_NX, WS_BAND_NZ, WS_BAND_TURN, WS_BAND_VX, WS_BAND_VZ, WS_BANDSIDE_LENGTH, WS_BANDSIDE_SAG,
                           WS_BANDSIDE_T)
from ...model.layout import LAYOUT_DRIVE, LAYOUT_V, SIDE_Y, WS_SIDE_VT, WS_V6_FHULL, WS_WHEEL_C, WS_WHEEL_F, WS_WHEEL_V

NEWTON_STEPS = 16


@njit(inline="always")
def _span(cix, ciz, ri, cjx, cjz, rj, orient):
    """Common tangent from circle i to circle j with the loop's inside on the left (orient +1) or
    right (-1): (unit direction dx, dz, length, outward normal nx, nz)."""
    ex, ez = cjx - cix, cjz - ciz
    dist = math.sqrt(ex * ex + ez * ez)
    ex /= dist
    ez /= dist
    sa = (ri - rj) / dist
    ca = math.sqrt(max(0.0, 1.0 - sa * sa))
    # Outward normal: n.e = (r_i - r_j) / D, on the outside of the direction of travel.
    px, pz = orient * ez, -orient * ex
    nx, nz = ca * px + sa * ex, ca * pz + sa * ez
    lx = cjx - cix + (rj - ri) * nx
    lz = cjz - ciz + (rj - ri) * nz
    length = math.sqrt(lx * lx + lz * lz)
    if length < 1e-12:
        return ex, ez, 0.0, nx, nz
    return lx / length, lz / length, length, nx, nz


@njit(inline="always")
def _support(r, n_pins, pin0, nx, nz):
    """A polygon of ``n_pins`` pins on a circle of radius r, the first at angle pin0: its support
    radius along the unit normal (nx, nz), r cos(delta) with delta the angle to the nearest pin."""
    if n_pins <= 0.0:
        return r
    step = 2.0 * math.pi / n_pins
    a = math.atan2(nz, nx) - pin0
    delta = a - step * math.floor(a / step + 0.5)
    return r * math.cos(delta)


@njit
def _wrap_integral(r, n_pins, pin0, phi):
    """A primitive in phi of the support radius r cos(delta(phi)) of ``n_pins`` pins (pin0 the
    first one's angle), scaled so that a whole pitch of it is the arc r 2 pi / n rather than the
    chord 2 r sin(pi / n): the belt's rest length is measured round the pins' circle (build.py),
    and what the polygon adds is its pulsation about that."""
    step = 2.0 * math.pi / n_pins
    u = phi - pin0
    k = math.floor(u / step + 0.5)
    half = math.sin(0.5 * step)
    return r * (2.0 * k * half + math.sin(u - k * step) + half) * (0.5 * step / half)


@njit
def _sag(model, s, u):
    """(sag, d sag / d ln T) of side s's top run at ln T = u: ln sag linear in ln T on the table,
    and beyond it the shallow chain's sag ~ 1 / T^2."""
    row = model.band[s]
    tab = model.band_sag[s]
    n = int(row[BAND_NSAG])
    if n == 0:
        return 0.0, 0.0
    x = (u - row[BAND_LNT0]) / row[BAND_DLNT]
    if x <= 0.0:
        slope = -2.0
        ln = tab[0] + slope * x * row[BAND_DLNT]
    elif x >= n - 1:
        slope = -2.0
        ln = tab[n - 1] + slope * (x - (n - 1)) * row[BAND_DLNT]
    else:
        i = int(x)
        f = x - i
        slope = (tab[i + 1] - tab[i]) / row[BAND_DLNT]
        ln = tab[i] + f * (tab[i + 1] - tab[i])
    sag = math.exp(ln)
    return sag, sag * slope


@njit
def band_tension(model, s, length):
    """The tension T at which side s's band, stretched, fills a loop of ``length`` with its sag:
    L + sag(T) = L0 (1 + T / K); dT / dL there, and the sag."""
    row = model.band[s]
    l0, k = row[BAND_REST], row[BAND_K]
    u = row[BAND_LNT_START]
    for _ in range(NEWTON_STEPS):
        t = math.exp(u)
        sag, dsag = _sag(model, s, u)
        g = length + sag - l0 * (1.0 + t / k)
        dg = dsag - l0 * t / k             # d g / d ln T < 0: more tension, less sag, more stretch
        du = -g / dg
        if du > 2.0:
            du = 2.0
        elif du < -2.0:
            du = -2.0
        u += du
        # 1e-10 of the tension: far below what the sag table resolves; the table's kinks can
        # keep a tighter test cycling to the last iteration.
        if abs(du) < 1e-10:
            break
    t = math.exp(u)
    sag, dsag = _sag(model, s, u)
    return t, 1.0 / (l0 / k - dsag / t), sag


@njit
def band_forces(model, ws, x):
    """Each side's band tension (ws.band_side) and its pull on the wheels it wraps (added to
    ws.wheel[:, WS_WHEEL_F]; on the hull at the support rollers), after the ground contact."""
    lay = model.layout
    ww = ws.wheel
    f_hull = ws.v6[WS_V6_FHULL]
    ov = lay[LAYOUT_V]
    wy = x[ov + 1]
    vox, voz = x[ov + 3], x[ov + 5]
    od = lay[LAYOUT_DRIVE]
    for s in range(2):
        row = model.band[s]
        n = int(row[BAND_N])
        if n == 0:
            continue
        circ = model.band_circle[s]
        sp = ws.band[s]
        orient = row[BAND_ORIENT]
        angle = x[od + s]
        for i in range(n):
            k = int(circ[i, BANDC_ROW])
            if k >= 0:
                cx, cz = ww[k, WS_WHEEL_C], ww[k, WS_WHEEL_C + 2]
                # Relative to the hull: the wheel's velocity less the hull's at its centre.
                sp[i, WS_BAND_VX] = ww[k, WS_WHEEL_V] - (vox + wy * cz)
                sp[i, WS_BAND_VZ] = ww[k, WS_WHEEL_V + 2] - (voz - wy * cx)
            else:
                cx, cz = circ[i, BANDC_X], circ[i, BANDC_Z]
                sp[i, WS_BAND_VX] = 0.0
                sp[i, WS_BAND_VZ] = 0.0
            sp[i, WS_BAND_CX] = cx
            sp[i, WS_BAND_CZ] = cz
        # Spans: the smooth tangents, then where a wrap is a polygon of pins, the tangent again
        # from the pins' support radii in that normal's direction.
        for i in range(n):
            j = i + 1 if i + 1 < n else 0
            ri, rj = circ[i, BANDC_R], circ[j, BANDC_R]
            cix, ciz, cjx, cjz = sp[i, WS_BAND_CX], sp[i, WS_BAND_CZ], sp[j, WS_BAND_CX], sp[j, WS_BAND_CZ]
            dx, dz, ln, nx, nz = _span(cix, ciz, ri, cjx, cjz, rj, orient)
            if circ[i, BANDC_PITCHES] > 0.0 or circ[j, BANDC_PITCHES] > 0.0:
                # A sprocket turning forward (about +y) turns its pins clockwise in (x, z).
                ri = _support(ri, circ[i, BANDC_PITCHES], -angle * circ[i, BANDC_TRAVEL], nx, nz)
                rj = _support(rj, circ[j, BANDC_PITCHES], -angle * circ[j, BANDC_TRAVEL], nx, nz)
                dx, dz, ln, nx, nz = _span(cix, ciz, ri, cjx, cjz, rj, orient)
            sp[i, WS_BAND_DX] = dx
            sp[i, WS_BAND_DZ] = dz
            sp[i, WS_BAND_NX] = nx
            sp[i, WS_BAND_NZ] = nz
            sp[i, WS_BAND_L] = ln
        # Length: spans plus arcs, each arc the signed turn from the span in to the span out; the
        # turns of a closed loop add up to one revolution, so a wrap past half a turn, which atan2
        # folds, is found by the sum and unfolded. On a polygon of pins the arc is the integral
        # of its support radius over the normals the wrap turns through (Cauchy's perimeter
        # formula): with the spans between the support lines' feet, the length of the path
        # round the pins, whose links' chords pass between them.
        length = 0.0
        turn = 0.0
        least, least_i = 1e300, 0
        rate = 0.0
        for i in range(n):
            h = i - 1 if i > 0 else n - 1
            ax, az = sp[h, WS_BAND_DX], sp[h, WS_BAND_DZ]
            bx, bz = sp[i, WS_BAND_DX], sp[i, WS_BAND_DZ]
            th = math.atan2(orient * (ax * bz - az * bx), ax * bx + az * bz)
            sp[i, WS_BAND_TURN] = th
            if th < least:
                least, least_i = th, i
            turn += th
            length += sp[i, WS_BAND_L]
            # dL/dt = sum over circles of (d_in - d_out) . v
            rate += (ax - bx) * sp[i, WS_BAND_VX] + (az - bz) * sp[i, WS_BAND_VZ]
        if turn < math.pi:
            sp[least_i, WS_BAND_TURN] += 2.0 * math.pi
        for i in range(n):
            h = i - 1 if i > 0 else n - 1
            th = sp[i, WS_BAND_TURN]
            npin = circ[i, BANDC_PITCHES]
            if npin > 0.0:
                pin0 = -angle * circ[i, BANDC_TRAVEL]
                phi = math.atan2(sp[h, WS_BAND_NZ], sp[h, WS_BAND_NX])
                r = circ[i, BANDC_R]
                length += orient * (_wrap_integral(r, npin, pin0, phi + orient * th) - _wrap_integral(r, npin, pin0, phi))
            else:
                length += circ[i, BANDC_R] * th
        t, dtdl, t_sag = band_tension(model, s, length)
        t_damp = row[BAND_TAU] * dtdl * rate
        tension = t + t_damp
        if tension < 0.0:
            tension = 0.0
        ws.band_side[s, WS_BANDSIDE_T] = tension
        ws.band_side[s, WS_BANDSIDE_LENGTH] = length
        ws.band_side[s, WS_BANDSIDE_SAG] = t_sag
        vt = ws.side[s, WS_SIDE_VT]
        relief = row[BAND_MPRIME] * vt * vt
        y = model.side[s, SIDE_Y]
        for i in range(n):
            h = i - 1 if i > 0 else n - 1
            t = max(0.0, tension - relief)
            fx = t * (sp[i, WS_BAND_DX] - sp[h, WS_BAND_DX])
            fz = t * (sp[i, WS_BAND_DZ] - sp[h, WS_BAND_DZ])
            k = int(circ[i, BANDC_ROW])
            if k >= 0:
                ww[k, WS_WHEEL_F] += fx
                ww[k, WS_WHEEL_F + 2] += fz
            else:
                add_point_force(f_hull, sp[i, WS_BAND_CX], y, sp[i, WS_BAND_CZ], fx, 0.0, fz)
