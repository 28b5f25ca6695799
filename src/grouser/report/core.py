"""The records of a report and the context an experiment runs in.

An experiment (one page) is a small function ``fn(ctx)`` registered with ``@experiment``: it builds
scenarios from the library with overrides (``ctx.scenario``), runs them (``ctx.run``, which writes
the exact YAML that ran beside the page, so a reader can rerun it with ``grouser run``), draws
figures (``ctx.figure``) and states each comparison with the paper (``ctx.compare``): the paper's
claim and where it says it, our number with its unit, the rule that compares them and the verdict.

Verdicts: ``agree``, ``differs``, ``not comparable`` (the paper gives no number that ours can be
held against, or the two measure different things), ``not comparable yet`` (what is needed is not
in grouser yet; the page says what, and shows the number we do have).
"""
from __future__ import annotations

import copy
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import yaml

VERDICTS = ("agree", "differs", "not comparable", "not comparable yet")
AUTO_STEP = 0.9     # step: "auto" runs at this fraction of the build's stability limit


@dataclass(frozen=True)
class Value:
    """A number with its unit; ``fmt`` is its format spec (``.3g``)."""

    value: float
    unit: str = ""
    fmt: str = ".3g"

    @property
    def finite(self) -> bool:
        return isinstance(self.value, (int, float)) and math.isfinite(self.value)

    def text(self) -> str:
        if not self.finite:
            return "not computed"
        number = format(int(round(self.value)) if self.fmt.endswith("d") else float(self.value), self.fmt)
        return f"{number} {self.unit}".strip()


@dataclass(frozen=True)
class Comparison:
    """One claim of the paper held against one number of ours.

    quantity : what is compared. claim : what the paper says (its words or number). source : where
    (figure, table, section). paper : the paper's number, or None for a claim in words. ours : our
    number. rule : how the two are compared. verdict : one of VERDICTS. note : why, caveats.
    """

    quantity: str
    claim: str
    source: str
    ours: Value
    rule: str
    verdict: str
    paper: Value | None = None
    note: str = ""


@dataclass(frozen=True)
class Run:
    """One simulation a page ran: the scenario file, what it cost, and an error if it failed."""

    label: str
    yaml_file: str
    yaml_text: str
    track_model: str
    sim_time: float
    wall_time: float          # the whole call: build, settle and stepping, s
    run_wall_time: float      # stepping only, s
    rtf: float                # run_wall_time / sim_time
    error: str = ""
    warnings: tuple[str, ...] = ()


@dataclass
class Page:
    """What one experiment produced; ``html.write_page`` renders it."""

    key: str
    seed: str
    title: str
    paper: str
    experiment: str
    comparisons: list[Comparison] = field(default_factory=list)
    figures: list[tuple[str, str]] = field(default_factory=list)     # (file name, caption)
    runs: list[Run] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    files: list[tuple[str, str]] = field(default_factory=list)       # (file name, what it is)
    sources: list[tuple[str, str]] = field(default_factory=list)     # (file name, text): embedded inputs
    wall_time: float = 0.0
    error: str = ""

    def counts(self) -> dict[str, int]:
        out = {v: 0 for v in VERDICTS}
        for c in self.comparisons:
            out[c.verdict] += 1
        return out


@dataclass(frozen=True)
class Experiment:
    """A registered page: ``fn(ctx)`` fills ``ctx.page``. ``seed`` is '000'..'003'; ``paper`` the
    paper's short name; ``experiment`` what of the paper it reproduces (with its figures)."""

    key: str
    seed: str
    title: str
    paper: str
    experiment: str
    fn: Callable


REGISTRY: dict[str, Experiment] = {}


def experiment(key: str, seed: str, title: str, paper: str, reproduces: str):
    """Register ``fn(ctx)`` as the page ``key`` of the report."""
    def register(fn):
        REGISTRY[key] = Experiment(key, seed, title, paper, reproduces, fn)
        return fn
    return register


# ----------------------------------------------------------------------------------------------
# Comparison rules: each returns (rule text, verdict).

def within(ours: float, paper: float, rel: float) -> tuple[str, str]:
    """Agree when ours is within ``rel`` (a fraction) of the paper's number."""
    ok = abs(ours - paper) <= rel * abs(paper)
    return f"agree if within ±{rel * 100:.0f} % of the paper's number", "agree" if ok else "differs"


def within_abs(ours: float, paper: float, tol: float, unit: str) -> tuple[str, str]:
    """Agree when |ours - paper| <= tol."""
    ok = abs(ours - paper) <= tol
    return f"agree if within ±{tol:g} {unit} of the paper's number".replace("  ", " "), "agree" if ok else "differs"


def below(ours: float, limit: float, what: str) -> tuple[str, str]:
    return f"agree if ours is below {what}", "agree" if ours < limit else "differs"


def above(ours: float, limit: float, what: str) -> tuple[str, str]:
    return f"agree if ours is above {what}", "agree" if ours > limit else "differs"


# ----------------------------------------------------------------------------------------------

_WARMED: set = set()


def _warm_up(scenario) -> None:
    """Run a few steps of ``scenario`` without settling, once per track model and ground kind in
    this process, so that compiling or loading the kernels never lands in a timed run."""
    import grouser
    from ..spec.scenario import Initial

    key = (scenario.track_model, scenario.terrain.soil is not None)
    if key in _WARMED:
        return
    step = scenario.output_step if scenario.step == "auto" else scenario.step
    short = scenario.model_copy(update={"duration": 20 * step, "output_step": step,
                                        "initial": Initial(settle=False, drop_height=0.0)})
    try:
        grouser.simulate(short)
    except grouser.GrouserError:
        pass                # the timed run reports what is wrong
    _WARMED.add(key)


class Context:
    """What an experiment function works with: its page, its folder and the run settings.

    quick : shorten every run (tests, smoke runs). scheduler : for studies, None (a dask
    LocalCluster) or "serial". log : ``log(text)`` for progress lines. track_model : run every
    scenario of the page on this track model, at step auto (``grouser report --track-model``).
    """

    def __init__(self, exp: Experiment, root: Path, quick: bool, scheduler=None, log=None, track_model=None):
        self.exp = exp
        self.root = Path(root)
        self.dir = self.root / exp.key
        self.dir.mkdir(parents=True, exist_ok=True)
        self.quick = quick
        self.scheduler = scheduler
        self.log = log or (lambda text: None)
        self.track_model = track_model
        self.page = Page(key=exp.key, seed=exp.seed, title=exp.title, paper=exp.paper,
                         experiment=exp.experiment)
        if track_model is not None:
            self.page.notes.append(f"Every run of this page was switched to track_model: {track_model} at "
                                   f"step: auto (grouser report --track-model); a comparison the page makes "
                                   f"between track models then compares {track_model} with itself.")

    def pick(self, full, quick):
        """``quick`` in quick mode, else ``full``."""
        return quick if self.quick else full

    def scenario(self, base: str | None = None, overrides: dict | None = None, **keys) -> dict:
        """Scenario data: library scenario ``base`` (or nothing) with top-level ``keys`` replaced and
        ``overrides`` (dotted paths) added to its ``overrides:``."""
        from ..spec.io import scenario_dict

        data = copy.deepcopy(scenario_dict(base)[0]) if base else {}
        data.update(copy.deepcopy(keys))
        if overrides:
            data["overrides"] = {**(data.get("overrides") or {}), **copy.deepcopy(overrides)}
        return data

    def write_yaml(self, label: str, data: dict, header: str = "") -> Path:
        """Write ``data`` as ``<label>.yaml`` in the page folder; return the path."""
        from ..results.io import atomic_path

        path = self.dir / f"{label}.yaml"
        lines = [f"# {line}" for line in header.splitlines()] if header else []
        text = "\n".join(lines + [yaml.safe_dump(data, sort_keys=False)])
        with atomic_path(path) as tmp:
            tmp.write_text(text)
        return path

    def run(self, label: str, data: dict):
        """Write scenario ``data`` as ``<label>.yaml``, load it from that file and simulate it.
        ``step: auto`` is replaced by AUTO_STEP of the build's stability limit (segmented chains,
        whose limit moves with the vehicle's chain data). Returns the Result, or None if the run
        failed (the error goes on the page)."""
        import warnings

        import grouser

        data = {"name": f"{self.exp.key}_{label}", **{k: v for k, v in data.items() if k != "name"}}
        if self.track_model is not None:
            data.update(track_model=self.track_model, step="auto")
        header = (f"grouser report, page {self.exp.key} ({self.exp.title}), run {label!r}.\n"
                  f"Rerun: grouser run {label}.yaml -o out/{label}")
        if data.get("step") == "auto":
            try:
                data["step"], limit = self.stable_step(label, data)
            except grouser.GrouserError as exc:
                data["step"], limit = "1 ms", f"unknown ({type(exc).__name__}: {exc})"
            header += f"\nstep: {AUTO_STEP:g} of the build's stability limit {limit}, rounded down to 10 us."
        path = self.write_yaml(label, data, header)
        text = path.read_text()
        t0 = time.perf_counter()
        try:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                scenario = grouser.load_scenario(path)
                _warm_up(scenario)
                result = grouser.simulate(scenario)
        except grouser.GrouserError as exc:
            wall = time.perf_counter() - t0
            self.page.runs.append(Run(label, path.name, text, str(data.get("track_model", "")), math.nan,
                                      wall, math.nan, math.nan, error=f"{type(exc).__name__}: {exc}"))
            self.log(f"  [red]{label}: {type(exc).__name__}[/]")
            return None
        s = result.stats
        said = tuple(dict.fromkeys([*result.warnings, *(str(w.message) for w in caught)]))
        run = Run(label, path.name, text, scenario.track_model, float(s["sim_time"]),
                  time.perf_counter() - t0, float(s["run_wall_time"]), float(s["rtf"]), warnings=said)
        self.page.runs.append(run)
        self.log(f"  {label}: {scenario.track_model}, {run.sim_time:.3g} s simulated, "
                 f"stepping {run.run_wall_time:.3g} s (rtf {run.rtf:.3g})")
        return result

    def stable_step(self, label: str, data: dict) -> tuple[str, str]:
        """A step of AUTO_STEP times the build's stability limit for scenario ``data`` (rounded
        down to 10 µs), as a string with units, and the limit as text."""
        from ..sim.run import build

        import grouser

        probe = self.write_yaml(f".{label}.probe", {**data, "step": 1e-5, "output_step": 1e-3})
        try:
            limit = build(grouser.load_scenario(probe)).dt_max
        finally:
            probe.unlink(missing_ok=True)
        step = math.floor(AUTO_STEP * limit / 1e-5) * 1e-5
        return f"{step * 1e3:.2f} ms", f"{limit * 1e3:.3f} ms"

    def figure(self, name: str, fig, caption: str) -> None:
        """Save matplotlib ``fig`` as ``<name>.png`` in the page folder, with ``caption``."""
        from ..analysis.plot import save_figure

        save_figure(fig, self.dir / f"{name}.png", "png")
        self.page.figures.append((f"{name}.png", caption))

    def compare(self, quantity: str, claim: str, source: str, ours: Value, rule_verdict=None,
                paper: Value | None = None, note: str = "", verdict: str | None = None,
                rule: str | None = None) -> Comparison:
        """Add a comparison. Give ``rule_verdict`` (a rule's (text, verdict)) or ``rule`` and
        ``verdict``. A number of ours that could not be computed is never a verdict of agreement:
        it becomes 'not comparable yet'."""
        if rule_verdict is not None:
            rule, verdict = rule_verdict
        if verdict not in VERDICTS:
            raise ValueError(f"verdict {verdict!r}: one of {VERDICTS}")
        if not ours.finite and verdict in ("agree", "differs"):
            verdict, note = "not comparable yet", (note + " " if note else "") + "Our number could not be computed."
        c = Comparison(quantity, claim, source, ours, rule or "", verdict, paper, note)
        self.page.comparisons.append(c)
        return c

    def note(self, text: str) -> None:
        self.page.notes.append(text)

    def quick_note(self, text: str) -> None:
        """A note for quick mode only (what the shortened runs cannot show)."""
        if self.quick:
            self.note("Quick mode: " + text)

    def attach(self, name: str, what: str, embed: bool = False) -> None:
        """List a file of the page folder (a CSV, a study file) on the page; ``embed`` also shows
        its text (an input a reader needs to rerun the page)."""
        self.page.files.append((name, what))
        if embed:
            self.page.sources.append((name, (self.dir / name).read_text()))
