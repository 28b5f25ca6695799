"""Studies (issue 5): many runs of one base scenario with parameters varied by spec path over a
design (grid, Latin hypercube, Sobol'), run on dask.distributed, reduced to scalars and envelopes
and kept in one resumable HDF5 file per study.

    from grouser.study import load_study, run_study
    res = run_study(load_study("m113_flat_suspension"), "out/study.h5")   # LocalCluster
    res.summary(), res.envelope("chassis.vel.x"), res.failed, res.to_pandas()

spec.py (the study file), plan.py (resolved against its scenario), design.py (designs of experiments), reduce.py (scalars, envelopes),
runner.py (tasks and schedulers), store.py (the result file, kill safety), result.py
(StudyResult), plot.py (envelope plots). ``grouser sweep STUDY.yaml`` is the command.
"""
from __future__ import annotations

from .result import Envelope, StudyResult, load_study_result
from .runner import run_study
from .plan import StudyPlan, load_study, plan_study
from .spec import Study

__all__ = ["Envelope", "Study", "StudyResult", "load_study", "load_study_result", "plan_study",
           "plot_envelopes", "run_study", "StudyPlan"]


def __getattr__(name):
    # matplotlib loads only when a plot is asked for.
    if name == "plot_envelopes":
        from .plot import plot_envelopes

        return plot_envelopes
    raise AttributeError(f"module 'grouser.study' has no attribute {name!r}")
