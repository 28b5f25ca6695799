"""StudyResult: a study's samples, their parameters and reduced outputs, and the statistics across
them, as plain NumPy arrays (pandas only for ``to_pandas``).

    res = grouser.study.load_study_result("out/study.h5")
    res.parameters["vehicle.hull.mass"]     (n,) value of each sample
    res.scalars["final_speed"]              (n,) NaN where a sample did not finish
    res.envelope("chassis.vel.x")           time, mean, std, min, max, nominal, samples
    res.failed                              {index: "SpecError: ..."}
    res.summary()                           per scalar: n, mean, std, min, max, nominal

Statistics run over the design's finished samples; the nominal (``include_nominal``), sample 0,
is reported beside them and not counted in them.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .reduce import envelope_stats, scalar_summary
from .store import STATUS, StudyData


@dataclass(frozen=True)
class Envelope:
    """One channel across a study's samples, at each output time.

    time : (nt,) s. mean, std (ddof 1), min, max : (nt,) across the design's finished samples
    (n of them). nominal : (nt,) the nominal sample, or None. samples : (nsample, nt), NaN rows
    for samples that did not finish.
    """

    channel: str
    time: np.ndarray
    mean: np.ndarray
    std: np.ndarray
    min: np.ndarray
    max: np.ndarray
    n: int
    nominal: np.ndarray | None
    samples: np.ndarray


class StudyResult:
    """A study's samples and reduced outputs (module docstring). ``ran`` lists the samples the
    call that returned this result computed, ``elapsed`` its wall time (s)."""

    def __init__(self, data: StudyData, path=None, ran=(), elapsed: float = float("nan")):
        self.data = data
        self.path = Path(path) if path is not None else None
        self.ran = list(ran)
        self.elapsed = elapsed

    @property
    def name(self) -> str:
        return self.data.name

    def __len__(self) -> int:
        return len(self.data)

    @property
    def parameter_names(self) -> list[str]:
        return list(self.data.names)

    @property
    def parameters(self) -> dict[str, np.ndarray]:
        """Parameter path -> (n,) value of each sample (the nominal's: the base value)."""
        return {p: self.data.values[:, j] for j, p in enumerate(self.data.names)}

    @property
    def unit(self) -> np.ndarray:
        """(n, nparam) the design on the unit hypercube (the nominal's row NaN)."""
        return self.data.unit

    @property
    def status(self) -> list[str]:
        """'pending', 'done' or 'failed' for each sample."""
        return [STATUS[c] for c in self.data.status]

    @property
    def done(self) -> np.ndarray:
        """(n,) bool: the samples that finished."""
        return self.data.status == STATUS.index("done")

    @property
    def failed(self) -> dict[int, str]:
        """Index -> 'ErrorType: message' of each failed sample."""
        s = self.data.strings
        return {int(i): f"{s['error_type'][i]}: {s['error'][i]}"
                for i in np.flatnonzero(self.data.status == STATUS.index("failed"))}

    @property
    def scalars(self) -> dict[str, np.ndarray]:
        """Scalar name -> (n,) value of each sample, NaN where it did not finish."""
        return dict(self.data.scalars)

    @property
    def wall_time(self) -> np.ndarray:
        """(n,) wall time of each sample, s (NaN if not run)."""
        return self.data.wall_time

    @property
    def worker(self) -> list[str]:
        """host:pid of the process that ran each sample ('' if not run)."""
        return list(self.data.strings["worker"])

    @property
    def channels(self) -> list[str]:
        """The channels with an envelope."""
        return list(self.data.envelopes)

    def envelope(self, channel: str) -> Envelope:
        """Mean, std, min and max of ``channel`` across the samples at each output time."""
        if channel not in self.data.envelopes:
            raise KeyError(f"no envelope of {channel!r}; the study keeps {', '.join(self.data.envelopes) or 'none'}")
        samples = self.data.envelopes[channel]
        stats = envelope_stats(samples[self.data.stat_rows()])
        nominal = self.data.nominal_of(samples)
        return Envelope(channel=channel, time=self.data.time, nominal=nominal, samples=samples, **stats)

    def summary(self) -> dict[str, dict]:
        """Per scalar: n, mean, std (ddof 1), min, max over the design's finished samples, and
        the nominal's value (NaN without one)."""
        rows = self.data.stat_rows()
        out = {}
        for name, v in self.data.scalars.items():
            nominal = self.data.nominal_of(v)
            out[name] = {**scalar_summary(v[rows]), "nominal": float("nan") if nominal is None else float(nominal)}
        return out

    def to_pandas(self):
        """A DataFrame, one row per sample: parameters, scalars, status, error, wall_time, worker."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("StudyResult.to_pandas needs pandas: pip install pandas") from None
        cols = {**self.parameters, **self.scalars, "status": self.status,
                "error": [s if s else None for s in self.data.strings["error"]],
                "wall_time": self.wall_time, "worker": self.worker}
        return pd.DataFrame(cols, index=pd.RangeIndex(len(self), name="sample"))

    def to_parquet(self, path) -> Path:
        """Write the table of ``to_pandas`` (one row per sample: parameters, scalars, status,
        error, wall_time, worker, and the row's ``sample`` index first) as Parquet. Atomic."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        from ..results.io import atomic_path

        cols = {"sample": np.arange(len(self), dtype=np.int64), **self.parameters, **self.scalars,
                "status": self.status, "error": [s if s else None for s in self.data.strings["error"]],
                "wall_time": self.wall_time, "worker": self.worker}
        table = pa.table({k: pa.array(v) for k, v in cols.items()},
                         metadata={"study": self.name})
        with atomic_path(path) as tmp:
            pq.write_table(table, tmp)
        return Path(path)

    def __repr__(self) -> str:
        n_done, n_failed = int(self.done.sum()), len(self.failed)
        return (f"<StudyResult {self.name}: {len(self)} samples, {n_done} done, {n_failed} failed, "
                f"{len(self.data.names)} parameters, {len(self.data.scalars)} scalars, "
                f"{len(self.data.envelopes)} envelopes>")


def load_study_result(path) -> StudyResult:
    """Read a study's result file (with the samples a running or killed study has written
    beside it in OUT.h5.parts/)."""
    from .store import read_study

    return StudyResult(read_study(path), path=path)
