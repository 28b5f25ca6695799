"""Massless track: wheel-terrain penetration-area forces and factitious irregularities between
wheels (RobSim, "Real-time model for simulation of tracked vehicles", sections 3.3-3.5).

Per track plane (fixed in the hull frame, RobSim Fig. 6):
1. the terrain-plane intersection is sampled as a polyline under the track's bottom run;
2. each wheel of the track outline (sprocket, road wheels, idler) takes F = kappa*S from its
   penetration area S into every polyline segment (eqs. 1-3, contact/area_law.py), normal to the
   segment, summed over segments;
3. between adjacent wheels, where the polyline pierces the straight track line, a factitious
   irregularity of the mean depth is pressed into both wheels with a stiffness that falls linearly
   with the wheel's distance from the irregularity (full kappa at the wheel, RobSim Figs. 8-9).
Several planes per track (inner and outer edge, RobSim Fig. 11) each carry kappa / planes.

Traction, which RobSim leaves to the vehicle model, acts at each patch as regularized Coulomb
friction (contact/friction.py) on the slip between the track material - moving at the sprocket's
speed relative to the hull - and the ground. It is applied to the hull at the patch, since a free
road wheel passes no tangential load; normal forces go to the wheels and so through the arms.

A delayed road input (terrain road_input: delayed, Kim et al. section 3.1 and Fig. 8; the wheeled
model and its presets) gives each wheel level ground at the profile's height at its design
station, so every wheel meets the same road as a time signal, delayed by its design distance
behind the front wheel over the speed.

A static track tension (track.massless.pretension, RobSim's track has none) starts each wheel's
force at its pull T (d_out - d_in) from the belt (build/compile.py pretension_pulls); the wheel's
load channel stays the ground's force alone.

Each direct contact also records its stiffness and damping along its normal on the wheel
(contact/area_law.py add_normal_rates) for the implicit step (chassis/implicit.py). The
factitious irregularities are left to the explicit part: their depth is measured from the
wheels' own sinkage, so a wheel in contact moves them hardly at all, and their stiffness falls
off with the distance from the wheel.
"""
from __future__ import annotations

import math

from ..._jit import njit
from ...chassis.spatial import add_point_force
from ...contact.area_law import add_normal_rates, area_law_rates, flat_force, polyline_overlap
from ...contact.friction import anchor_friction
from ...model.layout import (WS_WHEEL_CN, WS_WHEEL_KN, LAYOUT_ANCHOR, LAYOUT_V, WS_M3_HULL, SIDE_COUNT, SIDE_HC, SIDE_KAPPA, SIDE_MU, SIDE_NPLANE, SIDE_S0, SIDE_START, SIDE_TAU, SIDE_Y, WS_V6_FHULL, WHEEL_ACTIVE, WHEEL_C0, WHEEL_RADIUS, WS_WHEEL_C, WS_WHEEL_DELTA, WS_WHEEL_F, WS_WHEEL_LOAD, WS_WHEEL_V, WS_SIDE_NORMAL, WS_SIDE_PULL, WS_SIDE_VT)
from ...model.massless import (MASSLESS_FACTITIOUS, MASSLESS_MAXPATCHES, MASSLESS_MAXPLANES, MWHEEL_PULL, WS_SPAN_LENGTH, WS_SPAN_LX, WS_SPAN_LZ, WS_SPAN_NX, WS_SPAN_NZ, WS_SPAN_T1X, WS_SPAN_T1Z, WS_SAMPLE_QGX, WS_SAMPLE_QGY, WS_SAMPLE_QH, WS_SAMPLE_QX, WS_SAMPLE_QY, WS_SAMPLE_QZ, WS_SAMPLE_U, WS_SAMPLE_W)
from ...terrain.model import DELAYED
from ...terrain.query import heights_slopes

@njit
def _sample_plane(terrain, ww, radius, station, active, first, last, spacing, smp, yp, pos, R):
    """Ground polyline (u, w) in the plane y = yp, hull frame, under the bottom run of the wheels
    first..last (rows of ww, hull frame), at u = u0 - i*h, into smp[WS_SAMPLE_U], smp[WS_SAMPLE_W].
    A delayed road input (terrain.road_input, Kim et al. Fig. 8) puts the samples nearest wheel k
    of those in contact (``active``) on level ground at the profile's height at the wheel's design
    station, the hull's x plus ``station[k]`` (its design x). Returns (n, u0, h)."""
    delayed = terrain.road_input == DELAYED
    ka = first
    while ka < last and active[ka] == 0.0:
        ka += 1
    ug, wg = smp[WS_SAMPLE_U], smp[WS_SAMPLE_W]
    qx, qy, qz = smp[WS_SAMPLE_QX], smp[WS_SAMPLE_QY], smp[WS_SAMPLE_QZ]
    front = ww[first, WS_WHEEL_C] + radius[first]
    rear = ww[last, WS_WHEEL_C] - radius[last]
    # Samples on a lattice fixed in the world along the heading, so the polyline a wheel meets
    # stays put as the vehicle moves and a sharp edge does not flicker between samples.
    ex, ey = R[0, 0], R[1, 0]
    cu = math.sqrt(ex * ex + ey * ey)
    s0 = (pos[0] + R[0, 1] * yp) * ex / cu + (pos[1] + R[1, 1] * yp) * ey / cu
    h = spacing / cu
    u0 = (math.ceil((s0 + cu * front) / spacing) * spacing - s0) / cu
    n = int((u0 - rear) / h) + 2
    if n > ug.shape[0]:
        n = ug.shape[0]
    k = first
    for i in range(n):
        u = u0 - i * h
        # Guess the ground at the bottom of the nearest wheel ...
        while k < last and abs(ww[k + 1, WS_WHEEL_C] - u) < abs(ww[k, WS_WHEEL_C] - u):
            k += 1
        w = ww[k, WS_WHEEL_C + 2] - radius[k]
        ug[i] = u
        wg[i] = w
        qx[i] = pos[0] + R[0, 0] * u + R[0, 1] * yp + R[0, 2] * w
        qy[i] = pos[1] + R[1, 0] * u + R[1, 1] * yp + R[1, 2] * w
        qz[i] = pos[2] + R[2, 0] * u + R[2, 1] * yp + R[2, 2] * w
        if delayed:
            # The road where the wheel's design position is, not where its arm or the pitch put
            # it; the nearest wheel that meets the ground owns the sample, so that a wheel that
            # does not (an idler, a sprocket) puts no step under one that does.
            nxt = ka + 1
            while nxt <= last and active[nxt] == 0.0:
                nxt += 1
            while nxt <= last and abs(ww[nxt, WS_WHEEL_C] - u) < abs(ww[ka, WS_WHEEL_C] - u):
                ka = nxt
                nxt += 1
                while nxt <= last and active[nxt] == 0.0:
                    nxt += 1
            qx[i] = pos[0] + station[ka]
    qh, qgx, qgy = smp[WS_SAMPLE_QH], smp[WS_SAMPLE_QGX], smp[WS_SAMPLE_QGY]
    heights_slopes(terrain, qx, qy, qz, n, qh, qgx, qgy)
    if delayed:
        for i in range(n):
            qgx[i] = 0.0
            qgy[i] = 0.0
    # ... then one Newton step along the plane's vertical (hull z) with the terrain's slope: exact
    # on planar ground whatever the hull's tilt, second order in the guess's error elsewhere.
    rz, rxz, ryz = R[2, 2], R[0, 2], R[1, 2]
    for i in range(n):
        wg[i] += (qh[i] - qz[i]) / (rz - qgx[i] * rxz - qgy[i] * ryz)
    return n, u0, h


@njit
def _pair_lines(ww, spans, radius, first, count):
    """Lower common tangent of each pair of adjacent wheels (the straight track between them),
    from their centres in ww into spans[k] (model/massless.py WS_SPAN_*): unit normal towards the
    wheels, first tangent point, unit direction and length. The same for every track plane of a
    side."""
    for kk in range(count - 1):
        k1 = first + kk
        k2 = k1 + 1
        r1, r2 = radius[k1], radius[k2]
        c1x, c1z = ww[k1, WS_WHEEL_C], ww[k1, WS_WHEEL_C + 2]
        ex, ez = ww[k2, WS_WHEEL_C] - c1x, ww[k2, WS_WHEEL_C + 2] - c1z
        dist = math.sqrt(ex * ex + ez * ez)
        ex /= dist
        ez /= dist
        # Unit normal n (towards the wheels) with n.e = (r2 - r1) / dist.
        sa = (r2 - r1) / dist
        ca = math.sqrt(max(0.0, 1.0 - sa * sa))
        qx, qz = ez, -ex
        if qz < 0.0:
            qx, qz = -qx, -qz
        nx, nz = ca * qx + sa * ex, ca * qz + sa * ez
        t1x, t1z = c1x - r1 * nx, c1z - r1 * nz
        lx = ww[k2, WS_WHEEL_C] - r2 * nx - t1x
        lz = ww[k2, WS_WHEEL_C + 2] - r2 * nz - t1z
        span = math.sqrt(lx * lx + lz * lz)
        spans[k1, WS_SPAN_NX] = nx
        spans[k1, WS_SPAN_NZ] = nz
        spans[k1, WS_SPAN_T1X] = t1x
        spans[k1, WS_SPAN_T1Z] = t1z
        spans[k1, WS_SPAN_LX] = lx / span if span > 1e-9 else 0.0
        spans[k1, WS_SPAN_LZ] = lz / span if span > 1e-9 else 0.0
        spans[k1, WS_SPAN_LENGTH] = span


#: |sum of l n| / sum of l below which the ground inside a wheel is an edge, not a surface: the
#: normals spread by some 15 deg on average (a stair nose's tread and riser differ by 90 deg; a
#: class D road's slopes under a wheel by a few).
EDGE_RESULTANT = math.cos(math.radians(15.0))


@njit
def _wrap_direction(spans, first, count, kk, nx, nz):
    """The ground's force on wheel kk of a side, turned into the arc the belt wraps on it.

    The belt lies between a wheel and the ground: it wraps the wheel from the tangent point of the
    span ahead (pair kk-1, normal n_f) to that of the span behind (pair kk, normal n_r), and ground
    anywhere else meets a straight span first, which the factitious irregularities carry along
    the span's normal. So a stair nose that the area law finds ahead of a road wheel's bottom -
    whose mean normal would point back down the stairs, hooking the wheel on the nose as if it had
    no track - presses the wheel along the nearest normal of the wrap: the rail's, on a rigid rail
    of equal wheels (n_f = n_r). The first wheel's wrap runs on round its front (no bound ahead),
    the last one's round its back. Angles phi = atan2(n_x, n_z) in the plane, growing front to
    back along the bottom run. On flat ground the belt lies on the ground, n_f = n_r = the ground's
    normal, and nothing changes."""
    phi = math.atan2(nx, nz)
    lo, hi = -math.pi, math.pi
    if kk > 0:
        lo = math.atan2(spans[first + kk - 1, WS_SPAN_NX], spans[first + kk - 1, WS_SPAN_NZ])
    if kk < count - 1:
        hi = math.atan2(spans[first + kk, WS_SPAN_NX], spans[first + kk, WS_SPAN_NZ])
    if lo > hi:
        lo, hi = hi, lo
    if phi < lo:
        return math.sin(lo), math.cos(lo)
    if phi > hi:
        return math.sin(hi), math.cos(hi)
    return nx, nz


@njit
def _patch(state, aidx, n_force, nx, nz, px, pz, vx, vy, vz, yp, mu, dt, s0, tau, vt, f_hull):
    """Friction at one patch: normal (nx, nz) in the plane, point (px, yp, pz), point velocity v.

    Returns the force along the track (front to back) that the ground puts on the track."""
    # Track tangent (front to back) and lateral axis, hull frame.
    tx, tz = -nz, nx
    st = vx * tx + vz * tz + vt
    ft, fl = anchor_friction(state, aidx, mu * n_force, st, vy, dt, s0, tau)
    add_point_force(f_hull, px, yp, pz, ft * tx, fl, ft * tz)
    return ft


@njit
def start_wheel_force(model, ww, k):
    """Wheel k's force for this step starts at its pull from the track's static pre-tension
    (track.massless.pretension, on the wheels the belt wraps); its load channel, the ground's
    force alone, at 0."""
    ww[k, WS_WHEEL_F] = model.massless_wheel[k, MWHEEL_PULL]
    ww[k, WS_WHEEL_F + 1] = 0.0
    ww[k, WS_WHEEL_F + 2] = model.massless_wheel[k, MWHEEL_PULL + 1]
    ww[k, WS_WHEEL_LOAD] = 0.0
    for i in range(3):
        ww[k, WS_WHEEL_KN + i] = 0.0
        ww[k, WS_WHEEL_CN + i] = 0.0


@njit
def massless_forces(model, terrain, ws, state, dt):
    """Normal forces on the wheels (ws.wheel[:, WS_WHEEL_F], hull frame) and traction on the hull
    (ws.v6[WS_V6_FHULL]); per side the ground's pull along the track and the total normal load."""
    lay = model.layout
    ml = model.massless
    factitious = ml[MASSLESS_FACTITIOUS]
    R = ws.m3[WS_M3_HULL]
    pos = state[0:3]
    f_hull = ws.v6[WS_V6_FHULL]
    ww = ws.wheel
    spans = ws.span
    smp = ws.samples
    ug, wg = smp[WS_SAMPLE_U], smp[WS_SAMPLE_W]
    wheel_radius = model.wheel[:, WHEEL_RADIUS]
    wheel_station = model.wheel[:, WHEEL_C0]
    spacing = model.sample_spacing
    for k in range(ww.shape[0]):
        start_wheel_force(model, ww, k)
    ov = lay[LAYOUT_V]
    wx, wy, wz = state[ov], state[ov + 1], state[ov + 2]
    for side in range(2):
        sp = model.side[side]
        mu = sp[SIDE_MU] * ws.mu_scale[0]
        kappa = sp[SIDE_KAPPA]
        hc = sp[SIDE_HC]
        first = int(sp[SIDE_START])
        count = int(sp[SIDE_COUNT])
        ws.side[side, WS_SIDE_NORMAL] = 0.0
        ws.side[side, WS_SIDE_PULL] = 0.0
        if count == 0:
            continue
        s0 = sp[SIDE_S0]
        tau = sp[SIDE_TAU]
        vt = ws.side[side, WS_SIDE_VT]
        pull = 0.0
        normal = 0.0
        if factitious:
            _pair_lines(ww, spans, wheel_radius, first, count)
        for plane in range(int(sp[SIDE_NPLANE])):
            yp = sp[SIDE_Y] + model.plane_offset[side, plane]
            n, u0, h = _sample_plane(terrain, ww, wheel_radius, wheel_station, model.wheel[:, WHEEL_ACTIVE], first,
                                     first + count - 1, spacing, smp, yp, pos, R)
            inv_h = 1.0 / h
            abase = lay[LAYOUT_ANCHOR] + ((side * ml[MASSLESS_MAXPLANES] + plane) * ml[MASSLESS_MAXPATCHES]) * 2
            # Direct wheel-terrain contacts.
            for kk in range(count):
                k = first + kk
                ww[k, WS_WHEEL_DELTA] = 0.0
                if model.wheel[k, WHEEL_ACTIVE] == 0.0:
                    continue
                r = wheel_radius[k]
                cx, cz = ww[k, WS_WHEEL_C], ww[k, WS_WHEEL_C + 2]
                # Only the segments under the wheel's chord: samples are evenly spaced in u.
                i0 = max(0, int((u0 - (cx + r)) * inv_h) - 1)
                i1 = min(n - 1, int((u0 - (cx - r)) * inv_h) + 1)
                top = -1e300
                for i in range(i0, i1 + 1):
                    top = max(top, wg[i])
                if top <= cz - r:
                    continue
                # The ground can only reach the circle where its bottom arc is below the highest
                # sample: |u - cx| < sqrt(R^2 - (cz - top)^2). On firm ground that is the contact
                # chord, a few segments rather than the wheel's whole diameter.
                if top < cz:
                    a = math.sqrt(r * r - (cz - top) * (cz - top))
                    i0 = max(i0, int((u0 - (cx + a)) * inv_h) - 1)
                    i1 = min(i1, int((u0 - (cx - a)) * inv_h) + 1)
                area, sx, sz, dmax, length = polyline_overlap(ug, wg, i0, i1, cx, cz, r)
                ww[k, WS_WHEEL_DELTA] = dmax
                if area <= 0.0:
                    continue
                smag = math.sqrt(sx * sx + sz * sz)
                nx, nz = (sx / smag, sz / smag) if smag > 0.0 else (0.0, 1.0)
                if factitious and smag < EDGE_RESULTANT * length:
                    # An edge under the wheel (a stair nose, a curb): its force keeps to the
                    # belt's wrap. On ground whose normal hardly turns under the wheel the area
                    # law's own direction stands, the gradient of its potential, so it does no
                    # work of its own (tests/sim/test_energy.py).
                    nx, nz = _wrap_direction(spans, first, count, kk, nx, nz)
                vx, vy, vz = ww[k, WS_WHEEL_V], ww[k, WS_WHEEL_V + 1], ww[k, WS_WHEEL_V + 2]
                rate = -(vx * nx + vz * nz)
                fn = kappa * area * (1.0 + hc * rate)
                if fn <= 0.0:
                    continue
                ww[k, WS_WHEEL_F] += fn * nx
                ww[k, WS_WHEEL_F + 2] += fn * nz
                ww[k, WS_WHEEL_LOAD] += fn
                normal += fn
                # The implicit step's Jacobian of this force (contact/area_law.py).
                kn, cn = area_law_rates(kappa, area, smag, hc, rate)
                add_normal_rates(ww, k, kn, cn, nx, nz)
                # Patch at the wheel's lowest point along the normal; its velocity on the hull side.
                px, pz = cx - r * nx, cz - r * nz
                pvx = vx + wy * (pz - cz)
                pvy = vy + wz * (px - cx) - wx * (pz - cz)
                pvz = vz - wy * (px - cx)
                pull += _patch(state, abase + 2 * kk, fn, nx, nz, px, pz, pvx, pvy, pvz, yp, mu, dt,
                               s0, tau, vt, f_hull)
            if factitious == 0:
                continue
            # Factitious irregularities between adjacent wheels (RobSim Fig. 8).
            for kk in range(count - 1):
                aidx = abase + 2 * (count + kk)
                k1 = first + kk
                k2 = k1 + 1
                r1, r2 = wheel_radius[k1], wheel_radius[k2]
                nx, nz = spans[k1, WS_SPAN_NX], spans[k1, WS_SPAN_NZ]
                t1x, t1z = spans[k1, WS_SPAN_T1X], spans[k1, WS_SPAN_T1Z]
                lx, lz, span = spans[k1, WS_SPAN_LX], spans[k1, WS_SPAN_LZ], spans[k1, WS_SPAN_LENGTH]
                if span <= 1e-9:
                    state[aidx] = 0.0
                    state[aidx + 1] = 0.0
                    continue
                t2x = t1x + span * lx
                d1, d2 = ww[k1, WS_WHEEL_DELTA], ww[k2, WS_WHEEL_DELTA]
                umax = max(t1x, t2x)
                umin = min(t1x, t2x)
                dsum = 0.0
                d2sum = 0.0
                xsum = 0.0
                inv_span = 1.0 / span
                h1 = 0.5 / r1
                h2 = 0.5 / r2
                for i in range(max(0, int((u0 - umax) * inv_h)), min(n, int((u0 - umin) * inv_h) + 1)):
                    u = ug[i]
                    if u >= umax or u <= umin:
                        continue
                    gx, gz = u - t1x, wg[i] - t1z
                    # Depth above the track line, less the wheels' own sinkage so that a track lying
                    # on flat ground between two loaded wheels carries nothing extra; it can be
                    # no deeper than the gap between the line and either wheel (parabolic).
                    x = gx * lx + gz * lz
                    xi = x * inv_span
                    d = gx * nx + gz * nz - (d1 + xi * (d2 - d1))
                    if d <= 0.0 or x <= 0.0 or x >= span:
                        continue
                    g = h1 * x * x
                    if g < d:
                        d = g
                    g = h2 * (span - x) * (span - x)
                    if g < d:
                        d = g
                    if d > 0.0:
                        dsum += d
                        d2sum += d * d
                        xsum += d * x
                if dsum <= 0.0:
                    state[aidx] = 0.0
                    state[aidx + 1] = 0.0
                    continue
                # RobSim's mean depth, weighted by depth so that a point just touching the line
                # adds nothing: continuous as sample points start and stop piercing the line.
                depth = d2sum / dsum
                xi = xsum / dsum / span
                v1x, v1y, v1z = ww[k1, WS_WHEEL_V], ww[k1, WS_WHEEL_V + 1], ww[k1, WS_WHEEL_V + 2]
                v2x, v2y, v2z = ww[k2, WS_WHEEL_V], ww[k2, WS_WHEEL_V + 1], ww[k2, WS_WHEEL_V + 2]
                pvx = (1.0 - xi) * v1x + xi * v2x
                pvy = (1.0 - xi) * v1y + xi * v2y
                pvz = (1.0 - xi) * v1z + xi * v2z
                damp = 1.0 + hc * (-(pvx * nx + pvz * nz))
                if damp <= 0.0:
                    continue
                f1 = flat_force(kappa * (1.0 - xi), r1, depth) * damp
                f2 = flat_force(kappa * xi, r2, depth) * damp
                ww[k1, WS_WHEEL_F] += f1 * nx
                ww[k1, WS_WHEEL_F + 2] += f1 * nz
                ww[k2, WS_WHEEL_F] += f2 * nx
                ww[k2, WS_WHEEL_F + 2] += f2 * nz
                ww[k1, WS_WHEEL_LOAD] += f1
                ww[k2, WS_WHEEL_LOAD] += f2
                normal += f1 + f2
                px = t1x + xi * span * lx
                pz = t1z + xi * span * lz
                pull += _patch(state, aidx, f1 + f2, nx, nz, px, pz, pvx, pvy, pvz, yp, mu, dt, s0, tau,
                               vt, f_hull)
        ws.side[side, WS_SIDE_PULL] = pull
        ws.side[side, WS_SIDE_NORMAL] = normal
