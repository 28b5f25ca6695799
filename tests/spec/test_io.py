"""Reading specs: library names and paths, overrides by dotted path, and errors that name the field."""
import textwrap

import pytest
import yaml

import grouser
from grouser.spec.io import dump_yaml, library_names, parse_assignment, set_path, vehicle_dict


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


def _error(ref, **kw):
    with pytest.raises(grouser.SpecError) as info:
        grouser.load_scenario(ref, **kw)
    return info.value


def test_unknown_key_is_reported_as_unknown_at_its_path():
    e = _error({"vehicle": "m113"}, overrides={"vehicle.tracks.left.roadwheels[3].radiuss": 0.3})
    assert e.path == "vehicle.tracks.left.roadwheels[3].radiuss"
    assert str(e) == "vehicle.tracks.left.roadwheels[3].radiuss: got 0.3; unknown field (check the spelling)"
    e = _error({"vehicle": "m113", "duratoin": 5})
    assert (e.path, e.allowed) == ("duratoin", "unknown field (check the spelling)")


def test_unknown_key_in_a_file(tmp_path):
    p = _write(tmp_path, "s.yaml", """\
        vehicle: m113
        terrain: {type: plane, slop: 3 deg}
        """)
    e = _error(p)
    assert (e.path, e.value, e.allowed) == ("terrain.slop", "3 deg", "unknown field (check the spelling)")


def test_missing_required_field():
    d = vehicle_dict("m113")
    del d["tracks"]["left"]["track"]["pitch"]
    e = _error({"vehicle": d})
    assert (e.path, e.value, e.allowed) == ("vehicle.tracks.left.track.pitch", None, "required field is missing")


def test_missing_type_key_says_it_is_required():
    e = _error({"vehicle": "m113", "driver": {"left": 1, "right": 1}})
    assert e.path == "driver"
    assert e.allowed == "a `type` key is required: it selects which kind this is"


def test_several_problems_are_all_reported():
    e = _error({"vehicle": "m113"}, overrides={"vehicle.hull.mass": -1, "vehicle.tracks.left.track.shoes": 2})
    assert [p for p, _, _ in e.problems] == ["vehicle.hull.mass", "vehicle.tracks.left.track.shoes"]
    assert str(e).splitlines() == ["vehicle.hull.mass: got -1; Input should be greater than 0",
                                   "vehicle.tracks.left.track.shoes: got 2; Input should be greater than or equal to 3"]


def test_yaml_syntax_error_names_the_line(tmp_path):
    p = _write(tmp_path, "broken.yaml", """\
        vehicle: m113
        terrain: {type: plane
        duration: 3 s
        """)
    e = _error(p)
    assert e.path == "scenario"
    assert e.value == str(p)
    assert "not valid YAML at line 3, column 9" in str(e)


def test_yaml_syntax_error_in_a_vehicle_file_names_the_line(tmp_path):
    v = _write(tmp_path, "v.yaml", """\
        name: v
        hull:
          mass: 1000
         cg: [0, 0, 0]
        """)
    with pytest.raises(grouser.SpecError) as info:
        grouser.load_vehicle(v)
    assert info.value.path == "vehicle"
    assert "not valid YAML at line 4" in str(info.value)


def test_a_file_that_is_not_a_mapping(tmp_path):
    p = _write(tmp_path, "list.yaml", "- 1\n- 2\n")
    e = _error(p)
    assert e.allowed == "the file must hold a mapping of keys to values"


def test_missing_vehicle_name_lists_the_library_vehicles():
    names = library_names("vehicles")
    assert {"m113", "hsv50", "farm40", "crawler46", "robot"} <= set(names)
    e = _error({"vehicle": "m114"})
    assert (e.path, e.value) == ("vehicle", "m114")
    assert str(e) == f"vehicle: got 'm114'; not a file and not a library vehicle; library vehicles: {', '.join(names)}"


def test_missing_vehicle_key():
    e = _error({"terrain": {"type": "plane"}})
    assert e.path == "vehicle"
    assert e.allowed == "required: a library vehicle name or a path to a vehicle YAML"


def test_missing_scenario_lists_the_library_scenarios():
    e = _error("no_such_scenario")
    assert e.path == "scenario"
    assert "not a file and not a library scenario; library scenarios:" in str(e)


def test_vehicle_path_relative_to_the_scenario_file(tmp_path):
    vdict = vehicle_dict("m113")
    vdict["name"] = "my_m113"
    (tmp_path / "vehicles").mkdir()
    (tmp_path / "vehicles" / "mine.yaml").write_text(yaml.safe_dump(vdict))
    p = _write(tmp_path, "s.yaml", "vehicle: vehicles/mine.yaml\n")
    assert grouser.load_scenario(p).vehicle.name == "my_m113"


def test_file_overrides_then_argument_overrides_then_settings(tmp_path):
    p = _write(tmp_path, "s.yaml", """\
        vehicle: m113
        terrain: {type: plane}
        overrides:
          vehicle.hull.mass: 8000
          vehicle.tracks.left.roadwheels[2].radius: 0.31
          terrain.friction: 0.5
        duration: 5 s
        """)
    s = grouser.load_scenario(p, overrides={"vehicle.hull.mass": "8.5 t"}, duration=2.0, step=None)
    assert s.vehicle.hull.mass == 8500.0
    assert s.vehicle.tracks.left.roadwheels[2].radius == 0.31
    assert s.vehicle.tracks.left.roadwheels[1].radius == 0.305
    assert s.terrain.friction == 0.5
    assert s.duration == 2.0
    assert s.step == "auto"                 # the default: compiler/steplimit.py resolve_step


def test_overrides_must_be_a_mapping():
    e = _error({"vehicle": "m113", "overrides": ["vehicle.hull.mass=1"]})
    assert e.path == "overrides"
    assert e.allowed == "a mapping of dotted paths to values"


def test_load_vehicle_overrides_are_rooted_at_the_vehicle():
    v = grouser.load_vehicle("m113", overrides={"tracks.left.track.shoes": 64})
    assert v.tracks.left.track.shoes == 64
    with pytest.raises(grouser.SpecError) as info:
        grouser.load_vehicle("m113", overrides={"tracks.left.roadwheels[3].radius": 0})
    assert info.value.path == "vehicle.tracks.left.roadwheels[3].radius"


def test_set_path_on_dicts_and_lists():
    d = {"a": {"b": [{"c": 1}, {"c": 2}]}}
    set_path(d, "a.b[1].c", 5)
    set_path(d, "a.new.deep", 3)
    assert d == {"a": {"b": [{"c": 1}, {"c": 5}], "new": {"deep": 3}}}


def test_set_path_refuses_bad_paths_and_missing_items():
    with pytest.raises(grouser.SpecError) as info:
        set_path({"a": [1]}, "a[4]", 0)
    assert (info.value.path, info.value.allowed) == ("a[4]", "a[4] is not an existing list item")
    with pytest.raises(grouser.SpecError) as info:
        set_path({"a": 1}, "a.b", 0)
    assert info.value.allowed == "a is not a mapping"
    with pytest.raises(grouser.SpecError) as info:
        set_path({}, "a..b", 0)
    assert info.value.path == "overrides"


def test_override_of_a_wheel_that_does_not_exist():
    e = _error({"vehicle": "m113"}, overrides={"vehicle.tracks.left.roadwheels[7].radius": 0.3})
    assert e.path == "vehicle.tracks.left.roadwheels[7].radius"
    assert e.allowed == "vehicle.tracks.left.roadwheels[7] is not an existing list item"


def test_parse_assignment_reads_the_value_as_yaml():
    assert parse_assignment("vehicle.hull.mass=9000") == ("vehicle.hull.mass", 9000)
    assert parse_assignment("driver.target = 15 km/h") == ("driver.target", "15 km/h")
    assert parse_assignment("vehicle.hull.cg=[0, 0, 0.5]") == ("vehicle.hull.cg", [0, 0, 0.5])
    with pytest.raises(grouser.SpecError) as info:
        parse_assignment("vehicle.hull.mass")
    assert info.value.path == "--set"


def test_dump_yaml_round_trips():
    s = grouser.load_scenario({"vehicle": "hsv50", "driver": {"type": "speed", "target": "15 km/h"}})
    again = grouser.load_scenario(yaml.safe_load(dump_yaml(s)))
    assert again == s
