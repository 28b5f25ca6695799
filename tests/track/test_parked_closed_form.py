"""The parked chain's closed form (track/segmented/build.py static_tension, as parked's last
round of static_geometry calls it) satisfies its own two equations at its answer, to the root
find's precision: the N bushings stretched by T / kb fill the chain's path round the wheels'
faces plus the top run's sag (gap(q, T) = 0), and the tensioner's push balances the chain's pull
on the idler, T (-dL/dq) (over the arm's lever). The equations are written out here from the
pieces static_tension names (_FaceLoop's length, top_run_sag, tensioner_push), on the very
wheels, sinks and link length of that last round, so a solver that stops short or lands on the
wrong side of the root fails, as one that finds the root of another equation would."""
import math

import pytest

from grouser.spec.derived import mass_properties
from grouser.spec.io import load_vehicle
from grouser.track.segmented import build as seg


def _last_round(monkeypatch, name, side):
    """(a, arguments of static_tension's last call, its (T, q), parked's (T, q)) of ``side``."""
    v = load_vehicle(name)
    a = getattr(v.tracks, side)
    mp = mass_properties(v)
    calls = []
    solve = seg.static_tension

    def recorded(a_, kb, g=9.81, loop_of=None, q0=None, sinks=None, link=None, **kw):
        out = solve(a_, kb, g, loop_of=loop_of, q0=q0, sinks=sinks, link=link, **kw)
        calls.append((dict(kb=kb, g=g, loop_of=loop_of, q0=q0, sinks=sinks, link=link), out))
        return out

    monkeypatch.setattr(seg, "static_tension", recorded)
    monkeypatch.setattr(seg, "_PARKED", {})               # the closed form itself, not the memo
    monkeypatch.setattr(seg, "_ON_WHEELS", {})
    n_rw = len(v.tracks.left.roadwheels) + len(v.tracks.right.roadwheels)
    T, q, *_ = seg.parked(a, 9.81 * mp.total_mass, 2, n_rw, mp.cg[0], 9.81)
    args, solved = calls[-1]
    return a, args, solved, (T, q)


@pytest.mark.parametrize("side", ["left", "right"])
@pytest.mark.parametrize("name", ["m113", "hsv50"])
def test_the_parked_tension_solves_the_chains_length_and_the_tensioners_balance(monkeypatch, name, side):
    a, args, (T_last, q_last), (T, q) = _last_round(monkeypatch, name, side)
    assert (T, q) == (T_last, q_last)                      # parked returns the last round's
    lo, hi = a.idler.mount.travel
    assert -hi < q < -lo                                   # inside the travel: both equations hold
    kb, g, wheels = args["kb"], args["g"], args["loop_of"]
    wrap = seg._FaceLoop(wheels, args["sinks"], args["link"])
    c0 = a.track.pitch                                     # off the stops the links close at the pitch
    stretched = a.track.shoes * (c0 + T / kb)
    gap = wrap.length(q) + seg.top_run_sag(wheels, q, T, g, wrap=wrap) - stretched
    # 1e-9 m: the equation's own rounding at the root is ~5e-10 m (T's finite difference).
    assert abs(gap) < 1e-9, gap
    # -dL/dq by a central difference 100 times wider than static_tension's (2e-6 of the
    # travel): its rounding, ~1e-15 m over 2e-4 of the travel, is ~1e-10 of the slope, and the
    # truncation, (h^2 / 6) L''', smaller still: well inside 1e-6.
    h = 1e-4 * (hi - lo)
    slope = -(wrap.length(q + h) - wrap.length(q - h)) / (2 * h)
    assert slope > 0                                       # pushing the idler out lengthens the path
    mount = a.idler.mount
    lever = 1.0 if mount.type == "slider" else math.hypot(a.idler.position[0] - mount.pivot[0],
                                                           a.idler.position[1] - mount.pivot[1])
    assert T * slope / lever == pytest.approx(seg.tensioner_push(a, q), rel=1e-6)
