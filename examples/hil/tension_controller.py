"""Seed 000's tension-controller loop (Kim et al., Fig. 6), run end to end on one machine: the
planar hsv50 with a hydraulic tension adjuster at 15 km/h over a rough road in real time, and an
outside PI controller process holding the track pre-tension at 10 % of the weight through
``left.tensioner.setpoint`` over UDP (src/grouser/hil/tension.py has the loop and the law).

    python examples/hil/tension_controller.py --duration 35 -o out/tension_hil

Writes DIR/adjuster_force.png (the adjuster force with and without the controller) and
DIR/summary.json (the rms errors against the target, the loop's lateness and overruns), and
prints the summary. ``grouser report --only seed000_hil`` makes the same run a report page.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from grouser.hil.tension import run_loop


def plot(res: dict, path: Path) -> Path:
    from matplotlib.figure import Figure

    fig = Figure(figsize=(9, 3.2), layout="constrained")
    ax = fig.subplots()
    for key, label in (("without", "set-point held"), ("with", "PI controller over UDP")):
        r = res[key]
        ax.plot(r.time, r["left.tensioner.force"] / 1e3, linewidth=0.8, label=label)
    ax.axhline(res["target"] / 1e3, color="k", linestyle=":", linewidth=0.8, label="target (10 % pre-tension)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("adjuster force [kN]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.savefig(path, dpi=110)
    return path


def summary(res: dict) -> dict:
    s = res["stats"]
    return {"target": res["target"], "rms_without": res["rms_without"], "rms_with": res["rms_with"],
            **{k: s[k] for k in ("frames", "period", "overruns", "lateness_p50", "lateness_p99",
                                 "lateness_max", "rtf", "compute_p99", "load_average")},
            "udp": s.get("udp", {}), "controller": res["controller"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=35.0, help="simulated (and wall) seconds")
    ap.add_argument("--period", type=float, default=1e-3, help="frame period, s")
    ap.add_argument("-o", "--out", type=Path, default=Path("out/tension_hil"))
    args = ap.parse_args()
    res = run_loop(args.duration, args.period)
    args.out.mkdir(parents=True, exist_ok=True)
    plot(res, args.out / "adjuster_force.png")
    s = summary(res)
    (args.out / "summary.json").write_text(json.dumps(s, indent=2))
    print(json.dumps(s))


if __name__ == "__main__":
    main()
