"""Specs to models: files read (CSV, PNG, OBJ/STL), conventions kept, and bad input refused with
the field's path."""
import math
from importlib import resources

import numpy as np
import pytest
from pydantic import ValidationError
from PIL import Image

from grouser.errors import SpecError
from grouser.spec import terrain as ts
from grouser.terrain import GRID, MESH, PLANE, PROFILE, build_terrain, height

LIBRARY = resources.files("grouser") / "library" / "terrains"


def test_friction_is_nan_unless_given_and_arrays_are_read_only():
    t = build_terrain(ts.Plane(slope="5 deg"))
    assert t.kind == PLANE and math.isnan(t.friction)
    assert t.plane_dzdx == pytest.approx(math.tan(math.radians(5)), rel=1e-15)
    t = build_terrain(ts.Profile(points=[(0, 0), (1, 1)], friction=0.7))
    assert t.friction == 0.7
    with pytest.raises(ValueError):
        t.profile_x[0] = 1.0


def test_profile_csv_with_header_and_comments():
    t = build_terrain(ts.Profile(file=str(LIBRARY / "washboard.csv")))
    assert t.kind == PROFILE and len(t.profile_x) == 11
    np.testing.assert_allclose(height(t, [2.0, 5.5, 5.75, 10.0, 20.0], 0.0),
                               [0.0, 0.05, 0.025, 0.1, 0.1], atol=1e-15)


@pytest.mark.parametrize("text, match", [
    ("x,z\n0,0\n1,oops\n", "line 3"),
    ("0,0,0\n1,1,1\n", "two columns"),
    ("x,z\n0,0\n", "at least two"),
])
def test_bad_profile_csv_is_refused_with_its_line(tmp_path, text, match):
    p = tmp_path / "p.csv"
    p.write_text(text)
    with pytest.raises(SpecError, match=match) as info:
        build_terrain(ts.Profile(file=str(p)))
    assert info.value.path == "terrain.file"


def test_profile_x_must_not_decrease_and_files_must_exist(tmp_path):
    with pytest.raises(SpecError, match="must not decrease") as info:
        build_terrain(ts.Profile(points=[(0, 0), (2, 0), (1, 0)]))
    assert info.value.path == "terrain.points[2]"
    with pytest.raises(SpecError, match="an existing file") as info:
        build_terrain(ts.Profile(file=str(tmp_path / "none.csv")), path="scenario.terrain")
    assert info.value.path == "scenario.terrain.file"


def test_inline_heights_rows_run_along_y_from_the_origin():
    t = build_terrain(ts.Heightmap(heights=[[0, 1, 2], [3, 4, 5]], size=(2.0, 1.0), origin=(10.0, 20.0)))
    assert t.kind == GRID and t.grid_z.shape == (2, 3) and (t.grid_dx, t.grid_dy) == (1.0, 1.0)
    np.testing.assert_allclose(height(t, [10.0, 12.0, 10.0, 11.5], [20.0, 20.0, 21.0, 20.5]),
                               [0.0, 2.0, 3.0, 0.5 * (1.5 + 4.5)], atol=1e-15)


def test_png_row_zero_is_the_far_edge_and_gray_levels_span_height_range(tmp_path):
    img = np.zeros((3, 4), np.uint8)
    img[0, 0] = 255                                  # top-left pixel: x = origin x, y = far edge
    img[2, 3] = 51                                   # bottom-right: x far, y = origin y; 0.2 white
    p = tmp_path / "h.png"
    Image.fromarray(img, mode="L").save(p)
    t = build_terrain(ts.Heightmap(file=str(p), size=(3.0, 2.0), origin=(1.0, -1.0),
                                   height_range=(-0.5, 1.5)))
    z = height(t, [1.0, 4.0, 2.0], [1.0, -1.0, 0.0])
    np.testing.assert_allclose(z, [1.5, -0.5 + 2.0 * 51 / 255, -0.5], atol=1e-12)


def test_colour_and_16_bit_pngs_are_read_as_gray(tmp_path):
    rgb = np.zeros((2, 2, 3), np.uint8)
    rgb[...] = 255
    Image.fromarray(rgb, mode="RGB").save(tmp_path / "c.png")
    t = build_terrain(ts.Heightmap(file=str(tmp_path / "c.png"), size=(1, 1), height_range=(0, 2)))
    np.testing.assert_allclose(t.grid_z, 2.0)
    deep = np.array([[0, 65535], [32768, 1000]], np.uint16)
    Image.fromarray(deep).save(tmp_path / "d.png")
    t = build_terrain(ts.Heightmap(file=str(tmp_path / "d.png"), size=(1, 1)))
    np.testing.assert_allclose(t.grid_z, deep[::-1] / 65535, atol=1e-15)


def test_library_hill_png_builds():
    t = build_terrain(ts.Heightmap(file=str(LIBRARY / "hill.png"), size=(20.0, 20.0),
                                   origin=(-10.0, -10.0), height_range=(0.0, 1.5)))
    assert t.grid_z.shape == (33, 33)
    assert height(t, 0.0, 0.0) == pytest.approx(1.5, abs=1.5 / 255)
    assert height(t, 10.0, 10.0) < 0.01


@pytest.mark.parametrize("content, match", [(b"not an image", "readable PNG"), (None, "2 x 2")])
def test_bad_heightmaps_are_refused(tmp_path, content, match):
    p = tmp_path / "bad.png"
    if content is None:
        Image.fromarray(np.zeros((1, 5), np.uint8)).save(p)
    else:
        p.write_bytes(content)
    with pytest.raises(SpecError, match=match) as info:
        build_terrain(ts.Heightmap(file=str(p), size=(1, 1)))
    assert info.value.path == "terrain.file"
    with pytest.raises(SpecError, match="equal length") as info:
        build_terrain(ts.Heightmap(heights=[[0, 1], [2]], size=(1, 1)))
    assert info.value.path == "terrain.heights"


def test_mesh_library_sample_builds():
    t = build_terrain(ts.Mesh(file=str(LIBRARY / "bridge.obj"), offset=(0, 0, 1.0)))
    assert t.kind == MESH
    # 16 faces: the 4 deck sides (8 faces) are walls and the 2 underside faces ceilings.
    assert len(t.mesh_face) == 6 and len(t.mesh_vert) == 16
    assert height(t, 0.0, 0.0, 1.0) == 1.0


def test_generated_terrains_build_and_check_their_fields():
    assert build_terrain(ts.Stairs()).kind == PROFILE
    t = build_terrain(ts.ISO8608(length=50.0, width=3.0, resolution=0.1, start=5.0))
    assert t.kind == GRID and t.grid_z.shape == (31, 501)
    assert (t.grid_x0, t.grid_y0, t.grid_dx) == (5.0, -1.5, pytest.approx(0.1))
    t = build_terrain(ts.ISO8608(length=50.0, resolution=0.1, lateral="extruded"))
    assert t.kind == PROFILE and len(t.profile_x) == 501
    with pytest.raises(SpecError, match="widen it") as info:
        build_terrain(ts.Ditch(depth=1.0, width=1.0, wall_slope="45 deg"))
    assert info.value.path == "terrain.width"
    with pytest.raises(SpecError) as info:
        build_terrain(ts.ISO8608(length=1.0, resolution=0.5))
    assert info.value.path == "terrain.resolution"
    # A slope of 90 deg or more is refused by the schema itself (spec/terrain.py Tilt).
    with pytest.raises(ValidationError, match="slope"):
        ts.Plane(slope="95 deg")
    with pytest.raises(SpecError):
        build_terrain({"type": "plane"})
