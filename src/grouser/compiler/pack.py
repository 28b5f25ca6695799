"""Compiler stage 6, packing: the running gear's lists into the Model's arrays (model/layout.py),
the state vector's layout into Model.layout, the run's sanity limits into Model.limit, and the
Model itself."""
from __future__ import annotations

import math

import numpy as np

from ..model import layout as L
from ..model import massless as ML
from ..model.arrays import Model
from .gear import MAX_PLANES

# s: mass-proportional damping while settling, near critical for heave.
SETTLE_TIME_CONSTANT = 0.05

# The run's sanity limits (limit_row): a run past one has run away, whatever the step.
SPEED_CAP = 100.0        # m/s: 360 km/h, the fastest a scenario may ask for (spec/driver.py MAX_SPEED)
SPEED_FLOOR = 20.0       # m/s: a driven limit's least, 72 km/h, above any tracked vehicle's top speed
TORQUE_MARGIN = 10.0     # the torque limit over the most the ground can react (limit_row)
SHOE_SPIN = 1e3          # rad/s: a shoe's spin (it turns at v / r round a wheel, ~30 rad/s)
LINK_RATE = 1e3          # rad/s or m/s: a suspension arm's rate (~10 rad/s over a bump at speed)
ENERGY_SLACK = 2.0       # J/kg: (2 m/s)^2 / 2, the settling drop and the tensioner's stored work


def link_rows(gear, limit):
    """(nlink, LINK_NCOL) rows and the (time, value) rows of the hydraulic adjusters' set-points."""
    link = gear.link
    rows = np.zeros((gear.nlink, L.LINK_NCOL))
    tables = []
    for j, row in enumerate(rows):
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
        row[L.LINK_STOP_K] = limit.stop_k[j]
        row[L.LINK_STOP_C] = limit.stop_c[j]
        row[L.LINK_SETTLE] = limit.joint_inertia[j] / SETTLE_TIME_CONSTANT
        row[L.LINK_KIND] = link["kind"][j]
        row[L.LINK_TABLE] = -1
        if link["table"][j] is not None:
            row[L.LINK_TABLE] = len(tables)
            row[L.LINK_TABLE_N] = len(link["table"][j])
            # Set-point forces in joint units, like the preload.
            tables.extend((tt, f * link["lever"][j]) for tt, f in link["table"][j])
    return rows, (np.array(tables, float).reshape(-1, 2) if tables else np.zeros((1, 2)))


def wheel_rows(gear):
    w = gear.wheel
    rows = np.zeros((gear.nwheel, L.WHEEL_NCOL))
    for k, row in enumerate(rows):
        row[L.WHEEL_SIDE] = w["side"][k]
        row[L.WHEEL_ROLE] = w["role"][k]
        row[L.WHEEL_LINK] = w["link"][k]
        row[L.WHEEL_RADIUS] = w["radius"][k]
        row[L.WHEEL_C0:L.WHEEL_C0 + 3] = w["c0"][k]
        row[L.WHEEL_ACTIVE] = w["active"][k]
    return rows


def side_rows(gear):
    par = gear.side_par
    rows = np.zeros((2, L.SIDE_NCOL))
    for si, row in enumerate(rows):
        row[L.SIDE_Y] = par["y"][si]
        row[L.SIDE_NPLANE] = gear.nplane[si]
        row[L.SIDE_KAPPA] = par["kappa"][si]
        row[L.SIDE_HC] = par["hc"][si]
        row[L.SIDE_MU] = par["mu"][si]
        row[L.SIDE_S0] = par["s0"][si] or 1.0
        row[L.SIDE_TAU] = par["tau"][si]
        row[L.SIDE_RR] = par["rr"][si]
        row[L.SIDE_REFF] = par["r_eff"][si] or 1.0
        row[L.SIDE_J] = par["J"][si] or 1.0
        row[L.SIDE_START] = gear.side_start[si]
        row[L.SIDE_COUNT] = gear.side_count[si]
    return rows


def massless_rows(gear, track, st, soil, bundle):
    """The massless track's own arrays (model/massless.py): its sizes, each wheel's static pull
    of the pre-tension (the track model's bundle), each side's run on soft soil."""
    sizes = np.zeros(ML.MASSLESS_NCOL, np.int64)
    sizes[ML.MASSLESS_FACTITIOUS] = int(track.FACTITIOUS)
    sizes[ML.MASSLESS_MAXPLANES] = MAX_PLANES
    sizes[ML.MASSLESS_MAXPATCHES] = st.max_patches
    wheel = np.zeros((gear.nwheel, ML.MWHEEL_NCOL))
    for k, pull in bundle.get("wheel_pull", {}).items():
        wheel[k, ML.MWHEEL_PULL:ML.MWHEEL_PULL + 2] = pull
    side = np.zeros((2, ML.MSIDE_NCOL))
    if soil is not None:
        for si in range(min(2, len(gear.sides))):
            side[si, ML.MSIDE_SOIL_U0] = soil.u0[si]
            side[si, ML.MSIDE_WIDTH] = soil.width[si]
    return dict(massless=sizes, massless_wheel=wheel, massless_side=side)


def layout_row(gear, st, soil):
    lay = np.zeros(L.LAYOUT_NCOL, np.int64)
    lay[L.LAYOUT_NLINK] = gear.nlink
    lay[L.LAYOUT_NWHEEL] = gear.nwheel
    lay[L.LAYOUT_Q] = st.q
    lay[L.LAYOUT_V] = st.V
    lay[L.LAYOUT_QD] = st.qd
    lay[L.LAYOUT_DRIVE] = st.drive
    lay[L.LAYOUT_CTRL] = st.ctrl
    lay[L.LAYOUT_TIME] = st.time
    lay[L.LAYOUT_ANCHOR] = st.anchor
    lay[L.LAYOUT_SIZE] = st.size
    lay[L.LAYOUT_NSHOE] = st.nshoe
    lay[L.LAYOUT_SHOE] = st.shoe
    lay[L.LAYOUT_GANCHOR] = st.ganchor
    lay[L.LAYOUT_PLANAR] = int(gear.planar)
    lay[L.LAYOUT_SOIL] = int(soil is not None)
    lay[L.LAYOUT_SOIL_J] = st.soil_j
    lay[L.LAYOUT_SOIL_NODES] = st.soil_nodes
    lay[L.LAYOUT_SOIL_MOVING] = int(soil is not None and soil.moving)
    return lay


def dof_rows(gear, track):
    """Free hull DOFs in a run and while settling, and the settling damping."""
    planar = gear.planar
    run = np.array([0, 1, 0, 1, 0, 1] if planar else [1] * 6, np.int64)
    settle = track.settle_mask(run, planar)
    damping = np.concatenate([np.diag(gear.hull_I[:3, :3]), [gear.hull_mass] * 3]) / SETTLE_TIME_CONSTANT
    return np.array([run, settle, damping], float)


def drive_speed(scenario, r_eff) -> float:
    """The fastest drive speed, m/s, the scenario's driver or drawbar tow asks for: a sprocket
    speed times its track speed radius, a speed target (a speed driver's or a path follower's),
    the tow's speed; 0 for a torque driver or none."""
    from ..spec.driver import profile_points

    d = scenario.driver
    v = 0.0
    if d.type == "sprocket_speed":
        v = max(abs(p[1]) for side in (d.left, d.right) for p in profile_points(side, d.ramp)) * max(r_eff)
    elif d.type in ("speed", "path"):
        v = max(abs(p[1]) for p in profile_points(d.target if d.type == "speed" else d.speed, d.ramp))
    db = scenario.drawbar
    if db is not None and db.speed is not None:
        v = max(v, abs(db.speed))
    return float(v)


def limit_row(gear, scenario) -> np.ndarray:
    """Model.limit: what the vehicle cannot do, so a run past it has run away (sim/step.py
    _diverged). A vehicle driven by speed goes no faster than DRIVE_MARGIN (model/layout.py) times what its driver
    asks (nor its track), at least SPEED_FLOOR, at least twice its start (initial speed, or the
    fall from its drop height), at most SPEED_CAP; driven by torque or not at all, SPEED_CAP.
    The hull spins no faster than SPEED_CAP at its tracks (over half the gauge). An applied
    sprocket torque stays under TORQUE_MARGIN times the most the ground can react: the whole
    weight at a friction coefficient of 1 (or the terrain's, if higher) at the track's speed
    radius. A shoe moves at most at the hull's speed plus its track's (the top run), doubled.
    With nothing driving the vehicle, its energy cannot grow: the energy check's reference
    (LIMIT_POS0, LIMIT_E0) is the phase's start, set by sim/run.py prepare."""
    par = gear.side_par
    r_eff = [r or 1.0 for r in par["r_eff"]]
    g = scenario.gravity
    ini = scenario.initial
    v_start = max(abs(ini.speed), 0.0 if ini.settle else math.sqrt(2.0 * g * ini.drop_height))
    cmd = drive_speed(scenario, r_eff)
    by_speed = scenario.driver.type in ("sprocket_speed", "speed", "path")
    driven = min(SPEED_CAP, max(L.DRIVE_MARGIN * cmd, SPEED_FLOOR, 2.0 * v_start)) if by_speed else SPEED_CAP
    # A tow may pull the hull faster than its own drive.
    hull = driven if scenario.drawbar is None else SPEED_CAP
    half_gauge = max(max(abs(y) for y in par["y"]), 0.1)
    mu = max([1.0] + [float(m) for m in par["mu"] if m])
    row = np.zeros(L.LIMIT_NCOL)
    row[L.LIMIT_HULL_SPEED] = hull
    row[L.LIMIT_SPIN] = SPEED_CAP / half_gauge
    row[L.LIMIT_TRACK_SPEED] = driven
    row[L.LIMIT_TORQUE] = TORQUE_MARGIN * mu * gear.total_mass * g * max(r_eff)
    row[L.LIMIT_SHOE_SPEED] = 2.0 * (hull + driven)
    row[L.LIMIT_SHOE_SPIN] = SHOE_SPIN
    row[L.LIMIT_LINK_RATE] = LINK_RATE
    row[L.LIMIT_UNDRIVEN] = float(scenario.drawbar is None)
    row[L.LIMIT_MASS_RATIO] = gear.total_mass / gear.hull_mass
    row[L.LIMIT_SLACK] = ENERGY_SLACK
    row[L.LIMIT_E0] = 0.5 * ini.speed ** 2
    row[L.LIMIT_CMD] = cmd
    row[L.LIMIT_CAP] = SPEED_CAP
    return row


def pack(gear, track, limit, st, soil, spacing, bundle, scenario) -> Model:
    """Stage 7: the Model. ``bundle`` holds the track model's own arrays (track/<model>/)."""
    from ..chassis.drawbar import drawbar_row

    link, tables = link_rows(gear, limit)
    # The drawbar load's row, its table after the links' (chassis/drawbar.py).
    drawbar, drawbar_table = drawbar_row(scenario.drawbar, np.asarray(gear.hull_com, float), len(tables),
                                         float(gear.total_mass))
    if drawbar_table:
        tables = np.vstack([tables, np.array(drawbar_table, float).reshape(-1, 2)])
    layout = layout_row(gear, st, soil)
    layout[L.LAYOUT_IMPLICIT] = int(scenario.integrator == "implicit")
    wheel = wheel_rows(gear)
    return Model(hull_mass=float(gear.hull_mass), hull_com=np.asarray(gear.hull_com, float), hull_I=gear.hull_I,
                 gravity=np.array([0.0, 0.0, -scenario.gravity]), dof=dof_rows(gear, track), link=link,
                 link_inertia0=np.array(gear.link["I0"], float).reshape(gear.nlink, 3, 3),
                 wheel=wheel, side=side_rows(gear), plane_offset=gear.offsets,
                 layout=layout, sample_spacing=float(spacing),
                 chain=bundle["chain"], tables=tables, drawbar=drawbar, limit=limit_row(gear, scenario),
                 **({} if soil is None else dict(soil=soil.params, soil_grid=soil.grid, soil_follow=soil.follow)),
                 **bundle.get("band", {}), **massless_rows(gear, track, st, soil, bundle))
