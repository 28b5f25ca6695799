"""Seed 000, "Real-time simulation of a high speed multibody tracked vehicle" (Kim et al.): the ~50 t
vehicle (library hsv50) on a Profile-IV-like road at 15 km/h for 35 s — the ride channels of its
Figs. 9-18 with the segmented chain (the tension adjuster force is a chain force) — and the ladder
of reduced models (track model and suspension chosen per run) timed beside its Table 1.

Profile IV itself is published only as a plot (Fig. 7), so the road here is Profile-IV-like: a
symmetric (extruded) profile of gentle undulations with two patches of low rectangular bumps
placed where the front road wheel meets them about 15 s and 21 s after the start, the times the
paper names for its bumps (section 3.2).
"""
from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from .core import Value, below, experiment, within
from .figures import lag, rms, timeseries

PAPER = '"Real-time simulation of a high speed multibody tracked vehicle" (Kim et al.)'
SPEED = 15 / 3.6              # m/s
RAMP = 2.0                    # s from rest to 15 km/h
BUMP_X = (63.0, 88.0)         # m: the front wheel (x = 4.92 m at rest) meets them at ~15 s and ~21 s
BUMP_N, BUMP_PITCH, BUMP_LEN, BUMP_H = 6, 1.2, 0.4, 0.05
TABLE1 = {"off-line": 35649.113, "real-time": 27.328}    # s for 35 s at 0.5 ms (Table 1)
STEP_SEG = "auto"             # segmented: 0.9 of the build's limit (~0.35 ms for hsv50, its shoes pitching on the bushings)
STEP_PAPER = "0.5 ms"         # seed 000's real-time step, for the reduced (m1-m3) and massless rungs


def road_profile() -> np.ndarray:
    """(n, 2) points (x, z) m of the Profile-IV-like road: undulations of 3 cm at 14 m and 1.5 cm
    at 5.3 m faded in from x = 8 m to 15 m (the vehicle starts on level ground), and BUMP_N
    rectangular bumps BUMP_H high and BUMP_LEN long, BUMP_PITCH apart, from each of BUMP_X."""
    x = np.round(np.arange(-20.0, 170.0 + 1e-9, 0.1), 6)
    fade = np.clip((x - 8.0) / 7.0, 0.0, 1.0)
    z = fade * (0.03 * np.sin(2 * np.pi * x / 14.0) + 0.015 * np.sin(2 * np.pi * x / 5.3 + 1.0))
    for x0 in BUMP_X:
        for k in range(BUMP_N):
            a = x0 + k * BUMP_PITCH
            z += BUMP_H * ((x >= a) & (x <= a + BUMP_LEN))
    return np.column_stack([x, np.round(z, 5)])


def write_road(ctx) -> str:
    """Write the road as ``profile_iv_like.csv`` in the page folder; return the file name."""
    name = "profile_iv_like.csv"
    pts = road_profile()
    (ctx.dir / name).write_text("x,z\n" + "\n".join(f"{a:.2f},{b:.5f}" for a, b in pts) + "\n")
    ctx.attach(name, "the Profile-IV-like road (x, z) in m, extruded across the vehicle")
    return name


def ride(ctx, road: str, track_model: str, planar: bool, step: str, overrides: dict | None = None,
         duration: float | None = None) -> dict:
    """Scenario data of the 35 s ride of hsv50 on the road (from rest, 15 km/h after RAMP s)."""
    return ctx.scenario(
        description="hsv50 on the Profile-IV-like road at 15 km/h (seed 000, Kim et al., section 3)",
        vehicle="hsv50", track_model=track_model, planar=planar,
        terrain={"type": "profile", "file": road},
        driver={"type": "speed", "target": "15 km/h", "ramp": f"{RAMP} s"},
        duration=duration or ctx.pick(35.0, 2.0), step=step, output_step="10 ms",
        overrides=overrides)


def _bump_mask(res, wheel_x) -> np.ndarray:
    """True where any road wheel (hull-frame x in ``wheel_x``) is over a bump patch."""
    x0 = res.poses["chassis"][:, 0]
    mask = np.zeros(x0.shape, dtype=bool)
    for xw in wheel_x:
        for a in BUMP_X:
            mask |= (x0 + xw >= a - 0.3) & (x0 + xw <= a + BUMP_N * BUMP_PITCH + 0.3)
    return mask


def _largest(v):
    """The largest magnitude of ``v``."""
    return np.abs(v).max()


@experiment("seed000_ride", "000", "Ride on a Profile-IV-like road at 15 km/h, 35 s", PAPER,
            "section 3.2, Figs. 9-18 (pitch, vertical accelerations, tension adjuster force, road "
            "wheel positions) with the segmented chain, planar half-vehicle")
def ride_page(ctx):
    road = write_road(ctx)
    pts = road_profile()
    fig = Figure(figsize=(9, 2.8), layout="constrained")
    ax = fig.subplots()
    ax.plot(pts[:, 0], pts[:, 1] * 100, linewidth=0.8)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("height [cm]")
    ax.grid(True, alpha=0.3)
    ax.set_title("Profile-IV-like road (after seed 000 Fig. 7)")
    ctx.figure("road", fig, "The road: undulations and two patches of low rectangular bumps (Fig. 7 analogue).")

    res = ctx.run("segmented_planar", ride(ctx, road, "segmented", True, STEP_SEG))
    if res is None:
        ctx.note("The segmented run failed, so none of the figures of this page could be drawn.")
        return
    from ..spec.io import load_vehicle

    veh = load_vehicle("hsv50")
    wheel_x = [w.position[0] for w in veh.tracks.left.roadwheels]
    t = res.time
    marks = [m for m in (15.0, 21.0) if m <= t[-1]]
    for name, chans, ylabel, scale, fig_no in (
            ("pitch", ["chassis.pitch"], "pitch [deg]", 180 / math.pi, "Fig. 9 (simulation) / Fig. 10 (test)"),
            ("chassis_acc_z", ["chassis.acc.z"], "vertical acceleration [m/s²]", 1.0, "Figs. 11-12"),
            ("arm1_acc_z", ["left.arm1.acc.z"], "road wheel arm 1 vertical acceleration [m/s²]", 1.0, "Figs. 13-14"),
            ("tension_adjuster", ["left.tensioner.force"], "tension adjuster force [kN]", 1e-3, "Figs. 15-16"),
            ("roadwheels_123", [f"left.roadwheel{k}.pos.z" for k in (1, 2, 3)], "vertical position [m]", 1.0, "Fig. 17"),
            ("roadwheels_456", [f"left.roadwheel{k}.pos.z" for k in (4, 5, 6)], "vertical position [m]", 1.0, "Fig. 18")):
        ctx.figure(name, timeseries(res, chans, ylabel, f"{', '.join(chans)} ({fig_no})", scale, marks),
                   f"{fig_no}: {', '.join(chans)}; dotted lines at 15 s and 21 s, where the paper sees its bumps.")

    # Pre-tension: the top run's span tensions at rest against 10 % of the weight.
    spans = [c for c in res.channels if c.startswith("left.span.") and ("roller" in c)]
    static = float(np.mean([res[c][0] for c in spans]))
    weight = 50_000 * 9.81
    ctx.compare("track pre-tension at rest (top run, mean of its spans)",
                "10 percent of the tracked vehicle weight is usually used as pre-tension", "section 3.2, Figs. 15-16",
                Value(static / 1e3, "kN"), within(static, 0.1 * weight, 0.05), paper=Value(0.1 * weight / 1e3, "kN"),
                note="hsv50's tension adjuster preload (library/vehicles/hsv50.yaml) is set so the parked chain, "
                     "its bushings stretched and the idler arm swung out, settles at this 10 % (the closed form "
                     "of docs/tension.md gives 49.8 kN; a planar segmented run 49.1 kN).")
    f = res["left.tensioner.force"]
    start = t <= min(RAMP + 2.0, t[-1])
    drop = float(f[start].min() / f[0] - 1.0)
    ctx.compare("change of the tension adjuster force as the vehicle starts (min over the first 4 s vs rest)",
                "when the tracked vehicle initially moves, the track tension is significantly decreased",
                "section 3.2, Figs. 15-16", Value(drop * 100, "%", ".3g"),
                rule="agree if the force falls by more than 10 %", verdict="agree" if drop < -0.10 else "differs")

    # Fluctuations on the bumps: a measure of a channel on the bump patches over the same elsewhere.
    steady = t >= RAMP + 1.0
    bumps = _bump_mask(res, wheel_x)
    on = bumps & steady
    off = ~bumps & steady
    for chan, measure, quantity, claim, source, note in (
            ("chassis.acc.z", rms, "rms chassis vertical acceleration",
             "more fluctuations were observed approximately 15 and 21 s after the simulation began (the bumps)",
             "section 3.2, Figs. 9-12",
             "The road places the bumps at the paper's times, so only the size of the effect is ours."),
            ("left.arm1.acc.z", _largest, "largest road wheel arm 1 vertical acceleration",
             "when the tracked vehicle ran over the rough bumps, repeated short interval higher frequencies "
             "due to the high impulsive contact forces were observed", "section 3.2, Figs. 13-14", "")):
        values = res[chan]
        ratio = float(measure(values[on]) / measure(values[off])) if on.any() and off.any() else math.nan
        ctx.compare(f"{quantity} on the bump patches / elsewhere", claim, source, Value(ratio, "", ".3g"),
                    rule="agree if the ratio exceeds 1.5", verdict="agree" if ratio > 1.5 else "differs", note=note)

    # Road wheels pass the same spot one after another (Figs. 17-18).
    v = float(np.mean(res["chassis.vel.x"][steady])) if steady.any() else math.nan
    expected = (wheel_x[0] - wheel_x[-1]) / v if v > 0 else math.nan
    delay = (lag(t[steady], res["left.roadwheel1.pos.z"][steady], res["left.roadwheel6.pos.z"][steady], 3.0)
             if steady.sum() > 50 else math.nan)
    ctx.compare("delay from road wheel 1 to road wheel 6 (cross-correlation of their vertical positions)",
                "the vertical positions follow the Profile IV road input data well, consecutively passing the same spot",
                "section 3.2, Figs. 17-18", Value(delay, "s"), within(delay, expected, 0.10) if math.isfinite(delay) else None,
                paper=Value(expected, "s"), rule="agree if within ±10 % of the wheel spacing / speed",
                verdict=None if math.isfinite(delay) else "not comparable yet",
                note=f"The paper's number is the geometry's: {wheel_x[0] - wheel_x[-1]:.2f} m from wheel 1 to 6 at "
                     f"our mean speed {v:.3g} m/s.")
    run = ctx.page.runs[-1]
    ctx.compare("wall time of the 35 s run, segmented chain (stepping)",
                "the real-time model ran 35 s in 27.328 s (0.5 ms steps, Pentium IV 1.4 GHz)", "Table 1",
                Value(run.run_wall_time * 35.0 / run.sim_time, "s"), below(run.run_wall_time / run.sim_time, 1.0, "35 s (real time)"),
                paper=Value(TABLE1["real-time"], "s"),
                note="Ours is the full chain of shoes (the paper's off-line model has that, its real-time model "
                     "does not); scaled to 35 s when the run was shorter. Table 1's off-line model took 35,649 s.")
    ctx.note("The paper compares with a field test (Figs. 10, 12, 14, 16); grouser has no test data, so the "
             "comparisons are with what the paper says about its simulation.")
    ctx.quick_note("2 s instead of 35 s, so the vehicle never reaches the bumps.")


# The rungs of the ladder: (label, paper's model, track model, planar, step).
LADDER = (
    ("m1_planar", "model I: chassis, idler arm, one road wheel on its arm (no track; track_model: m1)", "m1", True, STEP_PAPER),
    ("m2_planar", "model II: chassis, idler and road wheels on slides (no track; track_model: m2)", "m2", True, STEP_PAPER),
    ("m3_planar", "model III: chassis, idler arm, road wheels on arms (no track; track_model: m3)", "m3", True, STEP_PAPER),
    ("partial_planar", "real-time model M4: model III, the tension adjuster and links on the sprocket's and idler's "
                       "wraps (track_model: partial)", "partial", True, STEP_PAPER),
    ("band_planar", "the track as one elastic belt with the tensioner (track_model: band; Madsen et al. 2010)",
     "band", True, STEP_PAPER),
    ("massless_planar", "RobSim's massless track: the track as forces, no tension", "massless", True, STEP_PAPER),
    ("segmented_planar", "off-line model: chassis + 76 links per track (planar)", "segmented", True, STEP_SEG),
    ("m3_3d", "3-D counterpart of model III", "m3", False, STEP_PAPER),
    ("massless_3d", "3-D counterpart of model IV (two track planes per track)", "massless", False, STEP_PAPER),
    ("segmented_3d", "3-D counterpart of the off-line model", "segmented", False, STEP_SEG),
)


@experiment("seed000_models", "000", "Reduced models: the fidelity ladder timed beside Table 1", PAPER,
            "sections 2-3.2 and Table 1: models I-III, the real-time model M4 and the off-line model, as grouser "
            "track models (m1, m2, m3, partial, segmented; band and massless beside), planar and 3-D, on the same road")
def models_page(ctx):
    road = write_road(ctx)
    results, rows = {}, []
    for label, paper_model, tm, planar, step in LADDER:
        res = ctx.run(label, ride(ctx, road, tm, planar, step))
        results[label] = res
        rows.append((label, paper_model, ctx.page.runs[-1]))
    runs = {label: run for label, _, run in rows}
    per35 = {k: r.run_wall_time * 35.0 / r.sim_time if r.sim_time > 0 else math.nan for k, r in runs.items()}

    fig = Figure(figsize=(9, 4.2), layout="constrained")
    ax = fig.subplots()
    labels = [k for k in per35 if math.isfinite(per35[k])]
    ax.barh(labels, [per35[k] for k in labels], color="C0")
    for name, val in TABLE1.items():
        ax.axvline(val, color="C3" if name == "off-line" else "C2", linestyle="--", label=f"Table 1 {name}: {val:g} s")
    ax.axvline(35.0, color="k", linestyle=":", label="real time (35 s)")
    ax.set_xscale("log")
    ax.set_xlabel("wall time for 35 s simulated [s] (stepping)")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3, axis="x")
    ctx.figure("wall_times", fig, "Wall time of each rung for 35 s of simulation beside the paper's Table 1.")
    pitched = [(k, r) for k, r in results.items() if r is not None]
    ctx.figure("pitch_by_model", timeseries(pitched, ["chassis.pitch"], "pitch [deg]", "pitch, every rung",
                                            180 / math.pi), "Chassis pitch of every rung on the same road.")

    def t35(label):
        return Value(per35.get(label, math.nan), "s")

    for label, model in (("m1_planar", "I"), ("m2_planar", "II")):
        ctx.compare(f"35 s of model {model} (track_model: {label.split('_')[0]}, planar), stepping wall time",
                    "the 35-second simulation for these two models [I, II] was finished within 2 seconds",
                    "section 3.2", t35(label), below(per35[label], 2.0, "2 s"), paper=Value(2.0, "s"))
    ctx.compare("35 s of the real-time model M4 (track_model: partial, planar, 0.5 ms), stepping wall time",
                "the real-time model took 27.328 s for 35 s at 0.5 ms steps, faster than real time",
                "Table 1", t35("partial_planar"), below(per35["partial_planar"], 35.0, "35 s (real time)"),
                paper=Value(TABLE1["real-time"], "s"))
    ratio_m4 = per35["segmented_planar"] / per35["partial_planar"]
    ctx.compare("cost of the planar off-line model / M4 (machine-independent)",
                f"off-line / real-time = 35,649.113 / 27.328 = {TABLE1['off-line'] / TABLE1['real-time']:.0f}",
                "Table 1", Value(ratio_m4, "", ".3g"), rule="agree if M4 is at least 10 times cheaper",
                verdict="agree" if ratio_m4 >= 10 else "differs",
                note="ours: the planar segmented chain (76 shoes, its own stable step) over partial at 0.5 ms.")
    m4, off = results.get("partial_planar"), results.get("segmented_planar")
    if m4 is not None and off is not None:
        chans = [("chassis.pitch", "pitch [deg]", 180 / math.pi), ("chassis.acc.z", "vertical acc. [m/s^2]", 1.0),
                 ("left.arm1.acc.z", "road wheel arm 1 acc. [m/s^2]", 1.0),
                 ("left.tensioner.force", "tension adjuster force [kN]", 1e-3)]
        fig = Figure(figsize=(9, 8), layout="constrained")
        axes = fig.subplots(len(chans), 1, sharex=True)
        for ax, (ch, label, k) in zip(axes, chans):
            for name, res, lw in (("off-line (segmented)", off, 0.6), ("M4 (partial)", m4, 0.9)):
                if ch in res.channels:
                    ax.plot(res.time, res[ch] * k, lw=lw, label=name)
            ax.set_ylabel(label, fontsize="small")
            ax.grid(True, alpha=0.3)
        axes[0].legend(fontsize="small")
        axes[-1].set_xlabel("time [s]")
        ctx.figure("m4_vs_offline", fig, "The ride channels of Figs. 9-18 (pitch, vertical acceleration, a road "
                                         "wheel arm's, the tension adjuster's force): M4 beside the off-line model.")
        late = lambda r: r.time > RAMP
        f_m4 = float(np.mean(m4["left.tensioner.force"][late(m4)])) if late(m4).any() else math.nan
        f_off = float(np.mean(off["left.tensioner.force"][late(off)])) if late(off).any() else math.nan
        ctx.compare("mean tension adjuster force after the ramp, M4 / off-line model",
                    "the last proposed model is very similar to the high-speed multibody tracked vehicle model",
                    "section 4", Value(f_m4 / 1e3, "kN"), within(f_m4, f_off, 0.10), paper=Value(f_off / 1e3, "kN"),
                    note="the paper's number is our off-line (segmented) model's.")
    ctx.compare("35 s of the segmented chain in 3-D, stepping wall time",
                "the off-line multibody model (96 bodies, 249 DOF) took 35,649.113 s for 35 s", "Table 1",
                t35("segmented_3d"), within(per35["segmented_3d"], TABLE1["off-line"], 0.5),
                paper=Value(TABLE1["off-line"], "s"),
                note="Different machines (a Pentium IV 1.4 GHz then) and formulations (a constrained DAE there, "
                     "penalty chains in joint-coordinate chassis here): the full chain need not be slow.")
    ratio = per35["segmented_3d"] / per35["massless_planar"]
    paper_ratio = TABLE1["off-line"] / TABLE1["real-time"]
    ctx.compare("cost of the full chain / the real-time model (machine-independent)",
                f"off-line / real-time = 35,649.113 / 27.328 = {paper_ratio:.0f}", "Table 1",
                Value(ratio, "", ".3g"), within(ratio, paper_ratio, 0.5), paper=Value(paper_ratio, "", ".4g"),
                note="ours: segmented 3-D over massless planar.")
    ref = results.get("segmented_planar")
    for label in ("m2_planar", "partial_planar", "massless_planar"):
        res = results.get(label)
        corr = math.nan
        if res is not None and ref is not None and len(res.time) > 10:
            # The rungs' output times differ a little (10 ms is no whole number of 0.35 ms steps).
            corr = float(np.corrcoef(res["chassis.pitch"], np.interp(res.time, ref.time, ref["chassis.pitch"]))[0, 1])
        ctx.compare(f"correlation of pitch with the segmented chain's: {label}",
                    "the results of the reduced models do not exactly follow the off-line simulation but show "
                    "similar trends", "section 3.2", Value(corr, "", ".3f"),
                    rule="agree if the correlation coefficient is between 0.5 and 0.99 (similar, not equal)",
                    verdict="agree" if 0.5 < corr < 0.99 else "differs")
    ctx.note("Rungs: " + "; ".join(f"{label}: {m}" for label, m, _ in rows) + ". The paper feeds its models "
             "III and M4 a delayed Profile IV (Fig. 8); these rungs all meet the road's shape (terrain road_input: "
             "geometric), so that the band, massless and segmented rungs, whose track spans the wheels, ride the "
             "same road. docs/ladder.md gives the models' assumptions.")
    ctx.note("Times are the stepping wall time on one core (build and settling excluded, paid once); "
             "runs shorter than 35 s (quick mode) are scaled to 35 s.")
