"""Static equilibrium on flat ground: the wheels carry the vehicle's weight, a symmetric vehicle
loads both tracks alike, and each torsion bar balances its wheel's load.

After settling (run.py's dynamic relaxation) the run is 1 s with the sprockets held; the numbers
are read at its end.
"""
import math

import pytest

from grouser.spec.derived import mass_properties

from ._vehicles import G, run, scenario, symmetric

ROADWHEELS = 5


def _weight(vehicle):
    return mass_properties(scenario(vehicle).vehicle).total_mass * G


def _load_sum(r, per_wheel=False):
    if per_wheel:
        names = [n for n in r.channels if n.endswith(".load") and n.count(".") == 2]
        assert len(names) == 14          # sprocket, 5 road wheels, idler per side
        return sum(r[n][-1] for n in names)
    return r["left.load"][-1] + r["right.load"][-1]


@pytest.fixture(scope="module")
def m113():
    return run("m113", duration=1.0)


@pytest.fixture(scope="module")
def sym():
    # No belt tension (RobSim's track): each bar then balances its wheel's ground load alone.
    d = symmetric()
    d["tracks"]["left"]["track"]["massless"]["pretension"] = 0.0
    return run(d, duration=1.0)


# Weight: static equilibrium in heave is exact whatever the contact law, so the only errors are
# the residual motion of the settled vehicle (its heave acceleration times mass: < 1e-4 of the
# weight here) and the hull's tilt (normals off vertical by ~1e-3 rad: cos = 1 - 5e-7).
# 0.5 % is the brief's bound; observed ~2e-5.

def test_m113_wheels_carry_the_weight(m113):
    W = _weight("m113")
    assert _load_sum(m113) == pytest.approx(W, rel=5e-3)
    assert _load_sum(m113, per_wheel=True) == pytest.approx(W, rel=5e-3)


def test_wheeled_model_carries_the_weight():
    r = run("m113", track_model="wheeled", duration=1.0)
    assert _load_sum(r) == pytest.approx(_weight("m113"), rel=5e-3)
    assert _load_sum(r, per_wheel=True) == pytest.approx(_weight("m113"), rel=5e-3)
    # Only road wheels touch the ground in the wheeled model.
    for side in ("left", "right"):
        assert r[f"{side}.sprocket.load"][-1] == 0.0 and r[f"{side}.idler.load"][-1] == 0.0


def test_symmetric_vehicle_loads_both_sides_alike(sym):
    # Mirror images: only floating-point round-off could tell the sides apart (1e-6 leaves ten
    # orders of magnitude to the ~1e-16 of a symmetric sum; an asymmetry in the contact planes,
    # anchors or inertias shows up at the 1e-3 level).
    assert sym["left.load"][-1] == pytest.approx(sym["right.load"][-1], rel=1e-6)
    for i in range(1, ROADWHEELS + 1):
        assert sym[f"left.roadwheel{i}.load"][-1] == pytest.approx(sym[f"right.roadwheel{i}.load"][-1], rel=1e-6)
        assert sym[f"left.arm{i}.angle"][-1] == pytest.approx(sym[f"right.arm{i}.angle"][-1], rel=1e-6)
    assert abs(sym["chassis.roll"][-1]) < 1e-9
    assert _load_sum(sym) == pytest.approx(_weight(symmetric()), rel=5e-3)


def test_torsion_bars_balance_the_wheel_loads(sym):
    """Hand calculation per arm, from the spec's geometry: moments about the arm's pivot.

    The arm (pivot P, wheel centre C at the design position, length L, at phi0 below the
    horizontal) is lifted by the recorded angle theta (lift, + raises the wheel), so it sits at
    phi0 - theta below the horizontal and the wheel's horizontal lever is L cos(phi0 - theta).
    The ground pushes the wheel up with its load F; the bar pushes it down with
    preload + k theta; gravity pulls the wheel (at C) and the arm (its mass midway P-C, as
    grouser.spec.derived counts it) down:

        F L cos(phi) = preload + k theta + g (m_wheel + m_arm / 2) L cos(phi).

    2 %: the hull's static pitch (~5e-4 rad) tilts the load off vertical by a negligible cos;
    the rest is the settled vehicle's residual motion. Leaving out the arm's weight is a ~7 %
    error, a wrong lever (the design angle instead of the settled one) ~40 %.
    """
    veh = scenario(symmetric()).vehicle
    for i, rw in enumerate(veh.tracks.left.roadwheels, start=1):
        sus = rw.suspension
        dx = rw.position[0] - sus.pivot[0]
        dz = rw.position[1] - sus.pivot[1]
        L = math.hypot(dx, dz)
        phi0 = math.atan2(-dz, abs(dx))
        theta = sym[f"left.arm{i}.angle"][-1]
        lever = L * math.cos(phi0 - theta)
        F = sym[f"left.roadwheel{i}.load"][-1]
        bar = sus.preload + sus.stiffness * theta
        weight_moment = G * (rw.mass + sus.mass / 2) * lever
        assert F * lever == pytest.approx(bar + weight_moment, rel=0.02), f"road wheel {i}"
