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
    return np.interp(x, hx[:m], hz[:m])
