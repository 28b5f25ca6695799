"""Rigid bodies of the chassis subsystem from the spec: masses lumped into one body, the
suspension links (torsion arm + road wheel, or sliding wheel) with their joint geometry.

Inertias are about each body's centre of mass in hull axes; the parallel-axis theorem moves them.
"""
from __future__ import annotations

import numpy as np

from ..chassis.spatial import spatial_inertia_np


def _diag(v):
    return np.diag(np.asarray(v, float))


class Lump:
    """Point masses with their own inertias, summed into one rigid body (hull frame)."""

    def __init__(self):
        self.items = []

    def add(self, mass, pos, inertia=(0.0, 0.0, 0.0)):
        if mass > 0:
            self.items.append((float(mass), np.asarray(pos, float), _diag(inertia)))

    def body(self):
        m = sum(i[0] for i in self.items)
        c = sum(i[0] * i[1] for i in self.items) / m
        inertia = np.zeros((3, 3))
        for mi, p, Ii in self.items:
            r = p - c
            inertia += Ii + mi * (r @ r * np.eye(3) - np.outer(r, r))
        return m, c, inertia


def track_ring_inertia(mass, loop):
    # The shoes spread round the loop: approximate by a rectangular ring over the loop's extent.
    xs = [c.x for c in loop]
    zs = [c.z for c in loop]
    a = max(xs) - min(xs) + 2 * max(c.r for c in loop)
    b = max(zs) - min(zs) + 2 * max(c.r for c in loop)
    lam = mass / (2 * a + 2 * b)
    iy = lam * (2 * (a ** 3 / 12 + a * (b / 2) ** 2) + 2 * (b ** 3 / 12 + b * (a / 2) ** 2))
    ix = lam * (2 * a * (b / 2) ** 2 + 2 * b ** 3 / 12)
    iz = lam * (2 * a ** 3 / 12 + 2 * b * (a / 2) ** 2)
    return (ix, iy, iz)


def add_link(link, sus, rw, c0, y, sname, n):
    c0 = np.asarray(c0, float)
    if sus.type == "torsion_arm":
        p = np.array([sus.pivot[0], y, sus.pivot[1]])
        arm_c = (p + c0) / 2
        m = rw.mass + sus.mass
        com = (rw.mass * c0 + sus.mass * arm_c) / m
        lump = Lump()
        # The wheel spins freely about y, so its spin inertia belongs to the drive, not the arm.
        lump.add(rw.mass, c0, (rw.inertia[0], 0.0, rw.inertia[2]))
        lump.add(sus.mass, arm_c, sus.inertia)
        _, _, I0 = lump.body()
        link["type"].append(0)
        link["pivot"].append(p)
        link["axis"].append((0.0, 1.0, 0.0))
        link["S"].append((0.0, 1.0, 0.0, -p[2], 0.0, p[0]))
        sign = 1.0 if p[0] - c0[0] >= 0 else -1.0
        link["name"].append(f"{sname}.arm{n}.angle")
        link["coord_unit"].append("rad")
        link["accel"].append(f"{sname}.arm{n}.acc.z")
    else:
        m = rw.mass + sus.mass
        com = c0
        I0 = np.diag([rw.inertia[0], 0.0, rw.inertia[2]])
        link["type"].append(1)
        link["pivot"].append(c0)
        link["axis"].append((0.0, 0.0, 1.0))
        link["S"].append((0.0, 0.0, 0.0, 0.0, 0.0, 1.0))
        sign = 1.0
        link["name"].append(f"{sname}.roadwheel{n}.travel")
        link["coord_unit"].append("m")
        link["accel"].append(f"{sname}.roadwheel{n}.acc.z")
    link["mass"].append(m)
    link["com0"].append(com)
    link["I0"].append(I0)
    link["wheel0"].append(c0)
    link["sign"].append(sign)
    link["k"].append(sus.stiffness)
    link["c"].append(sus.damping)
    link["preload"].append(sus.preload)
    link["lo"].append(sus.travel[0])
    link["hi"].append(sus.travel[1])
    link["kind"].append(0.0)
    link["lever"].append(1.0 if sus.type != "torsion_arm" else float(np.hypot(*(c0 - p)[[0, 2]])))
    link["table"].append(None)


def joint_inertia(link, j):
    I = spatial_inertia_np(link["mass"][j], link["com0"][j], link["I0"][j])
    S = np.asarray(link["S"][j], float)
    return float(S @ I @ S)


def lever2(link, j):
    if link["type"][j] == 1:
        return 1.0
    d = np.asarray(link["wheel0"][j]) - np.asarray(link["pivot"][j])
    return float(d[0] ** 2 + d[2] ** 2)
