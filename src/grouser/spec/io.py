"""Reading specs from YAML: library names, file paths, overrides by dotted path, and errors that
name the field.

Overrides and ``--set`` use paths rooted at the scenario: ``vehicle.hull.mass``,
``vehicle.tracks.left.roadwheels[2].radius``, ``terrain.friction``.
"""
from __future__ import annotations

import copy
from pathlib import Path

import yaml
from pydantic import ValidationError

from ..errors import SpecError
from .files import (  # noqa: F401 (the file helpers, used here and re-exported for callers of spec.io)
    MAX_DEPTH, _absolutize_files, _read_yaml, _resolve, _split_path, bounded_load, library_dir, library_names, parse_assignment, read_text, set_path, validation_to_spec_error)


def vehicle_dict(ref: str | dict, base: Path | None = None) -> dict:
    if isinstance(ref, dict):
        return copy.deepcopy(ref)
    path = _resolve(ref, "vehicles", "vehicle", base)
    return _absolutize_files(_read_yaml(path, "vehicle"), path.parent)


def load_vehicle(ref: str | Path | dict, overrides: dict | None = None):
    """A Vehicle from a library name, a YAML path or a dict; raises SpecError."""
    from .vehicle import Vehicle

    data = vehicle_dict(str(ref) if isinstance(ref, Path) else ref)
    for k, v in (overrides or {}).items():
        set_path(data, k, v)
    try:
        return Vehicle.model_validate(data)
    except ValidationError as exc:
        raise validation_to_spec_error(exc, "vehicle", data) from None


def scenario_dict(ref: str | Path | dict) -> tuple[dict, Path | None]:
    if isinstance(ref, dict):
        return copy.deepcopy(ref), None
    path = _resolve(str(ref), "scenarios", "scenario", None)
    return _read_yaml(path, "scenario"), path.parent


def load_scenario(ref: str | Path | dict, overrides: dict | None = None, **settings):
    """A validated Scenario from a library name, a YAML path or a dict.

    ``overrides`` maps dotted paths (``vehicle.hull.mass``) to values and is applied after the
    file's own ``overrides:``; keyword ``settings`` (``track_model=``, ``duration=``, ``step=``)
    replace top-level keys. Raises SpecError naming the field.
    """
    from .scenario import Scenario

    data, base = scenario_dict(ref)
    data = _absolutize_files(data, base) if base else data
    file_overrides = data.pop("overrides", None) or {}
    if not isinstance(file_overrides, dict):
        raise SpecError("overrides", file_overrides, "a mapping of dotted paths to values")
    vref = data.get("vehicle")
    if vref is None:
        raise SpecError("vehicle", None, "required: a library vehicle name or a path to a vehicle YAML")
    if isinstance(vref, str):
        data["vehicle"] = vehicle_dict(vref, base)
    elif not isinstance(vref, dict):
        raise SpecError("vehicle", vref, "a library vehicle name, a path, or a mapping")
    for k, v in {**file_overrides, **(overrides or {})}.items():
        set_path(data, k, v)
    for k, v in settings.items():
        if v is not None:
            data[k] = v
    try:
        return Scenario.model_validate(data)
    except ValidationError as exc:
        raise validation_to_spec_error(exc, data=data) from None


def dump_yaml(spec) -> str:
    return yaml.safe_dump(spec.model_dump(mode="json", by_alias=True), sort_keys=False)
