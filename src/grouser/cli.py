"""The ``grouser`` command (DESIGN.md "Public contract"): run, list, show, new, schema, channels,
plot, animate, bench, demo, sweep, mobility, report, realtime and fmu, and the browser console's
drive and view.

Bad input (a SpecError, a missing file) prints its message in red and exits 2; a run that diverges
(SimulationError) saves what it computed, says why and exits 1. Neither shows a traceback.
Machine-readable output (``list``, ``channels``, ``show --json``, ``bench --json``) goes to stdout
as plain text; tables, progress and errors are drawn with rich.
"""
from __future__ import annotations

import functools
import json
import math
import time
from pathlib import Path
from typing import Annotated, Optional

import typer
from rich.console import Console
from rich.markup import escape
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

from .errors import SimulationError, SpecError

app = typer.Typer(name="grouser", no_args_is_help=True, add_completion=False,
                  pretty_exceptions_show_locals=False,
                  help="Tracked-vehicle dynamics: run scenarios, inspect specs, plot and animate results.")
console = Console(highlight=False)
errors = Console(stderr=True, highlight=False)

def _version(value: bool):
    if value:
        from . import __version__

        typer.echo(f"grouser {__version__}")
        raise typer.Exit()


@app.callback()
def _main(version: Annotated[bool, typer.Option("--version", callback=_version, is_eager=True,
                                                help="print grouser's version and exit")] = False):
    """Tracked-vehicle dynamics: run scenarios, inspect specs, plot and animate results."""


# A progress bar appears only for runs that last longer than this (wall time, s).
PROGRESS_DELAY = 1.0


def _command(name: str | None = None):
    """app.command, turning expected errors into a red message and an exit code."""
    def register(fn):
        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            try:
                return fn(*args, **kwargs)
            except SpecError as exc:
                _fail(str(exc), 2)
            except FileNotFoundError as exc:
                _fail(f"{exc.filename or exc}: no such file", 2)
            except OSError as exc:  # a full disk, a folder that went read-only mid-run
                _fail(f"{exc.filename or ''}: {exc.strerror or exc}".lstrip(": "), 2)
            except SimulationError as exc:
                _fail(_describe(exc), 1)
        return app.command(name)(wrapper)
    return register


def _fail(message: str, code: int):
    errors.print(f"[bold red]error:[/] [red]{escape(message)}[/]", soft_wrap=True)
    raise typer.Exit(code)


def _describe(exc: SimulationError) -> str:
    lines = [str(exc)]
    if exc.body and exc.body not in lines[0]:
        lines.append(f"body: {exc.body}")
    if exc.cause and exc.cause not in lines[0]:
        lines.append(f"likely cause: {exc.cause}")
    return "\n".join(lines)


class RunProgress:
    """``progress(t, t_end, rtf)`` callback for grouser.simulate: a rich bar with the running
    real-time factor, started lazily so that runs shorter than PROGRESS_DELAY print nothing."""

    def __init__(self, delay: float = PROGRESS_DELAY):
        self.delay = delay
        self.start = time.perf_counter()
        self.bar: Progress | None = None
        self.task = None

    def __call__(self, t: float, t_end: float, rtf: float) -> None:
        if self.bar is None:
            if time.perf_counter() - self.start < self.delay:
                return
            self.bar = Progress(TextColumn("simulating"), BarColumn(),
                                TextColumn("{task.completed:.2f} / {task.total:.2f} s"),
                                TextColumn("rtf {task.fields[rtf]:.3g}"), TimeRemainingColumn(),
                                console=console, transient=True)
            self.bar.start()
            self.task = self.bar.add_task("run", total=t_end, rtf=rtf)
        self.bar.update(self.task, completed=t, rtf=rtf)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.stop()


def _simulate_to(scenario, out_dir: Path, parquet: bool = False):
    """Simulate with a progress bar and write the run directory (the partial one on failure)."""
    import grouser
    from .results.rundir import check_out_dir, write_run_dir

    # -o problems are found before minutes of computing, not after.
    out_dir = check_out_dir(out_dir)
    with RunProgress() as progress:
        try:
            result = grouser.simulate(scenario, progress=progress)
        except SimulationError as exc:
            if exc.result is not None:
                write_run_dir(exc.result, out_dir)
                errors.print(f"[yellow]what was computed up to then is saved in {out_dir}[/]", soft_wrap=True)
            raise
    paths = write_run_dir(result, out_dir)
    if parquet:
        # The channels again as Parquet, for pandas/polars/Arrow users (CSV stays for spreadsheets).
        paths["parquet"] = result.to_parquet(Path(out_dir) / "channels.parquet")
    _print_summary(result, paths)
    return result


def _print_summary(result, paths: dict) -> None:
    s = result.stats
    table = Table(show_header=False, box=None, pad_edge=False)
    table.add_column(style="bold")
    table.add_column()
    for key in ("vehicle", "track_model"):
        if key in result.meta:
            table.add_row(key.replace("_", " "), str(result.meta[key]))
    if isinstance(result.meta.get("step"), (int, float)):
        note = result.meta.get("step_note")
        table.add_row("step", f"{1e3 * result.meta['step']:.4g} ms" + (f" ({escape(note)})" if note else ""))
    for title, value in _timing_rows(s):
        table.add_row(title, value)
    for kind, path in paths.items():
        table.add_row(kind, str(path))
    console.print(table)
    for w in result.warnings:
        console.print(f"[yellow]warning:[/] {escape(w)}", soft_wrap=True)


def _num(stats: dict, key: str):
    v = stats.get(key)
    return v if isinstance(v, (int, float)) and math.isfinite(v) else None


def _timing_rows(s: dict) -> list[tuple[str, str]]:
    """The run's timings, each labelled with what it counts: the total wall time, the set-up
    (build, place, settle: paid once per run) and the stepping alone, whose real-time factor is
    what grows with the simulated time (docs/performance.md)."""
    rows = []
    sim, wall, setup, stepping = (_num(s, k) for k in ("sim_time", "wall_time", "setup_time", "run_wall_time"))
    if sim is not None:
        rows.append(("simulated", f"{sim:.4g} s"))
    if wall is not None:
        rows.append(("wall time, total", f"{wall:.3g} s" + (f" ({_speed(wall / sim)})" if sim else "")))
    if setup is not None:
        # Settling is the kernels' first call: a process that finds no cached kernels compiles
        # them here (a minute or more), which later runs skip.
        rows.append(("set-up", f"{setup:.3g} s (build, place on the ground, settle; the first run "
                               "after an install or an engine change also compiles the kernels)"))
    if stepping is not None:
        rows.append(("stepping", f"{stepping:.3g} s" + (f", {_num(s, 'steps')} steps of {_num(s, 'us_per_step'):.3g} µs"
                                                       if _num(s, "steps") and _num(s, "us_per_step") else "")))
    rtf = _num(s, "rtf")
    if rtf is not None and rtf > 0:
        rows.append(("stepping real-time factor", f"{rtf:.3g} (stepping wall time / simulated time: {_speed(rtf)})"))
    return rows


def _speed(rtf: float) -> str:
    """'83x faster than real time' for rtf = wall_time / sim_time = 0.012."""
    return f"{1 / rtf:.3g}x faster than real time" if rtf < 1 else f"{rtf:.3g}x slower than real time"


@_command()
def run(scenario: Annotated[str, typer.Argument(help="scenario YAML file or library name")],
        out: Annotated[Optional[Path], typer.Option("-o", "--out", help="output directory [default: out/<scenario>]")] = None,
        set_: Annotated[Optional[list[str]], typer.Option("--set", help="override key=value, e.g. vehicle.hull.mass=9000 (repeatable)")] = None,
        track_model: Annotated[Optional[str], typer.Option(
            "--track-model", help="wheeled | m1 | m2 | m3 | massless | band | partial | segmented; the step becomes auto unless --dt is given")] = None,
        t_end: Annotated[Optional[str], typer.Option("--t-end", help="duration, e.g. 5 or '5 s'")] = None,
        dt: Annotated[Optional[str], typer.Option("--dt", help="integration step, e.g. '1 ms', or auto")] = None,
        format_: Annotated[str, typer.Option("--format", help="csv | parquet: parquet also writes DIR/channels.parquet")] = "csv"):
    """Run SCENARIO; write DIR/result.h5, DIR/channels.csv (time first) and DIR/summary.json
    (and DIR/channels.parquet with --format parquet)."""
    import grouser
    from .spec.io import parse_assignment

    overrides = dict(parse_assignment(s) for s in set_ or [])
    spec = grouser.load_scenario(scenario, overrides=overrides or None, track_model=track_model,
                                 duration=t_end, step=_step(dt, track_model))
    if format_ not in ("csv", "parquet"):
        raise SpecError("--format", format_, "csv | parquet")
    _simulate_to(spec, out or Path("out") / Path(scenario).stem, parquet=format_ == "parquet")


@_command("list")
def list_(kind: Annotated[Optional[str], typer.Argument(
              help="vehicles | scenarios | soils | studies | terrains [default: all of them]")] = None,
          names_only: Annotated[bool, typer.Option("--names", help="names only, one a line (for scripts)")] = False):
    """List the library's entries, each with a one-line description.

    The description is the file's description field or its header comment. `grouser show KIND
    NAME` prints one entry; `grouser new KIND NAME --from ENTRY` copies it."""
    from .spec.library import KINDS, entries, kind_of

    kinds = [kind_of(kind)] if kind else list(KINDS)
    for k in kinds:
        found = entries(k)
        if names_only:
            for e in found:
                typer.echo(e.name)
            continue
        if len(kinds) > 1:
            typer.echo(f"{k}:")
        width = max((len(e.name) for e in found), default=0)
        indent = "  " if len(kinds) > 1 else ""
        for e in found:
            typer.echo(f"{indent}{e.name.ljust(width)}  {e.description}")
        if not found:
            errors.print(f"the library has no {k}")


_SHOW_KINDS = ("vehicle", "scenario", "soil", "study", "terrain")


@_command()
def show(kind: Annotated[str, typer.Argument(help="vehicle | scenario | soil | study | terrain")],
         name: Annotated[str, typer.Argument(help="library name or a file")],
         as_json: Annotated[bool, typer.Option(
             "--json", help="the resolved spec as JSON (a vehicle's with derived total_mass (kg), cg (m) "
                            "and track_speed_radius (m))")] = False):
    """Print a library file as written, with its comments and units.

    The first line names the file's path (copy it with `grouser new`); --json prints the
    resolved, validated spec instead, in SI units."""
    from .spec.library import find

    if kind not in _SHOW_KINDS:
        raise SpecError("show", kind, f"allowed: {', '.join(_SHOW_KINDS)}")
    path = Path(name)
    if not path.is_file():
        path = find(kind, name).path
    if not as_json:
        if path.suffix.lower() in (".png",):
            from .spec.library import _terrain_description

            typer.echo(f"# {path}\n# {_terrain_description(path)}")
            return
        typer.echo(f"# {path}")
        typer.echo(path.read_text(), nl=False)
        return
    if kind == "terrain":
        from .spec.library import _terrain_description

        typer.echo(json.dumps({"name": path.name, "path": str(path), "description": _terrain_description(path)}, indent=2))
        return
    spec = _load_kind(kind, str(path))
    data = spec.model_dump(mode="json", by_alias=True)
    if kind == "vehicle":
        from .spec.derived import mass_properties, track_speed_radius

        mp = mass_properties(spec)
        data.update(total_mass=float(mp.total_mass), cg=[float(c) for c in mp.cg],
                    track_speed_radius=float(track_speed_radius(spec.tracks.left)))
    typer.echo(json.dumps(data, indent=2))


def _load_kind(kind: str, ref: str):
    """The validated spec of a vehicle, scenario, soil or study file (SpecError naming the field)."""
    import grouser

    if kind == "vehicle":
        return grouser.load_vehicle(ref)
    if kind == "scenario":
        return grouser.load_scenario(ref)
    if kind == "soil":
        from .spec.soil import load_soil

        return load_soil(ref)
    from .study import load_study

    return load_study(ref)


_NEW_KINDS = ("vehicle", "scenario", "soil", "study")


@_command()
def new(kind: Annotated[str, typer.Argument(help="vehicle | scenario | soil | study")],
        name: Annotated[str, typer.Argument(help="the new file's name: writes NAME.yaml")],
        from_: Annotated[Optional[str], typer.Option("--from", help="the library entry to copy, e.g. farm40 (grouser list KIND)")] = None,
        out: Annotated[Path, typer.Option("-o", "--out", help="folder to write into")] = Path("."),
        force: Annotated[bool, typer.Option("--force", help="overwrite NAME.yaml if it exists")] = False):
    """Copy a commented library file to NAME.yaml, to edit.

    `grouser new vehicle my_crawler --from farm40` writes my_crawler.yaml: every comment and unit
    as in the library, only its name: line changed to the new name."""
    import re

    from .spec.library import entries, find

    if kind not in _NEW_KINDS:
        raise SpecError("new", kind, f"allowed: {', '.join(_NEW_KINDS)}")
    if not from_:
        names = ", ".join(e.name for e in entries(kind))
        raise SpecError("--from", None, f"name the library {kind} to start from: {names}")
    if not re.fullmatch(r"[A-Za-z0-9_.-]+", name):
        raise SpecError("name", name, "letters, digits, '_', '-' and '.' (it names the file NAME.yaml)")
    source = find(kind, from_).path
    target = out / f"{name.removesuffix('.yaml')}.yaml"
    if target.exists() and not force:
        raise SpecError("NAME", str(target), "exists already; give --force to overwrite it")
    text = source.read_text()
    # The top-level name: line names the copy; everything else stays as the library has it.
    text, n = re.subn(r"^name:.*$", f"name: {target.stem}", text, count=1, flags=re.M)
    if n == 0:
        text = f"name: {target.stem}\n" + text
    header = f"# Copied from the library {kind} {from_} ({source.name}) by `grouser new`.\n"
    out.mkdir(parents=True, exist_ok=True)
    target.write_text(header + text)
    _load_kind(kind, str(target))
    console.print(f"wrote {target} (from {source}); check it with `grouser show {kind} {target} --json`",
                  soft_wrap=True)


@_command()
def schema(kind: Annotated[str, typer.Argument(help="scenario | vehicle | soil | study")],
           out: Annotated[Optional[Path], typer.Option("-o", "--out", help="write to FILE instead of stdout")] = None):
    """Print the JSON Schema of a KIND file, for editors' completion and checking.

    VS Code's YAML extension reads it from a first line `# yaml-language-server:
    $schema=scenario.schema.json`."""
    from .spec.schema import json_schema_text

    text = json_schema_text(kind)
    if out is None:
        typer.echo(text, nl=False)
        return
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text)
    console.print(f"wrote {out}")


@_command()
def channels(scenario: Annotated[str, typer.Argument(help="scenario YAML file or library name")],
             track_model: Annotated[Optional[str], typer.Option(
                 "--track-model", help="wheeled | m1 | m2 | m3 | massless | band | partial | segmented; the step becomes auto unless --dt is given")] = None,
             dt: Annotated[Optional[str], typer.Option("--dt", help="integration step, e.g. '1 ms', or auto")] = None):
    """List the channels a run of SCENARIO records, one name a line."""
    import grouser

    spec = grouser.load_scenario(scenario, track_model=track_model, step=_step(dt, track_model))
    for n in grouser.channels(spec):
        typer.echo(n)


def _step(dt: str | None, track_model: str | None) -> str | None:
    """The step a command line asks for: --dt, else auto when --track-model switches the model
    (a scenario's own step was chosen for its own model), else the scenario's."""
    return dt if dt is not None else ("auto" if track_model is not None else None)


@_command()
def plot(result: Annotated[Path, typer.Argument(help="result.h5 or a run directory")],
         channel: Annotated[Optional[list[str]], typer.Argument(help="channels or globs; none: the overview")] = None,
         out: Annotated[Optional[Path], typer.Option("-o", "--out", help="PNG file [default: beside RESULT]")] = None,
         sinkage_map: Annotated[bool, typer.Option("--sinkage-map", help="the soil's sinkage map (runs on soft soil)")] = False,
         panels: Annotated[str, typer.Option("--panels", help="group (by unit and channel family) | unit | channel | "
                                             "an explicit grouping 'chassis.pos.*;*.tensioner.travel' (';' between panels)")] = "group"):
    """Plot channels of a saved result (panels by unit and channel family, or --panels), the
    overview dashboard, or the sinkage map."""
    from .analysis.plot import PANELS, plot_channels, plot_overview, plot_sinkage_map
    from .results.result import load_result

    res = load_result(result)
    base = result if result.is_dir() else result.parent
    if sinkage_map:
        if channel:
            raise SpecError("channels", channel, "give either channels or --sinkage-map")
        if res.soil is None:
            raise SpecError("result", str(result), "has no sinkage map: it was not run on soft soil (terrain.soil)")
        path = plot_sinkage_map(res, out or base / "sinkage_map.png")
    elif not channel and panels in PANELS:
        path = plot_overview(res, out or base / "overview.png")
    else:
        try:
            path = plot_channels(res, channel or [], out or base / "plot.png", panels=panels)
        except KeyError as exc:
            raise SpecError("channels", None, exc.args[0]) from None
    console.print(f"wrote {path}")


@_command()
def animate(result: Annotated[Path, typer.Argument(help="result.h5 or a run directory")],
            out: Annotated[Optional[Path], typer.Option("-o", "--out", help=".gif or .mp4 file [default: animation.gif beside RESULT]")] = None,
            fps: Annotated[int, typer.Option(min=1, max=50, help="frames per second")] = 20,
            speed: Annotated[float, typer.Option(min=0.01, help="playback speed, times real time")] = 1.0,
            max_frames: Annotated[int, typer.Option(min=2, help="at most this many frames (a run that needs "
                                                    "more plays faster than --speed; the title says how fast)")] = 300):
    """Animate a saved result in the hull's frame (side and top views), at real time unless
    --speed says otherwise, as a GIF or (where ffmpeg is available) an MP4."""
    from .analysis.animate import animate as _animate
    from .results.result import load_result

    res = load_result(result)
    base = result if result.is_dir() else result.parent
    path = _animate(res, out or base / "animation.gif", fps=fps, max_frames=max_frames, speed=speed)
    console.print(f"wrote {path}")


# (key, header, format): short headers keep the table inside 80 columns.
_BENCH_COLUMNS = (("case", "case", "{}"), ("vehicle", "vehicle", "{}"), ("track_model", "model", "{}"),
                  ("terrain", "terrain", "{}"), ("dt", "dt", "{:.3g}"), ("sim_time", "sim", "{:.3g}"),
                  ("wall_time", "wall", "{:.3g}"), ("rtf", "rtf", "{:.3g}"), ("us_per_step", "µs/step", "{:.3g}"),
                  ("setup_time", "setup", "{:.2g}"), ("cold_start", "cold", "{:.3g}"),
                  ("warm_start", "2nd", "{:.3g}"))


@_command()
def bench(case: Annotated[Optional[list[str]], typer.Argument(help="cases to run [default: all]")] = None,
          as_json: Annotated[bool, typer.Option("--json", help="print a JSON list")] = False,
          repeats: Annotated[int, typer.Option(min=1, help="timed runs per case (median reported)")] = 5,
          cold: Annotated[bool, typer.Option("--cold", help="also time a first run with an empty kernel cache")] = False):
    """Time the benchmark cases; rtf = wall_time / sim_time (below 1: faster than real time).

    wall is the stepping's wall time after JIT warm-up (median); setup (build, placing on the
    ground, settling) is paid once per run; with --cold, cold is a new user's first run (a fresh
    process compiling the kernels the case reaches) and 2nd their second (loading them), each the
    whole process: import, build, settle and stepping."""
    from .bench import run_bench

    rows = run_bench(case or None, repeats=repeats, cold=cold)
    if as_json:
        typer.echo(json.dumps(rows, indent=2))
        return
    table = Table(title="grouser bench: median of timed runs; times in s; rtf = wall / sim",
                  box=None, padding=(0, 1, 0, 0), pad_edge=False)
    for key, header, _ in _BENCH_COLUMNS:
        numeric = key not in ("case", "vehicle", "track_model", "terrain")
        # Case names stay whole; other columns give way on a narrow terminal.
        table.add_column(header, justify="right" if numeric else "left", overflow="fold",
                         no_wrap=key == "case")
    timed = [r for r in rows if "us_per_step" in r]
    for row in timed:
        table.add_row(*[fmt.format(row[key]) if key in row else "" for key, _, fmt in _BENCH_COLUMNS])
    if timed:
        console.print(table)
    # The real-time and overhead cases measure other things: each as a line of its own numbers.
    for row in rows:
        if "us_per_step" not in row:
            shown = {k: v for k, v in row.items() if k != "case" and isinstance(v, (int, float, str))}
            console.print(f"[bold]{row['case']}[/] " + "  ".join(
                f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in shown.items()))


@_command()
def demo(out: Annotated[Path, typer.Option("-o", "--out", help="output directory")] = Path("out/demo")):
    """Run the library's demo scenario; write the run files, overview.png and animation.gif."""
    import grouser
    from .analysis.animate import animate as _animate
    from .analysis.plot import plot_overview

    result = _simulate_to(grouser.load_scenario("demo"), out)
    overview = plot_overview(result, out / "overview.png")
    gif = _animate(result, out / "animation.gif")
    console.print(f"[bold]overview[/] {overview}\n[bold]animation[/] {gif}")
    rtf = result.stats.get("rtf")
    if isinstance(rtf, (int, float)) and rtf > 0:
        console.print(f"stepping real-time factor {rtf:.3g} ({_speed(rtf)}; set-up not counted)")


@_command()
def sweep(study: Annotated[str, typer.Argument(help="study YAML file or library name (grouser list studies)")],
          out: Annotated[Optional[Path], typer.Option("-o", "--out", help="result file [default: out/<study>.h5]")] = None,
          scheduler: Annotated[Optional[str], typer.Option("--scheduler", help="a running dask scheduler, tcp://HOST:PORT [default: a local cluster]")] = None,
          serial: Annotated[bool, typer.Option("--serial", help="run the samples one after another in this process")] = False,
          workers: Annotated[Optional[int], typer.Option("--workers", min=1, help="local worker processes [default: one per core]")] = None,
          plot_: Annotated[Optional[list[str]], typer.Option("--plot", help="write CHANNEL's envelope as OUT.CHANNEL.png (repeatable)")] = None,
          set_: Annotated[Optional[list[str]], typer.Option("--set", help="override a study field, e.g. design.samples=25 (repeatable)")] = None,
          max_samples: Annotated[Optional[int], typer.Option("--max-samples", min=1, help="compute at most N missing samples, then stop")] = None,
          retry_failed: Annotated[bool, typer.Option("--retry-failed", help="compute the failed samples again")] = False):
    """Run a study: each missing sample of STUDY as a dask task, reduced to scalars and envelopes
    in one HDF5 file. Run it again after an interruption to compute only the rest."""
    from .spec.io import parse_assignment
    from .study import load_study, load_study_result, plot_envelopes, run_study

    if serial and scheduler:
        raise SpecError("--serial", None, "give --serial or --scheduler, not both")
    spec = load_study(study, overrides=dict(parse_assignment(s) for s in set_ or []) or None)
    envelopes = spec.plan().envelopes
    for ch in plot_ or []:
        if ch not in envelopes:
            raise SpecError("--plot", ch, f"not an envelope of this study; it keeps {', '.join(envelopes) or 'none'}")
    out = out or Path("out") / f"{Path(study).stem}.h5"
    try:
        res = run_study(spec, out, scheduler="serial" if serial else scheduler, workers=workers,
                        max_new_samples=max_samples, retry_failed=retry_failed)
    except KeyboardInterrupt:
        saved = load_study_result(out)
        _fail(f"interrupted: {int(saved.done.sum()) + len(saved.failed)} of {len(saved)} samples are saved "
              f"in {out}; run the same command again to compute the rest", 130)
    _print_study(res, out)
    for ch in plot_ or []:
        console.print(f"wrote {plot_envelopes(res, ch, out.with_name(f'{out.stem}.{ch}.png'))}")
    if len(res.failed) == len(res) and len(res):
        raise typer.Exit(1)


@_command()
def mobility(vehicle: Annotated[str, typer.Argument(help="library vehicle or vehicle YAML file")],
             test: Annotated[str, typer.Option("--test", help="drawbar_pull | gradeability | motion_resistance | side_slope | step | gap")],
             soil: Annotated[Optional[str], typer.Option("--soil", help="library soil or soil file (all tests but step and gap)")] = None,
             out: Annotated[Optional[Path], typer.Option("-o", "--out", help="output directory [default: out/mobility/<vehicle>]")] = None,
             track_model: Annotated[str, typer.Option("--track-model", help="massless | band | segmented")] = "massless",
             workers: Annotated[Optional[int], typer.Option("--workers", min=1, help="processes for the points of a sweep")] = None,
             dt: Annotated[Optional[str], typer.Option("--dt", help="step, e.g. '5 ms' [default: the model's stable step, at most 5 ms]")] = None):
    """A standard mobility test of VEHICLE: a CSV table, a plot and Wong's closed form beside the
    simulation where one exists (grouser.mobility)."""
    from .mobility import TESTS, run_test, write
    from .spec.units import to_si

    if test not in TESTS:
        raise SpecError("--test", test, f"one of {', '.join(TESTS)}")
    step = None
    if dt is not None:
        try:
            step = to_si(dt, "s")
        except Exception:
            raise SpecError("--dt", dt, "a time such as '5 ms' or 0.005") from None
    res = run_test(vehicle, test, soil=soil, track_model=track_model, workers=workers, step=step)
    out = out or Path("out") / "mobility" / Path(vehicle).stem
    paths = write(res, out)
    for k, v in res.summary.items():
        if not isinstance(v, (list, dict)):
            console.print(f"{k}: {v:.4g}" if isinstance(v, float) else f"{k}: {v}")
    for p in paths.values():
        console.print(f"wrote {p}")


@_command()
def compare(scenario: Annotated[str, typer.Argument(help="scenario YAML file or library name")],
            models: Annotated[str, typer.Option("--models", help="comma-separated track models, e.g. wheeled,massless,band,partial,segmented")] = "massless,band,partial,segmented",
            out: Annotated[Optional[Path], typer.Option("-o", "--out", help="output directory [default: out/compare/<scenario>]")] = None):
    """Run SCENARIO on each track model (each at its auto step) and write one table
    (DIR/compare.csv, DIR/compare.md) and one figure (DIR/compare.png): parked road-wheel loads,
    mean speed, rms pitch and vertical acceleration, track tension, real-time factor."""
    from .analysis.compare import COLUMNS, compare as run_compare, parse_models, write
    from .results.rundir import check_out_dir

    names = parse_models(models)
    out = check_out_dir(out or Path("out") / "compare" / Path(scenario).stem)
    cmp = run_compare(scenario, names, progress=lambda m, i, n: console.print(f"[{i + 1}/{n}] {m}"))
    paths = write(cmp, out)
    table = Table(*[f"{h} [{u}]" if u else h for _, h, u, _ in COLUMNS])
    for r in cmp.rows:
        table.add_row(*[("-" if isinstance(r[k], float) and r[k] != r[k] else fmt.format(r[k])) for k, _, _, fmt in COLUMNS])
    console.print(table)
    for p in paths.values():
        console.print(f"wrote {p}")


def _print_study(res, out: Path) -> None:
    """The scalars' summary table, the failures, and where the study is."""
    n_done, failed = int(res.done.sum()), res.failed
    workers = {res.worker[i] for i in res.ran} - {""}
    console.print(f"[bold]{escape(res.name)}[/]: {n_done} done, {len(failed)} failed of {len(res)} samples; "
                  f"this run computed {len(res.ran)} in {res.elapsed:.3g} s on {len(workers)} worker(s)")
    summary = res.summary()
    nominal = any(math.isfinite(row["nominal"]) for row in summary.values())
    table = Table(box=None, padding=(0, 1, 0, 0), pad_edge=False)
    for header in ("scalar", "n", "mean", "std", "min", "max") + (("nominal",) if nominal else ()):
        table.add_column(header, justify="left" if header == "scalar" else "right")
    for name, row in summary.items():
        cells = [f"{row[k]:.6g}" for k in ("mean", "std", "min", "max") + (("nominal",) if nominal else ())]
        table.add_row(name, str(row["n"]), *cells)
    if summary:
        console.print(table)
    for i, message in list(failed.items())[:5]:
        console.print(f"[yellow]sample {i} failed:[/] {escape(message.strip().splitlines()[-1])}", soft_wrap=True)
    if len(failed) > 5:
        console.print(f"[yellow]... and {len(failed) - 5} more (StudyResult.failed)[/]")
    console.print(f"wrote {out}")


@_command()
def report(out: Annotated[Path, typer.Option("-o", "--out", help="report directory")] = Path("out/report"),
           quick: Annotated[bool, typer.Option("--quick", help="shorten every run (smoke test; numbers not for reading)")] = False,
           only: Annotated[Optional[str], typer.Option("--only", help="experiments or seeds, comma-separated: seed000,seed002_lhs")] = None,
           serial: Annotated[bool, typer.Option("--serial", help="run the study's samples in this process (default with --quick)")] = False,
           track_model: Annotated[Optional[str], typer.Option(
               "--track-model", help="run every page's scenarios on this track model, at step auto")] = None):
    """Run the seed papers' experiments and write an HTML report: DIR/index.html and one page per
    experiment with the paper's claim, our number, the verdict, figures and the scenario files."""
    from .report import VERDICTS, build_report, select

    chosen = select([s for s in only.split(",") if s.strip()] if only else None)
    with Progress(TextColumn("report"), BarColumn(), TextColumn("{task.completed}/{task.total} pages"),
                  TextColumn("{task.fields[key]}"), console=console, transient=True) as bar:
        task = bar.add_task("report", total=len(chosen), key="")
        if track_model is not None:
            from .track.registry import track_model as _known

            _known(track_model)            # a SpecError naming the allowed before any page runs
        pages = build_report(out, quick=quick, only=[e.key for e in chosen], track_model=track_model,
                             scheduler="serial" if serial or quick else None,
                             log=lambda text: bar.console.print(text, soft_wrap=True),
                             on_start=lambda i, n, exp: bar.update(task, completed=i - 1, key=exp.key))
        bar.update(task, completed=len(chosen))
    table = Table(box=None, padding=(0, 1, 0, 0), pad_edge=False)
    for header in ("page", *VERDICTS, "wall [s]"):
        table.add_column(header, justify="left" if header == "page" else "right")
    for p in pages:
        counts = p.counts()
        table.add_row(p.key + (" [red](error)[/]" if p.error else ""), *[str(counts[v]) for v in VERDICTS],
                      f"{p.wall_time:.3g}")
    console.print(table)
    console.print(f"wrote {out / 'index.html'}")
    if any(p.error for p in pages):
        raise typer.Exit(1)


@_command()
def drive(scenario: Annotated[str, typer.Argument(help="scenario YAML file or library name")],
          host: Annotated[str, typer.Option(help="address to serve on (loopback by default)")] = "127.0.0.1",
          port: Annotated[int, typer.Option(min=1, max=65535, help="port to serve on")] = 8765,
          no_open: Annotated[bool, typer.Option("--no-open", help="do not open a browser")] = False,
          out: Annotated[Path, typer.Option("-o", "--out", help="directory the drive's Result is saved in")] = Path("out/drive"),
          priority: Annotated[Optional[int], typer.Option("--priority", help="pace the drive under SCHED_FIFO at this priority (1-99; needs root or CAP_SYS_NICE)")] = None):
    """Drive SCENARIO in real time from a browser: the operator's console (3-D view, cameras, controls)."""
    import grouser
    from .console.server import serve
    from .console.sources import LiveSource
    from .sim.realtime import check_priority

    check_priority(priority)
    source = LiveSource(grouser.load_scenario(scenario), record_dir=out)
    serve(source, host=host, port=port, open_browser=not no_open, print_fn=lambda u: console.print(f"console: {u}"),
          priority=priority)
    if source.saved:
        console.print(f"wrote {source.saved}")


@_command()
def view(result: Annotated[Path, typer.Argument(help="result.h5 or a run directory")],
         host: Annotated[str, typer.Option(help="address to serve on (loopback by default)")] = "127.0.0.1",
         port: Annotated[int, typer.Option(min=1, max=65535, help="port to serve on")] = 8765,
         no_open: Annotated[bool, typer.Option("--no-open", help="do not open a browser")] = False):
    """Replay a saved result in the console page: play, pause, speed and a timeline to scrub."""
    from .console.server import serve
    from .console.sources import ReplaySource
    from .results.result import load_result

    res = load_result(result)
    if not res.poses:
        raise SpecError("result", str(result), "a result with body poses (saved by grouser run or drive)")
    serve(ReplaySource(res), host=host, port=port, open_browser=not no_open,
          print_fn=lambda u: console.print(f"console: {u}"))


def _seconds(value: str | None, field: str) -> float | None:
    from .spec.units import to_si

    if value is None:
        return None
    try:
        v = to_si(value, "s")
    except ValueError as exc:
        raise SpecError(field, value, f"a time, e.g. '1 ms' ({exc})") from None
    if not (math.isfinite(v) and v > 0):
        raise SpecError(field, value, "a time > 0")
    return v


def _names(text: str | None) -> list[str] | None:
    return [n.strip() for n in text.split(",") if n.strip()] if text else None


@_command()
def realtime(scenario: Annotated[str, typer.Argument(help="scenario YAML file or library name")],
             period: Annotated[str, typer.Option("--period", help="frame period, e.g. '1 ms'")] = "1 ms",
             duration: Annotated[Optional[str], typer.Option("--duration", help="simulated time to run [default: the scenario's]")] = None,
             udp: Annotated[Optional[int], typer.Option("--udp", help="UDP port to listen on for input packets (hil/udp.py)")] = None,
             send: Annotated[Optional[str], typer.Option("--send", help="HOST:PORT to send output packets to")] = None,
             inputs: Annotated[Optional[str], typer.Option("--inputs", help="input names in packet order, comma-separated [default: the scenario's io.inputs]")] = None,
             outputs: Annotated[Optional[str], typer.Option("--outputs", help="output channels in packet order, comma-separated [default: io.outputs]")] = None,
             host: Annotated[str, typer.Option("--host", help="address to listen on")] = "127.0.0.1",
             out: Annotated[Optional[Path], typer.Option("-o", "--out", help="output directory [default: out/<scenario>]")] = None,
             set_: Annotated[Optional[list[str]], typer.Option("--set", help="override key=value (repeatable)")] = None,
             track_model: Annotated[Optional[str], typer.Option("--track-model", help="wheeled | m1 | m2 | m3 | massless | band | partial | segmented")] = None,
             dt: Annotated[Optional[str], typer.Option("--dt", help="integration step, e.g. '0.1 ms'")] = None,
             priority: Annotated[Optional[int], typer.Option("--priority", help="run the loop under SCHED_FIFO at this priority (1-99; needs root or CAP_SYS_NICE)")] = None,
             as_json: Annotated[bool, typer.Option("--json", help="last line of stdout: the stats as one JSON object")] = False):
    """Run SCENARIO paced to the wall clock, frame by frame (soft real time, sim/realtime.py);
    optionally exchange UDP packets with hardware or another program each frame. Prints the
    frames, overruns, lateness p50/p99/max (s) and rtf; writes the run directory like `run`
    (Ctrl-C stops the loop and still writes it)."""
    import grouser
    from .results.io import write_run_dir
    from .sim.realtime import check_priority, run_realtime
    from .spec.io import parse_assignment

    check_priority(priority)
    period_s = _seconds(period, "--period")
    duration_s = _seconds(duration, "--duration")
    if send is not None and udp is None:
        raise SpecError("--send", send, "--send goes with --udp LISTEN_PORT")
    overrides = dict(parse_assignment(s) for s in set_ or [])
    spec = grouser.load_scenario(scenario, overrides=overrides or None, track_model=track_model,
                                 duration=duration_s, step=dt)
    console.print(f"building {spec.name} ({spec.track_model}, step {spec.step:g} s) ...", style="dim")
    try:
        sim = grouser.Simulation(spec)
    except KeyboardInterrupt:
        _fail("interrupted while building and settling: nothing ran, nothing written", 130)
    link = None
    if udp is not None:
        from .hil.udp import UdpLink, check_port, parse_address

        link = UdpLink(sim, (host, check_port(udp)), parse_address(send) if send else None,
                       _names(inputs), _names(outputs))
        console.print(f"UDP: listening on {host}:{link.port} for {', '.join(link.inputs)}; "
                      f"sending {', '.join(link.outputs)} to {send or 'nobody'}", soft_wrap=True)
    # Warm the kernel's dispatch up before the clock starts.
    state = sim.save_state()
    sim.advance(1)
    sim.peek()
    sim.restore_state(state)
    live = _RealtimeStatus(spec.duration if duration_s is None else duration_s)
    try:
        with live:
            stats = run_realtime(sim, period_s, duration_s, link=link, status=live, priority=priority)
    finally:
        if link is not None:
            link.close()
    result = sim.result()
    result.stats["realtime"] = stats
    paths = write_run_dir(result, out or Path("out") / Path(scenario).stem)
    table = Table(show_header=False, box=None, pad_edge=False)
    table.add_column(style="bold")
    table.add_column()
    for title, value in _realtime_rows(stats):
        table.add_row(title, value)
    for kind, path in paths.items():
        table.add_row(kind, str(path))
    console.print(table)
    if as_json:
        typer.echo(json.dumps(stats))
    if stats["interrupted"]:
        raise typer.Exit(130)


def _realtime_rows(stats: dict) -> list[tuple[str, str]]:
    ms = lambda v: f"{1e3 * v:.3f} ms"
    rows = [("frames", f"{stats['frames']} of {ms(stats['period'])}"),
            ("overruns", _overruns_text(stats)),
            ("lateness p50 / p99 / max", f"{ms(stats['lateness_p50'])} / {ms(stats['lateness_p99'])} / {ms(stats['lateness_max'])}"),
            ("compute p50 / p99 / max", f"{ms(stats['compute_p50'])} / {ms(stats['compute_p99'])} / {ms(stats['compute_max'])}"),
            ("achieved ratio (wall / sim)", f"{stats['rtf']:.4f}"),
            ("load average (1 min)", f"{stats['load_average']:.2f}")]
    if stats.get("steal") is not None:
        rows.append(("CPU stolen by the hypervisor", f"{stats['steal']:.3f} s (all CPUs)"))
    if "scheduling" in stats:
        rows.append(("scheduling", stats["scheduling"]))
    if "udp" in stats:
        rows.append(("udp", ", ".join(f"{k} {v}" for k, v in stats["udp"].items())))
    if stats.get("interrupted"):
        rows.append(("interrupted", "Ctrl-C"))
    return rows


def _overruns_text(stats: dict) -> str:
    n, machine = stats["overruns"], stats.get("overruns_platform")
    if not n or machine is None:
        return str(n)
    return (f"{n} ({machine} the machine's: the frame's work fitted its period in CPU time, "
            f"the core was taken from it)")


class _RealtimeStatus:
    """The live status line of ``grouser realtime`` (rich), redrawn from the loop's slack."""

    def __init__(self, total: float):
        from rich.live import Live

        self.total = total
        self.live = Live(console=console, auto_refresh=False, transient=True)

    def __call__(self, s: dict) -> None:
        ms = 1e3
        self.live.update(f"[bold]{s['sim_time']:.1f}[/] / {self.total:.4g} s  frames {s['frames']}  "
                         f"overruns [{'red' if s['overruns'] else 'green'}]{s['overruns']}[/]  "
                         f"lateness p99 {ms * s['lateness_p99']:.3f} ms  max {ms * s['lateness_max']:.3f} ms  "
                         f"compute p99 {ms * s['compute_p99']:.3f} ms  ratio {s['rtf']:.3f}", refresh=True)

    def __enter__(self):
        self.live.start()
        return self

    def __exit__(self, *exc):
        self.live.stop()


@_command()
def fmu(scenario: Annotated[str, typer.Argument(help="scenario YAML file or library name")],
        out: Annotated[Path, typer.Option("-o", "--out", help="the FMU file to write (.fmu)")],
        inputs: Annotated[Optional[str], typer.Option("--inputs", help="FMU inputs, comma-separated [default: io.inputs, else every input the model takes]")] = None,
        outputs: Annotated[Optional[str], typer.Option("--outputs", help="FMU outputs (channels), comma-separated [default: io.outputs]")] = None,
        parameter: Annotated[Optional[list[str]], typer.Option("--parameter", help="a scenario spec path to expose as an FMU parameter, e.g. vehicle.hull.mass (repeatable)")] = None,
        set_: Annotated[Optional[list[str]], typer.Option("--set", help="override key=value (repeatable)")] = None,
        track_model: Annotated[Optional[str], typer.Option("--track-model", help="wheeled | m1 | m2 | m3 | massless | band | partial | segmented")] = None,
        dt: Annotated[Optional[str], typer.Option("--dt", help="integration step, e.g. '1 ms'")] = None):
    """Build an FMI 2.0 co-simulation FMU of SCENARIO (pythonfmu; hil/fmu.py). It runs in a
    Python that has grouser installed, as every pythonfmu FMU needs."""
    import grouser
    from .hil.fmu import build_fmu
    from .spec.io import parse_assignment

    overrides = dict(parse_assignment(s) for s in set_ or [])
    spec = grouser.load_scenario(scenario, overrides=overrides or None, track_model=track_model, step=dt)
    path = build_fmu(spec, out, _names(inputs), _names(outputs), parameter or ())
    console.print(f"wrote {path}")


def main() -> None:
    """Entry point for ``python -m grouser.cli``."""
    app(prog_name="grouser")


if __name__ == "__main__":
    main()
