"""The parked chain's closed form (track/segmented/build.py parked, static_geometry,
tensioned_lift, chain_pins) gives the numbers it gave before it was made fast (issue 11): every
library vehicle, both sides, the planar half-vehicle and tensioners on either stop, against
parked_values.json (recorded by parked_values.py, whose docstring says how to regenerate it).

The tolerance is issue 11's: 1e-9 relative, or 1e-9 m and 1e-6 N absolute, except the tension:
1e-7 relative. On this machine the fast code
gives the recorded numbers to the bit (it takes the same bisections on the same arithmetic), but
T is a finite difference of the belt's length over 2e-6 of the travel, where one unit in the last
place of a length moves T by ~5e-9 of itself (test_fast_wrap.py): another C library's or numpy's
cosine would move it that much, old code and new alike."""
import json

import pytest

from . import parked_values as pv

RECORDED = json.loads(pv.FIXTURE.read_text())
REL, ABS_M, ABS_N = 1e-9, 1e-9, 1e-6
REL_T = 1e-7


def _close(new, old, absolute, rel=REL):
    return abs(new - old) <= max(rel * abs(old), absolute)


@pytest.mark.parametrize("case,nsides", pv.cases(), ids=[pv.key(c, n) for c, n in pv.cases()])
def test_parked_gives_the_recorded_values(case, nsides):
    old = RECORDED[pv.key(case, nsides)]
    new = pv.record(case, nsides)
    for side in ("left", "right"):
        o, n = old[side], new[side]
        assert _close(n["tension"], o["tension"], ABS_N, REL_T), (side, n["tension"], o["tension"])
        for name in ("kb", "cb"):
            assert _close(n[name], o[name], ABS_N), (side, name, n[name], o[name])
        for name in ("lift", "tensioned_lift", "chord"):
            assert _close(n[name], o[name], ABS_M), (side, name, n[name], o[name])
        for name in ("roadwheels", "pins"):
            assert len(n[name]) == len(o[name])
            for p, q in zip(n[name], o[name]):
                assert all(_close(u, v, ABS_M) for u, v in zip(p, q)), (side, name, p, q)
        for name in ("idler", "sprocket"):
            assert all(_close(u, v, ABS_M) for u, v in zip(n[name], o[name])), (side, name)
