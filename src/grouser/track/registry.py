"""One registry of track models keyed by the scenario's ``track_model`` (STYLE.md: Brax's
sibling pipelines). Each module says what it supports; an unsupported choice is a SpecError at
build time, never a failure inside a kernel."""
from __future__ import annotations

from ..errors import SpecError

#: Every ``track_model`` name, in the order messages list them.
MODELS = ("wheeled", "massless", "segmented")


def track_model(name: str):
    if name == "wheeled":
        from . import wheeled

        return wheeled
    if name == "massless":
        from . import massless as massless_spec

        return massless_spec
    if name == "segmented":
        from . import segmented as segmented_spec

        return segmented_spec
    raise SpecError("track_model", name, f"allowed: {', '.join(MODELS)}")
