"""Repetitive loading: unloading and reloading from the deepest sinkage reached (Madsen et al.
2010, eqs. 4.4 and 4.5, Fig. 7):

    p   = p_u - k_u (z_u - z)        for z < z_u            (4.4)
    k_u = k0 + A_u z_u                                      (4.5)

z_u is the deepest sinkage the soil has reached (m, below the undisturbed surface) and p_u the
virgin pressure there (eq. 4.1, with the plate's b). Below z_u the soil answers along the
straight unloading-reloading line A-B of Fig. 7; past z_u it is back on the virgin curve (A-C).
p never goes below 0 (soil does not pull): the line meets p = 0 at the plastic sinkage
z_p = z_u - p_u / k_u, the depth of the rut the load leaves.

One guard beyond the paper: the line is never shallower than the secant p_u / z_u to the
undisturbed surface, k_u = max(k0 + A_u z_u, p_u / z_u). Eq. 4.5 gives less at small z_u (with
k0 small and n < 2, k0 + A_u z_u falls faster than p_u / z_u ~ z_u^(n-1); below 1.6 mm for the
dry sand of Table 2 under a 0.2 m plate, below 12 mm for heavy clay with that A_u); there the
soil would rebound above its undisturbed surface and push on a plate lying on it. With the
guard it rebounds to that surface at most (z_p = 0, no rut) and the pressure stays continuous.
Wherever k0 + A_u z_u >= p_u / z_u the result is eq. 4.4 exactly.

Scalar kernels over the packed parameter row (``soil.params``) and the soil's memory z_u.
"""
from __future__ import annotations

from .._jit import njit
from .bekker import bekker_pressure
from .params import SOIL_AU, SOIL_K0, SOIL_KC, SOIL_KPHI, SOIL_N


@njit
def unload_slope(k0, A_u, z_u):
    """k_u = k0 + A_u z_u, N/m^3 (eq. 4.5)."""
    return k0 + A_u * z_u


@njit(inline="always")
def unload_pressure(p_u, k0, A_u, z_u, z):
    """Eq. 4.4 below z_u (0 < z < z_u), from the virgin pressure p_u at z_u, with the secant
    guard above; never below 0. Kernels that keep z_u^n per cell pass p_u without a power."""
    p = p_u - max(k0 + A_u * z_u, p_u / z_u) * (z_u - z)
    return p if p > 0.0 else 0.0


@njit(inline="always")
def rut_depth(p_u, k0, A_u, z_u):
    """Depth (m) of the rut left by unloading from z_u > 0 (m) with virgin pressure p_u there:
    where eq. 4.4 meets p = 0, >= 0."""
    z_p = z_u - p_u / max(k0 + A_u * z_u, p_u / z_u)
    return z_p if z_p > 0.0 else 0.0


@njit
def reload_pressure(k_c, k_phi, n, k0, A_u, b, z_u, z):
    """Pressure (Pa) at sinkage z (m) of soil that has been down to z_u (m), plate width b (m):
    eq. 4.4 below z_u (with the secant guard above), the virgin curve (eq. 4.1) at and past it,
    never below 0."""
    if z <= 0.0:
        return 0.0
    if z >= z_u:
        return bekker_pressure(k_c, k_phi, n, b, z)
    return unload_pressure(bekker_pressure(k_c, k_phi, n, b, z_u), k0, A_u, z_u, z)


@njit
def plastic_sinkage(k_c, k_phi, n, k0, A_u, b, z_u):
    """Depth (m) of the rut left by unloading from z_u (m): where eq. 4.4 meets p = 0, >= 0."""
    if z_u <= 0.0:
        return 0.0
    return rut_depth(bekker_pressure(k_c, k_phi, n, b, z_u), k0, A_u, z_u)


@njit
def soil_pressure(params, b, z_u, z):
    """``reload_pressure`` for the packed soil row ``params`` (SOIL_NCOL,)."""
    return reload_pressure(params[SOIL_KC], params[SOIL_KPHI], params[SOIL_N], params[SOIL_K0], params[SOIL_AU],
                           b, z_u, z)


@njit
def soil_plastic_sinkage(params, b, z_u):
    """``plastic_sinkage`` for the packed soil row ``params`` (SOIL_NCOL,)."""
    return plastic_sinkage(params[SOIL_KC], params[SOIL_KPHI], params[SOIL_N], params[SOIL_K0], params[SOIL_AU],
                           b, z_u)
