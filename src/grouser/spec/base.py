"""Common base for every spec: frozen, no unknown keys, every number finite, vectors of fixed
length; and the bounded number types the specs share.

Bounds are physical sanity limits, wide enough for any vehicle from a lab robot to a heavy tank,
narrow enough that a slip of the keyboard (a mass of 1e30 kg, a wheel 1e6 m from the hull) is
refused at the field instead of ending in an overflow, an allocation of terabytes or a run that
"passes" on nonsense. Each field's description states its bounds (added by Spec from the field's
own constraints, so the text and the check cannot disagree).
"""
from __future__ import annotations

from typing import Annotated

import annotated_types as at
from pydantic import BaseModel, ConfigDict, Field

from .units import Dimensionless, Length, Mass, unit_of

#: Largest distance of a vehicle part from the hull reference point, m.
MAX_VEHICLE_EXTENT = 50.0
#: Largest size of one vehicle part (a radius, a width, a pitch), m.
MAX_PART_SIZE = 20.0
#: Heaviest body, kg (a 200 t vehicle is 2e5 kg; the margin allows lumped test rigs).
MAX_MASS = 1e7
#: Largest principal moment of inertia, kg m^2.
MAX_INERTIA = 1e10
#: Largest distance from the world origin, m (terrain extents, start positions).
MAX_WORLD = 1e5


def _bound_text(f) -> str:
    lo = hi = ""
    for m in f.metadata:
        if isinstance(m, at.Ge):
            lo = f">= {m.ge:g}"
        elif isinstance(m, at.Gt):
            lo = f"> {m.gt:g}"
        elif isinstance(m, at.Le):
            hi = f"<= {m.le:g}"
        elif isinstance(m, at.Lt):
            hi = f"< {m.lt:g}"
    if not (lo or hi):
        return ""
    unit = unit_of(f.metadata)
    return "bounds: " + " and ".join(s for s in (lo, hi) if s) + (f" ({unit})" if unit and unit != "1" else "")


class Spec(BaseModel):
    """Frozen, strict about unknown keys (a typo is an error, not a silently ignored field), and
    refusing NaN and infinity in every float (a NaN mass would only show as a divergence later)."""

    model_config = ConfigDict(frozen=True, extra="forbid", populate_by_name=True, allow_inf_nan=False)

    @classmethod
    def __pydantic_init_subclass__(cls, **kwargs):
        # State every scalar field's bounds in its description (grouser show, JSON schema).
        changed = False
        for f in cls.model_fields.values():
            text = _bound_text(f)
            if text and "bounds:" not in (f.description or ""):
                f.description = f"{f.description}; {text}" if f.description else text
                changed = True
        if changed:
            cls.model_rebuild(force=True)


class At(ValueError):
    """A validator's error about a field below the model it checks: ``sub`` is the field's path
    relative to that model (``left.roadwheels[1].position``); spec/io.py appends it to the error's
    location, so the SpecError names the field itself and not the model."""

    def __init__(self, sub: str, message: str):
        self.sub = sub
        super().__init__(message)


def bounded(kind, lo=None, hi=None, *, gt=None, lt=None):
    """``kind`` (a float or a quantity type) limited to [lo, hi] (or (gt, lt))."""
    return Annotated[kind, Field(ge=lo, le=hi, gt=gt, lt=lt)]


PositiveLength = bounded(Length, gt=0, hi=MAX_PART_SIZE)
#: Smallest wheel, m: a smaller one's spin inertia at the track's speed ratio, J (r_eff / r)^2,
#: is no number a step can hold (the fuzz suite found 1e-300 m).
MIN_WHEEL_RADIUS = 1e-3
WheelRadius = bounded(Length, MIN_WHEEL_RADIUS, MAX_PART_SIZE)
NonNegativeLength = bounded(Length, 0, MAX_PART_SIZE)
PositiveMass = bounded(Mass, gt=0, hi=MAX_MASS)
NonNegativeMass = bounded(Mass, 0, MAX_MASS)
Coordinate = bounded(Length, -MAX_VEHICLE_EXTENT, MAX_VEHICLE_EXTENT)
WorldLength = bounded(Length, -MAX_WORLD, MAX_WORLD)
#: A friction coefficient: rubber on dry concrete is ~1, the bound leaves room for grousers in soil.
Friction = bounded(Dimensionless, 0, 5)
#: The bounds of a PlanePoint or Vector3 and of an Inertia3, for the descriptions of fields of
#: those types: a field's own description replaces its type's, so it states them itself.
WITHIN_VEHICLE = f"bounds: each coordinate within {MAX_VEHICLE_EXTENT:g} m of the hull reference"
INERTIA_BOUNDS = f"bounds: each >= 0 and <= {MAX_INERTIA:g}"
#: A point in a track's plane, hull frame: (x forward, z up), metres.
PlanePoint = Annotated[tuple[Coordinate, Coordinate], Field(
    description=f"(x, z) in the hull frame, m; {WITHIN_VEHICLE}")]
Vector3 = Annotated[tuple[Coordinate, Coordinate, Coordinate], Field(
    description=f"(x, y, z), m; {WITHIN_VEHICLE}")]
_Moment = bounded(float, 0, MAX_INERTIA)
#: Principal moments (Ixx, Iyy, Izz) in kg m^2, about the body's centre of mass, hull axes.
Inertia3 = Annotated[tuple[_Moment, _Moment, _Moment], Field(
    description=f"(Ixx, Iyy, Izz), kg m^2; {INERTIA_BOUNDS}")]
