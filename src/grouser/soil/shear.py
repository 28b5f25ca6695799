"""Soil shear: Mohr-Coulomb strength and Janosi-Hanamoto shear stress (Madsen et al. 2010,
eqs. 4.2 and 4.3):

    tau_max = c + p tan(phi)                     (4.2)
    tau     = tau_max (1 - exp(-j / K))          (4.3)

p the normal pressure (Pa; p < 0 is taken as 0, soil does not pull), c the cohesion (Pa), phi
the angle of internal shearing resistance, j the shear displacement (m) and K the shear
deformation modulus (m). tau resists the displacement: it carries the sign of j (odd in j), so
a caller passes the signed displacement of the soil under the shoe and gets a signed stress.

``shoe_shear`` is the segmented track's shoe law (soil/shoe.py): a tangential spring of fixed
stiffness that slides on Janosi-Hanamoto's envelope tau_max (1 - exp(-j/K)), j the slip since
first contact, carried with the spring's stretch; slipping steadily it is eq. 4.3 with Wong's j
at the strength of the moment, whatever the load did before.

Scalar kernels (``shoe_shear`` takes its state array): callable from other kernels and from
Python.
"""
from __future__ import annotations

import math

from .._jit import njit
from ..contact.friction import elastic_plastic_friction


@njit
def shear_strength(c, tan_phi, p):
    """Mohr-Coulomb maximum shear stress (Pa) at normal pressure p (Pa), eq. 4.2."""
    return c + max(p, 0.0) * tan_phi


@njit
def shear_stress(c, tan_phi, K, p, j):
    """Janosi-Hanamoto shear stress (Pa) at normal pressure p (Pa) and shear displacement j (m),
    eq. 4.3; signed like j."""
    tau = shear_strength(c, tan_phi, p) * -math.expm1(-abs(j) / K)
    return tau if j >= 0.0 else -tau


@njit
def shoe_shear(state, k, tmax, v1, v2, dt, K, k_spring, c_spring):
    """Shear force (f1, f2) (N) on a shoe slipping at (v1, v2) (m/s, its face over the ground)
    over dt under strength tmax (N), on soil of shear modulus K (m): state[k:k+2] the spring's
    stretch, state[k+2] the slip since first contact j (m), both advanced; the spring's stiffness
    k_spring (N/m) and damping c_spring (N s/m). Opposes the slip, at most the envelope
    tmax (1 - exp(-j/K))."""
    j = state[k + 2] + math.sqrt(v1 * v1 + v2 * v2) * dt
    state[k + 2] = j
    return elastic_plastic_friction(state, k, -tmax * math.expm1(-j / K), v1, v2, dt, k_spring, c_spring)
