"""Massless track on soft soil: the bottom run pressed into a soil grid with memory, Bekker
pressure (Madsen et al. 2010, eq. 4.1) with repetitive loading (eqs. 4.4-4.5) for the normal
forces and Janosi-Hanamoto shear (eqs. 4.2-4.3) for traction, as ATV applies them (section 8.1.7).

Per track plane (track/massless.py's planes: the track's width split in ``planes`` strips):
1. the bottom run is the wheels' lower envelope and the straight lines between adjacent wheels
   (massless._pair_lines), sampled at nodes fixed in the hull frame, one sample spacing apart,
   from the front of the sprocket to the back of the idler;
2. the soil is the strip under those nodes (soil/strip.py): each grid cell under the strip sinks
   to the depth of the run at its centre below the undisturbed surface (the rigid terrain's
   height under the node) and presses with the pressure its memory gives; the cell's force goes
   to the two nodes around it, so a node carries the plate of two spacings around it; the
   memory is committed every step, so the ruts stay;
3. a node's force acts along the run's normal there, with the vertical pressure force over the
   horizontal area as its vertical part (on an incline the pressure's horizontal part is the
   compaction resistance): all on the wheel it lies under, or split linearly between the two
   wheels of the span it lies on;
4. shear: each node carries the shear displacement j (along and across the hull, in its x-y
   plane) of the track material passing it. The material moves back through the nodes at the
   track speed v_t while it slips over the ground at the track's slip velocity, the hull
   point's velocity less v_t along x; j is advected with it (semi-Lagrangian, linear between
   nodes: exact for the linear profile of steady slip) and grows by the slip velocity times dt;
   a node out of contact has j = 0, so j grows from the front of each contact patch. In steady
   slip i = 1 - v/v_t this is j(x) = i x, x the distance behind the front of the contact
   (Wong's j = i x, soil/closed_form.tractive_effort). The shear stress
   tau = (c + p tan phi)(1 - exp(-|j|/K)), p the stress normal to the run (the node's normal
   force over the run's area, so on a slope theta the strength scales with cos theta as in
   Wong's uniform-load form, not cos^2 as the vertical pressure would), opposes j and is
   horizontal in the hull frame (ATV:
   Janosi-Hanamoto for the horizontal forces, Madsen et al. 2010, section 8.1.7); it acts on the
   hull at the node (as massless.py's friction) and reacts at the sprocket as torque. It is
   scaled by the friction scale (off while settling), and damped through j's rate at the node,
   which is zero in steady slip.

Channels (ws.side): tractive effort (the shear's forward part), motion resistance (the normal
forces' backward part), mean sinkage and loaded area; per road wheel the sinkage under
it (ws.wheel_sink, the sinkage of the run under its centre, the deeper plane's). Bekker's
b is the track's width.
"""
from __future__ import annotations

import math

from ..._jit import njit
from ...model.layout import (LAYOUT_SOIL_J, LAYOUT_SOIL_NODES, LAYOUT_V, WS_M3_HULL, SIDE_COUNT, SIDE_HC, SIDE_NPLANE, SIDE_START, SIDE_Y, WS_V6_FHULL, WHEEL_RADIUS, WS_WHEEL_C, WS_WHEEL_DELTA, WS_WHEEL_F, WS_WHEEL_LOAD, WS_SIDE_AREA, WS_SIDE_NORMAL, WS_SIDE_PULL, WS_SIDE_RESIST, WS_SIDE_SINK, WS_SIDE_TRACTION, WS_SIDE_VT)
from ...model.massless import (MASSLESS_MAXPLANES, MSIDE_SOIL_U0, MSIDE_WIDTH, WS_SPAN_LENGTH, WS_SPAN_LX, WS_SPAN_LZ, WS_SPAN_NX, WS_SPAN_NZ, WS_SPAN_T1X, WS_SPAN_T1Z, WS_NODE_A, WS_NODE_D, WS_NODE_F, WS_NODE_JL, WS_NODE_JT, WS_NODE_NX, WS_NODE_NZ, WS_NODE_QGX, WS_NODE_QGY, WS_NODE_QH, WS_NODE_QX, WS_NODE_QY, WS_NODE_QZ, WS_NODE_W, WS_NODE_WHEEL, WS_NODE_XI)
from ...chassis.spatial import add_point_force
from ...soil.params import SOIL_C, SOIL_K, SOIL_TANPHI
from ...soil.strip import strip_force
from ...terrain.query import heights_slopes
from .forces import _pair_lines, start_wheel_force

#: The run's normal is never taken flatter than this from the vertical (45 deg): the front of a
#: sprocket is nearly vertical, where Bekker's vertical law says nothing (that is bulldozing);
#: past it the force keeps the normal's direction and 1.41 times the pressure's vertical force.
MIN_NORMAL_Z = math.sqrt(0.5)


@njit
def shear_damping_time(params, g):
    """Damping time of the shear (s): 0.7 of critical for a vehicle on the initial shear stiffness
    (c + p tan(phi)) / K of its soil, taken at tan(phi) (at least 0.1) and p = its weight over
    its area: 1.4 sqrt(K / (g tan(phi))), as contact/friction.py's anchors."""
    return 1.4 * math.sqrt(params[SOIL_K] / (g * max(params[SOIL_TANPHI], 0.1)))


@njit
def bottom_run(ww, spans, radius, first, count, u0, h, nn, nd):
    """The bottom run at the nodes u_k = u0 - k h (hull frame) into nd: its height WS_NODE_W, unit
    normal (WS_NODE_NX, WS_NODE_NZ), and the wheel row it lies under (WS_NODE_XI = -1) or the first wheel of the
    span it lies on with the fraction WS_NODE_XI along it; WS_NODE_WHEEL = -1 beyond the wheels."""
    last = first + count - 1
    wi = first
    on_line = False
    for k in range(nn):
        u = u0 - k * h
        # Pieces along decreasing u: arc of wheel wi down to its tangent point with the next
        # wheel, the line of the pair down to its tangent point on that wheel, the next arc ...
        while True:
            if not on_line:
                if wi < last and u < spans[wi, WS_SPAN_T1X]:
                    on_line = True
                    continue
                break
            t2x = spans[wi, WS_SPAN_T1X] + spans[wi, WS_SPAN_LENGTH] * spans[wi, WS_SPAN_LX]
            if u < t2x:
                on_line = False
                wi += 1
                continue
            break
        if on_line:
            t1x, t1z = spans[wi, WS_SPAN_T1X], spans[wi, WS_SPAN_T1Z]
            lx, lz, span = spans[wi, WS_SPAN_LX], spans[wi, WS_SPAN_LZ], spans[wi, WS_SPAN_LENGTH]
            along = (t1x - u) / -lx if lx < 0.0 else 0.0
            nd[WS_NODE_W, k] = t1z + along * lz
            nd[WS_NODE_NX, k] = spans[wi, WS_SPAN_NX]
            nd[WS_NODE_NZ, k] = spans[wi, WS_SPAN_NZ]
            nd[WS_NODE_WHEEL, k] = wi
            nd[WS_NODE_XI, k] = min(max(along / span, 0.0), 1.0) if span > 1e-9 else 0.0
        else:
            cx, cz, r = ww[wi, WS_WHEEL_C], ww[wi, WS_WHEEL_C + 2], radius[wi]
            du = u - cx
            if abs(du) >= r:
                nd[WS_NODE_WHEEL, k] = -1.0
                continue
            a = math.sqrt(r * r - du * du)
            nd[WS_NODE_W, k] = cz - a
            nd[WS_NODE_NX, k] = -du / r
            nd[WS_NODE_NZ, k] = a / r
            nd[WS_NODE_WHEEL, k] = wi
            nd[WS_NODE_XI, k] = -1.0


@njit
def _advect(x, oj, nn, c):
    """Shift the shear displacements (2 per node from x[oj]) back by c nodes (the material's
    motion in a step), linear between nodes; material from ahead of node 0 or behind the last
    node arrives unsheared."""
    if c == 0.0:
        return
    # Sweep against the motion so every source is read before it is overwritten.
    for kk in range(nn):
        k = nn - 1 - kk if c > 0.0 else kk
        src = k - c
        k0 = int(math.floor(src))
        f = src - k0
        a0 = a1 = b0 = b1 = 0.0
        if 0 <= k0 < nn:
            a0, b0 = x[oj + 2 * k0], x[oj + 2 * k0 + 1]
        if 0 <= k0 + 1 < nn:
            a1, b1 = x[oj + 2 * k0 + 2], x[oj + 2 * k0 + 3]
        x[oj + 2 * k] = a0 + f * (a1 - a0)
        x[oj + 2 * k + 1] = b0 + f * (b1 - b0)


@njit
def massless_soil_forces(model, terrain, ws, x, dt):
    """Normal forces on the wheels (ws.wheel[:, WS_WHEEL_F], hull frame), traction on the hull
    (ws.v6[WS_V6_FHULL]); per side the pull along the track, the normal load and the soil channels."""
    lay = model.layout
    R = ws.m3[WS_M3_HULL]
    f_hull = ws.v6[WS_V6_FHULL]
    ww = ws.wheel
    spans = ws.span
    nd = ws.soil_nodes
    radius = model.wheel[:, WHEEL_RADIUS]
    params = model.soil
    grid, window, cells = model.soil_grid, ws.soil_window, ws.soil_cells
    c_soil, tan_phi, k_shear = params[SOIL_C], params[SOIL_TANPHI], params[SOIL_K]
    tau_d = shear_damping_time(params, -model.gravity[2])
    h = model.sample_spacing
    nn = lay[LAYOUT_SOIL_NODES]
    ov = lay[LAYOUT_V]
    wx, wy, wz = x[ov], x[ov + 1], x[ov + 2]
    vx, vy, vz = x[ov + 3], x[ov + 4], x[ov + 5]
    mu_scale = ws.mu_scale[0]
    # Settling (friction scale 0) finds the static sinkage on the virgin curve: a dynamic drop
    # committed to the memory would leave the vehicle on the unload line of its overshoot.
    commit = mu_scale > 0.0
    for k in range(ww.shape[0]):
        start_wheel_force(model, ww, k)
        ww[k, WS_WHEEL_DELTA] = 0.0
        ws.wheel_sink[k] = 0.0
    # The heading: hull x on the horizontal. Nodes are h apart along hull x, hs horizontally.
    ex, ey = R[0, 0], R[1, 0]
    cu = math.sqrt(ex * ex + ey * ey)
    ux, uy = ex / cu, ey / cu
    hs = h * cu
    for side in range(2):
        sp = model.side[side]
        first, count = int(sp[SIDE_START]), int(sp[SIDE_COUNT])
        for col in (WS_SIDE_PULL, WS_SIDE_NORMAL, WS_SIDE_TRACTION, WS_SIDE_RESIST, WS_SIDE_SINK, WS_SIDE_AREA):
            ws.side[side, col] = 0.0
        if count == 0:
            continue
        _pair_lines(ww, spans, radius, first, count)
        msp = model.massless_side[side]
        u0 = msp[MSIDE_SOIL_U0]
        bottom_run(ww, spans, radius, first, count, u0, h, nn, nd)
        w_min = 1e300
        for k in range(nn):
            if nd[WS_NODE_WHEEL, k] >= 0.0 and nd[WS_NODE_W, k] < w_min:
                w_min = nd[WS_NODE_W, k]
        vt = ws.side[side, WS_SIDE_VT]
        hc = sp[SIDE_HC]
        npl = int(sp[SIDE_NPLANE])
        width = msp[MSIDE_WIDTH]
        hw = 0.5 * width / npl
        pull = normal = traction = resist = area_sum = sink_sum = 0.0
        for plane in range(npl):
            yp = sp[SIDE_Y] + model.plane_offset[side, plane]
            # The strip's origin: node 0 at the level of the run's lowest point (the nodes'
            # horizontal offsets from the hull's tilt are then exact where the run is flat).
            ox = x[0] + R[0, 0] * u0 + R[0, 1] * yp + R[0, 2] * w_min
            oy = x[1] + R[1, 0] * u0 + R[1, 1] * yp + R[1, 2] * w_min
            for k in range(nn):
                w = nd[WS_NODE_W, k]
                u = u0 - k * h
                nd[WS_NODE_QX, k] = ox - k * hs * ux
                nd[WS_NODE_QY, k] = oy - k * hs * uy
                nd[WS_NODE_QZ, k] = x[2] + R[2, 0] * u + R[2, 1] * yp + R[2, 2] * w
            heights_slopes(terrain, nd[WS_NODE_QX], nd[WS_NODE_QY], nd[WS_NODE_QZ], nn, nd[WS_NODE_QH], nd[WS_NODE_QGX], nd[WS_NODE_QGY])
            for k in range(nn):
                nd[WS_NODE_D, k] = nd[WS_NODE_QH, k] - nd[WS_NODE_QZ, k] if nd[WS_NODE_WHEEL, k] >= 0.0 else -1.0
                nd[WS_NODE_F, k] = 0.0
                nd[WS_NODE_A, k] = 0.0
            # (WS_NODE_QGX, the terrain's slope, serves as the strip's scratch from here on.)
            strip_force(params, grid, window, cells, ox, oy, ux, uy, hw, hs, nn, nd[WS_NODE_D], width, commit,
                        nd[WS_NODE_F], nd[WS_NODE_A], nd[WS_NODE_QGX])
            # A wheel's sinkage: the run's under its centre (the node nearest below it), in contact.
            for kk in range(first, first + count):
                k = int(math.floor((u0 - ww[kk, WS_WHEEL_C]) / h + 0.5))
                if 0 <= k < nn and nd[WS_NODE_F, k] > 0.0 and nd[WS_NODE_D, k] > ws.wheel_sink[kk]:
                    ws.wheel_sink[kk] = nd[WS_NODE_D, k]
            # Shear displacements of this plane's nodes: carried back with the material.
            oj = lay[LAYOUT_SOIL_J] + 2 * nn * (side * model.massless[MASSLESS_MAXPLANES] + plane)
            for k in range(nn):
                nd[WS_NODE_JL, k] = x[oj + 2 * k]
                nd[WS_NODE_JT, k] = x[oj + 2 * k + 1]
            _advect(x, oj, nn, vt * dt / h)
            for k in range(nn):
                fv = nd[WS_NODE_F, k]
                if fv <= 0.0:
                    x[oj + 2 * k] = 0.0
                    x[oj + 2 * k + 1] = 0.0
                    continue
                u = u0 - k * h
                w = nd[WS_NODE_W, k]
                nx, nz = nd[WS_NODE_NX, k], nd[WS_NODE_NZ, k]
                # Hull point velocity (hull frame) and its world vertical part.
                pvx = vx + wy * w - wz * yp
                pvy = vy + wz * u - wx * w
                pvz = vz + wx * yp - wy * u
                vzw = R[2, 0] * pvx + R[2, 1] * pvy + R[2, 2] * pvz
                # Hunt-Crossley damping on the sinking rate (the track's massless damping), so the
                # rebound along the unload line is not undamped; the rate is vertical, so a run
                # gliding forward over the soil (steady on the incline at the front) adds none.
                fv *= max(0.0, 1.0 - hc * vzw)
                # Normal force along the run's normal, its vertical part the pressure's.
                nwz = R[2, 0] * nx + R[2, 2] * nz
                fn = fv / max(nwz, MIN_NORMAL_Z)
                fnx, fnz = fn * nx, fn * nz
                kw = int(nd[WS_NODE_WHEEL, k])
                xi = nd[WS_NODE_XI, k]
                if xi < 0.0:
                    ww[kw, WS_WHEEL_F] += fnx
                    ww[kw, WS_WHEEL_F + 2] += fnz
                    ww[kw, WS_WHEEL_LOAD] += fn
                else:
                    ww[kw, WS_WHEEL_F] += (1.0 - xi) * fnx
                    ww[kw, WS_WHEEL_F + 2] += (1.0 - xi) * fnz
                    ww[kw, WS_WHEEL_LOAD] += (1.0 - xi) * fn
                    ww[kw + 1, WS_WHEEL_F] += xi * fnx
                    ww[kw + 1, WS_WHEEL_F + 2] += xi * fnz
                    ww[kw + 1, WS_WHEEL_LOAD] += xi * fn
                normal += fn
                # Forward (horizontal heading) part of a hull-frame x-z vector: R row 0/1 . v.
                resist -= (R[0, 0] * fnx + R[0, 2] * fnz) * ux + (R[1, 0] * fnx + R[1, 2] * fnz) * uy
                area_sum += nd[WS_NODE_A, k]
                sink_sum += nd[WS_NODE_A, k] * nd[WS_NODE_D, k]
                # Slip of the track material over the ground, in the hull's x-y plane (the ground's,
                # give or take the pitch): the hull point's velocity less the track speed, the
                # track's slip velocity v - v_t wherever the node lies on the run.
                slip_long = pvx - vt
                j_long = x[oj + 2 * k] + slip_long * dt
                j_lat = x[oj + 2 * k + 1] + pvy * dt
                x[oj + 2 * k] = j_long
                x[oj + 2 * k + 1] = j_lat
                # Damping: the shear at j plus tau_d times j's rate at the node. In steady slip the
                # profile j(x) stands still under the nodes and this adds nothing; when the hull
                # surges on the soil's shear stiffness it damps that near 0.7 of critical
                # (tau_d as the friction anchors', from K and tan(phi)).
                j_long += tau_d * (j_long - nd[WS_NODE_JL, k]) / dt
                j_lat += tau_d * (j_lat - nd[WS_NODE_JT, k]) / dt
                jm = math.sqrt(j_long * j_long + j_lat * j_lat)
                if jm <= 0.0 or mu_scale == 0.0:
                    continue
                # Janosi-Hanamoto (eq. 4.3) over the node's area, opposing the displacement, with
                # Mohr-Coulomb's strength on the stress normal to the run: the normal force fn over
                # the run's own area (the horizontal cell area over the normal's vertical part), so
                # on a slope the strength scales with cos(slope) as in Wong's uniform-load form.
                a_run = nd[WS_NODE_A, k] / max(nwz, MIN_NORMAL_Z)
                tau_a = mu_scale * (c_soil * a_run + fn * tan_phi) * -math.expm1(-jm / k_shear)
                f_long = -tau_a * j_long / jm
                f_lat = -tau_a * j_lat / jm
                add_point_force(f_hull, u, yp, w, f_long, f_lat, 0.0)
                pull -= f_long
                traction += (R[0, 0] * f_long + R[0, 1] * f_lat) * ux + (R[1, 0] * f_long + R[1, 1] * f_lat) * uy
        ws.side[side, WS_SIDE_PULL] = pull
        ws.side[side, WS_SIDE_NORMAL] = normal
        ws.side[side, WS_SIDE_TRACTION] = traction
        ws.side[side, WS_SIDE_RESIST] = resist
        ws.side[side, WS_SIDE_AREA] = area_sum
        ws.side[side, WS_SIDE_SINK] = sink_sum / area_sum if area_sum > 0.0 else 0.0
