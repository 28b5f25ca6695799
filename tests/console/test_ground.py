"""The console's ground in headless Chromium (issue 16 item 1): a mesh scene's stair risers are
drawn and lit, and on soft soil the ground darkens where the tracks ran as the vehicle drives,
with bounded updates. Each picture is compared with the same view with the feature switched off
in the page (its walls hidden, its rut shading at 0), so the checker and the sky cancel out."""
import numpy as np
import pytest

import grouser
from grouser.console.server import Background
from grouser.console.sources import LiveSource

from ._browser import Browser, need_browser, shot, state, wait_for


@pytest.fixture(scope="module")
def browser():
    need_browser()
    b = Browser()
    yield b
    b.close()


def _served(browser, scenario):
    server = Background(LiveSource(grouser.load_scenario(scenario)))
    return server, browser.page(server.url)


def _at(img, px, r=2):
    x, y = int(round(px[0])), int(round(px[1]))
    return img[y - r:y + r + 1, x - r:x + r + 1].reshape(-1, 3).mean(axis=0)


def test_the_urban_course_shows_its_stair_risers(browser):
    server, page = _served(browser, "robot_urban_course")
    try:
        assert page.errors == []
        # From the course's start, looking up the 4 stairs (robot_urban_course.obj: from x = 3.5,
        # rise 0.17 m, run 0.28 m), then the same view with the mesh's walls hidden.
        shown = shot(page, "__look([2.4, -1.2, 0.6], [4.2, 0, 0.35])")
        culled = shot(page, "__console.walls.visible = false")
        page.evaluate("__console.walls.visible = true")
        for k in range(4):
            centre = page.evaluate(f"__project([{3.5 + 0.28 * k}, 0.0, {0.17 * k + 0.085}])")
            riser, behind = _at(shown, centre), _at(culled, centre)
            # The riser hides what lies behind it (sky or the treads above at a grazing angle) ...
            assert np.abs(riser - behind).mean() > 10.0, f"riser {k + 1}: {riser} vs {behind}"
            # ... and is lit, its normal horizontal: a face with no usable normal draws black.
            assert riser.mean() > 60.0, f"riser {k + 1} is dark: {riser}"
    finally:
        server.stop()


def test_soil_ruts_darken_where_the_tracks_ran(browser):
    server, page = _served(browser, "m113_soft_soil")
    try:
        url = server.url
        before = page.evaluate("__console.ruts")
        page.keyboard.down("ArrowUp")
        page.wait_for_timeout(5000)
        page.keyboard.up("ArrowUp")
        page.keyboard.press("Space")
        s = state(url)
        x = s["chassis.pos.x"]
        # The M113 at 3 rad/s of sprocket covers ~0.7 m/s: metres of fresh soil under both tracks.
        assert x - (-2.0) > 1.5, s
        assert wait_for(lambda: page.evaluate("__console.ruts") > before + 100, timeout=30.0), \
            (before, page.evaluate("__console.ruts"))
        shaded = shot(page, f"__look([{x - 7}, -4, 6], [{x - 2.5}, 0, 0])")
        plain = shot(page, "__rutShade(0)")
        page.evaluate("__rutShade(0.75)")
        wheels = np.array(page.evaluate("__console.frame.wheels")).reshape(-1, 3)
        sides = [w["side"] for w in page.evaluate("__console.scene.wheels")]
        y_left = wheels[[s == "left" for s in sides], 1].mean()
        y_right = wheels[[s == "right" for s in sides], 1].mean()
        # Behind the hull (the M113's is ~4.9 m long about its centre), on both tracks' lines:
        # darker than the same ground unshaded; halfway between the tracks: untouched.
        for xs in np.linspace(x - 4.0, x - 3.0, 3):
            for y in (y_left, y_right):
                p = page.evaluate(f"__project([{xs}, {y}, 0.0])")
                assert (_at(plain, p) - _at(shaded, p)).mean() > 15.0, (xs, y)
            p = page.evaluate(f"__project([{xs}, {0.5 * (y_left + y_right)}, 0.0])")
            assert abs((_at(plain, p) - _at(shaded, p)).mean()) < 3.0, xs
        # Compact: the changed cells only, at the server's 5 Hz, each update a few kB at most.
        n, b = page.evaluate("[__console.rutMessages, __console.rutBytes]")
        assert 0 < b / n < 16_000
        assert page.evaluate("__console.frameBytes / __console.frameMessages") < 1000
        assert page.errors == []
    finally:
        server.stop()
