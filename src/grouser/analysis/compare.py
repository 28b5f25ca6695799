"""One scenario on several rungs of the fidelity ladder, side by side (``grouser compare``): the
parked road-wheel loads (each wheel's ``force`` channel: what it carries from the track, the
ground's share and the track's tension where it wraps the wheel, which every model has), the ride (mean speed, rms pitch and vertical acceleration over the
run's second half, after the driver's ramp), the track's tension where the model has one, and
what each cost (real-time factor). Seed 000 (Kim et al.) builds its real-time models this way:
each reduced model beside the off-line one on the same road (section 3.2, Table 1).
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import SpecError
from ..track.registry import MODELS

#: Columns of the table, (key, heading, unit, format).
COLUMNS = (("model", "track model", "", "{}"), ("step", "step", "ms", "{:.3g}"),
           ("mean_speed", "mean speed", "m/s", "{:.4g}"), ("rms_pitch", "rms pitch", "deg", "{:.3g}"),
           ("rms_acc_z", "rms vertical acc.", "m/s^2", "{:.3g}"), ("tension", "track tension", "kN", "{:.4g}"),
           ("tensioner", "tensioner force", "kN", "{:.4g}"), ("load_spread", "loads vs mean, worst", "%", "{:.3g}"),
           ("rtf", "RTF", "", "{:.3g}"), ("wall", "wall (stepping)", "s", "{:.3g}"))


@dataclass
class Comparison:
    scenario: object
    models: list
    rows: list = field(default_factory=list)          # one dict per model (COLUMNS' keys, and "loads")
    results: dict = field(default_factory=dict)      # model -> Result
    wheels: list = field(default_factory=list)       # the road wheels whose parked loads are compared


def parse_models(text: str) -> list:
    names = [m.strip() for m in text.split(",") if m.strip()]
    if not names:
        raise SpecError("--models", text, f"a comma-separated list of track models: {', '.join(MODELS)}")
    for m in names:
        if m not in MODELS:
            raise SpecError("--models", m, f"allowed: {', '.join(MODELS)}")
    return names


def free_spans(res, side="left"):
    """The chain's span-tension channels off the ground: the top run and the ramps. The bottom
    run's spans lie on the ground, whose friction holds a tension of its own in the chain as the
    road wheels roll the links down (on the hsv50 at 15 km/h some 15 kN above the free spans'),
    which no model without shoes has; the sprocket, the idler and the tensioner feel the free spans."""
    return [c for c in res.channels if c.startswith(f"{side}.span.") and c.endswith(".tension")
            and not (c.split(".")[2].startswith("roadwheel") and "_roadwheel" in c)]


def tension(res, side="left"):
    """(label, track tension over time, N): the band's own, or the mean of the chain's free spans;
    None where the model has no tension."""
    if f"{side}.track.tension" in res.channels:
        return "", res[f"{side}.track.tension"]
    spans = free_spans(res, side)
    return (" (free spans' mean)", np.mean([res[c] for c in spans], axis=0)) if spans else None


def metrics(res, wheels) -> dict:
    t = res.time
    half = t >= 0.5 * t[-1] if len(t) > 1 else np.ones(len(t), bool)
    pitch, acc = res["chassis.pitch"][half], res["chassis.acc.z"][half]
    loads = [float(res[f"{w}.force"][0]) for w in wheels]
    s = res.stats
    ten = tension(res)
    return {"mean_speed": float(np.mean(res["chassis.vel.x"][half])),
            "rms_pitch": float(np.std(pitch) * 180.0 / math.pi), "rms_acc_z": float(np.std(acc)),
            "tension": float(np.mean(ten[1])) / 1e3 if ten is not None else math.nan,
            "tensioner": (float(np.mean(res["left.tensioner.force"])) / 1e3 if "left.tensioner.force" in res.channels
                          else math.nan),
            "rtf": float(s.get("rtf", math.nan)), "wall": float(s.get("run_wall_time", math.nan)), "loads": loads}


def compare(scenario, models, progress=None) -> Comparison:
    """Run ``scenario`` (a path, library name or Scenario) on each track model in ``models``, each
    at its own auto step; ``progress(model, i, n)`` is told before each run."""
    import grouser
    from ..spec.scenario import Scenario

    base = scenario if isinstance(scenario, Scenario) else grouser.load_scenario(scenario)
    cmp = Comparison(scenario=base, models=list(models))
    for i, m in enumerate(models):
        if progress is not None:
            progress(m, i, len(models))
        spec = grouser.load_scenario(base.model_dump(mode="json", by_alias=True), track_model=m, step="auto")
        res = grouser.simulate(spec)
        if not cmp.wheels:
            cmp.wheels = [c[:-6] for c in res.channels if c.startswith("left.roadwheel") and c.endswith(".force")]
        st = res.stats
        row = {"model": m, "step": st["sim_time"] / st["steps"] * 1e3 if st.get("steps") else math.nan}
        row.update(metrics(res, cmp.wheels))
        cmp.rows.append(row)
        cmp.results[m] = res
    mean = np.mean([r["loads"] for r in cmp.rows], axis=0)
    for r in cmp.rows:
        r["load_spread"] = float(np.max(np.abs(np.array(r["loads"]) / mean - 1.0)) * 100.0)
    return cmp


def write(cmp: Comparison, out: Path) -> dict:
    """compare.csv (one row a model, the loads per wheel after the table's columns), compare.md
    (the same for reading) and compare.png (loads, pitch, tension, cost)."""
    from matplotlib.figure import Figure

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    heads = [f"{h} [{u}]" if u else h for _, h, u, _ in COLUMNS] + [f"{w}.load [kN]" for w in cmp.wheels]
    with open(out / "compare.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(heads)
        for r in cmp.rows:
            w.writerow([r[k] for k, *_ in COLUMNS] + [v / 1e3 for v in r["loads"]])
    lines = [f"# {cmp.scenario.name}: {', '.join(cmp.models)}", "",
             "| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    for r in cmp.rows:
        cells = [fmt.format(r[k]) if not (isinstance(r[k], float) and math.isnan(r[k])) else "-"
                 for k, _, _, fmt in COLUMNS] + [f"{v / 1e3:.4g}" for v in r["loads"]]
        lines.append("| " + " | ".join(cells) + " |")
    (out / "compare.md").write_text("\n".join(lines) + "\n")

    fig = Figure(figsize=(11, 7), layout="constrained")
    (a1, a2), (a3, a4) = fig.subplots(2, 2)
    n, wbar = len(cmp.rows), 0.8 / max(1, len(cmp.rows))
    x = np.arange(len(cmp.wheels))
    for i, r in enumerate(cmp.rows):
        a1.bar(x + (i - (n - 1) / 2) * wbar, np.array(r["loads"]) / 1e3, wbar, label=r["model"])
    a1.set_xticks(x, [w.split(".")[-1] for w in cmp.wheels], fontsize="small")
    a1.set_ylabel("parked load [kN]")
    a1.set_title("road-wheel loads, parked")
    a1.legend(fontsize="small")
    for m, res in cmp.results.items():
        a2.plot(res.time, np.degrees(res["chassis.pitch"]), label=m, lw=0.8)
        ten = tension(res)
        if ten is not None:
            a3.plot(res.time, ten[1] / 1e3, label=m + ten[0], lw=0.8)
    a2.set_xlabel("time [s]")
    a2.set_ylabel("pitch [deg]")
    a2.set_title("chassis pitch")
    a3.set_xlabel("time [s]")
    a3.set_ylabel("tension [kN]")
    a3.set_title("left track tension")
    if a3.lines:
        a3.legend(fontsize="small")
    a4.barh([r["model"] for r in cmp.rows], [r["rtf"] for r in cmp.rows], color="C0")
    a4.set_xscale("log")
    a4.axvline(1.0, color="k", ls=":", label="real time")
    a4.set_xlabel("real-time factor (wall / simulated)")
    a4.set_title("cost")
    for a in (a1, a2, a3, a4):
        a.grid(True, alpha=0.3)
    fig.savefig(out / "compare.png", dpi=110)
    return {"csv": out / "compare.csv", "table": out / "compare.md", "figure": out / "compare.png"}
