"""Damaged result files (grouser issue 17): load_result refuses each with a ResultFileError naming
the file and the object, never another exception, never following a link out of the file."""
import json

import h5py
import numpy as np
import pytest

from grouser.errors import ResultFileError, SpecError
from grouser.results.result import load_result
from grouser.results.synthetic import synthetic_result


@pytest.fixture(scope="module")
def good(tmp_path_factory):
    path = tmp_path_factory.mktemp("good") / "result.h5"
    synthetic_result(duration=1.0, output_step=0.05).save(path)
    return path


def _copy(good, tmp_path, name="r.h5"):
    p = tmp_path / name
    p.write_bytes(good.read_bytes())
    return p


def _refused(path, match):
    with pytest.raises(ResultFileError, match=match) as info:
        load_result(path)
    assert str(path) in info.value.path or str(path) == info.value.value
    assert isinstance(info.value, SpecError)   # the CLI's exit 2
    return info.value


def test_good_file_loads(good):
    assert len(load_result(good)) == 21


@pytest.mark.parametrize("key", ["meta", "scenario", "warnings"])
def test_missing_attribute(good, tmp_path, key):
    p = _copy(good, tmp_path)
    with h5py.File(p, "a") as f:
        del f.attrs[key]
    assert f"/@{key}" in _refused(p, "missing attribute").path


def test_malformed_and_mistyped_json(good, tmp_path):
    p = _copy(good, tmp_path)
    with h5py.File(p, "a") as f:
        f.attrs["meta"] = "{not json"
    _refused(p, "malformed JSON")
    with h5py.File(p, "a") as f:
        f.attrs["meta"] = json.dumps([1, 2])
    _refused(p, "a JSON dict, got list")


def test_wrong_shapes_dtypes_and_units(good, tmp_path):
    p = _copy(good, tmp_path)
    with h5py.File(p, "a") as f:
        name = next(iter(f["channels"]))
        del f["channels"][name]
        f["channels"][name] = np.zeros(5)
    assert _refused(p, r"shape \(5,\), expected \(21,\)").path.endswith(f"/channels/{name}")
    p = _copy(good, tmp_path, "pose.h5")
    with h5py.File(p, "a") as f:
        name = next(iter(f["poses"]))
        del f["poses"][name]
        f["poses"][name] = np.zeros((21, 6))
    _refused(p, r"expected \(21, 7\)")
    p = _copy(good, tmp_path, "str.h5")
    with h5py.File(p, "a") as f:
        del f["time"]
        f["time"] = np.array([b"a"] * 21)
    _refused(p, "numeric data expected")
    p = _copy(good, tmp_path, "unit.h5")
    with h5py.File(p, "a") as f:
        del f["channels"][next(iter(f["channels"]))].attrs["unit"]
    _refused(p, "unit attribute")
    p = _copy(good, tmp_path, "time.h5")
    with h5py.File(p, "a") as f:
        f["time"][3] = np.nan
    _refused(p, "non-decreasing")


def test_external_link_is_refused_not_followed(good, tmp_path):
    p = _copy(good, tmp_path)
    with h5py.File(p, "a") as f:
        name = next(iter(f["channels"]))
        del f["channels"][name]
        f["channels"][name] = h5py.ExternalLink("/etc/passwd", "/x")
    assert _refused(p, "ExternalLink").path.endswith(f"/channels/{name}")


def test_soft_link_loop(good, tmp_path):
    p = _copy(good, tmp_path)
    with h5py.File(p, "a") as f:
        del f["poses"]
        f["poses"] = h5py.SoftLink("/poses")
    _refused(p, "SoftLink")


def test_huge_declared_dataset(good, tmp_path):
    # A file of a few kB declaring 1e11 samples: chunked, compressed, never written.
    p = _copy(good, tmp_path)
    with h5py.File(p, "a") as f:
        del f["time"]
        f.create_dataset("time", shape=(10 ** 11,), dtype="f8", chunks=(4096,), compression="gzip")
    assert p.stat().st_size < 200_000
    _refused(p, "declare .* GiB")


def test_not_a_result(tmp_path):
    p = tmp_path / "r.h5"
    p.write_bytes(b"garbage" * 100)
    _refused(p, "not an HDF5 file")
    with h5py.File(tmp_path / "x.h5", "w") as f:
        f["a"] = 1
    _refused(tmp_path / "x.h5", "not a grouser result")


def test_bit_flips_never_end_in_another_exception(good, tmp_path):
    # Flip one byte at positions spread over the file: each copy either loads (the flip hit raw
    # data) or is refused with a ResultFileError.
    raw = good.read_bytes()
    refused = 0
    for k, pos in enumerate(range(0, len(raw), max(1, len(raw) // 60))):
        p = tmp_path / f"flip{k}.h5"
        b = bytearray(raw)
        b[pos] ^= 0xFF
        p.write_bytes(bytes(b))
        try:
            load_result(p)
        except ResultFileError:
            refused += 1
    assert refused > 0   # the superblock and object headers are in the sample
