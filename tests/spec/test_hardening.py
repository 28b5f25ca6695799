"""Input hardening (grouser issue 17): every number finite and inside its physical bounds, sizes
checked against the memory budget before anything is allocated, files refused when binary,
undecodable, alias-bombed or too deep, and running-gear geometry checked for sense. Each refusal
is a SpecError naming the field."""
import math

import annotated_types as at
import pytest

from grouser.errors import SpecError
from grouser.spec import budget
from grouser.spec.base import Spec
from grouser.spec.io import MAX_DEPTH, bounded_load, library_names, load_scenario, load_vehicle


def _refused(path_part, **kw):
    overrides = kw.pop("overrides", None)
    with pytest.raises(SpecError) as info:
        load_scenario(kw.pop("name", "m113_flat"), overrides=overrides, **kw)
    assert path_part in info.value.path, str(info.value)
    return info.value


@pytest.mark.parametrize("key, value", [
    ("initial.yaw", math.inf), ("initial.yaw", math.nan), ("duration", math.inf), ("gravity", -9.81),
    ("gravity", 0.0), ("gravity", 1e30), ("vehicle.hull.mass", 1e30), ("vehicle.hull.mass", math.nan),
    ("terrain.height", math.nan), ("terrain.height", 1e300), ("initial.position", [1e300, 0.0]),
    ("vehicle.tracks.left.roadwheels[0].position", [math.nan, -0.215]),
    ("vehicle.tracks.left.sprocket.teeth", 10 ** 12), ("vehicle.tracks.left.track.pitch", 1e6),
    ("step", 1e-12), ("vehicle.tracks.left.track.massless.sample_spacing", 1e-9),
])
def test_nonfinite_and_absurd_numbers_name_their_field(key, value):
    _refused(key, overrides={key: value})


def test_cli_style_settings_name_their_field():
    # --t-end 1e400 reads as infinity; -1 is not a duration.
    assert _refused("duration", duration="1e400").path == "duration"
    _refused("duration", duration="-1")
    _refused("initial.drop_height", overrides={"initial.settle": False, "initial.drop_height": math.inf})


def test_driver_tables_and_inputs_are_bounded():
    _refused("driver.left", overrides={"driver.left": {"table": [[0, 0], [math.nan, 1]]}})
    _refused("driver.left", overrides={"driver.left": {"table": [[0, 0], [1, 1e300]]}})
    _refused("driver.left", overrides={"driver.left": 1e300})


def test_seed_and_road_sizes():
    _refused("terrain.seed", name="m113_iso_d", overrides={"terrain.seed": -1})
    err = _refused("terrain.resolution", name="m113_iso_d", overrides={"terrain.resolution": 1e-3})
    assert "GiB" in err.allowed and "budget" in err.allowed
    _refused("terrain.length", name="m113_iso_d", overrides={"terrain.length": 1e9})
    _refused("terrain.steps", name="robot_stairs", overrides={"terrain.steps": 10 ** 9})
    _refused("terrain.soil_grid.cell", name="m113_sand", overrides={"terrain.soil_grid.cell": 1e-5})
    err = _refused("terrain.soil_grid.cell", name="m113_sand",
                   overrides={"terrain.soil_grid": {"cell": 0.001, "extent": [[-1e3, 1e3], [-1e3, 1e3]]}})
    assert "GiB" in err.allowed


def test_output_samples_are_estimated_against_the_budget():
    # 1e6 s at 1 ms: 1e9 samples of the M113's bodies, terabytes.
    err = _refused("output_step", duration=1e6, overrides={"output_step": 1e-3})
    assert "GiB" in err.allowed
    # An hour at 10 ms is fine (~1 GiB is under the budget).
    load_scenario("m113_flat", duration=3600, overrides={"output_step": 0.01})
    assert "MAX_STEPS" in _refused("step", duration=1e6, step=1e-6).allowed   # 1e12 steps


@pytest.mark.parametrize("key, value, where", [
    ("vehicle.tracks.left.roadwheels[0].suspension.travel", [math.nan, math.nan], "suspension.travel"),
    ("vehicle.tracks.left.roadwheels[0].suspension.travel", [0.5, -0.6], "suspension.travel"),
    ("vehicle.tracks.left.idler.mount.travel", [0.1, -0.1], "idler.mount.travel"),
    ("vehicle.tracks.left.roadwheels[1].position", [-0.7, -0.215], "left.roadwheels[1].position"),
    ("vehicle.tracks.left.idler.position", [-0.1, 0.0], "left.idler.position"),
    ("vehicle.tracks.left.track.pitch", 0.5, "left.track.pitch"),
    ("vehicle.tracks.left.track.shoes", 90, "left.track.shoes"),
])
def test_geometry_sense(key, value, where):
    _refused(where, overrides={key: value})


def test_every_library_vehicle_and_scenario_still_loads():
    for name in library_names("vehicles"):
        load_vehicle(name)
    for name in library_names("scenarios"):
        load_scenario(name)


def _spec_models():
    seen, todo = [], [Spec]
    while todo:
        for c in todo.pop().__subclasses__():
            seen.append(c)
            todo.append(c)
    return seen


def test_every_bounded_field_states_its_bounds():
    import grouser.spec.scenario  # noqa: F401  (every spec module imported)
    import grouser.spec.soil  # noqa: F401

    missing = []
    for model in _spec_models():
        for name, f in model.model_fields.items():
            if any(isinstance(m, (at.Ge, at.Gt, at.Le, at.Lt)) for m in f.metadata) and "bounds:" not in (f.description or ""):
                missing.append(f"{model.__name__}.{name}")
    assert not missing
    from grouser.spec.scenario import Scenario

    assert "bounds: >= 0.1 and <= 100" in Scenario.model_fields["gravity"].description


@pytest.mark.parametrize("raw, why", [
    ("vehicle: m113\nname: caf\xe9\n".encode("latin-1"), "not UTF-8"),
    ("vehicle: m113\n".encode("utf-16"), "UTF-16"),
    (bytes(range(256)), "binary"),
])
def test_undecodable_files(tmp_path, raw, why):
    p = tmp_path / "s.yaml"
    p.write_bytes(raw)
    with pytest.raises(SpecError, match=why) as info:
        load_scenario(p)
    assert info.value.path == "scenario"


def test_alias_bomb_and_deep_nesting_are_refused_at_once(tmp_path):
    bomb = "a: &a [x,x,x,x,x,x,x,x,x]\n" + "".join(
        f"{c}: &{c} [*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p}]\n" for p, c in zip("abcdefgh", "bcdefghi"))
    with pytest.raises(SpecError, match="aliases"):
        bounded_load(bomb, "scenario")
    with pytest.raises(SpecError, match=f"deeper than {MAX_DEPTH}"):
        bounded_load("x: " + "[" * 5000 + "]" * 5000, "scenario")
    with pytest.raises(SpecError, match="deeper than"):
        bounded_load("x: " + "{a: " * 3000 + "1" + "}" * 3000, "scenario")
    # The library's own anchors and merge keys stay fine (m113.yaml uses both).
    assert load_vehicle("m113").tracks.left.roadwheels[1].radius == 0.305


def test_heightmap_pixel_cap(tmp_path):
    import struct
    import zlib

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))
    p = tmp_path / "bomb.png"
    p.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 30000, 30000, 8, 0, 0, 0, 0))
                  + chunk(b"IDAT", zlib.compress(b"\0" * 30001)) + chunk(b"IEND", b""))
    from grouser.spec.terrain import Heightmap
    from grouser.terrain import build_terrain

    with pytest.raises(SpecError, match="pixels") as info:
        build_terrain(Heightmap(file=str(p), size=(10, 10)))
    assert info.value.path == "terrain.file" and str(budget.MAX_PIXELS) in info.value.allowed
