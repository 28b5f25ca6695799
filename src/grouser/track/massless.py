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
"""
from __future__ import annotations

import math

from .._jit import njit
from ..chassis.spatial import add_point_force
from ..contact.area_law import flat_force, segment_area
from ..contact.friction import anchor_friction
from ..terrain.query import terrain_height_normal

ROLE_SPROCKET, ROLE_ROADWHEEL, ROLE_IDLER = 0, 1, 2


@njit
def _sample_plane(terrain, wc, radius, first, last, spacing, ug, wg, seg, yp, pos, R):
    """Ground polyline (u, w) in the plane y = yp, hull frame, under the bottom run of the wheels
    first..last (centres wc, hull frame), at u = u0 - i*h; seg[i] = (tx, tz, length) of segment
    i -> i+1. Returns (n, u0, h)."""
    u0 = wc[first, 0] + radius[first]
    u1 = wc[last, 0] - radius[last]
    n = int((u0 - u1) / spacing) + 2
    if n > ug.shape[0]:
        n = ug.shape[0]
    h = (u0 - u1) / (n - 1)
    k = first
    rz = R[2, 2]
    for i in range(n):
        u = u0 - i * h
        # Guess the ground at the bottom of the nearest wheel, then one Newton step along the
        # plane's vertical (hull z) with the terrain's gradient: exact on planar ground whatever
        # the hull's tilt, second order in the guess's error elsewhere.
        while k < last and abs(wc[k + 1, 0] - u) < abs(wc[k, 0] - u):
            k += 1
        w = wc[k, 2] - radius[k]
        px = pos[0] + R[0, 0] * u + R[0, 1] * yp + R[0, 2] * w
        py = pos[1] + R[1, 0] * u + R[1, 1] * yp + R[1, 2] * w
        pz = pos[2] + R[2, 0] * u + R[2, 1] * yp + R[2, 2] * w
        hz, nx, ny, nz = terrain_height_normal(terrain, px, py, pz)
        ug[i] = u
        wg[i] = w + (hz - pz) / (rz + (nx * R[0, 2] + ny * R[1, 2]) / nz)
    for i in range(n - 1):
        tx, tz = ug[i + 1] - ug[i], wg[i + 1] - wg[i]
        length = math.sqrt(tx * tx + tz * tz)
        seg[i, 0] = tx / length
        seg[i, 1] = tz / length
        seg[i, 2] = length
    return n, u0, h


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
def massless_forces(model, terrain, ws, state, pos, R, V, dt, f_hull):
    """Normal forces on the wheels (wheel_force, hull frame) and traction on the hull (f_hull)."""
    # Arrays into locals once: reading a tuple's array field inside a loop costs reference counting.
    wheel_force, wheel_load, wheel_c, wheel_v = ws.wheel_force, ws.wheel_load, ws.wheel_c, ws.wheel_v
    wheel_delta, ug, wg, seg = ws.wheel_delta, ws.ug, ws.wg, ws.seg
    side_normal, side_track_force = ws.side_normal, ws.side_track_force
    wheel_radius, wheel_active, plane_offset, side_y = (model.wheel_radius, model.wheel_active,
                                                        model.plane_offset, model.side_y)
    spacing = model.sample_spacing
    nwheel = wheel_radius.shape[0]
    for k in range(nwheel):
        wheel_force[k, 0] = 0.0
        wheel_force[k, 1] = 0.0
        wheel_force[k, 2] = 0.0
        wheel_load[k] = 0.0
    wx, wy, wz = V[0], V[1], V[2]
    for side in range(2):
        side_track_force[side] = 0.0
        side_normal[side] = 0.0
        mu = model.side_mu[side] * ws.mu_scale[0]
        kappa = model.side_kappa[side]
        hc = model.side_hc[side]
        first = model.side_wheel_start[side]
        count = model.side_wheel_count[side]
        if count == 0:
            continue
        s0 = model.side_s0[side]
        tau = model.side_tau[side]
        vt = ws.side_vt[side]
        pull = 0.0
        for plane in range(model.side_nplane[side]):
            yp = side_y[side] + plane_offset[side, plane]
            n, u0, h = _sample_plane(terrain, wheel_c, wheel_radius, first, first + count - 1, spacing,
                                     ug, wg, seg, yp, pos, R)
            abase = model.anchor_offset + ((side * model.max_planes + plane) * model.max_patches) * 2
            # Direct wheel-terrain contacts.
            for kk in range(count):
                k = first + kk
                wheel_delta[k] = 0.0
                if not wheel_active[k]:
                    continue
                r = wheel_radius[k]
                cx, cz = wheel_c[k, 0], wheel_c[k, 2]
                sx = 0.0
                sz = 0.0
                dmax = 0.0
                # Only the segments under the wheel's chord: samples are evenly spaced in u.
                i0 = max(0, int((u0 - (cx + r)) / h) - 1)
                i1 = min(n - 1, int((u0 - (cx - r)) / h) + 1)
                for i in range(i0, i1):
                    tx, tz = seg[i, 0], seg[i, 1]
                    area, delta = segment_area(ug[i], wg[i], tx, tz, seg[i, 2], cx, cz, r)
                    if area > 0.0:
                        nx, nz = tz, -tx
                        sx += area * nx
                        sz += area * nz
                        if delta > dmax:
                            dmax = delta
                wheel_delta[k] = dmax
                smag = math.sqrt(sx * sx + sz * sz)
                if smag <= 0.0:
                    continue
                nx, nz = sx / smag, sz / smag
                vx, vy, vz = wheel_v[k, 0], wheel_v[k, 1], wheel_v[k, 2]
                rate = -(vx * nx + vz * nz)
                fn = kappa * smag * (1.0 + hc * rate)
                if fn <= 0.0:
                    continue
                wheel_force[k, 0] += fn * nx
                wheel_force[k, 2] += fn * nz
                wheel_load[k] += fn
                side_normal[side] += fn
                # Patch at the wheel's lowest point along the normal; its velocity on the hull side.
                px, pz = cx - r * nx, cz - r * nz
                pvx = vx + wy * (pz - cz)
                pvy = vy + wz * (px - cx) - wx * (pz - cz)
                pvz = vz - wy * (px - cx)
                pull += _patch(state, abase + 2 * kk, fn, nx, nz, px, pz, pvx, pvy, pvz, yp, mu, dt,
                               s0, tau, vt, f_hull)
            if not model.use_factitious:
                continue
            # Factitious irregularities between adjacent wheels (RobSim Fig. 8).
            for kk in range(count - 1):
                aidx = abase + 2 * (count + kk)
                k1 = first + kk
                k2 = k1 + 1
                r1, r2 = wheel_radius[k1], wheel_radius[k2]
                c1x, c1z = wheel_c[k1, 0], wheel_c[k1, 2]
                c2x, c2z = wheel_c[k2, 0], wheel_c[k2, 2]
                ex, ez = c2x - c1x, c2z - c1z
                dist = math.sqrt(ex * ex + ez * ez)
                ex /= dist
                ez /= dist
                # Lower common tangent: unit normal n (towards the wheels) with n.e = (r2 - r1)/dist.
                sa = (r2 - r1) / dist
                ca = math.sqrt(max(0.0, 1.0 - sa * sa))
                qx, qz = ez, -ex
                if qz < 0.0:
                    qx, qz = -qx, -qz
                nx, nz = ca * qx + sa * ex, ca * qz + sa * ez
                t1x, t1z = c1x - r1 * nx, c1z - r1 * nz
                t2x, t2z = c2x - r2 * nx, c2z - r2 * nz
                lx, lz = t2x - t1x, t2z - t1z
                span = math.sqrt(lx * lx + lz * lz)
                if span <= 1e-9:
                    state[aidx] = 0.0
                    state[aidx + 1] = 0.0
                    continue
                lx /= span
                lz /= span
                d1, d2 = wheel_delta[k1], wheel_delta[k2]
                umax = max(t1x, t2x)
                umin = min(t1x, t2x)
                dsum = 0.0
                xsum = 0.0
                cnt = 0
                for i in range(max(0, int((u0 - umax) / h)), min(n, int((u0 - umin) / h) + 1)):
                    u = ug[i]
                    if u >= umax or u <= umin:
                        continue
                    gx, gz = u - t1x, wg[i] - t1z
                    x = gx * lx + gz * lz
                    if x <= 0.0 or x >= span:
                        continue
                    xi = x / span
                    # Depth above the track line, less the wheels' own sinkage so that a track lying
                    # on flat ground between two loaded wheels carries nothing extra.
                    d = gx * nx + gz * nz - ((1.0 - xi) * d1 + xi * d2)
                    g1 = x * x / (2.0 * r1)
                    g2 = (span - x) * (span - x) / (2.0 * r2)
                    if g1 < d:
                        d = g1
                    if g2 < d:
                        d = g2
                    if d > 0.0:
                        dsum += d
                        xsum += x
                        cnt += 1
                if cnt == 0:
                    state[aidx] = 0.0
                    state[aidx + 1] = 0.0
                    continue
                depth = dsum / cnt
                xi = xsum / cnt / span
                v1x, v1y, v1z = wheel_v[k1, 0], wheel_v[k1, 1], wheel_v[k1, 2]
                v2x, v2y, v2z = wheel_v[k2, 0], wheel_v[k2, 1], wheel_v[k2, 2]
                pvx = (1.0 - xi) * v1x + xi * v2x
                pvy = (1.0 - xi) * v1y + xi * v2y
                pvz = (1.0 - xi) * v1z + xi * v2z
                damp = 1.0 + hc * (-(pvx * nx + pvz * nz))
                if damp <= 0.0:
                    continue
                f1 = flat_force(kappa * (1.0 - xi), r1, depth) * damp
                f2 = flat_force(kappa * xi, r2, depth) * damp
                wheel_force[k1, 0] += f1 * nx
                wheel_force[k1, 2] += f1 * nz
                wheel_force[k2, 0] += f2 * nx
                wheel_force[k2, 2] += f2 * nz
                wheel_load[k1] += f1
                wheel_load[k2] += f2
                side_normal[side] += f1 + f2
                px = t1x + xi * span * lx
                pz = t1z + xi * span * lz
                pull += _patch(state, aidx, f1 + f2, nx, nz, px, pz, pvx, pvy, pvz, yp, mu, dt, s0, tau,
                               vt, f_hull)
        side_track_force[side] = pull
