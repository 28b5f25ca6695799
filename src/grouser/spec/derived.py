"""Quantities derived from a vehicle spec: the loop the track wraps, its length and centroid, and
the vehicle's total mass and centre of gravity.

The track loop is the convex hull of the circles of one track plane (sprocket, idler, road wheels,
support rollers), found by gift wrapping over discs (Jarvis march with the external tangent of two
discs in place of the line through two points). The belt follows the hull: straight tangent spans
between consecutive circles and arcs around them. Everything is in the design position (hull
frame, ISO 8855: x forward, y left, z up), pure Python, so ``grouser show`` stays instant.

Wrap order: the sense in which the track runs round the hull when the vehicle drives forward,
which is positive rotation about +y (the sense the wheels turn). Drawn with x to the right and z
up, that is clockwise: the top run goes forward, the bottom run backward. The loop starts at the
sprocket. A front-sprocket vehicle (M113) reads sprocket, road wheels 1..n, idler, support rollers
back to front; a rear-sprocket one reads sprocket, support rollers back to front, idler, road
wheels 1..n.
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from typing import NamedTuple

_TOL = 1e-9          # angles (rad) and lengths (m) closer than this count as equal


class Circle(NamedTuple):
    """A circle of a track plane: centre (x, z) in m, radius r in m."""

    x: float
    z: float
    r: float


def _circles(assembly) -> list[tuple[str, Circle]]:
    """Every circle of one track plane, named as in the channels (road wheel 1 the front one)."""
    out = [("sprocket", Circle(*assembly.sprocket.position, assembly.sprocket.radius)),
           ("idler", Circle(*assembly.idler.position, assembly.idler.radius))]
    out += [(f"roadwheel{i + 1}", Circle(*w.position, w.radius)) for i, w in enumerate(assembly.roadwheels)]
    out += [(f"roller{i + 1}", Circle(*s.position, s.radius)) for i, s in enumerate(assembly.support_rollers)]
    return out


def _outward_normal(a: Circle, b: Circle, side: float) -> tuple[float, float] | None:
    """Unit normal of the external tangent from ``a`` to ``b`` that points away from the loop.

    ``side`` = +1 for a counter-clockwise loop (outside on the right of travel), -1 for clockwise.
    None when one circle holds the other (no external tangent).
    """
    dx, dz = b.x - a.x, b.z - a.z
    dist = math.hypot(dx, dz)
    if dist <= abs(a.r - b.r) + _TOL:
        return None
    ux, uz = dx / dist, dz / dist
    s = (a.r - b.r) / dist
    c = side * math.sqrt(max(0.0, 1.0 - s * s))
    # n = s*u + c*right(u), right(u) = (uz, -ux): the tangent points a + r_a n and b + r_b n.
    return s * ux + c * uz, s * uz - c * ux


def _hull_ccw(circles: list[Circle]) -> list[int]:
    """Indices of the circles on the convex hull, counter-clockwise (x right, z up)."""
    n = len(circles)
    bottom = min(c.z - c.r for c in circles)
    start = min((i for i, c in enumerate(circles) if c.z - c.r <= bottom + _TOL),
                key=lambda i: circles[i].x)
    # The line z = bottom supports the hull at `start`; wrap from there travelling +x.
    order, cur, ux, uz = [start], start, 1.0, 0.0
    for _ in range(2 * n + 1):
        best, best_turn, best_len = None, 0.0, 0.0
        a = circles[cur]
        for j, b in enumerate(circles):
            if j == cur:
                continue
            nrm = _outward_normal(a, b, 1.0)
            if nrm is None:
                continue
            tx = (b.x + b.r * nrm[0]) - (a.x + a.r * nrm[0])
            tz = (b.z + b.r * nrm[1]) - (a.z + a.r * nrm[1])
            span = math.hypot(tx, tz)
            turn = math.atan2(ux * tz - uz * tx, ux * tx + uz * tz)
            if turn < -_TOL:
                turn += 2.0 * math.pi
            turn = max(turn, 0.0)
            # Smallest left turn wins; circles on one tangent line are taken nearest first.
            if best is None or turn < best_turn - _TOL or (abs(turn - best_turn) <= _TOL and span < best_len):
                best, best_turn, best_len, tdir = j, turn, span, (tx / span, tz / span)
        if best is None or best == start:
            return order
        order.append(best)
        cur, (ux, uz) = best, tdir
    raise RuntimeError("gift wrapping did not close; circles are degenerate")


_HULLS: dict = {}


def _hull_of(circles: tuple[Circle, ...]) -> tuple[int, ...]:
    """_hull_ccw of ``circles``, remembered per set of circles (at most 256 sets): a build asks
    for the same wheels' hull again and again (every belt_geometry), and the wrapping is pure
    Python."""
    ccw = _HULLS.get(circles)
    if ccw is None:
        if len(_HULLS) >= 256:
            _HULLS.clear()
        ccw = _HULLS[circles] = tuple(_hull_ccw(list(circles)))
    return ccw


def _wrap(assembly) -> list[tuple[str, Circle]]:
    named = _circles(assembly)
    ccw = list(_hull_of(tuple(c for _, c in named)))
    cw = ccw[::-1]
    if 0 not in cw:
        raise ValueError("the sprocket lies inside the loop of the other wheels; the track cannot reach it")
    k = cw.index(0)
    return [named[i] for i in cw[k:] + cw[:k]]


def track_loop(assembly) -> list[Circle]:
    """The circles the track wraps, in wrap order (module docstring), starting at the sprocket.

    ``assembly`` is a ``TrackAssembly``; returns a list of ``Circle(x, z, r)`` (m) in the track plane.
    Circles inside the hull (a support roller below the line from sprocket to idler) are left out;
    circles touching one tangent line (road wheels on a flat bottom run) are all kept.
    """
    return [c for _, c in _wrap(assembly)]


def _normals(loop: list[Circle]) -> list[tuple[float, float]]:
    """Outward unit normal of each tangent span of a clockwise ``loop``, span i from loop[i] to
    loop[i+1]."""
    n = len(loop)
    out = []
    for i in range(n):
        nrm = _outward_normal(loop[i], loop[(i + 1) % n], -1.0)     # clockwise: outside on the left
        if nrm is None:
            raise ValueError(f"circle {i} and circle {(i + 1) % n} of the loop overlap one inside the other")
        out.append(nrm)
    return out


def _span(a: Circle, b: Circle, nrm) -> tuple[tuple[float, float], tuple[float, float], float]:
    """The tangent span from ``a`` to ``b`` of outward normal ``nrm``: its ends and length."""
    nx, nz = nrm
    p = (a.x + a.r * nx, a.z + a.r * nz)
    q = (b.x + b.r * nx, b.z + b.r * nz)
    return p, q, math.hypot(q[0] - p[0], q[1] - p[1])


def _wrap_angle(nrm, nrm2) -> float:
    """Angle the belt wraps on a circle, rad: from the arriving span's normal ``nrm`` to the
    leaving one's ``nrm2``, turning clockwise."""
    (nx, nz), (nx2, nz2) = nrm, nrm2
    ang = math.atan2(-(nx * nz2 - nz * nx2), nx * nx2 + nz * nz2)
    return ang + 2.0 * math.pi if ang < -_TOL else max(ang, 0.0)


def loop_geometry(loop: list[Circle] | list[tuple[float, float, float]]) -> dict:
    """Length and centroid of a belt round ``loop``, circles (x, z, r) in wrap order (clockwise).

    Returns ``length`` (m), ``centroid`` (x, z) (m) of a uniform belt along the path, ``spans``
    (tangent span lengths, m, span i from loop[i] to loop[i+1]), ``directions`` (unit (x, z)
    direction of travel along each span) and ``wrap`` (angle the belt wraps on each circle, rad;
    they add up to 2 pi). The belt's pull on circle i under a tension T is
    T * (directions[i] - directions[i-1]).
    """
    loop = [Circle(*c) for c in loop]
    n = len(loop)
    if n == 1:
        c = loop[0]
        return {"length": 2.0 * math.pi * c.r, "centroid": (c.x, c.z), "spans": [], "directions": [],
                "wrap": [2.0 * math.pi]}
    normals = _normals(loop)
    length = mx = mz = 0.0
    spans, dirs, wraps = [], [], []
    for i in range(n):
        a, b, (nx, nz) = loop[i], loop[(i + 1) % n], normals[i]
        # Tangent span from a to b: a straight piece with its centroid at the middle.
        p, q, span = _span(a, b, normals[i])
        spans.append(span)
        dirs.append(((q[0] - p[0]) / span, (q[1] - p[1]) / span) if span > 0.0 else (nz, -nx))
        length += span
        mx += span * 0.5 * (p[0] + q[0])
        mz += span * 0.5 * (p[1] + q[1])
        # Arc on b from this span's normal to the next one's, turning clockwise.
        ang = _wrap_angle(normals[i], normals[(i + 1) % n])
        wraps.append(ang)
        arc = b.r * ang
        if arc > 0.0:
            h = 0.5 * ang        # mid-arc normal: this span's normal turned clockwise by ang/2
            cx, cz = nx * math.cos(h) + nz * math.sin(h), -nx * math.sin(h) + nz * math.cos(h)
            d = b.r * math.sin(h) / h
            length += arc
            mx += arc * (b.x + d * cx)
            mz += arc * (b.z + d * cz)
    # wraps[i] belongs to loop[i+1]; put it back on its own circle.
    wraps = wraps[-1:] + wraps[:-1]
    return {"length": length, "centroid": (mx / length, mz / length), "spans": spans, "directions": dirs,
            "wrap": wraps, "normals": normals}


def loop_length_moving(loop, k: int, excess=None):
    """A function ``length(x, z)``: the length (m) of the belt round ``loop`` (circles in wrap
    order, as :func:`loop_geometry`) with circle ``k``'s centre moved to (x, z), equal to the bit
    to :func:`loop_geometry`'s. Only the two spans and three arcs that touch circle k change;
    the others are found once, and the pieces are summed in loop_geometry's order, so a root
    find's finite difference of the length (track/segmented/build.py static_tension) sees the
    same rounding at a tenth of the cost. ``excess(r, phi)``: a length each circle adds for its
    wrap phi (a chain's polygon excess, track/segmented/build.py), summed in circle order as
    ``sum`` adds them and added to the belt's."""
    loop = [Circle(*c) for c in loop]
    n = len(loop)
    if n < 3:
        def short(x, z):
            moved = loop[:k] + [Circle(x, z, loop[k].r)] + loop[k + 1:]
            geo = loop_geometry(moved)
            if excess is None:
                return geo["length"]
            return geo["length"] + sum(excess(c.r, phi) for c, phi in zip(moved, geo["wrap"]))
        return short
    normals = _normals(loop)
    # pieces[2 i] is span i, pieces[2 i + 1] the arc on loop[i + 1] after it.
    pieces = []
    for i in range(n):
        pieces += [_span(loop[i], loop[(i + 1) % n], normals[i])[2],
                   loop[(i + 1) % n].r * _wrap_angle(normals[i], normals[(i + 1) % n])]
    extras = None if excess is None else [excess(c.r, _wrap_angle(normals[i - 1], normals[i]))
                                          for i, c in enumerate(loop)]
    before, after = (k - 1) % n, (k + 1) % n
    arcs = [((i + 1) % n, i % n, (i + 1) % n) for i in (k - 2, k - 1, k)]   # (circle, normal in, normal out)

    def length(x, z):
        moved = Circle(x, z, loop[k].r)
        nrm = {before: _outward_normal(loop[before], moved, -1.0), k: _outward_normal(moved, loop[after], -1.0)}
        if None in nrm.values():
            raise ValueError(f"circle {k} of the loop overlaps a neighbour one inside the other")
        circles = {before: loop[before], k: moved, after: loop[after]}
        p = pieces.copy()
        p[2 * before] = _span(loop[before], moved, nrm[before])[2]
        p[2 * k] = _span(moved, loop[after], nrm[k])[2]
        e = None if extras is None else extras.copy()
        for c, i, j in arcs:
            phi = _wrap_angle(nrm.get(i, normals[i]), nrm.get(j, normals[j]))
            p[2 * i + 1] = circles[c].r * phi
            if e is not None:
                e[c] = excess(circles[c].r, phi)
        total = 0.0
        for piece in p:          # in order, as loop_geometry adds them (not sum(): rounding)
            total += piece
        return total if e is None else total + sum(e)

    return length


def belt_pieces(loop) -> tuple[list[tuple], list[float], int, float]:
    """The belt round ``loop`` (circles in wrap order) as :func:`belt_points` walks it: the
    pieces in order, each (start s, length, "span", ((x, z) where it starts, unit direction)) or
    (start s, length, "arc", (circle, angle of its start from the centre)), the arc lengths where
    they end, the piece a point past the last end falls in (rounding), and the belt's length."""
    loop = [Circle(*c) for c in loop]
    g = loop_geometry(loop)
    n = len(loop)
    pieces = []
    acc = 0.0
    for i in range(n):
        a, b = loop[i], loop[(i + 1) % n]
        nx, nz = g["normals"][i]
        p = (a.x + a.r * nx, a.z + a.r * nz)
        pieces.append((acc, g["spans"][i], "span", (p, g["directions"][i])))
        acc += g["spans"][i]
        ang = g["wrap"][(i + 1) % n]
        pieces.append((acc, b.r * ang, "arc", (b, math.atan2(nz, nx))))
        acc += b.r * ang
    ends = [start + length for start, length, _, _ in pieces]
    last = next(i for i, piece in enumerate(pieces) if piece[:2] == pieces[-1][:2])
    return pieces, ends, last, g["length"]


def belt_points(loop, s) -> list[tuple[float, float]]:
    """Points (x, z) at arc lengths ``s`` (m, from the start of the first span) along the belt
    round ``loop`` (circles in wrap order, as :func:`track_loop`); ``s`` wraps round the length.

    The path is :func:`loop_geometry`'s: span i runs from loop[i] to loop[i+1] along their
    external tangent, then the belt wraps clockwise round loop[i+1]. This is the automatic
    chain wrapping of Madsen et al. 2010 (ATV): shoes placed by arc length on the belt.
    """
    pieces, ends, last, length = belt_pieces(loop)
    out = []
    for si in s:
        si = si % length
        # The first piece that ends at or past si.
        start, _, kind, data = pieces[min(bisect.bisect_left(ends, si), last)]
        t = si - start
        if kind == "span":
            (px, pz), (dx, dz) = data
            out.append((px + t * dx, pz + t * dz))
        else:
            c, a0 = data
            a = a0 - t / c.r            # clockwise
            out.append((c.x + c.r * math.cos(a), c.z + c.r * math.sin(a)))
    return out


def chain_wrap(assembly) -> dict:
    """The chain of ``track.shoes`` shoes wrapped round the design-position belt (issue 3's
    segmented track starts from it).

    Returns ``pins``: joint positions (x, z), by equal arc length from where the belt leaves the
    sprocket; ``centres``: each shoe's mid-point between its pins; ``angles``: each shoe's
    rotation about +y (rad) taking the hull's x axis onto the direction pin k -> pin k+1;
    ``stretch``: belt length / (shoes * pitch), below 1 when the chain is longer than the design
    belt (slack the tensioner takes up), above 1 when it is shorter.
    """
    loop = track_loop(assembly)
    g = loop_geometry(loop)
    n = assembly.track.shoes
    pins = belt_points(loop, [k * g["length"] / n for k in range(n)])
    centres, angles = [], []
    for k in range(n):
        (x0, z0), (x1, z1) = pins[k], pins[(k + 1) % n]
        centres.append((0.5 * (x0 + x1), 0.5 * (z0 + z1)))
        angles.append(math.atan2(-(z1 - z0), x1 - x0))
    return {"pins": pins, "centres": centres, "angles": angles,
            "stretch": g["length"] / (n * assembly.track.pitch)}


def track_speed_radius(assembly) -> float:
    """Track speed over sprocket speed, m: a track that does not skip teeth passes N pitches per
    revolution of an N-tooth sprocket, so it runs at omega N p / (2 pi) (a little under omega times
    the pin circle's radius, the chain's polygon). Both track models use it, so one vehicle file
    drives at one speed for one sprocket speed; slip is measured against it.

    Seed 003's eq. 9 takes v_t = omega (r_sprocket + s_track), the track's outer face on the
    sprocket; the library's sprocket radii are their pin circles, so that reference runs 25-31 %
    faster than the chain (farm40: 0.253 m against 0.191 m)."""
    return assembly.track.pitch * assembly.sprocket.teeth / (2.0 * math.pi)


def belt_geometry(assembly) -> dict:
    """The belt the track of ``assembly`` (a ``TrackAssembly``) forms in the design position.

    Returns the keys of :func:`loop_geometry` (``length`` m, ``centroid`` (x, z) m, ``spans``,
    ``directions``, ``wrap``) plus ``loop`` (the circles, as :func:`track_loop`) and ``names``
    ("sprocket", "idler", "roadwheel1", "roller2", ...), both in wrap order. Compare ``length``
    with ``track.shoes * track.pitch``: a consistent vehicle has them within a few percent.
    """
    named = _wrap(assembly)
    out = loop_geometry([c for _, c in named])
    out["loop"] = [c for _, c in named]
    out["names"] = [name for name, _ in named]
    return out


@dataclass(frozen=True)
class MassProperties:
    """Mass and centre of gravity of a whole vehicle in its design position.

    ``total_mass`` in kg; ``cg`` (x, y, z) in m, hull frame; ``bodies`` a tuple of
    (name, mass kg, (x, y, z) m), each body's mass lumped at the point it is counted at.
    """

    total_mass: float
    cg: tuple[float, float, float]
    bodies: tuple[tuple[str, float, tuple[float, float, float]], ...]


def _side_bodies(side: str, a) -> list[tuple[str, float, tuple[float, float, float]]]:
    """One track assembly's bodies, each at the point its mass is counted at (zero masses left out)."""
    y = a.y

    def at(pt):
        return (pt[0], y, pt[1])

    def mid(p, q):
        return (0.5 * (p[0] + q[0]), y, 0.5 * (p[1] + q[1]))

    out = [(f"{side}.sprocket", a.sprocket.mass, at(a.sprocket.position)),
           (f"{side}.idler", a.idler.mass, at(a.idler.position))]
    mount = a.idler.mount
    if mount.type == "slider":
        out.append((f"{side}.idler_carrier", mount.carrier_mass, at(a.idler.position)))
    else:
        out.append((f"{side}.idler_arm", mount.mass, mid(mount.pivot, a.idler.position)))
    for i, w in enumerate(a.roadwheels, start=1):
        out.append((f"{side}.roadwheel{i}", w.mass, at(w.position)))
        s = w.suspension
        if s.type == "torsion_arm":
            out.append((f"{side}.arm{i}", s.mass, mid(s.pivot, w.position)))
        elif s.type == "linear":
            out.append((f"{side}.unsprung{i}", s.mass, at(w.position)))
    for i, r in enumerate(a.support_rollers, start=1):
        out.append((f"{side}.roller{i}", r.mass, at(r.position)))
    t = a.track
    out.append((f"{side}.track", t.shoes * t.shoe_mass, at(belt_geometry(a)["centroid"])))
    return [b for b in out if b[1] > 0.0]


def _moment(bodies) -> tuple[float, float, float, float]:
    m = sx = sy = sz = 0.0
    for _, mass, (x, y, z) in bodies:
        m += mass
        sx += mass * x
        sy += mass * y
        sz += mass * z
    return m, sx, sy, sz


def mass_properties(vehicle) -> MassProperties:
    """Total mass and cg of ``vehicle`` (a ``Vehicle``): the hull at its cg; per side the sprocket,
    idler, idler carrier (at the idler) or idler arm (midway pivot-idler), road wheels, torsion arms
    (midway pivot-wheel), linear-suspension unsprung masses (at the wheel), support rollers, and
    the shoes (shoes * shoe_mass at the belt centroid, :func:`belt_geometry`, in the track plane).
    """
    h = vehicle.hull
    hull = [("hull", h.mass, tuple(h.cg))]
    left = _side_bodies("left", vehicle.tracks.left)
    right = _side_bodies("right", vehicle.tracks.right)
    # Sum side by side in the same order, so a mirrored vehicle's y moments cancel exactly.
    parts = [_moment(hull), _moment(left), _moment(right)]
    m, sx, sy, sz = (parts[0][k] + (parts[1][k] + parts[2][k]) for k in range(4))
    return MassProperties(total_mass=m, cg=(sx / m, sy / m, sz / m), bodies=tuple(hull + left + right))
