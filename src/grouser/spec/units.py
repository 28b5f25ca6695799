"""Quantities in specs: bare SI numbers, or strings with units ("15 km/h", "270 deg/s").

pint is loaded only when a string with a unit is met, so validating a file of bare numbers stays
instant.
"""
from __future__ import annotations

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
