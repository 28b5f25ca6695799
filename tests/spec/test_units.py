"""Quantities: bare SI numbers or strings with units, converted once when a spec is read."""
import math

import pytest

import grouser
from grouser.spec.units import to_si


@pytest.mark.parametrize("text, unit, si", [
    ("15 km/h", "m/s", 4.16667),
    ("270 deg/s", "rad/s", 4.71239),
    ("1 ms", "s", 0.001),
    ("30 cm", "m", 0.3),
    ("2 deg", "rad", 0.0349066),
    ("25 kN*m/rad", "N*m/rad", 25000.0),
    ("1", "1", 1.0),
])
def test_strings_with_units_convert_to_si(text, unit, si):
    assert to_si(text, unit) == pytest.approx(si, rel=1e-5)


def test_bare_numbers_and_numeric_strings_pass_through():
    assert to_si(3, "m") == 3.0
    assert to_si(0.25, "kg") == 0.25
    assert to_si(" 2.5 ", "m") == 2.5


def test_wrong_dimension_says_what_it_got_and_wanted():
    with pytest.raises(ValueError, match=r"'3 kg' has units of kg, expected m"):
        to_si("3 kg", "m")


def test_unreadable_and_boolean_values_are_refused():
    with pytest.raises(ValueError, match=r"cannot read 'fast' as a quantity in m/s"):
        to_si("fast", "m/s")
    with pytest.raises(ValueError, match="not a boolean"):
        to_si(True, "m")
    with pytest.raises(ValueError, match="expected a number or a string with units of m"):
        to_si([1.0], "m")


def test_units_in_a_scenario_arrive_in_si():
    s = grouser.load_scenario({
        "vehicle": "m113",
        "driver": {"type": "speed", "target": "15 km/h", "yaw_rate": "270 deg/s", "ramp": "500 ms"},
        "step": "1 ms", "output_step": "10 ms", "duration": "2 min",
    })
    assert s.driver.target == pytest.approx(4.16667, rel=1e-5)
    assert s.driver.yaw_rate == pytest.approx(4.71239, rel=1e-5)
    assert s.driver.ramp == pytest.approx(0.5)
    assert (s.step, s.output_step, s.duration) == pytest.approx((0.001, 0.01, 120.0))


def test_units_in_a_vehicle_override_arrive_in_si():
    s = grouser.load_scenario({"vehicle": "m113"},
                              overrides={"vehicle.tracks.left.roadwheels[3].radius": "30 cm",
                                         "vehicle.hull.mass": "7.5 t"})
    assert s.vehicle.tracks.left.roadwheels[3].radius == pytest.approx(0.3)
    assert s.vehicle.hull.mass == pytest.approx(7500.0)


def test_wrong_dimension_in_a_field_is_a_spec_error_naming_the_field():
    with pytest.raises(grouser.SpecError) as info:
        grouser.load_scenario({"vehicle": "m113"},
                              overrides={"vehicle.tracks.left.roadwheels[3].radius": "3 kg"})
    e = info.value
    assert e.path == "vehicle.tracks.left.roadwheels[3].radius"
    assert e.value == "3 kg"
    assert str(e) == "vehicle.tracks.left.roadwheels[3].radius: got '3 kg'; '3 kg' has units of kg, expected m"


def test_a_top_level_field_named_like_a_union_tag_keeps_its_path():
    # `step` is also a terrain type; the error must still name the scenario's step.
    with pytest.raises(grouser.SpecError) as info:
        grouser.load_scenario({"vehicle": "m113", "step": "1 kg"})
    assert info.value.path == "step"
    assert str(info.value) == "step: got '1 kg'; '1 kg' has units of kg, expected s (allowed: 'auto')"
    with pytest.raises(grouser.SpecError) as info:
        grouser.load_scenario({"vehicle": "m113", "initial": {"speed": "3 kg"}})
    assert info.value.path == "initial.speed"


def test_angles_in_degrees():
    s = grouser.load_scenario({"vehicle": "m113", "terrain": {"type": "plane", "slope": "20 deg"}})
    assert s.terrain.slope == pytest.approx(math.radians(20.0))


@pytest.mark.parametrize("text", sorted(__import__("grouser.spec.units", fromlist=["FAST"]).FAST))
def test_the_fast_units_convert_as_pint_does(text):
    # Each factor of FAST against pint's own conversion of the same text, on values of every
    # size and sign: equal to the last bit or one rounding apart (pint multiplies its factors
    # in its own order; one ulp is 2.2e-16 relative).
    from grouser.spec import units

    si, _ = units.FAST[text]
    ureg = units._registry()
    for value in (1.0, -20.0, 0.17, 15.0, 270.0, 1e-3, 12345.678):
        fast = units._fast(f"{value!r} {text}", si)
        slow = float(ureg.Quantity(f"{value!r} {text}").to(si).magnitude)
        assert fast == pytest.approx(slow, rel=2.3e-16, abs=0.0), (value, text)


def test_the_fast_path_leaves_other_units_and_dimensions_to_pint():
    from grouser.spec import units

    assert units._fast("3 kg", "m") is None          # wrong dimension: pint says what it got
    assert units._fast("15km/h", "m/s") is None      # no space: pint reads it
    assert units._fast("2 in", "m") is None          # not a common unit here
    assert to_si("2 in", "m") == pytest.approx(0.0508, rel=1e-12)
    assert to_si("15km/h", "m/s") == to_si("15 km/h", "m/s")
