"""Segmented track: every shoe a rigid body, joined to the next by a compliant bushing, meeting
the wheels, the sprocket teeth and the ground through penalty contacts.

The chassis subsystem (hull, arms, idler arm or slide) stays in joint coordinates; the shoes are
free bodies integrated on their own, as in the two kinematically decoupled subsystems of Kim et
al. (after Shabana): no constraint solve for the chain.

- Bushing between shoe i's front pin and shoe j = i+1's rear pin (Madsen et al. 2010, eq. 5.3):
  Q_j = -K r_ij - C dr_ij/dt, torque -K_theta (dtheta_ij - theta0) - C_theta dtheta_ij/dt, in
  shoe i's frame; the pin option has no stiffness about the pin axis and a regularized Coulomb
  torque instead. The relative rotation is split into the angle about the pin axis (any size: the
  chain wraps round the sprocket) and the small residual rotations about the other two axes.
- Contacts: penalty F = K d + c_step(d) dd/dt, with c_step rising as a cubic from 0 at d = 0 to
  c_max at d = d_max (Madsen et al. 2010, eq. 5.1, contact exponent e = 1), never pulling.
  * Road wheels, idler, support rollers and the sprocket rim on the inner face, which is the pin
    line from pin to pin (the belt of the chain wrap): the disc against that segment in the track
    plane, normal through the wheel centre. The wheels spin freely and this contact has no
    friction, so it passes no torque to a wheel's spin. The guide (a centre tooth or horns) pushes
    a wheel back once it has moved ``guide_clearance`` sideways, also while the wheel is lifted off
    the shoe by less than the guide's height, from a potential in the lateral and lifted distances
    (a guide force that only acted while a wheel pressed on the shoe switched on and off at
    different lateral offsets, pumped energy into the slack top run and threw it sideways).
  * Sprocket teeth on the front pin of each shoe: each tooth a radial flank from root to tip
    between the pockets the pins seat in, its half thickness tapering from the pin circle to a
    quarter of it at the tip. Drive torque reaches
    the track through these contacts only.
  * Ground under the outer face (grouser tips): per ground point the rigid terrain's height and
    normal, with Coulomb friction on an elastic-plastic tangential spring (contact/friction.py),
    so a shoe that does not slip does not creep.

Shoes are integrated by semi-implicit Euler like the chassis: velocities from the forces, then
positions with the new velocities; rotations on the quaternion group with Euler's equations.
The damping on a shoe's own velocity (its bushings', and its contacts' while they press) is
taken at the new velocity, the diagonal of backward Euler in the dampers: the step divides the
force by m + dt c (and the torque by I + dt c_rot), each kernel adding the c it applies. A shoe's
dampers are stiff against its 4-32 kg (c dt / m up to ~1): explicit, they halved the stable step
(build/segmented.py stable_step); this way they cannot unsettle it, at a first-order error
(halving the hsv50's step from 0.33 ms moves its rms pitch and mean tension by ~1 %).
"""
from __future__ import annotations

import math

from ..._jit import njit
from ...model.layout import (ROLE_ROADWHEEL, WHEEL_ROLE, LAYOUT_DRIVE, LAYOUT_GANCHOR, LAYOUT_PLANAR, LAYOUT_SHOE, WS_M3_HULL, WHEEL_RADIUS, WS_WHEEL_C, WS_WHEEL_F, WS_WHEEL_LOAD, WS_WHEEL_V, WS_SIDE_NORMAL, WS_SIDE_PULL, WS_SIDE_TEETH, SIDE_REFF, WS_V6_FHULL, LIMIT_SHOE_SPEED, LIMIT_SHOE_SPIN)
from ...model.massless import (WS_SAMPLE_QGX, WS_SAMPLE_QGY, WS_SAMPLE_QH, WS_SAMPLE_QX, WS_SAMPLE_QY, WS_SAMPLE_QZ)
from ...model.segmented import (WS_CWHEEL_C, WS_CWHEEL_F, WS_CWHEEL_HI, WS_CWHEEL_LO, WS_CWHEEL_V, CHAIN_CB, CHAIN_CG, CHAIN_CR, CHAIN_CW, CHAIN_DMAX, CHAIN_FIRST, CHAIN_GUIDE_C, CHAIN_GUIDE_CLEAR, CHAIN_GUIDE_H, CHAIN_GUIDE_K, CHAIN_HALF_PITCH, CHAIN_I, CHAIN_KB, CHAIN_KG, CHAIN_KR, CHAIN_KW, CHAIN_MASS, CHAIN_MU, CHAIN_N, CHAIN_NPT, CHAIN_PHASE, CHAIN_PIN_FRICTION, CHAIN_PIN_R, CHAIN_PTS, CHAIN_PITCH_R, CHAIN_REACH, CHAIN_RIM, CHAIN_KT, CHAIN_CT, CHAIN_SETTLE, CHAIN_SPROCKET, CHAIN_TEETH, CHAIN_THETA0, CHAIN_TOOTH_HALF, CHAIN_TOOTH_ROOT, CHAIN_TOOTH_TIP, CHAIN_WHEEL_FIRST, CHAIN_WHEEL_N, CHAIN_WIDTH, SHOE_NSTATE, SHOE_POS, SHOE_QUAT, SHOE_VEL, SHOE_W, WS_SHOE_BUSH, WS_SHOE_F, WS_SHOE_R, WS_SHOE_T, WS_SHOE_TOOTH, WS_SHOE_GROUND, WS_SHOE_WW, WS_SHOE_CL, WS_SHOE_CR)
from ...contact.friction import elastic_plastic_friction
from ...contact.shoe_point import add_force, ground_axes, point_velocity
from ...soil.shoe import shoes_on_soil
from ...terrain.query import heights_slopes

PIN_FRICTION_RATE = 0.05   # rad/s of relative pin rotation over which the pin friction builds up


@njit(inline="always")
def penalty(k, cmax, dmax, d, ddot):
    """Normal force of a penetration d >= 0 growing at ddot (Madsen et al. 2010, eq. 5.1, e = 1),
    and the damping coefficient acting in it (0 where the force would pull and is cut)."""
    if d >= dmax:
        c = cmax
    else:
        u = d / dmax
        c = cmax * u * u * (3.0 - 2.0 * u)
    f = k * d + c * ddot
    return (f, c) if f > 0.0 else (0.0, 0.0)


@njit(inline="always")
def _rot(zs, i, a, b):
    return zs[i, WS_SHOE_R + 3 * a + b]


@njit(inline="always")
def _bushing_self_damping(ch, hp):
    """(translational, rotational) damping one bushing puts on each of its shoes' own motion:
    its largest translational coefficient, and that at the pin's lever hp plus its largest
    rotational one (and the pin friction's slope at rest)."""
    cl = max(ch[CHAIN_CB], max(ch[CHAIN_CB + 1], ch[CHAIN_CB + 2]))
    cr = cl * hp * hp + max(ch[CHAIN_CR], max(ch[CHAIN_CR + 1], ch[CHAIN_CR + 2]))
    if ch[CHAIN_PIN_FRICTION] > 0.0:
        cr += ch[CHAIN_PIN_FRICTION] / PIN_FRICTION_RATE
    return cl, cr


@njit
def shoe_kinematics(model, ws, x, settle):
    """Rotation matrices; forces reset to gravity (and the settling damping)."""
    lay = model.layout
    o0 = lay[LAYOUT_SHOE]
    zs = ws.shoe
    g = model.gravity
    for s in range(2):
        ch = model.chain[s]
        first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
        m = ch[CHAIN_MASS]
        cl, cr = _bushing_self_damping(ch, ch[CHAIN_HALF_PITCH])
        for i in range(first, first + n):
            o = o0 + SHOE_NSTATE * i
            w, qx, qy, qz = x[o + SHOE_QUAT], x[o + SHOE_QUAT + 1], x[o + SHOE_QUAT + 2], x[o + SHOE_QUAT + 3]
            zs[i, WS_SHOE_R + 0] = 1.0 - 2.0 * (qy * qy + qz * qz)
            zs[i, WS_SHOE_R + 1] = 2.0 * (qx * qy - w * qz)
            zs[i, WS_SHOE_R + 2] = 2.0 * (qx * qz + w * qy)
            zs[i, WS_SHOE_R + 3] = 2.0 * (qx * qy + w * qz)
            zs[i, WS_SHOE_R + 4] = 1.0 - 2.0 * (qx * qx + qz * qz)
            zs[i, WS_SHOE_R + 5] = 2.0 * (qy * qz - w * qx)
            zs[i, WS_SHOE_R + 6] = 2.0 * (qx * qz - w * qy)
            zs[i, WS_SHOE_R + 7] = 2.0 * (qy * qz + w * qx)
            zs[i, WS_SHOE_R + 8] = 1.0 - 2.0 * (qx * qx + qy * qy)
            for k in range(3):
                zs[i, WS_SHOE_F + k] = m * g[k]
                zs[i, WS_SHOE_T + k] = 0.0
            if settle:
                # Dynamic relaxation: mass-proportional damping on every shoe DOF.
                rate = ch[CHAIN_SETTLE]
                for k in range(3):
                    zs[i, WS_SHOE_F + k] -= rate * m * x[o + SHOE_VEL + k]
                hx = rate * ch[CHAIN_I] * x[o + SHOE_W]
                hy = rate * ch[CHAIN_I + 1] * x[o + SHOE_W + 1]
                hz = rate * ch[CHAIN_I + 2] * x[o + SHOE_W + 2]
                for k in range(3):
                    zs[i, WS_SHOE_T + k] -= (zs[i, WS_SHOE_R + 3 * k] * hx + zs[i, WS_SHOE_R + 3 * k + 1] * hy
                                       + zs[i, WS_SHOE_R + 3 * k + 2] * hz)
            zs[i, WS_SHOE_TOOTH] = 0.0
            zs[i, WS_SHOE_GROUND] = 0.0
            # Every shoe sits between two bushings, whose damping on it never changes: the
            # contacts add theirs on top (integrate_shoes takes it implicitly).
            zs[i, WS_SHOE_CL] = 2.0 * cl
            zs[i, WS_SHOE_CR] = 2.0 * cr
            wbx, wby, wbz = x[o + SHOE_W], x[o + SHOE_W + 1], x[o + SHOE_W + 2]
            for k in range(3):
                zs[i, WS_SHOE_WW + k] = (zs[i, WS_SHOE_R + 3 * k] * wbx + zs[i, WS_SHOE_R + 3 * k + 1] * wby
                                   + zs[i, WS_SHOE_R + 3 * k + 2] * wbz)


@njit
def wheels_world(model, ws, x):
    """World centres and velocities of every wheel (from the hull-frame ones), forces reset."""
    R = ws.m3[WS_M3_HULL]
    ww = ws.wheel
    cw = ws.chain_wheel
    for k in range(model.wheel.shape[0]):
        cx, cy, cz = ww[k, WS_WHEEL_C], ww[k, WS_WHEEL_C + 1], ww[k, WS_WHEEL_C + 2]
        vx, vy, vz = ww[k, WS_WHEEL_V], ww[k, WS_WHEEL_V + 1], ww[k, WS_WHEEL_V + 2]
        for a in range(3):
            cw[k, WS_CWHEEL_C + a] = x[a] + R[a, 0] * cx + R[a, 1] * cy + R[a, 2] * cz
            cw[k, WS_CWHEEL_V + a] = R[a, 0] * vx + R[a, 1] * vy + R[a, 2] * vz
            cw[k, WS_CWHEEL_F + a] = 0.0


@njit
def bushings_planar(model, ws, x):
    """bushings() for the planar half-vehicle: shoes in the x-z plane turning about y only, so
    each bushing is two translations and the angle about the pin (a quarter of the work)."""
    lay = model.layout
    o0 = lay[LAYOUT_SHOE]
    zs = ws.shoe
    for s in range(2):
        ch = model.chain[s]
        first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
        hp = ch[CHAIN_HALF_PITCH]
        kx, kz = ch[CHAIN_KB], ch[CHAIN_KB + 2]
        cx, cz = ch[CHAIN_CB], ch[CHAIN_CB + 2]
        kry, cry = ch[CHAIN_KR + 1], ch[CHAIN_CR + 1]
        th0 = ch[CHAIN_THETA0]
        tf = ch[CHAIN_PIN_FRICTION]
        for i in range(first, first + n):
            j = i + 1 if i + 1 < first + n else first
            oi = o0 + SHOE_NSTATE * i
            oj = o0 + SHOE_NSTATE * j
            # R = Ry(a): column x is (c, 0, -s).
            ci, si = zs[i, WS_SHOE_R], -zs[i, WS_SHOE_R + 6]
            cj, sj = zs[j, WS_SHOE_R], -zs[j, WS_SHOE_R + 6]
            wi, wj = x[oi + SHOE_W + 1], x[oj + SHOE_W + 1]
            pix, piz = hp * ci, -hp * si
            pjx, pjz = -hp * cj, hp * sj
            dx = x[oj] + pjx - x[oi] - pix
            dz = x[oj + 2] + pjz - x[oi + 2] - piz
            # Pin velocities: v + w_y x r = v + (w r_z, 0, -w r_x).
            ux = x[oj + SHOE_VEL] + wj * pjz - x[oi + SHOE_VEL] - wi * piz
            uz = x[oj + SHOE_VEL + 2] - wj * pjx - x[oi + SHOE_VEL + 2] + wi * pix
            lx, lz = ci * dx - si * dz, si * dx + ci * dz
            rx, rz = ci * ux - si * uz, si * ux + ci * uz
            qx = -kx * lx - cx * rx
            qz = -kz * lz - cz * rz
            zs[i, WS_SHOE_BUSH] = qx
            zs[i, WS_SHOE_BUSH + 1] = 0.0
            zs[i, WS_SHOE_BUSH + 2] = qz
            fx, fz = ci * qx + si * qz, -si * qx + ci * qz
            ty = 0.0
            if kry != 0.0 or cry != 0.0 or tf > 0.0:
                th = math.atan2(sj * ci - cj * si, ci * cj + si * sj)
                ty = -kry * (th - th0) - cry * (wj - wi)
                if tf > 0.0:
                    ty -= tf * math.tanh((wj - wi) / PIN_FRICTION_RATE)
            zs[j, WS_SHOE_F] += fx
            zs[j, WS_SHOE_F + 2] += fz
            zs[j, WS_SHOE_T + 1] += pjz * fx - pjx * fz + ty
            zs[i, WS_SHOE_F] -= fx
            zs[i, WS_SHOE_F + 2] -= fz
            zs[i, WS_SHOE_T + 1] -= piz * fx - pix * fz + ty


@njit
def bushings(model, ws, x):
    """Force and torque of every bushing on its two shoes (Madsen et al. 2010, eq. 5.3)."""
    lay = model.layout
    o0 = lay[LAYOUT_SHOE]
    zs = ws.shoe
    for s in range(2):
        ch = model.chain[s]
        first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
        hp = ch[CHAIN_HALF_PITCH]
        kx, ky, kz = ch[CHAIN_KB], ch[CHAIN_KB + 1], ch[CHAIN_KB + 2]
        cx, cy, cz = ch[CHAIN_CB], ch[CHAIN_CB + 1], ch[CHAIN_CB + 2]
        krx, kry, krz = ch[CHAIN_KR], ch[CHAIN_KR + 1], ch[CHAIN_KR + 2]
        crx, cry, crz = ch[CHAIN_CR], ch[CHAIN_CR + 1], ch[CHAIN_CR + 2]
        th0 = ch[CHAIN_THETA0]
        tf = ch[CHAIN_PIN_FRICTION]
        for i in range(first, first + n):
            j = i + 1 if i + 1 < first + n else first
            oi = o0 + SHOE_NSTATE * i
            oj = o0 + SHOE_NSTATE * j
            Ri = zs[i, WS_SHOE_R:WS_SHOE_R + 9]
            Rj = zs[j, WS_SHOE_R:WS_SHOE_R + 9]
            # Front pin of i (+hp along its x) and rear pin of j (-hp along its x), world offsets.
            pix, piy, piz = hp * Ri[0], hp * Ri[3], hp * Ri[6]
            pjx, pjy, pjz = -hp * Rj[0], -hp * Rj[3], -hp * Rj[6]
            dx = x[oj] + pjx - x[oi] - pix
            dy = x[oj + 1] + pjy - x[oi + 1] - piy
            dz = x[oj + 2] + pjz - x[oi + 2] - piz
            vix, viy, viz = point_velocity(x, oi, zs, i, pix, piy, piz)
            vjx, vjy, vjz = point_velocity(x, oj, zs, j, pjx, pjy, pjz)
            ux, uy, uz = vjx - vix, vjy - viy, vjz - viz
            # Into shoe i's frame: R_i^T.
            lx = Ri[0] * dx + Ri[3] * dy + Ri[6] * dz
            ly = Ri[1] * dx + Ri[4] * dy + Ri[7] * dz
            lz = Ri[2] * dx + Ri[5] * dy + Ri[8] * dz
            rx = Ri[0] * ux + Ri[3] * uy + Ri[6] * uz
            ry = Ri[1] * ux + Ri[4] * uy + Ri[7] * uz
            rz = Ri[2] * ux + Ri[5] * uy + Ri[8] * uz
            qx = -kx * lx - cx * rx
            qy = -ky * ly - cy * ry
            qz = -kz * lz - cz * rz
            zs[i, WS_SHOE_BUSH] = qx
            zs[i, WS_SHOE_BUSH + 1] = qy
            zs[i, WS_SHOE_BUSH + 2] = qz
            fx = Ri[0] * qx + Ri[1] * qy + Ri[2] * qz
            fy = Ri[3] * qx + Ri[4] * qy + Ri[5] * qz
            fz = Ri[6] * qx + Ri[7] * qy + Ri[8] * qz
            add_force(zs, j, pjx, pjy, pjz, fx, fy, fz)
            add_force(zs, i, pix, piy, piz, -fx, -fy, -fz)
            # Relative rotation M = R_i^T R_j: its angle about the pin axis y, then the residual.
            m00 = Ri[0] * Rj[0] + Ri[3] * Rj[3] + Ri[6] * Rj[6]
            m02 = Ri[0] * Rj[2] + Ri[3] * Rj[5] + Ri[6] * Rj[8]
            m20 = Ri[2] * Rj[0] + Ri[5] * Rj[3] + Ri[8] * Rj[6]
            m22 = Ri[2] * Rj[2] + Ri[5] * Rj[5] + Ri[8] * Rj[8]
            m01 = Ri[0] * Rj[1] + Ri[3] * Rj[4] + Ri[6] * Rj[7]
            m10 = Ri[1] * Rj[0] + Ri[4] * Rj[3] + Ri[7] * Rj[6]
            m12 = Ri[1] * Rj[2] + Ri[4] * Rj[5] + Ri[7] * Rj[8]
            m21 = Ri[2] * Rj[1] + Ri[5] * Rj[4] + Ri[8] * Rj[7]
            # Half the angle about the pin axis from its cosine and sine, without trigonometry.
            ca, sa = m00 + m22, m02 - m20
            inv = 1.0 / math.sqrt(ca * ca + sa * sa)
            ca *= inv
            sa *= inv
            c = math.sqrt(0.5 * (1.0 + ca))
            sn = math.sqrt(max(0.5 * (1.0 - ca), 0.0))
            if sa < 0.0:
                sn = -sn
            th = math.atan2(sa, ca) if kry != 0.0 else 0.0
            # Residual E = Ry(-th/2) M Ry(-th/2): its small rotation vector lives in the frame
            # half-way between the shoes, so the torque pair is symmetric (a follower torque in
            # either shoe's frame is not conservative and drives a flutter on the sprocket).
            ex = 0.5 * (sn * (m01 + m10) + c * (m21 - m12))
            ez = 0.5 * (c * (m10 - m01) + sn * (m12 + m21))
            # Relative angular velocity, world, into shoe i's frame, then the mid frame.
            ax = zs[j, WS_SHOE_WW] - zs[i, WS_SHOE_WW]
            ay = zs[j, WS_SHOE_WW + 1] - zs[i, WS_SHOE_WW + 1]
            az = zs[j, WS_SHOE_WW + 2] - zs[i, WS_SHOE_WW + 2]
            wix = Ri[0] * ax + Ri[3] * ay + Ri[6] * az
            wry = Ri[1] * ax + Ri[4] * ay + Ri[7] * az
            wiz = Ri[2] * ax + Ri[5] * ay + Ri[8] * az
            wrx = c * wix - sn * wiz
            wrz = sn * wix + c * wiz
            tx = -krx * ex - crx * wrx
            ty = -kry * (th - th0) - cry * wry
            if tf > 0.0:
                ty -= tf * math.tanh(wry / PIN_FRICTION_RATE)
            tz = -krz * ez - crz * wrz
            # Mid frame -> shoe i's frame -> world.
            ux_, uz_ = c * tx + sn * tz, -sn * tx + c * tz
            gx = Ri[0] * ux_ + Ri[1] * ty + Ri[2] * uz_
            gy = Ri[3] * ux_ + Ri[4] * ty + Ri[5] * uz_
            gz = Ri[6] * ux_ + Ri[7] * ty + Ri[8] * uz_
            zs[j, WS_SHOE_T] += gx
            zs[j, WS_SHOE_T + 1] += gy
            zs[j, WS_SHOE_T + 2] += gz
            zs[i, WS_SHOE_T] -= gx
            zs[i, WS_SHOE_T + 1] -= gy
            zs[i, WS_SHOE_T + 2] -= gz


@njit
def wheel_contacts(model, ws, x):
    """Inner face of every shoe against the wheels of its side (discs in the track plane)."""
    lay = model.layout
    o0 = lay[LAYOUT_SHOE]
    zs = ws.shoe
    ww = ws.wheel
    cw = ws.chain_wheel
    Rh = ws.m3[WS_M3_HULL]
    for s in range(2):
        ch = model.chain[s]
        first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
        hp = ch[CHAIN_HALF_PITCH]
        reach = ch[CHAIN_REACH]
        k_c, cmax, dmax = ch[CHAIN_KW], ch[CHAIN_CW], ch[CHAIN_DMAX]
        clear, k_g, c_g, h_g = ch[CHAIN_GUIDE_CLEAR], ch[CHAIN_GUIDE_K], ch[CHAIN_GUIDE_C], ch[CHAIN_GUIDE_H]
        mu_w = ch[CHAIN_MU]
        w0, nw = int(ch[CHAIN_WHEEL_FIRST]), int(ch[CHAIN_WHEEL_N])
        ksp = int(ch[CHAIN_SPROCKET])
        half_w2 = 0.25 * ch[CHAIN_WIDTH] * ch[CHAIN_WIDTH]
        # Broad phase along the hull's x: each wheel's reach, once a step.
        for k in range(w0, w0 + nw):
            lim = (ch[CHAIN_RIM] if k == ksp else model.wheel[k, WHEEL_RADIUS]) + reach + h_g
            cw[k, WS_CWHEEL_LO] = ww[k, WS_WHEEL_C] - lim
            cw[k, WS_CWHEEL_HI] = ww[k, WS_WHEEL_C] + lim
        for i in range(first, first + n):
            o = o0 + SHOE_NSTATE * i
            R9 = zs[i, WS_SHOE_R:WS_SHOE_R + 9]
            px, py, pz = x[o], x[o + 1], x[o + 2]
            hx = Rh[0, 0] * (px - x[0]) + Rh[1, 0] * (py - x[1]) + Rh[2, 0] * (pz - x[2])
            for k in range(w0, w0 + nw):
                if hx < cw[k, WS_CWHEEL_LO] or hx > cw[k, WS_CWHEEL_HI]:
                    continue
                r = ch[CHAIN_RIM] if k == ksp else model.wheel[k, WHEEL_RADIUS]
                lim = r + reach + h_g
                ex = cw[k, WS_CWHEEL_C] - px
                ey = cw[k, WS_CWHEEL_C + 1] - py
                ez = cw[k, WS_CWHEEL_C + 2] - pz
                if ex * ex + ey * ey + ez * ez > lim * lim + half_w2:
                    continue
                # Wheel centre in the shoe frame; the inner side is -z.
                dx = R9[0] * ex + R9[3] * ey + R9[6] * ez
                dy = R9[1] * ex + R9[4] * ey + R9[7] * ez
                dz = R9[2] * ex + R9[5] * ey + R9[8] * ez
                if dz > 0.0:
                    continue
                cx = dx if abs(dx) < hp else (hp if dx > 0.0 else -hp)
                ax, az = dx - cx, dz
                dist = math.sqrt(ax * ax + az * az)
                gap = dist - r
                if gap >= h_g or dist < 1e-9:
                    continue
                if dy > clear:
                    e = dy - clear
                elif dy < -clear:
                    e = dy + clear
                else:
                    e = 0.0
                if gap >= 0.0 and e == 0.0:
                    continue
                nx, nz = ax / dist, az / dist
                # Normal (shoe frame, towards the wheel) and contact point to world.
                wnx = R9[0] * nx + R9[2] * nz
                wny = R9[3] * nx + R9[5] * nz
                wnz = R9[6] * nx + R9[8] * nz
                qx = R9[0] * cx
                qy = R9[3] * cx
                qz = R9[6] * cx
                vsx, vsy, vsz = point_velocity(x, o, zs, i, qx, qy, qz)
                vrx = cw[k, WS_CWHEEL_V] - vsx
                vry = cw[k, WS_CWHEEL_V + 1] - vsy
                vrz = cw[k, WS_CWHEEL_V + 2] - vsz
                f, cn = penalty(k_c, cmax, dmax, -gap, -(vrx * wnx + vry * wny + vrz * wnz)) if gap < 0.0 else (0.0, 0.0)
                zs[i, WS_SHOE_CL] += cn + c_g
                zs[i, WS_SHOE_CR] += (cn + c_g) * cx * cx
                rate = vrx * R9[1] + vry * R9[4] + vrz * R9[7]
                # The rim rolls freely along the shoe but not sideways: friction on the lateral
                # slip, viscous up to the Coulomb limit (the contact's own damping, so the step
                # limit already covers it).
                fl = -c_g * rate
                lim_f = mu_w * f
                if fl > lim_f:
                    fl = lim_f
                elif fl < -lim_f:
                    fl = -lim_f
                if e != 0.0:
                    # The guide (tooth or horns) holds a wheel that has moved sideways past the
                    # clearance while its rim is within the guide's height of the inner face:
                    # potential V = k_g s(gap) e^2 / 2, s falling smoothly from 1 on contact to 0
                    # at the guide's height, so lifting the shoe off and back does no work; its
                    # gap derivative is the guide's flank pushing the wheel up (the wheel riding
                    # onto the tooth).
                    if gap <= 0.0:
                        sw, dsw = 1.0, 0.0
                    else:
                        u = gap / h_g
                        sw = 1.0 - u * u * (3.0 - 2.0 * u)
                        dsw = -6.0 * u * (1.0 - u) / h_g
                    fg = -sw * (k_g * e + c_g * rate)
                    if fg * e < 0.0:       # damping never pulls the wheel onto the guide
                        fl += fg
                    f -= 0.5 * k_g * dsw * e * e
                fx = f * wnx + fl * R9[1]
                fy = f * wny + fl * R9[4]
                fz = f * wnz + fl * R9[7]
                cw[k, WS_CWHEEL_F] += fx
                cw[k, WS_CWHEEL_F + 1] += fy
                cw[k, WS_CWHEEL_F + 2] += fz
                add_force(zs, i, qx, qy, qz, -fx, -fy, -fz)


@njit
def sprocket_teeth(model, ws, x):
    """Front pin of each shoe near the sprocket against the teeth; torque into ws.side WS_SIDE_TEETH."""
    lay = model.layout
    o0 = lay[LAYOUT_SHOE]
    od = lay[LAYOUT_DRIVE]
    zs = ws.shoe
    ww = ws.wheel
    cw = ws.chain_wheel
    R = ws.m3[WS_M3_HULL]
    # Sprocket axle (hull y) in world axes.
    yx, yy, yz = R[0, 1], R[1, 1], R[2, 1]
    for s in range(2):
        ch = model.chain[s]
        first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
        hp = ch[CHAIN_HALF_PITCH]
        k = int(ch[CHAIN_SPROCKET])
        nteeth = ch[CHAIN_TEETH]
        half, root, tip, pin_r = ch[CHAIN_TOOTH_HALF], ch[CHAIN_TOOTH_ROOT], ch[CHAIN_TOOTH_TIP], ch[CHAIN_PIN_R]
        rp = ch[CHAIN_PITCH_R]
        k_c, cmax, dmax = ch[CHAIN_KW], ch[CHAIN_CW], ch[CHAIN_DMAX]
        clear, k_g = ch[CHAIN_GUIDE_CLEAR], ch[CHAIN_GUIDE_K]
        phase = ch[CHAIN_PHASE] + x[od + s]
        gap = 2.0 * math.pi / nteeth
        ccx, ccy, ccz = cw[k, WS_CWHEEL_C], cw[k, WS_CWHEEL_C + 1], cw[k, WS_CWHEEL_C + 2]
        omega = x[od + 2 + s]
        rho_hi2 = (tip + pin_r) ** 2
        cos_gap, sin_gap = math.cos(gap), math.sin(gap)
        rho_lo2 = max(root - pin_r, 0.0) ** 2
        torque = 0.0
        for i in range(first, first + n):
            o = o0 + SHOE_NSTATE * i
            R9 = zs[i, WS_SHOE_R:WS_SHOE_R + 9]
            qx, qy, qz = hp * R9[0], hp * R9[3], hp * R9[6]
            ex = x[o] + qx - ccx
            ey = x[o + 1] + qy - ccy
            ez = x[o + 2] + qz - ccz
            # Into hull axes: the sprocket plane is the hull's x-z plane.
            hx = R[0, 0] * ex + R[1, 0] * ey + R[2, 0] * ez
            hz = R[0, 2] * ex + R[1, 2] * ey + R[2, 2] * ez
            rho2 = hx * hx + hz * hz
            if rho2 > rho_hi2 or rho2 < rho_lo2:
                continue
            # The teeth guide the chain sideways too: a seated pin pushed back once it has moved
            # more than the guide clearance off the sprocket's plane.
            lat = ex * yx + ey * yy + ez * yz
            if lat > clear or lat < -clear:
                fl = -k_g * (lat - clear if lat > 0.0 else lat + clear)
                add_force(zs, i, qx, qy, qz, fl * yx, fl * yy, fl * yz)
                cw[k, WS_CWHEEL_F] -= fl * yx
                cw[k, WS_CWHEEL_F + 1] -= fl * yy
                cw[k, WS_CWHEEL_F + 2] -= fl * yz
            # Angle of the pin about +y (a rotation by beta takes hull x onto it), and the
            # nearest tooth, half a gap from the pockets.
            beta = math.atan2(-hz, hx)
            m = math.floor((beta - phase) / gap)
            tooth = phase + (m + 0.5) * gap
            c0, s0 = math.cos(tooth), math.sin(tooth)
            # The other tooth beside the pin: one gap behind or ahead (angle addition).
            sg = -sin_gap if beta - phase - m * gap < 0.5 * gap else sin_gap
            c1, s1 = c0 * cos_gap - s0 * sg, s0 * cos_gap + c0 * sg
            for side in range(2):
                # Tooth flank: the radial segment at the tooth's angle from root to tip,
                # thickness 2 half.
                if side == 0:
                    ux, uz = c0, -s0
                else:
                    ux, uz = c1, -s1
                along = hx * ux + hz * uz
                t = along
                if t < root:
                    t = root
                elif t > tip:
                    t = tip
                ax, az = hx - t * ux, hz - t * uz
                dist = math.sqrt(ax * ax + az * az)
                # The flank tapers from the pin circle to a quarter at the tip, so a pin leaving
                # along the span clears the tooth behind it.
                hw = half
                if t > rp:
                    hw = half * (1.0 - 0.75 * (t - rp) / (tip - rp))
                depth = hw + pin_r - dist
                if depth <= 0.0 or dist < 1e-9:
                    continue
                nx, nz = ax / dist, az / dist          # hull axes, from the tooth to the pin
                wnx = R[0, 0] * nx + R[0, 2] * nz
                wny = R[1, 0] * nx + R[1, 2] * nz
                wnz = R[2, 0] * nx + R[2, 2] * nz
                # Velocity of the tooth point: sprocket spin about the axle plus the wheel's own.
                cpx = R[0, 0] * (t * ux) + R[0, 2] * (t * uz)
                cpy = R[1, 0] * (t * ux) + R[1, 2] * (t * uz)
                cpz = R[2, 0] * (t * ux) + R[2, 2] * (t * uz)
                vtx = cw[k, WS_CWHEEL_V] + omega * (yy * cpz - yz * cpy)
                vty = cw[k, WS_CWHEEL_V + 1] + omega * (yz * cpx - yx * cpz)
                vtz = cw[k, WS_CWHEEL_V + 2] + omega * (yx * cpy - yy * cpx)
                vpx, vpy, vpz = point_velocity(x, o, zs, i, qx, qy, qz)
                rate = -((vpx - vtx) * wnx + (vpy - vty) * wny + (vpz - vtz) * wnz)
                f, cn = penalty(k_c, cmax, dmax, depth, rate)
                zs[i, WS_SHOE_CL] += cn
                zs[i, WS_SHOE_CR] += cn * hp * hp
                fx, fy, fz = f * wnx, f * wny, f * wnz
                add_force(zs, i, qx, qy, qz, fx, fy, fz)
                cw[k, WS_CWHEEL_F] -= fx
                cw[k, WS_CWHEEL_F + 1] -= fy
                cw[k, WS_CWHEEL_F + 2] -= fz
                # Torque of the pin's reaction on the sprocket about its axle: (cp x -f) . y.
                zs[i, WS_SHOE_TOOTH] += f
                torque -= ((cpy * fz - cpz * fy) * yx + (cpz * fx - cpx * fz) * yy
                           + (cpx * fy - cpy * fx) * yz)
        ws.side[s, WS_SIDE_TEETH] = torque
        # The teeth's forces reach the hull at the axle (WS_WHEEL_F); their moment about it is the
        # motor's reaction on the hull, up to the sprocket's own angular acceleration.
        ws.v6[WS_V6_FHULL, 1] += torque
        # The drive reads the teeth's resisting torque as a pull at the pitch radius.
        ws.side[s, WS_SIDE_PULL] = torque / model.side[s, SIDE_REFF]


@njit
def _top_run_level(model, ws, ch):
    """Hull-frame height above which a shoe is on the top run: the highest road-wheel centre.
    The ground cannot reach a shoe up there without reaching the wheels first."""
    z = -1e300
    for k in range(int(ch[CHAIN_WHEEL_FIRST]), int(ch[CHAIN_WHEEL_FIRST] + ch[CHAIN_WHEEL_N])):
        if model.wheel[k, WHEEL_ROLE] == ROLE_ROADWHEEL and ws.wheel[k, WS_WHEEL_C + 2] > z:
            z = ws.wheel[k, WS_WHEEL_C + 2]
    return z


@njit(inline="always")
def _above(R, x, o, z_cut):
    return (R[0, 2] * (x[o] - x[0]) + R[1, 2] * (x[o + 1] - x[1]) + R[2, 2] * (x[o + 2] - x[2])) > z_cut


@njit
def ground_contacts(model, terrain, ws, x, dt):
    """Outer face of every shoe on the rigid terrain, with friction; total normal per side."""
    lay = model.layout
    o0 = lay[LAYOUT_SHOE]
    oa = lay[LAYOUT_GANCHOR]
    zs = ws.shoe
    smp = ws.samples
    qx, qy, qz = smp[WS_SAMPLE_QX], smp[WS_SAMPLE_QY], smp[WS_SAMPLE_QZ]
    qh, qgx, qgy = smp[WS_SAMPLE_QH], smp[WS_SAMPLE_QGX], smp[WS_SAMPLE_QGY]
    # Friction stays on while settling (unlike the massless model's patches): a free shoe on
    # sloped ground would otherwise slide for ever, and the settled anchors carry into the run.
    # Only settling's first phase frees it along the chain (ws.chain_stick, sim/run.py _settle).
    R = ws.m3[WS_M3_HULL]
    for s in range(2):
        ch = model.chain[s]
        first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
        npt = int(ch[CHAIN_NPT])
        # The points are rows across the shoe, ``across`` to a row (build.py ground_points). The
        # right side takes each row's points in reverse: its sums into a shoe then run in the
        # mirror order of the left's, and a mirrored vehicle's stay exact mirror images (issue
        # 17; in the left's order, the ground's moment on a rolling shoe went off by a rounding).
        across = 1
        while across < npt and ch[CHAIN_PTS + 3 * across] == ch[CHAIN_PTS]:
            across += 1
        if npt % across != 0:
            across = 1          # not rows: each point a row of its own, in the build's order
        rows, rev = npt // across, s == 1
        z_cut = _top_run_level(model, ws, ch)
        m = 0
        for i in range(first, first + n):
            o = o0 + SHOE_NSTATE * i
            if _above(R, x, o, z_cut):
                continue
            R9 = zs[i, WS_SHOE_R:WS_SHOE_R + 9]
            for r in range(rows):
                for c in range(across):
                    p = r * across + (across - 1 - c if rev else c)
                    lx, ly, lz = ch[CHAIN_PTS + 3 * p], ch[CHAIN_PTS + 3 * p + 1], ch[CHAIN_PTS + 3 * p + 2]
                    qx[m] = x[o] + R9[0] * lx + R9[1] * ly + R9[2] * lz
                    qy[m] = x[o + 1] + R9[3] * lx + R9[4] * ly + R9[5] * lz
                    qz[m] = x[o + 2] + R9[6] * lx + R9[7] * ly + R9[8] * lz
                    m += 1
        heights_slopes(terrain, qx, qy, qz, m, qh, qgx, qgy)
        k_g, cmax, dmax = ch[CHAIN_KG], ch[CHAIN_CG], ch[CHAIN_DMAX]
        mu, kt, ct = ch[CHAIN_MU], ch[CHAIN_KT], ch[CHAIN_CT]
        normal_sum = 0.0
        m = 0
        for i in range(first, first + n):
            o = o0 + SHOE_NSTATE * i
            if _above(R, x, o, z_cut):
                for p in range(npt):
                    x[oa + 2 * (npt * i + p)] = 0.0
                    x[oa + 2 * (npt * i + p) + 1] = 0.0
                continue
            for r in range(rows):
                for c in range(across):
                    p = r * across + (across - 1 - c if rev else c)
                    aidx = oa + 2 * (npt * i + p)
                    inv = 1.0 / math.sqrt(1.0 + qgx[m] * qgx[m] + qgy[m] * qgy[m])
                    nx, ny, nz = -qgx[m] * inv, -qgy[m] * inv, inv
                    depth = (qh[m] - qz[m]) * nz
                    if depth <= 0.0:
                        x[aidx] = 0.0
                        x[aidx + 1] = 0.0
                        m += 1
                        continue
                    px, py, pz = qx[m] - x[o], qy[m] - x[o + 1], qz[m] - x[o + 2]
                    vx, vy, vz = point_velocity(x, o, zs, i, px, py, pz)
                    vn = vx * nx + vy * ny + vz * nz
                    f, cn = penalty(k_g, cmax, dmax, depth, -vn)
                    zs[i, WS_SHOE_CL] += cn + ct
                    zs[i, WS_SHOE_CR] += (cn + ct) * (px * px + py * py + pz * pz)
                    t1x, t1y, t1z, t2x, t2y, t2z = ground_axes(zs, i, nx, ny, nz)
                    v1 = vx * t1x + vy * t1y + vz * t1z
                    v2 = vx * t2x + vy * t2y + vz * t2z
                    f1, f2 = elastic_plastic_friction(x, aidx, mu * f, v1, v2, dt, kt, ct)
                    if ws.chain_stick[0] == 0.0:
                        # Settling's first phase: free along the chain, damped only.
                        x[aidx] = 0.0
                        f1 = -ct * v1
                    add_force(zs, i, px, py, pz, f * nx + f1 * t1x + f2 * t2x,
                               f * ny + f1 * t1y + f2 * t2y, f * nz + f1 * t1z + f2 * t2z)
                    normal_sum += f
                    zs[i, WS_SHOE_GROUND] += f
                    m += 1
        ws.side[s, WS_SIDE_NORMAL] = normal_sum


@njit(python=True)
def wheel_loads(model, ws):
    """Shoe forces on the wheels into hull axes (WS_WHEEL_F) and their magnitudes (WS_WHEEL_LOAD)."""
    R = ws.m3[WS_M3_HULL]
    ww = ws.wheel
    cw = ws.chain_wheel
    for k in range(model.wheel.shape[0]):
        fx, fy, fz = cw[k, WS_CWHEEL_F], cw[k, WS_CWHEEL_F + 1], cw[k, WS_CWHEEL_F + 2]
        ww[k, WS_WHEEL_F] = R[0, 0] * fx + R[1, 0] * fy + R[2, 0] * fz
        ww[k, WS_WHEEL_F + 1] = R[0, 1] * fx + R[1, 1] * fy + R[2, 1] * fz
        ww[k, WS_WHEEL_F + 2] = R[0, 2] * fx + R[1, 2] * fy + R[2, 2] * fz
        ww[k, WS_WHEEL_LOAD] = math.sqrt(fx * fx + fy * fy + fz * fz)


@njit
def segmented_forces(model, terrain, ws, x, dt, settle, soil):
    """Every force on and from the shoes; wheel forces into ws.wheel[:, WS_WHEEL_F] (hull axes).
    ``soil`` is a compile-time constant (sim/step.py): the shoes on soft soil, not rigid ground."""
    shoe_kinematics(model, ws, x, settle)
    wheels_world(model, ws, x)
    if model.layout[LAYOUT_PLANAR] != 0:
        bushings_planar(model, ws, x)
    else:
        bushings(model, ws, x)
    wheel_contacts(model, ws, x)
    sprocket_teeth(model, ws, x)
    if soil:
        # Soft soil instead of the rigid ground: each shoe's face a plate on the soil grid.
        for s in range(2):
            ws.side[s, WS_SIDE_NORMAL] = shoes_on_soil(model, terrain, ws, x, dt, s)
    else:
        ground_contacts(model, terrain, ws, x, dt)
    wheel_loads(model, ws)


@njit
def integrate_shoes(model, ws, x, dt):
    """Semi-implicit Euler for every shoe: Newton and Euler equations, then positions. Returns
    the index of the first shoe whose new velocity is not finite or past the run's limits
    (Model.limit LIMIT_SHOE_SPEED, LIMIT_SHOE_SPIN: compiler/pack.py limit_row), else -1:
    checked here, while the velocities are in registers, instead of in a second pass."""
    lay = model.layout
    o0 = lay[LAYOUT_SHOE]
    planar = lay[LAYOUT_PLANAR] != 0
    zs = ws.shoe
    bad = -1
    v_lim, w_lim = model.limit[LIMIT_SHOE_SPEED], model.limit[LIMIT_SHOE_SPIN]
    for s in range(2):
        ch = model.chain[s]
        first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
        m = ch[CHAIN_MASS]
        I0x, I0y, I0z = ch[CHAIN_I], ch[CHAIN_I + 1], ch[CHAIN_I + 2]
        h = 0.5 * dt
        for i in range(first, first + n):
            o = o0 + SHOE_NSTATE * i
            # The damping on the shoe's own velocity taken at the new velocity (the diagonal of
            # backward Euler in the dampers): the mass and inertias grow by dt times it.
            inv_m = 1.0 / (m + dt * zs[i, WS_SHOE_CL])
            dI = dt * zs[i, WS_SHOE_CR]
            Ix, Iy, Iz = I0x + dI, I0y + dI, I0z + dI
            vx = x[o + SHOE_VEL] + zs[i, WS_SHOE_F] * inv_m * dt
            vz = x[o + SHOE_VEL + 2] + zs[i, WS_SHOE_F + 2] * inv_m * dt
            qw, qx, qy, qz = x[o + SHOE_QUAT], x[o + SHOE_QUAT + 1], x[o + SHOE_QUAT + 2], x[o + SHOE_QUAT + 3]
            if planar:
                # Motion in the x-z plane: the shoe turns about y only, so Euler's equations
                # and the quaternion (w, 0, y, 0) reduce to their y parts.
                vy = 0.0
                wx = wz = 0.0
                # Body y is world y: the torque about it is the world one.
                wy = x[o + SHOE_W + 1] + zs[i, WS_SHOE_T + 1] / Iy * dt
                nw = qw - h * qy * wy
                ny = qy + h * qw * wy
                inv = 1.0 / math.sqrt(nw * nw + ny * ny)
                x[o + SHOE_QUAT] = nw * inv
                x[o + SHOE_QUAT + 2] = ny * inv
            else:
                vy = x[o + SHOE_VEL + 1] + zs[i, WS_SHOE_F + 1] * inv_m * dt
                R9 = zs[i, WS_SHOE_R:WS_SHOE_R + 9]
                # Torque into the body frame; Euler's equations I dw/dt = T - w x I w.
                tx, ty, tz = zs[i, WS_SHOE_T], zs[i, WS_SHOE_T + 1], zs[i, WS_SHOE_T + 2]
                bx = R9[0] * tx + R9[3] * ty + R9[6] * tz
                by = R9[1] * tx + R9[4] * ty + R9[7] * tz
                bz = R9[2] * tx + R9[5] * ty + R9[8] * tz
                wx, wy, wz = x[o + SHOE_W], x[o + SHOE_W + 1], x[o + SHOE_W + 2]
                wx += (bx - (I0z - I0y) * wy * wz) / Ix * dt
                wy += (by - (I0x - I0z) * wz * wx) / Iy * dt
                wz += (bz - (I0y - I0x) * wx * wy) / Iz * dt
                # q += q (0, w) dt / 2, renormalized: a shoe turns at most ~0.01 rad a step,
                # where this is as good as the exponential and a third of its cost.
                nw = qw - h * (qx * wx + qy * wy + qz * wz)
                nx = qx + h * (qw * wx + qy * wz - qz * wy)
                ny = qy + h * (qw * wy - qx * wz + qz * wx)
                nz = qz + h * (qw * wz + qx * wy - qy * wx)
                inv = 1.0 / math.sqrt(nw * nw + nx * nx + ny * ny + nz * nz)
                x[o + SHOE_QUAT] = nw * inv
                x[o + SHOE_QUAT + 1] = nx * inv
                x[o + SHOE_QUAT + 2] = ny * inv
                x[o + SHOE_QUAT + 3] = nz * inv
            x[o + SHOE_VEL] = vx
            x[o + SHOE_VEL + 1] = vy
            x[o + SHOE_VEL + 2] = vz
            x[o + SHOE_W] = wx
            x[o + SHOE_W + 1] = wy
            x[o + SHOE_W + 2] = wz
            x[o + SHOE_POS] += vx * dt
            x[o + SHOE_POS + 1] += vy * dt
            x[o + SHOE_POS + 2] += vz * dt
            # The sums of magnitudes: within sqrt(3) of the speeds, and no square roots.
            if bad < 0 and not (abs(vx) + abs(vy) + abs(vz) < v_lim and abs(wx) + abs(wy) + abs(wz) < w_lim):
                bad = i
    return bad
