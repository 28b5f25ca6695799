"""Soil shear: Mohr-Coulomb strength and Janosi-Hanamoto shear stress (Madsen et al. 2010,
eqs. 4.2 and 4.3):

    tau_max = c + p tan(phi)                     (4.2)
    tau     = tau_max (1 - exp(-j / K))          (4.3)

p the normal pressure (Pa; p < 0 is taken as 0, soil does not pull), c the cohesion (Pa), phi
the angle of internal shearing resistance, j the shear displacement (m) and K the shear
deformation modulus (m). tau resists the displacement: it carries the sign of j (odd in j), so
a caller passes the signed displacement of the soil under the shoe and gets a signed stress.

``shear_force_step`` is eq. 4.3 in rate form for a body that carries its shear force as state
(the segmented track's shoes carried it so until soil/shoe.py's envelope law replaced it: capped
at a falling tau_max it forgets the slip, so a shoe between two road wheels lost its j): over a
slip (dx, dy) of length dl, d tau = (tau_max dj - tau dl) / K, integrated exactly over the step
for a straight slip,

    tau <- tau + (tau_max dj / dl - tau) (1 - exp(-dl / K)),

then capped at tau_max. Under a steady tau_max and a slip in one direction it reproduces
eq. 4.3 step by step to rounding; a reversed slip unloads along the stiffer (tau_max + tau) / K
(the hysteresis of a Dahl law, of which this is the exponential case); a tau_max that falls
below the carried tau caps it (the soil yields), so a varying normal load cannot pump work into
the body through the shear.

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
def shear_force_step(tx, ty, tmax, dx, dy, K):
    """The shear force (tx, ty) carried over a slip (dx, dy) under strength tmax (module
    docstring). It points along the slip; the force on the body is its negative."""
    dl = math.sqrt(dx * dx + dy * dy)
    if dl > 0.0:
        mob = -math.expm1(-dl / K)
        tx += (tmax * dx / dl - tx) * mob
        ty += (tmax * dy / dl - ty) * mob
    tm = math.sqrt(tx * tx + ty * ty)
    if tm > tmax:
        scale = tmax / tm if tm > 0.0 else 0.0
        tx *= scale
        ty *= scale
    return tx, ty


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
