"""Seed 002, Madsen, Heyn & Negrut 2010 (TR-2010-01): the drop test of a single track on flat and
bumpy rigid ground (section 8.2.3-8.2.4, Fig. 49) with the segmented chain of the 46-shoe crawler
of section 8.2 (library crawler46), and the M113 accelerating on dry sand (section 5.5, Figs.
24-31) — alone and in the Latin-hypercube study over the soil's parameters (section 5.4, library
study m113_sand_lhs, whose page is in seed002_lhs.py)."""
from __future__ import annotations

import math

import numpy as np

from .core import Value, experiment, within
from .figures import mean_in, settle_time, timeseries

PAPER = "Madsen, Heyn & Negrut 2010 (TR-2010-01)"
OMEGA = 1.0            # rad/s: the drive speed of the paper's track tests (section 5.3.1.2)
DROP = 0.05            # m of clearance under the wheels at t = 0
BUMPS = ((4.6, 1.0, 0.12), (6.4, 0.8, 0.08))      # (start, length, height) m of the cosine bumps
RUNTIME_H = {"CPU": 15.72, "GPU": 3.07}            # h for 5 s on the bumpy ground (section 8.2.4)


def bumpy_points() -> list[list[float]]:
    """(x, z) m of the bumpy profile: level, then the cosine BUMPS, then level."""
    x = np.round(np.arange(-5.0, 14.0 + 1e-9, 0.05), 4)
    z = np.zeros_like(x)
    for a, length, h in BUMPS:
        inside = (x >= a) & (x <= a + length)
        z[inside] += 0.5 * h * (1 - np.cos(2 * np.pi * (x[inside] - a) / length))
    return [[float(a), round(float(b), 5)] for a, b in zip(x, z)]


def drop(ctx, terrain: dict) -> dict:
    """Scenario data of the drop test: crawler46, segmented, planar (one track), dropped DROP m,
    the sprocket at a constant OMEGA from t = 0, 5 s."""
    return ctx.scenario(
        description="crawler46 drop test: segmented single track (planar) released above the ground, sprocket at "
                    "1 rad/s (seed 002, Madsen et al. 2010, section 8.2.3)",
        vehicle="crawler46", track_model="segmented", planar=True, terrain=terrain,
        driver={"type": "sprocket_speed", "left": f"{OMEGA} rad/s", "right": f"{OMEGA} rad/s"},
        initial={"settle": False, "drop_height": f"{DROP} m"},
        duration=ctx.pick(5.0, 1.5), step="auto", output_step="5 ms")


def bottom_shoes(res, n: int = 6) -> list[str]:
    """The ``n`` shoes of the initial bottom run nearest the idler (front): the ones that stay on
    the ground longest. Listed rear first, the order in which the rear sprocket picks them up."""
    names = sorted({c.rsplit(".pos.z", 1)[0] for c in res.channels if c.startswith("left.shoe") and c.endswith(".pos.z")})
    z0 = np.array([res[f"{s}.pos.z"][0] for s in names])
    bottom = [s for s, z in zip(names, z0) if z < z0.min() + 0.05]
    bottom.sort(key=lambda s: -res[f"{s}.pos.x"][0])
    return bottom[:n][::-1]


def _rise_times(res, shoes, z_flat: float, rise: float = 0.02) -> list[float]:
    out = []
    for s in shoes:
        above = np.flatnonzero((res[f"{s}.pos.z"] > z_flat + rise) & (res.time > 1.0))
        out.append(float(res.time[above[0]]) if above.size else math.nan)
    return out


def _drop_figures(ctx, res, shoes, what: str):
    ctx.figure("shoe_heights", timeseries(res, [f"{s}.pos.z" for s in shoes], "vertical position [m]",
                                          f"{what}: bottom-run shoes (Fig. 49)"),
               "Vertical position of six shoes of the initial bottom run (Fig. 49): the drop, the settling, "
               "constant height on the ground, then one after another up round the sprocket.")
    ctx.figure("bushing_forces", timeseries(res, [f"{s}.bushing.force" for s in shoes], "bushing force [N]",
                                            f"{what}: bushing forces of the same shoes"),
               "Bushing force magnitude of the same shoes (eq. 5.3 bushings).")
    ctx.figure("tensioner", timeseries(res, ["left.tensioner.travel"], "tensioner travel [m]",
                                       f"{what}: tensioner travel"),
               "The idler's travel: the tensioner extends to take up the slack as the track lands.")


@experiment("seed002_drop_flat", "002", "Drop test of one track on flat rigid ground", PAPER,
            "sections 8.2.3-8.2.4 and Fig. 49: a single track released above a rigid plane, "
            "settling, bottom-run shoes at constant height, pick-up by the sprocket (segmented chain)")
def drop_flat_page(ctx):
    res = ctx.run("crawler46_flat", drop(ctx, {"type": "plane"}))
    if res is None:
        ctx.note("The run failed: nothing to compare.")
        return
    shoes = bottom_shoes(res)
    _drop_figures(ctx, res, shoes, "flat ground")
    t = res.time
    z = np.array([res[f"{s}.pos.z"] for s in shoes])
    # Resting height: the front-most of the six (last picked up) once the drop has died out.
    z_flat = float(np.median(z[-1, (t >= min(1.0, 0.6 * t[-1])) & (t <= 2.5)]))
    rises = np.array(_rise_times(res, shoes, z_flat))
    first = float(rises[0])
    last_on_ground = first - 0.2 if math.isfinite(first) else t[-1]
    mean_z = z.mean(axis=0)
    settled = settle_time(t, mean_z, 0.002, t_end=last_on_ground if last_on_ground > 0.7 else None)
    ctx.compare("time for the bottom-run shoes to settle (their mean height within 2 mm of rest)",
                "some dynamic oscillations occur during the first 1.5 seconds as the track settles on the "
                "terrain and tension is induced", "section 8.2.4, Fig. 49", Value(settled, "s"),
                within(settled, 1.5, 0.5), paper=Value(1.5, "s"),
                note=f"Dropped from {DROP} m; the paper gives no height.")
    on_ground = (t > settled + 0.1) & (t < last_on_ground)
    spread = float(np.std(z[:, on_ground], axis=1).max() * 1e3) if on_ground.sum() > 5 else math.nan
    ctx.compare("variation of each bottom shoe's height while all six are on the ground (largest std)",
                "the track shoes have a constant vertical position corresponding to the flat plane when "
                "they are on the bottom of the track", "section 8.2.4, Fig. 49", Value(spread, "mm"),
                rule="agree if below 1 mm", verdict="agree" if spread < 1.0 else "differs")
    v = mean_in(t, res["chassis.vel.x"], min(1.5, t[-1]))
    x_sprocket0 = float(res.poses["chassis"][0, 0])
    predicted = np.array([(res[f"{s}.pos.x"][0] - x_sprocket0) / v if v > 0 else math.nan for s in shoes])
    name = shoes[0].split(".")[1]
    ctx.compare(f"time the first of the six ({name}) starts up round the sprocket (rises 2 cm)",
                "at about 3.5 seconds into the simulation, body 22 begins rising as it passes around the "
                "drive sprocket; shortly thereafter body 23 and then body 24", "section 8.2.4, Fig. 49",
                Value(first, "s"), rule="not comparable: the paper gives no sprocket speed or geometry",
                verdict="not comparable", paper=Value(3.5, "s"),
                note=f"At {OMEGA} rad/s (the speed of the paper's section 5.3 track tests) the hull moves at {v:.3g} m/s.")
    ok = np.isfinite(rises)
    worst = float(np.max(np.abs(rises[ok] / predicted[ok] - 1.0))) if ok.any() else math.nan
    ctx.compare("start-up times of the six against kinematics (largest relative difference)",
                "shoes are picked up one after another as the sprocket reaches them", "section 8.2.4, Fig. 49",
                Value(worst * 100, "%"), rule="agree if every shoe is within 15 % of its distance to the "
                "sprocket over the hull speed", verdict="agree" if worst < 0.15 else "differs",
                note=f"{name}: {first:.3g} s against {predicted[0]:.3g} s. The reference is kinematics, not a number of the paper.")
    gaps = np.diff(rises[ok])
    gap = float(np.mean(gaps)) if gaps.size else math.nan
    pitch_time = 0.25 / v if v > 0 else math.nan
    ctx.compare("interval between successive shoes starting up",
                "body 22, shortly thereafter body 23 and then body 24", "section 8.2.4, Fig. 49",
                Value(gap, "s"), within(gap, pitch_time, 0.15),
                paper=Value(pitch_time, "s"), note="The reference is the shoe pitch (0.25 m) over the hull speed.")
    force = np.array([res[f"{s}.bushing.force"] for s in shoes])
    mean_force = float(force[:, on_ground].mean()) if on_ground.any() else math.nan
    ctx.compare("mean bushing force of the bottom-run shoes on the ground",
                "the paper reports no bushing force for this test", "section 8.2.4", Value(mean_force / 1e3, "kN"),
                rule="not comparable", verdict="not comparable",
                note="crawler46's tension (~29 kN, representative) sets it.")
    ctx.quick_note("1.5 s instead of 5 s, so no shoe reaches the sprocket.")


@experiment("seed002_drop_bumpy", "002", "Drop test of one track on bumpy rigid ground", PAPER,
            "sections 8.2.3-8.2.4: the same single track released above a bumpy profile "
            "(Fig. 47), its run time beside the CPU and GPU times the paper reports")
def drop_bumpy_page(ctx):
    res = ctx.run("crawler46_bumpy", drop(ctx, {"type": "profile", "points": bumpy_points()}))
    if res is None:
        ctx.note("The run failed: nothing to compare.")
        return
    shoes = bottom_shoes(res)
    _drop_figures(ctx, res, shoes, "bumpy ground")
    ctx.figure("pitch", timeseries(res, ["chassis.pitch", "chassis.pos.z"], "pitch [rad] / height [m]",
                                   "bumpy ground: hull pitch and height"), "The carrier's pitch and height over the bumps.")
    run = ctx.page.runs[-1]
    per5 = run.run_wall_time * 5.0 / run.sim_time
    for name, hours in RUNTIME_H.items():
        ctx.compare(f"wall time of the 5 s bumpy-ground run ({name} in the paper; ours one CPU core)",
                    f"the {name} simulation took {hours} hours for 5 s (Chrono::Engine, sphere-set collision)",
                    "section 8.2.4", Value(per5, "s"), within(per5, hours * 3600, 0.5), paper=Value(hours * 3600, "s"),
                    note="Different contact models: up to 70,142 spheres per part there, analytic penalty "
                         "contacts on a profile here.")
    # Shoes laid on the highest bump's crest: the median height of each shoe while within 0.1 m of
    # the crest and low (on the bottom run, not in the idler's arc), above the resting height on flat.
    a, length, top = max(BUMPS, key=lambda b: b[2])
    crest = a + 0.5 * length
    t = res.time
    z_flat = float(np.median(res[f"{shoes[-1]}.pos.z"][(t >= min(1.0, 0.6 * t[-1])) & (t <= 2.5)]))
    heights = []
    for s in {c.rsplit(".pos.x", 1)[0] for c in res.channels if c.startswith("left.shoe") and c.endswith(".pos.x")}:
        x, z = res[f"{s}.pos.x"], res[f"{s}.pos.z"]
        at = (np.abs(x - crest) < 0.1) & (z < z_flat + top + 0.1) & (t > 0.5)
        if at.sum() >= 5:
            heights.append(float(np.median(z[at])) - z_flat)
    rise = max(heights) if heights else math.nan
    ctx.compare("height of the shoes laid on the highest bump's crest above those on the flat",
                "the track runs over the elevation changes of the bumpy profile (Figs. 47-48)", "section 8.2.3",
                Value(rise, "m", ".3f"), within(rise, top, 0.25), paper=Value(top, "m", ".3f"),
                note="The reference is the bump's height (ours; the paper gives no heights).")
    ctx.quick_note("1.5 s instead of 5 s, so the track does not reach the bumps.")


def sand_scenario(ctx) -> tuple[dict, bool]:
    """The M113 acceleration run on dry sand (library m113_sand, segmented, planar), or its rigid-
    ground stand-in (m113_flat) while the library has no m113_sand; and whether it is the sand."""
    from ..spec.io import library_names

    sand = "m113_sand" in library_names("scenarios")
    data = ctx.scenario("m113_sand" if sand else "m113_flat", track_model="segmented", planar=True,
                        step="0.25 ms", output_step="5 ms", duration=ctx.pick(5.0, 1.5))     # as the study
    return data, sand


STANDIN = ("The library has no m113_sand scenario yet (soft soil is still being coupled to the "
           "tracks), so this page runs the rigid-ground stand-in m113_flat (same vehicle, drive and "
           "length); its numbers are not the paper's experiment.")


@experiment("seed002_sand", "002", "M113 accelerating on dry sand", PAPER,
            "section 5.5, Figs. 24-25: the half-vehicle (segmented, planar) with its sprocket ramped "
            "to 270 deg/s in 1 s, 5 s on the nominal dry sand of Table 2")
def sand_page(ctx):
    data, sand = sand_scenario(ctx)
    res = ctx.run("m113_sand" if sand else "m113_rigid_standin", data)
    if not sand:
        ctx.note(STANDIN)
    if res is None:
        return
    t = res.time
    ctx.figure("velocity", timeseries(res, ["chassis.vel.x", "left.track.speed"], "speed [m/s]",
                                      "forward velocity (Fig. 24) and track speed"),
               "Forward chassis velocity and the track speed ω r (Fig. 24).")
    ctx.figure("slip", timeseries(res, ["left.slip"], "slip [-]", "slip of the left track"), "Slip 1 - v/v_t.")
    ctx.figure("bushing", timeseries(res, ["left.shoe20.bushing.force"], "bushing force [N]", "shoe 20 bushing force (Fig. 29)"),
               "Bushing force of shoe 20 (one sample of Fig. 29).")
    final = mean_in(t, res["chassis.vel.x"], t[-1] - min(1.0, t[-1] / 3))
    # A 0.25 s running mean takes out the ripple of the shoes passing the wheels.
    k = max(1, int(round(0.25 / (t[1] - t[0]))))
    smooth = np.convolve(res["chassis.vel.x"], np.ones(k) / k, mode="same")
    ss = settle_time(t[k:-k], smooth[k:-k], 0.03 * abs(final), ref=final) if len(t) > 3 * k else math.nan
    yet = None if sand else "not comparable yet"
    ctx.compare("time to reach steady forward velocity (0.25 s mean within 3 % of the last second's mean)",
                "the steady-state velocity is reached at approximately time = 3 seconds",
                "section 5.5.1, Fig. 24", Value(ss, "s"), None if yet else within(ss, 3.0, 0.25),
                paper=Value(3.0, "s"), verdict=yet, rule="agree if within ±25 % of the paper's number",
                note="" if sand else "Rigid stand-in.")
    slip = mean_in(t, res["left.slip"], t[-1] - min(1.0, t[-1] / 3))
    ctx.compare("steady forward velocity (mean over the last second)",
                "Fig. 24 plots it; the text gives no number", "section 5.5.1, Fig. 24", Value(final, "m/s"),
                rule="not comparable", verdict="not comparable",
                note=f"slip {slip * 100:.3g} % of the track speed.")
    run = ctx.page.runs[-1]
    per5 = run.run_wall_time * 5.0 / run.sim_time
    ctx.compare("wall time of one 5 s run", "the average run-time for the simulations varied between 7 and "
                "7.5 hours", "section 5.5", Value(per5, "s"), None if yet else within(per5, 7.25 * 3600, 0.5),
                paper=Value(7.25 * 3600, "s"), verdict=yet, rule="agree if within ±50 % of the paper's number",
                note="ADAMS/ATV with HHT at 1e-4 error there; one core and penalty contacts here.")
