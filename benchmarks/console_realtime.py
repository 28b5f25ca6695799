"""The console's pacing with the page open (grouser issue 16, its performance paragraph): a drive
served by ``grouser drive``'s own server (console/server.py serve, in a process of its own, as
the command runs it) and the page in headless Chromium (Debian's chromium through Playwright,
tests/console/_browser.py), the forward key held for ``--seconds``. Measured:

- the pacer's overruns and lateness p99 / max (sim/realtime.py run_realtime, 1 ms frames, the
  whole session from the server's start: page load and driving), how many of the overruns were
  the machine's (the frame's work, the page's included, fitted its period in CPU time) and the
  CPU seconds the hypervisor stole meanwhile;
- the updates the page received a second (frames; the issue asks for >= 30) and the page's own
  frame rate (requestAnimationFrame renders a second, SwiftShader: no GPU);
- bytes per frame update and per soil update (ruts, on a soil scenario), as the page counted them;
- the console's slack jobs that ended past their frame's deadline (overruns of its own making)
  and the frames a due job waited for room.

    .venv/bin/python benchmarks/console_realtime.py                      # the M113 massless drive
    .venv/bin/python benchmarks/console_realtime.py --fifo               # the server under SCHED_FIFO
    .venv/bin/python benchmarks/console_realtime.py --scenario m113_soft_soil --seconds 10
    .venv/bin/python benchmarks/console_realtime.py --fifo --threaded    # the loop in a thread

``--fifo`` (root or CAP_SYS_NICE) paces the drive under SCHED_FIFO 80, as ``grouser drive
--priority 80`` does: on a shared machine the scheduler alone costs overruns.
Not a test: the numbers depend on the machine and its load (printed with them).
"""
from __future__ import annotations

import argparse
import json
import os
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _serve(scenario: str, port: int, fifo: bool, threaded: bool) -> None:
    """The child: the console's server as grouser drive runs it."""
    from grouser.console.server import serve
    from grouser.console.sources import LiveSource

    # As `grouser drive --priority 80` runs it: the pacer under SCHED_FIFO 80.
    serve(LiveSource(scenario), port=port, open_browser=False, print_fn=lambda u: print(u, flush=True),
          threaded=threaded, priority=80 if fifo else None)


def _state(url: str) -> dict:
    with urllib.request.urlopen(url + "api/state", timeout=30) as r:
        return json.loads(r.read())


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


COUNTERS = "[performance.now(), __console.frames, __console.frameMessages, __console.frameBytes, " \
           "__console.rutMessages, __console.rutBytes, __console.ruts]"


def measure(scenario: str = "m113_flat", seconds: float = 15.0, fifo: bool = False, threaded: bool = False) -> dict:
    sys.path.insert(0, str(ROOT))
    from tests.console._browser import Browser

    port = _free_port()
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    flags = (["--fifo"] if fifo else []) + (["--threaded"] if threaded else [])
    child = subprocess.Popen([sys.executable, __file__, "--serve", scenario, str(port)] + flags,
                             stdout=subprocess.PIPE, text=True, env=env)
    try:
        url = child.stdout.readline().strip()      # after the scenario is built (and compiled)
        if not url.startswith("http"):
            raise RuntimeError(f"the server did not start: {url!r}")
        load0 = os.getloadavg()[0]
        browser = Browser()
        page = browser.page(url)
        page.wait_for_timeout(1000)
        c0 = page.evaluate(COUNTERS)
        page.keyboard.down("ArrowUp")
        page.wait_for_timeout(seconds * 1000)
        page.keyboard.up("ArrowUp")
        c1 = page.evaluate(COUNTERS)
        runs = _state(url)["pacer"]["runs"]
        page.keyboard.press("KeyP")                # pause: the paced run ends and reports
        deadline = time.monotonic() + 30
        while _state(url)["pacer"]["runs"] == runs and time.monotonic() < deadline:
            time.sleep(0.2)
        st = _state(url)
        errors = list(page.errors)
        browser.close()
    finally:
        child.terminate()
        child.wait(30)
    wall = (c1[0] - c0[0]) / 1000.0
    p = st["pacer"]
    out = {"scenario": scenario, "fifo": fifo, "threaded": threaded, "seconds": round(wall, 2), "sim_time": st["time"],
           "chassis.pos.x": st["chassis.pos.x"], "pacer_frames": p["frames"], "overruns": p["overruns"],
           "overruns_platform": p["overruns_platform"], "steal_s": round(p["steal"], 3),
           "lateness_p99_ms": 1e3 * p["lateness_p99"], "lateness_max_ms": 1e3 * p["lateness_max"],
           "updates_per_s": (c1[2] - c0[2]) / wall, "page_fps": (c1[1] - c0[1]) / wall,
           "bytes_per_update": (c1[3] - c0[3]) / max(1, c1[2] - c0[2]),
           "rut_updates_per_s": (c1[4] - c0[4]) / wall,
           "bytes_per_rut_update": (c1[5] - c0[5]) / max(1, c1[4] - c0[4]) if c1[4] > c0[4] else None,
           "rut_cells": c1[6], "slack_jobs_late": st["slack"]["late"], "slack_jobs_deferred": st["slack"]["skipped"], "page_errors": errors, "load_average": [round(load0, 2), round(os.getloadavg()[0], 2)]}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--serve", nargs=2, metavar=("SCENARIO", "PORT"), help=argparse.SUPPRESS)
    ap.add_argument("--scenario", default="m113_flat")
    ap.add_argument("--seconds", type=float, default=15.0)
    ap.add_argument("--fifo", action="store_true", help="the server under SCHED_FIFO 80 (root)")
    ap.add_argument("--threaded", action="store_true",
                    help="the server's asyncio loop in a thread beside the pacer, not in its frames' slack")
    a = ap.parse_args()
    if a.serve:
        _serve(a.serve[0], int(a.serve[1]), a.fifo, a.threaded)
        return
    print(json.dumps(measure(a.scenario, a.seconds, a.fifo, a.threaded), indent=1))


if __name__ == "__main__":
    main()
