"""Where the segmented chain's traction on sand goes (issue 15 item 4): one towed M113 point on
dry sand at the bench step, with the shoes under the left track sampled at steady state.

    python benchmarks/diag_chain_soil.py [TOW_SLIP] [STEP]

Prints (1) the slip run_point reports against the ground shoes' sliding and the chain's own
speed over the hull (the sprocket's N p / 2 pi against what the chain runs at), (2) j, the
spring's stretch and the shear stress of each shoe against its distance from the contact's
front, beside Wong's j = i x, (3) the shoes' normal load against the weight and the sinkage
against Bekker's uniform load, the compaction work of the rut it leaves against the reported
motion resistance, and (4) the traction of the shoes under the road wheels (the heavier half)
against the lighter half's, each over its strength.
"""
import math
import sys

import numpy as np

import grouser
from grouser.mobility import closed_form as cf
from grouser.mobility.runs import TRACK_SPEED, ground_hitch, point_scenario, sprocket_speed
from grouser.model.layout import LAYOUT_SHOE, LAYOUT_SOIL_J, WS_SIDE_AREA, WS_SIDE_NORMAL
from grouser.model.segmented import (CHAIN_FIRST, CHAIN_HALF_PITCH, CHAIN_N, CHAIN_WIDTH, SHOE_NSTATE,
                                     SHOE_SOIL_NSTATE, SHOE_VEL, WS_SHOE_GROUND, WS_SHOE_R, WS_SHOE_SINK)
from grouser.spec.soil import load_soil

TOW = float(sys.argv[1]) if len(sys.argv) > 1 else 0.15
STEP = float(sys.argv[2]) if len(sys.argv) > 2 else 1e-4
T_SETTLE, T_SAMPLE, EVERY = 4.0, 1.0, 0.01


def main():
    veh = grouser.load_vehicle("m113")
    soil = load_soil("dry_sand")
    c = cf.Contact.of(veh)
    data = point_scenario("m113", "dry_sand", "segmented", tow=TRACK_SPEED * (1.0 - TOW), step=STEP)
    data["drawbar"]["hitch"] = ground_hitch(veh)
    data["duration"] = T_SETTLE + T_SAMPLE + 0.1
    sim = grouser.Simulation(grouser.load_scenario(data), record=False)
    b = sim._b
    m, ws, x = b.model, b.workspace, b.state
    first, n = int(m.chain[0][CHAIN_FIRST]), int(m.chain[0][CHAIN_N])
    o0, oj = int(m.layout[LAYOUT_SHOE]), int(m.layout[LAYOUT_SOIL_J])
    pitch = 2.0 * m.chain[0][CHAIN_HALF_PITCH]
    width = m.chain[0][CHAIN_WIDTH]
    sim.step(int(round(T_SETTLE / sim.dt)))
    rows, hull = [], []
    k_every = int(round(EVERY / sim.dt))
    for _ in range(int(round(T_SAMPLE / EVERY))):
        out = sim.step(k_every)
        v = out["chassis.vel.ground"]
        heading = np.array([math.cos(out["chassis.yaw"]), math.sin(out["chassis.yaw"]), 0.0])
        hull.append((v, out["left.slip"], out["left.track.speed"], out["drawbar.force"],
                     out.get("left.tractive_effort", np.nan), out.get("left.motion_resistance", np.nan),
                     ws.side[0, WS_SIDE_NORMAL], out.get("left.sinkage", np.nan), out["chassis.pos.x"]))
        for i in range(first, first + n):
            o = o0 + SHOE_NSTATE * i
            R9 = ws.shoe[i, WS_SHOE_R:WS_SHOE_R + 9]
            fn = ws.shoe[i, WS_SHOE_GROUND]
            if fn <= 0.0 or -R9[8] < 0.3:
                continue
            ji = oj + SHOE_SOIL_NSTATE * i
            vel = x[o + SHOE_VEL:o + SHOE_VEL + 3]
            rows.append((out["chassis.pos.x"], x[o], x[o + 2], float(vel @ heading), fn, x[ji], x[ji + 1],
                         x[ji + 2], ws.shoe[i, WS_SHOE_SINK], v, i,
                         ws.side[0, WS_SIDE_NORMAL] / max(ws.side[0, WS_SIDE_AREA], 1e-9)))
    hull = np.array(hull)
    rows = np.array(rows)
    v, slip, vt, dbf, te, mr, normal, sink, _ = hull.mean(axis=0)
    w_side = 0.5 * c.weight
    print(f"tow slip {TOW:.3f} step {STEP:g}: v_ground {v:.4f} m/s, track speed (omega N p/2pi) {vt:.4f}, "
          f"reported slip {slip:.4f}")
    print(f"drawbar {dbf / c.weight:.4f} W; left TE {te / w_side:.4f} W/2, MR {mr / w_side:.4f} W/2, "
          f"normal {normal / w_side:.4f} W/2, sinkage {sink:.4f} m (Bekker uniform {cf.sinkage(c, soil):.4f})")
    print(f"closed form at reported slip: DP {cf.drawbar_pull(max(slip, 1e-9), c, soil) / c.weight:.4f} W, "
          f"MR {cf.motion_resistance(c, soil) / c.weight:.4f} W")
    # (1) sliding of the ground shoes: the loaded ones' velocity over the ground along the heading.
    rel = rows[:, 3]
    fn = rows[:, 4]
    loaded = fn > 0.02 * fn.max()
    v_slide = -np.average(rel[loaded], weights=fn[loaded])
    print(f"ground shoes' mean backward sliding {v_slide:.4f} m/s (load weighted), unweighted "
          f"{-rel[loaded].mean():.4f}; slip from sliding over (v + sliding): {v_slide / (v + v_slide):.4f}")
    # The chain's actual speed over the hull: rate at which shoes pass (a shoe's index advancing).
    # Measured as the sliding plus the hull speed: the ground shoes move at v - v_chain.
    v_chain = v + v_slide
    print(f"chain speed over the hull from the ground shoes {v_chain:.4f} vs omega N p/2pi {vt:.4f} "
          f"({(v_chain / vt - 1) * 100:+.2f} %)")
    # (2) j and shear along the contact: x from the contact's front, in the hull frame.
    xrel = rows[:, 1] - rows[:, 0]
    front = np.percentile(xrel[loaded], 99.5) + 0.5 * pitch
    xf = front - xrel
    print("\nx from front (m) | shoes | N (kN) | j (mm) | Wong j=i x (mm) | stretch (mm) | sink (mm)")
    bins = np.arange(0.0, xf[loaded].max() + pitch, pitch)
    for a, bb in zip(bins[:-1], bins[1:]):
        s = loaded & (xf >= a) & (xf < bb)
        if not s.any():
            continue
        print(f"{0.5 * (a + bb):6.3f} {s.sum():5d} {fn[s].mean() / 1e3:7.2f} {rows[s, 7].mean() * 1e3:8.2f} "
              f"{slip * 0.5 * (a + bb) * 1e3:8.2f} {rows[s, 5].mean() * 1e3:8.3f} {rows[s, 8].mean() * 1e3:7.1f}")
    # The envelope the shoes could ride: their strength (Mohr-Coulomb on their normal force) at
    # their j, against the traction the side reports.
    mc = soil.mohr_coulomb
    tphi, a_shoe, K = math.tan(mc.phi), pitch * width, soil.shear_modulus
    env = (mc.c * a_shoe + fn * tphi) * -np.expm1(-rows[:, 7] / K)
    nsmp = len(hull)
    print(f"strength at j over the side {env.sum() / nsmp / w_side:.4f} W/2; reported TE {te / w_side:.4f}")
    # (4) The spring's force along the heading (its stretch times the side's stiffness, soil/shoe.py
    # STICK_STIFFNESS): traction where > 0. The heavier half of the loaded shoes are those under
    # the road wheels.
    from grouser.soil.shoe import STICK_STIFFNESS
    kspr = STICK_STIFFNESS * (mc.c + rows[:, 11] * tphi) * a_shoe / K
    pull = kspr * rows[:, 5]
    heavy = loaded & (fn > np.median(fn[loaded]))
    light = loaded & ~heavy
    for name, sel in (("under the wheels (heavier half)", heavy), ("between them (lighter half)", light)):
        print(f"{name}: N {fn[sel].sum() / nsmp / w_side:.3f} W/2, traction {pull[sel].sum() / nsmp / w_side:+.4f} W/2 "
              f"= {pull[sel].sum() / env[sel].sum():+.3f} of their strength, sliding {-rel[sel].mean():.4f} m/s, "
              f"braking {np.mean(pull[sel] < 0):.2f} of the time")
    # The rut behind the track: the compaction work per unit length it took (the virgin curve
    # to z_u, less the elastic line's return to z_s), over the track's width: Bekker's
    # resistance of the pressure the chain really put on the soil.
    g, wn, cells = m.soil_grid, ws.soil_window, ws.soil_cells
    yl = float(np.mean([x[o0 + SHOE_NSTATE * i + 1] for i in range(first, first + n)]))
    nx, ny, i0, j0 = (int(v) for v in wn[:4])
    bk = soil.bekker
    kk = bk.k_c / width + bk.k_phi
    px = hull[-1, 8]
    rear = px - (xrel[loaded].max() - xrel[loaded].min()) / 2.0 - 0.5   # behind the contact
    works, zus = [], []
    for I in range(i0, i0 + nx):
        xc = g[0] + (I + 0.5) * g[2]
        if not (rear - 0.5 < xc < rear):
            continue
        wrow, cnt = 0.0, 0
        for J in range(j0, j0 + ny):
            yc = g[1] + (J + 0.5) * g[3]
            if abs(yc - yl) > 0.5 * width - 0.5 * g[3]:
                continue
            k = (I % nx) * ny + J % ny
            zu, zsk = cells[k, 0], cells[k, 1]
            wrow += kk * zu ** (bk.n + 1.0) / (bk.n + 1.0) - 0.5 * kk * zu ** bk.n * (zu - zsk)
            zus.append(zu)
            cnt += 1
        if cnt:
            works.append(wrow * width / cnt)
    if works:
        print(f"rut behind: z_u {np.mean(zus) * 1e3:.1f} mm; compaction work {np.mean(works) / w_side:.4f} W/2 "
              f"(uniform-load Bekker {cf.motion_resistance(c, soil) / c.weight:.4f}); reported MR {mr / w_side:.4f}")
    print(f"\nshoes' normal sum (left) {normal:.0f} N against W/2 {w_side:.0f} N ({normal / w_side:.3f})")


if __name__ == "__main__":
    main()
