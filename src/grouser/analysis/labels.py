"""Axis labels with units, one spelling for every figure grouser draws (plots, animation, report).

A label reads ``quantity [unit]``: ``height [m]``, ``acceleration [m/s²]``, ``torque [kN·m]``,
``slip [-]`` (a ratio: the unit ``1``). Channel units are the SI strings of results/channels.py
(``m/s^2``, ``N m``); ``unit_text`` turns them into the printed form. A figure that scales a
channel (kN for N) asks ``display_unit`` for the factor, so the label and the numbers agree.
"""
from __future__ import annotations

import re

import numpy as np

from ..results.channels import QUANTITY

# SI strings of channels.py -> how a label prints them.
_PRINTED = {"1": "-", "": "-", "m/s^2": "m/s²", "rad/s^2": "rad/s²", "N m": "N·m", "kN m": "kN·m",
            "N/m": "N/m", "N/m^3": "N/m³", "m^2": "m²"}
# Units shown with a prefix when the values are large: unit -> (threshold, factor, shown unit).
_SCALED = {"N": (1e4, 1e-3, "kN"), "N m": (1e4, 1e-3, "kN m"), "W": (1e4, 1e-3, "kW"), "Pa": (1e4, 1e-3, "kPa")}
# Units shown converted (angles in degrees read better than radians).
_CONVERTED = {"rad": (180 / np.pi, "deg")}


def unit_text(unit: str) -> str:
    """The printed form of an SI unit string: ``'m/s^2'`` -> ``'m/s²'``, ``'1'`` -> ``'-'``."""
    return _PRINTED.get(unit, unit.replace("^2", "²").replace("^3", "³"))


def axis_label(what: str, unit: str | None) -> str:
    """``'what [unit]'`` with the unit printed by ``unit_text``; ``what`` alone for None."""
    return what if unit is None else f"{what} [{unit_text(unit)}]"


def relabel(text: str) -> str:
    """A label written by hand (``'slip [1]'``, ``'torque [N m]'``) in the common spelling."""
    return re.sub(r"\[([^\]]*)\]$", lambda m: f"[{unit_text(m.group(1).strip())}]", text.strip())


def quantity(unit: str) -> str:
    """What a unit measures, for an axis shared by several channels: 'm/s' -> 'velocity'."""
    return QUANTITY.get(unit, "value")


def display_unit(unit: str, values=None) -> tuple[float, str]:
    """(factor, unit shown) for plotting values of SI ``unit``: angles in degrees, and forces,
    torques, powers and pressures with a k prefix when ``values`` reach 10^4 (always when None)."""
    if unit in _CONVERTED:
        return _CONVERTED[unit]
    if unit in _SCALED:
        limit, factor, shown = _SCALED[unit]
        if values is None:
            return factor, shown
        v = np.asarray(values, dtype=np.float64)
        v = v[np.isfinite(v)]
        if v.size and np.abs(v).max() >= limit:
            return factor, shown
    return 1.0, unit
