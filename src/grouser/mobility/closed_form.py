"""Wong's closed forms for a whole tracked vehicle on soft soil (Wong, Theory of Ground Vehicles,
4th ed., 2008, chapter 2 and section 2.5; soil/closed_form.py has the per-track pieces): two
tracks, each a uniformly loaded plate of the track's width b over its contact length L (the
span of its road wheels' centres, as the soil tests take it), carrying half the weight.

- drawbar pull against slip on level ground: DP(i) = 2 F(i, W/2) - 2 R_c(W/2)
  (F: Janosi-Hanamoto tractive effort of a track, R_c: Bekker compaction resistance);
- motion resistance on the level: 2 R_c(W/2);
- gradeability: the steepest slope theta the vehicle climbs at slip i (default i = 1, the
  traction's limit), where the load normal to the ground is W cos(theta) and the grade's pull
  W sin(theta): 2 F(i, W cos(theta) / 2) - 2 R_c(W cos(theta) / 2) = W sin(theta);
- side-slope holding: the steepest bank beta held by the tracks' shear strength across them,
  A c + W cos(beta) tan(phi) = W sin(beta) (the full strength: a lateral creep mobilizes it).

The tracks' load, not the uniform plate's, is what the simulation has: road-wheel pressure peaks,
the end wheels' arcs, load transfer on a slope; the agreement tests say by how much each shows.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from ..soil import closed_form as cf

G = 9.81


@dataclass(frozen=True)
class Contact:
    """A vehicle's two tracks as uniform plates: weight W (N), width b (m), length L (m)."""

    weight: float
    width: float
    length: float

    @classmethod
    def of(cls, vehicle, gravity: float = G) -> "Contact":
        from ..spec.derived import mass_properties

        a = vehicle.tracks.left
        xs = [w.position[0] for w in a.roadwheels]
        return cls(mass_properties(vehicle).total_mass * gravity, a.track.width, max(xs) - min(xs))


def _te(slip, W_track, c: Contact, soil):
    return cf.tractive_effort(slip, W_track, c.width, c.length, **cf.shear_args(soil))


def _rc(W_track, c: Contact, soil):
    return cf.compaction_resistance(W_track, c.width, c.length, **cf.bekker_args(soil))


def motion_resistance(c: Contact, soil) -> float:
    """Both tracks' compaction resistance on the level, N."""
    return float(2.0 * _rc(0.5 * c.weight, c, soil))


def sinkage(c: Contact, soil) -> float:
    """A track's sinkage on the level, m."""
    return float(cf.track_sinkage(0.5 * c.weight, c.width, c.length, **cf.bekker_args(soil)))


def tractive_effort(slip, c: Contact, soil) -> np.ndarray:
    """Both tracks' tractive effort (N) against slip on level ground: 2 F(i, W/2)."""
    return 2.0 * _te(slip, 0.5 * c.weight, c, soil)


def drawbar_pull(slip, c: Contact, soil) -> np.ndarray:
    """Drawbar pull (N) against slip on level ground (the module docstring)."""
    return tractive_effort(slip, c, soil) - 2.0 * _rc(0.5 * c.weight, c, soil)


def grade_balance(theta: float, c: Contact, soil, slip: float = 1.0) -> float:
    """Pull left over on a slope theta (rad) at slip i, N: > 0 where the vehicle climbs."""
    W = 0.5 * c.weight * math.cos(theta)
    return float(2.0 * _te(slip, W, c, soil) - 2.0 * _rc(W, c, soil) - c.weight * math.sin(theta))


def gradeability(c: Contact, soil, slip: float = 1.0) -> float:
    """Steepest slope (rad) climbed at slip i (module docstring); 0 if none."""
    if grade_balance(0.0, c, soil, slip) <= 0.0:
        return 0.0
    return float(brentq(grade_balance, 0.0, 0.5 * math.pi - 1e-6, args=(c, soil, slip), xtol=1e-8))


def side_slope(c: Contact, soil) -> float:
    """Steepest bank (rad) the tracks' shear strength holds (module docstring)."""
    A = 2.0 * c.width * c.length
    coh = soil.mohr_coulomb.c * A
    tan_phi = math.tan(soil.mohr_coulomb.phi)
    return float(brentq(lambda b: coh + c.weight * math.cos(b) * tan_phi - c.weight * math.sin(b),
                        0.0, 0.5 * math.pi))
