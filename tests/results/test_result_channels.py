"""Channel naming helpers: unit guesses, labels, glob expansion, grouping by unit."""
import pytest

from grouser.results.channels import expand, group_by_unit, group_label, label, unit_of


@pytest.mark.parametrize("name, unit", [
    ("chassis.pos.x", "m"), ("chassis.vel.x", "m/s"), ("chassis.acc.z", "m/s^2"),
    ("chassis.pitch", "rad"), ("left.arm1.angle", "rad"), ("left.arm1.acc.z", "m/s^2"),
    ("left.roadwheel1.load", "N"), ("left.tensioner.force", "N"), ("left.sprocket.torque", "N m"),
    ("left.sprocket.speed", "rad/s"), ("left.track.speed", "m/s"), ("left.slip", "1"),
    ("left.shoe12.bushing.force", "N"), ("chassis.angvel.z", "rad/s"), ("mystery", ""),
])
def test_unit_of(name, unit):
    assert unit_of(name) == unit


def test_labels():
    assert label("chassis.vel.x") == "chassis.vel.x [m/s]"
    assert label("mystery") == "mystery"
    assert group_label(["left.roadwheel1.pos.z", "left.roadwheel2.pos.z"], "m") == "pos.z [m]"
    assert group_label(["left.tensioner.force", "left.roadwheel1.load"], "N") == "force [N]"


NAMES = [f"{s}.roadwheel{i}.{q}" for s in ("left", "right") for i in range(1, 6) for q in ("pos.z", "load")]


def test_expand_globs_in_pattern_order_without_repeats():
    assert expand(["left.roadwheel*.pos.z"], NAMES) == [f"left.roadwheel{i}.pos.z" for i in range(1, 6)]
    got = expand(["right.roadwheel1.load", "*.roadwheel1.load"], NAMES)
    assert got == ["right.roadwheel1.load", "left.roadwheel1.load"]


def test_expand_unmatched_pattern():
    with pytest.raises(KeyError, match="left.roadwheel1.lod"):
        expand(["left.roadwheel1.lod"], NAMES)
    assert expand(["nothing*", "left.roadwheel2.load"], NAMES, strict=False) == ["left.roadwheel2.load"]


def test_group_by_unit_keeps_first_appearance_order():
    names = ["a.load", "a.pos.z", "b.load"]
    assert group_by_unit(names, {}) == {"N": ["a.load", "b.load"], "m": ["a.pos.z"]}
