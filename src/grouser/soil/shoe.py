"""Segmented track shoes on soft soil: each shoe's outer face is a plate on the soil grid
(soil/grid.py), with Bekker pressure and repetitive loading for the normal force (Madsen et al.
2010, eqs. 4.1, 4.4-4.5) and Janosi-Hanamoto shear for the horizontal force (eqs. 4.2-4.3), as
ATV applies them to its shoes (section 8.1.7). Called by track/segmented.py's ``ground_contacts``
in place of the rigid ground when the scenario has soil.

A shoe's face (at the grouser tips) is one plate of the shoe's pitch by the track's width,
heading along the shoe's x axis on the ground, under the undisturbed surface z_ref, the rigid
terrain's height under its centre; a face pitched against the ground (on the run's incline)
presses with its lower end, a face lying on a slope level with it (its tilt is taken from the
ground's normal, not the vertical). (Two plates a shoe, each at its own lowest point, follow a
tilted shoe better but cost twice: ~2 us a plate_force.) ``plate_force_b`` gives the vertical
pressure force over the horizontal area and the centroid's offset along the heading; the force
acts along the face's inward normal with that vertical part (on a tilted shoe its horizontal
part is compaction resistance), at the centroid. Bekker's b is the track's width: the contact
patch is the track, of which a shoe is a piece. The memory is committed every step but while
settling (which finds the static sinkage on the virgin curve). The pressure is damped
(Hunt-Crossley, HUNT_CROSSLEY) where the soil is elastic, on the unload-reload line and while
settling, not where it yields on the virgin curve; the strength takes the damped force, the
stress the face carries.

Shear (eqs. 4.2-4.3) in the ground's tangent plane, against the face's slip over the ground,
with Mohr-Coulomb's strength tau_max = c A + N tan(phi) on the face's own area A and its normal
force N (the stress normal to the face, so on a slope it scales with cos(slope), as in Wong's
uniform-load form and the massless track). Each shoe carries SHOE_SOIL_NSTATE numbers in the
state (layout LAYOUT_SOIL_J): the stretch of a tangential spring (along the shoe's heading and
across it) and j, the length of its slip since its first contact. The shear force is the
spring's, capped at Janosi-Hanamoto's envelope tau_max (1 - exp(-j/K)) of the moment (eq. 4.3
with Wong's j, what the closed forms integrate), the rigid ground's elastic-plastic friction
(contact/friction.py) with that envelope for mu N (soil/shear.py ``shoe_shear``). Slipping
steadily a shoe rides the envelope, so it keeps its j from one road wheel to the next, and its
shear follows its load. The spring's stiffness is STICK_STIFFNESS times the envelope's initial
slope at the side's mean pressure, one for every shoe of the side, and critically damped for a
shoe.

The shear is held while the shoe is lifted on the bottom run and reset when the shoe leaves the
run (its face turned up, on the wheels or the top run).
"""
from __future__ import annotations

import math

from .._jit import njit
from ..model.layout import (LAYOUT_SHOE, LAYOUT_SOIL_J, WS_M3_HULL, WS_SIDE_AREA, WS_SIDE_NORMAL, WS_SIDE_RESIST, WS_SIDE_SINK, WS_SIDE_TRACTION)
from ..model.massless import (WS_SAMPLE_QGX, WS_SAMPLE_QGY, WS_SAMPLE_QH, WS_SAMPLE_QX, WS_SAMPLE_QY, WS_SAMPLE_QZ)
from ..model.segmented import (CHAIN_FIRST, CHAIN_HALF_PITCH, CHAIN_MASS, CHAIN_N, CHAIN_PTS, CHAIN_WIDTH, SHOE_NSTATE, SHOE_SOIL_NSTATE, SHOE_VEL, WS_SHOE_CL, WS_SHOE_CR, WS_SHOE_GROUND, WS_SHOE_R, WS_SHOE_SINK, WS_SHOE_T, WS_SHOE_WW)
from ..contact.shoe_point import add_force, ground_axes
from ..terrain.query import heights_slopes
from .grid import plate_force_b
from .repetitive import soil_pressure
from .shear import shoe_shear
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
#: The shear spring's stiffness over Janosi-Hanamoto's initial stiffness at the side's mean
#: pressure (module docstring): a shoe coming from the span between two road wheels (next to no
#: load) under the next (3-4 times the mean) is back on the envelope after a slip of K / 5. At 3
#: (K: a third of the slip under a wheel at 17 %) the M113 climbed 20 deg at 17 % slip. About
#: 1.5 times the rigid ground's friction spring of a shoe (track/segmented/build.py: 2.3 MN/m).
STICK_STIFFNESS = 20.0
#: Hunt-Crossley damping of the soil's pressure on a face, s/m: F = F_soil (1 - HUNT_CROSSLEY v_n),
#: v_n the face's speed out of the ground (as the massless track's on soil, track/massless/soil.py,
#: whose default is 0.5 s/m). The unload-reload line is elastic: undamped, a shoe between two road
#: wheels bounces on it at ~10 Hz (100 N to 4 kN), and its bounce, through the shear at its face,
#: rocks and walks the bottom run; about 0.4 of critical for an 18 kg shoe on its unload line.
HUNT_CROSSLEY = 2.0
#: The damping's share of a plate's force grows from 0 on the virgin curve to all of it at this
#: fraction short of the virgin curve's force (the unload-reload line): a smooth switch, so a
#: shoe passing z_u does not see its force jump.
VIRGIN_BLEND = 0.05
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
    # The shear spring's stiffness: STICK_STIFFNESS times Janosi-Hanamoto's initial stiffness
    # tau_max / K of a face at the side's mean pressure of the last step (its normal force over
    # its area), and critical damping for a shoe on it: one stiffness for every shoe of the side,
    # whatever its own load (module docstring).
    a_prev = ws.side[s, WS_SIDE_AREA]
    p_mean = ws.side[s, WS_SIDE_NORMAL] / a_prev if a_prev > 0.0 else 0.0
    k_spring = STICK_STIFFNESS * (c_soil + p_mean * tan_phi) * seg * width / k_shear
    c_spring = 2.0 * math.sqrt(k_spring * ch[CHAIN_MASS])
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
        ji = oj + SHOE_SOIL_NSTATE * i
        nzi = -R9[8]
        if nzi < MIN_NORMAL_Z:
            x[ji] = 0.0
            x[ji + 1] = 0.0
            x[ji + 2] = 0.0
            continue
        # Heading: the shoe's x on the ground; the plates' horizontal length along it.
        sx, sy = R9[0], R9[3]
        sl = math.sqrt(sx * sx + sy * sy)
        ux, uy = sx / sl, sy / sl
        # The ground's normal under the shoe (its centre plate's query), and the face's tilt
        # from the ground along the heading: a face lying on a slope presses level with it; only
        # a face pitched against the ground (on the run's incline) presses with its lower end.
        gnz = 1.0 / math.sqrt(1.0 + qgx[m] * qgx[m] + qgy[m] * qgy[m])
        gnx, gny = -qgx[m] * gnz, -qgy[m] * gnz
        drop = abs(R9[0] * gnx + R9[3] * gny + R9[6] * gnz) * 0.5 * seg
        # The face's slip over the ground, in the ground's tangent plane: shoe centre velocity
        # plus omega x (face centre offset), less its part along the ground's normal.
        rx, ry, rz = R9[2] * face, R9[5] * face, R9[8] * face
        wx, wy, wz = zs[i, WS_SHOE_WW], zs[i, WS_SHOE_WW + 1], zs[i, WS_SHOE_WW + 2]
        vx = x[o + SHOE_VEL] + wy * rz - wz * ry
        vy = x[o + SHOE_VEL + 1] + wz * rx - wx * rz
        vz = x[o + SHOE_VEL + 2] + wx * ry - wy * rx
        vn = vx * gnx + vy * gny + vz * gnz
        vx, vy, vz = vx - vn * gnx, vy - vn * gny, vz - vn * gnz
        # Inward normal of the face (world); the force along it has the pressure's vertical part
        # (its horizontal part at most MAX_TAN of that). Only the part along the heading is kept:
        # that is compaction resistance of a shoe pitched on the run's incline; a shoe rolled
        # across its width is not pushed sideways by a vertical pressure law (kept, it pushed
        # the bottom run of a parked M113 off its wheels' guides).
        na = -(R9[2] * ux + R9[5] * uy)
        nx, ny = na * ux, na * uy
        nh = abs(na)
        scale = min(1.0 / nzi, MAX_TAN / nh) if nh > 0.0 else 1.0
        m0 = m
        tmax = 0.0
        for a in range(ncol):
            z = qh[m] - (qz[m] - drop)
            # Soil never stands above its undisturbed surface (ruts only go down): a plate above
            # it meets nothing, and the shoes rising onto the wheels need no cell loop.
            f = off = area = 0.0
            if z > 0.0:
                f, off, area, _ = plate_force_b(params, grid, window, cells, qx[m], qy[m], ux, uy, seg * sl,
                                                width, width, qh[m], qz[m] - drop, commit)
            # Hunt-Crossley damping on the face's sinking rate, on the elastic unload-reload
            # line only (the share of the plate's force short of the virgin curve's): sinking
            # on the virgin curve is plastic, dissipative already, and the road wheels press
            # the shoes under them down at 0.1-0.4 m/s, where a damped force carried 12 % of
            # the weight that the soil's strength did not see (benchmarks/diag_chain_soil.py).
            # While settling nothing is remembered, the virgin curve is elastic: damped whole.
            cn = 0.0
            if f > 0.0:
                elastic = 1.0
                if commit:
                    f_virgin = soil_pressure(params, width, 0.0, z) * seg * sl * width
                    elastic = min(1.0, max(0.0, 1.0 - f / f_virgin) / VIRGIN_BLEND)
                cn = HUNT_CROSSLEY * elastic * f
                f = max(0.0, f - cn * vn)
            # Mohr-Coulomb's strength of the plate (eq. 4.2) on the stress normal to the face:
            # its normal force over the face's own area (the horizontal area over sl), so on a
            # slope the strength scales with cos(slope) as in Wong's uniform-load form (and as
            # the massless track's, track/massless/soil.py), not cos^2 as the vertical force
            # over the horizontal area would.
            fn = f * math.sqrt(1.0 + (scale * nh) ** 2)
            # The slopes' rows hold each plate's force (damped: the strength is the face's
            # normal stress's), strength, centroid offset and sinkage from here on, the
            # plates' x row its damping coefficient.
            qgx[m] = f
            qx[m] = cn
            qgy[m] = c_soil * area / sl + fn * tan_phi if f > 0.0 else 0.0
            qz[m] = off
            qh[m] = z
            if f > 0.0:
                tmax += qgy[m]
                zs[i, WS_SHOE_SINK] = max(zs[i, WS_SHOE_SINK], z)
                area_sum += area
                sink_sum += area * z
            m += 1
        if tmax <= 0.0:
            # The mobilized shear is kept (and frozen) while the shoe is off the soil on the
            # bottom run: a lightly loaded shoe between the wheels that lifts for a step and
            # lands where it was meets the soil it had sheared.
            continue
        # The shear over the face's slip in the ground's tangent plane, on axes along the shoe's
        # heading (e1) and across it (e2 = n x e1), as the rigid ground's friction
        # (track/segmented/forces.py ground_contacts): a spring of fixed stiffness that slides on
        # Janosi-Hanamoto's envelope tau_max (1 - exp(-j/K)), j the slip since first contact
        # (module docstring).
        t1x, t1y, t1z, t2x, t2y, t2z = ground_axes(zs, i, gnx, gny, gnz)
        v1 = vx * t1x + vy * t1y + vz * t1z
        v2 = vx * t2x + vy * t2y + vz * t2z
        f1, f2 = shoe_shear(x, ji, tmax, v1, v2, dt, k_shear, k_spring, c_spring)
        zs[i, WS_SHOE_CL] += c_spring
        zs[i, WS_SHOE_CR] += c_spring * (rx * rx + ry * ry + rz * rz)
        # The shear per unit strength, so a plate's share is its strength times it.
        mx = (f1 * t1x + f2 * t2x) / tmax
        my = (f1 * t1y + f2 * t2y) / tmax
        mz = (f1 * t1z + f2 * t2z) / tmax
        m = m0
        for a in range(ncol):
            f, t_a, off = qgx[m], qgy[m], qz[m]
            if f > 0.0:
                lx = (a + 0.5) * seg - 0.5 * ncol * seg
                px, py, pz = R9[0] * lx + rx + off * ux, R9[3] * lx + ry + off * uy, R9[6] * lx + rz
                fsx, fsy, fsz = t_a * mx, t_a * my, t_a * mz
                # The Hunt-Crossley damping (in f) taken implicitly with the shoe's other
                # dampers (track/segmented/forces.py integrate_shoes).
                cn = qx[m]
                zs[i, WS_SHOE_CL] += cn
                zs[i, WS_SHOE_CR] += cn * (px * px + py * py + pz * pz)
                fhx, fhy = f * scale * nx, f * scale * ny
                add_force(zs, i, px, py, pz, fhx + fsx, fhy + fsy, f + fsz)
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
