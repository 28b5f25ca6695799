"""Seed 003, the farming vehicle paper ("Multibody simulation of a small size farming tracked
vehicle"): the ~1.5 t rubber-tracked vehicle (library farm40) driven by a sprocket speed law on
level ground and onto a 20 deg slope, with its slip i = 1 - v/v_t (eqs. 9-10, section 3.1, Fig. 7),
and the counter-rotation (pivot) turn with the trajectories of the centre of mass, the midpoint of
the sprockets and the hull's geometric centre (section 3.2, Fig. 8). Massless track: the paper's
experiments are about slip and kinematics, not the chain."""
from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from .core import Value, experiment, within_abs
from .figures import carried_point, mean_in, timeseries

PAPER = 'the farming vehicle paper, "Multibody simulation of a small size farming tracked vehicle"'
SLOPE_X = (6.0, 18.0)       # m: library scenario farm40_slope, 20 deg from x = 6 m to 18 m
LENGTH = 1.423              # m: farm40, sprocket axle to idler axle


def _slip(res) -> np.ndarray:
    return 0.5 * (res["left.slip"] + res["right.slip"])


def _slip_eq9(res, a) -> np.ndarray:
    """The paper's slip, 1 - v / (omega (r_sprocket + s_track)) (eqs. 9-10): against the track's
    outer face on the sprocket, not its pitch line, which grouser's slip uses (so it reads
    1 - (r N p / 2 pi) / (r + s), 25 % for farm40, with nothing slipping). v is the speed along
    the ground (chassis.vel.ground), as grouser's slip takes it: the horizontal speed would add
    1 - cos(20 deg) = 6 points on the slope with nothing slipping."""
    omega = 0.5 * (res["left.sprocket.speed"] + res["right.sprocket.speed"])
    with np.errstate(divide="ignore", invalid="ignore"):
        out = 1.0 - res["chassis.vel.ground"] / (omega * (a.sprocket.radius + a.track.thickness))
    return np.where(np.abs(omega) > 0.1, out, 0.0)


@experiment("seed003_slip", "003", "Slip on level ground and on a 20 deg slope", PAPER,
            "section 3.1, Fig. 7: a sprocket speed law on level ground, and level ground then a 20 deg "
            "slope; slip i = 1 - v/v_t (eqs. 9-10)")
def slip_page(ctx):
    duration = ctx.pick(20.0, 10.0)
    flat = ctx.run("flat", ctx.scenario("farm40_slope", terrain={"type": "plane"}, duration=duration))
    slope = ctx.run("flat_then_slope", ctx.scenario("farm40_slope", duration=duration))
    pairs = [(k, r) for k, r in (("flat", flat), ("flat then 20 deg", slope)) if r is not None]
    ctx.figure("speed", timeseries(pairs, ["chassis.vel.ground", "left.track.speed"], "speed [m/s]",
                                   "longitudinal speed (Fig. 7a)"),
               "Fig. 7a: the vehicle's speed along the ground and the track speed ω N p / 2π.")
    ctx.figure("slip", timeseries(pairs, ["left.slip"], "slip [-]", "slip coefficient, left track (Fig. 7b)"),
               "Fig. 7b: slip i = 1 - v/v_t of the left track.")
    from ..spec.io import load_vehicle

    a = load_vehicle("farm40").tracks.left
    s_flat = s9_flat = on_slope = s9_slope = math.nan
    if flat is not None:
        s_flat, s9_flat = (mean_in(flat.time, v, 2.0) for v in (_slip(flat), _slip_eq9(flat, a)))
    if slope is not None:
        x0 = slope.poses["chassis"][:, 0]
        mask = (x0 > SLOPE_X[0] + 0.3) & (x0 + LENGTH < SLOPE_X[1] - 0.3)
        if mask.any():
            on_slope, s9_slope = (float(v[mask].mean()) for v in (_slip(slope), _slip_eq9(slope, a)))
    ctx.compare("mean slip on level ground, eq. 10 against eq. 9's v_t (both tracks, after the 1 s ramp)",
                "the slip has a value of 10 % on the horizontal terrain", "section 3.1, Fig. 7b",
                Value(s9_flat * 100, "%"), within_abs(s9_flat * 100, 10.0, 5.0, "points"), paper=Value(10.0, "%"),
                note=f"against the track's own speed omega N p / 2 pi: {s_flat * 100:.3g} %.")
    ctx.compare("mean slip with the whole vehicle on the 20 deg slope, eq. 10 against eq. 9's v_t",
                "due to the loss of traction force, the slip increases to 20 % when the terrain changes its slope",
                "section 3.1, Fig. 7b", Value(s9_slope * 100, "%"), within_abs(s9_slope * 100, 20.0, 5.0, "points"),
                paper=Value(20.0, "%"), note=f"against the track's own speed: {on_slope * 100:.3g} %.")
    rise = (on_slope - s_flat) * 100
    # Along the ground (issue 15) the massless track's slip rises by ~0.06 points on the slope
    # (it read 6 against the horizontal speed, all of it 1 - cos(20 deg)): a rise of a quarter
    # of the paper's is asked for, not any rise at all.
    ctx.compare("increase of slip from level ground to the slope", "the slip increases from 10 % to 20 %",
                "section 3.1", Value(rise, "points"), rule="agree if the slip rises by at least 2.5 points",
                verdict="agree" if rise >= 2.5 else "differs", paper=Value(10.0, "points"),
                note="slip along the ground; against the horizontal speed 1 - cos(20 deg) = 6 points more.")
    ctx.note("The paper's contact is ADAMS's standard contact with 'a low friction coefficient' (value not "
             "given) on rubber links; ours is the massless track's regularized Coulomb friction with "
             "farm40's friction coefficient, so the size of the slip is not expected to match. Eq. 9's "
             "v_t = omega (r_sprocket + s_track) is the speed of the track's outer face on the sprocket; "
             "the track itself runs at its pitch line, omega N p / 2 pi, which is what grouser's slip "
             "channel is measured against. With farm40's representative radius and thickness (the paper "
             "gives neither) eq. 9 reads 25 % with nothing slipping; on level ground, with no drawbar "
             "pull, the true slip is near zero.")
    ctx.quick_note("10 s instead of 20 s, so the vehicle is only just on the slope.")


def _extent(path: np.ndarray) -> float:
    """The larger side of the bounding box of an (nt, 3) path in the ground plane, m."""
    return float(max(np.ptp(path[:, 0]), np.ptp(path[:, 1])))


@experiment("seed003_pivot", "003", "Pivot turn: trajectories of three points", PAPER,
            "section 3.2, Fig. 8: equal and opposite sprocket speeds for a 360 deg turn; trajectories "
            "of the centre of mass, the sprockets' midpoint and the hull's geometric centre")
def pivot_page(ctx):
    from ..spec.derived import mass_properties
    from ..spec.io import load_vehicle

    data = ctx.scenario("m113_pivot", vehicle="farm40", duration=ctx.pick(16.0, 3.0),
                        description="farm40 pivot turn (seed 003 section 3.2): sprockets at -2 and +2 rad/s",
                        driver={"type": "sprocket_speed", "left": "-2 rad/s", "right": "2 rad/s", "ramp": "1 s"})
    res = ctx.run("pivot", data)
    if res is None:
        return
    veh = load_vehicle("farm40")
    box = res.bodies["chassis"]["box"]
    points = {"centre of mass": tuple(mass_properties(veh).cg),
              "sprockets' midpoint": (veh.tracks.left.sprocket.position[0], 0.0, veh.tracks.left.sprocket.position[1]),
              "hull's geometric centre": (0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3]), 0.5 * (box[4] + box[5]))}
    paths = {k: carried_point(res, p) for k, p in points.items()}
    fig = Figure(figsize=(6, 6), layout="constrained")
    ax = fig.subplots()
    for k, p in paths.items():
        ax.plot(p[:, 0] * 1e3, p[:, 1] * 1e3, label=k)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title("pivot turn: trajectories (Fig. 8)")
    ctx.figure("trajectories", fig, "Fig. 8: trajectories of the centre of mass, the sprockets' midpoint and the hull centre.")
    ctx.figure("yaw", timeseries(res, ["chassis.yaw"], "yaw [deg]", "heading during the turn", 180 / math.pi),
               "Heading: the turn's progress.")
    turned = float(np.degrees(np.ptp(np.unwrap(res["chassis.yaw"]))))
    ext = {k: _extent(p) for k, p in paths.items()}
    cm = ext["centre of mass"]
    ctx.compare("side of the box holding the centre of mass's trajectory",
                "the CM trajectory lies within a 100x100 mm area", "section 3.2, Fig. 8",
                Value(cm * 1e3, "mm"), rule="agree if at most 100 mm", verdict="agree" if cm <= 0.1 else "differs",
                paper=Value(100.0, "mm"), note=f"the hull turned {turned:.0f} deg in {res.time[-1]:.3g} s.")
    mid, centre = ext["sprockets' midpoint"], ext["hull's geometric centre"]
    others = min(mid, centre)
    ctx.compare("centre of mass's box / the smaller of the other two points' boxes",
                "the CM trajectory is much smaller than the other two; it acts as a pivot point", "section 3.2, Fig. 8",
                Value(cm / others if others else math.nan, "", ".3g"), rule="agree if below 0.5",
                verdict="agree" if cm < 0.5 * others else "differs",
                note=f"boxes: sprockets' midpoint {mid * 1e3:.0f} mm, hull centre {centre * 1e3:.0f} mm. farm40's hull "
                     "box centre lies close to its centre of mass (representative geometry).")
    ctx.compare("heading change of the turn", "a 360 deg turn", "section 3.2", Value(turned, "deg", ".0f"),
                rule="agree if at least 360 deg", verdict="agree" if turned >= 360 else "differs",
                paper=Value(360.0, "deg", ".0f"), note="farm40 at ±2 rad/s (the paper gives no speed).")
