"""Time tables the kernels read: (time, value) rows, linearly interpolated and held constant
beyond their ends (driver inputs, the hydraulic tension adjuster's set-point)."""
from __future__ import annotations

from ._jit import njit


@njit
def profile_value(t_tab, v_tab, n, t):
    """Linear interpolation in a (time, value) table, held constant beyond its ends."""
    if n == 1 or t <= t_tab[0]:
        return v_tab[0]
    if t >= t_tab[n - 1]:
        return v_tab[n - 1]
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if t_tab[mid] <= t:
            lo = mid
        else:
            hi = mid
    span = t_tab[hi] - t_tab[lo]
    if span <= 0.0:
        return v_tab[hi]
    return v_tab[lo] + (v_tab[hi] - v_tab[lo]) * (t - t_tab[lo]) / span
