"""A driver's errors name the key the user wrote (issue 17): pydantic puts the driver's union tag
into an error's location (driver.path.look_ahead for the path driver's look_ahead), and the path
driver has a field of the tag's own name, its polyline. Every driver type's fields, wrong, are
reported at exactly their own path, with every problem the error lists there."""
import pytest

import grouser

P = [[0, 0], [50, 0]]

CASES = [
    ({"type": "sprocket_speed", "left": "abc", "right": 1}, "driver.left"),
    ({"type": "sprocket_speed", "left": 1, "right": 1, "ramp": -1}, "driver.ramp"),
    ({"type": "sprocket_speed", "left": {"table": [[0, 1e9]]}, "right": 1}, "driver.left"),
    ({"type": "sprocket_speed", "left": 1}, "driver.right"),
    ({"type": "sprocket_torque", "left": 1, "right": "x"}, "driver.right"),
    ({"type": "sprocket_torque", "left": 1, "right": 1, "ramp": "soon"}, "driver.ramp"),
    ({"type": "speed", "target": "fast"}, "driver.target"),
    ({"type": "speed"}, "driver.target"),
    ({"type": "speed", "target": 1, "yaw_rate": 100}, "driver.yaw_rate"),
    ({"type": "speed", "target": 1, "heading_hold": {"gain": -1}}, "driver.heading_hold.gain"),
    ({"type": "speed", "target": 1, "foo": 1}, "driver.foo"),
    ({"type": "path", "path": P, "speed": 1, "look_ahead": -1}, "driver.look_ahead"),
    ({"type": "path", "path": P, "speed": 1, "gain": -1}, "driver.gain"),
    ({"type": "path", "path": P, "speed": 1, "closed": "maybe"}, "driver.closed"),
    ({"type": "path", "path": P}, "driver.speed"),
    ({"type": "path", "path": P, "speed": "x"}, "driver.speed"),
    ({"type": "path", "speed": 1}, "driver.path"),
    ({"type": "path", "path": [[0, 0]], "speed": 1}, "driver.path"),
    ({"type": "path", "path": "A to B", "speed": 1}, "driver.path"),
    ({"type": "path", "path": [[0, 0], ["a", 0]], "speed": 1}, "driver.path[1][0]"),
    ({"type": "path", "path": [[0, 0], [0, 1e30]], "speed": 1}, "driver.path[1][1]"),
    ({"type": "path", "path": [[0, 0], [0, 0]], "speed": 1}, "driver.path[1]"),
    ({"type": "path", "path": [[0, 0], [5, 0], [0, 0]], "speed": 1, "closed": True}, "driver.path[0]"),
    ({"type": "path", "path": P, "speed": 1, "paht": 1}, "driver.paht"),
    ({"type": "none", "left": 1}, "driver.left"),
    ({"type": "pathx"}, "driver"),
]


@pytest.mark.parametrize("driver, where", CASES, ids=[f"{d['type']}-{w}" for d, w in CASES])
def test_a_driver_s_error_names_the_user_s_key(driver, where):
    with pytest.raises(grouser.SpecError) as info:
        grouser.load_scenario(dict(vehicle="m113", driver=driver, duration=1))
    assert {p for p, _, _ in info.value.problems} == {where}, str(info.value)


def test_a_bad_path_point_s_value_is_reported():
    with pytest.raises(grouser.SpecError) as info:
        grouser.load_scenario(dict(vehicle="m113", duration=1,
                                   driver={"type": "path", "path": [[0, 0], [0, 1e30]], "speed": 1}))
    assert (info.value.path, info.value.value) == ("driver.path[1][1]", 1e30)
