"""Seed 000 in the loop (Kim et al., "Real-time simulation of a high speed multibody tracked
vehicle"): the paper builds its real-time model to test a hydraulic track-tension adjuster's
controller in hardware in the loop (its Fig. 6). Here the full planar hsv50 chain runs in real time
(``grouser realtime``), and an outside PI controller process holds the track pre-tension at 10 %
of the weight through the adjuster's set-point over UDP (hil/tension.py). The page plots the
adjuster force with and without the controller and reports the rms error against the target and
the loop's lateness and overruns. The runs take their duration in wall time (35 s; 1.5 s quick).
"""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from .core import Value, below, experiment

PAPER = '"Real-time simulation of a high speed multibody tracked vehicle" (Kim et al.)'


@experiment("seed000_hil", "000", "Tension controller in the loop: hydraulic adjuster at 15 km/h, real time", PAPER,
            "section 1 and Fig. 6 (the hydraulic tension adjuster whose controller the real-time model "
            "is for), section 3.2 (10 % of the weight as pre-tension), Table 1 (real time)")
def hil_page(ctx):
    import json

    from ..hil.tension import KI, KP, run_loop, scenario_data

    duration = ctx.pick(35.0, 1.5)
    (ctx.dir / "scenario.json").write_text(json.dumps(scenario_data(duration), indent=2))
    ctx.attach("scenario.json", "the scenario (the hydraulic adjuster replaces hsv50's spring one)", embed=True)
    ctx.log(f"seed000_hil: {2 * duration:.0f} s of wall time (one run paced to the clock)")
    res = run_loop(duration)
    target = res["target"]
    fig = Figure(figsize=(9, 3.2), layout="constrained")
    ax = fig.subplots()
    for key, label in (("without", "set-point held at the target"), ("with", f"PI controller over UDP (kp {KP:g}, ki {KI:g}/s)")):
        r = res[key]
        ax.plot(r.time, r["left.tensioner.force"] / 1e3, linewidth=0.8, label=label)
    ax.axhline(target / 1e3, color="k", linestyle=":", linewidth=0.8, label="target: 10 % pre-tension")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("adjuster force [kN]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ctx.figure("adjuster_force", fig, "The tension adjuster force (left.tensioner.force, Figs. 15-16's channel) "
               "without and with the outside controller; dotted: the force that gives 10 % pre-tension.")
    s = res["stats"]
    ctx.compare("rms error of the adjuster force against the 10 % pre-tension target, with the controller",
                "10 percent of the tracked vehicle weight is usually used as pre-tension", "section 3.2",
                Value(res["rms_with"] / 1e3, "kN", ".3g"),
                below(res["rms_with"], 0.5 * res["rms_without"], "half the error without it"),
                paper=Value(target / 1e3, "kN", ".4g"),
                note=f"without the controller (set-point held at the target): {res['rms_without'] / 1e3:.3g} kN rms. "
                     "The target force follows from the idler's geometry (hil/tension.py target_force).")
    ctx.compare("overruns of 1 ms frames, the full 96-body planar model paced to the clock",
                "the real-time model computes 35 s in 27.3 s (Table 1); ours runs the off-line model's chain",
                "Table 1", Value(float(s["overruns"]), "frames", ".0f"),
                below(s["overruns"], 0.5, "one (no frame late)"),
                note=f"{s['frames']} frames; lateness p50 {1e3 * s['lateness_p50']:.3f} ms, p99 "
                     f"{1e3 * s['lateness_p99']:.3f} ms, max {1e3 * s['lateness_max']:.3f} ms; compute p99 "
                     f"{1e3 * s['compute_p99']:.3f} ms a frame; load average {s['load_average']:.2f} on this machine "
                     f"(soft real time: a shared machine's other work shows up as overruns). "
                     f"UDP: {', '.join(f'{k} {v}' for k, v in s.get('udp', {}).items())}.")
    ctx.quick_note("1.5 s runs: the controller's integral has barely acted, and the numbers are not for reading.")
    ctx.note(f"Steady part from t = 1 s; rms over {int(np.sum(res['with'].time >= 1.0))} samples.")
