"""The segmented M113 chain's drawbar pull against slip on dry sand at the bench step (0.1 ms),
beside Wong's closed form (issue 15 item 4; tests/track/segmented/test_soil_traction.py), and
its gradeability points:

    python benchmarks/chain_drawbar_table.py [drawbar|grade SLOPE_DEG...]
"""
import math
import sys

from grouser.mobility.runs import _climbs, point_scenario, run_point, drawbar_pull

STEP = 1e-4
TOWS = (0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4)


def drawbar():
    r = drawbar_pull("m113", "dry_sand", "segmented", slips=TOWS, step=STEP)
    c = r.columns
    print(" tow   slip   DP/W   Wong   diff   TE/W   MR/W")
    for k in range(len(c["slip"])):
        print(f"{c['set_point'][k]:5.2f} {c['slip'][k]:6.3f} {c['dp_over_w'][k]:6.3f} {c['dp_over_w_closed_form'][k]:6.3f} "
              f"{c['dp_over_w'][k] - c['dp_over_w_closed_form'][k]:+6.3f} {c['tractive_effort_over_w'][k]:6.3f} "
              f"{c['motion_resistance_over_w'][k]:6.3f}")
    print("max |error| 2-30 %:", r.summary["max_abs_error_2_30"], "failed:", r.summary["failed_points"])


def grade(slopes):
    for s in slopes:
        p = run_point(point_scenario("m113", "dry_sand", "segmented", slope=math.radians(s), step=STEP))
        print(f"{s:5.1f} deg: climbs {_climbs(p)} slip {p.get('slip', math.nan):.3f} v {p.get('v_ground', math.nan):.3f} "
              f"dv {p.get('dv', math.nan):+.3f} {p.get('error', '')}")


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "grade":
        grade([float(a) for a in sys.argv[2:]])
    else:
        drawbar()
