"""Compiler stage 1, the hull and the running gear: the bodies lumped into the hull, the wheels of
each track's outline (front to back), the suspension links, and each side's contact and drive
parameters.

What the track model changes is asked of its package (track/<model>/): which masses ride in the
hull, which wheels meet the ground, how many track planes, which friction applies. The planar
half-vehicle (Kim et al.) carries half the hull and runs in the x-z plane.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..chassis.spatial import spatial_inertia_np
from ..model import layout as L
from ..spec.derived import track_speed_radius
from .bodies import Lump, add_link

SIDES = ("left", "right")
#: Track planes a side may have (Model.plane_offset's width, Model.massless MASSLESS_MAXPLANES).
MAX_PLANES = 8
SIDE_PARAMETERS = ("y", "kappa", "hc", "mu", "s0", "tau", "rr", "r_eff", "J")


@dataclass
class Gear:
    """The running gear as lists, before packing (compiler/pack.py)."""

    sides: list                 # the side specs in the build: [left] planar, [left, right] in 3-D
    planar: bool
    hull: Lump = field(default_factory=Lump)
    wheel: dict = field(default_factory=lambda: {k: [] for k in
                                                 ("side", "role", "link", "radius", "width", "c0", "active", "name")})
    link: dict = field(default_factory=lambda: {k: [] for k in
                                                ("type", "pivot", "axis", "S", "mass", "com0", "I0", "wheel0",
                                                 "sign", "k", "c", "preload", "lo", "hi", "name", "coord_unit",
                                                 "accel", "kind", "lever", "table")})
    side_par: dict = field(default_factory=lambda: {k: [0.0, 0.0] for k in SIDE_PARAMETERS})
    nplane: list = field(default_factory=lambda: [0, 0])
    offsets: np.ndarray = field(default_factory=lambda: np.zeros((2, MAX_PLANES)))
    side_start: list = field(default_factory=lambda: [0, 0])   # first wheel row of the outline
    side_count: list = field(default_factory=lambda: [0, 0])   # wheels of the outline
    wheel_range: list = field(default_factory=lambda: [(0, 0), (0, 0)])  # every wheel row (rollers too)
    # Set by finish(): the hull body and the vehicle's mass.
    hull_mass: float = 0.0
    hull_com: np.ndarray = None
    hull_I: np.ndarray = None
    total_mass: float = 0.0
    weight: float = 0.0

    @property
    def nlink(self) -> int:
        return len(self.link["type"])

    @property
    def nwheel(self) -> int:
        return len(self.wheel["radius"])

    def wheel_of_link(self, j: int) -> int:
        return [k for k in range(self.nwheel) if self.wheel["link"][k] == j][0]

    def wheel_row(self, si: int, role: int) -> int:
        w0, wn = self.wheel_range[si]
        return [k for k in range(w0, w0 + wn) if self.wheel["role"][k] == role][0]


def running_gear(scenario, track) -> Gear:
    """Stage 1: every body and wheel of the vehicle for ``track`` (a track model package)."""
    veh = scenario.vehicle
    planar = scenario.planar
    gear = Gear(sides=[veh.tracks.left] if planar else [veh.tracks.left, veh.tracks.right], planar=planar)
    h = veh.hull
    scale = 0.5 if planar else 1.0
    gear.hull.add(h.mass * scale, (h.cg[0], 0.0 if planar else h.cg[1], h.cg[2]),
                  tuple(i * scale for i in h.inertia))
    for si, a in enumerate(gear.sides):
        y = 0.0 if planar else a.y
        _side_contact(gear, si, a, y, scenario, track)
        J = track.lump(gear.hull, a, y, gear.side_par["r_eff"][si])
        gear.side_par["J"][si] = _outline(gear, si, a, y, track, J)
    _finish(gear, track, scenario.gravity)
    return gear


def side_friction(scenario, a, track) -> float:
    """The one friction rule: the terrain's where it sets one, else the track model's own."""
    if scenario.terrain.friction is not None:
        return scenario.terrain.friction
    return track.friction(a.track)


def _side_contact(gear, si, a, y, scenario, track):
    """The side's track planes and its contact, friction and drive parameters."""
    cp = a.track.massless
    mu = side_friction(scenario, a, track)
    n = gear.nplane[si] = track.planes(cp)
    w = a.track.width
    for j in range(n):
        gear.offsets[si, j] = -w / 2 + (j + 0.5) * w / n
    par = gear.side_par
    par["y"][si] = y
    par["kappa"][si] = cp.stiffness / n
    par["hc"][si] = cp.damping
    par["mu"][si] = mu
    par["s0"][si] = cp.stiction_displacement
    # Stick-phase damping near 0.7 of critical for the whole vehicle on its anchors.
    par["tau"][si] = 1.4 * math.sqrt(cp.stiction_displacement / (mu * scenario.gravity)) if mu > 0 else 0.0
    par["rr"][si] = track.rolling_resistance(cp)
    par["r_eff"][si] = track_speed_radius(a)


def _outline(gear, si, a, y, track, J) -> float:
    """The wheels of the side, front to back (then the rollers where the track meets them), with
    their links; returns the drive inertia J with the road wheels' spin added."""
    sname = SIDES[si]
    sp, idl, t = a.sprocket, a.idler, a.track
    r_eff = gear.side_par["r_eff"][si]
    outline = [("sprocket", L.ROLE_SPROCKET, sp.position, sp.radius, None, t.width)]
    outline += [(f"roadwheel{i + 1}", L.ROLE_ROADWHEEL, rw.position, rw.radius, rw, rw.width)
                for i, rw in enumerate(a.roadwheels)]
    outline += [("idler", L.ROLE_IDLER, idl.position, idl.radius, None, idl.width)]
    outline.sort(key=lambda o: -o[2][0])
    wheel, link = gear.wheel, gear.link
    gear.side_start[si] = len(wheel["radius"])
    gear.side_count[si] = len(outline)
    if track.HAS_SHOES:
        outline += [(f"roller{i + 1}", L.ROLE_ROLLER, r.position, r.radius, None, t.width)
                    for i, r in enumerate(a.support_rollers)]
    for name, role, pos, radius, rw, width in outline:
        c0 = (pos[0], y, pos[1])
        wheel["side"].append(si)
        wheel["role"].append(role)
        wheel["radius"].append(radius)
        wheel["width"].append(width)
        wheel["c0"].append(c0)
        wheel["active"].append(1 if track.wheel_active(role) else 0)
        wheel["name"].append(f"{sname}.{name}")
        li = -1
        if rw is not None:
            J += rw.inertia[1] * (r_eff / rw.radius) ** 2
            if rw.suspension.type == "rigid":
                gear.hull.add(rw.mass, c0, rw.inertia)
            else:
                li = len(link["type"])
                add_link(link, rw.suspension, rw, c0, y, sname, name.removeprefix("roadwheel"))
        elif role == L.ROLE_IDLER and track.idler_link(link, a, y, sname):
            li = len(link["type"]) - 1
        wheel["link"].append(li)
    gear.wheel_range[si] = (gear.side_start[si], len(wheel["radius"]) - gear.side_start[si])
    return J


def _finish(gear, track, g):
    gear.hull_mass, gear.hull_com, IH = gear.hull.body()
    gear.hull_I = spatial_inertia_np(gear.hull_mass, gear.hull_com, IH)
    gear.total_mass = gear.hull_mass + sum(gear.link["mass"]) + track.body_mass(gear.sides)
    gear.weight = gear.total_mass * g
