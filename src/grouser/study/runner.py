"""Running a study: one task per missing sample on dask.distributed — a LocalCluster (one
single-threaded worker process per core) by default, or an existing scheduler — or one after
another in this process (``scheduler="serial"``, for tests and debugging).

A task (``run_sample``, a top-level function so it pickles) loads the base scenario with the study
overrides and the sample's parameter values, runs ``grouser.simulate`` and returns only what the
study keeps: the scalars, the envelope channels on the base output times and the wall time —
never the whole Result. Any exception in a sample (a SpecError for a value the schema refuses, a
SimulationError for a run that diverged, anything else) is caught in the task and returned as an
error record, so one bad sample never stops a study. Results are taken as they complete
(``distributed.as_completed``) and each is written at once (store.py), so a kill loses at most the
samples in flight; running the study again computes only those still missing.
"""
from __future__ import annotations

import contextlib
import logging
import os
import signal
import socket
import threading
import time
import traceback
import uuid
import warnings
from dataclasses import dataclass

import numpy as np

from ..errors import GrouserError, SpecError
from .design import make_design
from .reduce import reduce_scalar
from .result import StudyResult
from .plan import load_study
from .spec import Scalar, Study
from .store import STATUS, StudyStore

# Seconds between rewrites of the HDF5 file while a study runs (the sample files keep it safe
# in between; this keeps the file itself current for readers and the sidecar small).
CONSOLIDATE_EVERY = 30.0
# Seconds to wait for an existing scheduler to answer.
CONNECT_TIMEOUT = 10.0


@dataclass(frozen=True)
class SampleContext:
    """What every task of a study needs (plain data, pickled to the workers)."""

    base: dict
    overrides: dict
    scalars: dict[str, Scalar]
    envelopes: tuple[str, ...]
    time: np.ndarray


def run_sample(ctx: SampleContext, overrides: dict) -> dict:
    """Run one sample; return its record: status ('done' or 'failed'), scalars {name: value},
    envelopes {channel: (nt,) on ctx.time}, wall_time (s), started (unix time, s), worker
    (host:pid), warnings, and for a failure error_type and error (message; a traceback for
    errors that are not grouser's own)."""
    import grouser

    started, t0 = time.time(), time.perf_counter()
    record: dict = {"started": started, "worker": f"{socket.gethostname()}:{os.getpid()}"}
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            scenario = grouser.load_scenario(ctx.base, overrides={**ctx.overrides, **overrides})
            result = grouser.simulate(scenario)
        record.update(status="done", warnings=[str(w.message) for w in caught],
                      scalars={k: reduce_scalar(result.time, result[s.channel], s) for k, s in ctx.scalars.items()},
                      envelopes={c: _on_grid(result.time, result[c], ctx.time) for c in ctx.envelopes})
    except Exception as exc:
        message = str(exc) if isinstance(exc, GrouserError) else traceback.format_exc(limit=8)
        record.update(status="failed", error_type=type(exc).__name__, error=message)
    record["wall_time"] = time.perf_counter() - t0
    return record


def _on_grid(t: np.ndarray, v: np.ndarray, grid: np.ndarray) -> np.ndarray:
    # The run's own output times are the grid unless a parameter changed duration or step.
    if t.shape == grid.shape and np.allclose(t, grid, rtol=0, atol=1e-9):
        return np.asarray(v, dtype=np.float64)
    return np.interp(grid, t, v, left=np.nan, right=np.nan)


def run_study(study, out_path, scheduler: str | None = None, workers: int | None = None,
              progress=True, *, max_new_samples: int | None = None, retry_failed: bool = False) -> StudyResult:
    """Run the samples of ``study`` (a Study, a YAML path or a library name) missing from
    ``out_path`` (HDF5) and return the whole study's StudyResult.

    scheduler : None for a new LocalCluster of ``workers`` processes (default os.cpu_count()),
        one thread each; ``"serial"`` to run in this process; or the address of a running
        scheduler (``tcp://HOST:PORT``), whose workers must import the same grouser. The local
        cluster spawns its workers, so a script that uses it needs ``if __name__ == "__main__":``.
    progress : True for a rich progress bar, False for none, or ``progress(done, total, failed)``.
    max_new_samples : compute at most this many of the missing samples, then stop (the rest on a
        later call).
    retry_failed : compute the samples recorded as failed again.

    Raises SpecError for a bad study, a result file of another study, or a scheduler that does
    not answer. KeyboardInterrupt stops the study with every finished sample saved.
    """
    if workers is not None and scheduler not in (None, "serial"):
        raise SpecError("--workers", workers, "sizes the local cluster; an existing scheduler has "
                        "its own workers")
    if not isinstance(study, Study):
        study = load_study(study)
    plan = study.plan()
    design = make_design(plan)
    store = StudyStore.open(out_path, plan, design)
    todo = store.missing(retry_failed)[:max_new_samples]
    ctx = SampleContext(base=plan.base, overrides=dict(study.overrides), scalars=dict(study.outputs.scalars),
                        envelopes=plan.envelopes, time=plan.time)
    jobs = [(i, design.overrides[i]) for i in todo]
    failed = len(set(np.flatnonzero(store.data.status == STATUS.index("failed"))) - set(todo))
    ran: list[int] = []
    t0 = time.perf_counter()
    last = time.monotonic()
    try:
        with _connect(scheduler if jobs else "serial", workers) as client, \
                _Bar(progress, study.name, len(design), len(design) - len(todo), failed) as bar, \
                contextlib.closing(_results(client, ctx, jobs)) as results:
            for i, record in results:
                store.add(i, record)
                ran.append(i)
                bar.advance(record["status"] == "failed")
                if time.monotonic() - last > CONSOLIDATE_EVERY:
                    store.consolidate()
                    last = time.monotonic()
    finally:
        store.consolidate(done=not store.missing())
    return StudyResult(store.data, path=out_path, ran=ran, elapsed=time.perf_counter() - t0)


@contextlib.contextmanager
def _connect(scheduler, workers):
    """A dask Client (closing the LocalCluster it made, if any), or None for ``"serial"``."""
    if scheduler == "serial":
        yield None
        return
    from distributed import Client, LocalCluster

    cluster = None
    if scheduler is None:
        # The worker processes are started with SIGINT ignored (an ignored signal stays ignored
        # across exec, and Python then installs no handler), so Ctrl-C reaches only this process,
        # which saves what is done and shuts them down, instead of a traceback from each of them.
        with _sigint_ignored():
            cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                                   processes=True, dashboard_address=None, silence_logs=logging.ERROR)
        client = Client(cluster)
    else:
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT)
        except (OSError, TimeoutError, ValueError) as exc:
            raise SpecError("--scheduler", scheduler, f"no dask scheduler answers there: {exc}") from None
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


@contextlib.contextmanager
def _sigint_ignored():
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def _results(client, ctx, jobs):
    """(index, record) pairs as the samples finish: on ``client``'s workers, or here if None."""
    if client is None:
        for i, overrides in jobs:
            yield i, run_sample(ctx, overrides)
        return
    from distributed import as_completed

    token = uuid.uuid4().hex[:8]
    futures = {}
    try:
        for i, overrides in jobs:
            fut = client.submit(run_sample, ctx, overrides, key=f"grouser-sample-{i}-{token}", pure=False)
            futures[fut] = i
        for fut in as_completed(futures):
            try:
                record = fut.result()
            except Exception as exc:        # the worker died under it (KilledWorker), cancelled
                record = {"status": "failed", "error_type": type(exc).__name__, "error": str(exc)}
            fut.release()
            yield futures[fut], record
    finally:
        client.cancel(list(futures))


class _Bar:
    """Samples done / total, failures and elapsed time: a rich bar, a callback, or nothing."""

    def __init__(self, progress, name: str, total: int, done: int, failed: int):
        self.callback = progress if callable(progress) else None
        self.total, self.done, self.failed = total, done, failed
        self.bar = None
        if progress is True:
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

            self.bar = Progress(TextColumn(f"sweep {name}"), BarColumn(), MofNCompleteColumn(),
                                TextColumn("failed {task.fields[failed]}"), TimeElapsedColumn())
            self.task = self.bar.add_task("sweep", total=self.total, completed=self.done, failed=self.failed)

    def __enter__(self):
        if self.bar is not None:
            self.bar.start()
        return self

    def advance(self, failed: bool) -> None:
        self.done += 1
        self.failed += int(failed)
        if self.bar is not None:
            self.bar.update(self.task, completed=self.done, failed=self.failed)
        if self.callback is not None:
            self.callback(self.done, self.total, self.failed)

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.stop()
