"""Headless Chromium for the console tests: Debian's chromium driven by Playwright (never
``playwright install``: nothing is downloaded). WebGL without a GPU runs on SwiftShader.

``page(url)`` opens the console, collects console errors and page errors, and waits until the
scene has arrived and a first frame is drawn."""
from __future__ import annotations

import json
import os
import shutil
import time
import urllib.request

import numpy as np
import pytest

CHROMIUM = os.environ.get("GROUSER_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        # WebGL with no GPU: ANGLE on SwiftShader, the software renderer chromium ships.
        "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
VIEWPORT = {"width": 800, "height": 500}


def need_browser():
    """Skip, saying why, where no chromium or no Playwright can be had."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        pytest.skip("Playwright is not installed (pip install -e '.[test]')")
    if not os.path.exists(CHROMIUM):
        pytest.skip(f"no chromium at {CHROMIUM} (make test installs Debian's chromium when run as root)")


class Browser:
    def __init__(self):
        from playwright.sync_api import sync_playwright

        self._pw = sync_playwright().start()
        self.browser = self._pw.chromium.launch(executable_path=CHROMIUM, args=ARGS, timeout=120_000)

    def page(self, url: str, timeout: float = 120.0):
        pg = self.browser.new_page(viewport=VIEWPORT)
        pg.errors = []
        pg.on("console", lambda m: pg.errors.append(m.text) if m.type == "error" else None)
        pg.on("pageerror", lambda e: pg.errors.append(str(e)))
        pg.set_default_timeout(timeout * 1000)
        pg.goto(url)
        pg.wait_for_function("window.__console && __console.frame && __console.frames > 1", timeout=timeout * 1000)
        return pg

    def close(self):
        self.browser.close()
        self._pw.stop()


def pixels(pg) -> np.ndarray:
    """The 3-D canvas as an (h, w, 3) array, through a screenshot of it."""
    from io import BytesIO

    from PIL import Image

    png = pg.locator("#view").screenshot(timeout=120_000)
    return np.asarray(Image.open(BytesIO(png)).convert("RGB"), dtype=np.float64)


def state(url: str) -> dict:
    with urllib.request.urlopen(url + "api/state", timeout=30) as r:
        return json.loads(r.read())


def frames_drawn(pg, n: int, timeout: float = 120.0):
    """Wait until the page has drawn n more frames (so a change of camera or scene shows)."""
    start = pg.evaluate("__console.frames")
    pg.wait_for_function(f"__console.frames >= {start + n}", timeout=timeout * 1000)


def shot(pg, js: str | None = None, frames: int = 3) -> np.ndarray:
    """The canvas after running ``js`` in the page (a camera, a feature switched) and letting it
    draw ``frames`` frames."""
    if js:
        pg.evaluate(js)
    frames_drawn(pg, frames)
    return pixels(pg)


def wait_for(pred, timeout: float = 60.0, every: float = 0.2):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if pred():
            return True
        time.sleep(every)
    return False
