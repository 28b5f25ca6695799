"""grouser: tracked-vehicle dynamics, from a massless track far faster than real time to a full
segmented chain on soft soil, from one vehicle description.

    import grouser
    scenario = grouser.load_scenario("examples/m113_flat.yaml")
    result = grouser.simulate(scenario)
    result["chassis.vel.x"]

    sim = grouser.Simulation(scenario)       # the same run, stepped from outside
    out = sim.step(10, **{"left.sprocket.torque": 2e3})

Importing grouser does not import numba; the engine loads on the first simulate().
"""
from __future__ import annotations

from .errors import GrouserError, SimulationError, SpecError
from .spec.io import load_scenario, load_vehicle

__version__ = "0.1.0"

__all__ = [
    "GrouserError",
    "Result",
    "Simulation",
    "SimulationError",
    "SpecError",
    "channels",
    "load_result",
    "load_scenario",
    "load_vehicle",
    "simulate",
    "__version__",
]


def simulate(scenario, progress=None):
    """Run a scenario (a Scenario, a path or a library name) and return its Result.

    ``progress`` is an optional callable ``progress(t, t_end, rtf)`` called between chunks.
    Raises SimulationError (with ``.result`` holding what was computed) if the run diverges.
    """
    from .sim.run import simulate as _simulate

    return _simulate(scenario, progress=progress)


def channels(scenario) -> list[str]:
    """The channel names a scenario's Result will hold, without running it."""
    from .sim.run import channel_names

    return channel_names(scenario)


def load_result(path):
    """Read a Result saved with Result.save (HDF5)."""
    from .results.io import load_result as _load

    return _load(path)


def __getattr__(name):
    if name == "Result":
        from .results.result import Result

        return Result
    if name == "Simulation":
        # The stepping API (sim/simulation.py); lazy like Result, so importing grouser stays light.
        from .sim.simulation import Simulation

        return Simulation
    raise AttributeError(f"module 'grouser' has no attribute {name!r}")
