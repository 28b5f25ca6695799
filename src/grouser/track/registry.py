"""One registry of track models keyed by the scenario's ``track_model`` (STYLE.md: Brax's
sibling pipelines). Each model is a package under track/ exporting INTERFACE; what it supports
is in its CAPABILITIES, and an unsupported choice is a SpecError at build time, never a failure
inside a kernel. A new track model is a sibling package and one line here."""
from __future__ import annotations

import importlib

from ..errors import SpecError

#: track_model name -> package, in the order messages list them.
PACKAGES = {
    "wheeled": "grouser.track.wheeled",
    "m1": "grouser.track.reduced.m1",
    "m2": "grouser.track.reduced.m2",
    "m3": "grouser.track.reduced.m3",
    "massless": "grouser.track.massless",
    "band": "grouser.track.band",
    "partial": "grouser.track.partial",
    "segmented": "grouser.track.segmented",
}
MODELS = tuple(PACKAGES)

#: What every track model's package exports (tests/track/test_registry.py checks it).
INTERFACE = (
    "NAME", "CAPABILITIES", "FACTITIOUS", "HAS_SHOES",
    # build: gear.py
    "friction", "planes", "wheel_active", "rolling_resistance", "lump", "idler_link", "body_mass",
    # its parameters, step limit and arrays
    "parameters", "contact_stiffness", "step_limits", "soften", "settle_mask", "bundle", "soil_bodies",
    # the scenario the model runs: a preset's vehicle derived from the file's (compiler/compile.py)
    "prepare",
)
#: What CAPABILITIES says: rigid ground, soft soil, the planar half-vehicle.
CAPABILITY_KEYS = ("rigid", "soil", "planar")


def track_model(name: str):
    """The package of the track model ``name``."""
    if name not in PACKAGES:
        raise SpecError("track_model", name, f"allowed: {', '.join(MODELS)}")
    return importlib.import_module(PACKAGES[name])


def supporting(capability: str) -> tuple:
    """The track models whose CAPABILITIES has ``capability``."""
    return tuple(n for n in MODELS if track_model(n).CAPABILITIES[capability])


def meets_road_as_signal(name: str) -> bool:
    """Whether only the wheels of ``name`` meet the ground (no irregularities between them, no
    shoes), so that each can take the road as its own time signal (terrain road_input: delayed)."""
    pkg = track_model(name)
    return not (pkg.FACTITIOUS or pkg.HAS_SHOES)


def check_supported(scenario) -> None:
    """SpecError if the scenario asks its track model for what it does not support."""
    name = scenario.track_model
    caps = track_model(name).CAPABILITIES
    if scenario.terrain.soil is not None and not caps["soil"]:
        raise SpecError("terrain.soil", scenario.terrain.soil.name,
                        f"the {name} track model has no soft-soil contact; soil is supported by "
                        f"track_model: {' | '.join(supporting('soil'))}")
    if scenario.terrain.road_input == "delayed" and not meets_road_as_signal(name):
        raise SpecError("terrain.road_input", "delayed",
                        f"the {name} track model has a track between its wheels, which meets the ground's "
                        f"shape; a delayed road input is supported by track_model: "
                        f"{' | '.join(n for n in MODELS if meets_road_as_signal(n))}")
    if scenario.planar and not caps["planar"]:
        raise SpecError("planar", True, f"the {name} track model has no planar mode; planar is supported "
                        f"by track_model: {' | '.join(supporting('planar'))}")
