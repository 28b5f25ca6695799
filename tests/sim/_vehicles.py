"""Vehicles and runs shared by the simulation tests."""
from __future__ import annotations

import grouser
from grouser.spec.io import vehicle_dict

G = 9.81


def symmetric(name: str = "m113") -> dict:
    """A library vehicle with its right side the mirror of its left (the M113's right road
    wheels sit 0.085 m further back than its left ones, so the library one is not symmetric)."""
    d = vehicle_dict(name)
    d["tracks"]["right"] = "mirror"
    return d


def scenario(vehicle="m113", **kw):
    base = dict(vehicle=vehicle, track_model="massless", terrain={"type": "plane"}, driver={"type": "none"},
                duration=2.0, step=0.002, output_step=0.01)
    base.update(kw)
    return grouser.load_scenario(base)


def run(vehicle="m113", **kw):
    return grouser.simulate(scenario(vehicle, **kw))
