"""Shared by the soft-soil track tests: the parked scenario and its run, and Bekker's sinkage of
the scenario's track as a uniformly loaded plate (soil/closed_form.py)."""
from __future__ import annotations

import pytest

import grouser
from grouser.soil import closed_form as cf
from grouser.spec.derived import mass_properties

from sim._vehicles import G, symmetric

SAND = {"type": "plane", "soil": "dry_sand"}


def soil_scenario(track_model, step, duration, overrides=None, **kw):
    """The symmetric M113, planar, parked on dry sand; ``kw`` replaces top-level keys."""
    base = dict(vehicle=symmetric(), track_model=track_model, terrain=SAND, driver={"type": "none"},
                duration=duration, step=step, output_step=min(0.01, duration / 10), planar=True)
    base.update(kw)
    return grouser.load_scenario(base, overrides)


def parked_fixture(scenario):
    """A module fixture ``parked``: (sc, result) of ``scenario()`` simulated, shared by the
    module's tests."""
    @pytest.fixture(scope="module")
    def parked():
        sc = scenario()
        return sc, grouser.simulate(sc)
    return parked


def track_closed_form(sc, extra_length=0.0) -> tuple[float, float]:
    """(sinkage m, load N): the planar half-vehicle's weight on one track of its width over its
    road wheels' span, lengthened by ``extra_length`` m."""
    a = sc.vehicle.tracks.left
    W = mass_properties(sc.vehicle).total_mass * G / 2
    xs = [w.position[0] for w in a.roadwheels]
    return float(cf.track_sinkage(W, a.track.width, max(xs) - min(xs) + extra_length,
                                  **cf.bekker_args(sc.terrain.soil))), W
