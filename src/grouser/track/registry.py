"""One registry of track models keyed by the scenario's ``track_model`` (STYLE.md: Brax's
sibling pipelines). Each module says what it supports; an unsupported choice is a SpecError at
build time, never a failure inside a kernel."""
from __future__ import annotations

from ..errors import SpecError


def track_model(name: str):
    if name == "wheeled":
        from . import wheeled

        return wheeled
    if name == "massless":
        from . import massless_spec

        return massless_spec
    if name == "segmented":
        raise SpecError("track_model", name, "the segmented track is not built yet (issue 3); "
                        "allowed now: wheeled, massless")
    raise SpecError("track_model", name, "allowed: wheeled, massless, segmented")
