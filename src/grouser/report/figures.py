"""Figures and small signal measures the report pages share: time histories in the paper's style,
windows of a channel, the lag between two channels, and points carried by the hull."""
from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from ..analysis.labels import axis_label, relabel
from ..results.frames import to_world


def timeseries(result_or_list, channels, ylabel: str, title: str, scale: float = 1.0, marks=(),
               t_range=None) -> Figure:
    """One axes of ``channels`` against time, values times ``scale``. ``result_or_list``: a Result
    or [(label, Result)] to overlay runs (one channel each). ``marks``: times to draw as dotted
    vertical lines (events the paper names)."""
    fig = Figure(figsize=(9, 3.6), layout="constrained")
    ax = fig.subplots()
    if isinstance(result_or_list, list):
        for label, res in result_or_list:
            for ch in channels:
                ax.plot(res.time, res[ch] * scale, linewidth=1.0, label=label)
    else:
        for ch in channels:
            ax.plot(result_or_list.time, result_or_list[ch] * scale, linewidth=1.0, label=ch)
    for t in marks:
        ax.axvline(t, color="k", linestyle=":", linewidth=0.8)
    if t_range is not None:
        ax.set_xlim(*t_range)
    ax.set_xlabel(axis_label("time", "s"))
    # Units spelt as in every other figure (analysis/labels.py): 'slip [-]', 'torque [N·m]'.
    ax.set_ylabel(relabel(ylabel))
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    if len(ax.lines) > 1:
        ax.legend(loc="best", fontsize="x-small")
    return fig


def wheel_loads(result, title: str) -> Figure:
    """Road wheel loads as heat maps (wheel by time, one panel per side, kN on one colour scale):
    the report's figure for loads that overlaid curves would tangle (analysis/plot.py draws it)."""
    from ..analysis.plot import draw_wheel_loads

    sides = [s for s in ("left", "right") if any(n.startswith(f"{s}.roadwheel") and n.endswith(".load")
                                                 for n in result.channels)]
    fig = Figure(figsize=(9, 1.2 + 2.0 * max(1, len(sides))), layout="constrained")
    axes = fig.subplots(max(1, len(sides)), 1, sharex=True, squeeze=False)[:, 0]
    draw_wheel_loads(fig, list(axes), result)
    fig.suptitle(title)
    return fig


def window(time: np.ndarray, values: np.ndarray, t0: float, t1: float = math.inf) -> np.ndarray:
    """The values with t0 <= t <= t1."""
    return np.asarray(values)[(time >= t0 - 1e-9) & (time <= t1 + 1e-9)]


def mean_in(time, values, t0, t1=math.inf) -> float:
    v = window(time, values, t0, t1)
    return float(v.mean()) if v.size else math.nan


def rms(v) -> float:
    v = np.asarray(v, dtype=np.float64)
    return float(np.sqrt(np.mean(v * v))) if v.size else math.nan


def lag(time: np.ndarray, lead: np.ndarray, follow: np.ndarray, max_lag: float) -> float:
    """The delay (s, >= 0) by which ``follow`` repeats ``lead``: the maximum of their cross-
    correlation (means removed) over lags up to ``max_lag``."""
    dt = float(time[1] - time[0])
    a = np.asarray(lead, dtype=np.float64) - np.mean(lead)
    b = np.asarray(follow, dtype=np.float64) - np.mean(follow)
    best, best_k = -math.inf, 0
    for k in range(0, min(int(max_lag / dt), len(a) - 2) + 1):
        c = float(np.dot(a[:len(a) - k], b[k:])) / (len(a) - k)
        if c > best:
            best, best_k = c, k
    return best_k * dt


def settle_time(time: np.ndarray, values: np.ndarray, tol: float, t_end: float | None = None,
                ref: float | None = None) -> float:
    """The last time up to ``t_end`` that ``values`` is farther than ``tol`` from ``ref`` (default:
    its value at ``t_end``); the first sample's time if it never is."""
    t_end = time[-1] if t_end is None else t_end
    mask = time <= t_end + 1e-9
    t, v = time[mask], np.asarray(values)[mask]
    if t.size == 0:
        return math.nan
    off = np.flatnonzero(np.abs(v - (v[-1] if ref is None else ref)) > tol)
    return float(t[off[-1]]) if off.size else float(t[0])


def carried_point(result, point) -> np.ndarray:
    """(nt, 3) world path of a point fixed in the hull frame, ``point`` (x, y, z) m."""
    return to_world(result.poses["chassis"], np.asarray([point], dtype=np.float64))[:, 0, :]
