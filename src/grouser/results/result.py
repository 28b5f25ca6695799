"""Result: what a run recorded, as named channels and body poses sampled at the output step.

    result.time                 (nt,) s
    result["chassis.vel.x"]     (nt,) in the channel's SI unit (result.units[name])
    result.poses["chassis"]     (nt, 7) world frame [x, y, z, qw, qx, qy, qz] (ISO 8855)
    result.to_pandas()          DataFrame indexed by time, one column per channel
    result.to_xarray()          xarray Dataset on a ``time`` coordinate, units in attrs
    result.to_parquet("c.parquet")   channels as a Parquet table (Result.from_parquet reads it)
    result.save("out/r.h5")     HDF5 (or .csv); grouser.load_result reads HDF5 back exactly

A Result holds plain NumPy arrays and JSON-able dicts, so it needs no engine to be built: the
recorder in sim/ makes one, results/io.py reads one back, results/synthetic.py fakes one for tests.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .channels import suggest, unit_of


class Result:
    """Recorded channels and poses of one run.

    Parameters
    ----------
    time : (nt,) sample times, s.
    data : channel name -> (nt,) values in SI units; the order given is the order kept.
    units : channel name -> unit string ('m', 'm/s', 'N m', '1'); missing ones are guessed from
        the name (channels.unit_of).
    poses : body name -> (nt, 7) [x, y, z, qw, qx, qy, qz], world frame.
    bodies : body name -> geometry for drawing: ``{"kind": "hull", "box": [xmin, xmax, ymin, ymax,
        zmin, zmax]}`` (body frame) or ``{"kind": "wheel", "radius": r, "width": w, "side": s}``.
    scenario : the resolved spec as JSON-able data.
    meta : grouser version, track_model, step, output_step, vehicle, created.
    stats : wall_time, sim_time, steps, rtf (= wall_time / sim_time), us_per_step.
    warnings : messages the run produced.
    ground : optional ``{"x": (n,), "z": (n,)}``, ground height along the hull's path.
    soil : optional sinkage map of a run on soft soil, the soil grid's memory at the end:
        ``{"x": (nx,), "y": (ny,), "z_u": (nx, ny), "z_s": (nx, ny)}``, cell centres (m, world)
        and each cell's deepest sinkage z_u and rut depth z_s (m below the undisturbed surface;
        Madsen et al. 2010, section 5.2.1). With a soil window moving with the vehicle, the map
        covers the whole path: the run keeps the cells the window leaves (build/soil.py
        SinkageHarvest); cells never under the window are 0 (virgin soil).
    """

    def __init__(self, time, data, units=None, poses=None, bodies=None, scenario=None, meta=None,
                 stats=None, warnings=None, ground=None, soil=None):
        self.time = np.asarray(time, dtype=np.float64)
        if self.time.ndim != 1:
            raise ValueError(f"time must be one-dimensional, got shape {self.time.shape}")
        nt = self.time.shape[0]
        self.data = {str(k): _column(k, v, (nt,)) for k, v in data.items()}
        units = dict(units or {})
        self.units = {k: str(units.get(k, unit_of(k))) for k in self.data}
        self.poses = {str(k): _column(k, v, (nt, 7)) for k, v in (poses or {}).items()}
        self.bodies = {str(k): dict(v) for k, v in (bodies or {}).items()}
        self.scenario = dict(scenario or {})
        self.meta = dict(meta or {})
        self.stats = dict(stats or {})
        self.warnings = [str(w) for w in (warnings or [])]
        self.ground = None
        if ground is not None:
            gx = np.asarray(ground["x"], dtype=np.float64)
            self.ground = {"x": gx, "z": _column("ground.z", ground["z"], gx.shape)}
        self.soil = None
        if soil is not None:
            sx, sy = np.asarray(soil["x"], dtype=np.float64), np.asarray(soil["y"], dtype=np.float64)
            self.soil = {"x": sx, "y": sy, **{k: _column(f"soil.{k}", soil[k], sx.shape + sy.shape)
                                              for k in ("z_u", "z_s")}}

    # -- access ------------------------------------------------------------------------------
    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[name]
        except KeyError:
            raise KeyError(f"no channel {name!r}; {suggest(name, self.data)}") from None

    def __contains__(self, name: object) -> bool:
        return name in self.data

    def __len__(self) -> int:
        return self.time.shape[0]

    @property
    def channels(self) -> list[str]:
        """Channel names in the order they were recorded."""
        return list(self.data)

    @property
    def duration(self) -> float:
        """Simulated time covered by the samples, s."""
        return float(self.time[-1] - self.time[0]) if len(self) else 0.0

    def to_pandas(self):
        """A pandas DataFrame indexed by ``time`` (s), one column per channel."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("Result.to_pandas needs pandas: pip install pandas") from None
        index = pd.Index(self.time, name="time")
        return pd.DataFrame(self.data, index=index, columns=self.channels)

    def to_xarray(self):
        """An xarray Dataset on the coordinate ``time`` (s): one variable per channel, its unit in
        the variable's ``attrs["units"]`` (CF convention); meta and stats as the Dataset's attrs
        (JSON text, so the Dataset writes to netCDF as is)."""
        import json

        import xarray as xr

        time = xr.DataArray(self.time, dims="time", attrs={"units": "s", "long_name": "time"})
        data = {n: xr.DataArray(v, dims="time", coords={"time": time}, attrs={"units": self.units[n]})
                for n, v in self.data.items()}
        attrs = {"meta": json.dumps(self.meta, default=str), "stats": json.dumps(self.stats, default=str)}
        return xr.Dataset(data, coords={"time": time}, attrs=attrs)

    def to_parquet(self, path) -> Path:
        """Write the channels to ``path`` as a Parquet table: a ``time`` column (s), then one
        float64 column per channel in recording order, each field's unit in its metadata
        (``unit``), meta and stats as JSON in the schema's metadata. Atomic like ``save``."""
        import json

        import pyarrow as pa
        import pyarrow.parquet as pq

        from .io import atomic_path

        fields = [pa.field("time", pa.float64(), metadata={"unit": "s"})]
        fields += [pa.field(n, pa.float64(), metadata={"unit": self.units[n]}) for n in self.channels]
        meta = {"grouser": json.dumps({"meta": self.meta, "stats": self.stats}, default=str)}
        table = pa.Table.from_arrays([pa.array(self.time)] + [pa.array(self.data[n]) for n in self.channels],
                                     schema=pa.schema(fields, metadata=meta))
        with atomic_path(path) as tmp:
            pq.write_table(table, tmp)
        return Path(path)

    @classmethod
    def from_parquet(cls, path) -> "Result":
        """Read channels written by ``to_parquet`` (time, channels, units, meta, stats; poses,
        bodies and the soil map are not in the table)."""
        import json

        import pyarrow.parquet as pq

        table = pq.read_table(path)
        units = {f.name: (f.metadata or {}).get(b"unit", b"").decode() for f in table.schema}
        extra = json.loads((table.schema.metadata or {}).get(b"grouser", b"{}"))
        data = {n: table.column(n).to_numpy() for n in table.column_names if n != "time"}
        return cls(table.column("time").to_numpy(), data, {n: units[n] for n in data},
                   meta=extra.get("meta"), stats=extra.get("stats"))

    def channel_stats(self) -> dict[str, dict]:
        """Per channel: unit, min, max, mean and rms over the finite samples (None if none)."""
        out = {}
        for name, v in self.data.items():
            finite = v[np.isfinite(v)]
            if finite.size:
                vals = (finite.min(), finite.max(), finite.mean(), math.sqrt(np.mean(finite ** 2)))
                out[name] = dict(zip(("min", "max", "mean", "rms"), map(float, vals)))
            else:
                out[name] = dict.fromkeys(("min", "max", "mean", "rms"))
            out[name] = {"unit": self.units[name], **out[name]}
        return out

    # -- output ------------------------------------------------------------------------------
    def save(self, path) -> Path:
        """Write to ``path``: ``.h5``/``.hdf5`` as HDF5 (read back with grouser.load_result),
        ``.csv`` as channels with time first. Atomic: a failed write leaves no partial file."""
        from . import io

        return io.save(self, path)

    def __repr__(self) -> str:
        name = self.meta.get("vehicle", "")
        model = self.meta.get("track_model", "")
        what = " ".join(s for s in (str(name), str(model)) if s)
        rtf = self.stats.get("rtf")
        rtf_text = f", rtf {rtf:.3g}" if isinstance(rtf, (int, float)) else ""
        warn = f", {len(self.warnings)} warnings" if self.warnings else ""
        return (f"<Result{' ' + what if what else ''}: {len(self)} samples over {self.duration:.6g} s, "
                f"{len(self.data)} channels, {len(self.poses)} bodies{rtf_text}{warn}>")


def _column(name, values, shape) -> np.ndarray:
    arr = np.asarray(values, dtype=np.float64)
    if arr.shape != tuple(shape):
        raise ValueError(f"{name}: expected shape {tuple(shape)}, got {arr.shape}")
    return arr


def load_result(path) -> Result:
    """Read a Result written by Result.save / write_run_dir; ``path`` may be a run directory.
    The file is checked before its data are read (results/io.py read_result); a damaged one
    raises ResultFileError naming the file and the object."""
    from .io import read_result

    return read_result(path, Result)
