"""Running the report: the selected experiments one after another, each page written as soon as it
is done, then the index (which keeps the pages of earlier runs into the same folder that this run
did not redo)."""
from __future__ import annotations

import json
import time
import traceback
from pathlib import Path

from ..errors import SpecError
from .core import REGISTRY, Comparison, Context, Experiment, Page, Run, Value
from .html import write_index, write_page


def experiments() -> dict[str, Experiment]:
    """Every registered experiment, in report order (seed, then as defined)."""
    from . import seed000, seed000_hil, seed001, seed002, seed002_lhs, seed003  # noqa: F401  (they register)

    return dict(sorted(REGISTRY.items(), key=lambda kv: kv[1].seed))


def select(only=None) -> list[Experiment]:
    """The experiments named in ``only`` (keys or seeds: 'seed002', '002', 'seed002_lhs'), all if None."""
    exps = experiments()
    if not only:
        return list(exps.values())
    chosen = []
    for name in only:
        name = name.strip()
        seed = name[4:] if name.startswith("seed") and name[4:].isdigit() else name if name.isdigit() else None
        hits = [e for e in exps.values() if e.key == name or (seed is not None and e.seed == seed.zfill(3))]
        if not hits:
            raise SpecError("--only", name, f"not an experiment or seed; experiments: {', '.join(exps)}")
        chosen += [e for e in hits if e not in chosen]
    return chosen


def build_report(out, quick: bool = False, only=None, scheduler=None, log=None, on_start=None,
                 track_model=None) -> list[Page]:
    """Run the experiments (all, or those ``only`` names) and write ``out/index.html`` with one page
    folder per experiment. ``quick`` shortens every run; ``scheduler`` is for the study (None: a
    dask LocalCluster, "serial": this process); ``log(text)`` receives progress lines (rich
    markup); ``on_start(i, n, experiment)`` is called as page i of n begins; ``track_model`` runs
    every scenario on that track model at step auto. Returns the pages of this run. An experiment that raises still gets its page, with
    the error."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    log = log or (lambda text: None)
    chosen = select(only)
    pages = []
    for i, exp in enumerate(chosen, 1):
        if on_start is not None:
            on_start(i, len(chosen), exp)
        log(f"[bold]{exp.key}[/] ({i}/{len(chosen)}): {exp.title}")
        ctx = Context(exp, out, quick, scheduler=scheduler, log=log, track_model=track_model)
        t0 = time.perf_counter()
        try:
            exp.fn(ctx)
        except Exception as exc:       # the page says what went wrong; the report goes on
            ctx.page.error = f"{type(exc).__name__}: {exc}"
            ctx.page.notes.append("Traceback (last lines): " + " | ".join(
                traceback.format_exc(limit=4).strip().splitlines()[-6:]))
            log(f"  [red]{exp.key} failed: {type(exc).__name__}: {exc}[/]")
        ctx.page.wall_time = time.perf_counter() - t0
        write_page(ctx.page, out)
        pages.append(ctx.page)
    keep = {p.key for p in pages}
    order = list(experiments())
    merged = pages + [p for p in _earlier_pages(out) if p.key not in keep and (out / p.key / "index.html").exists()]
    merged.sort(key=lambda p: order.index(p.key) if p.key in order else len(order))
    write_index(merged, out, quick)
    return pages


def _earlier_pages(out: Path) -> list[Page]:
    """The pages an earlier report into ``out`` listed (from its report.json), for the index."""
    try:
        data = json.loads((out / "report.json").read_text())
    except (OSError, ValueError):
        return []

    def val(d):
        return None if d is None else Value(d["value"], d["unit"])
    exps = experiments()
    pages = []
    for p in data.get("pages", []):
        exp = exps.get(p["key"])
        if exp is None:
            continue
        page = Page(key=exp.key, seed=exp.seed, title=exp.title, paper=exp.paper, experiment=exp.experiment,
                    wall_time=p.get("wall_time", 0.0), error=p.get("error", ""))
        page.comparisons = [Comparison(c["quantity"], c["claim"], c["source"], val(c["ours"]) or Value(float("nan")),
                                       c["rule"], c["verdict"], val(c["paper"]), c["note"]) for c in p["comparisons"]]
        page.runs = [Run(r["label"], "", "", r["track_model"], r["sim_time"] or float("nan"), float("nan"),
                         r["run_wall_time"] or float("nan"), r["rtf"] or float("nan"), r["error"]) for r in p["runs"]]
        pages.append(page)
    return pages
