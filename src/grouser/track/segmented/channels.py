"""The segmented chain's channels: per side, the tensioner's force and the sprocket teeth's
torque, each free span's tension (the bushing nearest the span's middle: Madsen et al. 2010's
bushing force, eq. 5.3, taken along the chain), and every shoe's position, bushing force and
ground force. ``chain_channels`` names them in the order ``record_chain`` fills them;
sim/recorder.py places them after the channels every model has."""
from __future__ import annotations

import math

from ..._jit import njit
from ...chassis.suspension import side_tensioner_force
from ...model.layout import LAYOUT_SHOE, WS_M3_HULL, WS_SIDE_TEETH
from ...model.segmented import (CHAIN_FIRST, CHAIN_HALF_PITCH, CHAIN_N, CHAIN_NSPAN, CHAIN_SPANS, SHOE_NSTATE,
                                WS_SHOE_BUSH, WS_SHOE_GROUND, WS_SHOE_R)


def chain_channels(side: str, nshoe: int, spans) -> list[tuple[str, str]]:
    """[(name, unit)] of side ``side``'s chain of ``nshoe`` shoes with free spans ``spans``."""
    out = [(f"{side}.tensioner.force", "N"), (f"{side}.sprocket.teeth.torque", "N m")]
    out += [(f"{side}.span.{name}.tension", "N") for name in spans]
    for k in range(1, nshoe + 1):
        sh = f"{side}.shoe{k}"
        out += [(f"{sh}.pos.x", "m"), (f"{sh}.pos.y", "m"), (f"{sh}.pos.z", "m"),
                (f"{sh}.bushing.fx", "N"), (f"{sh}.bushing.fy", "N"), (f"{sh}.bushing.fz", "N"),
                (f"{sh}.bushing.force", "N"), (f"{sh}.ground.force", "N")]
    return out


@njit
def record_chain(model, ws, x, row, i, poses, p0):
    """Tensioner forces, teeth torques, span tensions, shoe positions and bushing forces."""
    lay = model.layout
    o0 = lay[LAYOUT_SHOE]
    R = ws.m3[WS_M3_HULL]
    zs = ws.shoe
    for s in range(2):
        ch = model.chain[s]
        first, n = int(ch[CHAIN_FIRST]), int(ch[CHAIN_N])
        if n == 0:
            continue
        row[i] = side_tensioner_force(model, ws, x, s)
        row[i + 1] = ws.side[s, WS_SIDE_TEETH]
        i += 2
        for sp in range(int(ch[CHAIN_NSPAN])):
            mx, mz = ch[CHAIN_SPANS + 2 * sp], ch[CHAIN_SPANS + 2 * sp + 1]
            best, tension = 1e300, 0.0
            hp = ch[CHAIN_HALF_PITCH]
            for k in range(first, first + n):
                o = o0 + SHOE_NSTATE * k
                # Front pin, hull frame.
                ex = x[o] + hp * zs[k, WS_SHOE_R] - x[0]
                ey = x[o + 1] + hp * zs[k, WS_SHOE_R + 3] - x[1]
                ez = x[o + 2] + hp * zs[k, WS_SHOE_R + 6] - x[2]
                hx = R[0, 0] * ex + R[1, 0] * ey + R[2, 0] * ez
                hz = R[0, 2] * ex + R[1, 2] * ey + R[2, 2] * ez
                d = (hx - mx) ** 2 + (hz - mz) ** 2
                if d < best:
                    best = d
                    tension = -zs[k, WS_SHOE_BUSH]
            row[i] = tension
            i += 1
        for k in range(first, first + n):
            o = o0 + SHOE_NSTATE * k
            row[i] = x[o]
            row[i + 1] = x[o + 1]
            row[i + 2] = x[o + 2]
            fx, fy, fz = zs[k, WS_SHOE_BUSH], zs[k, WS_SHOE_BUSH + 1], zs[k, WS_SHOE_BUSH + 2]
            row[i + 3] = fx
            row[i + 4] = fy
            row[i + 5] = fz
            row[i + 6] = math.sqrt(fx * fx + fy * fy + fz * fz)
            row[i + 7] = zs[k, WS_SHOE_GROUND]
            i += 8
            pk = p0 + k
            for m in range(7):
                poses[pk, m] = x[o + m]
