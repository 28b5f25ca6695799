"""step: auto (compiler/steplimit.py resolve_step): the largest step at most AUTO_FRACTION of the
build's stable step that divides output_step into whole steps, for every track model."""
import math

import pytest

import grouser
from grouser.compiler.steplimit import AUTO_FRACTION
from grouser.errors import SpecError
from grouser.sim.run import build


@pytest.mark.parametrize("model", ["wheeled", "massless", "segmented"])
def test_auto_step_divides_the_output_step_inside_the_stable_step(model):
    sc = grouser.load_scenario("m113_flat", track_model=model, step="auto", output_step="10 ms")
    b = build(sc)
    n = 0.01 / b.dt
    assert abs(n - round(n)) < 1e-9                      # whole steps per output step
    assert b.dt <= AUTO_FRACTION * b.dt_max * (1 + 1e-12)
    # The largest such step: one fewer step per output step would break the fraction.
    assert 0.01 / (round(n) - 1) > AUTO_FRACTION * b.dt_max if round(n) > 1 else True
    assert "auto" in b.step_note and f"{b.dt_max:.3g}" in b.step_note


def test_auto_is_the_default_and_a_set_step_is_still_checked():
    sc = grouser.load_scenario({"vehicle": "m113", "track_model": "segmented"})
    assert sc.step == "auto"
    b = build(sc)
    assert b.dt < b.dt_max
    with pytest.raises(SpecError) as e:
        build(grouser.load_scenario({"vehicle": "m113", "track_model": "segmented", "step": "2 ms"}))
    assert "at most" in str(e.value) and "step" in str(e.value)


def test_a_run_at_auto_records_on_the_output_step():
    sc = grouser.load_scenario({"vehicle": "m113", "track_model": "massless", "duration": 0.2,
                                "output_step": "20 ms"})
    r = grouser.simulate(sc)
    assert len(r.time) == 11
    assert math.isclose(r.time[-1], 0.2, rel_tol=1e-9)
    assert r.meta["step"] <= 0.02 and "auto" in r.meta["step_note"]
