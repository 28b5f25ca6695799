"""Every scenario shipped in the library validates, names what it reproduces, and runs.

A short run (0.5 s of each, step and everything else as shipped) catches a scenario the engine
refuses (a step above the build's limit, a terrain it cannot read) or one that diverges at once.
"""
import pytest

import grouser
from grouser.spec.io import library_dir, library_names

NAMES = library_names("scenarios")
# What the project promises: `grouser demo` runs "demo"; the bench runs "m113_iso_d".
REQUIRED = {"demo", "m113_flat", "m113_pivot", "m113_iso_d", "farm40_slope", "robot_stairs"}
SEEDS = ("seed 000", "seed 001", "seed 002", "seed 003")


def test_the_library_has_the_promised_scenarios():
    assert REQUIRED <= set(NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_scenario_validates_and_says_what_it_reproduces(name):
    s = grouser.load_scenario(name)
    assert s.name == name, f"{name}.yaml: name is {s.name!r}, not the file's name"
    assert any(seed in s.description for seed in SEEDS), (
        f"{name}.yaml: the description should cite the seed it reproduces ({', '.join(SEEDS)})")
    # The file loads by path just as by name.
    assert grouser.load_scenario(library_dir("scenarios") / f"{name}.yaml") == s


@pytest.mark.parametrize("name", NAMES)
def test_scenario_runs_half_a_second(name):
    s = grouser.load_scenario(name, duration=0.5)
    r = grouser.simulate(s)
    assert r.time[-1] == pytest.approx(0.5)
    assert r.stats["steps"] == round(0.5 / r.meta["step"])
