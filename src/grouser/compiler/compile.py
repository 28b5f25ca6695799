"""Compile a Scenario into the Model, Inputs, terrain and initial state the kernels run on, in
named stages, each in its own module:

    the scenario the track model runs (track/<model>/ prepare: a preset's vehicle, derived as
    data from the file's) -> terrain (terrain/build.py) -> hull and running gear (gear.py) -> the
    track model's parameters (track/<model>/) and the soil's stiffness (soil.py) -> step limit
    (steplimit.py) -> terrain sampling and soil grid -> state layout (state.py) -> the track
    model's arrays -> pack (pack.py)

What differs between track models is asked of the track model's package, never branched on here.
"""
from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np

from ..errors import SpecError
from ..model import layout as L
from ..spec import budget
from ..model.arrays import Inputs, Model, Workspace, make_workspace
from .gear import SIDES, running_gear
from .inputs import driver_inputs
from .pack import SETTLE_TIME_CONSTANT, pack
from .soil import build_soil, node_count, soil_stiffness
from .state import state_layout
from .steplimit import STABLE_OMEGA_DT, implicit_limit, resolve_step, step_limit  # noqa: F401 (STABLE_OMEGA_DT re-exported)


@dataclass
class Built:
    model: Model
    inputs: Inputs
    terrain: object
    workspace: Workspace
    state: np.ndarray
    wheel_names: list
    link_names: list
    link_of_body: list
    body_geometry: dict
    dt_max: float
    dt: float                     # the step the run takes (scenario.step, or the one auto chose)
    step_note: str                # which step and why
    shoes: list = None            # segmented: per side (centres, angles, vel, omega) in the design
    ground_depth: float = 0.0     # wheel rim to ground contact (shoe thickness + grouser)
    chain_names: list = None      # segmented: per side (side, shoes, span names) for the channels
    idler_lift: list = None       # segmented: (idler link, tensioner compression) the chain closes at
    soil_names: list = None       # soft soil: the bodies whose sinkage is recorded, in kernel order
    band_names: list = None       # band, partial: the sides whose band tension is recorded

    @property
    def off(self) -> SimpleNamespace:
        """The state layout (Model.layout) by name, for Python code."""
        lay = self.model.layout
        return SimpleNamespace(nlink=int(lay[L.LAYOUT_NLINK]), nwheel=int(lay[L.LAYOUT_NWHEEL]), q=int(lay[L.LAYOUT_Q]),
                               V=int(lay[L.LAYOUT_V]), qd=int(lay[L.LAYOUT_QD]), drive=int(lay[L.LAYOUT_DRIVE]),
                               ctrl=int(lay[L.LAYOUT_CTRL]), time=int(lay[L.LAYOUT_TIME]),
                               anchor=int(lay[L.LAYOUT_ANCHOR]), nshoe=int(lay[L.LAYOUT_NSHOE]),
                               shoe=int(lay[L.LAYOUT_SHOE]), ganchor=int(lay[L.LAYOUT_GANCHOR]),
                               soil_j=int(lay[L.LAYOUT_SOIL_J]))


def compile_scenario(scenario, track) -> Built:
    """Spec -> Model in named stages. ``track`` is the track model's package (track/registry.py)."""
    from ..terrain import build_terrain

    scenario = track.prepare(scenario)                                          #    a preset's vehicle, as data
    terrain = build_terrain(scenario.terrain, path="terrain")                  # 0. terrain
    gear = running_gear(scenario, track)                                        # 1. hull, running gear
    sides, planar = gear.sides, gear.planar
    ctx = track.parameters(gear, scenario)                                      # 2. the track model's own
    ctx["soil"] = soil_stiffness(scenario, sides, gear.weight)                  #    and the soil's stiffness
    limit = step_limit(gear, track, ctx)                                        # 3. step limit
    if scenario.integrator == "implicit":                                       #    (implicit step's)
        limit = implicit_limit(gear, track, ctx, scenario, limit)
    dt, step_note = resolve_step(scenario.step, scenario.output_step, limit, track.soften(ctx))
    if scenario.duration / dt > budget.MAX_STEPS:
        raise SpecError("step", scenario.step, f"{step_note}: duration / step = {scenario.duration / dt:.3g} "
                        f"steps, over {budget.MAX_STEPS:.3g} (grouser.spec.budget.MAX_STEPS); shorten duration")
    spacing, max_samples = sampling(gear, track, ctx)                           # 4. terrain sampling
    soil = build_soil(scenario, sides, _outline_circles(gear), planar, spacing)  #    and the soil grid
    soil_nodes = node_count(soil, spacing) if soil is not None and not track.HAS_SHOES else 0
    st = state_layout(gear, ctx.get("nshoe", 0), ctx.get("ground_points", 0), soil, soil_nodes)  # 5.
    bundle = track.bundle(gear, ctx, SETTLE_TIME_CONSTANT)                      # 6. the track's arrays
    model = pack(gear, track, limit, st, soil, spacing, bundle, scenario)      # 7. pack
    x = np.zeros(st.size)
    x[3] = 1.0                                                                  # unit quaternion
    wheel = gear.wheel
    bodies = {"chassis": {"kind": "hull", "box": _hull_box(wheel)}}
    for k in range(gear.nwheel):
        bodies[wheel["name"][k]] = {"kind": "wheel", "radius": wheel["radius"][k],
                                   "side": SIDES[wheel["side"][k]], "width": wheel["width"][k]}
    link = gear.link
    workspace = make_workspace(gear.nlink, gear.nwheel, max_samples, st.nshoe, soil_nodes=soil_nodes,
                               **({} if soil is None else dict(soil_window=soil.window, soil_cells=soil.cells)))
    return Built(model=model, inputs=driver_inputs(scenario), terrain=terrain, workspace=workspace,
                 state=x, wheel_names=list(wheel["name"]), link_names=list(zip(link["name"], link["coord_unit"], link["accel"])),
                 link_of_body=list(wheel["link"]), body_geometry=bodies, dt_max=float(limit.dt_max),
                 dt=float(dt), step_note=step_note,
                 shoes=bundle.get("shoes"), chain_names=bundle.get("chain_names"),
                 idler_lift=bundle.get("idler_lift"), ground_depth=bundle.get("ground_depth", 0.0),
                 band_names=bundle.get("band_names"),
                 soil_names=None if soil is None else track.soil_bodies(gear, bundle))


def sampling(gear, track, ctx):
    """Stage 4: the spacing of the terrain samples along a track plane, m, and the most samples."""
    sides, wheel = gear.sides, gear.wheel
    r_min = min(r for r, act in zip(wheel["radius"], wheel["active"]) if act)
    # Half a shoe pitch: a shoe bridges shorter detail, and two samples a shoe keep a bump of a
    # shoe's length from flickering in and out between samples; the overlap is exact on the
    # sampled polyline whatever the spacing.
    spacing = min(min(a.track.massless.sample_spacing or a.track.pitch / 2.0 for a in sides), r_min / 2.0)
    first = [gear.side_start[s] for s in range(len(sides))]
    last = [gear.side_start[s] + gear.side_count[s] - 1 for s in range(len(sides))]
    span = max((wheel["c0"][f][0] + wheel["radius"][f]) - (wheel["c0"][b][0] - wheel["radius"][b])
               for f, b in zip(first, last))
    max_samples = int((span + 1.0) / spacing) + 8
    return spacing, max(max_samples, ctx.get("samples", 0))


def _outline_circles(gear):
    """Per side the outline wheels as (x, z, radius), hull frame, front to back."""
    w = gear.wheel
    return [[(w["c0"][k][0], w["c0"][k][2], w["radius"][k])
             for k in range(gear.side_start[si], gear.side_start[si] + gear.side_count[si])]
            for si in range(len(gear.sides))]


def _hull_box(wheel):
    xs = [c[0] for c in wheel["c0"]]
    ys = [c[1] for c in wheel["c0"]]
    zs = [c[2] for c in wheel["c0"]]
    return [min(xs), max(xs), min(ys), max(ys), max(zs), max(zs) + 0.6 * (max(xs) - min(xs)) / 4]
