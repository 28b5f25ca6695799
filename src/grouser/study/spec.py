"""A study file: a base scenario, parameters by spec path, a design and the outputs to reduce
(issue 5). The schema is frozen pydantic like every spec; ``load_study`` also checks the study
against its base scenario, so a wrong path or channel is a SpecError before anything runs.

    name: m113_flat_suspension
    scenario: m113_flat               # library name or a path, relative to the study file
    overrides: {duration: 2 s}        # applied to every sample
    parameters:                       # dotted spec paths, as in a scenario's `overrides:`
      vehicle.tracks.left.roadwheels[0].suspension.stiffness: [0.9, 1.1]  # factors of the base value
      vehicle.hull.mass: {min: 7500 kg, max: 8100 kg}                     # absolute bounds
      terrain.friction: {values: [0.6, 0.8]}                              # levels (grid only)
      vehicle.hull.cg[2]: {distribution: normal, mean: 0.406, std: 0.01}  # inverse CDF
    design: {type: lhs, samples: 25, seed: 1, include_nominal: true}      # grid | lhs | sobol
    outputs:
      envelopes: [chassis.vel.x]      # channels (or globs): mean, std, min, max at each output time
      scalars:
        final_speed: {channel: chassis.vel.x, reduce: final}
        peak_heave: {channel: chassis.acc.z, reduce: peak_abs, t_start: 1 s}

Values are bare SI numbers or strings with units ("7.5 t", "0.8 deg"), converted to SI base units.
A parameter whose base value is an integer (a count, a seed) is rounded to the nearest integer.
"""
from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BeforeValidator, Field, PrivateAttr, field_validator, model_validator

from ..analysis.fatigue import SNCurve
from ..errors import SpecError
from ..spec.base import Spec
from ..spec.io import _split_path
from ..spec.units import Time


def _to_base_si(value):
    """A bare number, or a string with units converted to SI base units ("7.5 t" -> 7500.0)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise ValueError("expected a number or a string with units")
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            pass
        from ..spec.units import _registry

        try:
            return float(_registry().Quantity(value.strip()).to_base_units().magnitude)
        except Exception as exc:  # pint raises many kinds for a bad string
            raise ValueError(f"cannot read {value!r} as a quantity: {exc}") from None
    return value


#: A number: bare SI, or a string with units.
Value = Annotated[float, BeforeValidator(_to_base_si)]

DISTRIBUTIONS = ("normal", "uniform")
KINDS = ("relative", "bounds", "values", "normal", "uniform")


class Parameter(Spec):
    """How one spec path varies: ``[lo, hi]`` (factors of the base value), ``{min, max}``
    (absolute), ``{values: [...]}`` (explicit levels, grid designs only), or ``{distribution:
    normal, mean, std}`` / ``{distribution: uniform, min, max}`` (the design's unit coordinate
    mapped through the inverse CDF)."""

    relative: tuple[Value, Value] | None = Field(
        None, description="factors (lo, hi) of the base scenario's value, lo < hi: [0.95, 1.05] is the +-5 % of "
                          "Madsen et al. 2010, section 5.4; written as a bare list, `path: [0.95, 1.05]`")
    min: Value | None = Field(None, description="lower bound, SI or with units (\"7.5 t\"), of an absolute range "
                                                "{min, max} or of a uniform distribution; below max")
    max: Value | None = Field(None, description="upper bound, SI or with units, of an absolute range {min, max} "
                                                "or of a uniform distribution")
    values: Annotated[list[Value], Field(min_length=1)] | None = Field(
        None, description="explicit levels, SI or with units, at least one; grid designs only")
    distribution: Literal["normal", "uniform"] | None = Field(
        None, description="normal (with mean, std) or uniform (with min, max): the design's unit coordinate "
                          "is mapped through the distribution's inverse CDF")
    mean: Value | None = Field(None, description="mean of a normal distribution, SI or with units")
    std: Annotated[Value, Field(gt=0)] | None = Field(
        None, description="standard deviation of a normal distribution, SI or with units; bounds: > 0")

    @model_validator(mode="before")
    @classmethod
    def _list_is_relative(cls, data):
        # `[0.9, 1.1]` is shorthand for `{relative: [0.9, 1.1]}`.
        return {"relative": data} if isinstance(data, (list, tuple)) else data

    @model_validator(mode="after")
    def _one_kind(self):
        given = {k for k in ("relative", "min", "max", "values", "distribution", "mean", "std")
                 if getattr(self, k) is not None}
        need = {"relative": {"relative"}, "bounds": {"min", "max"}, "values": {"values"},
                "normal": {"distribution", "mean", "std"}, "uniform": {"distribution", "min", "max"}}
        if given != need[self.kind]:
            raise ValueError("give one of [lo, hi] (factors of the base value), {min, max}, "
                             "{values: [...]}, {distribution: normal, mean, std} or "
                             f"{{distribution: uniform, min, max}}; got keys {sorted(given)}")
        lo, hi = self.relative if self.kind == "relative" else (self.min, self.max)
        if self.kind in ("relative", "bounds", "uniform") and not lo < hi:
            raise ValueError(f"the lower bound ({lo}) must be below the upper one ({hi})")
        return self

    @property
    def kind(self) -> str:
        """One of KINDS."""
        if self.distribution is not None:
            return self.distribution
        if self.relative is not None:
            return "relative"
        return "values" if self.values is not None else "bounds"


class DesignSpec(Spec):
    """Which points of the parameter space run. ``samples`` counts the design's points; with
    ``include_nominal`` the unperturbed base scenario runs first as sample 0 (so seed 002 section
    5.4's "the nominal plus 25 samples" is ``samples: 25, include_nominal: true``)."""

    type: Literal["grid", "lhs", "sobol"] = Field(
        description="grid: full factorial, the first parameter varying slowest; lhs: Latin hypercube (McKay, "
                    "Beckman & Conover 1979); sobol: a scrambled Sobol' "
                    "sequence, balanced for a power of 2 samples")
    samples: Annotated[int, Field(ge=1)] | None = Field(
        None, description="number of design points (lhs, sobol; required there, refused for a grid); bounds: >= 1")
    seed: int = Field(0, description="seed of the lhs or sobol sequence: the same seed, the same design; default 0")
    levels: Annotated[int, Field(ge=2)] | None = Field(
        None, description="levels per parameter of a grid design (needed unless every parameter lists its "
                          "values); bounds: >= 2")
    include_nominal: bool = Field(
        False, description="also run the unperturbed base scenario first, as sample 0; default false")

    @model_validator(mode="after")
    def _fields_of_type(self):
        if self.type in ("lhs", "sobol"):
            if self.samples is None:
                raise ValueError(f"a {self.type} design needs samples: N")
            if self.levels is not None:
                raise ValueError(f"levels is for grid designs; a {self.type} design takes samples")
        elif self.samples is not None:
            raise ValueError("a grid's samples are the product of its levels; give levels, not samples")
        return self


REDUCTIONS = ("final", "mean", "max", "min", "std", "rms", "peak_abs", "damage")


class Scalar(Spec):
    """One number per sample from one channel over the window [t_start, t_end] (s)."""

    channel: str = Field(description="the channel to reduce, by name (grouser channels SCENARIO lists them)")
    reduce: Literal["final", "mean", "max", "min", "std", "rms", "peak_abs", "damage"] = Field(
        description="how the window becomes one number: final (its last value), mean, max, min, std (over time), "
                    "rms, peak_abs (the largest |value|) or damage (the Palmgren-Miner sum of its rainflow "
                    "cycles on the S-N curve sn)")
    t_start: Time | None = Field(None, description="start of the window, s of the run's time; default the run's "
                                                   "start")
    t_end: Time | None = Field(None, description="end of the window, s, after t_start; default the run's end")
    sn: SNCurve | None = Field(None, description="the S-N curve, in the channel's unit, that reduce: damage "
                                                 "needs (and only it takes)")

    @model_validator(mode="after")
    def _consistent(self):
        if (self.reduce == "damage") != (self.sn is not None):
            raise ValueError("sn: {C, m} or {points} (an S-N curve, analysis/fatigue.py) goes with "
                             "reduce: damage, and only with it")
        if self.t_start is not None and self.t_end is not None and not self.t_start < self.t_end:
            raise ValueError(f"t_start ({self.t_start} s) must be before t_end ({self.t_end} s)")
        return self


def _h5_name(name):
    if not isinstance(name, str):
        return name     # the str type reports it
    if not name or "/" in name or name in (".", ".."):
        raise ValueError(f"{name!r} cannot name an output: no '/' and not empty")
    return name


class Outputs(Spec):
    """What each sample keeps: envelopes of whole channels and named scalars."""

    envelopes: list[Annotated[str, BeforeValidator(_h5_name)]] = Field(
        [], description="channels (or globs, left.roadwheel*.load) whose mean, std, min and max across the "
                        "samples are kept at every output time; default none")
    scalars: dict[Annotated[str, BeforeValidator(_h5_name)], Scalar] = Field(
        {}, description="named numbers, one per sample, each a channel reduced over a time window; the names "
                        "(no '/') label the study's table; default none")


class Study(Spec):
    """A study file: a base scenario, the parameters that vary, a design and the outputs each run is
    reduced to (the module docstring shows one). Load it with ``load_study``, which checks it
    against the base scenario; ``Study.model_validate`` checks only its own shape."""

    name: str = Field("study", description="the study's name, shown while it runs and stored with its results; "
                                           "library studies use their file's stem; default \"study\"")
    description: str = Field("", description="one line saying what the study asks, shown by grouser list; "
                                             "default empty")
    scenario: str = Field(description="library scenario name or a path, relative to the study file")
    overrides: dict[str, Any] = Field(
        {}, description="dotted spec paths to values applied to the base scenario for every sample (duration: "
                        "2 s), as a scenario's own overrides; default none")
    parameters: Annotated[dict[str, Parameter], Field(min_length=1)] = Field(
        description="what varies: dotted spec paths, as in overrides (vehicle.hull.mass, terrain.friction), "
                    "each to how it varies; at least one")
    design: DesignSpec = Field(description="which points of the parameter space run: a grid, lhs or sobol design")
    outputs: Outputs = Field(Outputs(), description="what each run is reduced to: envelopes and scalars; "
                                                    "default none")

    _base_dir: Path | None = PrivateAttr(None)
    _text: str | None = PrivateAttr(None)
    _plan: Any = PrivateAttr(None)

    @field_validator("parameters")
    @classmethod
    def _paths_parse(cls, params):
        for path in params:
            try:
                _split_path(path)
            except SpecError:
                raise ValueError(f"{path!r} is not a dotted spec path such as "
                                 "vehicle.tracks.left.roadwheels[2].radius") from None
        return params

    @model_validator(mode="after")
    def _design_fits(self):
        kinds = {p: spec.kind for p, spec in self.parameters.items()}
        if self.design.type == "grid":
            if self.design.levels is None and any(k != "values" for k in kinds.values()):
                raise ValueError("a grid design needs levels: L for parameters given by a range or a "
                                 "distribution")
        else:
            listed = [p for p, k in kinds.items() if k == "values"]
            if listed:
                raise ValueError(f"{{values: [...]}} is for grid designs only ({', '.join(listed)}); "
                                 f"a {self.design.type} design needs a range or a distribution")
        return self

    def plan(self):
        """The study resolved against its base scenario (plan.StudyPlan), as load_study made it."""
        if self._plan is None:
            raise SpecError("study", self.name, "a study read with grouser.study.load_study (which "
                            "resolves it against its scenario), or resolved with plan_study")
        return self._plan
