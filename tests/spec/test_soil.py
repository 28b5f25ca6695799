"""The soil file format: library soils, Wong units, and errors that name the field."""
import math
import textwrap

import pytest

from grouser.errors import SpecError
from grouser.spec.io import dump_yaml, library_names
from grouser.spec.soil import DEFAULT_A_U, DEFAULT_K0, Soil, load_soil

# Converting kN to N is one multiplication: exact to double round-off.
EXACT = 1e-12

SAND = {"bekker": {"k_c": 999.9, "k_phi": 1.5284e6, "n": 1.1},
        "mohr_coulomb": {"c": 1040.0, "phi": 0.4887}, "shear_modulus": 0.01}


def _soil(**changes):
    d = {k: dict(v) if isinstance(v, dict) else v for k, v in SAND.items()}
    for path, value in changes.items():
        group, _, key = path.partition("__")
        if key:
            d.setdefault(group, {})[key] = value
        else:
            d[group] = value
    return d


def _error(data):
    with pytest.raises(SpecError) as info:
        load_soil(data)
    return info.value


@pytest.mark.parametrize("name", library_names("soils"))
def test_every_library_soil_loads_names_its_source_and_round_trips(name):
    s = load_soil(name)
    assert s.name == name and s.description and s.source
    assert s.units == "si"
    # The loaded spec is SI: dumped and read again it is the same soil, whatever the file's units.
    import yaml
    assert load_soil(yaml.safe_load(dump_yaml(s))) == s


def test_library_holds_the_papers_soils():
    names = set(library_names("soils"))
    assert {"dry_sand", "heavy_clay", "snow", "lete_sand", "lean_clay_22", "upland_sandy_loam",
            "north_gower_clayey_loam", "grenville_loam"} <= names
    assert len(names) >= 12


def test_dry_sand_is_seed_002_table_2():
    s = load_soil("dry_sand")
    assert (s.bekker.k_c, s.bekker.k_phi, s.bekker.n) == (999.9, 1.5284e6, 1.1)
    assert (s.mohr_coulomb.c, s.mohr_coulomb.phi, s.shear_modulus) == (1040.0, 0.4887, 0.010)
    assert (s.repetitive.k0, s.repetitive.A_u) == (0.0, 5.030e8)
    assert math.degrees(s.mohr_coulomb.phi) == pytest.approx(28.0, abs=0.01)   # Table 2: 28.0 deg


def test_seed_002_table_1_rows_in_si():
    clay, snow = load_soil("heavy_clay"), load_soil("snow")
    assert (clay.bekker.n, clay.bekker.k_c, clay.bekker.k_phi) == pytest.approx((0.11, 1840.0, 103270.0), rel=EXACT)
    assert (snow.bekker.n, snow.bekker.k_c, snow.bekker.k_phi) == pytest.approx((1.6, 4370.0, 196720.0), rel=EXACT)


def test_wong_units_convert_k_c_k_phi_c_and_phi_exactly():
    wong = load_soil({"units": "wong", "bekker": {"k_c": 0.99, "k_phi": 1528.43, "n": 1.1},
                      "mohr_coulomb": {"c": 1.04, "phi": 28.0}, "shear_modulus": "1 cm"})
    assert wong.units == "si"
    assert wong.bekker.k_c == pytest.approx(990.0, rel=EXACT)
    assert wong.bekker.k_phi == pytest.approx(1528430.0, rel=EXACT)
    assert wong.bekker.n == 1.1
    assert wong.mohr_coulomb.c == pytest.approx(1040.0, rel=EXACT)
    assert wong.mohr_coulomb.phi == pytest.approx(math.radians(28.0), rel=EXACT)
    assert wong.shear_modulus == pytest.approx(0.01, rel=EXACT)


def test_strings_with_units_mean_what_they_say_in_either_mode():
    for units in ("si", "wong"):
        s = load_soil(_soil(units=units, mohr_coulomb__c="1.04 kPa", mohr_coulomb__phi="28 deg"))
        assert s.mohr_coulomb.c == pytest.approx(1040.0, rel=EXACT)
        assert s.mohr_coulomb.phi == pytest.approx(math.radians(28.0), rel=EXACT)


def test_repetitive_defaults_to_seed_002():
    s = load_soil(_soil())
    assert (s.repetitive.k0, s.repetitive.A_u) == (DEFAULT_K0, DEFAULT_A_U) == (0.0, 5.030e8)


def test_load_soil_from_a_file_and_a_bad_reference(tmp_path):
    p = tmp_path / "mine.yaml"
    p.write_text(textwrap.dedent("""\
        name: mine
        units: wong
        bekker: {k_c: 0.99, k_phi: 1528.43, n: 1.1}
        mohr_coulomb: {c: 1.04, phi: 28}
        shear_modulus: 10 mm
        """))
    s = load_soil(p)
    assert s.name == "mine" and s.source == ""            # a user's file need not name a source
    assert s.bekker.k_phi == pytest.approx(1528430.0, rel=EXACT)
    e = _error_ref("no_such_soil")
    assert e.path == "soil" and "dry_sand" in e.allowed


def _error_ref(ref):
    with pytest.raises(SpecError) as info:
        load_soil(ref)
    return info.value


@pytest.mark.parametrize("changes, path, words", [
    ({"bekker__n": -1.0}, "bekker.n", "greater than 0"),
    ({"mohr_coulomb__phi": "95 deg"}, "mohr_coulomb.phi", "below 90 deg"),
    ({"mohr_coulomb__phi": 28}, "mohr_coulomb.phi", "bare number is radians"),
    ({"bekker__kc": 1.0}, "bekker.kc", "unknown field"),
    ({"frobnicate": 1}, "frobnicate", "unknown field"),
    ({"bekker__k_c": 0.0, "bekker__k_phi": 0.0}, "bekker", "k_c/b + k_phi must be > 0"),
    ({"bekker__k_phi": -5.0}, "bekker.k_phi", "greater than or equal to 0"),
    ({"shear_modulus": 0.0}, "shear_modulus", "greater than 0"),
    ({"mohr_coulomb__c": -1.0}, "mohr_coulomb.c", "greater than or equal to 0"),
    ({"repetitive": {"k0": 0.0, "A_u": 0.0}}, "repetitive", "needs a slope"),
    ({"units": "imperial"}, "units", "'si' or 'wong'"),
    ({"shear_modulus": "1 kg"}, "shear_modulus", "expected m"),
])
def test_bad_input_names_the_field(changes, path, words):
    e = _error(_soil(**changes))
    assert e.path == path
    assert words in e.allowed


def test_phi_95_deg_in_wong_units_names_the_field():
    e = _error(_soil(units="wong", mohr_coulomb__phi=95))
    assert e.path == "mohr_coulomb.phi" and "read as 95 deg" in e.allowed


def test_missing_field_and_root_prefix():
    d = _soil()
    del d["bekker"]["n"]
    with pytest.raises(SpecError) as info:
        load_soil(d, root="terrain.soil")
    assert (info.value.path, info.value.allowed) == ("terrain.soil.bekker.n", "required field is missing")


def test_library_soil_without_source_is_refused(monkeypatch, tmp_path):
    from grouser.spec import files as io
    (tmp_path / "nameless.yaml").write_text(
        "bekker: {k_c: 1, k_phi: 1, n: 1}\nmohr_coulomb: {c: 0, phi: 0}\nshear_modulus: 0.01\n")
    monkeypatch.setattr(io, "library_dir", lambda kind: tmp_path)
    e = _error_ref("nameless")
    assert e.path == "source" and "where its numbers come from" in e.allowed


def test_soil_is_frozen():
    s = Soil.model_validate(SAND)
    with pytest.raises(Exception):
        s.shear_modulus = 1.0
