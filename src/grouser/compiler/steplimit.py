"""Compiler stage 3, the step limit: the largest step semi-implicit Euler stays stable at, from the
stiffest mode of the build, and the suspension stops sized from the same modes.

Each suspension link is a mass on two springs in parallel, its own and the ground contact of its
wheel (whose stiffness the track model gives, at twice the static load); road wheels fixed to
the hull act in parallel on the whole vehicle; the track model adds its own modes (the segmented
chain's shoes on their bushings, contacts and the ground).

With ``integrator: implicit`` (chassis/implicit.py) the contacts and the suspension are
linearised and no longer bound the step; what does is (implicit_limit):

- the motion to resolve: the hull's heave, pitch and roll on its road wheels, each wheel's
  suspension spring in series with its ground contact (at twice the static load). ``step: auto``
  takes at most RESOLVE_OMEGA_DT / omega of the fastest of them (some 25 steps a period), capped
  by output_step; a step past MAX_OMEGA_DT / omega is refused: the ride is no longer resolved.
- the forces left explicit: the friction anchors' stick (stiffness mu N / s0 and damping
  mu N tau / s0 on the whole vehicle, in translation and in yaw) and, under a torque driver, the
  same anchors on the drive's inertia. Semi-implicit Euler keeps an oscillator of stiffness
  omega^2 and damping c per unit mass stable while h^2 omega^2 + 2 h c <= 4.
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
#: Implicit step: ``auto`` resolves the fastest hull mode with omega*dt at most this, ...
RESOLVE_OMEGA_DT = 0.25
#: ... and a step with omega*dt above this is refused (the theta-method's period error passes
#: 8 % and its damping 0.1 of critical there).
MAX_OMEGA_DT = 1.0


@dataclass
class StepLimit:
    dt_max: float
    stiffest: str               # what sets dt_max, in words
    joint_inertia: np.ndarray   # (nlink,) at q = 0
    stop_k: np.ndarray          # (nlink,) stiffness of the bump and rebound stops, joint units
    stop_c: np.ndarray
    # integrator: implicit (implicit_limit): dt_max is then the implicit step's limit, and these
    # say what the explicit step's was and which step auto takes.
    implicit: bool = False
    dt_explicit: float = 0.0
    explicit_what: str = ""
    dt_auto: float = 0.0
    auto_what: str = ""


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


def implicit_limit(gear, track, ctx, scenario, limit: StepLimit) -> StepLimit:
    """The implicit step's limits (module docstring) in place of the explicit ``limit``'s; a
    SpecError for a track model or ground the implicit step does not cover."""
    if track.HAS_SHOES or ctx.get("soil") is not None:
        raise SpecError("integrator", "implicit",
                        "explicit, or track_model massless, wheeled (or its presets), band or partial on rigid "
                        "ground (the implicit step "
                        "linearises the wheels' ground contact; the chain's shoes and the soil are stepped "
                        "explicitly)")
    f_design = design_load(gear)
    w = gear.wheel
    # Road wheels: their spring (at the wheel) in series with their contact, where they sit.
    springs = []
    for k in range(gear.nwheel):
        if not (w["active"][k] and w["role"][k] == L.ROLE_ROADWHEEL):
            continue
        si = w["side"][k]
        k_c, _ = track.contact_stiffness(gear, ctx, si, w["radius"][k], f_design)
        j = w["link"][k]
        if j >= 0:
            k_s = gear.link["k"][j] / lever2(gear.link, j)
            k_c = k_c * k_s / (k_c + k_s) if k_s > 0 else 0.0
        springs.append((k_c, np.asarray(w["c0"][k], float)))
    m, c = gear.total_mass, np.asarray(gear.hull_com, float)
    I_c = gear.hull_I[:3, :3] - gear.hull_mass * (np.dot(c, c) * np.eye(3) - np.outer(c, c))
    modes = {"heave": sum(k for k, _ in springs) / m,
             "pitch": sum(k * (p[0] - c[0]) ** 2 for k, p in springs) / I_c[1, 1]}
    if not gear.planar:
        modes["roll"] = sum(k * (p[1] - c[1]) ** 2 for k, p in springs) / I_c[0, 0]
    mode = max(modes, key=modes.get)
    omega = math.sqrt(modes[mode])
    out = [(MAX_OMEGA_DT / omega, f"the hull's {mode} on its suspension ({omega / (2 * math.pi):.3g} Hz), which a "
                                  f"step above {MAX_OMEGA_DT:g} / omega no longer resolves")]
    # The friction anchors' stick, explicit: on the whole vehicle and, with a torque driver, the drive.
    mu, s0, tau = (max(gear.side_par[p][si] or 0.0 for si in range(len(gear.sides))) for p in ("mu", "s0", "tau"))
    g = gear.weight / gear.total_mass
    r2 = [float(np.dot(p[:2] - c[:2], p[:2] - c[:2])) for _, p in springs]
    yaw = 0.0 if gear.planar or not r2 else np.mean(r2) * m / gear.hull_I[2, 2]
    for what, per_mass in (("the hull's", 1.0), ("the hull's yaw on its", yaw)):
        if per_mass > 0.0:
            out.append((_explicit_oscillator(per_mass * mu * g / s0, per_mass * mu * g * tau / s0),
                        f"{what} friction anchors' stick (mu {mu:g}, stiction displacement {s0:g} m, "
                        f"damping time {tau:g} s), stepped explicitly"))
    if scenario.driver.type == "sprocket_torque":
        for si in range(len(gear.sides)):
            r, J = gear.side_par["r_eff"][si] or 1.0, gear.side_par["J"][si] or 1.0
            load = mu * gear.weight / len(gear.sides) * r * r / J
            out.append((_explicit_oscillator(load / s0, load * tau / s0),
                        "the sprocket drive's inertia on the friction anchors, stepped explicitly"))
    # What the track model steps explicitly on top of the ground contact and the suspension (the
    # band's stretch on the idler's link): its own limits, told that those two are implicit.
    out += track.step_limits(gear, {**ctx, "implicit": True}, STABLE_OMEGA_DT)
    dt_max, what = min(out, key=lambda o: o[0])
    dt_auto = min(RESOLVE_OMEGA_DT / omega, AUTO_FRACTION * min(o[0] for o in out[1:]) if out[1:] else np.inf)
    auto_what = (f"{RESOLVE_OMEGA_DT:g} / omega of the hull's {mode} ({omega / (2 * math.pi):.3g} Hz) or "
                 f"{AUTO_FRACTION:g} of what is stepped explicitly (the friction anchors, a band's stretch)")
    # Where the hull rides on its contacts alone (road wheels fixed to it) its fastest mode is
    # the contact's, which the explicit step already takes: the implicit one is never held below.
    if dt_max < limit.dt_max:
        dt_max, what = limit.dt_max, f"{limit.stiffest}, as the explicit step"
    if dt_auto < AUTO_FRACTION * limit.dt_max:
        dt_auto, auto_what = AUTO_FRACTION * limit.dt_max, f"{AUTO_FRACTION:g} of the explicit step's limit"
    return StepLimit(dt_max, what, limit.joint_inertia, limit.stop_k, limit.stop_c, implicit=True,
                     dt_explicit=limit.dt_max, explicit_what=limit.stiffest, dt_auto=dt_auto, auto_what=auto_what)


def _explicit_oscillator(k: float, c: float) -> float:
    """Largest h with h^2 k + 2 h c <= 4: semi-implicit Euler's stability on an oscillator of
    stiffness k and damping c per unit mass."""
    return (-c + math.sqrt(c * c + 4.0 * k)) / k


def resolve_step(step, output_step: float, limit: StepLimit, soften: str) -> tuple[float, str]:
    """The step a run takes and why: ``auto`` is the largest step at most AUTO_FRACTION of the
    limit that divides output_step into whole steps (implicit: at most limit.dt_auto); a number
    is checked against the limit."""
    if step == "auto" and limit.implicit:
        n = math.ceil(output_step / limit.dt_auto - 1e-9)
        dt = output_step / n
        return dt, (f"auto, implicit: output_step / {n}, at most {limit.auto_what}, {limit.dt_auto:.3g} s; "
                    f"the explicit step's limit is {limit.dt_explicit:.3g} s, set by {limit.explicit_what}")
    if step == "auto":
        n = math.ceil(output_step / (AUTO_FRACTION * limit.dt_max) - 1e-9)
        dt = output_step / n
        return dt, (f"auto: output_step / {n}, at most {AUTO_FRACTION:g} of the stable step "
                    f"{limit.dt_max:.3g} s set by {limit.stiffest}")
    check_step(step, limit, soften)
    return step, f"as set (the stable step is {limit.dt_max:.3g} s, set by {limit.stiffest})"


def check_step(step: float, limit: StepLimit, soften: str) -> None:
    """Refuse a step above the limit, naming what sets it and what to soften."""
    if step > limit.dt_max * 1.0000001 and limit.implicit:
        raise SpecError("step", step,
                        f"at most {limit.dt_max:.3g} s with integrator: implicit for this vehicle: the limit is "
                        f"set by {limit.stiffest}; lower step")
    if step > limit.dt_max * 1.0000001:
        raise SpecError("step", step,
                        f"at most {limit.dt_max:.3g} s for this vehicle and track model: the stiffest element "
                        f"is {limit.stiffest}; lower step, or soften {soften}")
