"""The vehicle schema: fields, suspension and tensioner kinds, wheel order, sides, `right: mirror`."""
import pytest

import grouser
from grouser.spec.io import vehicle_dict
from grouser.spec.vehicle import Vehicle

M113 = {"vehicle": "m113"}


def _error(overrides, ref=None):
    with pytest.raises(grouser.SpecError) as info:
        grouser.load_scenario(ref or M113, overrides=overrides)
    return info.value


def test_negative_radius_names_the_field_the_value_and_the_limit():
    e = _error({"vehicle.tracks.left.roadwheels[3].radius": -1})
    assert e.path == "vehicle.tracks.left.roadwheels[3].radius"
    assert e.value == -1
    assert str(e) == "vehicle.tracks.left.roadwheels[3].radius: got -1; Input should be greater than or equal to 0.001"


def test_wrong_suspension_type_lists_the_allowed_types():
    e = _error({"vehicle.tracks.left.roadwheels[3].suspension.type": "hydropneumatic"})
    assert e.path == "vehicle.tracks.left.roadwheels[3].suspension"
    assert e.value == "hydropneumatic"
    assert str(e) == ("vehicle.tracks.left.roadwheels[3].suspension: got 'hydropneumatic'; "
                      "type must be one of 'torsion_arm', 'linear', 'rigid'")


def test_wrong_tensioner_and_mount_types_list_the_allowed_types():
    e = _error({"vehicle.tracks.left.idler.tensioner.type": "pneumatic"})
    assert e.path == "vehicle.tracks.left.idler.tensioner"
    assert e.allowed == "type must be one of 'spring', 'constant_force', 'hydraulic'"
    e = _error({"vehicle.tracks.left.idler.mount.type": "bellcrank"})
    assert e.path == "vehicle.tracks.left.idler.mount"
    assert e.allowed == "type must be one of 'slider', 'arm'"


def test_errors_inside_a_suspension_name_the_users_path():
    e = _error({"vehicle.tracks.left.roadwheels[0].suspension.stiffness": -5})
    assert e.path == "vehicle.tracks.left.roadwheels[0].suspension.stiffness"
    assert e.allowed == "Input should be greater than or equal to 0"


def test_wheels_out_of_order_name_the_roadwheels():
    e = _error({"vehicle.tracks.left.roadwheels[3].position": [0.5, -0.215]})
    assert e.path == "vehicle.tracks.left.roadwheels"
    assert str(e) == ("vehicle.tracks.left.roadwheels: roadwheels must be listed front to back "
                      "(x decreasing, road wheel 1 the front one); got x = [-0.655, -1.322, -1.989, 0.5, -3.322]")


def test_left_track_must_be_on_the_left():
    e = _error({"vehicle.tracks.left.y": -2.0})
    assert e.path == "vehicle.tracks"
    assert e.allowed == ("tracks.left.y (-2.0) must be greater than tracks.right.y (-1.0795): "
                         "y points to the left (ISO 8855)")


def test_a_track_needs_a_road_wheel():
    e = _error({"vehicle.tracks.left.roadwheels": []})
    assert e.path == "vehicle.tracks.left.roadwheels"
    assert "at least 1 item" in e.allowed


def test_right_mirror_negates_y_and_copies_the_left_side():
    v = grouser.load_vehicle("m113", overrides={"tracks.right": "mirror"})
    left, right = v.tracks.left, v.tracks.right
    assert right.y == -left.y == -1.0795
    assert right.roadwheels == left.roadwheels
    assert (right.sprocket, right.idler, right.support_rollers, right.track) == \
           (left.sprocket, left.idler, left.support_rollers, left.track)
    assert right.model_dump(exclude={"y"}) == left.model_dump(exclude={"y"})


def test_mirror_reads_a_y_with_units():
    d = vehicle_dict("m113")
    d["tracks"]["left"]["y"] = "107.95 cm"
    d["tracks"]["right"] = "mirror"
    v = Vehicle.model_validate(d)
    assert v.tracks.right.y == pytest.approx(-1.0795)


def test_a_mirrored_side_cannot_be_patched():
    e = _error({"vehicle.tracks.right.y": -1.0}, ref={"vehicle": "hsv50"})
    assert e.path == "vehicle.tracks.right.y"
    assert e.allowed == "cannot patch a mirrored side; write it out in full"


def test_specs_are_frozen():
    v = grouser.load_vehicle("m113")
    with pytest.raises(Exception):
        v.hull.mass = 1.0


def test_suspension_kinds_and_defaults():
    v = grouser.load_vehicle("m113", overrides={
        "tracks.left.roadwheels[0].suspension": {"type": "linear", "stiffness": "200 kN/m", "preload": 9000},
        "tracks.left.roadwheels[1].suspension": {"type": "rigid"},
    })
    lin = v.tracks.left.roadwheels[0].suspension
    assert (lin.type, lin.stiffness, lin.preload, lin.mass, lin.travel) == ("linear", 2e5, 9000.0, 0.0, (-0.15, 0.15))
    assert v.tracks.left.roadwheels[1].suspension.type == "rigid"
    arm = v.tracks.left.roadwheels[2].suspension
    assert (arm.type, arm.stiffness, arm.preload, arm.pivot) == ("torsion_arm", 2.5e4, 1.0e4, (-1.701, -0.081))
