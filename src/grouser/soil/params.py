"""The soil parameters packed into one float row, so a kernel takes one array.

Columns are module constants, which Numba folds (like ``build/layout.py``). ``soil_params``
packs a validated ``grouser.spec.soil.Soil`` (SI units). tan(phi) is stored rather than phi:
the kernels only ever need the tangent.
"""
from __future__ import annotations

import math

import numpy as np

from ..model.soil import SOIL_KC, SOIL_KPHI, SOIL_N, SOIL_C, SOIL_TANPHI, SOIL_K, SOIL_K0, SOIL_AU, SOIL_NCOL  # noqa: F401 (columns, used and re-exported)



def soil_params(soil) -> np.ndarray:
    """(SOIL_NCOL,) float64 row of a ``Soil`` spec."""
    p = np.empty(SOIL_NCOL)
    p[SOIL_KC] = soil.bekker.k_c
    p[SOIL_KPHI] = soil.bekker.k_phi
    p[SOIL_N] = soil.bekker.n
    p[SOIL_C] = soil.mohr_coulomb.c
    p[SOIL_TANPHI] = math.tan(soil.mohr_coulomb.phi)
    p[SOIL_K] = soil.shear_modulus
    p[SOIL_K0] = soil.repetitive.k0
    p[SOIL_AU] = soil.repetitive.A_u
    return p
