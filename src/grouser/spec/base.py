"""Common base for every spec: frozen, no unknown keys, vectors of fixed length."""
from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field

from .units import Length, Mass


class Spec(BaseModel):
    """Frozen, strict about unknown keys (a typo is an error, not a silently ignored field)."""

    model_config = ConfigDict(frozen=True, extra="forbid", populate_by_name=True)


PositiveLength = Annotated[Length, Field(gt=0)]
NonNegativeLength = Annotated[Length, Field(ge=0)]
PositiveMass = Annotated[Mass, Field(gt=0)]
#: A point in a track's plane, hull frame: (x forward, z up), metres.
PlanePoint = Annotated[tuple[Length, Length], Field(description="(x, z) in the hull frame, m")]
Vector3 = Annotated[tuple[Length, Length, Length], Field(description="(x, y, z), m")]
#: Principal moments (Ixx, Iyy, Izz) in kg m^2, about the body's centre of mass, hull axes.
Inertia3 = Annotated[
    tuple[Annotated[float, Field(ge=0)], Annotated[float, Field(ge=0)], Annotated[float, Field(ge=0)]],
    Field(description="(Ixx, Iyy, Izz), kg m^2"),
]
