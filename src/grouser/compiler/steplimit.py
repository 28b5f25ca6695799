"""Compiler stage 3, the step limit: the largest step semi-implicit Euler stays stable at, from the
stiffest mode of the build, and the suspension stops sized from the same modes.

Each suspension link is a mass on two springs in parallel, its own and the ground contact of its
wheel (whose stiffness the track model gives, at twice the static load); road wheels fixed to
the hull act in parallel on the whole vehicle; the track model adds its own modes (the segmented
chain's shoes on their bushings, contacts and the ground).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import SpecError
from ..contact.area_law import area_law_stiffness
from ..model import layout as L
from .bodies import joint_inertia, lever2

# Largest omega*dt allowed for the stiffest mode. Semi-implicit Euler is stable below 2 for an
# undamped oscillator; contact damping and the stiffening at twice the static load, where omega
# is evaluated, take the rest of the margin.
STABLE_OMEGA_DT = 1.5
#: ``step: auto`` takes at most this fraction of the stable step.
AUTO_FRACTION = 0.9


@dataclass
class StepLimit:
    dt_max: float
    stiffest: str               # what sets dt_max, in words
    joint_inertia: np.ndarray   # (nlink,) at q = 0
    stop_k: np.ndarray          # (nlink,) stiffness of the bump and rebound stops, joint units
    stop_c: np.ndarray


def design_load(gear) -> float:
    """Twice a loaded road wheel's share of the weight, N."""
    w = gear.wheel
    n_loaded = max(1, sum(1 for k in range(gear.nwheel) if w["active"][k] and w["role"][k] == L.ROLE_ROADWHEEL))
    return 2.0 * gear.weight / n_loaded


def step_limit(gear, track, ctx) -> StepLimit:
    """Stage 3. ``ctx`` is what the track model's stiffness estimates read (its bundle's
    parameters and the soil's stiffness)."""
    nl = gear.nlink
    J_joint = np.array([joint_inertia(gear.link, j) for j in range(nl)])
    f_design = design_load(gear)
    dt_max, stiffest = np.inf, ""
    stop_k = np.zeros(nl)
    stop_c = np.zeros(nl)
    for j in range(nl):
        k = gear.wheel_of_link(j)
        name, si = gear.wheel["name"][k], gear.wheel["side"][k]
        k_contact, what = track.contact_stiffness(gear, ctx, si, gear.wheel["radius"][k], f_design)
        lever_sq = lever2(gear.link, j)
        m_eff = J_joint[j] / lever_sq
        omega = math.sqrt((k_contact + gear.link["k"][j] / lever_sq) / m_eff)
        if STABLE_OMEGA_DT / omega < dt_max:
            dt_max = STABLE_OMEGA_DT / omega
            stiffest = what.format(wheel=name, k=k_contact, m=m_eff)
        # Stops as stiff as the contact allows, critically damped.
        stop_k[j] = 0.5 * J_joint[j] * omega ** 2
        stop_c[j] = 2.0 * math.sqrt(stop_k[j] * J_joint[j]) * 0.5
    for dt_c, what in track.step_limits(gear, ctx, STABLE_OMEGA_DT) + _rigid_wheels(gear, track, f_design):
        if dt_c < dt_max:
            dt_max, stiffest = dt_c, what
    return StepLimit(dt_max, stiffest, J_joint, stop_k, stop_c)


def _rigid_wheels(gear, track, f_design) -> list:
    """Road wheels fixed to the hull: their contacts act in parallel on the whole vehicle."""
    w = gear.wheel
    rigid = [k for k in range(gear.nwheel)
             if w["active"][k] and w["role"][k] == L.ROLE_ROADWHEEL and w["link"][k] < 0]
    if not rigid or track.HAS_SHOES:
        return []
    k = rigid[0]
    si = w["side"][k]
    k_contact = area_law_stiffness(f_design, gear.side_par["kappa"][si] * gear.nplane[si], w["radius"][k])
    omega = math.sqrt(len(rigid) * k_contact / gear.total_mass)
    return [(STABLE_OMEGA_DT / omega,
             f"the ground contacts of the {len(rigid)} road wheels fixed to the hull (about "
             f"{k_contact:.3g} N/m each at twice the static load) on the {gear.total_mass:.3g} kg vehicle")]


def resolve_step(step, output_step: float, limit: StepLimit, soften: str) -> tuple[float, str]:
    """The step a run takes and why: ``auto`` is the largest step at most AUTO_FRACTION of the
    limit that divides output_step into whole steps; a number is checked against the limit."""
    if step == "auto":
        n = math.ceil(output_step / (AUTO_FRACTION * limit.dt_max) - 1e-9)
        dt = output_step / n
        return dt, (f"auto: output_step / {n}, at most {AUTO_FRACTION:g} of the stable step "
                    f"{limit.dt_max:.3g} s set by {limit.stiffest}")
    check_step(step, limit, soften)
    return step, f"as set (the stable step is {limit.dt_max:.3g} s, set by {limit.stiffest})"


def check_step(step: float, limit: StepLimit, soften: str) -> None:
    """Refuse a step above the limit, naming what sets it and what to soften."""
    if step > limit.dt_max * 1.0000001:
        raise SpecError("step", step,
                        f"at most {limit.dt_max:.3g} s for this vehicle and track model: the stiffest element "
                        f"is {limit.stiffest}; lower step, or soften {soften}")
