"""Segmented track shoes on soft soil: each shoe's outer face is a plate on the soil grid
(soil/grid.py), with Bekker pressure and repetitive loading for the normal force (Madsen et al.
2010, eqs. 4.1, 4.4-4.5) and Janosi-Hanamoto shear for the horizontal force (eqs. 4.2-4.3), as
ATV applies them to its shoes (section 8.1.7). Called by track/segmented.py's ``ground_contacts``
in place of the rigid ground when the scenario has soil.

A shoe's face (at the grouser tips) is one plate of the shoe's pitch by the track's width,
heading along the shoe's x axis on the ground, at the lowest elevation of the face along its
length (a shoe tilted on the run's incline presses with its lower end), under the undisturbed
surface z_ref, the rigid terrain's height under its centre. (Two plates a shoe, each at its own
lowest point, follow a tilted shoe better but cost twice: ~2 us a plate_force.)
``plate_force_b`` gives the vertical pressure force over the horizontal area and the centroid's
offset along the heading; the force acts along the face's inward normal with that vertical part
(on a tilted shoe its horizontal part is compaction resistance), at the centroid. Bekker's b is
the track's width: the contact patch is the track, of which a shoe is a piece. The memory is
committed every step but while settling (which finds the static sinkage on the virgin curve).

Shear: each shoe carries the horizontal shear force tau of the soil under its face (world x
and y, N) in the state (layout LAYOUT_SOIL_J, 2 per shoe), advanced by the face's slip each step in
the rate form of Janosi-Hanamoto (soil/shear.py ``shear_force_step``, eq. 4.3 with tau_max =
c A + F tan(phi), eq. 4.2); the force on the shoe is -tau. Written as tau_max(F) (1 - exp(-j/K))
of a stored displacement j instead, the force at a fixed j followed the normal load, a spring
whose stiffness the wheels modulate: it pumped energy into the bottom run's sideways motion
until the chain left its guides. tau is held while the shoe is lifted on the bottom run and
reset when the shoe leaves the run (its face turned up, on the wheels or the top run).
"""
from __future__ import annotations

import math

from .._jit import njit
from ..model.layout import (LAYOUT_SHOE, LAYOUT_SOIL_J, WS_M3_HULL, WS_SIDE_AREA, WS_SIDE_RESIST, WS_SIDE_SINK, WS_SIDE_TRACTION)
from ..model.massless import (WS_SAMPLE_QGX, WS_SAMPLE_QGY, WS_SAMPLE_QH, WS_SAMPLE_QX, WS_SAMPLE_QY, WS_SAMPLE_QZ)
from ..model.segmented import (CHAIN_FIRST, CHAIN_HALF_PITCH, CHAIN_N, CHAIN_PTS, CHAIN_WIDTH, SHOE_NSTATE, SHOE_VEL, WS_SHOE_GROUND, WS_SHOE_R, WS_SHOE_SINK, WS_SHOE_T, WS_SHOE_WW)
from ..contact.shoe_point import add_force
from ..terrain.query import heights_slopes
from .grid import plate_force_b
from .shear import shear_force_step
from .params import SOIL_C, SOIL_K, SOIL_N, SOIL_TANPHI

#: A face whose inward normal is flatter than this from the vertical (cos 72 deg) presses no
#: soil: the top run, and the shoes standing up on the sprocket and idler.
MIN_NORMAL_Z = 0.3
#: The pressure's horizontal part on a tilted face is at most this times its vertical part
#: (45 deg): Bekker's law is a vertical one, and a face steeper than that is bulldozing, which
#: it leaves out; unbounded, tan(tilt) makes a shoe wrapping the idler a lever on the chain.
MAX_TAN = 1.0
#: Plates along a shoe (module docstring).
PLATES = 1
#: The roll stiffness's sinkage is at least this (m): a shoe just touching is not infinitely stiff.
ROLL_MIN_SINKAGE = 0.005


@njit
def shoes_on_soil(model, terrain, ws, x, dt, s):
    """Soil forces on the shoes of side ``s`` (into ws.shoe's force and torque); the side's soil
    channels into ws.side. Returns the side's total normal force (N)."""
    lay = model.layout
    ch = model.chain[s]
    first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
    o0, oj = lay[LAYOUT_SHOE], lay[LAYOUT_SOIL_J]
    zs = ws.shoe
    smp = ws.samples
    qx, qy, qz, qh, qgx, qgy = smp[WS_SAMPLE_QX], smp[WS_SAMPLE_QY], smp[WS_SAMPLE_QZ], smp[WS_SAMPLE_QH], smp[WS_SAMPLE_QGX], smp[WS_SAMPLE_QGY]
    params = model.soil
    grid, window, cells = model.soil_grid, ws.soil_window, ws.soil_cells
    c_soil, tan_phi, k_shear, n_exp = params[SOIL_C], params[SOIL_TANPHI], params[SOIL_K], params[SOIL_N]
    width = ch[CHAIN_WIDTH]
    ncol = PLATES
    face = ch[CHAIN_PTS + 2]
    seg = 2.0 * ch[CHAIN_HALF_PITCH] / ncol
    commit = ws.mu_scale[0] > 0.0
    R = ws.m3[WS_M3_HULL]
    hx, hy = R[0, 0], R[1, 0]
    hn = math.sqrt(hx * hx + hy * hy)
    hx, hy = hx / hn, hy / hn
    # The plates' centres (shoes facing the ground only), for one batch of terrain queries.
    m = 0
    for i in range(first, first + n):
        o = o0 + SHOE_NSTATE * i
        R9 = zs[i, WS_SHOE_R:WS_SHOE_R + 9]
        zs[i, WS_SHOE_SINK] = 0.0
        if -R9[8] < MIN_NORMAL_Z:
            continue
        for a in range(ncol):
            lx = (a + 0.5) * seg - 0.5 * ncol * seg
            qx[m] = x[o] + R9[0] * lx + R9[2] * face
            qy[m] = x[o + 1] + R9[3] * lx + R9[5] * face
            qz[m] = x[o + 2] + R9[6] * lx + R9[8] * face
            m += 1
    heights_slopes(terrain, qx, qy, qz, m, qh, qgx, qgy)
    normal = traction = resist = area_sum = sink_sum = 0.0
    m = 0
    for i in range(first, first + n):
        o = o0 + SHOE_NSTATE * i
        R9 = zs[i, WS_SHOE_R:WS_SHOE_R + 9]
        ji = oj + 2 * i
        nzi = -R9[8]
        if nzi < MIN_NORMAL_Z:
            x[ji] = 0.0
            x[ji + 1] = 0.0
            continue
        # Heading: the shoe's x on the ground; the plates' horizontal length along it.
        sx, sy = R9[0], R9[3]
        sl = math.sqrt(sx * sx + sy * sy)
        ux, uy = sx / sl, sy / sl
        drop = abs(R9[6]) * 0.5 * seg
        # The face's horizontal slip over the ground (the plates share it): shoe centre velocity
        # plus omega x (face centre offset).
        rx, ry, rz = R9[2] * face, R9[5] * face, R9[8] * face
        wx, wy, wz = zs[i, WS_SHOE_WW], zs[i, WS_SHOE_WW + 1], zs[i, WS_SHOE_WW + 2]
        vx = x[o + SHOE_VEL] + wy * rz - wz * ry
        vy = x[o + SHOE_VEL + 1] + wz * rx - wx * rz
        m0 = m
        touching = False
        for a in range(ncol):
            z = qh[m] - (qz[m] - drop)
            f, off, area, _ = plate_force_b(params, grid, window, cells, qx[m], qy[m], ux, uy, seg * sl, width,
                                            width, qh[m], qz[m] - drop, commit)
            # The slopes' rows hold each plate's force, area, centroid offset and sinkage from
            # here on.
            qgx[m] = f
            qgy[m] = area
            qz[m] = off
            qh[m] = z
            if f > 0.0:
                touching = True
                zs[i, WS_SHOE_SINK] = max(zs[i, WS_SHOE_SINK], z)
                area_sum += area
                sink_sum += area * z
            m += 1
        if not touching:
            # The shear force is kept (and frozen) while the shoe is off the soil on the bottom
            # run: a lightly loaded shoe between the wheels that lifts for a step and lands
            # where it was meets the soil it had sheared. Reset, each flicker let a steady side
            # load ratchet the whole vehicle sideways.
            continue
        # Shear strength of the face (eq. 4.2 over the plates) and the shear force's rate form
        # of Janosi-Hanamoto (module docstring), exact over the step for a straight slip.
        tmax = 0.0
        for a in range(ncol):
            if qgx[m0 + a] > 0.0:
                tmax += c_soil * qgy[m0 + a] + qgx[m0 + a] * tan_phi
        tx, ty = shear_force_step(x[ji], x[ji + 1], tmax, vx * dt, vy * dt, k_shear)
        x[ji] = tx
        x[ji + 1] = ty
        # Inward normal of the face (world); the force along it has the pressure's vertical part
        # (its horizontal part at most MAX_TAN of that). Only the part along the heading is kept:
        # that is compaction resistance of a shoe pitched on the run's incline; a shoe rolled
        # across its width is not pushed sideways by a vertical pressure law (kept, it pushed
        # the bottom run of a parked M113 off its wheels' guides).
        na = -(R9[2] * ux + R9[5] * uy)
        nx, ny = na * ux, na * uy
        nh = abs(na)
        scale = min(1.0 / nzi, MAX_TAN / nh) if nh > 0.0 else 1.0
        m = m0
        for a in range(ncol):
            f, area, off = qgx[m], qgy[m], qz[m]
            if f > 0.0:
                lx = (a + 0.5) * seg - 0.5 * ncol * seg
                px, py, pz = R9[0] * lx + rx + off * ux, R9[3] * lx + ry + off * uy, R9[6] * lx + rz
                share = (c_soil * area + f * tan_phi) / tmax
                fsx = -tx * share
                fsy = -ty * share
                fhx, fhy = f * scale * nx, f * scale * ny
                add_force(zs, i, px, py, pz, fhx + fsx, fhy + fsy, f)
                # Roll: a shoe tilted across its width presses one edge deeper. Bekker's tangent
                # dp/dz = n p / z over the width gives the moment -(n f / z) (w^2 / 12) phi
                # about the heading; without it a plate pressing at its centre line leaves the
                # bottom run free to roll on the soil, and it does, under the guides' push.
                zc = qh[m] if qh[m] > ROLL_MIN_SINKAGE else ROLL_MIN_SINKAGE
                kroll = n_exp * f / zc * width * width / 12.0
                tr = -kroll * R9[7]
                zs[i, WS_SHOE_T] += tr * R9[4]
                zs[i, WS_SHOE_T + 1] -= tr * R9[1]
                fn = math.sqrt(fhx * fhx + fhy * fhy + f * f)
                zs[i, WS_SHOE_GROUND] += fn
                normal += fn
                traction += fsx * hx + fsy * hy
                resist -= fhx * hx + fhy * hy
            m += 1
    ws.side[s, WS_SIDE_TRACTION] = traction
    ws.side[s, WS_SIDE_RESIST] = resist
    ws.side[s, WS_SIDE_AREA] = area_sum
    ws.side[s, WS_SIDE_SINK] = sink_sum / area_sum if area_sum > 0.0 else 0.0
    return normal
