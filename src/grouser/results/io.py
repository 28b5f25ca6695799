"""Reading and writing Results: HDF5 (exact round trip), channels CSV, run summary JSON, run dirs.

HDF5 layout (format ``grouser-result-1``)::

    /time                (nt,) s
    /channels/<name>     (nt,) one dataset per channel, attr ``unit``; creation order kept
    /poses/<body>        (nt, 7) [x, y, z, qw, qx, qy, qz], world frame
    /ground/x, /ground/z (n,) ground height along the hull's path (optional)
    /soil/x, /soil/y     (nx,), (ny,) soil cell centres; /soil/z_u, /soil/z_s (nx, ny) the
                         sinkage map: deepest sinkage and rut depth, m (optional, soft soil)
    attrs on /: format, and JSON text of scenario, meta, stats, bodies, warnings

A run directory (``grouser run -o DIR``) holds result.h5, channels.csv and summary.json. Every
file is written to a hidden temporary file beside it and moved into place with os.replace, so a
reader never sees half a file and a crash leaves the previous version intact.
"""
from __future__ import annotations

import json
import math
import os
import uuid
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from ..errors import ResultFileError, SpecError
from .channels import label

FORMAT = "grouser-result-1"
_JSON_ATTRS = ("scenario", "meta", "stats", "bodies", "warnings")
# Small runs stay uncompressed (chunking costs more than it saves below a few thousand samples).
_COMPRESS_FROM = 4096


@contextmanager
def atomic_path(path):
    """Yield a temporary path beside ``path`` to write to; on success it replaces ``path``.

    The temporary name keeps the suffix, so writers that pick a format from it (Pillow) work.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.{uuid.uuid4().hex[:8]}.tmp{path.suffix}")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def save(result, path) -> Path:
    """Write ``result`` as HDF5 (``.h5``, ``.hdf5``) or CSV (``.csv``), chosen by the suffix."""
    path = Path(path)
    writers = {".h5": save_hdf5, ".hdf5": save_hdf5, ".csv": save_csv}
    try:
        writer = writers[path.suffix.lower()]
    except KeyError:
        raise SpecError("path", str(path), "allowed suffixes: .h5, .hdf5, .csv") from None
    writer(result, path)
    return path


def _json(obj) -> str:
    def default(o):
        if isinstance(o, np.generic):
            return o.item()
        if isinstance(o, np.ndarray):
            return o.tolist()
        if isinstance(o, Path):
            return str(o)
        raise TypeError(f"{type(o).__name__} is not JSON-able")

    return json.dumps(obj, default=default)


def save_hdf5(result, path) -> Path:
    import h5py

    n = len(result)
    opts = {"compression": "gzip", "compression_opts": 4, "shuffle": True} if n >= _COMPRESS_FROM else {}
    with atomic_path(path) as tmp:
        with h5py.File(tmp, "w") as f:
            f.attrs["format"] = FORMAT
            for key in _JSON_ATTRS:
                f.attrs[key] = _json(getattr(result, key))
            f.create_dataset("time", data=result.time, **opts)
            chans = f.create_group("channels", track_order=True)
            for name, values in result.data.items():
                ds = chans.create_dataset(name, data=values, **opts)
                ds.attrs["unit"] = result.units[name]
            poses = f.create_group("poses", track_order=True)
            for name, values in result.poses.items():
                poses.create_dataset(name, data=values, **opts)
            if result.ground is not None:
                g = f.create_group("ground")
                g.create_dataset("x", data=result.ground["x"])
                g.create_dataset("z", data=result.ground["z"])
            if result.soil is not None:
                g = f.create_group("soil")
                for key in ("x", "y"):
                    g.create_dataset(key, data=result.soil[key])
                for key in ("z_u", "z_s"):
                    g.create_dataset(key, data=result.soil[key], compression="gzip", shuffle=True)
    return Path(path)


#: Most bytes load_result reads from one file (all datasets' declared sizes together): a file of
#: a few kB can declare a chunked dataset of 1e11 values.
MAX_RESULT_BYTES = 2 * 2 ** 30
#: Longest JSON attribute read (scenario, meta, ...), characters.
_MAX_ATTR_CHARS = 64 * 2 ** 20
_JSON_TYPES = {"scenario": dict, "meta": dict, "stats": dict, "bodies": dict, "warnings": list}


def read_result(path, make):
    """Read a result file written by Result.save / write_run_dir into ``make(time, data, units,
    poses, ...)`` (results.result.load_result passes Result); ``path`` may be a run directory.

    The file is checked before its data are read: the grouser format, every object a dataset or
    group stored in the file itself (external and soft links are refused, never followed), the
    shapes (channels (nt,), poses (nt, 7), the soil map (nx, ny)), numeric dtypes, a unit on every
    channel, JSON metadata of the right types, finite non-decreasing time, and the declared size
    of all datasets within MAX_RESULT_BYTES. Anything else raises ResultFileError naming the file
    and the object; a damaged file never ends in another exception."""
    import h5py

    path = Path(path)
    if path.is_dir():
        path = path / "result.h5"
    if not path.is_file():
        raise ResultFileError("result", str(path), "no such file; give a result.h5 or a run directory")
    try:
        f = h5py.File(path, "r")
    except Exception as exc:  # h5py raises OSError, but a damaged superblock can give others
        raise ResultFileError("result", str(path), f"not an HDF5 file ({exc})") from None
    try:
        with f:
            return _read_checked(f, str(path), h5py, make)
    except ResultFileError:
        raise
    except Exception as exc:  # a damaged object header, chunk or attribute deep inside h5py
        raise ResultFileError("result", str(path), f"damaged file ({type(exc).__name__}: {exc})") from None


def _check_declared(datasets, file: str) -> None:
    declared = sum(float(ds.size) * ds.dtype.itemsize for ds in datasets)
    if declared > MAX_RESULT_BYTES:
        raise ResultFileError("result", file, f"its datasets declare {declared / 2 ** 30:.3g} GiB (up to "
                                              f"{datasets[-1].name}), over the {MAX_RESULT_BYTES / 2 ** 30:.3g} "
                                              f"GiB load_result reads")


def _read_checked(f, file: str, h5py, make):
    def bad(obj: str, why: str):
        raise ResultFileError(f"{file}:{obj}", None, why)

    fmt = f.attrs.get("format")
    if isinstance(fmt, bytes):
        fmt = fmt.decode("utf-8", "replace")
    if fmt != FORMAT:
        raise ResultFileError("result", file, f"not a grouser result (format {fmt!r}, expected {FORMAT!r})")
    extra = {}
    for key in _JSON_ATTRS:
        if key not in f.attrs:
            bad(f"/@{key}", "missing attribute (every grouser result has it)")
        text = f.attrs[key]
        if isinstance(text, bytes):
            text = text.decode("utf-8", "replace")
        if not isinstance(text, str) or len(text) > _MAX_ATTR_CHARS:
            bad(f"/@{key}", f"a JSON text of at most {_MAX_ATTR_CHARS} characters")
        try:
            value = json.loads(text)
        except (ValueError, RecursionError) as exc:
            bad(f"/@{key}", f"malformed JSON ({exc})")
        if not isinstance(value, _JSON_TYPES[key]):
            bad(f"/@{key}", f"a JSON {_JSON_TYPES[key].__name__}, got {type(value).__name__}")
        extra[key] = value

    datasets = []

    def member(group, name: str, kind: str, required=True):
        # Look at the link before the object: an external link would open another file (a
        # system file, or one that is not there) and a soft link may loop.
        where = f"{group.name.rstrip('/')}/{name}"
        link = group.get(name, getlink=True)
        if link is None:
            if required:
                bad(where, f"missing {kind}")
            return None
        if not isinstance(link, h5py.HardLink):
            bad(where, f"a {type(link).__name__}; a grouser result holds its data itself (links are not followed)")
        obj = group[name]
        want = h5py.Dataset if kind == "dataset" else h5py.Group
        if not isinstance(obj, want):
            bad(where, f"expected a {kind}, got {type(obj).__name__}")
        if kind == "dataset":
            if obj.dtype.kind not in "fiu":
                bad(where, f"numeric data expected, got dtype {obj.dtype}")
            datasets.append(obj)
            _check_declared(datasets, file)
        return obj

    def shaped(ds, shape):
        if ds.shape != shape:
            bad(ds.name, f"shape {ds.shape}, expected {shape}")
        return ds

    time_ds = member(f, "time", "dataset")
    if time_ds.ndim != 1:
        bad("/time", f"shape {time_ds.shape}, expected (samples,)")
    nt = time_ds.shape[0]
    chans = member(f, "channels", "group")
    poses_g = member(f, "poses", "group")
    chan_ds = {name: shaped(member(chans, name, "dataset"), (nt,)) for name in chans.keys()}
    units = {}
    for name, ds in chan_ds.items():
        unit = ds.attrs.get("unit")
        if isinstance(unit, bytes):
            unit = unit.decode("utf-8", "replace")
        if not isinstance(unit, str):
            bad(ds.name, "missing its unit attribute")
        units[name] = unit
    pose_ds = {name: shaped(member(poses_g, name, "dataset"), (nt, 7)) for name in poses_g.keys()}
    ground = soil = None
    if member(f, "ground", "group", required=False) is not None:
        gx, gz = member(f["ground"], "x", "dataset"), member(f["ground"], "z", "dataset")
        if gx.ndim != 1 or gz.shape != gx.shape:
            bad("/ground", f"x and z of one shape (n,), got {gx.shape} and {gz.shape}")
        ground = {"x": gx, "z": gz}
    if member(f, "soil", "group", required=False) is not None:
        sx, sy = (member(f["soil"], k, "dataset") for k in ("x", "y"))
        if sx.ndim != 1 or sy.ndim != 1:
            bad("/soil", f"x and y of shape (n,), got {sx.shape} and {sy.shape}")
        soil = {"x": sx, "y": sy}
        for k in ("z_u", "z_s"):
            soil[k] = shaped(member(f["soil"], k, "dataset"), (sx.shape[0], sy.shape[0]))
    time = np.asarray(time_ds[()], dtype=np.float64)
    if not np.isfinite(time).all() or (np.diff(time) < 0).any():
        bad("/time", "finite, non-decreasing sample times")
    data = {name: ds[()] for name, ds in chan_ds.items()}
    poses = {name: ds[()] for name, ds in pose_ds.items()}
    ground = {k: v[()] for k, v in ground.items()} if ground else None
    soil = {k: v[()] for k, v in soil.items()} if soil else None
    try:
        return make(time, data, units, poses, ground=ground, soil=soil, **extra)
    except (ValueError, TypeError) as exc:
        raise ResultFileError("result", file, f"inconsistent contents ({exc})") from None


def save_csv(result, path) -> Path:
    """Channels as CSV: ``time [s]`` first, then one ``name [unit]`` column per channel. Values
    are written with Python's shortest round-trip repr, so they read back to the same floats."""
    header = ",".join([label("time", "s")] + [label(n, result.units[n]) for n in result.channels])
    table = np.column_stack([result.time] + [result.data[n] for n in result.channels])
    with atomic_path(path) as tmp:
        with open(tmp, "w", newline="") as fh:
            fh.write(header + "\n")
            for row in table.tolist():
                fh.write(",".join(map(repr, row)) + "\n")
    return Path(path)


def summary(result) -> dict:
    """What summary.json holds: stats, warnings, meta and per-channel min/max/mean/rms."""
    return {
        "format": "grouser-summary-1",
        "samples": len(result),
        "duration": result.duration,
        "stats": result.stats,
        "warnings": result.warnings,
        "meta": result.meta,
        "channels": result.channel_stats(),
    }


def save_summary(result, path) -> Path:
    with atomic_path(path) as tmp:
        # Standard JSON has no NaN/inf: a diverged run's stats say null instead.
        tmp.write_text(json.dumps(_finite(json.loads(_json(summary(result)))), indent=2,
                                  allow_nan=False) + "\n")
    return Path(path)


def _finite(obj):
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_finite(v) for v in obj]
    return obj


def write_run_dir(result, directory) -> dict[str, Path]:
    """Write DIR/result.h5, DIR/channels.csv and DIR/summary.json; returns their paths by kind."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    return {
        "result": save_hdf5(result, d / "result.h5"),
        "channels": save_csv(result, d / "channels.csv"),
        "summary": save_summary(result, d / "summary.json"),
    }
