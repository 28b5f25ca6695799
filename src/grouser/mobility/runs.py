"""The standard mobility tests of a tracked vehicle (issue 15), each as short simulations whose
steady state is read off, beside Wong's closed form (mobility/closed_form.py) where one exists:

- ``drawbar_pull``: level soil, sprockets at a fixed speed, a drawbar load (chassis/drawbar.py)
  ramped to a fraction of the weight and held; each point's steady slip and drawbar pull
  (Wong 2008, section 2.5, the drawbar pull / slip curve);
- ``gradeability``: the steepest plane slope of the soil climbed at a steady speed (bisection);
- ``motion_resistance``: level soil, no load: the tracks' motion resistance, sinkage and slip;
- ``side_slope``: the steepest bank of the soil on which the parked vehicle does not slide;
- ``step`` and ``gap``: rigid ground, the highest step and the widest gap crossed at a crawl.

A point is one scenario (a dict ``point_scenario`` builds), run by ``grouser.simulate``; the
points of a sweep run on a process pool (``workers``) since each is independent. Steady state is
the mean over the last ``AVERAGE`` seconds of a point's run.
"""
from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

TESTS = ("drawbar_pull", "gradeability", "motion_resistance", "side_slope", "step", "gap")
TRACK_SPEED = 1.5       # m/s: the sprockets' speed in the tests, as a track speed
RAMP = 1.0              # s: sprocket speed and drawbar ramps
DURATION = 5.0          # s of each point: the ramp, then steady running (the surge settles in ~2 s)
AVERAGE = 1.5           # s: steady state is the mean over the last AVERAGE s of a point
MAX_STEP = 0.005        # s: the massless track's step on soil (library m113_sand)
#: The drawbar sweep's slips: each point tows the vehicle back to (1 - i) of the track speed
#: (chassis/drawbar.py's tow) and reads the slip it runs at and the pull; a sweep of loads leaves
#: the slips between a few and 30 % almost unsampled on sand, where the curve is flat.
DRAWBAR_SLIPS = (0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4)
#: A point climbs (or holds, or crosses) if its speed along the ground keeps at least this
#: fraction of the track speed.
CLIMB_FRACTION = 0.05


@dataclass
class MobilityResult:
    """A test's table (columns of equal length), its closed form (or None) and notes."""

    test: str
    vehicle: str
    soil: str | None
    track_model: str
    columns: dict[str, list] = field(default_factory=dict)
    closed_form: dict | None = None
    summary: dict = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)


def _vehicle(vehicle):
    import grouser

    return grouser.load_vehicle(vehicle) if isinstance(vehicle, str) else vehicle


def _soil(soil):
    from ..spec.soil import load_soil

    return load_soil(soil, root="soil") if isinstance(soil, str) else soil


def sprocket_speed(vehicle) -> float:
    """Sprocket speed (rad/s) giving the tests' track speed."""
    from ..spec.derived import track_speed_radius

    return TRACK_SPEED / track_speed_radius(_vehicle(vehicle).tracks.left)


def point_scenario(vehicle: str, soil: str | None, track_model: str = "massless", slope: float = 0.0,
                   bank: float = 0.0, drawbar: float = 0.0, tow: float | None = None, terrain: dict | None = None,
                   speed: float | None = None, duration: float = DURATION, step: float | None = None) -> dict:
    """One point's scenario: ``vehicle`` on a plane of ``soil`` (rigid if None) at ``slope`` and
    ``bank`` (rad), or on ``terrain``, sprockets ramped to the tests' speed, a drawbar load of
    ``drawbar`` N, or a tow at ``tow`` m/s, ramped with them."""
    w = sprocket_speed(vehicle) if speed is None else speed
    if terrain is None:
        terrain = {"type": "plane", "slope": slope, "bank": bank}
        if soil is not None:
            terrain["soil"] = soil
    data = {"name": "mobility_point", "vehicle": vehicle, "track_model": track_model, "terrain": terrain,
            "driver": {"type": "sprocket_speed", "left": w, "right": w, "ramp": RAMP},
            "duration": duration, "step": step, "output_step": 0.02}
    if drawbar:
        data["drawbar"] = {"force": float(drawbar), "ramp": RAMP}
    elif tow is not None:
        data["drawbar"] = {"speed": float(tow), "ramp": RAMP}
    return data


def ground_hitch(vehicle) -> list[float]:
    """Hull-frame hitch under the centre of mass at the ground (the bottom of the road wheels'
    track): the drawbar's line then runs through the tracks' contact, colinear with their
    traction, so neither moves load between the road wheels, as Wong's uniform load assumes. (At
    the M113's centre of mass, 0.82 m higher, the couple moves load to the rear, where the track
    has slipped the most, and the pull at a few per cent slip rises by up to 0.07 of the weight.)"""
    from ..spec.derived import mass_properties

    veh = _vehicle(vehicle)
    a = veh.tracks.left
    z = min(w.position[1] - w.radius for w in a.roadwheels) - a.track.thickness
    return [float(mass_properties(veh).cg[0]), 0.0, float(z)]


def _stable_step(data: dict) -> float:
    """MAX_STEP, or 95 % of the build's stability limit where that is lower (the hsv50 on sand)."""
    from ..sim.run import build

    import grouser

    return min(MAX_STEP, 0.95 * build(grouser.load_scenario({**data, "step": 1e-5})).dt_max)


def run_point(data: dict) -> dict:
    """Simulate one point; its steady-state means (or the error, if it diverged)."""
    import grouser
    from ..errors import SimulationError

    data = dict(data)
    if data.get("step") is None:
        data["step"] = _stable_step(data)
    try:
        r = grouser.simulate(grouser.load_scenario(data))
    except SimulationError as exc:
        return {"ok": False, "error": str(exc)}
    last = r.time >= r.time[-1] - AVERAGE + 1e-9
    mean = lambda name: float(np.mean(r[name][last]))  # noqa: E731
    out = {"ok": True, "v_ground": mean("chassis.vel.ground"), "v_track": float(r["left.track.speed"][-1]),
           "slip": 0.5 * (mean("left.slip") + mean("right.slip")), "drawbar": mean("drawbar.force"),
           "v_lateral": mean("chassis.vel.y"), "x_end": float(r["chassis.pos.x"][-1]),
           "dv": float(r["chassis.vel.ground"][-1] - r["chassis.vel.ground"][last][0])}
    if "left.tractive_effort" in r.channels:
        te = mean("left.tractive_effort") + mean("right.tractive_effort")
        mr = mean("left.motion_resistance") + mean("right.motion_resistance")
        out.update(tractive_effort=te, motion_resistance=mr, sinkage=0.5 * (mean("left.sinkage") + mean("right.sinkage")))
    return out


def _map(points: list[dict], workers: int | None) -> list[dict]:
    if not workers or workers <= 1 or len(points) == 1:
        return [run_point(p) for p in points]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(run_point, points))


def _climbs(p: dict) -> bool:
    return p["ok"] and p["v_ground"] > CLIMB_FRACTION * abs(p["v_track"]) and p["dv"] > -CLIMB_FRACTION * abs(p["v_track"])


def _bisect(ok, lo: float, hi: float, tol: float, max_iter: int = 12) -> tuple[float, list]:
    """Largest x in [lo, hi] with ok(x) true (ok(lo) assumed), to tol; and the (x, ok, point) tried."""
    tried = []
    r_hi = ok(hi)
    tried.append((hi, *r_hi))
    if r_hi[0]:
        return hi, tried
    for _ in range(max_iter):
        if hi - lo <= tol:
            break
        mid = 0.5 * (lo + hi)
        r = ok(mid)
        tried.append((mid, *r))
        lo, hi = (mid, hi) if r[0] else (lo, mid)
    return lo, tried


def drawbar_pull(vehicle, soil, track_model="massless", slips=DRAWBAR_SLIPS, fractions=None, workers=None,
                 step=None, hitch=None) -> MobilityResult:
    """Towed at (1 - i) of the track speed for each i of ``slips``, or loaded with ``fractions``
    of the weight: each point's steady slip and drawbar pull, beside the closed form at that slip.
    ``hitch`` (hull frame, m) defaults to ``ground_hitch``."""
    from . import closed_form as cf

    veh, so = _vehicle(vehicle), _soil(soil)
    c = cf.Contact.of(veh)
    if fractions is not None:
        pts = [point_scenario(vehicle, soil, track_model, drawbar=f * c.weight, step=step) for f in fractions]
    else:
        fractions = list(slips)
        pts = [point_scenario(vehicle, soil, track_model, tow=TRACK_SPEED * (1.0 - i), step=step) for i in slips]
    hitch = list(hitch) if hitch is not None else ground_hitch(veh)
    for p in pts:
        p["drawbar"]["hitch"] = hitch
    pts = _map(pts, workers)
    res = MobilityResult("drawbar_pull", _name(vehicle), _name(soil), track_model)
    rows = [(f, p) for f, p in zip(fractions, pts) if p["ok"]]
    slip = np.array([p["slip"] for _, p in rows])
    dpw = np.array([p["drawbar"] / c.weight for _, p in rows])
    cfw = cf.drawbar_pull(np.clip(slip, 1e-9, None), c, so) / c.weight
    res.columns = {"set_point": [f for f, _ in rows], "slip": slip.tolist(), "dp_over_w": dpw.tolist(),
                   "dp_over_w_closed_form": cfw.tolist(),
                   "tractive_effort_over_w": [p.get("tractive_effort", math.nan) / c.weight for _, p in rows],
                   "motion_resistance_over_w": [p.get("motion_resistance", math.nan) / c.weight for _, p in rows],
                   "v_ground": [p["v_ground"] for _, p in rows]}
    s = np.linspace(0.005, 0.6, 120)
    res.closed_form = {"slip": s.tolist(), "dp_over_w": (cf.drawbar_pull(s, c, so) / c.weight).tolist()}
    band = (slip >= 0.02) & (slip <= 0.30)
    res.summary = {"weight": c.weight, "contact_length": c.length, "width": c.width, "hitch": hitch,
                   "max_abs_error_2_30": float(np.max(np.abs(dpw - cfw)[band])) if band.any() else math.nan,
                   "failed_points": [f for f, p in zip(fractions, pts) if not p["ok"]]}
    return res


def gradeability(vehicle, soil, track_model="massless", tol_deg=0.5, step=None, hi_deg=45.0) -> MobilityResult:
    from . import closed_form as cf

    veh, so = _vehicle(vehicle), _soil(soil) if soil else None

    def ok(theta_deg):
        p = run_point(point_scenario(vehicle, soil, track_model, slope=math.radians(theta_deg), step=step))
        return _climbs(p), p

    best, tried = _bisect(ok, 0.0, hi_deg, tol_deg)
    res = MobilityResult("gradeability", _name(vehicle), _name(soil), track_model)
    tried.sort(key=lambda t: t[0])
    res.columns = {"slope_deg": [t[0] for t in tried], "climbs": [bool(t[1]) for t in tried],
                   "slip": [t[2].get("slip", math.nan) for t in tried],
                   "v_ground": [t[2].get("v_ground", math.nan) for t in tried]}
    res.summary = {"gradeability_deg": best, "resolution_deg": tol_deg}
    if so is not None:
        c = cf.Contact.of(veh)
        th = np.linspace(0.0, math.radians(hi_deg), 91)
        res.closed_form = {"slope_deg": np.degrees(th).tolist(),
                           "excess_pull_over_w": [cf.grade_balance(t, c, so) / c.weight for t in th]}
        res.summary["closed_form_deg"] = math.degrees(cf.gradeability(c, so))
    return res


def motion_resistance(vehicle, soil, track_model="massless", step=None) -> MobilityResult:
    from . import closed_form as cf

    veh, so = _vehicle(vehicle), _soil(soil)
    c = cf.Contact.of(veh)
    p = run_point(point_scenario(vehicle, soil, track_model, step=step))
    res = MobilityResult("motion_resistance", _name(vehicle), _name(soil), track_model)
    res.columns = {"quantity": ["motion_resistance_N", "over_weight", "sinkage_m", "slip"],
                   "simulation": [p.get("motion_resistance"), p.get("motion_resistance", math.nan) / c.weight,
                                  p.get("sinkage"), p.get("slip")],
                   "closed_form": [cf.motion_resistance(c, so), cf.motion_resistance(c, so) / c.weight,
                                   cf.sinkage(c, so), math.nan]}
    res.summary = {"ok": p["ok"]}
    return res


def side_slope(vehicle, soil, track_model="massless", tol_deg=0.5, step=None, hi_deg=45.0) -> MobilityResult:
    from . import closed_form as cf

    veh, so = _vehicle(vehicle), _soil(soil) if soil else None

    def ok(beta_deg):
        # Parked (sprockets held) on the bank: it holds while it does not slide down sideways.
        data = point_scenario(vehicle, soil, track_model, bank=math.radians(beta_deg), speed=0.0, step=step)
        data["driver"] = {"type": "none"}
        p = run_point(data)
        return p["ok"] and abs(p["v_lateral"]) < 0.01, p

    best, tried = _bisect(ok, 0.0, hi_deg, tol_deg)
    tried.sort(key=lambda t: t[0])
    res = MobilityResult("side_slope", _name(vehicle), _name(soil), track_model)
    res.columns = {"bank_deg": [t[0] for t in tried], "holds": [bool(t[1]) for t in tried],
                   "v_lateral": [t[2].get("v_lateral", math.nan) for t in tried]}
    res.summary = {"side_slope_deg": best, "resolution_deg": tol_deg}
    if so is not None:
        res.summary["closed_form_deg"] = math.degrees(cf.side_slope(cf.Contact.of(veh), so))
    return res


def _obstacle(vehicle, track_model, kind, size, step):
    x0 = 3.0
    if kind == "step":
        pts = [[-30.0, 0.0], [x0, 0.0], [x0, size], [60.0, size]]
    else:
        pts = [[-30.0, 0.0], [x0, 0.0], [x0, -3.0], [x0 + size, -3.0], [x0 + size, 0.0], [60.0, 0.0]]
    length = 6.0
    data = point_scenario(vehicle, None, track_model, terrain={"type": "profile", "points": pts},
                          speed=0.5 * sprocket_speed(vehicle), duration=2.0 + (x0 + length + 2.0 + size) / (0.5 * TRACK_SPEED),
                          step=step)
    p = run_point(data)
    # Crossed: the centre of mass has gone a vehicle length past the obstacle.
    return p["ok"] and p["x_end"] > x0 + size + 0.5 * length, p


def obstacle(vehicle, kind, track_model="massless", tol=0.02, step=None, hi=None) -> MobilityResult:
    hi = hi or (1.5 if kind == "step" else 4.0)
    best, tried = _bisect(lambda s: _obstacle(vehicle, track_model, kind, s, step), 0.0, hi, tol)
    tried.sort(key=lambda t: t[0])
    res = MobilityResult(kind, _name(vehicle), None, track_model)
    res.columns = {f"{kind}_m": [t[0] for t in tried], "crossed": [bool(t[1]) for t in tried],
                   "x_end": [t[2].get("x_end", math.nan) for t in tried]}
    res.summary = {f"{kind}_m": best, "resolution_m": tol}
    res.notes.append("rigid ground; no closed form (the geometric limits depend on the outline)")
    return res


def _name(x):
    return x if isinstance(x, str) or x is None else getattr(x, "name", str(x))


def run_test(vehicle, test: str, soil=None, track_model: str = "massless", workers: int | None = None,
             step: float | None = None, **kw) -> MobilityResult:
    """Run one of TESTS; ``soil`` (a library soil or path) for all but step and gap."""
    from ..errors import SpecError

    if test not in TESTS:
        raise SpecError("test", test, f"one of {', '.join(TESTS)}")
    if test in ("step", "gap"):
        return obstacle(vehicle, test, track_model, step=step, **kw)
    if soil is None:
        raise SpecError("soil", None, "a library soil or a soil file (grouser list soils)")
    if test == "drawbar_pull":
        return drawbar_pull(vehicle, soil, track_model, workers=workers, step=step, **kw)
    return {"gradeability": gradeability, "motion_resistance": motion_resistance,
            "side_slope": side_slope}[test](vehicle, soil, track_model, step=step, **kw)
