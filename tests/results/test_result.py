"""Result: channel access, error suggestions, pandas view, per-channel statistics."""
import math

import numpy as np
import pytest

from grouser.results import Result
from grouser.results.synthetic import synthetic_result


@pytest.fixture(scope="module")
def res():
    return synthetic_result(duration=4.0, output_step=0.02, speed=4.0, yaw_rate=0.15, tau=1.0)


def test_channel_access_matches_the_closed_form(res):
    # synthetic_result defines v(t) = V (1 - exp(-t / tau)); the array is that formula, computed once.
    t = res.time
    np.testing.assert_allclose(res["chassis.vel.x"], 4.0 * (1 - np.exp(-t / 1.0)), rtol=0, atol=1e-12)
    assert len(res) == 201 and res.time[0] == 0.0
    assert res.duration == pytest.approx(4.0, abs=1e-12)
    assert res.units["chassis.vel.x"] == "m/s" and res.units["left.sprocket.torque"] == "N m"
    assert "chassis.pitch" in res and "chassis.nope" not in res


def test_channels_keep_insertion_order():
    t = np.arange(3.0)
    r = Result(t, {"b.z": t, "a.x": 2 * t, "c.load": 3 * t}, {}, {}, {}, {}, {}, {}, [])
    assert r.channels == ["b.z", "a.x", "c.load"]
    # Units not given are guessed from the names.
    assert r.units == {"b.z": "", "a.x": "", "c.load": "N"}


def test_unknown_channel_keyerror_suggests_close_names(res):
    with pytest.raises(KeyError) as info:
        res["chassis.vel.q"]
    msg = str(info.value)
    assert "chassis.vel.q" in msg and "did you mean" in msg and "chassis.vel.x" in msg


def test_shape_mismatch_names_the_channel():
    with pytest.raises(ValueError, match="left.slip"):
        Result(np.arange(4.0), {"left.slip": np.zeros(3)})
    with pytest.raises(ValueError, match="chassis"):
        Result(np.arange(4.0), {}, poses={"chassis": np.zeros((4, 6))})


def test_to_pandas_has_time_index_and_one_column_per_channel(res):
    pytest.importorskip("pandas")
    df = res.to_pandas()
    assert df.shape == (len(res), len(res.channels))
    assert list(df.columns) == res.channels and df.index.name == "time"
    np.testing.assert_array_equal(df.index.to_numpy(), res.time)
    np.testing.assert_array_equal(df["left.roadwheel3.load"].to_numpy(), res["left.roadwheel3.load"])


def test_channel_stats_ignore_non_finite_samples():
    t = np.arange(5.0)
    r = Result(t, {"a.force": [1.0, 2.0, np.nan, 3.0, 4.0], "b.force": [np.nan] * 5})
    s = r.channel_stats()
    # Over the finite samples 1, 2, 3, 4: mean 2.5, rms sqrt(30 / 4).
    assert s["a.force"] == {"unit": "N", "min": 1.0, "max": 4.0, "mean": 2.5, "rms": pytest.approx(math.sqrt(7.5), rel=1e-15)}
    assert s["b.force"]["min"] is None and s["b.force"]["rms"] is None


def test_repr_names_vehicle_samples_and_rtf(res):
    text = repr(res)
    assert "m113-like" in text and "201 samples" in text and "rtf 0.25" in text
