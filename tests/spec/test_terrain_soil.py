"""terrain.soil and terrain.soil_grid in a scenario: the forms a soil is given in, the grid's
options and defaults, and errors that name the field."""
import pytest

import grouser
from grouser.model.layout import LAYOUT_SOIL_MOVING
from grouser.errors import SpecError
from grouser.sim.run import build
from grouser.soil.grid import SOILGRID_DX, SOILWIN_NX, SOILWIN_NY
from grouser.spec.soil import load_soil


def _load(terrain, **kw):
    return grouser.load_scenario({"vehicle": "m113", "terrain": terrain, **kw})


def _error(terrain, **kw):
    with pytest.raises(SpecError) as info:
        _load(terrain, **kw)
    return info.value


def test_a_soil_by_library_name_path_file_key_or_mapping(tmp_path):
    sand = load_soil("dry_sand")
    assert _load({"type": "plane", "soil": "dry_sand"}).terrain.soil == sand
    path = tmp_path / "my_sand.yaml"
    path.write_text("bekker: {k_c: 999.9, k_phi: 1.5284e6, n: 1.1}\nmohr_coulomb: {c: 1040, phi: 28 deg}\n"
                    "shear_modulus: 10 mm\n")
    assert _load({"type": "plane", "soil": str(path)}).terrain.soil.bekker.k_phi == 1.5284e6
    # {file: ...} is relative to the scenario file.
    sc = tmp_path / "sc.yaml"
    sc.write_text("vehicle: m113\nterrain: {type: plane, soil: {file: my_sand.yaml}}\n")
    assert grouser.load_scenario(sc).terrain.soil.shear_modulus == pytest.approx(0.01)
    inline = sand.model_dump(mode="json")
    assert _load({"type": "plane", "soil": inline}).terrain.soil == sand
    # A scenario with soil dumps and loads back to itself.
    s = _load({"type": "iso8608", "class": "C", "soil": "dry_sand", "soil_grid": {"cell": 0.04}})
    assert grouser.load_scenario(s.model_dump(mode="json", by_alias=True)) == s


def test_soil_errors_name_the_field():
    e = _error({"type": "plane", "soil": "quicksand"})
    assert e.path == "terrain.soil" and "dry_sand" in str(e)
    e = _error({"type": "plane", "soil": {"bekker": {"k_c": 1, "k_phi": 1, "n": -1},
                                          "mohr_coulomb": {"c": 0, "phi": 0.3}, "shear_modulus": 0.01}})
    assert e.path == "terrain.soil.bekker.n"
    e = _error({"type": "plane", "soil_grid": {"cell": 0.05}})
    assert e.path == "terrain.soil_grid" and "terrain.soil" in str(e)
    e = _error({"type": "plane", "soil": "dry_sand", "soil_grid": {"extent": [[0, 1], [0, 1]], "moving": {}}})
    assert e.path == "terrain.soil_grid"
    e = _error({"type": "plane", "soil": "dry_sand", "soil_grid": {"extent": [[1, 0], [0, 1]]}})
    assert e.path == "terrain.soil_grid"
    e = _error({"type": "plane", "soil": "dry_sand", "soil_grid": {"cell": -0.1}})
    assert e.path == "terrain.soil_grid.cell"


def test_grid_defaults_come_from_the_vehicle():
    # Massless: cells of the sample spacing (half the 0.154 m pitch); a moving window, square,
    # the footprint's diagonal plus 1 m (M113: 4.47 m x 2.54 m -> 6.1 m).
    b = build(_load({"type": "plane", "soil": "dry_sand"}, step=0.005))
    assert b.model.soil_grid[SOILGRID_DX] == pytest.approx(0.077)
    n = b.workspace.soil_window[SOILWIN_NX]
    assert n == b.workspace.soil_window[SOILWIN_NY] and n * 0.077 == pytest.approx(6.14, abs=0.08)
    # Segmented: a third of the pitch. A fixed extent is rounded up to whole cells.
    b = build(_load({"type": "plane", "soil": "dry_sand", "soil_grid": {"extent": [[-5, 5], [-2, 2]]}},
                    track_model="segmented", step=0.00025))
    assert b.model.soil_grid[SOILGRID_DX] == pytest.approx(0.154 / 3)
    assert b.workspace.soil_window[SOILWIN_NX] == 195 and b.model.layout[LAYOUT_SOIL_MOVING] == 0


def test_the_step_limit_names_the_soil():
    with pytest.raises(SpecError) as info:
        build(_load({"type": "plane", "soil": "dry_sand"}, step=0.008))
    assert info.value.path == "step" and "unload-reload" in str(info.value)
    assert "terrain.soil" in str(info.value)
