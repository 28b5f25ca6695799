"""grouser view: a saved Result replayed in the console page, in headless Chromium (issue 16,
item 5): the page loads with no console errors, draws a 3-D picture, and the hull it replays
moves along the recorded path; the timeline scrubs to a time.

The result is the synthetic one (results/synthetic.py: an M113-sized hull accelerating into a
left turn), saved and loaded back as grouser view does, so no engine run is needed."""
import numpy as np
import pytest

from grouser.console.server import Background
from grouser.console.sources import ReplaySource
from grouser.results import load_result
from grouser.results.synthetic import synthetic_result

from ._browser import Browser, need_browser, pixels, state, wait_for

DURATION = 8.0


@pytest.fixture(scope="module")
def replay(tmp_path_factory):
    need_browser()
    path = tmp_path_factory.mktemp("view") / "result.h5"
    synthetic_result(duration=DURATION, output_step=0.02).save(path)
    res = load_result(path)
    server = Background(ReplaySource(res))
    browser = Browser()
    page = browser.page(server.url)
    yield res, server.url, page
    browser.close()
    server.stop()


def test_page_loads_without_console_errors_and_draws(replay):
    _, _, page = replay
    assert page.errors == []
    img = pixels(page)
    # A blank canvas is one colour (std 0); sky, ground checker and hull give tens of levels.
    assert img.std() > 10.0


def test_replay_follows_the_recorded_path(replay):
    res, url, page = replay
    page.click("#reset")            # back to the start, playing at 1x
    if state(url)["paused"]:
        page.click("#play")
    assert wait_for(lambda: state(url)["time"] < 3.0 and not state(url)["paused"], timeout=30.0)
    page.select_option("#speed", "4")
    seen = []

    def sample():
        s = state(url)
        seen.append(s)
        return s["time"] >= DURATION - 1.0

    assert wait_for(sample, timeout=90.0, every=0.25), f"replay did not advance: {seen[-1]}"
    times = np.array([s["time"] for s in seen])
    assert np.all(np.diff(times) >= 0.0) and times[-1] - times[0] > 2.0
    # Every state the server gives is the recorded sample at its time: the path is replayed.
    for s in seen:
        i = int(np.argmin(np.abs(res.time - s["time"])))
        assert abs(res.time[i] - s["time"]) < 1e-6
        assert s["chassis.pos.x"] == pytest.approx(res["chassis.pos.x"][i], abs=1e-9)
        assert s["chassis.pos.y"] == pytest.approx(res["chassis.pos.y"][i], abs=1e-9)
    # ... and it moved: the synthetic hull runs at up to 4 m/s.
    assert seen[-1]["chassis.pos.x"] - seen[0]["chassis.pos.x"] > 2.0


def test_timeline_scrubs_to_a_time(replay):
    _, url, page = replay
    page.click("#play") if not state(url)["paused"] else None
    assert wait_for(lambda: state(url)["paused"], timeout=30.0)
    page.eval_on_selector("#timeline", "el => { el.value = 1.5; el.dispatchEvent(new Event('input')); }")
    assert wait_for(lambda: abs(state(url)["time"] - 1.5) <= 0.02, timeout=30.0), state(url)


def test_the_page_files_are_served_from_memory_with_their_types(replay):
    # A module script with a non-JavaScript type does not run; an unknown name is a 404, and a
    # name reaching out of the folder finds nothing to serve.
    import urllib.error
    import urllib.request

    from grouser.console.server import STATIC

    _, url, _ = replay
    with urllib.request.urlopen(url + "static/vendor/three.module.min.js", timeout=10) as r:
        assert r.headers.get_content_type() == "text/javascript"
        assert r.read() == STATIC["vendor/three.module.min.js"]
    with urllib.request.urlopen(url, timeout=10) as r:
        assert r.headers.get_content_type() == "text/html"
    for name in ("static/nothing.js", "static/../server.py"):
        with pytest.raises(urllib.error.HTTPError) as err:
            urllib.request.urlopen(url + name, timeout=10)
        assert err.value.code == 404
