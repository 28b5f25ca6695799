"""Writing a mobility test (mobility/runs.py MobilityResult): DIR/<test>.csv (the simulation's
table), DIR/<test>_closed_form.csv (Wong's, where there is one), DIR/<test>.png (both on one plot)
and DIR/<test>.json (the summary and notes)."""
from __future__ import annotations

import csv
import json
import math
from pathlib import Path

from matplotlib.figure import Figure

AXES = {  # test: (x column, y column, x label, y label, closed-form y column)
    "drawbar_pull": ("slip", "dp_over_w", "slip [-]", "drawbar pull / weight [-]", "dp_over_w"),
    "gradeability": ("slope_deg", "slip", "slope [deg]", "slip [-] (sim.) / excess pull / weight (Wong)",
                     "excess_pull_over_w"),
    "side_slope": ("bank_deg", "v_lateral", "bank [deg]", "lateral speed [m/s]", None),
    "step": ("step_m", "x_end", "step height [m]", "x at the end [m]", None),
    "gap": ("gap_m", "x_end", "gap width [m]", "x at the end [m]", None),
}


def _write_csv(path: Path, cols: dict) -> None:
    names = list(cols)
    n = max((len(v) for v in cols.values()), default=0)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for i in range(n):
            w.writerow([cols[k][i] if i < len(cols[k]) else "" for k in names])
    tmp.replace(path)


def _plot(res, path: Path) -> None:
    fig = Figure(figsize=(6, 4), layout="constrained")
    ax = fig.subplots()
    if res.test == "motion_resistance":
        q = res.columns["quantity"][:3]
        sim = [res.columns["simulation"][i] or math.nan for i in range(3)]
        cf = res.columns["closed_form"][:3]
        x = range(len(q))
        ax.bar([i - 0.2 for i in x], [s / c if c else math.nan for s, c in zip(sim, cf)], 0.4, label="simulation / Wong")
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_xticks(list(x), q)
        ax.set_ylabel("simulation / closed form")
    else:
        xc, yc, xl, yl, cfy = AXES[res.test]
        ax.plot(res.columns[xc], res.columns[yc], "o-", label=f"simulation ({res.track_model})")
        if res.closed_form and cfy:
            ax.plot(res.closed_form[next(iter(res.closed_form))], res.closed_form[cfy], "k--",
                    label="Wong's closed form (uniform load)")
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title(f"{res.vehicle}{' on ' + res.soil if res.soil else ''}: {res.test.replace('_', ' ')}")
    fig.savefig(path, dpi=110)


def write(res, out_dir) -> dict:
    """Write the test's files into out_dir; {kind: path}."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"table": out / f"{res.test}.csv", "plot": out / f"{res.test}.png", "summary": out / f"{res.test}.json"}
    _write_csv(paths["table"], res.columns)
    if res.closed_form:
        paths["closed_form"] = out / f"{res.test}_closed_form.csv"
        _write_csv(paths["closed_form"], res.closed_form)
    _plot(res, paths["plot"])
    doc = {"test": res.test, "vehicle": res.vehicle, "soil": res.soil, "track_model": res.track_model,
           "summary": res.summary, "notes": res.notes}
    tmp = paths["summary"].with_suffix(".json.tmp")
    tmp.write_text(json.dumps(doc, indent=2, default=float))
    tmp.replace(paths["summary"])
    return paths
