"""JSON Schemas of the files users write (scenario, vehicle, soil, study) and their field reference
as Markdown, both generated from the pydantic models, so neither can drift from what is accepted.

A quantity field (``grouser.spec.units.quantity``) takes a bare SI number or a string with units
("15 km/h"); its JSON Schema says so (``anyOf: [number, string]``) and carries the SI unit in
``x-unit``, which the reference prints. ``grouser schema KIND -o FILE`` writes the schema; editors
(VS Code's YAML extension, PyCharm) use it for completion and checking:
``# yaml-language-server: $schema=scenario.schema.json`` on a file's first line.
"""
from __future__ import annotations

import json

from pydantic.json_schema import GenerateJsonSchema

KINDS = ("scenario", "vehicle", "soil", "study")


def model(kind: str):
    """The pydantic model of a file kind."""
    from ..errors import SpecError

    if kind == "scenario":
        from .scenario import Scenario as m
    elif kind == "vehicle":
        from .vehicle import Vehicle as m
    elif kind == "soil":
        from .soil import Soil as m
    elif kind == "study":
        from ..study.spec import Study as m
    else:
        raise SpecError("kind", kind, f"allowed: {', '.join(KINDS)}")
    return m


def _unit_of(fn) -> str | None:
    """The SI unit of a quantity validator: ``quantity(unit)`` closes over ``unit``; the study's
    values (``_to_base_si``) take any unit and convert to SI base units."""
    name = getattr(fn, "__qualname__", "")
    if name.startswith("quantity.") and fn.__closure__:
        for cell in fn.__closure__:
            if isinstance(cell.cell_contents, str):
                return cell.cell_contents
    if name == "_to_base_si":
        return "SI"
    return None


class _Generator(GenerateJsonSchema):
    """pydantic's generator, telling quantity fields apart (a number or a string with units)."""

    def function_before_schema(self, schema):
        inner = super().function_before_schema(schema)
        unit = _unit_of(schema.get("function", {}).get("function"))
        if unit is None:
            return inner
        example = _EXAMPLES.get(unit, "")
        text = {"type": "string", "description": "a quantity with units"
                + ("" if unit == "SI" else f" convertible to {unit}") + (f", e.g. '{example}'" if example else "")}
        return {"anyOf": [inner, text], "x-unit": unit}


# An example string per unit, for the editors' hint.
_EXAMPLES = {"m": "250 mm", "kg": "7.5 t", "s": "2 ms", "m/s": "15 km/h", "rad": "20 deg",
             "rad/s": "270 deg/s", "N": "5.1 kN", "N*m": "2 kN*m", "N/m": "250 kN/m", "Pa": "40 kPa",
             "SI": "7.5 t"}
# pydantic leaves a bound it cannot push into the number branch as its own name (gt, ge, ...).
_BOUND_NAMES = {"gt": "exclusiveMinimum", "ge": "minimum", "lt": "exclusiveMaximum", "le": "maximum"}


def _fix_bounds(node):
    """Move pydantic's leftover ``gt``/``ge``/``lt``/``le`` onto the number branch, as JSON Schema
    spells them (an editor ignores unknown keywords, so a bound left there would not be checked)."""
    if isinstance(node, dict):
        bounds = {_BOUND_NAMES[k]: node.pop(k) for k in list(node) if k in _BOUND_NAMES}
        if bounds:
            targets = [b for b in node.get("anyOf", ()) if b.get("type") in ("number", "integer")] or [node]
            for t in targets:
                t.update(bounds)
        for v in node.values():
            _fix_bounds(v)
    elif isinstance(node, list):
        for v in node:
            _fix_bounds(v)


def _accept_references(kind: str, schema: dict) -> None:
    """What the loaders accept before validation, which the models cannot show: a library name or
    path for a scenario's vehicle and a terrain's soil, a scenario's ``overrides:``, and a
    vehicle's ``right: mirror`` (grouser.spec.io.load_scenario, Tracks._mirror)."""
    defs = schema.get("$defs", {})
    name = {"type": "string", "description": "a library name or a path to a YAML file"}
    if kind == "scenario":
        props = schema["properties"]
        props["vehicle"] = {"anyOf": [name, props["vehicle"]],
                            "description": "library vehicle name, path to a vehicle YAML, or the vehicle inline"}
        props["overrides"] = {"type": "object", "additionalProperties": True,
                              "description": "dotted spec paths to values, applied after loading, "
                                             "e.g. vehicle.hull.mass: 9000"}
    for d in defs.values():
        soil = d.get("properties", {}).get("soil")
        if soil and "anyOf" in soil:
            soil["anyOf"].insert(0, {**name, "description": "a library soil name or a path"})
            soil["anyOf"].insert(1, {"type": "object", "properties": {"file": {"type": "string"}},
                                     "required": ["file"], "additionalProperties": False})
    tracks = defs.get("Tracks", {}).get("properties", {})
    if "right" in tracks:
        tracks["right"] = {"anyOf": [tracks["right"], {"const": "mirror"}],
                           "description": "the right track, or `mirror`: the left one with y negated"}


def json_schema(kind: str) -> dict:
    """The JSON Schema (draft 2020-12) of a ``kind`` file, as editors read it."""
    m = model(kind)
    schema = m.model_json_schema(by_alias=True, mode="validation", schema_generator=_Generator)
    _fix_bounds(schema)
    _accept_references(kind, schema)
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema.setdefault("title", kind)
    return schema


def json_schema_text(kind: str) -> str:
    return json.dumps(json_schema(kind), indent=2) + "\n"


# ---- the field reference ------------------------------------------------------------------------

def _type(s: dict, defs: dict) -> str:
    """A short type for a table cell: links to other models, unions with |, tuples as (a, b)."""
    if "$ref" in s:
        name = s["$ref"].rsplit("/", 1)[-1]
        return f"[{name}](#{name.lower()})"
    if "const" in s:
        return f"`{json.dumps(s['const'])}`"
    if "enum" in s:
        return s.get("type", "string")
    for key in ("anyOf", "oneOf"):
        if key in s:
            parts = []
            for sub in s[key]:
                if sub.get("type") == "string" and "quantity" in sub.get("description", ""):
                    parts.append("quantity")
                    continue
                t = _type(sub, defs)
                if t not in parts:
                    parts.append(t)
            if parts[:1] == ["number"] and "quantity" in parts:
                parts.remove("number")
            return " | ".join(parts)
    t = s.get("type")
    if t == "array":
        if "prefixItems" in s:
            return "(" + ", ".join(_type(x, defs) for x in s["prefixItems"]) + ")"
        return "list of " + _type(s.get("items", {}), defs) if s.get("items") else "list"
    if t == "object":
        extra = s.get("additionalProperties")
        return "mapping of name to " + _type(extra, defs) if isinstance(extra, dict) and extra else "mapping"
    if t == "null":
        return "null"
    return {"number": "number", "integer": "integer", "string": "string", "boolean": "boolean"}.get(t, t or "any")


def _unit(s: dict) -> str:
    if "x-unit" in s:
        return s["x-unit"]
    for key in ("anyOf", "oneOf"):
        for sub in s.get(key, ()):
            u = _unit(sub)
            if u:
                return u
    if s.get("type") == "array":
        units = {_unit(x) for x in s.get("prefixItems", [s.get("items") or {}])} - {""}
        if len(units) == 1:
            return units.pop()
    return ""


_BOUNDS = (("exclusiveMinimum", "> {}"), ("minimum", "≥ {}"), ("exclusiveMaximum", "< {}"),
           ("maximum", "≤ {}"), ("minItems", "at least {} items"), ("maxItems", "at most {} items"),
           ("minLength", "at least {} characters"), ("pattern", "matches `{}`"))


def _allowed(s: dict) -> str:
    out = []
    if "enum" in s:
        out.append(", ".join(f"`{v}`" for v in s["enum"]))
    if "const" in s:
        out.append(f"`{s['const']}`")
    for key, fmt in _BOUNDS:
        # A tuple's length is its type, (a, b), not a bound worth a word.
        if key in s and not ("prefixItems" in s and key in ("minItems", "maxItems")):
            out.append(fmt.format(s[key]))
    for key in ("anyOf", "oneOf"):
        for sub in s.get(key, ()):
            a = _allowed(sub)
            if a and a not in out:
                out.append(a)
    return "; ".join(out)


def _default(field: dict, required: bool) -> str:
    if required:
        return "**required**"
    if "default" not in field:
        return ""
    if isinstance(field["default"], dict) and field["default"]:
        # A block's default is its own fields' defaults, listed in its table (an empty mapping's
        # default is just that, `{}`).
        return "its fields' defaults"
    return f"`{json.dumps(field['default'])}`"


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ") if text else ""


def _section(name: str, s: dict, defs: dict) -> list[str]:
    lines = [f"### {name}", ""]
    doc = (s.get("description") or "").strip()
    if doc:
        # The class docstring's first paragraph: what the block is.
        lines += [doc.split("\n\n")[0].replace("\n", " "), ""]
    props = s.get("properties", {})
    if not props:
        return lines + ["(no fields)", ""]
    required = set(s.get("required", ()))
    lines += ["| field | type | unit | default | allowed | description |", "|---|---|---|---|---|---|"]
    for key, field in props.items():
        # A field's own description, else the one its type carries (e.g. PlanePoint's "(x, z) ...").
        desc = field.get("description") or ""
        if not desc:
            for sub in [*field.get("anyOf", ()), *field.get("allOf", ())]:
                if "quantity" not in sub.get("description", "") and "$ref" not in sub:
                    desc = desc or sub.get("description", "")
        typ = field
        if "allOf" in field and len(field["allOf"]) == 1:
            typ = {**field, **field["allOf"][0]}
        lines.append("| " + " | ".join([f"`{key}`", _cell(_type(typ, defs)), _cell(_unit(typ)),
                                        _cell(_default(field, key in required)), _cell(_allowed(typ)),
                                        _cell(desc)]) + " |")
    return lines + [""]


def _order(schema: dict) -> list[str]:
    """Definitions in the order a reader meets them: breadth first from the root."""
    defs = schema.get("$defs", {})
    seen: list[str] = []

    def refs(node):
        if isinstance(node, dict):
            if "$ref" in node:
                yield node["$ref"].rsplit("/", 1)[-1]
            for v in node.values():
                yield from refs(v)
        elif isinstance(node, list):
            for v in node:
                yield from refs(v)

    queue = [schema]
    while queue:
        node = queue.pop(0)
        for name in refs(node.get("properties", {})):
            if name in defs and name not in seen:
                seen.append(name)
                queue.append(defs[name])
    return seen + [n for n in defs if n not in seen]


def reference_markdown(kind: str) -> str:
    """The field reference of a ``kind`` file: one table per block, linked by type."""
    schema = json_schema(kind)
    defs = schema.get("$defs", {})
    lines = [f"## {kind} file", ""]
    lines += _section(schema.get("title", kind), schema, defs)
    for name in _order(schema):
        lines += _section(name, defs[name], defs)
    return "\n".join(lines)
