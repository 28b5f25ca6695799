"""Time-history plots of a Result: chosen channels in panels by unit and channel family, the
overview dashboard (wheel loads as heat maps) and the sinkage map of a run on soft soil.

Figures are made with matplotlib's object API (``matplotlib.figure.Figure``, rendered by Agg), not
pyplot: nothing global is touched, no window opens, and plotting works on a headless machine.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from ..errors import SpecError
from ..results.channels import common_suffix, expand
from ..results.io import atomic_path
from ..results.result import Result
from .labels import axis_label, display_unit, quantity, relabel

DPI = 100
# Legends with more entries than this go outside the axes.
_LEGEND_INSIDE = 3


def save_figure(fig: Figure, out, fmt: str) -> Path:
    """Write ``fig`` to ``out`` atomically in format ``fmt`` ('png', 'svg', ...)."""
    with atomic_path(out) as tmp:
        fig.savefig(tmp, format=fmt, dpi=DPI)
    return Path(out)


#: Ways ``plot_channels`` splits channels into panels (``--panels``), besides an explicit grouping.
PANELS = ("group", "unit", "channel")


def channel_group(name: str) -> str:
    """The family a channel belongs to, for panels: its name without the side, the numbers of
    repeated parts and an axis letter. ``left.roadwheel3.load`` -> ``roadwheel.load``,
    ``chassis.pos.z`` -> ``chassis.pos``, ``right.tensioner.travel`` -> ``tensioner.travel``."""
    parts = name.split(".")
    if parts[0] in ("left", "right") and len(parts) > 1:
        parts = parts[1:]
    if parts[-1] in ("x", "y", "z") and len(parts) > 1:
        parts = parts[:-1]
    return ".".join(p.rstrip("0123456789") or p for p in parts)


def split_panels(result: Result, names: list[str], panels: str = "group") -> list[list[str]]:
    """``names`` split into panels, in the order their first channel appears. ``panels``: 'group'
    (one panel per unit and channel family: metres of hull height apart from metres of tensioner
    travel), 'unit' (one per unit), 'channel' (one each), or an explicit grouping, panels
    separated by ';' and channels or globs within a panel by ',' (``'chassis.pos.*;*.travel'``;
    then ``names`` adds panels by group for channels not named there). A panel mixing units is a
    SpecError."""
    if panels == "channel":
        return [[n] for n in names]
    if panels in ("group", "unit"):
        out: dict = {}
        for n in names:
            key = result.units[n] if panels == "unit" else (result.units[n], channel_group(n))
            out.setdefault(key, []).append(n)
        return list(out.values())
    chosen = [expand([p.strip() for p in panel.split(",") if p.strip()], result.channels)
              for panel in panels.split(";") if panel.strip()]
    if not chosen:
        raise SpecError("panels", panels, f"one of {', '.join(PANELS)}, or 'a,b;c' (panels split by ';')")
    for members in chosen:
        units = sorted({result.units[n] for n in members})
        if len(units) > 1:
            raise SpecError("panels", panels, f"one unit per panel; {', '.join(members)} mix {', '.join(units)}")
    named = {n for members in chosen for n in members}
    return chosen + split_panels(result, [n for n in names if n not in named], "group")


def panel_label(names: list[str], unit: str, what: str | None = None) -> str:
    """The y label of a panel of ``names`` in ``unit`` (the unit shown): ``what`` if given, else
    the one channel's name, or the names' common dotted suffix, or what the unit measures."""
    if what is None:
        what = names[0] if len(names) == 1 else (common_suffix(names) or quantity(unit))
    return axis_label(what, unit)


def draw_channels(ax, result: Result, names: list[str], scale: float | None = None, ylabel: str | None = None):
    """Plot ``names`` against time on ``ax``, with legend and labels. Values are shown in the
    unit ``labels.display_unit`` picks (degrees for radians, kN for large forces) unless ``scale``
    is given (then ``ylabel`` should say the unit)."""
    unit = result.units[names[0]] if names else ""
    shown = unit
    if scale is None:
        scale, shown = display_unit(unit, np.concatenate([result[n] for n in names]) if names else None)
    for n in names:
        ax.plot(result.time, result[n] * scale, label=n, linewidth=1.2)
    ax.set_ylabel(relabel(ylabel) if ylabel is not None else panel_label(names, shown))
    ax.grid(True, alpha=0.3)
    if len(names) > _LEGEND_INSIDE:
        # Many curves fill the axes: the legend goes beside them, where it hides nothing.
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="x-small", borderaxespad=0,
                  ncol=1 + len(names) // 12)
    elif len(names) > 1:
        ax.legend(loc="best", fontsize="small")


def plot_channels(result: Result, channels, out_png, title: str | None = None, panels: str = "group") -> Path:
    """Channels (names or globs such as ``left.roadwheel*.pos.z``) against time on a shared time
    axis, split into panels by ``panels`` (``split_panels``: 'group', 'unit', 'channel' or an
    explicit 'a,b;c'). Returns the path written. Unknown channels raise KeyError."""
    names = expand([channels] if isinstance(channels, str) else list(channels or []), result.channels)
    groups = split_panels(result, names, panels)
    if not groups:
        raise SpecError("channels", None, "no channels to plot: name channels or globs, or --panels 'a,b;c'")
    fig = Figure(figsize=(10, 0.9 + 2.4 * len(groups)), layout="constrained")
    axes = fig.subplots(len(groups), 1, sharex=True, squeeze=False)[:, 0]
    for ax, members in zip(axes, groups):
        draw_channels(ax, result, members)
    axes[-1].set_xlabel(axis_label("time", "s"))
    fig.suptitle(title or run_title(result))
    return save_figure(fig, out_png, "png")


# Dashboard panels, each a list of alternatives (title, channel globs, scale, y label): the first
# whose channels were recorded is drawn (a massless track has no tensioner). Angles in degrees.
_OVERVIEW = (
    [("speed: hull and tracks", ["chassis.vel.x", "*.track.speed"], 1.0, "speed [m/s]")],
    [("pitch and roll", ["chassis.pitch", "chassis.roll"], 180 / np.pi, "angle [deg]")],
    [("vertical acceleration", ["chassis.acc.z"], 1.0, "acceleration [m/s^2]")],
    [("sprocket torques", ["*.sprocket.torque"], 1e-3, "torque [kN m]")],
    [("slip", ["*.slip"], 1.0, "slip [1]")],
    [("tensioner forces", ["*.tensioner.force"], 1e-3, "force [kN]"),
     ("sprocket speeds", ["*.sprocket.speed"], 1.0, "angular speed [rad/s]")],
)
_LOADS = "roadwheel*.load"


def plot_overview(result: Result, out_png) -> Path:
    """The demo dashboard: hull and track speeds, pitch/roll, vertical acceleration, sprocket
    torques, slip, tensioner forces (or sprocket speeds), the path, and the road wheel loads of
    each side as a heat map (wheel by time, kN) rather than overlaid curves."""
    fig = Figure(figsize=(13, 11), layout="constrained")
    grid = fig.add_gridspec(5, 2, height_ratios=[1, 1, 1, 1, 1.1])
    axes = [fig.add_subplot(grid[r, c]) for r in range(3) for c in range(2)]
    loads = [fig.add_subplot(grid[3, 0]), fig.add_subplot(grid[3, 1])]
    path_ax = fig.add_subplot(grid[4, :])
    for ax, choices in zip(axes, _OVERVIEW):
        for title, patterns, scale, ylabel in choices:
            names = expand(patterns, result.channels, strict=False)
            if names:
                break
        ax.set_title(title, fontsize="medium")
        if names:
            draw_channels(ax, result, names, scale, ylabel)
        else:
            _not_recorded(ax, patterns)
        ax.set_xlabel(axis_label("time", "s"))
    draw_wheel_loads(fig, loads, result)
    _draw_path(path_ax, result)
    fig.suptitle(run_title(result))
    return save_figure(fig, out_png, "png")


def draw_wheel_loads(fig, axes, result: Result) -> None:
    """Road wheel loads as heat maps, one per side on ``axes`` (two axes): wheel (front to rear)
    by time, colour the load in kN on one shared scale. Five overlaid curves are unreadable;
    a heat map shows which wheel carries what, when, at a glance."""
    sides = [(s, expand([f"{s}.{_LOADS}"], result.channels, strict=False)) for s in ("left", "right")]
    sides = [(s, n) for s, n in sides if n]
    if not sides:
        for ax in axes:
            ax.set_title("road wheel loads", fontsize="medium")
            _not_recorded(ax, [_LOADS])
        return
    factor, unit = display_unit("N")
    # One colour scale for both sides, over the loads' range: the differences between wheels are
    # what the map is for (a wheel off the ground is the scale's dark end when any lifts).
    lo = max(0.0, min(float(np.nanmin(result[n])) for _, names in sides for n in names) * factor)
    top = max(float(np.nanmax(result[n])) for _, names in sides for n in names) * factor
    t = result.time
    dt = (t[1] - t[0]) if t.size > 1 else 1.0
    for ax, (side, names) in zip(axes, sides):
        loads = np.array([result[n] for n in names]) * factor
        im = ax.imshow(loads, aspect="auto", origin="upper", cmap="magma", vmin=lo, vmax=max(top, lo + 1e-9),
                       extent=(t[0] - dt / 2, t[-1] + dt / 2, len(names) + 0.5, 0.5), interpolation="nearest")
        ax.set_yticks(range(1, len(names) + 1), [n.split(".")[1].replace("roadwheel", "") for n in names])
        ax.set_ylabel("road wheel (front first)")
        ax.set_xlabel(axis_label("time", "s"))
        ax.set_title(f"road wheel loads, {side}", fontsize="medium")
        fig.colorbar(im, ax=ax, label=axis_label("load", unit), pad=0.01)
    for ax in axes[len(sides):]:
        ax.set_visible(False)


def sinkage_extent(result: Result, margin: float = 0.5) -> tuple[float, float, float, float]:
    """(x0, x1, y0, y1) m of the sinkage map worth drawing: the cells the tracks pressed (z_u > 0)
    and the hull's path, ``margin`` m around them, within the map."""
    soil = result.soil
    x, y = soil["x"], soil["y"]
    dx = x[1] - x[0] if x.size > 1 else 1.0
    dy = y[1] - y[0] if y.size > 1 else 1.0
    full = (x[0] - dx / 2, x[-1] + dx / 2, y[0] - dy / 2, y[-1] + dy / 2)
    i, j = np.nonzero(soil["z_u"] > 0)
    px, py = list(x[i]), list(y[j])
    if "chassis" in result.poses:
        px += list(result.poses["chassis"][:, 0])
        py += list(result.poses["chassis"][:, 1])
    if not px:
        return full
    return (max(full[0], min(px) - margin), min(full[1], max(px) + margin),
            max(full[2], min(py) - margin), min(full[3], max(py) + margin))


def plot_sinkage_map(result: Result, out_png, title: str | None = None) -> Path:
    """The soil's memory at the end of a run on soft soil (``result.soil``, Madsen et al. 2010,
    section 5.2.1): the rut depth z_s and the deepest sinkage z_u of each cell (m, like the
    channels; top views) along the whole path driven, with the hull's path. The view is the
    pressed cells and the path (``sinkage_extent``), not the whole grid. Raises ValueError for
    a result without a sinkage map."""
    soil = result.soil
    if soil is None:
        raise ValueError("this result has no sinkage map: it was not run on soft soil (terrain.soil)")
    x, y = soil["x"], soil["y"]
    dx = x[1] - x[0] if x.size > 1 else 1.0
    dy = y[1] - y[0] if y.size > 1 else 1.0
    grid = (x[0] - dx / 2, x[-1] + dx / 2, y[0] - dy / 2, y[-1] + dy / 2)
    view = sinkage_extent(result)
    # Two top views stacked, each as tall as the view's aspect asks (within reason).
    aspect = (view[3] - view[2]) / max(view[1] - view[0], 1e-9)
    panel = min(5.0, max(1.6, 8.6 * aspect + 0.6))
    fig = Figure(figsize=(11, 1.0 + 2 * panel), layout="constrained")
    axes = fig.subplots(2, 1, sharex=True, sharey=True, squeeze=False)[:, 0]
    top = max(float(np.nanmax(soil["z_u"])), 1e-6)
    for ax, key, name in zip(axes, ("z_s", "z_u"), ("rut depth z_s", "deepest sinkage z_u")):
        im = ax.imshow(soil[key].T, origin="lower", extent=grid, aspect="equal", cmap="viridis",
                       interpolation="nearest", vmin=0.0, vmax=top)
        fig.colorbar(im, ax=ax, label=axis_label(name, "m"), shrink=0.9)
        if "chassis" in result.poses:
            path = result.poses["chassis"]
            ax.plot(path[:, 0], path[:, 1], color="w", linewidth=1.0, linestyle="--", label="hull reference")
            ax.legend(loc="upper right", fontsize="small")
        ax.set_ylabel(axis_label("y", "m"))
        ax.set_xlim(view[0], view[1])
        ax.set_ylim(view[2], view[3])
    axes[-1].set_xlabel(axis_label("x", "m"))
    fig.suptitle(title or f"sinkage map · {run_title(result)}")
    return save_figure(fig, out_png, "png")


def _draw_path(ax, result: Result) -> None:
    ax.set_title("path, top view", fontsize="medium")
    if "chassis" in result.poses:
        x, y = result.poses["chassis"][:, 0], result.poses["chassis"][:, 1]
    elif {"chassis.pos.x", "chassis.pos.y"} <= set(result.channels):
        x, y = result["chassis.pos.x"], result["chassis.pos.y"]
    else:
        _not_recorded(ax, ["chassis pose"])
        return
    ax.plot(x, y, color="C0", linewidth=1.5)
    ax.plot(x[:1], y[:1], "o", color="C2", label="start")
    ax.plot(x[-1:], y[-1:], "s", color="C3", label="end")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(axis_label("x", "m"))
    ax.set_ylabel(axis_label("y", "m"))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")


def _not_recorded(ax, patterns) -> None:
    ax.text(0.5, 0.5, f"not recorded: {', '.join(patterns)}", transform=ax.transAxes,
            ha="center", va="center", color="0.4")


def run_title(result: Result) -> str:
    """'m113 · massless · 10 s simulated · stepping 0.12 s (rtf 0.012) · 3.1 s in all' from meta
    and stats: rtf is the stepping's wall time over the simulated time; the total adds building,
    placing and settling."""
    parts = [str(result.meta[k]) for k in ("vehicle", "track_model") if result.meta.get(k)]
    s = result.stats
    wall, rtf = s.get("wall_time"), s.get("rtf")
    stepping = s.get("run_wall_time")
    text = [f"{result.duration:.3g} s simulated"]
    if isinstance(stepping, (int, float)) and isinstance(rtf, (int, float)):
        text.append(f"stepping {stepping:.3g} s (rtf {rtf:.3g})")
        if isinstance(wall, (int, float)):
            text.append(f"{wall:.3g} s in all")
    elif isinstance(wall, (int, float)) and isinstance(rtf, (int, float)):
        text.append(f"in {wall:.3g} s (rtf {rtf:.3g})")
    return " · ".join(parts + text)
