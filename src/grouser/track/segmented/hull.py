"""The least concave majorant (upper convex hull) of sampled points, the shape a chain's top run
takes resting on the circles below it (track/segmented/build.py top_run_sag). A kernel so the
build's bisections, which call it hundreds of times, do not loop in Python."""
from __future__ import annotations

import numpy as np

from ..._jit import njit


@njit(alloc=True)
def upper_hull(x, z):
    """The least concave majorant of the points (x, z), x increasing, at the points' x; points at
    z = -inf (under no circle) constrain nothing. Andrew's monotone chain, upper half."""
    n = x.shape[0]
    hx = np.empty(n)
    hz = np.empty(n)
    m = 0
    for i in range(n):
        zi = z[i]
        if not np.isfinite(zi):
            continue
        xi = x[i]
        # Drop the last kept point while it lies on or below the chord to this one.
        while m >= 2 and (hx[m - 1] - hx[m - 2]) * (zi - hz[m - 2]) - (hz[m - 1] - hz[m - 2]) * (xi - hx[m - 2]) >= 0.0:
            m -= 1
        hx[m] = xi
        hz[m] = zi
        m += 1
    return _interp_sorted(x, hx, hz, m)


@njit(alloc=True)
def _interp_sorted(x, hx, hz, m):
    """np.interp(x, hx[:m], hz[:m]) for increasing x, to the bit (its formula, its exact match at a
    node, its constant ends), in one walk: numba's np.interp took 2.5 s to compile, a tenth of a
    first massless run's kernels."""
    if m == 0:
        raise ValueError("upper_hull: no point with a finite height")
    out = np.empty(x.shape[0])
    j = 0
    for i in range(x.shape[0]):
        xi = x[i]
        if xi <= hx[0]:
            out[i] = hz[0]
            continue
        if xi >= hx[m - 1]:
            out[i] = hz[m - 1]
            continue
        while hx[j + 1] <= xi:
            j += 1
        if xi == hx[j]:
            out[i] = hz[j]
        else:
            slope = (hz[j + 1] - hz[j]) / (hx[j + 1] - hx[j])
            out[i] = slope * (xi - hx[j]) + hz[j]
            if np.isnan(out[i]):
                out[i] = slope * (xi - hx[j + 1]) + hz[j + 1]
                if np.isnan(out[i]) and hz[j + 1] == hz[j]:
                    out[i] = hz[j]
    return out
