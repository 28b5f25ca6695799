"""The parked chain's closed form (track/segmented/build.py parked, static_geometry,
tensioned_lift, chain_pins) on every library vehicle, both sides, as plain numbers: what
test_parked_values.py compares against the values recorded in parked_values.json.

Regenerate the fixture (only when the physics is meant to change) with

    PYTHONPATH=src python -m tests.track.segmented.parked_values

which writes parked_values.json beside this file.
"""
from __future__ import annotations

import json
from pathlib import Path

from grouser.spec.derived import mass_properties
from grouser.spec.io import load_vehicle
from grouser.track.segmented import build as seg

FIXTURE = Path(__file__).with_name("parked_values.json")
VEHICLES = ["m113", "hsv50", "farm40", "crawler46", "robot"]
# Tensioners that put the idler on its stops (static_tension's other branches): too weak to hold
# the chain's sag out (pushed in) and strong enough to stretch it past the travel (pushed out).
VARIANTS = {
    "m113-weak": ("m113", {"tracks.left.idler.tensioner.preload": 10.0,
                           "tracks.left.idler.tensioner.stiffness": 10.0}),
    "m113-strong": ("m113", {"tracks.left.idler.tensioner.preload": 2.0e7}),
    # A spring that pulls the idler in near the outer stop: the push starts inside the travel.
    "m113-pulls-in": ("m113", {"tracks.left.idler.tensioner.preload": 1.0e4}),
}


def _vehicle(case):
    name, overrides = VARIANTS.get(case, (case, None))
    return load_vehicle(name, overrides=overrides) if overrides else load_vehicle(name)


def record(case, nsides=2) -> dict:
    """{side: numbers} of vehicle ``case`` parked on ``nsides`` sides (2: the 3-D vehicle, 1:
    the planar half-vehicle, with the whole weight on one side)."""
    v = _vehicle(case)
    mp = mass_properties(v)
    weight = 9.81 * mp.total_mass
    sides = {"left": v.tracks.left, "right": v.tracks.right}
    n_rw = sum(len(a.roadwheels) for a in sides.values())
    out = {}
    for side, a in sides.items():
        seg._PARKED.clear()                    # measure the closed form, not the memo
        T, q, b, kb, cb = seg.parked(a, weight, nsides, n_rw, mp.cg[0], 9.81)
        q0 = seg.tensioned_lift(a)
        pins, chord = seg.chain_pins(a, lift=q0)
        out[side] = {"tension": T, "lift": q, "kb": kb, "cb": cb,
                     "roadwheels": [list(w.position) for w in b.roadwheels],
                     "idler": list(b.idler.position), "sprocket": list(b.sprocket.position),
                     "tensioned_lift": q0, "chord": chord, "pins": [list(p) for p in pins]}
    return out


def cases():
    """(case, nsides) pairs the fixture holds."""
    return [(c, 2) for c in VEHICLES] + [("m113", 1)] + [(c, 2) for c in VARIANTS]


def key(case, nsides):
    return f"{case}/{nsides}"


if __name__ == "__main__":
    FIXTURE.write_text(json.dumps({key(c, n): record(c, n) for c, n in cases()}, indent=1) + "\n")
