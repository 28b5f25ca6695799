"""The track-model registry: every registered model exports the whole interface, and an
unsupported combination is a SpecError at build time."""
import numpy as np
import pytest

import grouser
from grouser.errors import SpecError
from grouser.sim.run import build
from grouser.track import registry


@pytest.mark.parametrize("name", registry.MODELS)
def test_every_model_exports_the_interface(name):
    pkg = registry.track_model(name)
    missing = [n for n in registry.INTERFACE if not hasattr(pkg, n)]
    assert not missing, f"{name} lacks {missing}"
    assert pkg.NAME == name
    assert set(pkg.CAPABILITIES) == set(registry.CAPABILITY_KEYS)
    assert all(isinstance(v, bool) for v in pkg.CAPABILITIES.values())


def test_unknown_model_is_a_spec_error_naming_the_allowed():
    with pytest.raises(SpecError) as e:
        registry.track_model("tank")
    assert "massless" in str(e.value) and "track_model" in str(e.value)


def test_wheeled_on_soil_is_refused_at_build_naming_the_models_that_can():
    sc = grouser.load_scenario("m113_sand", track_model="wheeled")
    with pytest.raises(SpecError) as e:
        build(sc)
    msg = str(e.value)
    assert "terrain.soil" in msg and "massless" in msg and "segmented" in msg


@pytest.mark.parametrize("name", registry.MODELS)
def test_each_model_builds_the_m113_with_its_own_arrays(name):
    """The same vehicle file builds on every rung; only the segmented model has a chain row, only
    the band and partial tracks a band row; the models with a track tension (segmented, band,
    partial) have the idler on its tensioner as a link; the massless ground contact (massless,
    band) has the irregularities between wheels; m1 keeps one road wheel a side."""
    from grouser.model import band as LB, layout as L, massless as LM, segmented as LS

    b = build(grouser.load_scenario("m113_flat", track_model=name, step=1e-4))
    has_chain = b.model.chain[:, LS.CHAIN_N].sum() > 0
    assert has_chain == registry.track_model(name).HAS_SHOES
    has_band = b.model.band[:, LB.BAND_N].sum() > 0
    assert has_band == (name in ("band", "partial"))
    nroadwheel_links = 2 * (1 if name == "m1" else 5)
    assert b.model.layout[L.LAYOUT_NLINK] == nroadwheel_links + (2 if has_chain or has_band else 0)
    assert b.model.massless[LM.MASSLESS_FACTITIOUS] == (name in ("massless", "band"))


def test_only_the_massless_track_pulls_on_its_wheels_with_the_pretension():
    from grouser.model import massless as LM

    T = {"vehicle.tracks.left.track.massless.pretension": 2e4,
         "vehicle.tracks.right.track.massless.pretension": 2e4}
    pulls = {}
    for name in ("wheeled", "massless", "segmented"):
        b = build(grouser.load_scenario("m113_flat", track_model=name, step=1e-4, overrides=T))
        pulls[name] = np.abs(b.model.massless_wheel[:, LM.MWHEEL_PULL:LM.MWHEEL_PULL + 2]).max()
    # The belt's pull on a wheel is T |d_out - d_in|: of the order of T at the end wheels.
    assert 0.1 * 2e4 < pulls["massless"] < 2 * 2e4
    assert pulls["wheeled"] == 0.0 and pulls["segmented"] == 0.0


@pytest.mark.parametrize("name", ["wheeled", "massless", "segmented"])
def test_the_vehicle_file_runs_as_it_is_outside_the_presets(name):
    # prepare() is where a preset (m1, m2) derives its vehicle; every other model runs the file's.
    sc = grouser.load_scenario("m113_flat", track_model=name)
    assert registry.track_model(name).prepare(sc) is sc
