"""The soil parameters packed into one float row, so a kernel takes one array.

Columns are module constants, which Numba folds (like ``build/layout.py``). ``soil_params``
packs a validated ``grouser.spec.soil.Soil`` (SI units). tan(phi) is stored rather than phi:
the kernels only ever need the tangent.
"""
from __future__ import annotations

import math

import numpy as np

# soil params (SOIL_NCOL,): one soil.
SOIL_KC = 0              # Bekker cohesive modulus k_c, N/m^(n+1)
SOIL_KPHI = 1            # Bekker frictional modulus k_phi, N/m^(n+2)
SOIL_N = 2               # Bekker sinkage exponent n
SOIL_C = 3               # cohesion c, Pa
SOIL_TANPHI = 4          # tan(phi), phi the angle of internal shearing resistance
SOIL_K = 5               # Janosi-Hanamoto shear deformation modulus K, m
SOIL_K0 = 6              # unloading slope at z_u = 0, N/m^3
SOIL_AU = 7              # growth of the unloading slope with z_u, N/m^4
SOIL_NCOL = 8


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
