"""Channel names: units guessed from a dotted name, axis labels, glob selection and suggestions.

Channels are dotted names (DESIGN.md "Conventions"): ``chassis.vel.x``, ``left.roadwheel1.load``,
``left.sprocket.torque``. Every channel is in SI units; angles are radians.
"""
from __future__ import annotations

import difflib
import fnmatch
from collections.abc import Iterable, Mapping

# The unit of a channel follows from its last part, or from the part before an axis letter.
_UNIT_OF_PART = {
    "pos": "m", "vel": "m/s", "acc": "m/s^2", "angvel": "rad/s", "angacc": "rad/s^2",
    "force": "N", "load": "N", "tension": "N", "torque": "N m", "moment": "N m",
    "pitch": "rad", "roll": "rad", "yaw": "rad", "angle": "rad", "heading": "rad",
    "rate": "rad/s", "omega": "rad/s", "slip": "1", "sinkage": "m", "travel": "m",
    "deflection": "m", "power": "W", "energy": "J", "pressure": "Pa",
}
# Parts that name a rotating body: their ``speed`` is an angular speed.
_ROTATING = ("sprocket", "idler", "roadwheel", "roller", "wheel")

#: What a unit measures, for axis labels shared by several channels.
QUANTITY = {
    "m": "position", "m/s": "velocity", "m/s^2": "acceleration", "rad": "angle",
    "rad/s": "angular speed", "rad/s^2": "angular acceleration", "N": "force", "N m": "torque",
    "1": "ratio", "W": "power", "J": "energy", "Pa": "pressure", "s": "time",
}


def unit_of(name: str) -> str:
    """Best guess of a channel's SI unit from its name; '' when the name says nothing.

    >>> unit_of("chassis.vel.x"), unit_of("left.sprocket.speed"), unit_of("left.slip")
    ('m/s', 'rad/s', '1')
    """
    parts = name.split(".")
    last = parts[-1]
    if last in ("x", "y", "z") and len(parts) > 1:
        last = parts[-2]
    if last == "speed":
        owner = parts[-2] if len(parts) > 1 else ""
        return "rad/s" if owner.startswith(_ROTATING) else "m/s"
    return _UNIT_OF_PART.get(last, "")


def label(name: str, unit: str | None = None) -> str:
    """Axis or column label ``'chassis.vel.x [m/s]'``; no brackets when the unit is unknown."""
    unit = unit_of(name) if unit is None else unit
    return f"{name} [{unit}]" if unit else name


def common_suffix(names: list[str]) -> str:
    """The dotted suffix ``names`` share (``pos.z`` of ``left.roadwheel1.pos.z`` and
    ``left.roadwheel2.pos.z``), or '' if none."""
    common: list[str] = []
    for parts in zip(*(reversed(n.split(".")) for n in names)):
        if len(set(parts)) != 1:
            break
        common.insert(0, parts[0])
    return ".".join(common)


def group_label(names: list[str], unit: str) -> str:
    """Label for an axis shared by ``names``: their common dotted suffix (``pos.z [m]``) or what
    the unit measures (``force [N]``)."""
    if len(names) == 1:
        return label(names[0], unit)
    text = common_suffix(names) or QUANTITY.get(unit, "value")
    return f"{text} [{unit}]" if unit else text


def suggest(name: str, names: Iterable[str], n: int = 5) -> str:
    """A sentence naming the channels closest to ``name`` (for error messages)."""
    names = list(names)
    close = difflib.get_close_matches(name, names, n=n, cutoff=0.5)
    if not close:
        # Dotted names differ mostly in one part; match on the last part as a fallback.
        leaf = name.rsplit(".", 1)[-1]
        close = [c for c in names if c.rsplit(".", 1)[-1] == leaf][:n]
    return f"did you mean {', '.join(close)}?" if close else f"{len(names)} channels; see Result.channels"


def expand(patterns: Iterable[str], names: Iterable[str], strict: bool = True) -> list[str]:
    """Channel names matching ``patterns`` (exact names or globs such as ``left.roadwheel*.pos.z``),
    in the order of the patterns, each name once. A pattern that matches nothing is a KeyError,
    or is skipped when ``strict`` is false."""
    names = list(names)
    out: list[str] = []
    for pat in patterns:
        hits = [pat] if pat in names else fnmatch.filter(names, pat)
        if not hits and strict:
            raise KeyError(f"no channel matches {pat!r}; {suggest(pat, names)}")
        out.extend(h for h in hits if h not in out)
    return out


def group_by_unit(names: Iterable[str], units: Mapping[str, str]) -> dict[str, list[str]]:
    """Channels grouped by unit, groups in the order their first channel appears."""
    groups: dict[str, list[str]] = {}
    for n in names:
        groups.setdefault(units.get(n, unit_of(n)), []).append(n)
    return groups
