"""Fatigue damage of a load history: rainflow cycle counting, S-N curves and Miner's rule.

    cycles = rainflow_cycles(signal)                 (n, 3): range, mean, count (0.5 or 1.0)
    sn = SNCurve(C=1e12, m=3)                        Basquin N = C S^-m, S the cycle range
    miner_damage(signal, sn)                         Palmgren-Miner sum  D = sum_i n_i / N(S_i)
    channel_damage(result, "left.roadwheel1.load", sn, t_start=2.0)

- **Cycle counting**: rainflow counting as ASTM E1049-85 (reapproved 2011), section 5.4.4 (the
  three-point method with the residue counted as half cycles; worked example in Fig. 6). The
  counting is the ``rainflow`` package's (``rainflow.extract_cycles``): it is small, has no
  dependencies, is tested against that worked example, and its half-cycle bookkeeping at the ends
  of a history is easy to get subtly wrong in a hand-written version.
- **S-N curve**: Basquin's power law N = C S^(-m) (Basquin 1910), with S the cycle amplitude or
  range (``measure``), or a table of (S, N) points interpolated linearly in log S - log N. Cycles
  below an optional endurance limit do no damage. No mean-stress correction (Goodman, Gerber,
  SWT) is applied: the cycle means are returned for one to be applied outside.
- **Damage**: the Palmgren-Miner linear rule D = sum_i n_i / N_i (Palmgren 1924, Miner 1945);
  failure is expected near D = 1. Load sequence effects are ignored, as the rule does.

S and the signal share one unit, whatever the channel's (N, N m, Pa): the curve must be given in
that unit.
"""
from __future__ import annotations

import math
from typing import Literal

import numpy as np
import rainflow
from pydantic import Field, ValidationError, field_validator, model_validator

from ..errors import SpecError
from ..spec.base import Spec

__all__ = ["SNCurve", "channel_damage", "damage_summary", "miner_damage", "rainflow_cycles"]


class SNCurve(Spec):
    """An S-N (Woehler) curve: cycles to failure N as a function of the cycle's S.

    Give either Basquin's ``C`` and ``m`` (N = C S^-m) or ``points`` [[S, N], ...] with S strictly
    increasing and N strictly decreasing, interpolated linearly in log-log and extended beyond the
    table along its end segments. ``measure`` says whether S is the cycle range (peak to valley,
    the default) or its amplitude (half the range); ``endurance_limit`` (the same measure and unit)
    is the S below which a cycle does no damage. Bad values raise SpecError naming the field
    (``sn.points``).
    """

    C: float | None = Field(None, gt=0, description="Basquin coefficient in N = C S^-m: the cycles to failure at "
                                                    "S = 1 in S's unit (the channel's); give C and m, or points")
    m: float | None = Field(None, gt=0, description="Basquin exponent in N = C S^-m (minus the slope of log N "
                                                    "against log S), dimensionless")
    points: tuple[tuple[float, float], ...] | None = Field(
        None, description="table of (S, N), at least two, S strictly increasing and N strictly decreasing, both "
                          "positive; log-log linear between and beyond; give points or C and m")
    measure: Literal["amplitude", "range"] = Field(
        "range", description="what S is: range (default), a cycle's peak to valley, or amplitude, half of it")
    endurance_limit: float | None = Field(None, ge=0, description="S below which a cycle does no damage, in the "
                                                                  "same measure and unit; default none: every "
                                                                  "cycle counts")

    def __init__(self, **data):
        try:
            super().__init__(**data)
        except ValidationError as exc:
            from ..spec.io import validation_to_spec_error

            raise validation_to_spec_error(exc, "sn", data) from None

    @field_validator("points")
    @classmethod
    def _monotone(cls, pts):
        if pts is None:
            return pts
        s, n = np.array(pts, dtype=float).reshape(-1, 2).T
        if len(s) < 2:
            raise ValueError("at least two (S, N) points")
        if not (np.all(np.isfinite(s)) and np.all(np.isfinite(n)) and s.min() > 0 and n.min() > 0):
            raise ValueError("S and N must be finite and positive")
        if np.any(np.diff(s) <= 0) or np.any(np.diff(n) >= 0):
            raise ValueError(f"S must strictly increase and N strictly decrease down the table; "
                             f"got S {s.tolist()}, N {n.tolist()}")
        return pts

    @model_validator(mode="after")
    def _one_form(self):
        basquin = self.C is not None or self.m is not None
        if basquin and (self.C is None or self.m is None):
            raise ValueError("Basquin's law needs both C and m")
        if basquin == (self.points is not None):
            raise ValueError("give either C and m (Basquin) or points, not both or neither")
        return self

    @property
    def is_basquin(self) -> bool:
        return self.points is None

    def cycles_to_failure(self, s) -> np.ndarray:
        """N(S) for S in this curve's measure and unit (any shape); inf where S <= 0 or S is below
        the endurance limit."""
        s = np.asarray(s, dtype=np.float64)
        out = np.full(s.shape, np.inf)
        live = s > 0
        if self.endurance_limit is not None:
            live &= s >= self.endurance_limit
        if self.is_basquin:
            out[live] = self.C * s[live] ** (-self.m)
        else:
            log_s, log_n = np.log(np.array(self.points, dtype=np.float64)).T
            x = np.log(s[live])
            # Segment of each S, the end segments extended beyond the table.
            i = np.clip(np.searchsorted(log_s, x) - 1, 0, len(log_s) - 2)
            slope = (log_n[i + 1] - log_n[i]) / (log_s[i + 1] - log_s[i])
            out[live] = np.exp(log_n[i] + slope * (x - log_s[i]))
        return out

    def measure_of(self, ranges) -> np.ndarray:
        """S in this curve's measure from cycle ranges."""
        ranges = np.asarray(ranges, dtype=np.float64)
        return ranges if self.measure == "range" else 0.5 * ranges


def _signal(values, path: str = "signal") -> np.ndarray:
    # A finite 1-D float array, or a SpecError naming `path`.
    x = np.asarray(values, dtype=np.float64)
    if x.ndim != 1:
        raise SpecError(path, f"shape {x.shape}", "a 1-D array of samples")
    bad = int(np.count_nonzero(~np.isfinite(x)))
    if bad:
        raise SpecError(path, None, f"{bad} of {x.size} samples are NaN or infinite; "
                                    "cycle counting needs finite values (a diverged run?)")
    return x


def rainflow_cycles(signal) -> np.ndarray:
    """Rainflow cycles of a 1-D load history (ASTM E1049-85 section 5.4.4).

    Parameters
    ----------
    signal : (nt,) samples, in any unit; NaN or inf raises SpecError naming ``signal``.

    Returns
    -------
    (n, 3) array, a row a cycle in the order counted: range (peak to valley, the signal's unit),
    mean, count (1.0 for a full cycle, 0.5 for a half cycle). (0, 3) for fewer than two reversals.
    """
    x = _signal(signal)
    rows = [(rng, mean, count) for rng, mean, count, _, _ in rainflow.extract_cycles(x)]
    return np.array(rows, dtype=np.float64).reshape(-1, 3)


def _cycles(signal_or_cycles) -> np.ndarray:
    # A (n, 3) table passes through; anything 1-D is counted.
    arr = np.asarray(signal_or_cycles, dtype=np.float64)
    if arr.ndim == 2 and arr.shape[1] == 3:
        return arr
    return rainflow_cycles(arr)


def miner_damage(signal_or_cycles, sn: SNCurve) -> float:
    """Palmgren-Miner damage D = sum_i n_i / N(S_i) (1 = expected failure).

    ``signal_or_cycles`` is a 1-D load history (counted by ``rainflow_cycles``) or an (n, 3)
    table of range, mean, count from it; ``sn`` is in the signal's unit.
    """
    cyc = _cycles(signal_or_cycles)
    n_fail = sn.cycles_to_failure(sn.measure_of(cyc[:, 0]))
    return float(np.sum(cyc[:, 2] / n_fail))


def damage_summary(signal, sn: SNCurve) -> dict:
    """Damage and the cycle statistics behind it.

    Returns a dict: ``damage`` (Miner sum), ``cycles`` (full cycles counted, half cycles as 0.5),
    ``max_range`` (largest cycle range, the signal's unit; 0 if none) and ``equivalent_range``:
    for a Basquin curve the constant-amplitude range that, repeated ``cycles`` times, does the same
    damage, S_eq = (sum n_i S_i^m / sum n_i)^(1/m) over all counted cycles (the endurance limit
    not applied, as in a damage-equivalent load); None for a points table or no cycles.
    """
    cyc = _cycles(signal)
    ranges, counts = cyc[:, 0], cyc[:, 2]
    total = float(counts.sum())
    s_eq = None
    if sn.is_basquin and total > 0:
        s_eq = float((np.sum(counts * ranges ** sn.m) / total) ** (1.0 / sn.m))
    return {"damage": miner_damage(cyc, sn), "cycles": total,
            "max_range": float(ranges.max()) if len(ranges) else 0.0, "equivalent_range": s_eq}


def channel_damage(result, channel: str, sn: SNCurve, t_start: float | None = None,
                   t_end: float | None = None) -> dict:
    """``damage_summary`` of one channel of a grouser Result between ``t_start`` and ``t_end``
    (s, inclusive; default the whole run), plus ``channel``, ``t_start``, ``t_end``, ``samples``
    and ``life`` (s of the same loading to reach D = 1; inf for no damage).

    A channel not in ``result.channels`` raises SpecError naming it and the closest names.
    """
    from ..results.channels import suggest

    if channel not in result.channels:
        raise SpecError("channel", channel, suggest(channel, result.channels))
    t = result.time
    lo = t[0] if t_start is None else float(t_start)
    hi = t[-1] if t_end is None else float(t_end)
    window = (t >= lo) & (t <= hi)
    if np.count_nonzero(window) < 2:
        span = f"{float(t[0]):g}..{float(t[-1]):g} s"
        raise SpecError("t_start, t_end", (t_start, t_end),
                        f"a window holding at least two samples of {span}")
    summary = damage_summary(_signal(result[channel][window], channel), sn)
    duration = float(t[window][-1] - t[window][0])
    damage = summary["damage"]
    life = duration / damage if damage > 0 else math.inf
    return {"channel": channel, "t_start": float(t[window][0]), "t_end": float(t[window][-1]),
            "samples": int(np.count_nonzero(window)), **summary, "life": life}
