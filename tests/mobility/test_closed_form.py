"""Wong's whole-vehicle closed forms (mobility/closed_form.py) against their limits."""
import math

import pytest

import grouser
from grouser.mobility import closed_form as cf
from grouser.soil import closed_form as track_cf
from grouser.spec.soil import load_soil


@pytest.fixture(scope="module")
def m113():
    return cf.Contact.of(grouser.load_vehicle("m113"))


def test_contact_is_the_road_wheel_span(m113):
    # M113 (Chrono's public data): 11.3 t, 0.379 m tracks, road wheels 2.667 m apart end to end.
    assert m113.weight == pytest.approx(11324.84 * 9.81, rel=1e-9)
    assert m113.width == 0.379 and m113.length == pytest.approx(2.667, abs=1e-9)


def test_drawbar_pull_tends_to_the_shear_strength_less_compaction(m113):
    soil = load_soil("dry_sand")
    A = 2 * m113.width * m113.length
    strength = A * soil.mohr_coulomb.c + m113.weight * math.tan(soil.mohr_coulomb.phi)
    # At 100 % slip on a 2.667 m track with K = 1 cm: 1 - K/L (1 - e^-L/K) = 0.99625.
    g1 = 1 - 0.01 / 2.667
    assert cf.drawbar_pull(1.0, m113, soil) == pytest.approx(strength * g1 - cf.motion_resistance(m113, soil), rel=1e-6)
    assert cf.motion_resistance(m113, soil) == pytest.approx(
        2 * track_cf.compaction_resistance(m113.weight / 2, m113.width, m113.length, **track_cf.bekker_args(soil)))


def test_gradeability_of_a_frictional_soil_is_its_friction_angle(m113):
    # No cohesion, no compaction, full slip with K -> 0: W cos(theta) tan(phi) = W sin(theta),
    # theta = phi; dry sand's c and R_c move it by under 1 deg (28.5 against phi = 28.0 deg,
    # the "near 28 deg").
    soil = load_soil("dry_sand")
    pure = soil.model_copy(update={"mohr_coulomb": soil.mohr_coulomb.model_copy(update={"c": 0.0}),
                                   "bekker": soil.bekker.model_copy(update={"k_phi": 1e12}),
                                   "shear_modulus": 1e-9})
    assert math.degrees(cf.gradeability(m113, pure)) == pytest.approx(math.degrees(soil.mohr_coulomb.phi), abs=1e-3)
    assert math.degrees(cf.gradeability(m113, soil)) == pytest.approx(28.5, abs=0.1)
    # The grade's balance changes sign there.
    th = cf.gradeability(m113, soil)
    assert cf.grade_balance(th - 0.01, m113, soil) > 0 > cf.grade_balance(th + 0.01, m113, soil)
    # The side slope needs no slip and no compaction: a little steeper.
    assert cf.side_slope(m113, soil) > th
