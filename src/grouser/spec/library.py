"""Browsing the built-in library (``grouser list``, ``show``, ``new``): each entry's file and a
one-line description, taken from the file's ``description:`` field or, failing that, its header
comment, so the listing says what the files say and cannot drift from them.

Kinds are the folders of ``grouser/library``: vehicles, scenarios, soils and studies are YAML
files named by their stem (``m113``); terrains are data files named with their extension
(``hill.png``), as a terrain's ``file:`` key names them.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import yaml

from ..errors import SpecError
from .io import library_dir

#: Plural (folder) names, in the order ``grouser list`` prints them.
KINDS = ("vehicles", "scenarios", "soils", "studies", "terrains")
#: Terrain data files the terrain loaders read (profile CSV, heightmap image, mesh).
TERRAIN_SUFFIXES = (".csv", ".png", ".obj", ".stl")


@dataclass(frozen=True)
class Entry:
    kind: str          # plural folder name, "vehicles"
    name: str          # what a file or the CLI names it by: "m113", "hill.png"
    path: Path
    description: str   # one line


def kind_of(word: str) -> str:
    """The folder name of a kind given singular or plural ("vehicle" -> "vehicles")."""
    plural = {"vehicle": "vehicles", "scenario": "scenarios", "soil": "soils", "study": "studies",
              "terrain": "terrains"}
    kind = plural.get(word, word)
    if kind not in KINDS:
        raise SpecError("kind", word, f"allowed: {', '.join(KINDS)}")
    return kind


def entries(kind: str) -> list[Entry]:
    """Every library entry of ``kind`` (singular or plural), sorted by name."""
    kind = kind_of(kind)
    d = library_dir(kind)
    if not d.is_dir():
        return []
    if kind == "terrains":
        files = [p for p in d.iterdir() if p.suffix.lower() in TERRAIN_SUFFIXES]
        return [Entry(kind, p.name, p, _terrain_description(p)) for p in sorted(files)]
    return [Entry(kind, p.stem, p, _yaml_description(p)) for p in sorted(d.glob("*.yaml"))]


def find(kind: str, name: str) -> Entry:
    """The library entry ``name`` of ``kind``; a SpecError listing the names if there is none."""
    kind = kind_of(kind)
    found = {e.name: e for e in entries(kind)}
    if kind == "terrains":
        # "hill" finds hill.png, as long as one file has that stem.
        stems = {}
        for e in found.values():
            stems.setdefault(e.path.stem, []).append(e)
        found.update({s: es[0] for s, es in stems.items() if len(es) == 1 and s not in found})
    if name not in found:
        names = ", ".join(e.name for e in entries(kind))
        raise SpecError(kind[:-1], name, f"not a library {kind[:-1]}; library {kind}: {names}")
    return found[name]


def header_comment(text: str, skip: int = 0) -> str:
    """The first comment block of a file (after at most ``skip`` other lines, such as a CSV's
    column names), without the ``#`` marks, as one paragraph."""
    lines, skipped = [], 0
    for line in text.splitlines():
        s = line.strip()
        if s.startswith("#"):
            lines.append(s.lstrip("#").strip())
        elif lines:
            break
        elif s:
            skipped += 1
            if skipped > skip:
                break
    return " ".join(x for x in lines if x)


# A sentence ends at a full stop before a capital, but not in "et al. 2010" or "Fig. 10".
_SENTENCE_END = re.compile(r"(?<!\bal)(?<!\bFig)(?<!\beq)(?<!\bsec)\.\s+(?=[A-Z(])")


def _first_sentence(text: str) -> str:
    text = " ".join(text.split())
    m = _SENTENCE_END.search(text)
    return text[:m.start()] if m else text.rstrip(".")


def _yaml_description(path: Path) -> str:
    text = path.read_text()
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError:
        data = None
    if isinstance(data, dict) and isinstance(data.get("description"), str) and data["description"].strip():
        return " ".join(data["description"].split())
    return _first_sentence(header_comment(text))


def _terrain_description(path: Path) -> str:
    if path.suffix.lower() == ".png":
        # An image carries no comment: say what it is and its size.
        from PIL import Image

        with Image.open(path) as im:
            return (f"heightmap image, {im.width} x {im.height} px, grayscale (black low, white high); "
                    "terrain type heightmap, file: " + path.name)
    kind = {".csv": "profile points x, z (m); terrain type profile",
            ".obj": "triangle mesh; terrain type mesh", ".stl": "triangle mesh; terrain type mesh"}[path.suffix.lower()]
    comment = _first_sentence(header_comment(path.read_text(errors="replace"), skip=1))
    return f"{comment} ({kind})" if comment else kind
