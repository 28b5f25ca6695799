"""A study's result file: one HDF5 file per study, kept safe against a kill, resumable.

Kill safety: each finished sample is first written to its own small file in a sidecar directory
``OUT.h5.parts/`` (``sample-000012.npz``, written to a temporary name and moved into place with
os.replace, so a sample file is whole or absent). The HDF5 file itself is only ever rewritten
whole, atomically (results/io.atomic_path), when the study starts, now and then while it runs,
and when it ends; after each rewrite the sample files it took in are deleted. A kill at any
moment therefore loses at most the samples in flight: the next start reads the HDF5 file, takes
in the sample files, and computes only the samples still missing. Opening a file (or a sidecar
directory) written for another study — another spec hash (study.spec.plan_study) — is refused.

HDF5 layout (format ``grouser-study-1``)::

    attrs on /: format, name, spec_hash, study (the study as YAML), grouser, nominal
    /parameters/names (nparam,) str      /parameters/base (nparam,) base-scenario values
    /parameters/unit (n, nparam)         design on the unit hypercube (the nominal's row NaN)
    /parameters/values (n, nparam)       parameter values of each sample
    /samples/status (n,) str             pending | done | failed
    /samples/error_type, error (n,) str  for failed samples ('' otherwise)
    /samples/wall_time (n,) s, started (n,) unix time s, worker (n,) host:pid, warnings (n,) str
    /scalars/<name> (n,)                 NaN unless done; attrs channel, reduce and the summary
                                         (n, mean, std, min, max over the design's done samples,
                                         nominal)
    /envelopes/time (nt,) s
    /envelopes/<channel>/samples (n, nt) NaN rows unless done
    /envelopes/<channel>/mean|std|min|max (nt,) across the design's done samples (not the
                                         nominal); attr n
"""
from __future__ import annotations

import json
import os
import uuid
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import SpecError
from ..results.io import atomic_path
from .reduce import envelope_stats, scalar_summary

FORMAT = "grouser-study-1"
STATUS = ("pending", "done", "failed")
_STRINGS = ("error_type", "error", "worker", "warnings")


@dataclass
class StudyData:
    """Everything a result file holds, as arrays with one row per sample (layout above)."""

    name: str
    spec_hash: str
    text: str
    names: list[str]
    base_values: np.ndarray
    unit: np.ndarray
    values: np.ndarray
    nominal: bool
    time: np.ndarray
    status: np.ndarray
    scalars: dict[str, np.ndarray]
    scalar_specs: dict[str, dict]
    envelopes: dict[str, np.ndarray]
    wall_time: np.ndarray
    started: np.ndarray
    strings: dict[str, list[str]] = field(default_factory=dict)

    @classmethod
    def empty(cls, plan, design) -> "StudyData":
        n, nt = len(design), plan.time.shape[0]
        study = plan.study
        return cls(name=study.name, spec_hash=plan.spec_hash, text=plan.text, names=list(plan.names),
                   base_values=plan.base_values.copy(), unit=design.unit.copy(), values=design.values.copy(),
                   nominal=design.nominal, time=plan.time.copy(), status=np.zeros(n, dtype=np.int8),
                   scalars={k: np.full(n, np.nan) for k in study.outputs.scalars},
                   scalar_specs={k: {"channel": s.channel, "reduce": s.reduce}
                                 for k, s in study.outputs.scalars.items()},
                   envelopes={c: np.full((n, nt), np.nan) for c in plan.envelopes},
                   wall_time=np.full(n, np.nan), started=np.full(n, np.nan),
                   strings={k: [""] * n for k in _STRINGS})

    def __len__(self) -> int:
        return self.status.shape[0]

    def put(self, i: int, record: dict) -> None:
        """Take in a sample record (runner.run_sample's return value)."""
        self.status[i] = STATUS.index(record["status"])
        for k, arr in self.scalars.items():
            arr[i] = record.get("scalars", {}).get(k, np.nan)
        for c, arr in self.envelopes.items():
            arr[i] = record["envelopes"][c] if c in record.get("envelopes", {}) else np.nan
        self.wall_time[i] = record.get("wall_time", np.nan)
        self.started[i] = record.get("started", np.nan)
        for k in _STRINGS:
            v = record.get(k, "")
            self.strings[k][i] = "\n".join(v) if isinstance(v, list) else str(v)

    def nominal_of(self, arr: np.ndarray):
        """Row 0 of ``arr`` if the study has a nominal sample that finished, else None."""
        return arr[0] if self.nominal and len(self) and self.status[0] == STATUS.index("done") else None

    def stat_rows(self) -> np.ndarray:
        """Mask of the samples the statistics run over: done, and not the nominal."""
        rows = self.status == STATUS.index("done")
        if self.nominal and len(self):
            rows[0] = False
        return rows


def parts_dir(path) -> Path:
    path = Path(path)
    return path.with_name(path.name + ".parts")


class StudyStore:
    """A study's result file and its sidecar of finished samples (module docstring)."""

    def __init__(self, path, data: StudyData):
        self.path = Path(path)
        self.parts = parts_dir(path)
        self.data = data

    @classmethod
    def open(cls, path, plan, design) -> "StudyStore":
        """Open or create the result file of ``plan``; raises SpecError if it holds another study."""
        path = Path(path)
        for tmp in path.parent.glob(f".{path.stem}.*.tmp{path.suffix}"):
            tmp.unlink(missing_ok=True)     # a rewrite cut short by a kill (results/io.atomic_path)
        data = StudyData.empty(plan, design)
        if path.exists():
            old = read_h5(path)
            _same_study(path, old.spec_hash, data.spec_hash, old.name)
            if not (np.array_equal(old.unit, data.unit, equal_nan=True)
                    and np.array_equal(old.values, data.values, equal_nan=True)):
                raise SpecError("output", str(path), "the design stored there differs from this "
                                "study's, though the study is the same (another scipy version?); "
                                "write to another file")
            data = old
        store = cls(path, data)
        store._take_parts()
        store.parts.mkdir(parents=True, exist_ok=True)
        (store.parts / "study.json").write_text(json.dumps({"spec_hash": data.spec_hash, "name": data.name}))
        store.consolidate()
        return store

    def missing(self, retry_failed: bool = False) -> list[int]:
        """Indices of the samples still to compute (and the failed ones, with retry_failed)."""
        todo = self.data.status == STATUS.index("pending")
        if retry_failed:
            todo |= self.data.status == STATUS.index("failed")
        return [int(i) for i in np.flatnonzero(todo)]

    def add(self, i: int, record: dict) -> None:
        """Record sample ``i``: its own file first (kill-safe), then the in-memory arrays."""
        arrays = {f"envelope:{c}": np.asarray(v, dtype=np.float64)
                  for c, v in record.get("envelopes", {}).items()}
        meta = {k: v for k, v in record.items() if k != "envelopes"}
        arrays["meta"] = np.array(json.dumps(meta))
        final = self.parts / f"sample-{i:06d}.npz"
        tmp = self.parts / f".{final.stem}.{uuid.uuid4().hex[:8]}.tmp"
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, final)
        self.data.put(i, record)

    def consolidate(self, done: bool = False) -> None:
        """Rewrite the HDF5 file with every sample known, then drop the sample files it holds;
        ``done`` removes the sidecar directory too."""
        taken = sorted(self.parts.glob("sample-*.npz")) if self.parts.is_dir() else []
        write_h5(self.path, self.data)
        for p in taken:
            p.unlink(missing_ok=True)
        if done and self.parts.is_dir():
            for p in self.parts.iterdir():
                p.unlink(missing_ok=True)
            self.parts.rmdir()

    def _take_parts(self) -> None:
        if not self.parts.is_dir():
            return
        for p in self.parts.glob(".*.tmp"):
            p.unlink(missing_ok=True)   # a write cut short by a kill
        info = self.parts / "study.json"
        if info.exists():
            old = json.loads(info.read_text())
            _same_study(self.parts, old.get("spec_hash", ""), self.data.spec_hash, old.get("name", "?"))
        for p in sorted(self.parts.glob("sample-*.npz")):
            i, record = read_part(p)
            if i < len(self.data):
                self.data.put(i, record)


def _same_study(where, old_hash: str, new_hash: str, old_name: str) -> None:
    if old_hash != new_hash:
        raise SpecError("output", str(where), f"holds results of another study ({old_name!r}, spec "
                        f"hash {old_hash[:12]}; this study's is {new_hash[:12]}): the study, its base "
                        "scenario or a --set changed since it was written; write to another file or "
                        "delete it")


def read_part(path: Path) -> tuple[int, dict]:
    """(sample index, record) from a sidecar sample file."""
    with np.load(path, allow_pickle=False) as z:
        record = json.loads(str(z["meta"]))
        record["envelopes"] = {k.split(":", 1)[1]: z[k] for k in z.files if k.startswith("envelope:")}
    return int(path.stem.split("-")[1]), record


def write_h5(path, data: StudyData) -> Path:
    """Write ``data`` to ``path`` atomically (layout in the module docstring)."""
    import h5py

    from .._version import __version__

    text = h5py.string_dtype()
    rows = data.stat_rows()
    with atomic_path(path) as tmp, h5py.File(tmp, "w") as f:
        f.attrs.update(format=FORMAT, name=data.name, spec_hash=data.spec_hash, study=data.text,
                       grouser=__version__, nominal=bool(data.nominal))
        g = f.create_group("parameters")
        g["names"] = np.array(data.names, dtype=text)
        g["base"], g["unit"], g["values"] = data.base_values, data.unit, data.values
        s = f.create_group("samples")
        s["status"] = np.array([STATUS[c] for c in data.status], dtype=text)
        for k in _STRINGS:
            s[k] = np.array(data.strings[k], dtype=text)
        s["wall_time"], s["started"] = data.wall_time, data.started
        sc = f.create_group("scalars", track_order=True)
        for name, arr in data.scalars.items():
            ds = sc.create_dataset(name, data=arr)
            nominal = data.nominal_of(arr)
            ds.attrs.update(**data.scalar_specs[name], **scalar_summary(arr[rows]),
                            nominal=np.nan if nominal is None else float(nominal))
        e = f.create_group("envelopes", track_order=True)
        e["time"] = data.time
        for ch, arr in data.envelopes.items():
            g = e.create_group(ch)
            g["samples"] = arr
            stats = envelope_stats(arr[rows])
            g.attrs["n"] = stats.pop("n")
            for k, v in stats.items():
                g[k] = v
    return Path(path)


def read_h5(path) -> StudyData:
    """A result file as StudyData (without its sidecar; see read_study)."""
    import h5py

    path = Path(path)
    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise SpecError("output", str(path), f"not a readable HDF5 file: {exc}") from None
    with f:
        if f.attrs.get("format") != FORMAT:
            raise SpecError("output", str(path), f"not a grouser study file (format {FORMAT})")
        p, s, e = f["parameters"], f["samples"], f["envelopes"]
        names = list(p["names"].asstr()[()])
        status = np.array([STATUS.index(x) for x in s["status"].asstr()[()]], dtype=np.int8)
        return StudyData(
            name=str(f.attrs["name"]), spec_hash=str(f.attrs["spec_hash"]), text=str(f.attrs["study"]),
            names=names, base_values=p["base"][()], unit=p["unit"][()], values=p["values"][()],
            nominal=bool(f.attrs["nominal"]), time=e["time"][()], status=status,
            scalars={k: f["scalars"][k][()] for k in f["scalars"]},
            scalar_specs={k: {"channel": str(f["scalars"][k].attrs["channel"]),
                              "reduce": str(f["scalars"][k].attrs["reduce"])} for k in f["scalars"]},
            envelopes={k: e[k]["samples"][()] for k in e if k != "time"},
            wall_time=s["wall_time"][()], started=s["started"][()],
            strings={k: list(s[k].asstr()[()]) for k in _STRINGS})


def read_study(path) -> StudyData:
    """A result file with the samples of its sidecar taken in (readable while a study runs)."""
    data = read_h5(path)
    parts = parts_dir(path)
    if parts.is_dir():
        for p in sorted(parts.glob("sample-*.npz")):
            try:
                i, record = read_part(p)
            except (OSError, ValueError, KeyError):
                continue        # deleted by a consolidation as we read
            if i < len(data):
                data.put(i, record)
    return data
