"""Soft-soil descriptions: the soil file format users fill from bevameter tests.

A soil holds the parameters of the models of Madsen et al. 2010, section 4.2: Bekker's
pressure-sinkage law p = (k_c/b + k_phi) z^n (eq. 4.1), Mohr-Coulomb strength
tau_max = c + p tan(phi) (eq. 4.2), Janosi-Hanamoto shear tau = tau_max (1 - exp(-j/K)) (eq. 4.3)
and the unloading-reloading line p = p_u - k_u (z_u - z), k_u = k0 + A_u z_u (eqs. 4.4-4.5).

The file (YAML; every key below except ``name``, ``description``, ``source``, ``units`` and
``repetitive`` is required)::

    name: dry_sand                     # the file's stem for library soils
    description: nominal dry sand of the ATV study
    source: Madsen et al. 2010, Table 2    # required (non-empty) for library soils
    units: si                          # si (default) | wong, see below
    bekker: {k_c: 999.9, k_phi: 1.5284e6, n: 1.1}   # N/m^(n+1), N/m^(n+2), -
    mohr_coulomb: {c: 1040, phi: 28 deg}            # Pa (or "1.04 kPa"), angle (bare: rad)
    shear_modulus: 10 mm                            # Janosi-Hanamoto K, m (or with units)
    repetitive: {k0: 0, A_u: 5.03e8}                # N/m^3, N/m^4

``units: wong`` reads the bare numbers as Wong's tables print them (Theory of Ground Vehicles,
Table 2.3): k_c in kN/m^(n+1), k_phi in kN/m^(n+2), c in kPa and phi in degrees; they are
converted to SI on load (and the loaded spec then reads ``units: si``, so dumping and reloading
it is safe). Strings with units (``c: 1.04 kPa``, ``phi: 0.49 rad``) mean what they say in
either mode; ``shear_modulus`` and ``repetitive`` are always SI.

``repetitive`` defaults to k0 = 0 and A_u = 5.030e8 N/m^4: A_u is the value of Madsen et al.
2010, Table 2 (its nominal dry sand), the only repetitive-loading value the paper gives; it
gives no k0, and its table lists A_u alone, so k0 = 0 (k_u = A_u z_u) is taken as what its
sand used. For other soils this default is a placeholder, not a measurement.

Checks: n > 0; k_c >= 0 and k_phi >= 0, not both 0 (so k_c/b + k_phi > 0 for every plate width
b > 0); c >= 0; 0 <= phi < 90 deg; K > 0; k0, A_u >= 0, not both 0 (an unloading line needs a
slope). A bad file is a SpecError naming the field (``bekker.n: got -1; Input should be greater
than 0``).
"""
from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, ValidationError, field_validator, model_validator

from ..errors import SpecError
from .base import PositiveLength, Spec
from .units import Angle, Pressure

#: Default repetitive-loading parameters: Madsen et al. 2010, Table 2 (A_u); k0 = 0 (see above).
DEFAULT_K0 = 0.0
DEFAULT_A_U = 5.030e8

#: ``units: wong`` multiplies these bare numbers by 1000 (kN -> N, kPa -> Pa).
_WONG_KILO = (("bekker", "k_c"), ("bekker", "k_phi"), ("mohr_coulomb", "c"))

NonNegative = Annotated[float, Field(ge=0)]


class Bekker(Spec):
    """Pressure-sinkage parameters, p = (k_c/b + k_phi) z^n (Madsen et al. 2010, eq. 4.1)."""

    k_c: NonNegative = Field(
        description="cohesive modulus of deformation k_c, N/m^(n+1) (Wong, Theory of Ground Vehicles, Table "
                    "2.3 prints it in kN/m^(n+1): see units); k_c and k_phi may not both be 0")
    k_phi: NonNegative = Field(
        description="frictional modulus of deformation k_phi, N/m^(n+2) (Wong's Table 2.3: kN/m^(n+2))")
    n: Annotated[float, Field(gt=0)] = Field(
        description="sinkage exponent n, dimensionless (0.11 to 1.6 across the library's soils, from Wong's "
                    "Table 2.3 and Madsen et al. 2010, Table 1; 1.1 for their dry sand)")

    @model_validator(mode="after")
    def _some_stiffness(self):
        if self.k_c == 0 and self.k_phi == 0:
            raise ValueError("k_c/b + k_phi must be > 0 for every plate width b > 0: "
                             "k_c and k_phi may not both be 0")
        return self


class MohrCoulomb(Spec):
    """Shear strength, tau_max = c + p tan(phi) (Madsen et al. 2010, eq. 4.2)."""

    c: Annotated[Pressure, Field(ge=0)] = Field(
        description="cohesion c, Pa (\"1.04 kPa\"; Wong's Table 2.3 prints kPa: see units); 0 for a dry sand")
    phi: Angle = Field(
        description="angle of internal shearing resistance phi, rad (or \"28 deg\"; a bare number is radians "
                    "unless units: wong); bounds: >= 0 and < 90 deg")

    @field_validator("phi")
    @classmethod
    def _phi_range(cls, v):
        if not 0.0 <= v < 0.5 * math.pi:
            raise ValueError(f"phi must be at least 0 and below 90 deg (read as {math.degrees(v):.6g} deg; "
                             "a bare number is radians, write \"28 deg\" for degrees)")
        return v


class Repetitive(Spec):
    """Unloading-reloading slope k_u = k0 + A_u z_u (Madsen et al. 2010, eqs. 4.4-4.5)."""

    k0: NonNegative = Field(
        DEFAULT_K0, description="unloading-reloading slope k_u at z_u = 0, N/m^3; default 0 (Madsen et al. 2010 "
                                "give none; see the module docstring); k0 and A_u may not both be 0")
    A_u: NonNegative = Field(
        DEFAULT_A_U, description="growth of the unloading-reloading slope with the sinkage z_u reached before "
                                 "unloading, N/m^4; default 5.03e8, Madsen et al. 2010, Table 2 (their dry sand; "
                                 "a placeholder for other soils)")

    @model_validator(mode="after")
    def _some_slope(self):
        if self.k0 == 0 and self.A_u == 0:
            raise ValueError("k0 and A_u may not both be 0: the unloading line k_u = k0 + A_u z_u needs a slope")
        return self


class Soil(Spec):
    """A homogeneous soft soil: Bekker's sinkage, Mohr-Coulomb strength, Janosi-Hanamoto shear and
    repetitive loading (Madsen et al. 2010, section 4.2; the file format is in the module docstring)."""

    name: str = Field("soil", description="the soil's name, named in messages about it; library soils "
                                          "use their file's stem; default \"soil\"")
    description: str = Field("", description="one line saying what the soil is, shown by grouser list; "
                                             "default empty")
    source: str = Field("", description="where the numbers come from (a bevameter test, Wong's Table 2.3, a "
                                        "paper); required for library soils, default empty")
    units: Literal["si", "wong"] = Field(
        "si", description="units of the bare numbers written in the file: si (default), or wong: k_c in "
                          "kN/m^(n+1), k_phi in kN/m^(n+2), c in kPa and phi in degrees, as Wong's Table 2.3 "
                          "prints them; the loaded spec is always SI")
    bekker: Bekker = Field(description="Bekker's pressure-sinkage parameters (Madsen et al. 2010, eq. 4.1)")
    mohr_coulomb: MohrCoulomb = Field(description="Mohr-Coulomb shear strength (Madsen et al. 2010, eq. 4.2)")
    shear_modulus: PositiveLength = Field(
        description="Janosi-Hanamoto shear deformation modulus K, m: the shear displacement j at which the "
                    "shear stress reaches 63 % of its maximum (Madsen et al. 2010, eq. 4.3); 0.6 to 2.5 cm across "
                    "the library's soils")
    repetitive: Repetitive = Field(
        Repetitive(), description="unloading and reloading (Madsen et al. 2010, eqs. 4.4-4.5); default k0 = 0, "
                                  "A_u = 5.03e8 N/m^4 from their Table 2")

    @model_validator(mode="before")
    @classmethod
    def _from_wong_units(cls, data):
        if not isinstance(data, dict) or data.get("units") != "wong":
            return data
        data = copy.deepcopy(data)
        for group, key in _WONG_KILO:
            block = data.get(group)
            if isinstance(block, dict) and _is_bare_number(block.get(key)):
                block[key] = 1000.0 * float(block[key])
        mc = data.get("mohr_coulomb")
        if isinstance(mc, dict) and _is_bare_number(mc.get("phi")):
            mc["phi"] = math.radians(float(mc["phi"]))
        data["units"] = "si"
        return data


def _is_bare_number(v) -> bool:
    if isinstance(v, bool):
        return False
    if isinstance(v, (int, float)):
        return True
    if isinstance(v, str):
        try:
            float(v)
        except ValueError:
            return False
        return True
    return False


def load_soil(ref: str | Path | dict, root: str = "") -> Soil:
    """A Soil from a library name (``dry_sand``), a YAML path or a dict; raises SpecError.

    ``root`` prefixes the error paths (``terrain.soil`` when a scenario holds the soil).
    A library soil must name its ``source``.
    """
    from . import files as io

    if isinstance(ref, dict):
        data, library = copy.deepcopy(ref), False
    else:
        path = io._resolve(str(ref), "soils", root or "soil", None)
        data = io._read_yaml(path, root or "soil")
        library = path.resolve().parent == io.library_dir("soils").resolve()
    try:
        soil = Soil.model_validate(data)
    except ValidationError as exc:
        raise io.validation_to_spec_error(exc, root, data) from None
    if library and not soil.source.strip():
        raise SpecError(f"{root}.source" if root else "source", soil.source,
                        "a library soil must say where its numbers come from")
    return soil
