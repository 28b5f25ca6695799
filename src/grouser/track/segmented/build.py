"""Build the segmented track from the spec: the idler's arm or slide as a chassis link whose spring
is the tensioner, the chain wrapped on the design belt (Madsen et al. 2010, ATV's automatic
wrapping), the parameters each chain's kernels read (Model.chain), and the largest stable step.

Defaults for what a vehicle file leaves out, from the loads (each stated where it is computed):
a bushing stretches 1 mm under the design tension (10 % of the vehicle's weight, the pre-tension
Kim et al. report), a road wheel sinks 2 mm into the shoes (its rubber tyre) under twice its
static load, the shoes under a road wheel 1 mm into the ground, damping 0.1 of critical on a bushing
and 0.2 on a contact.

The parked chain's static state in closed form (static_tension, static_geometry: the idler where
the chain's stretch and top-run sag balance the tensioner, the road wheels on their suspensions),
which the massless model takes its pre-tension from (docs/tension.md).
"""
from __future__ import annotations

import bisect
import math

import numpy as np

from scipy.optimize import brentq

from ...spec.derived import belt_geometry, belt_pieces, loop_geometry, loop_length_moving
from ...model import layout as L, segmented as LS
from ...compiler.bodies import Lump
from .hull import upper_hull

DESIGN_TENSION = 0.1       # of the vehicle's weight (Kim et al.: pre-tension about 10 %)
BUSHING_STRETCH = 1e-3     # m under the design tension
CONTACT_SINK = 1e-3        # m under twice the static load (ground)
WHEEL_SINK = 2e-3          # m a road wheel's rubber tyre sinks into the shoes under twice its static load
BUSHING_ZETA = 0.1
CONTACT_ZETA = 0.2
GUIDE_HEIGHT = 0.4      # guide above the inner face, in pitches, where a file leaves it out
TOOTH_PIN_RADIUS = 0.15    # of the pitch, when the spec gives no pin radius


def idler_link(link, a, y, sname):
    """Append the idler's arm (revolute) or slide (prismatic) to ``link`` (the dict of lists
    compile.py fills). The coordinate's "lift" is the tensioner's compression: the suspension
    kernel's preload then pushes the idler out, against the track."""
    idl, mount, ten = a.idler, a.idler.mount, a.idler.tensioner
    c0 = np.array([idl.position[0], y, idl.position[1]])
    if ten.type == "spring":
        k, preload, c = ten.stiffness, ten.preload, ten.damping
    elif ten.type == "constant_force":
        k, preload, c = 0.0, ten.force, ten.damping
    else:
        k, preload, c = ten.stiffness, 0.0, ten.damping
    lump = Lump()
    # The idler spins freely on a frictionless contact: its spin inertia plays no part.
    lump.add(idl.mass, c0, (idl.inertia[0], 0.0, idl.inertia[2]))
    if mount.type == "slider":
        d = np.array([mount.direction[0], 0.0, mount.direction[1]], float)
        d /= np.linalg.norm(d)
        axis = -d                            # compression: against the push
        lump.add(mount.carrier_mass, c0)
        m, com, I0 = lump.body()
        link["type"].append(1)
        link["pivot"].append(c0)
        link["axis"].append(tuple(axis))
        link["S"].append((0.0, 0.0, 0.0, axis[0], axis[1], axis[2]))
        sign, lever = 1.0, 1.0
        unit = "m"
    else:
        p = np.array([mount.pivot[0], y, mount.pivot[1]])
        r = c0 - p
        lever = float(math.hypot(r[0], r[2]))
        lump.add(mount.mass, (p + c0) / 2, mount.inertia)
        m, com, I0 = lump.body()
        sign = _arm_sign(a)
        link["type"].append(0)
        link["pivot"].append(p)
        link["axis"].append((0.0, 1.0, 0.0))
        link["S"].append((0.0, 1.0, 0.0, -p[2], 0.0, p[0]))
        unit = "rad"
    link["mass"].append(m)
    link["com0"].append(com)
    link["I0"].append(I0)
    link["wheel0"].append(c0)
    link["sign"].append(sign)
    # Force along the push at the idler -> joint units (torque at the arm's lever).
    link["k"].append(k * lever ** 2)
    link["c"].append(c * lever ** 2)
    link["preload"].append(preload * lever)
    lo, hi = mount.travel
    link["lo"].append(-hi)
    link["hi"].append(-lo)
    link["name"].append(f"{sname}.tensioner.travel")
    link["coord_unit"].append(unit)
    link["accel"].append(f"{sname}.idler.acc.z")
    link["kind"].append(L.LINK_KIND_IDLER)
    link["lever"].append(lever)
    link["table"].append(list(ten.set_point) if ten.type == "hydraulic" and isinstance(ten.set_point, list)
                         else ([(0.0, float(ten.set_point))] if ten.type == "hydraulic" else None))


def defaults(a, weight, nsides, n_roadwheels):
    """The segmented parameters of side ``a`` with the derived defaults filled in (a dict)."""
    t = a.track
    sg = t.segmented
    m = t.shoe_mass
    # Per track as in the full vehicle: the planar half-vehicle (one side) weighs half, and its
    # chain is the same chain.
    tension = DESIGN_TENSION * weight * 2.0 / nsides
    kb = tension / BUSHING_STRETCH
    loop = belt_geometry(a)
    # Shoes on the ground: the bottom run, between the lowest points of the front and rear wheels.
    wheels = [w.position for w in a.roadwheels]
    bottom = abs(wheels[0][0] - wheels[-1][0]) + 2 * a.roadwheels[0].radius * 0.5
    n_ground = max(2.0, bottom / t.pitch)
    f_wheel = 2.0 * weight / max(1, n_roadwheels)
    kw = f_wheel / WHEEL_SINK / 2.0               # a wheel usually stands on two shoes
    # The ground under a road wheel carries the wheel's load on about two shoes: 1 mm of sink
    # there at twice the static load.
    kg = f_wheel / CONTACT_SINK / 2.0
    ix, iy, iz = (max(v, 1e-6) for v in t.shoe_inertia) if any(t.shoe_inertia) else _plate(m, t)
    kbt = sg.bushing_stiffness or (kb, kb, kb)
    cbt = sg.bushing_damping or tuple(2 * BUSHING_ZETA * math.sqrt(k * m) for k in kbt)
    if sg.rotational_stiffness is not None:
        krt = sg.rotational_stiffness
    else:
        # A pin through the full width: twisting and yawing resisted like the bushing's lateral
        # stiffness at a quarter width; about the pin axis a rubber bushing's small torsion.
        kt = kbt[1] * (t.width / 4) ** 2
        kpin = 0.0 if sg.connection == "pin" else tension * t.pitch
        krt = (kt, kpin, kt)
    if sg.connection == "pin":
        krt = (krt[0], 0.0, krt[2])
    crt = sg.rotational_damping or tuple(2 * BUSHING_ZETA * math.sqrt(k * i) for k, i in zip(krt, (ix, iy, iz)))
    kw = sg.contact_stiffness or kw
    kg = sg.ground_stiffness or kg
    share = weight / (nsides * n_ground)          # a ground shoe's share of the weight
    return dict(share=share, kb=kbt, cb=cbt, kr=krt, cr=crt, kw=kw,
                cw=sg.contact_damping if sg.contact_damping is not None else 2 * CONTACT_ZETA * math.sqrt(kw * m),
                kg=kg, cg=sg.ground_damping if sg.ground_damping is not None else 2 * CONTACT_ZETA * math.sqrt(kg * m),
                inertia=(ix, iy, iz), mass=m, tension=tension, loop=loop)


def _plate(m, t):
    p, w, h = t.pitch, t.width, t.thickness
    return (m * (w * w + h * h) / 12, m * (p * p + h * h) / 12, m * (p * p + w * w) / 12)


def ground_points(t, planar):
    """Ground contact points of one shoe, shoe frame (z outward, at the grouser tips)."""
    sg = t.segmented
    nx, ny = sg.ground_points
    if planar:
        ny = 1
    depth = t.thickness + sg.grouser_height
    xs = [0.0] if nx == 1 else [(-0.5 + (i + 0.5) / nx) * t.pitch * 0.9 for i in range(nx)]
    ys = [0.0] if ny == 1 else [(-0.5 + (j + 0.5) / ny) * t.width for j in range(ny)]
    return [(px, py, depth) for px in xs for py in ys]


def ground_friction_spring(par, sg, npts, mu):
    """(stiffness, damping) of a ground point's tangential spring (contact/friction.py
    elastic_plastic_friction): the point's static share of the weight at the friction limit after
    the stiction displacement. Damped critically for the point's share of the shoe: the spring
    regularizes static friction, and its damping is to stop the shoe oscillating on it. (Damped
    on the massless anchors' time scale instead, ~0.7 of critical for the whole vehicle standing
    on the springs, it was 4 times critical for the shoe and set an explicit step limit below
    what the pins allow: a shoe under a wheel rattled in a limit cycle there.)"""
    mu = max(mu, 0.1)
    kt = mu * par["share"] / npts / sg.stiction_displacement
    return kt, 2.0 * math.sqrt(kt * par["mass"] / npts)


def chain_row(a, par, shoes, first, sprocket_row, wheel_first, wheel_n, planar, settle_rate, mu) -> np.ndarray:
    """One row of Model.chain; ``shoes`` is design_shoes' result."""
    t, sg = a.track, a.track.segmented
    row = np.zeros(LS.CHAIN_NCOL)
    row[LS.CHAIN_FIRST] = first
    row[LS.CHAIN_N] = t.shoes
    row[LS.CHAIN_MASS] = par["mass"]
    row[LS.CHAIN_I:LS.CHAIN_I + 3] = par["inertia"]
    pins, chord = shoes[4], shoes[5]
    # Pins at the wrap's chord: the chain starts unstretched on the design belt and the
    # tensioner's preload then stretches it to the working tension.
    row[LS.CHAIN_HALF_PITCH] = 0.5 * chord
    row[LS.CHAIN_KB:LS.CHAIN_KB + 3] = par["kb"]
    row[LS.CHAIN_CB:LS.CHAIN_CB + 3] = par["cb"]
    row[LS.CHAIN_KR:LS.CHAIN_KR + 3] = par["kr"]
    row[LS.CHAIN_CR:LS.CHAIN_CR + 3] = par["cr"]
    row[LS.CHAIN_THETA0] = sg.zero_torque_angle
    row[LS.CHAIN_PIN_FRICTION] = sg.pin_friction
    row[LS.CHAIN_KW] = par["kw"]
    row[LS.CHAIN_CW] = par["cw"]
    row[LS.CHAIN_DMAX] = sg.full_damping_depth
    row[LS.CHAIN_GUIDE_CLEAR] = sg.guide_clearance
    row[LS.CHAIN_GUIDE_K] = par["kw"]
    row[LS.CHAIN_GUIDE_C] = par["cw"]
    row[LS.CHAIN_GUIDE_H] = sg.guide_height or GUIDE_HEIGHT * t.pitch
    pts = ground_points(t, planar)
    row[LS.CHAIN_KG] = par["kg"] / len(pts)
    row[LS.CHAIN_CG] = par["cg"] / len(pts)
    row[LS.CHAIN_MU] = mu
    row[LS.CHAIN_KT], row[LS.CHAIN_CT] = ground_friction_spring(par, sg, len(pts), mu)
    row[LS.CHAIN_NPT] = len(pts)
    for i, p in enumerate(pts):
        row[LS.CHAIN_PTS + 3 * i:LS.CHAIN_PTS + 3 * i + 3] = p
    sp = a.sprocket
    n = sp.teeth
    pin_r = sg.pin_radius or TOOTH_PIN_RADIUS * t.pitch
    rp = pitch_radius(a)
    arc = rp * 2 * math.pi / n
    row[LS.CHAIN_TEETH] = n
    row[LS.CHAIN_TOOTH_HALF] = max(0.1 * arc, 0.5 * arc - pin_r - sg.tooth_clearance)
    row[LS.CHAIN_TOOTH_ROOT] = rp - 0.3 * t.pitch
    row[LS.CHAIN_TOOTH_TIP] = rp + 0.25 * t.pitch
    row[LS.CHAIN_PITCH_R] = rp
    row[LS.CHAIN_PIN_R] = pin_r
    row[LS.CHAIN_PHASE] = _tooth_phase(pins, sp, rp, n, chord)
    row[LS.CHAIN_SPROCKET] = sprocket_row
    row[LS.CHAIN_REACH] = 0.5 * chord + 1e-3
    row[LS.CHAIN_SETTLE] = settle_rate
    row[LS.CHAIN_WHEEL_FIRST] = wheel_first
    row[LS.CHAIN_WHEEL_N] = wheel_n
    row[LS.CHAIN_WIDTH] = t.width
    row[LS.CHAIN_RIM] = rim_radius(a)
    spans = free_spans(a)
    row[LS.CHAIN_NSPAN] = len(spans)
    for i, (_, (mx, mz)) in enumerate(spans):
        row[LS.CHAIN_SPANS + 2 * i:LS.CHAIN_SPANS + 2 * i + 2] = (mx, mz)
    return row


def free_spans(a):
    """The design belt's straight spans longer than two pitches, as (name, mid-point (x, z)):
    where span tension is read (at the bushing nearest the mid-point)."""
    g = belt_geometry(a)
    names, loop = g["names"], g["loop"]
    out = []
    for i, length in enumerate(g["spans"]):
        if length < 2 * a.track.pitch:
            continue
        c, d = loop[i], g["directions"][i]
        nx, nz = g["normals"][i]
        px, pz = c.x + c.r * nx, c.z + c.r * nz
        out.append((f"{names[i]}_{names[(i + 1) % len(names)]}", (px + 0.5 * length * d[0], pz + 0.5 * length * d[1])))
    return out[:LS.MAX_SPANS]


def _tooth_phase(pins, sp, rp, n, chord):
    """Sprocket angle of a pocket (tooth gap) so that the pins on the sprocket seat in pockets at
    t = 0: the circular mean of the pins' angles modulo the tooth spacing."""
    sx, sz = sp.position
    ss = cs = 0.0
    for px, pz in pins:
        rho = math.hypot(px - sx, pz - sz)
        if abs(rho - rp) < 0.25 * chord:
            beta = math.atan2(-(pz - sz), px - sx)
            ss += math.sin(beta * n)
            cs += math.cos(beta * n)
    return math.atan2(ss, cs) / n if (ss or cs) else 0.0


def pitch_radius(a):
    """Radius of the sprocket's pin circle: pins a pitch apart seated in every tooth gap."""
    return a.track.pitch / (2.0 * math.sin(math.pi / a.sprocket.teeth))


def rim_radius(a):
    """Sprocket rim the shoes' chords rest on: 1 mm inside the chords of pins on the pin circle."""
    r, p = pitch_radius(a), a.track.pitch
    return math.sqrt(r * r - 0.25 * p * p) - 1e-3


def _wrap_loop(a, lift=0.0):
    """The circles the pins wrap, in wrap order: the sprocket's pin circle, and every other wheel
    grown to sqrt(r^2 + (p/2)^2) so that the chords of pins on it rest on the wheel (a polygon
    round a circle) instead of cutting into it; the idler moved by ``lift`` of its tensioner."""
    return _PinLoop(a).loop(lift)


class _PinLoop:
    """_wrap_loop of assembly ``a`` at any lift of the idler, with what the lift leaves alone found
    once: the wrap order (a hull of circles, spec/derived.py), the grown radii, the arm's sense,
    the belt's length less the idler's pieces. The root finds below ask it for hundreds of lifts,
    and each answer is the one _wrap_loop and loop_geometry give, to the bit (static_tension's
    finite difference of the length sees their rounding)."""

    def __init__(self, a):
        g = belt_geometry(a)
        p = a.track.pitch
        self.a, self.names = a, g["names"]
        self.circles = [(c.x, c.z, pitch_radius(a) if name == "sprocket" else math.sqrt(c.r ** 2 + 0.25 * p * p))
                        for name, c in zip(g["names"], g["loop"])]
        self.k = self.names.index("idler") if "idler" in self.names else None
        self.sign = _arm_sign(a, g["centroid"]) if a.idler.mount.type != "slider" else None
        self._length, self._tops = None, {}

    #: A length each circle adds for its wrap, (r, phi) -> m, or None (_FaceLoop's polygon excess).
    excess = None

    def loop(self, lift):
        """The circles (x, z, r), m, in wrap order, the idler at ``lift``."""
        out = list(self.circles)
        if self.k is not None:
            out[self.k] = (*idler_at(self.a, lift, self.sign), self.circles[self.k][2])
        return out

    def length(self, lift):
        """The belt's length round the circles, m, the idler at ``lift``."""
        if self.k is None:
            geo = loop_geometry(self.circles)
            if self.excess is None:
                return geo["length"]
            return geo["length"] + sum(self.excess(r, phi) for (_, _, r), phi in zip(self.circles, geo["wrap"]))
        if self._length is None:
            self._length = loop_length_moving(self.circles, self.k, self.excess)
        return self._length(*idler_at(self.a, lift, self.sign))

    def top_run(self, lift, samples):
        """(x, g, taut, dx, x2): ``samples`` points x from the sprocket's top to the idler's, the
        circles' tops g(x) there (-inf under none), the top run's length pulled taut over them
        (their upper hull), the idler at ``lift`` (top_run_sag); x's steps and (x - x[0])^2."""
        key = (lift, samples)
        if key not in self._tops:
            loop = self.loop(lift)
            (sx, sz, sr), (ix, iz, ir) = loop[self.names.index("sprocket")], loop[self.k]
            x = np.linspace(min(sx, ix), max(sx, ix), samples)
            c = np.array(loop)
            cx, cz, r = c[:, 0:1], c[:, 1:2], c[:, 2:3]
            # Every circle's top over x at once; the highest where several reach.
            d = x - cx
            tops = cz + np.sqrt(np.maximum(r * r - d ** 2, 0.0))
            top = np.maximum.reduce(np.where(np.abs(d) <= r, tops, -np.inf), axis=0)
            top[0] = (sz + sr) if sx < ix else (iz + ir)
            top[-1] = (iz + ir) if sx < ix else (sz + sr)
            dx = np.diff(x)
            self._tops[key] = x, top, _run_length(dx, upper_hull(x, top)), dx, (x - x[0]) ** 2
        return self._tops[key]


def _run_length(dx, z):
    """Length of the polyline through the points (x, z), m, of steps ``dx`` in x."""
    return float(np.hypot(dx, np.diff(z)).sum())


class _FaceLoop(_PinLoop):
    """The parked chain's loop, as _PinLoop's interface reads it: the links rest on each wheel's
    face (a road wheel's, roller's or the idler's tyre, the sprocket's rim), sunk into it by
    ``sinks`` (m, by name), and the pins stand off it at the polygon's corners. Round a wrap
    of angle phi the links are tangent to the face circle rho, so the chain's path is the belt
    round the face circles and, per wheel, the corners' excess polygon_excess(rho, phi, pitch):
    under a road wheel of the bottom run (phi ~ 0) the links lie flat at the tyre, not at the
    pins' circle sqrt(r^2 + p^2/4) the design wrap (_wrap_loop) puts them on (1.2 cm below a
    farm40 wheel). ``a``: the assembly whose wheels the chain wraps (idler at its design);
    ``link``: the links' length between pins, m (default the pitch; stretched, c0 + T / kb)."""

    def __init__(self, a, sinks=None, link=None):
        sinks = sinks or {}
        faced = a.model_copy(update={
            "sprocket": a.sprocket.model_copy(update={"radius": rim_radius(a) - sinks.get("sprocket", 0.0)}),
            "idler": a.idler.model_copy(update={"radius": a.idler.radius - sinks.get("idler", 0.0)}),
            "roadwheels": [w.model_copy(update={"radius": w.radius - sinks.get(f"roadwheel{k + 1}", 0.0)})
                           for k, w in enumerate(a.roadwheels)],
            "support_rollers": [r.model_copy(update={"radius": r.radius - sinks.get(f"roller{k + 1}", 0.0)})
                                for k, r in enumerate(a.support_rollers)]})
        g = belt_geometry(faced)
        self.a, self.names, self.pitch = a, g["names"], link or a.track.pitch
        self.circles = [(c.x, c.z, c.r) for c in g["loop"]]
        self.k = self.names.index("idler") if "idler" in self.names else None
        self.sign = _arm_sign(a, g["centroid"]) if a.idler.mount.type != "slider" else None
        self._length, self._tops = None, {}

    def excess(self, rho, phi):
        """The chain's path round the faces: the belt's round the face circles plus, per wheel,
        its corners' polygon_excess."""
        return polygon_excess(rho, phi, self.pitch)


def face_loop(b):
    """(names, circles): the wheels of assembly ``b`` whose faces the parked chain's links rest
    on, in wrap order, and their face circles (x, z, rho), m (_FaceLoop, without the contacts'
    sink): where the spans run, tangent to the faces, and so which way the tension pulls."""
    loop = _FaceLoop(b)
    return list(loop.names), loop.loop(0.0)


def polygon_excess(rho, phi, pitch):
    """How much longer, m, a chain of links ``pitch`` long is round a wrap of ``phi`` rad on a
    face circle of radius ``rho`` than the belt's arc rho phi: the links lie tangent to the face
    and turn at the pins. Each pin turns them by 2 atan(p / 2 rho) and adds p - rho times that;
    a wrap of less than one such turn (an end road wheel's ramp) is one corner,
    rho (2 tan(phi / 2) - phi)."""
    turn = 2.0 * math.atan(pitch / (2.0 * rho))
    if phi <= turn:
        return rho * (2.0 * math.tan(0.5 * phi) - phi)
    return phi * (pitch / turn - rho)


def idler_at(a, lift, sign=None):
    """Idler centre (x, z) with its tensioner compressed by ``lift`` (m on a slide, rad on an
    arm; negative: pushed out), as the link of idler_link moves it (``sign``: _arm_sign's, found
    when not given)."""
    idl, mount = a.idler, a.idler.mount
    x0, z0 = idl.position
    if mount.type == "slider":
        dx, dz = mount.direction
        n = math.hypot(dx, dz)
        return x0 - lift * dx / n, z0 - lift * dz / n
    px, pz = mount.pivot
    sign = _arm_sign(a) if sign is None else sign
    q = lift / sign
    rx, rz = x0 - px, z0 - pz
    c, s = math.cos(q), math.sin(q)
    return px + c * rx + s * rz, pz - s * rx + c * rz


def _arm_sign(a, centroid=None):
    """+1 if a positive rotation of the idler arm about +y compresses the tensioner (``centroid``:
    the belt's, belt_geometry's, found when not given)."""
    idl, mount = a.idler, a.idler.mount
    rx, rz = idl.position[0] - mount.pivot[0], idl.position[1] - mount.pivot[1]
    cx, cz = belt_geometry(a)["centroid"] if centroid is None else centroid
    # A positive rotation moves the idler along (r_z, -r_x); the tensioner pushes it away from
    # the belt's centroid.
    return -1.0 if rz * (idl.position[0] - cx) - rx * (idl.position[1] - cz) > 0 else 1.0


def tensioned_lift(a):
    """The idler's tensioner compression at which the chain, every link at its pitch, closes
    round the belt: where ATV's automatic wrapping puts the idler before the preload acts."""
    p = a.track.pitch
    lo, hi = a.idler.mount.travel
    length = _PinLoop(a).length
    _, c = chain_pins(a)
    target = length(0.0) * p / c
    l0, l1 = 0.0, 0.01 * (hi - lo)
    f0, f1 = length(l0) - target, length(l1) - target
    for _ in range(20):
        if abs(f1) < 1e-7 or f1 == f0:
            break
        l0, l1, f0 = l1, l1 - f1 * (l1 - l0) / (f1 - f0), f1
        f1 = length(l1) - target
    # Inside the travel (compression from -hi to -lo); beyond it the tensioner rests on its stop.
    return min(max(l1, -hi), -lo)


def tensioner_push(a, lift):
    """The tension adjuster's force along its push at the idler, N, at compression ``lift`` (m on
    a slide, rad on an arm), as chassis/suspension.py link_force gives it on idler_link's row at
    rest: a spring's preload + k times the compression at the idler, a constant force, or a
    hydraulic cylinder's set-point at t = 0 + its oil column's stiffness. The travel's stops are
    left out (static_tension keeps the idler inside the travel)."""
    ten, mount = a.idler.tensioner, a.idler.mount
    lever = 1.0 if mount.type == "slider" else math.hypot(a.idler.position[0] - mount.pivot[0],
                                                           a.idler.position[1] - mount.pivot[1])
    if ten.type == "spring":
        f0, k = ten.preload, ten.stiffness
    elif ten.type == "constant_force":
        f0, k = ten.force, 0.0
    else:
        sp = ten.set_point
        f0, k = (float(sp) if not isinstance(sp, list) else float(np.interp(0.0, *zip(*sp)))), ten.stiffness
    return f0 + k * lever * lift


def top_run_sag(a, lift, tension, g=9.81, samples=801, wrap=None):
    """How much longer the chain's top run is, m, sagging under its own weight at tension
    ``tension`` onto the circles below it (support rollers, road wheels' tops, the sprocket and
    idler), than the straight spans of the loop ``wrap`` (a's _PinLoop by default) with the idler
    at ``lift``.

    A shallow chain of weight w per metre at horizontal tension H minimises the integral of
    H z'^2 / 2 + w z over the top run (from the sprocket's top to the idler's), z above the
    circles' tops g(x): then H z'' = w - (contact force), so u = z - w x^2 / (2 H) is linear where
    the chain hangs free and concave where it rests, the least concave majorant of
    g - w x^2 / (2 H) (an upper hull). With no road wheels reaching up and rollers close
    together this is a parabola's w^2 S^3 / (24 H^2) per span; on the M113, which has no return
    rollers, the top run lies on road wheels 3 and 4. ``wrap``: a's _PinLoop or _FaceLoop,
    where the caller holds one."""
    wrap = _PinLoop(a) if wrap is None else wrap
    x, top, taut, dx, x2 = wrap.top_run(lift, samples)
    bow = a.track.shoe_mass * g / a.track.pitch / (2.0 * tension) * x2
    return _run_length(dx, upper_hull(x, top - bow) + bow) - taut


def _beam_top_run(a, wrap, lift, tension, g, ei):
    """(x, z, f, top) of the top run as a beam under tension, one node a shoe: the shoes'
    heights z (m) at x from the idler's top to the sprocket's, over the circles' tops ``top``,
    and the upward force f (N) on each from the circle under it. The shoes minimise
    sum ei / 2 z''^2 + tension / 2 z'^2 + w z dx with z >= top, the run's ends clamped where the
    chain leaves the sprocket and idler (on their circles a node beyond); a quadratic programme
    of a few dozen unknowns, solved by active sets. Stiff bushings carry the chain past a wheel
    a string would rest on: the M113's top run lies on road wheels 3 and 4, not 2 and 5
    (measured on the segmented chain, about 0.8 and 0.2 kN)."""
    loop = wrap.loop(lift)
    (sx, sz, sr), (ix, iz, ir) = loop[wrap.names.index("sprocket")], loop[wrap.k]
    (x0, z0, r0), (x1, z1, r1) = ((sx, sz, sr), (ix, iz, ir)) if sx < ix else ((ix, iz, ir), (sx, sz, sr))
    n = max(8, int(round((x1 - x0) / a.track.pitch)))
    h = (x1 - x0) / n
    x = x0 + h * np.arange(-1, n + 2)               # a node beyond each end, on its circle
    c = np.array(loop)
    d = x[None, :] - c[:, 0:1]
    tops = np.where(np.abs(d) <= c[:, 2:3], c[:, 1:2] + np.sqrt(np.maximum(c[:, 2:3] ** 2 - d ** 2, 0.0)), -np.inf)
    top = tops.max(axis=0)
    top[1], top[-2] = z0 + r0, z1 + r1
    top[0] = z0 + math.sqrt(max(r0 * r0 - h * h, 0.0))
    top[-1] = z1 + math.sqrt(max(r1 * r1 - h * h, 0.0))
    w = a.track.shoe_mass * g / a.track.pitch
    m = n + 3
    # Second and first differences over all nodes; the free ones are 2 .. m - 3.
    D2 = np.zeros((m - 2, m))
    for j in range(m - 2):
        D2[j, j:j + 3] = (1.0, -2.0, 1.0)
    D1 = np.zeros((m - 3, m))
    for j in range(m - 3):
        D1[j, j + 1:j + 3] = (-1.0, 1.0)
    H = ei / h ** 3 * D2.T @ D2 + tension / h * D1.T @ D1
    free = np.arange(2, m - 2)
    fixed = np.array([0, 1, m - 2, m - 1])
    A = H[np.ix_(free, free)]
    b = -w * h - H[np.ix_(free, fixed)] @ top[fixed]
    gf = top[free]
    active = np.zeros(len(free), bool)
    z = np.linalg.solve(A, b)
    for _ in range(4 * len(free)):
        low = z < gf - 1e-12
        if low.any():
            active |= low
        else:
            lam = A @ z - b                          # the obstacle's push on each resting node
            if not active.any() or lam[active].min() >= -1e-9 * w * h:
                break
            active[np.flatnonzero(active)[np.argmin(lam[active])]] = False
        idle = ~active
        z = gf.copy()
        if idle.any():
            z[idle] = np.linalg.solve(A[np.ix_(idle, idle)], b[idle] - A[np.ix_(idle, active)] @ gf[active])
    f = np.where(active, A @ z - b, 0.0)
    zs = top.copy()
    zs[free] = z
    fs = np.zeros(m)
    fs[free] = f
    return x[1:-1], zs[1:-1], fs[1:-1], top[1:-1]


def top_run_contacts(a, lift, tension, g=9.81, samples=801, wrap=None, ei=0.0):
    """{circle name: N} the upward force each circle under the top run (road wheels' tops, rollers)
    carries of the top run sagging at ``tension`` (top_run_sag's profile z, the idler at
    ``lift``): where the chain rests, H z'' = w - (contact force) per metre, so a circle carries
    the weight w of the chain on it less the tension's H times the turn of the chain's slope over
    it (with bending stiffness ``ei``: _beam_top_run's forces). The sprocket's and idler's own
    share (the run's ends) is left out: they are the hull's."""
    wrap = _FaceLoop(a) if wrap is None else wrap
    loop = wrap.loop(lift)
    if ei > 0.0:
        x, z, f, top = _beam_top_run(a, wrap, lift, tension, g, ei)
        resting = np.flatnonzero(f > 0.0)
    else:
        x, top, _, dx, x2 = wrap.top_run(lift, samples)
        w = a.track.shoe_mass * g / a.track.pitch
        bow = w / (2.0 * tension) * x2
        z = upper_hull(x, top - bow) + bow
        slope = np.diff(z) / dx
        f = np.zeros_like(x)
        f[1:-1] = w * 0.5 * (dx[1:] + dx[:-1]) - tension * np.diff(slope)
        resting = np.nonzero(z[1:-1] - top[1:-1] < 1e-9)[0] + 1
    out = {}
    for i in resting:
        # The circle whose top the chain rests on there: the highest over x.
        k = max(range(len(loop)), key=lambda j: _top_at(loop[j], x[i]))
        name = wrap.names[k]
        if name not in ("sprocket", "idler"):
            out[name] = out.get(name, 0.0) + float(f[i])
    return out


def _top_at(c, x):
    cx, cz, r = c
    return cz + math.sqrt(r * r - (x - cx) ** 2) if abs(x - cx) <= r else -math.inf


def chain_on_wheels(a, lift, tension, g=9.81, wrap=None, ei=0.0):
    """{road wheel name: N} the chain's weight that reaches the ground through each road wheel
    rather than through the hull, parked: the bottom run from the first road wheel to the last,
    each wheel the stretch nearer it than any other; the end wheels also the chain wrapped on
    them and half of the ramp up to the sprocket or idler (a shallow span's weight splits evenly
    between its ends); and what the sagging top run rests on a wheel (top_run_contacts, where a
    road wheel reaches up to the top run: the M113). The rest (the top run on the sprocket,
    idler and rollers) is the hull's."""
    wrap = _FaceLoop(a) if wrap is None else wrap
    loop = wrap.loop(lift)
    geo = loop_geometry(loop)
    names = wrap.names
    w = a.track.shoe_mass * g / a.track.pitch
    xs = np.array([rw.position[0] for rw in a.roadwheels])
    order = np.argsort(xs)
    cuts = np.concatenate([[xs[order[0]]], 0.5 * (xs[order[1:]] + xs[order[:-1]]), [xs[order[-1]]]])
    out = {f"roadwheel{k + 1}": 0.0 for k in range(len(xs))}
    for j, k in enumerate(order):
        out[f"roadwheel{k + 1}"] = w * (cuts[j + 1] - cuts[j])
    for i, name in enumerate(names):
        if name not in out:
            continue
        # Span i leaves circle i, span i - 1 arrives; a ramp's other end is not a road wheel.
        for span, other in ((i, (i + 1) % len(names)), (i - 1, i - 1)):
            if not names[other].startswith("roadwheel"):
                out[name] += w * (0.5 * geo["spans"][span] + geo["wrap"][i] * loop[i][2])
    if tension > 0.0:
        for name, f in top_run_contacts(a, lift, tension, g, wrap=wrap, ei=ei).items():
            if name in out:
                out[name] += f
    return out


def static_tension(a, kb, g=9.81, loop_of=None, q0=None, sinks=None, link=None, guess=None):
    """The chain's static tension T, N, and the idler's compression (tensioned_lift's units) where
    the chain's stretch balances the tensioner, parked: the state a segmented run settles in, in
    closed form, so the massless model can take its pre-tension from it without a simulation.

    The chain's N links close at chord c0 with the idler at tensioned_lift q0 (c0 the pitch off
    the stops). The tensioner pushes the idler to q; the chain pulls it back along the push by
    T (-dL/dq) (virtual work: T (d_out - d_in) projected on the push), so
    T(q) = tensioner_push(q) / (-dL/dq) (per radian over the lever on an arm), L(q) the chain's
    path round the wheels' faces (_FaceLoop, the links sunk ``sinks`` m into them, ``link`` m
    long between pins: stretched, c0 + T / kb at the T of static_geometry's last round). The N
    bushings (``kb`` N/m along the chain, in series) are then N (c0 + T / kb) long and must fill
    L(q) plus the top run's sag at T (top_run_sag). One equation in q, monotone, solved by
    brentq inside the travel; on a stop, the tension that fills the loop there. Leaves out
    the friction along the chain (the spans' tensions differ a little from T) and the arms'
    deflection (the road wheels at their design positions) unless ``loop_of`` gives the
    assembly whose wheels the chain wraps (static_geometry's). ``guess``: a compression near the
    answer (static_geometry's round before), where the search for the root starts."""
    lo, hi = a.idler.mount.travel
    q_lo, q_hi = -hi, -lo                          # compression limits of the link
    q0 = tensioned_lift(a) if q0 is None else q0
    c0 = a.track.pitch if q_lo < q0 < q_hi else chain_pins(a, lift=q0)[1]
    l0 = a.track.shoes * c0
    b = a if loop_of is None else loop_of
    wrap = _FaceLoop(b, sinks, link)
    length = wrap.length
    h = 1e-6 * (hi - lo)
    mount = a.idler.mount
    lever = 1.0 if mount.type == "slider" else math.hypot(a.idler.position[0] - mount.pivot[0],
                                                           a.idler.position[1] - mount.pivot[1])

    def gap(q, t):
        """Loop with its sag less the stretched chain, m: > 0 where the chain is too short."""
        return length(q) + top_run_sag(b, q, t, g, wrap=wrap) - l0 * (1.0 + t / (kb * c0))

    def tension_at(q):
        return tensioner_push(a, q) * lever / -((length(q + h) - length(q - h)) / (2 * h))

    balances = {}

    def balance(q):
        """gap at the tension the tensioner holds the idler at ``q`` with: falls with q."""
        if q not in balances:
            balances[q] = gap(q, tension_at(q))
        return balances[q]

    def on_stop(q):
        # gap falls with t (more stretch, less sag); found in log t, to 1e-13 of t, as a
        # superlinear bracketing solve (some 10 evaluations where halvings took 100).
        u = brentq(lambda u: gap(q, math.exp(u)), math.log(1e-6 * kb * c0), math.log(1e3 * kb * c0),
                   xtol=1e-13, rtol=4.0 * np.finfo(float).eps)
        return math.exp(u), q

    # Where the adjuster pushes out at all (a spring may pull the idler in near its stop).
    q_min = q_lo
    if tensioner_push(a, q_lo) <= 0.0:
        if tensioner_push(a, q_hi) <= 0.0:
            return 0.0, q_hi
        # Its zero (the push is linear in q: a step or two), then as far on as it takes to push.
        step = 1e-12 * (q_hi - q_lo)
        q_min = brentq(lambda q: tensioner_push(a, q), q_lo, q_hi, xtol=step)
        while tensioner_push(a, q_min) <= 0.0:
            q_min += step
    # To 1e-10 of the travel: the balance's own rounding (T's finite difference) leaves q
    # uncertain by ~1e-10 m (its sign is random closer than that), so finer steps, as 50 halvings
    # took, only choose a point in that noise (1e-12: twice the evaluations, T as far off).
    tol = dict(xtol=1e-10 * (q_hi - q_min), rtol=4.0 * np.finfo(float).eps)
    bracket = _bracket(balance, guess, q_min, q_hi) if guess is not None else None
    if bracket is None:
        if q_min == q_lo and balance(q_lo) < 0.0:
            return on_stop(q_lo)                   # pushed out onto its stop
        if balance(q_hi) > 0.0:
            return on_stop(q_hi)                   # pushed in onto its stop
        bracket = q_min, q_hi
    q = brentq(balance, *bracket, **tol)
    return tension_at(q), q


def _bracket(f, guess, lo, hi, step=1e-4, tries=12):
    """(a, b) inside (lo, hi) with f(a) > 0 > f(b), f falling, searched from ``guess``: a first
    step of ``step`` of the interval downhill, then secant steps through the last two points
    carried a fifth past the root they aim at (doubling the last step where the slope misleads);
    None if the search leaves (lo, hi) or takes more than ``tries`` evaluations. Inside the
    interval the root is no stop's: f(lo) >= f(a) > 0 > f(b) >= f(hi)."""
    if not lo < guess < hi:
        return None
    x0, f0 = guess, f(guess)
    d = step * (hi - lo) * (1.0 if f0 > 0.0 else -1.0)
    x1 = x0 + d
    for _ in range(tries):
        if not lo < x1 < hi:
            return None
        f1 = f(x1)
        if (f1 > 0.0) != (f0 > 0.0):
            return (x0, x1) if x0 < x1 else (x1, x0)
        slope = (f1 - f0) / (x1 - x0)
        jump = -1.2 * f1 / slope if slope < 0.0 else 0.0
        # Onwards, away from x0: at least as far as the last step, at most 16 times it.
        last = x1 - x0
        jump = math.copysign(min(max(abs(jump), abs(last)), 16.0 * abs(last)), last)
        x0, f0, x1 = x1, f1, x1 + jump
    return None


def wheel_static_position(w, load):
    """Road wheel ``w``'s centre (x, z) with its suspension carrying ``load`` N upwards at the
    wheel, parked: a torsion arm turned until preload + k lift = load times the arm's horizontal
    lever, a slide lifted by (load - preload) / k, each inside its travel; a rigid wheel stays."""
    sus = w.suspension
    x0, z0 = w.position
    if sus.type == "rigid":
        return x0, z0
    if sus.type == "linear":
        lift = min(max((load - sus.preload) / sus.stiffness, sus.travel[0]), sus.travel[1]) if sus.stiffness else 0.0
        return x0, z0 + lift
    px, pz = sus.pivot
    rx, rz = x0 - px, z0 - pz
    sense = 1.0 if rx > 0.0 else -1.0              # the sense of turning about the pivot that lifts the wheel

    def at(q):
        c, s_ = math.cos(sense * q), math.sin(sense * q)
        return px + rx * c - rz * s_, pz + rx * s_ + rz * c

    lift = 0.0
    for _ in range(30):                            # the lever shortens as the arm turns
        x, _ = at(lift)
        last, lift = lift, (load * abs(x - px) - sus.preload) / sus.stiffness if sus.stiffness else 0.0
        lift = min(max(lift, sus.travel[0]), sus.travel[1])
        if lift == last:                           # a fixed point: the rounds left repeat it
            break
    return at(lift)


def _wheel_rate(w):
    """(rate N/m, force at the design position N) of road wheel ``w``'s suspension, vertical at
    the wheel: an arm's torsion over its horizontal lever squared, a slide's spring; rigid: None."""
    sus = w.suspension
    if sus.type == "rigid":
        return None
    if sus.type == "linear":
        return sus.stiffness, sus.preload
    lx = abs(w.position[0] - sus.pivot[0])
    return sus.stiffness / lx ** 2, sus.preload / lx


def _unsprung_mass(w):
    """The mass of road wheel ``w`` and its suspension that rests on the ground at the wheel, kg,
    not through its spring: the wheel, and of a torsion arm (its mass midway from the pivot,
    compiler/bodies.py add_link) the half its horizontal lever puts at the wheel; a slide's
    unsprung mass."""
    sus = w.suspension
    if sus.type == "rigid":
        return w.mass
    return w.mass + (0.5 * sus.mass if sus.type == "torsion_arm" else sus.mass)


def _ground_loads(a, weight, cg_x, direct):
    """Each road wheel's ground load, N, parked: the hull heaving and pitching on the wheels'
    linearised rates (_wheel_rate) until the loads carry ``weight`` with no moment about the cg
    at ``cg_x``. ``direct`` (N, down) is what reaches the ground at a wheel without passing its
    suspension (the unsprung weight, the chain resting on it, less the belt's lift on the
    wheel): a wheel's ground load is its suspension's force plus that. Rigid wheels (statically
    indeterminate): an equal share each."""
    rates = [_wheel_rate(w) for w in a.roadwheels]
    n = len(rates)
    if any(r is None for r in rates):
        return [weight / n] * n
    d = np.array([w.position[0] - cg_x for w in a.roadwheels])
    k = np.array([r[0] for r in rates])
    s0 = np.array([r[1] for r in rates]) + np.asarray(direct)
    # Ground load G = s0 + k (h + theta d): sum G = weight, sum G d = 0.
    A = np.array([[k.sum(), (k * d).sum()], [(k * d).sum(), (k * d * d).sum()]])
    h, th = np.linalg.solve(A, [weight - s0.sum(), -(s0 * d).sum()])
    return list(s0 + k * (h + th * d))


def static_geometry(a, kb, weight, cg_x, g=9.81, iterations=5, kw=None, ei=0.0, out=None):
    """The parked side: (T, q, b), the chain's static tension, the idler's compression and the
    assembly ``b`` with its road wheels and idler where they settle. The road wheels carry the
    side's ``weight`` N (cg at ``cg_x``, _ground_loads); each one's suspension carries its ground
    load less what reaches the ground at the wheel directly (its unsprung weight, the chain
    resting on it: chain_on_wheels) plus the belt's lift T (d_out - d_in) on it
    (wheel_static_position); the chain's tension follows from the tensioner round that loop
    (static_tension), the links sunk into the wheels' faces at ``kw`` N/m a shoe (contact_sinks;
    None: not at all); a few rounds of the two converge. ``ei``: the chain's bending stiffness
    (bending_stiffness), with which the top run rests on the road wheels (top_run_contacts);
    ``out``: a dict that receives chain_on_wheels' loads at the state returned ("on_wheels")."""
    wheels_at = a
    q0 = tensioned_lift(a)
    tension, q, sinks, guess = 0.0, q0, {}, None
    unsprung = [_unsprung_mass(w) * g for w in a.roadwheels]
    for _ in range(iterations):
        g_ = belt_geometry(wheels_at)
        names, dirs = g_["names"], g_["directions"]
        link = a.track.pitch + tension / kb
        on_wheels = chain_on_wheels(wheels_at, q, tension, g, wrap=_FaceLoop(wheels_at, sinks, link), ei=ei)
        pulls, direct = [], []
        for k in range(len(a.roadwheels)):
            name = f"roadwheel{k + 1}"
            i = names.index(name) if name in names else None
            pulls.append(0.0 if i is None else tension * (dirs[i][1] - dirs[i - 1][1]))
            direct.append(unsprung[k] + on_wheels.get(name, 0.0) - pulls[-1])
        loads = _ground_loads(a, weight, cg_x, direct)
        sprung = [f - d for f, d in zip(loads, direct)]
        wheels = [w.model_copy(update={"position": wheel_static_position(w, f)}) for w, f in zip(a.roadwheels, sprung)]
        wheels_at = a.model_copy(update={"roadwheels": wheels})
        if kw:
            sinks = contact_sinks(a, tension, [f + m for f, m in zip(sprung, unsprung)], kw)
        tension, q = static_tension(a, kb, g, loop_of=wheels_at, q0=q0, sinks=sinks, link=link, guess=guess)
        guess = q
    b = wheels_at.model_copy(update={"idler": a.idler.model_copy(update={"position": idler_at(a, q)})})
    if out is not None:
        # What the chain puts on each road wheel at the state returned (the massless model's).
        link = a.track.pitch + tension / kb
        out["on_wheels"] = chain_on_wheels(wheels_at, q, tension, g, wrap=_FaceLoop(wheels_at, sinks, link), ei=ei)
    return tension, q, b


def contact_sinks(a, tension, wheel_loads, kw):
    """{wheel name: m} how far the links sink into each wheel's face, parked, on the contact's
    penalty stiffness ``kw`` N/m a shoe (Madsen et al. 2010, eq. 5.1): a road wheel stands on two
    shoes with ``wheel_loads`` N (its suspension's force and unsprung weight); round the
    sprocket's rim and the idler the tension ``tension`` presses each link on with T p / rho."""
    p = a.track.pitch
    out = {f"roadwheel{k + 1}": f / (2.0 * kw) for k, f in enumerate(wheel_loads)}
    out["sprocket"] = tension * p / (rim_radius(a) * kw)
    out["idler"] = tension * p / (a.idler.radius * kw)
    return out


def parked(a, weight, nsides, n_roadwheels, cg_x, g=9.81):
    """(T, q, b, kb, cb) of side ``a`` parked: static_geometry's tension, idler compression and
    assembly with the side's share of ``weight`` (the vehicle's, on ``nsides`` sides and
    ``n_roadwheels`` road wheels, cg at ``cg_x``), and the bushing's stretch stiffness and damping
    along the chain (defaults) it was computed with, as are the contacts' sink and the chain's
    bending stiffness (bending_stiffness). Memoised: the closed form costs some 50 ms a side
    (a pin walk and five root finds of some eight chain lengths and top-run sags each), and a
    process builds a vehicle again and again (studies' nominal runs, the tests, Simulation after
    simulate, the massless and band models)."""
    key = (a.model_dump_json(exclude={"y"}), weight, nsides, n_roadwheels, cg_x, g)
    if key not in _PARKED:
        par = defaults(a, weight, nsides, n_roadwheels)
        kb, cb = par["kb"][0], par["cb"][0]
        out = {}
        tension, q, static = static_geometry(a, kb, weight / nsides, cg_x, g, kw=par["kw"],
                                             ei=bending_stiffness(a, par), out=out)
        _PARKED[key] = tension, q, static, kb, cb
        _ON_WHEELS[key] = out["on_wheels"]
    return _PARKED[key]


def parked_on_wheels(a, weight, nsides, n_roadwheels, cg_x, g=9.81):
    """{road wheel name: N} the chain's weight on each road wheel of side ``a`` parked
    (chain_on_wheels at parked's state; the same arguments)."""
    parked(a, weight, nsides, n_roadwheels, cg_x, g)
    return _ON_WHEELS[(a.model_dump_json(exclude={"y"}), weight, nsides, n_roadwheels, cg_x, g)]


def bending_stiffness(a, par):
    """The chain's bending stiffness as a beam, N m^2: its bushings' stiffness about the pin (a
    link turning by theta against its neighbour takes k theta; ``par``: defaults') times the
    pitch, so a chain bent to curvature 1/rho carries k p / rho. A pin chain: 0."""
    return par["kr"][1] * a.track.pitch


_PARKED: dict = {}
_ON_WHEELS: dict = {}


def chain_pins(a, offset=0.0, samples=20000, lift=0.0):
    """Pin positions (x, z) of the chain wrapped on the belt (Madsen et al. 2010: ATV's automatic
    wrapping), every link the same chord, the chain closing on itself: walk the belt from
    ``offset`` (m of arc length past where it leaves the sprocket) pin by pin at chord c, with c
    chosen (secant iteration) so the last pin lands back on the first."""
    loop = _wrap_loop(a, lift)
    length = loop_geometry(loop)["length"]
    n = a.track.shoes
    s = np.linspace(0.0, length, samples + 1)
    belt = _SampledBelt(s, _belt_points(loop, s), length)

    def walk(c):
        si = [offset]
        for _ in range(n):
            si.append(belt.next_pin(si[-1], c))
        return si

    c0, c1 = length / n * 0.99, length / n
    f0 = walk(c0)[-1] - offset - length
    for _ in range(30):
        si = walk(c1)
        f1 = si[-1] - offset - length
        if abs(f1) < 1e-9 or f1 == f0:
            break
        c0, c1, f0 = c1, c1 - f1 * (c1 - c0) / (f1 - f0), f1
    else:
        si = walk(c1)
    return [belt.at(v) for v in si[:n]], c1


def _belt_points(loop, s):
    """spec/derived.py belt_points(loop, s) as an array (len(s), 2), to the bit: the same
    products and sums per point, and numpy's cosine and sine, which are the C library's, as
    math's are (test_fast_wrap.py holds them to it)."""
    pieces, ends, last, length = belt_pieces(loop)
    s = s % length
    k = np.minimum(np.searchsorted(np.array(ends), s, side="left"), last)
    t = s - np.array([p[0] for p in pieces])[k]
    # Per piece: a span's start and direction, or an arc's centre, radius and starting angle.
    span = [(*p0, *d) if kind == "span" else (0.0, 0.0, 0.0, 0.0) for _, _, kind, (p0, d) in pieces]
    arc = [(c.x, c.z, c.r, a0) if kind == "arc" else (0.0, 0.0, 1.0, 0.0) for _, _, kind, (c, a0) in pieces]
    px, pz, dx, dz = np.array(span)[k].T
    out = np.stack([px + t * dx, pz + t * dz], axis=1)
    on_arc = np.array([p[2] == "arc" for p in pieces])[k]
    cx, cz, r, a0 = np.array(arc)[k[on_arc]].T
    a = a0 - t[on_arc] / r            # clockwise
    out[on_arc] = np.stack([cx + r * np.cos(a), cz + r * np.sin(a)], axis=1)
    return out


class _SampledBelt:
    """The belt sampled at arc lengths ``s`` (increasing, from 0 to ``length``) in the points
    ``pts`` (len(s), 2) and read between the samples as np.interp reads each column, to the bit
    (the same slopes, products and sums), in plain Python floats: chain_pins' walk asks for one
    point at a time, and np.interp on a scalar costs ten times as much."""

    GUARD = 1e-12      # m: a bisection point this close to the crossing is decided by evaluation

    def __init__(self, s, pts, length):
        self.s, self.x, self.z = s.tolist(), pts[:, 0].tolist(), pts[:, 1].tolist()
        ds = np.diff(s)
        self.kx, self.kz = (np.diff(pts[:, 0]) / ds).tolist(), (np.diff(pts[:, 1]) / ds).tolist()
        self.length, self.last, self.ds = length, len(self.s) - 1, float(ds.min())

    def segment(self, si):
        """(sample interval j, si wrapped round the belt)."""
        si = si % self.length
        return bisect.bisect_right(self.s, si) - 1, si

    def at(self, si):
        """The point (x, z) at arc length ``si`` (m, wrapping round the belt)."""
        si = si % self.length
        j = bisect.bisect_right(self.s, si) - 1
        if j >= self.last or self.s[j] == si:       # np.interp takes a sample's own value there
            j = min(j, self.last)
            return self.x[j], self.z[j]
        d = si - self.s[j]
        return self.kx[j] * d + self.x[j], self.kz[j] * d + self.z[j]

    def next_pin(self, s0, c):
        """Arc length of the next pin, a chord ``c`` on from the pin at ``s0``: 40 halvings of
        [s0 + c/2, s0 + 3c/2] keeping the points nearer than c below. Once both ends are points
        it measured on one sampled segment, the crossing r there is a quadratic's root, and a
        point further than GUARD from r (rounding moves it ~1e-16 m) is below it exactly when
        nearer than c: the same halvings at a third of the evaluations."""
        at, guard = self.at, self.GUARD
        px, pz = at(s0)
        lo, hi = s0 + 0.5 * c, s0 + 1.5 * c
        measured, r = [False, False], None
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            if r is not None and abs(mid - r) > guard:
                below = mid < r
            else:
                qx, qz = at(mid)
                below = math.hypot(qx - px, qz - pz) < c
                measured[not below] = True
            if below:
                lo = mid
            else:
                hi = mid
            if r is None and hi - lo < self.ds and measured[0] and measured[1]:
                r = self._crossing(lo, hi, px, pz, c)
        return 0.5 * (lo + hi)

    def _crossing(self, lo, hi, px, pz, c):
        """Where the segment holding ``lo`` and ``hi`` leaves the circle of radius ``c`` round
        (px, pz), as an arc length on lo's turn of the belt; None unless they share a segment."""
        (j, wrapped), (j_hi, _) = self.segment(lo), self.segment(hi)
        if j != j_hi or j >= self.last:
            return None
        # |X(s_j) + k d - P|^2 = c^2 in d = s - s_j: A d^2 + 2 B d + C = 0, the larger root.
        ax, az, kx, kz = self.x[j] - px, self.z[j] - pz, self.kx[j], self.kz[j]
        A, B, C = kx * kx + kz * kz, ax * kx + az * kz, ax * ax + az * az - c * c
        disc = B * B - A * C
        if disc < 0.0:
            return None
        r = lo + (self.s[j] + (math.sqrt(disc) - B) / A - wrapped)
        return r if lo <= r <= hi else None


def ground_depth(a):
    """Road wheel rim to the shoes' ground face: the chord sag of the wrap (_wrap_loop), the shoe
    and the grouser."""
    p = a.track.pitch
    sag = max(math.sqrt(w.radius ** 2 + 0.25 * p * p) - w.radius for w in a.roadwheels)
    return sag + a.track.thickness + a.track.segmented.grouser_height


def design_shoes(a, y, ds=1e-4):
    """Each shoe's centre (x, y, z) and angle about +y in the design wrap (hull frame), and its
    velocity and angular velocity per unit track speed along the belt (finite difference)."""
    n = a.track.shoes
    lift = tensioned_lift(a)
    pins, chord = chain_pins(a, lift=lift)
    ahead, _ = chain_pins(a, ds, lift=lift)
    centres, angles, vel, omega = [], [], [], []
    for k in range(n):
        (x0, z0), (x1, z1) = pins[k], pins[(k + 1) % n]
        (u0, w0), (u1, w1) = ahead[k], ahead[(k + 1) % n]
        centres.append((0.5 * (x0 + x1), y, 0.5 * (z0 + z1)))
        a0 = math.atan2(-(z1 - z0), x1 - x0)
        a1 = math.atan2(-(w1 - w0), u1 - u0)
        angles.append(a0)
        vel.append((0.5 * (u0 + u1 - x0 - x1) / ds, 0.0, 0.5 * (w0 + w1 - z0 - z1) / ds))
        omega.append(math.remainder(a1 - a0, 2 * math.pi) / ds)
    return centres, angles, vel, omega, pins, chord, lift


def stable_step(par, a, stable_omega_dt, planar=False, mu=0.8):
    """Largest stable step of one chain from its stiffest modes, and what limits it.

    Shoe modes of a long chain (neighbours in anti-phase): along and across the chain 4K/m (+ the
    ground's friction springs); the shoe pitching on its pins' normal stiffness K_z p^2/I_y
    (+4 K_theta/I, + a wheel pressing at the end of its pin line, + the ground points' normal
    springs at their distance along the shoe and their friction springs at the face's depth: left
    out, a shoe under a wheel rattled in a limit cycle at the step the pins alone allowed);
    rolling and yawing likewise; the shoe squeezed between a wheel and the ground. The shoes' own
    damping is integrated implicitly (track/segmented.py integrate_shoes), so it cannot unsettle
    them: each mode's limit is its stiffness's alone, omega dt < STABLE_OMEGA_DT. (Explicit, the
    dampers halved it: semi-implicit Euler on m x'' + c x' + k x = 0 is stable only while
    (k/m) dt^2 + 2 (c/m) dt < 4.)"""
    t = a.track
    m = par["mass"]
    ix, iy, iz = par["inertia"]
    kx, ky, kz = par["kb"]
    krx, kry, krz = par["kr"]
    kw, kg = par["kw"], par["kg"]
    p = t.pitch
    pts = ground_points(t, planar)
    kt, _ = ground_friction_spring(par, t.segmented, len(pts), mu)
    x2 = sum(px * px for px, _, _ in pts)
    z2 = sum(pz * pz for _, _, pz in pts)
    modes = [
        (4 * kx + kt * len(pts), m, f"bushing stretch along the chain ({kx:.3g} N/m) on the {m:.3g} kg shoe"),
        (4 * ky, m, f"bushing lateral stiffness ({ky:.3g} N/m) on the {m:.3g} kg shoe"),
        (4 * kz + kw + kg, m,
         f"bushing normal stiffness ({kz:.3g} N/m) and the wheel and ground contacts on the {m:.3g} kg shoe"),
        (kz * p * p + 4 * kry + kw * 0.25 * p * p + kg / len(pts) * x2 + kt * z2, iy,
         f"shoe pitching on its bushings ({kz:.3g} N/m at the pins), a wheel and the ground, "
         f"with inertia {iy:.3g} kg m^2"),
        (4 * krx, ix, f"shoe twisting on its bushings ({krx:.3g} N m/rad) with inertia {ix:.3g} kg m^2"),
        (ky * p * p + 4 * krz, iz, f"shoe yawing on its bushings ({ky:.3g} N/m) with inertia {iz:.3g} kg m^2"),
    ]
    best, what = math.inf, ""
    for k, mass, name in modes:
        dt = stable_omega_dt / math.sqrt(k / mass) if k > 0 else math.inf
        if dt < best:
            best, what = dt, name
    return best, what
