"""Every field a user can write has a description (issue 14): the reference pages (docs/hooks.py),
``grouser schema`` and editors' completion show it, so a field without one is a blank row.

The walk starts from the models of the file kinds (grouser.spec.schema.KINDS: scenario, vehicle,
soil, study) and follows every field's type through unions, optionals, lists, tuples and mappings,
so a model added anywhere below them is checked without being listed here.

What a description must hold:
- at least MIN_WORDS words besides the bounds text spec/base.py appends ("bounds: > 0 ..."): a
  field's name restated with its unit ("sprocket mass, kg") is the least a reader can use;
- more than its type's generic text (PlanePoint's "(x, z) in the hull frame, m"), which says what
  shape the value has, not what it is;
- the bounds of a field whose parts are bounded (a tuple of coordinates, an optional quantity):
  spec/base.py states only the bounds on the field itself, so these say theirs in words;
- its default, where it has one other than "not given" (None) and is not a block's fixed `type`;
- the SI unit of a quantity, as the schema's unit column gives it ("N*m", or "N m").
"""
from __future__ import annotations

import inspect
import re
import sys
import typing

import annotated_types as at
import pytest
from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticUndefined

from grouser.spec.schema import KINDS, model
from grouser.spec.units import Unit

MIN_WORDS = 3
_BOUNDS = (at.Ge, at.Gt, at.Le, at.Lt)


def reachable_models() -> list[type[BaseModel]]:
    """Every pydantic model a file of any kind can contain, in the order the walk meets them."""
    seen: list[type[BaseModel]] = []

    def visit(ann):
        if inspect.isclass(ann) and issubclass(ann, BaseModel):
            if ann not in seen:
                seen.append(ann)
                for f in ann.model_fields.values():
                    visit(f.annotation)
            return
        for arg in typing.get_args(ann):
            visit(arg)

    for kind in KINDS:
        visit(model(kind))
    return seen


def _metadata(ann) -> list:
    """The metadata of every Annotated part of ``ann``, FieldInfos opened into their own."""
    out = []
    if typing.get_origin(ann) is typing.Annotated:
        for m in ann.__metadata__:
            out += [m, *m.metadata] if isinstance(m, FieldInfo) else [m]
    for arg in typing.get_args(ann):
        if not isinstance(arg, (str, int, float, FieldInfo)) and arg is not ...:
            out += _metadata(arg)
    return out


def _own_text(description: str) -> str:
    """The description without the bounds text (appended by spec/base.py, or written out)."""
    return description.split("bounds:", 1)[0]


def _type_descriptions() -> set[str]:
    """Descriptions that shared types carry (PlanePoint, Vector3, Inertia3, ...): a field whose
    description is one of them has none of its own."""
    out = set()
    for m in reachable_models():
        for value in vars(sys.modules[m.__module__]).values():
            if typing.get_origin(value) is typing.Annotated:
                out |= {x.description for x in value.__metadata__ if isinstance(x, FieldInfo) and x.description}
    return out


def _mentions_unit(text: str, unit: str) -> bool:
    # "N*m*s/rad" may be written "N m s/rad"; "m" must stand alone, not inside "mm" or "m/s".
    for spelling in {unit, unit.replace("*", " ")}:
        if re.search(r"(?<![\w*/^])" + re.escape(spelling) + r"(?![\w*/^])", text):
            return True
    return False


def _problems(m: type[BaseModel], name: str, f: FieldInfo, generic: set[str]) -> list[str]:
    where = f"{m.__module__}.{m.__name__}.{name}"
    text = f.description or ""
    words = re.findall(r"[A-Za-z]+", _own_text(text))
    if not text.strip():
        return [f"{where}: no description"]
    out = []
    if len(words) < MIN_WORDS:
        out.append(f"{where}: {text!r} is under {MIN_WORDS} words")
    if text in generic:
        out.append(f"{where}: only its type's description {text!r}")
    nested = _metadata(f.annotation)
    own_bounds = any(isinstance(x, _BOUNDS) for x in f.metadata)
    if not own_bounds and any(isinstance(x, _BOUNDS) for x in nested) and "bounds:" not in text:
        out.append(f"{where}: its parts are bounded, but the description does not say how ('bounds: ...')")
    fixed = typing.get_origin(f.annotation) is typing.Literal and len(typing.get_args(f.annotation)) == 1
    if f.default not in (None, PydanticUndefined) and not fixed and "default" not in text.lower():
        out.append(f"{where}: the default {f.default!r} is not said (or what it means)")
    units = {str(x) for x in [*f.metadata, *nested] if isinstance(x, Unit)} - {"1"}
    for unit in units:
        if not _mentions_unit(text, unit):
            out.append(f"{where}: the unit {unit} is not in {text!r}")
    return out


def test_the_walk_reaches_every_kind_of_block():
    names = {m.__name__ for m in reachable_models()}
    # One model from each corner of the files: had the walk stopped at unions, lists, optionals,
    # mappings or the study's fatigue curve, this would miss them and the test below pass on nothing.
    for expected in ("Scenario", "Vehicle", "Soil", "Study", "HydraulicTensioner", "ArmMount", "Rigid",
                     "SegmentedTrack", "Table", "SpeedControl", "MovingWindow", "ISO8608", "Repetitive",
                     "Drawbar", "IO", "Scalar", "SNCurve", "Parameter"):
        assert expected in names, f"the walk from {KINDS} did not reach {expected}"
    assert sum(len(m.model_fields) for m in reachable_models()) > 250


def test_every_field_is_described():
    generic = _type_descriptions()
    assert generic, "no shared type descriptions found (PlanePoint's, spec/base.py)"
    problems = [p for m in reachable_models() for name, f in m.model_fields.items()
                for p in _problems(m, name, f, generic)]
    assert not problems, f"{len(problems)} fields need a better description:\n" + "\n".join(problems)


@pytest.mark.parametrize("description, ok", [
    ("", False),
    ("radius", False),
    ("bounds: > 0 and <= 20 (m)", False),
    ("wheel radius; bounds: > 0", False),
    ("radius of the rim the track runs on, m", True),
])
def test_the_word_count_is_of_the_fields_own_text(description, ok):
    # The rule itself, on made-up descriptions: the bounds text does not count as describing.
    f = FieldInfo(annotation=float, description=description)
    assert (not _problems(BaseModel, "x", f, set())) == ok


@pytest.mark.parametrize("default, description, ok", [
    (0.2, "wheel width across the track, m", False),
    (0.2, "wheel width across the track, m; default 0.2 m", True),
    (None, "pin radius where the teeth meet it, m", True),
])
def test_a_default_is_said(default, description, ok):
    f = FieldInfo(annotation=float, default=default, description=description)
    assert (not _problems(BaseModel, "x", f, set())) == ok


@pytest.mark.parametrize("unit, text, ok", [
    ("m", "height of the crest, m; default 0.1 m", True),
    ("m", "speed in m/s and a length in mm", False),
    ("N*m", "torque on the sprocket, N m", True),
    ("N*m*s/rad", "rotary damping, N m s/rad", True),
    ("rad/s", "speed, rad", False),
])
def test_units_are_found_as_words(unit, text, ok):
    assert _mentions_unit(text, unit) == ok


@pytest.mark.parametrize("kind", KINDS)
def test_no_blank_description_in_the_reference(kind):
    from grouser.spec.schema import reference_markdown

    rows = [line for line in reference_markdown(kind).splitlines() if line.startswith("| `")]
    assert rows
    # The last cell of a field's row is its description (spec/schema.py _section); cells may hold
    # escaped pipes ("int \\| null").
    cells = [re.split(r"(?<!\\)\|", row.strip())[1:-1] for row in rows]
    assert all(len(c) == 6 for c in cells), [row for row, c in zip(rows, cells) if len(c) != 6][:3]
    blank = [c[0].strip() for c in cells if not c[-1].strip()]
    assert not blank, f"{kind} reference rows without a description: {blank}"


def _hooks():
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / "docs" / "hooks.py"
    spec = importlib.util.spec_from_file_location("grouser_docs_hooks", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_site_states_a_scalars_bounds_once():
    # docs/hooks.py leaves spec/base.py's bounds text out of a row whose "allowed" column shows
    # them, and keeps bounds written out by hand (a tuple's) where that column is empty.
    from grouser.spec.schema import reference_markdown

    page = _hooks().without_repeated_bounds(reference_markdown("vehicle"))
    sprocket = page.split("### Sprocket\n", 1)[1].split("\n### ", 1)[0]
    radius = next(line for line in sprocket.splitlines() if line.startswith("| `radius` |"))
    assert "≥ 0.001; ≤ 20.0" in radius and "bounds:" not in radius and "factor 1.5 of it |" in radius
    position = next(line for line in sprocket.splitlines() if line.startswith("| `position` |"))
    assert "bounds: each coordinate within 50 m of the hull reference" in position
    # Nothing else on the page changes.
    assert page.count("\n") == reference_markdown("vehicle").count("\n")
