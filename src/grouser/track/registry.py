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


def check_supported(scenario) -> None:
    """SpecError if the scenario asks its track model for what it does not support."""
    name = scenario.track_model
    caps = track_model(name).CAPABILITIES
    if scenario.terrain.soil is not None and not caps["soil"]:
        raise SpecError("terrain.soil", scenario.terrain.soil.name,
                        f"the {name} track model has no soft-soil contact; soil is supported by "
                        f"track_model: {' | '.join(supporting('soil'))}")
    if scenario.planar and not caps["planar"]:
        raise SpecError("planar", True, f"the {name} track model has no planar mode; planar is supported "
                        f"by track_model: {' | '.join(supporting('planar'))}")
