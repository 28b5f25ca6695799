"""A study resolved against its base scenario: the scenario read once as raw data, each
parameter's base value (what a relative range multiplies), the envelope channels with globs
expanded, the output times and the hash that ties a result file to this study.

Every parameter path must name one value of the resolved scenario and be patchable the way
``overrides:`` patch it; every output channel must be one the scenario records
(``grouser.channels``). Otherwise a SpecError names ``parameters.<path>`` or the output.
"""
from __future__ import annotations

import copy
import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import ValidationError

from ..errors import SpecError
from ..spec.io import (_absolutize_files, _read_yaml, _resolve, _split_path, load_scenario, scenario_dict, set_path,
                       validation_to_spec_error, vehicle_dict)
from .spec import Parameter, Study


@dataclass(frozen=True)
class StudyPlan:
    """A study resolved against its base scenario: what every sample needs.

    base : the base scenario as raw data (vehicle read in, file paths absolute), which each
        sample loads with the study overrides and its parameter values applied — so a parameter
        on a mirrored track side patches both sides, as ``grouser run --set`` does.
    base_values : (nparam,) each parameter's value in the base scenario (NaN if not a number).
    integer : (nparam,) bool, parameters whose base value is an integer (rounded in samples).
    envelopes : channel names (globs expanded), in order.
    time : (nt,) the base scenario's output times, s.
    spec_hash : SHA-256 of the study and the resolved base scenario; a result file holding
        another hash belongs to another study.
    text : the study as YAML.
    """

    study: Study
    base: dict
    scenario: Any
    names: tuple[str, ...]
    base_values: np.ndarray
    integer: np.ndarray
    envelopes: tuple[str, ...]
    time: np.ndarray
    spec_hash: str
    text: str


def plan_study(study: Study, base_dir: Path | None = None) -> StudyPlan:
    """Resolve ``study`` against its base scenario (``base_dir``: where a relative scenario path
    starts; default the working directory). Raises SpecError for a parameter path that is not a
    field of the scenario, a relative range on a field that holds no number, or an output
    channel the scenario does not record."""
    import grouser
    from ..results.channels import expand, suggest

    base = _base_data(study.scenario, base_dir)
    scenario = load_scenario(copy.deepcopy(base), overrides=dict(study.overrides) or None)
    resolved = scenario.model_dump(mode="json", by_alias=True)
    names = tuple(study.parameters)
    values, integer = [], []
    for path, spec in study.parameters.items():
        v = _base_value(resolved, base, path, spec, dict(study.overrides))
        integer.append(isinstance(v, int) and not isinstance(v, bool))
        values.append(float(v) if _is_number(v) else math.nan)
    channels = grouser.channels(scenario)
    envelopes: list[str] = []
    for i, pattern in enumerate(study.outputs.envelopes):
        try:
            envelopes += [c for c in expand([pattern], channels) if c not in envelopes]
        except KeyError as exc:
            raise SpecError(f"outputs.envelopes[{i}]", pattern, exc.args[0]) from None
    for name, scalar in study.outputs.scalars.items():
        if scalar.channel not in channels:
            raise SpecError(f"outputs.scalars.{name}.channel", scalar.channel,
                            f"not a channel of this scenario; {suggest(scalar.channel, channels)}")
    text = study._text or yaml.safe_dump(study.model_dump(mode="json", exclude_none=True), sort_keys=False)
    canonical = json.dumps({"study": study.model_dump(mode="json"), "scenario": resolved},
                           sort_keys=True, separators=(",", ":"))
    return StudyPlan(study=study, base=base, scenario=scenario, names=names,
                     base_values=np.array(values, dtype=np.float64), integer=np.array(integer, dtype=bool),
                     envelopes=tuple(envelopes), time=output_times(scenario),
                     spec_hash=hashlib.sha256(canonical.encode()).hexdigest(), text=text)


def output_times(scenario) -> np.ndarray:
    """The times a run of ``scenario`` records, s (as sim/run.py lays them out). With ``step:
    auto`` the step divides output_step (compiler/steplimit.py resolve_step), so the records fall
    on whole output steps."""
    if scenario.step == "auto":
        n = int(round(scenario.duration / scenario.output_step))
        return np.arange(n + 1) * scenario.output_step
    every = max(1, int(round(scenario.output_step / scenario.step)))
    nsteps = int(round(scenario.duration / scenario.step))
    return np.arange(nsteps // every + 1) * (every * scenario.step)


def _base_data(ref: str, base_dir: Path | None) -> dict:
    # The scenario as raw data with the vehicle read in and file paths made absolute, so that a
    # worker on another machine (same file system) needs no study directory.
    p = Path(ref)
    if base_dir is not None and not p.is_absolute() and (base_dir / p).is_file():
        ref = str(base_dir / p)
    try:
        data, parent = scenario_dict(ref)
    except SpecError as exc:
        raise SpecError("scenario", ref, exc.allowed) from None
    if parent is not None:
        data = _absolutize_files(data, parent)
    if isinstance(data.get("vehicle"), str):
        data["vehicle"] = vehicle_dict(data["vehicle"], parent)
    return data


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _base_value(resolved: dict, base: dict, path: str, spec: Parameter, overrides: dict):
    """The value at ``path`` in the resolved scenario, after checking the path can be patched."""
    where = f"parameters.{path}"
    node: Any = resolved
    for key in _split_path(path):
        if isinstance(key, int) and isinstance(node, list) and key < len(node):
            node = node[key]
        elif isinstance(key, str) and isinstance(node, dict) and key in node:
            node = node[key]
        else:
            raise SpecError(where, None, f"no such field in the scenario (at {key!r}); paths are "
                            "rooted at the scenario, e.g. vehicle.hull.mass")
    if isinstance(node, (dict, list)):
        raise SpecError(where, None, "names a group of fields, not one value")
    if spec.kind == "relative" and not _is_number(node):
        raise SpecError(where, node, "a relative range [lo, hi] needs a number at this path in the "
                        "base scenario; give {min, max} instead")
    trial = copy.deepcopy(base)
    try:
        for k, v in {**(trial.pop("overrides", None) or {}), **overrides}.items():
            set_path(trial, k, v)
        set_path(trial, path, node)
    except SpecError as exc:
        raise SpecError(where, None, exc.allowed) from None
    return node


def load_study(ref, overrides: dict | None = None) -> Study:
    """A Study from a YAML path or a library name (``grouser list studies``), with ``overrides``
    (dotted paths, ``design.samples``) applied; checked against its base scenario. Raises
    SpecError naming the field, e.g. ``parameters.vehicle.hull.mas: no such field``."""
    path = _resolve(str(ref), "studies", "study", None)
    data = _read_yaml(path, "study")
    text = path.read_text()
    for k, v in (overrides or {}).items():
        set_path(data, k, v)
        text = None
    try:
        study = Study.model_validate(data)
    except ValidationError as exc:
        raise validation_to_spec_error(exc, data=data) from None
    study._base_dir = path.parent
    study._text = text
    study._plan = plan_study(study, study._base_dir)
    return study
