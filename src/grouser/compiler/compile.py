"""Compile a Scenario into the Model, Inputs, terrain and initial state the kernels run on.

Massless and wheeled track models (track/): the track's shoes are lumped into the hull at the
belt's centroid (their weight is carried, their inertia adds to the hull and to the drive), the
idler is held at its design position, and each road wheel on an arm or slide is one DOF.
Segmented track (build/segmented.py): the shoes are bodies of their own, the idler's arm or slide
is a link whose spring is the tensioner, and the support rollers join the wheels.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np

from ..chassis.spatial import spatial_inertia_np
from ..errors import SpecError
from ..spec.derived import belt_geometry, track_speed_radius
from ..model import layout as L
from ..track.segmented import build as seg
from .bodies import Lump, add_link, joint_inertia, lever2, track_ring_inertia
from .inputs import driver_inputs
from ..model.arrays import Inputs, Model, Workspace, make_workspace, no_chain
from .soil import build_soil, node_count, soil_stiffness

SIDES = ("left", "right")
SETTLE_TIME_CONSTANT = 0.05   # s: mass-proportional damping while settling, near critical for heave
# Largest omega*dt allowed for the stiffest mode. Semi-implicit Euler is stable below 2 for an
# undamped oscillator; contact damping and the stiffening at twice the static load, where omega
# is evaluated, take the rest of the margin.
STABLE_OMEGA_DT = 1.5


@dataclass
class Built:
    model: Model
    inputs: Inputs
    terrain: object
    workspace: Workspace
    state: np.ndarray
    wheel_names: list
    link_names: list
    link_of_body: list
    body_geometry: dict
    dt_max: float
    shoes: list = None            # segmented: per side (centres, angles, vel, omega) in the design
    ground_depth: float = 0.0     # wheel rim to ground contact (shoe thickness + grouser)
    chain_names: list = None      # segmented: per side (side, shoes, span names) for the channels
    idler_lift: list = None       # segmented: (idler link, tensioner compression) the chain closes at
    soil_names: list = None       # soft soil: the bodies whose sinkage is recorded, in kernel order

    @property
    def off(self) -> SimpleNamespace:
        """The state layout (Model.layout) by name, for Python code."""
        lay = self.model.layout
        return SimpleNamespace(nlink=int(lay[L.LAYOUT_NLINK]), nwheel=int(lay[L.LAYOUT_NWHEEL]), q=int(lay[L.LAYOUT_Q]),
                               V=int(lay[L.LAYOUT_V]), qd=int(lay[L.LAYOUT_QD]), drive=int(lay[L.LAYOUT_DRIVE]),
                               ctrl=int(lay[L.LAYOUT_CTRL]), time=int(lay[L.LAYOUT_TIME]),
                               anchor=int(lay[L.LAYOUT_ANCHOR]), nshoe=int(lay[L.LAYOUT_NSHOE]),
                               shoe=int(lay[L.LAYOUT_SHOE]), ganchor=int(lay[L.LAYOUT_GANCHOR]),
                               soil_j=int(lay[L.LAYOUT_SOIL_J]))


def compile_scenario(scenario, track) -> Built:
    """``track`` is the track model's module (track/wheeled.py or track/massless.py)."""
    from ..terrain import build_terrain

    veh = scenario.vehicle
    planar = scenario.planar
    segmented = getattr(track, "SEGMENTED", False)
    sides = [veh.tracks.left] if planar else [veh.tracks.left, veh.tracks.right]
    scale = 0.5 if planar else 1.0  # the planar half-vehicle carries half the hull
    terrain = build_terrain(scenario.terrain, path="terrain")

    hull = Lump()
    h = veh.hull
    hull.add(h.mass * scale, (h.cg[0], 0.0 if planar else h.cg[1], h.cg[2]),
             tuple(i * scale for i in h.inertia))

    wheel = dict(side=[], role=[], link=[], radius=[], width=[], c0=[], active=[], name=[])
    link = dict(type=[], pivot=[], axis=[], S=[], mass=[], com0=[], I0=[], wheel0=[], sign=[], k=[], c=[],
                preload=[], lo=[], hi=[], name=[], coord_unit=[], accel=[], kind=[], lever=[], table=[])
    wheel_range = [(0, 0), (0, 0)]
    side_start, side_count = [0, 0], [0, 0]
    side_par = {k: [0.0, 0.0] for k in ("y", "kappa", "hc", "mu", "s0", "tau", "rr", "r_eff", "J")}
    nplane = [0, 0]
    offsets = np.zeros((2, 8))
    g = scenario.gravity

    for si, a in enumerate(sides):
        sname = SIDES[si]
        y = 0.0 if planar else a.y  # the planar half-vehicle runs in the x-z plane
        t = a.track
        cp = t.massless
        mu = scenario.terrain.friction if scenario.terrain.friction is not None else cp.friction
        if segmented and scenario.terrain.friction is None:
            mu = t.segmented.friction
        nplane[si] = track.planes(cp)
        w = t.width
        for j in range(nplane[si]):
            offsets[si, j] = -w / 2 + (j + 0.5) * w / nplane[si]
        side_par["y"][si] = y
        side_par["kappa"][si] = cp.stiffness / nplane[si]
        side_par["hc"][si] = cp.damping
        side_par["mu"][si] = mu
        side_par["s0"][si] = cp.stiction_displacement
        # Stick-phase damping near 0.7 of critical for the whole vehicle on its anchors.
        side_par["tau"][si] = 1.4 * math.sqrt(cp.stiction_displacement / (mu * g)) if mu > 0 else 0.0
        side_par["rr"][si] = cp.rolling_resistance
        r_eff = track_speed_radius(a)
        side_par["r_eff"][si] = r_eff

        sp = a.sprocket
        idl = a.idler
        if segmented:
            # Lumped into the hull: sprocket and rollers; the idler is a link, the shoes bodies.
            hull.add(sp.mass, (sp.position[0], y, sp.position[1]), sp.inertia)
            for r in a.support_rollers:
                hull.add(r.mass, (r.position[0], y, r.position[1]))
            # The idler and road wheels have no spin of their own here (their contacts with the
            # shoes pass no torque), so their spin inertia rides on the sprocket at the chain's
            # speed ratio, as in the massless model; the shoes' is in their own motion.
            J = sp.inertia[1] + idl.inertia[1] * (r_eff / idl.radius) ** 2
        else:
            # Lumped into the hull: sprocket, idler (held), rollers, shoes.
            hull.add(sp.mass, (sp.position[0], y, sp.position[1]), sp.inertia)
            hull.add(idl.mass, (idl.position[0], y, idl.position[1]), idl.inertia)
            mount = idl.mount
            if mount.type == "slider":
                hull.add(mount.carrier_mass, (idl.position[0], y, idl.position[1]))
            else:
                hull.add(mount.mass, ((mount.pivot[0] + idl.position[0]) / 2, y,
                                      (mount.pivot[1] + idl.position[1]) / 2), mount.inertia)
            for r in a.support_rollers:
                hull.add(r.mass, (r.position[0], y, r.position[1]))
            belt = belt_geometry(a)
            shoes_mass = t.shoes * t.shoe_mass
            cx, cz = belt["centroid"]
            hull.add(shoes_mass, (cx, y, cz), track_ring_inertia(shoes_mass, belt["loop"]))
            J = sp.inertia[1] + idl.inertia[1] * (r_eff / idl.radius) ** 2 + shoes_mass * r_eff ** 2

        # Wheels of the outline, front to back.
        outline = [("sprocket", L.ROLE_SPROCKET, sp.position, sp.radius, None, t.width)]
        outline += [(f"roadwheel{i + 1}", L.ROLE_ROADWHEEL, rw.position, rw.radius, rw, rw.width)
                    for i, rw in enumerate(a.roadwheels)]
        outline += [("idler", L.ROLE_IDLER, idl.position, idl.radius, None, idl.width)]
        outline.sort(key=lambda o: -o[2][0])
        side_start[si] = len(wheel["radius"])
        side_count[si] = len(outline)
        if segmented:
            outline += [(f"roller{i + 1}", L.ROLE_ROLLER, r.position, r.radius, None, t.width)
                        for i, r in enumerate(a.support_rollers)]
        for name, role, pos, radius, rw, width in outline:
            c0 = (pos[0], y, pos[1])
            wheel["side"].append(si)
            wheel["role"].append(role)
            wheel["radius"].append(radius)
            wheel["width"].append(width)
            wheel["c0"].append(c0)
            wheel["active"].append(1 if track.wheel_active(role) else 0)
            wheel["name"].append(f"{sname}.{name}")
            li = -1
            if rw is not None:
                J += rw.inertia[1] * (r_eff / rw.radius) ** 2
                sus = rw.suspension
                if sus.type == "rigid":
                    hull.add(rw.mass, c0, rw.inertia)
                else:
                    li = len(link["type"])
                    n = name.removeprefix("roadwheel")
                    add_link(link, sus, rw, c0, y, sname, n)
            elif segmented and role == L.ROLE_IDLER:
                li = len(link["type"])
                seg.idler_link(link, a, y, sname)
            wheel["link"].append(li)
        wheel_range[si] = (side_start[si], len(wheel["radius"]) - side_start[si])
        side_par["J"][si] = J
        if segmented:
            side_par["rr"][si] = 0.0

    mH, cH, IH = hull.body()
    hull_I = spatial_inertia_np(mH, cH, IH)
    nl = len(link["type"])
    nw = len(wheel["radius"])
    total_mass = mH + sum(link["mass"])
    if segmented:
        total_mass += sum(a.track.shoes * a.track.shoe_mass for a in sides)
    weight = total_mass * g
    if segmented:
        n_rw = sum(len(a.roadwheels) for a in sides)
        seg_par = [seg.defaults(a, weight, len(sides), n_rw) for a in sides]
    soil_k = soil_stiffness(scenario, sides, weight)

    # Joint inertias (at q = 0) set the stops, the settling damping and the step limit.
    J_joint = np.array([joint_inertia(link, j) for j in range(nl)])
    n_loaded = max(1, sum(1 for k in range(nw) if wheel["active"][k] and wheel["role"][k] == L.ROLE_ROADWHEEL))
    dt_max, stiffest = np.inf, ""
    kappa_wheel = {}
    for si in range(len(sides)):
        kappa_wheel[si] = side_par["kappa"][si] * nplane[si]
    stop_k = np.zeros(nl)
    stop_c = np.zeros(nl)
    for j in range(nl):
        k = [kk for kk in range(nw) if wheel["link"][kk] == j][0]
        r = wheel["radius"][k]
        si = wheel["side"][k]
        f_design = 2.0 * weight / n_loaded
        if segmented:
            k_contact = 2.0 * seg_par[si]["kw"]     # on two shoes
        elif soil_k is not None:
            k_contact = soil_k.k_wheel[si]
        else:
            kap = kappa_wheel[si]
            delta = (f_design / (4 / 3 * kap * math.sqrt(2 * r))) ** (2 / 3)
            k_contact = 1.5 * f_design / delta
        lever_sq = lever2(link, j)
        m_eff = J_joint[j] / lever_sq
        omega = math.sqrt((k_contact + link["k"][j] / lever_sq) / m_eff)
        if STABLE_OMEGA_DT / omega < dt_max:
            dt_max = STABLE_OMEGA_DT / omega
            stiffest = (f"the {wheel['name'][k]} contact (about {k_contact:.3g} N/m at twice its "
                        f"static load) on its {m_eff:.3g} kg effective unsprung mass")
            if soil_k is not None and not segmented:
                stiffest = (f"the {wheel['name'][k]} on the soil (about {k_contact:.3g} N/m) with its "
                            f"{m_eff:.3g} kg effective unsprung mass: {soil_k.what[si]}")
        # Stops as stiff as the contact allows, critically damped.
        stop_k[j] = 0.5 * J_joint[j] * omega ** 2
        stop_c[j] = 2.0 * math.sqrt(stop_k[j] * J_joint[j]) * 0.5
    rigid = [k for k in range(nw) if wheel["active"][k] and wheel["role"][k] == L.ROLE_ROADWHEEL and wheel["link"][k] < 0]
    if segmented:
        for si, a in enumerate(sides):
            dt_c, what = seg.stable_step(seg_par[si], a, STABLE_OMEGA_DT, planar, side_par["mu"][si])
            if dt_c < dt_max:
                dt_max, stiffest = dt_c, f"the {SIDES[si]} track's {what}"
            if soil_k is not None:
                # A shoe on the soil's unload-reload line, between its bushings and a wheel.
                par = seg_par[si]
                w2 = (4 * par["kb"][2] + par["kw"] + soil_k.k_shoe[si]) / par["mass"]
                if STABLE_OMEGA_DT / math.sqrt(w2) < dt_max:
                    dt_max = STABLE_OMEGA_DT / math.sqrt(w2)
                    stiffest = (f"the {SIDES[si]} track's shoe on the soil ({soil_k.k_shoe[si]:.3g} N/m) "
                                f"between its bushings and a wheel")
        rigid = []
    if rigid:
        # Wheels fixed to the hull: their contacts act in parallel on the whole vehicle.
        k = rigid[0]
        r = wheel["radius"][k]
        f_design = 2.0 * weight / n_loaded
        delta = (f_design / (4 / 3 * kappa_wheel[wheel["side"][k]] * math.sqrt(2 * r))) ** (2 / 3)
        k_contact = 1.5 * f_design / delta
        omega = math.sqrt(len(rigid) * k_contact / total_mass)
        if STABLE_OMEGA_DT / omega < dt_max:
            dt_max = STABLE_OMEGA_DT / omega
            stiffest = (f"the ground contacts of the {len(rigid)} road wheels fixed to the hull (about "
                        f"{k_contact:.3g} N/m each at twice the static load) on the {total_mass:.3g} kg vehicle")
    if scenario.step > dt_max * 1.0000001:
        raise SpecError("step", scenario.step,
                        f"at most {dt_max:.3g} s for this vehicle and track model: the stiffest element "
                        f"is {stiffest}; lower step, or soften "
                        + ("the soil (terrain.soil.repetitive.A_u)" if soil_k is not None and not segmented else
                           f"tracks.<side>.track.{'segmented' if segmented else 'massless.stiffness'}"))

    max_wheels = max(side_count)
    max_patches = 2 * max_wheels - 1
    off_q = 7
    off_V = off_q + nl
    off_qd = off_V + 6
    off_drive = off_qd + nl
    off_ctrl = off_drive + 4
    off_time = off_ctrl + 1
    anchor_offset = off_time + 1
    off_shoe = anchor_offset + 2 * 8 * max_patches * 2
    nshoe = sum(a.track.shoes for a in sides) if segmented else 0
    npts = [len(seg.ground_points(a.track, planar)) for a in sides] if segmented else [0]
    off_ganchor = off_shoe + L.SHOE_NSTATE * nshoe
    state_size = off_ganchor + 2 * max(npts) * nshoe
    off_soil_j = state_size

    r_min = min(r for r, act in zip(wheel["radius"], wheel["active"]) if act)
    # Half a shoe pitch: a shoe bridges shorter detail, and two samples a shoe keep a bump of a
    # shoe's length from flickering in and out between samples; the overlap is exact on the
    # sampled polyline whatever the spacing.
    spacing = min(min(a.track.massless.sample_spacing or a.track.pitch / 2.0 for a in sides), r_min / 2.0)
    span = max((wheel["c0"][side_start[s]][0] + wheel["radius"][side_start[s]])
               - (wheel["c0"][side_start[s] + side_count[s] - 1][0]
                  - wheel["radius"][side_start[s] + side_count[s] - 1]) for s in range(len(sides)))
    max_samples = int((span + 1.0) / spacing) + 8
    if segmented:
        max_samples = max(max_samples, max(a.track.shoes for a in sides) * max(npts))
    outline = [[(wheel["c0"][k][0], wheel["c0"][k][2], wheel["radius"][k])
                for k in range(side_start[si], side_start[si] + side_count[si])] for si in range(len(sides))]
    soil = build_soil(scenario, sides, outline, planar, spacing)
    soil_nodes = node_count(soil, spacing) if soil is not None and not segmented else 0
    if soil is not None:
        # Shear displacements: 2 per node of each track plane (massless), 2 per shoe (segmented).
        state_size += 2 * (nshoe if segmented else 2 * 8 * soil_nodes)    # 8: LAYOUT_MAXPLANES

    dof_mask = np.array([0, 1, 0, 1, 0, 1] if planar else [1] * 6, np.int64)
    settle_mask = np.array([0, 1, 0, 0, 0, 1] if planar else [1, 1, 0, 0, 0, 1], np.int64)
    if segmented:
        # The shoes' friction stays on while settling, so the hull can be free in every
        # direction: held in x, it would end with a force on it that springs it back and
        # forth on the chain once released.
        settle_mask = dof_mask.copy()
    settle_damping = np.concatenate([np.diag(hull_I[:3, :3]), [mH] * 3]) / SETTLE_TIME_CONSTANT

    link_arr = np.zeros((nl, L.LINK_NCOL))
    tables = []
    for j in range(nl):
        row = link_arr[j]
        row[L.LINK_TYPE] = link["type"][j]
        row[L.LINK_PIVOT:L.LINK_PIVOT + 3] = link["pivot"][j]
        row[L.LINK_AXIS:L.LINK_AXIS + 3] = link["axis"][j]
        row[L.LINK_S:L.LINK_S + 6] = link["S"][j]
        row[L.LINK_MASS] = link["mass"][j]
        row[L.LINK_COM0:L.LINK_COM0 + 3] = link["com0"][j]
        row[L.LINK_WHEEL0:L.LINK_WHEEL0 + 3] = link["wheel0"][j]
        row[L.LINK_SIGN] = link["sign"][j]
        row[L.LINK_K] = link["k"][j]
        row[L.LINK_C] = link["c"][j]
        row[L.LINK_PRELOAD] = link["preload"][j]
        row[L.LINK_LO] = link["lo"][j]
        row[L.LINK_HI] = link["hi"][j]
        row[L.LINK_STOP_K] = stop_k[j]
        row[L.LINK_STOP_C] = stop_c[j]
        row[L.LINK_SETTLE] = J_joint[j] / SETTLE_TIME_CONSTANT
        row[L.LINK_KIND] = link["kind"][j]
        row[L.LINK_TABLE] = -1
        if link["table"][j] is not None:
            row[L.LINK_TABLE] = len(tables)
            row[L.LINK_TABLE_N] = len(link["table"][j])
            # Set-point forces in joint units, like the preload.
            tables.extend((tt, f * link["lever"][j]) for tt, f in link["table"][j])
    wheel_arr = np.zeros((nw, L.WHEEL_NCOL))
    for k in range(nw):
        row = wheel_arr[k]
        row[L.WHEEL_SIDE] = wheel["side"][k]
        row[L.WHEEL_ROLE] = wheel["role"][k]
        row[L.WHEEL_LINK] = wheel["link"][k]
        row[L.WHEEL_RADIUS] = wheel["radius"][k]
        row[L.WHEEL_C0:L.WHEEL_C0 + 3] = wheel["c0"][k]
        row[L.WHEEL_ACTIVE] = wheel["active"][k]
    if getattr(track, "FACTITIOUS", False):       # the massless track (not wheeled, not segmented)
        for si, a in enumerate(sides):
            pulls = pretension_pulls(a)
            for k in range(nw):
                short = wheel["name"][k].split(".", 1)[1]
                if wheel["side"][k] == si and short in pulls:
                    wheel_arr[k, L.WHEEL_PULL:L.WHEEL_PULL + 2] = pulls[short]
    side_arr = np.zeros((2, L.SIDE_NCOL))
    for si in range(2):
        row = side_arr[si]
        row[L.SIDE_Y] = side_par["y"][si]
        row[L.SIDE_NPLANE] = nplane[si]
        row[L.SIDE_KAPPA] = side_par["kappa"][si]
        row[L.SIDE_HC] = side_par["hc"][si]
        row[L.SIDE_MU] = side_par["mu"][si]
        row[L.SIDE_S0] = side_par["s0"][si] or 1.0
        row[L.SIDE_TAU] = side_par["tau"][si]
        row[L.SIDE_RR] = side_par["rr"][si]
        row[L.SIDE_REFF] = side_par["r_eff"][si] or 1.0
        row[L.SIDE_J] = side_par["J"][si] or 1.0
        row[L.SIDE_START] = side_start[si]
        row[L.SIDE_COUNT] = side_count[si]
        if soil is not None and si < len(sides):
            row[L.SIDE_SOIL_U0] = soil.u0[si]
            row[L.SIDE_WIDTH] = soil.width[si]
    layout = np.zeros(L.LAYOUT_NCOL, np.int64)
    layout[L.LAYOUT_NLINK] = nl
    layout[L.LAYOUT_NWHEEL] = nw
    layout[L.LAYOUT_Q] = off_q
    layout[L.LAYOUT_V] = off_V
    layout[L.LAYOUT_QD] = off_qd
    layout[L.LAYOUT_DRIVE] = off_drive
    layout[L.LAYOUT_CTRL] = off_ctrl
    layout[L.LAYOUT_TIME] = off_time
    layout[L.LAYOUT_ANCHOR] = anchor_offset
    layout[L.LAYOUT_SIZE] = state_size
    layout[L.LAYOUT_FACTITIOUS] = int(track.FACTITIOUS)
    layout[L.LAYOUT_MAXPLANES] = 8
    layout[L.LAYOUT_MAXPATCHES] = max_patches
    layout[L.LAYOUT_NSHOE] = nshoe
    layout[L.LAYOUT_SHOE] = off_shoe
    layout[L.LAYOUT_GANCHOR] = off_ganchor
    layout[L.LAYOUT_PLANAR] = int(planar)
    layout[L.LAYOUT_SOIL] = int(soil is not None)
    layout[L.LAYOUT_SOIL_J] = off_soil_j
    layout[L.LAYOUT_SOIL_NODES] = soil_nodes
    layout[L.LAYOUT_SOIL_MOVING] = int(soil is not None and soil.moving)
    chain = no_chain()
    shoes = chain_names = idler_lift = None
    if segmented:
        shoes, chain_names, idler_lift = [], [], []
        first = 0
        for si, a in enumerate(sides):
            t = a.track
            w0, wn = wheel_range[si]
            sprocket_row = [k for k in range(w0, w0 + wn) if wheel["role"][k] == L.ROLE_SPROCKET][0]
            design = seg.design_shoes(a, side_par["y"][si])
            chain[si] = seg.chain_row(a, seg_par[si], design, first, sprocket_row, w0, wn, planar,
                                      1.0 / SETTLE_TIME_CONSTANT, side_par["mu"][si])
            shoes.append(design[:4])
            idler_lift.append((wheel["link"][[k for k in range(w0, w0 + wn) if wheel["role"][k] == L.ROLE_IDLER][0]],
                               design[6]))
            chain_names.append((SIDES[si], t.shoes, [name for name, _ in seg.free_spans(a)]))
            first += t.shoes
    from ..chassis.drawbar import drawbar_row
    drawbar, drawbar_table = drawbar_row(scenario.drawbar, np.asarray(cH, float), len(tables),
                                            float(total_mass))
    tables.extend(drawbar_table)
    model = Model(hull_mass=float(mH), hull_com=np.asarray(cH, float), hull_I=hull_I,
                  gravity=np.array([0.0, 0.0, -g]),
                  dof=np.array([dof_mask, settle_mask, settle_damping], float),
                  link=link_arr, link_inertia0=np.array(link["I0"], float).reshape(nl, 3, 3),
                  wheel=wheel_arr, side=side_arr, plane_offset=offsets, layout=layout,
                  sample_spacing=float(spacing), chain=chain,
                  tables=np.array(tables, float).reshape(-1, 2) if tables else np.zeros((1, 2)),
                  drawbar=drawbar,
                  **({} if soil is None else dict(soil=soil.params, soil_grid=soil.grid, soil_follow=soil.follow)))
    inputs = driver_inputs(scenario)
    x = np.zeros(state_size)
    x[3] = 1.0
    bodies = {"chassis": {"kind": "hull", "box": _hull_box(wheel)}}
    for k in range(nw):
        bodies[wheel["name"][k]] = {"kind": "wheel", "radius": wheel["radius"][k],
                                   "side": SIDES[wheel["side"][k]], "width": wheel["width"][k]}
    link_names = list(zip(link["name"], link["coord_unit"], link["accel"]))
    soil_names = None
    if soil is not None:
        soil_names = ([f"{side}.shoe{k + 1}" for side, n, _ in chain_names for k in range(n)] if segmented
                      else [wheel["name"][k] for k in range(nw) if wheel["role"][k] == L.ROLE_ROADWHEEL])
    workspace = make_workspace(nl, nw, max_samples, nshoe, soil_nodes=soil_nodes,
                               **({} if soil is None else dict(soil_window=soil.window, soil_cells=soil.cells)))
    return Built(model=model, inputs=inputs, terrain=terrain, workspace=workspace,
                 state=x, wheel_names=list(wheel["name"]), link_names=link_names,
                 link_of_body=list(wheel["link"]), body_geometry=bodies, dt_max=float(dt_max),
                 shoes=shoes, chain_names=chain_names, idler_lift=idler_lift, soil_names=soil_names, ground_depth=(max(seg.ground_depth(a) for a in sides) if segmented else 0.0))


def _hull_box(wheel):
    xs = [c[0] for c in wheel["c0"]]
    ys = [c[1] for c in wheel["c0"]]
    zs = [c[2] for c in wheel["c0"]]
    return [min(xs), max(xs), min(ys), max(ys), max(zs), max(zs) + 0.6 * (max(xs) - min(xs)) / 4]


def pretension_pulls(a) -> dict:
    """{wheel name: (x, z)} pull of the track's static pre-tension T (track.massless.pretension)
    on each wheel of the design belt, T (d_i - d_{i-1}) (spec/derived.py loop_geometry): a
    self-equilibrated set on the running gear that lifts the end road wheels at the ramps and
    pulls the sprocket and idler in. Support rollers, lumped in the hull here, pass theirs to the
    sprocket and the idler by the lever rule (the same force and moment on the hull)."""
    T = a.track.massless.pretension
    if not T:
        return {}
    g = belt_geometry(a)
    names, dirs = g["names"], g["directions"]
    out = {n: [T * (dirs[i][0] - dirs[i - 1][0]), T * (dirs[i][1] - dirs[i - 1][1])]
           for i, n in enumerate(names)}
    xs, xi = a.sprocket.position[0], a.idler.position[0]
    circles = dict(zip(names, g["loop"]))
    for n in [n for n in out if n.startswith("roller")]:
        fx, fz = out.pop(n)
        w = (circles[n].x - xs) / (xi - xs)
        out["sprocket"][0] += fx
        out["sprocket"][1] += (1.0 - w) * fz
        out["idler"][1] += w * fz
    return {n: tuple(v) for n, v in out.items()}
