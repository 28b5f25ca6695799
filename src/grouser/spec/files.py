"""Spec files on disk: the library's folders, reading YAML safely (size, encoding, nesting and
alias limits), resolving library names and paths, dotted-path overrides, and turning pydantic's
errors into a SpecError that names the field. Imports no spec model, so every model may use it.
"""
from __future__ import annotations

import re
from importlib import resources
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from ..errors import SpecError

_LIBRARY_KINDS = ("vehicles", "scenarios", "soils", "terrains", "studies")
_FILE_KEYS = ("file",)


def library_dir(kind: str) -> Path:
    if kind not in _LIBRARY_KINDS:
        raise SpecError("kind", kind, f"allowed: {', '.join(_LIBRARY_KINDS)}")
    return Path(str(resources.files("grouser") / "library" / kind))


def library_names(kind: str) -> list[str]:
    d = library_dir(kind)
    return sorted(p.stem for p in d.glob("*.yaml")) if d.is_dir() else []


#: Largest spec file read, bytes: a vehicle with every part written out is ~20 kB.
MAX_FILE_BYTES = 4 * 2 ** 20
#: Deepest nesting of mappings and lists a spec file may have (a vehicle nests ~8 deep).
MAX_DEPTH = 100
#: Most nodes a file may hold once its aliases are expanded (a library vehicle has ~1500): a
#: "billion laughs" file of a few hundred bytes expands to ~1e9 nodes when pydantic walks it.
MAX_NODES = 200_000


class _TooDeep(Exception):
    pass


class BoundedLoader(yaml.SafeLoader):
    """yaml.SafeLoader that refuses nesting deeper than MAX_DEPTH while it composes (before
    Python's recursion limit is met); `bounded_load` also counts the nodes aliases expand to."""

    def __init__(self, stream):
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent, index):
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise _TooDeep(self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


def _expanded_size(root) -> int:
    """Nodes of the tree ``root`` stands for with every alias expanded, counted without expanding
    (each node's size is kept by identity); stops counting once past MAX_NODES."""
    size: dict[int, int] = {}
    stack = [(root, False)]
    while stack:
        node, done = stack.pop()
        if id(node) in size and not done:
            continue
        if isinstance(node, yaml.ScalarNode):
            size[id(node)] = 1
            continue
        kids = [c for kv in node.value for c in kv] if isinstance(node, yaml.MappingNode) else list(node.value)
        if done:
            size[id(node)] = min(1 + sum(size.get(id(c), 0) for c in kids), MAX_NODES + 1)
        else:
            size[id(node)] = 0   # in progress: an alias back to it (a recursive anchor) counts 0
            stack.append((node, True))
            stack.extend((c, False) for c in kids if id(c) not in size)
    return size[id(root)]


def bounded_load(text: str, what: str = "yaml", source: str = ""):
    """yaml.safe_load with the limits above; raises SpecError(what, source, ...) when one is hit
    or the text is not valid YAML."""
    loader = None
    try:
        loader = BoundedLoader(text)   # the reader checks the characters here already
        node = loader.get_single_node()
        if node is None:
            return None
        n = _expanded_size(node)
        if n > MAX_NODES:
            raise SpecError(what, source, f"the YAML expands to more than {MAX_NODES} values through "
                                          f"its aliases (&anchor / *alias); write it out, or use fewer")
        return loader.construct_document(node)
    except _TooDeep as exc:
        mark = exc.args[0]
        raise SpecError(what, source, f"nested deeper than {MAX_DEPTH} levels at line {mark.line + 1}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise SpecError(what, source, f"not valid YAML{where}: {getattr(exc, 'problem', None) or exc}") from None
    except RecursionError:
        raise SpecError(what, source, f"nested too deep (at most {MAX_DEPTH} levels)") from None
    finally:
        if loader is not None:
            loader.dispose()


def read_text(path: Path, what: str, max_bytes: int = MAX_FILE_BYTES) -> str:
    """The UTF-8 text of a regular file of at most ``max_bytes``; SpecError(what, path, ...) for a
    file that cannot be read, is not a regular file, is too large, or is binary or not UTF-8."""
    path = Path(path)
    try:
        if not path.is_file():
            raise SpecError(what, str(path), "not a regular file")
        size = path.stat().st_size
        if size > max_bytes:
            raise SpecError(what, str(path), f"{size} bytes; a spec file is at most {max_bytes} bytes")
        raw = path.read_bytes()[:max_bytes + 1]
    except OSError as exc:
        raise SpecError(what, str(path), f"cannot read the file: {exc.strerror or exc}") from None
    if raw.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise SpecError(what, str(path), "a UTF-16 file; save it as UTF-8 text")
    if b"\0" in raw:
        raise SpecError(what, str(path), "a binary file (it holds NUL bytes); expected UTF-8 text")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        raise SpecError(what, str(path), f"not UTF-8 text (byte {raw[exc.start]:#04x} on line {line})") from None


def _read_yaml(path: Path, what: str) -> dict:
    data = bounded_load(read_text(path, what), what, str(path))
    if not isinstance(data, dict):
        raise SpecError(what, str(path), "the file must hold a mapping of keys to values")
    return data


def _resolve(ref: str, kind: str, what: str, base: Path | None) -> Path:
    """A library name (``m113``) or a path (relative to ``base``)."""
    p = Path(ref)
    candidates = [p] if p.is_absolute() else ([base / p] if base else []) + [p]
    for c in candidates:
        if c.is_file():
            return c
    lib = library_dir(kind) / f"{ref}.yaml"
    if lib.is_file():
        return lib
    names = ", ".join(library_names(kind))
    raise SpecError(what, ref, f"not a file and not a library {kind[:-1]}; library {kind}: {names}")


def _absolutize_files(d: Any, base: Path) -> Any:
    # Terrain files are relative to the file that names them, wherever the run starts.
    if isinstance(d, dict):
        out = {}
        for k, v in d.items():
            if k in _FILE_KEYS and isinstance(v, str) and not Path(v).is_absolute():
                cand = base / v
                if not cand.exists():
                    lib = library_dir("terrains") / v
                    cand = lib if lib.exists() else cand
                out[k] = str(cand)
            else:
                out[k] = _absolutize_files(v, base)
        return out
    if isinstance(d, list):
        return [_absolutize_files(v, base) for v in d]
    return d


_TOKEN = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def _split_path(path: str) -> list[str | int]:
    parts: list[str | int] = []
    pos = 0
    for m in _TOKEN.finditer(path):
        if m.start() != pos and path[pos:m.start()] != ".":
            raise SpecError("overrides", path, "a dotted path such as vehicle.tracks.left.roadwheels[2].radius")
        parts.append(m.group(1) if m.group(1) is not None else int(m.group(2)))
        pos = m.end()
    if not parts or pos != len(path):
        raise SpecError("overrides", path, "a dotted path such as vehicle.tracks.left.roadwheels[2].radius")
    return parts


def set_path(data: dict, path: str, value: Any) -> None:
    """Set ``value`` at the dotted ``path`` inside nested dicts and lists (in place)."""
    parts = _split_path(path)
    node: Any = data
    for i, key in enumerate(parts[:-1]):
        nxt = parts[i + 1]
        if isinstance(key, int):
            if not isinstance(node, list) or key >= len(node):
                raise SpecError(path, value, f"{_fmt(parts[:i + 1])} is not an existing list item")
            node = node[key]
        else:
            if not isinstance(node, dict):
                raise SpecError(path, value, f"{_fmt(parts[:i])} is not a mapping")
            if key not in node or node[key] is None:
                node[key] = [] if isinstance(nxt, int) else {}
            elif isinstance(node[key], str) and key == "right" and node[key] == "mirror":
                raise SpecError(path, value, "cannot patch a mirrored side; write it out in full")
            node = node[key]
    last = parts[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise SpecError(path, value, f"{_fmt(parts)} is not an existing list item")
        node[last] = value
    else:
        if not isinstance(node, dict):
            raise SpecError(path, value, f"{_fmt(parts[:-1])} is not a mapping")
        node[last] = value


def _fmt(parts) -> str:
    s = ""
    for p in parts:
        s += f"[{p}]" if isinstance(p, int) else (f".{p}" if s else p)
    return s


def parse_assignment(text: str) -> tuple[str, Any]:
    """``key=value`` from the command line; the value is read as YAML (numbers, lists, "15 km/h")."""
    if "=" not in text:
        raise SpecError("--set", text, "key=value, e.g. vehicle.hull.mass=9000")
    key, raw = text.split("=", 1)
    try:
        value = bounded_load(raw, "--set", text)
    except SpecError as exc:
        if "not valid YAML" not in exc.allowed:
            raise
        value = raw
    return key.strip(), value


def validation_to_spec_error(exc: ValidationError, root: str = "", data: Any = None) -> SpecError:
    """One SpecError for all the problems pydantic found; ``data`` is the validated input, used to
    tell the keys the user wrote from the union tags pydantic inserts into locations."""
    problems = []
    for err in exc.errors():
        loc = _user_loc(err["loc"], data)
        ctx = err.get("ctx") or {}
        sub = getattr(ctx.get("error"), "sub", None)   # spec.base.At: a field below the model
        path = _fmt(([root] if root else []) + list(loc) + ([sub] if sub else []))
        msg = err["msg"].removeprefix("Value error, ")
        value = err.get("input") if err["type"] not in ("missing",) else None
        if err["type"] == "extra_forbidden":
            msg = "unknown field (check the spelling)"
        elif err["type"] == "missing":
            msg = "required field is missing"
        elif err["type"] == "union_tag_invalid":
            msg = f"type must be one of {ctx.get('expected_tags', '')}"
            value = ctx.get("tag")
        elif err["type"] == "union_tag_not_found":
            msg = "a `type` key is required: it selects which kind this is"
        elif err["type"] == "literal_error":
            msg = f"allowed: {ctx.get('expected', '')}"
        if isinstance(value, (dict, list)):
            value = None
        problems.append((path, value, msg, err["type"] == "literal_error"))
    # A union's members each report on the same field (step: 'auto' or a time): the literal's
    # "allowed" joins the other member's message instead of standing as a problem of its own.
    literal = {p: m for p, _, m, lit in problems if lit}
    kept = [(p, v, m) for p, v, m, lit in problems if not (lit and any(q == p and not l2 for q, _, _, l2 in problems))]
    kept = [(p, v, m + (f" ({literal[p]})" if p in literal and not m.startswith("allowed") else "")) for p, v, m in kept]
    path, value, allowed = kept[0]
    return SpecError(path, value, allowed, problems=kept)


def _user_loc(loc, data: Any) -> list:
    # Walk the input alongside the location. At a mapping the user wrote with a `type`, the step
    # equal to that type is the discriminator tag pydantic inserts before the member's fields,
    # once, even where a field shares its name (`driver: {type: path, path: [...]}` gives
    # driver.path.path[1] for a bad point, driver.path.look_ahead for a bad look-ahead); a step
    # that is a key the user wrote is kept (`step`, `initial.speed`); any other step at a
    # mapping is a missing field, unless it is a type or validator name pydantic inserted (or,
    # at a mapping without a `type`, a union tag). Without the input, only the names decide.
    out, node, known, tagged = [], data, data is not None, False
    for p in loc:
        if isinstance(p, int):
            out.append(p)
            node = node[p] if isinstance(node, list) and p < len(node) else None
            tagged = False
        elif known and isinstance(node, dict):
            tag = node.get("type")
            if not tagged and isinstance(tag, str) and p == tag:
                tagged = True
            elif p in node:
                out.append(p)
                node = node[p]
                tagged = False
            elif not (_is_type_name(p) or (not isinstance(tag, str) and _is_union_tag(p))):
                out.append(p)
                node = None
        elif not (_is_type_name(p) or _is_union_tag(p)):
            out.append(p)
            node = None
    return out


def _is_type_name(p: str) -> bool:
    # The names pydantic gives a plain union's members and a validator's wrapper in locations.
    return p in {"float", "Table", "function-before[<lambda>(), float]", "tagged-union[Table,float]"} \
        or p.startswith(("function-", "literal[", "tagged-union["))


def _is_union_tag(p: str) -> bool:
    # The discriminator tags of the spec's unions (spec/vehicle.py, driver.py, terrain.py).
    return p in {"plane", "profile", "heightmap", "mesh", "stairs", "step", "bump", "ditch", "iso8608",
                 "torsion_arm", "linear", "rigid", "spring", "constant_force", "hydraulic", "slider", "arm",
                 "sprocket_speed", "sprocket_torque", "speed", "path", "none"} or _is_type_name(p)
