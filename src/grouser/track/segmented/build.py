"""Build the segmented track from the spec: the idler's arm or slide as a chassis link whose spring
is the tensioner, the chain wrapped on the design belt (Madsen et al. 2010, ATV's automatic
wrapping), the parameters each chain's kernels read (Model.chain), and the largest stable step.

Defaults for what a vehicle file leaves out, from the loads (each stated where it is computed):
a bushing stretches 1 mm under the design tension (10 % of the vehicle's weight, the pre-tension
Kim et al. report), a road wheel sinks 2 mm into the shoes (its rubber tyre) under twice its
static load, the shoes under a road wheel 1 mm into the ground, damping 0.1 of critical on a bushing
and 0.2 on a contact.
"""
from __future__ import annotations

import math

import numpy as np

from ...spec.derived import belt_geometry, belt_points, loop_geometry
from ...model import layout as L, segmented as LS
from ...compiler.bodies import Lump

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
    g = belt_geometry(a)
    p = a.track.pitch
    out = []
    for name, c in zip(g["names"], g["loop"]):
        r = pitch_radius(a) if name == "sprocket" else math.sqrt(c.r ** 2 + 0.25 * p * p)
        cx, cz = idler_at(a, lift) if name == "idler" else (c.x, c.z)
        out.append((cx, cz, r))
    return out


def idler_at(a, lift):
    """Idler centre (x, z) with its tensioner compressed by ``lift`` (m on a slide, rad on an
    arm; negative: pushed out), as the link of idler_link moves it."""
    idl, mount = a.idler, a.idler.mount
    x0, z0 = idl.position
    if mount.type == "slider":
        dx, dz = mount.direction
        n = math.hypot(dx, dz)
        return x0 - lift * dx / n, z0 - lift * dz / n
    px, pz = mount.pivot
    sign = _arm_sign(a)
    q = lift / sign
    rx, rz = x0 - px, z0 - pz
    c, s = math.cos(q), math.sin(q)
    return px + c * rx + s * rz, pz - s * rx + c * rz


def _arm_sign(a):
    """+1 if a positive rotation of the idler arm about +y compresses the tensioner."""
    idl, mount = a.idler, a.idler.mount
    rx, rz = idl.position[0] - mount.pivot[0], idl.position[1] - mount.pivot[1]
    cx, cz = belt_geometry(a)["centroid"]
    # A positive rotation moves the idler along (r_z, -r_x); the tensioner pushes it away from
    # the belt's centroid.
    return -1.0 if rz * (idl.position[0] - cx) - rx * (idl.position[1] - cz) > 0 else 1.0


def tensioned_lift(a):
    """The idler's tensioner compression at which the chain, every link at its pitch, closes
    round the belt: where ATV's automatic wrapping puts the idler before the preload acts."""
    p = a.track.pitch
    lo, hi = a.idler.mount.travel
    length = lambda lift: loop_geometry(_wrap_loop(a, lift))["length"]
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


def chain_pins(a, offset=0.0, samples=20000, lift=0.0):
    """Pin positions (x, z) of the chain wrapped on the belt (Madsen et al. 2010: ATV's automatic
    wrapping), every link the same chord, the chain closing on itself: walk the belt from
    ``offset`` (m of arc length past where it leaves the sprocket) pin by pin at chord c, with c
    chosen (secant iteration) so the last pin lands back on the first."""
    loop = _wrap_loop(a, lift)
    length = loop_geometry(loop)["length"]
    n = a.track.shoes
    s = np.linspace(0.0, length, samples + 1)
    pts = np.array(belt_points(loop, list(s)))

    def at(si):
        si = si % length
        return np.interp(si, s, pts[:, 0]), np.interp(si, s, pts[:, 1])

    def walk(c):
        si = [offset]
        p0 = at(offset)
        for _ in range(n):
            lo, hi = si[-1] + 0.5 * c, si[-1] + 1.5 * c
            px, pz = at(si[-1])
            for _ in range(40):
                mid = 0.5 * (lo + hi)
                qx, qz = at(mid)
                if math.hypot(qx - px, qz - pz) < c:
                    lo = mid
                else:
                    hi = mid
            si.append(0.5 * (lo + hi))
        return si, p0

    c0, c1 = length / n * 0.99, length / n
    f0 = walk(c0)[0][-1] - offset - length
    for _ in range(30):
        f1 = walk(c1)[0][-1] - offset - length
        if abs(f1) < 1e-9 or f1 == f0:
            break
        c0, c1, f0 = c1, c1 - f1 * (c1 - c0) / (f1 - f0), f1
    si, _ = walk(c1)
    return [at(v) for v in si[:n]], c1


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
