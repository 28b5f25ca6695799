"""Quantities in specs: bare SI numbers, or strings with units ("15 km/h", "270 deg/s").

A number followed by one of the common units in ``FAST`` (m, mm, km/h, deg/s, kN, ...) is
converted by its factor; anything else goes to pint, which is loaded only then (importing it
and reading its definitions is ~0.5 s, a tenth of a warm demo). tests/spec/test_units.py checks
every factor in ``FAST`` against pint's conversion of the same text.
"""
from __future__ import annotations

import math
from functools import lru_cache
from typing import Annotated

from pydantic import BeforeValidator, PlainSerializer


class Unit(str):
    """Marks a quantity type with its SI unit (spec/base.py states it beside the bounds)."""


def unit_of(metadata) -> str:
    """The SI unit of a field's metadata, or ""."""
    return next((str(m) for m in metadata if isinstance(m, Unit)), "")


@lru_cache(maxsize=1)
def _registry():
    import pint

    # pint parses its definitions file on every start (~0.2 s); its own disk cache (the user's
    # cache folder) cuts that to ~0.07 s. Where that folder cannot be written, parse as before.
    try:
        return pint.UnitRegistry(cache_folder=":auto:")
    except OSError:
        return pint.UnitRegistry()


_DEG = math.pi / 180.0

#: {unit text: (SI unit, factor)}: the units the library's files and the docs write. Only a
#: quantity whose type asks for that SI unit takes this path; any other pair (a dimension error
#: included) is pint's to read and to explain.
FAST = {
    "m": ("m", 1.0), "mm": ("m", 1e-3), "cm": ("m", 1e-2), "km": ("m", 1e3),
    "s": ("s", 1.0), "ms": ("s", 1e-3), "min": ("s", 60.0),
    "kg": ("kg", 1.0), "t": ("kg", 1e3),
    "m/s": ("m/s", 1.0), "km/h": ("m/s", 1000.0 / 3600.0),
    "rad": ("rad", 1.0), "deg": ("rad", _DEG),
    "rad/s": ("rad/s", 1.0), "deg/s": ("rad/s", _DEG), "rpm": ("rad/s", 2.0 * math.pi / 60.0),
    "N": ("N", 1.0), "kN": ("N", 1e3),
    "N*m": ("N*m", 1.0), "kN*m": ("N*m", 1e3),
    "N/m": ("N/m", 1.0), "kN/m": ("N/m", 1e3),
    "N*s/m": ("N*s/m", 1.0), "kN*s/m": ("N*s/m", 1e3),
    "N*m/rad": ("N*m/rad", 1.0), "kN*m/rad": ("N*m/rad", 1e3),
    "Pa": ("Pa", 1.0), "kPa": ("Pa", 1e3), "MPa": ("Pa", 1e6),
}


def _fast(text: str, unit: str):
    """``text`` in ``unit`` by FAST's factor, or None where pint must read it."""
    number, _, rest = text.partition(" ")
    entry = FAST.get(rest.strip())
    if entry is None or entry[0] != unit:
        return None
    try:
        value = float(number)
    except ValueError:
        return None
    return value if entry[1] == 1.0 else value * entry[1]


def to_si(value, unit: str) -> float:
    """Convert ``value`` (number or string such as "2 deg") to a float in the SI ``unit``."""
    if isinstance(value, bool):
        raise ValueError(f"expected a number in {unit}, not a boolean")
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        text = value.strip()
        try:
            return float(text)
        except ValueError:
            pass
        fast = _fast(text, unit)
        if fast is not None:
            return fast
        import pint

        ureg = _registry()
        try:
            q = ureg.Quantity(text)
        except Exception as exc:  # pint's parser raises many kinds (a tokenizer error on "(" too)
            raise ValueError(f"cannot read {value!r} as a quantity in {unit}: {exc}") from None
        try:
            return float(q.to(unit if unit != "1" else "dimensionless").magnitude)
        except pint.errors.DimensionalityError:
            raise ValueError(f"{value!r} has units of {q.units:~}, expected {unit}") from None
    raise ValueError(f"expected a number or a string with units of {unit}")


def quantity(unit: str):
    """Annotated float that accepts a bare SI number or a string with units convertible to ``unit``."""
    return Annotated[float, BeforeValidator(lambda v: to_si(v, unit)), PlainSerializer(float), Unit(unit)]


Length = quantity("m")
Mass = quantity("kg")
Time = quantity("s")
Speed = quantity("m/s")
Angle = quantity("rad")
AngularSpeed = quantity("rad/s")
Force = quantity("N")
Torque = quantity("N*m")
Stiffness = quantity("N/m")
Damping = quantity("N*s/m")
RotStiffness = quantity("N*m/rad")
RotDamping = quantity("N*m*s/rad")
Pressure = quantity("Pa")
Dimensionless = quantity("1")
