"""grouser drive: the console driving a live grouser.Simulation, in headless Chromium (issue 16,
items 1-3 and 6): the page loads with no console errors and draws a 3-D picture; holding the
forward key moves the hull forward and a left turn input turns it left (read from /api/state);
the onboard camera changes the picture; the scene picker loads the stairs scene.

The robot (library robot, massless track) on level ground: its pivot and forward motion are
unambiguous and its scene is small."""
import math

import numpy as np
import pytest

import grouser
from grouser.console.server import Background
from grouser.console.sources import LiveSource

from ._browser import Browser, need_browser, pixels, shot, state, wait_for

SCENARIO = {"name": "robot_plane", "description": "robot on level ground (console test)", "vehicle": "robot",
            "track_model": "massless", "terrain": {"type": "plane"}, "duration": 60.0, "step": 0.001,
            # Full throttle is 3 rad/s of sprocket (0.267 m/s of track), as in robot_stairs.
            "driver": {"type": "sprocket_speed", "left": 3.0, "right": 3.0},
            "output_step": 0.01}


@pytest.fixture(scope="module")
def drive(tmp_path_factory):
    need_browser()
    source = LiveSource(grouser.load_scenario(SCENARIO), record_dir=tmp_path_factory.mktemp("drive"))
    server = Background(source)
    browser = Browser()
    page = browser.page(server.url)
    yield source, server.url, page
    browser.close()
    server.stop()


def _hold(page, key, seconds):
    page.keyboard.down(key)
    page.wait_for_timeout(seconds * 1000)
    page.keyboard.up(key)


def test_page_loads_without_console_errors_and_draws(drive):
    _, _, page = drive
    assert page.errors == []
    # A blank canvas is one colour (std 0); sky, checkered ground and the robot give tens of levels.
    assert pixels(page).std() > 10.0


def test_forward_key_moves_the_hull_forward(drive):
    _, url, page = drive
    s0 = state(url)
    _hold(page, "ArrowUp", 2.0)
    s1 = state(url)
    # Heading +x at yaw 0; full throttle is the robot's 3 rad/s (0.27 m/s of track): in 2 s of
    # wall time the hull moves forward by what the simulated time allows, never backward or aside.
    dt = s1["time"] - s0["time"]
    dx = s1["chassis.pos.x"] - s0["chassis.pos.x"]
    assert dt > 0.5, "the simulation did not advance"
    assert dx > 0.05 and dx > 5 * abs(s1["chassis.pos.y"] - s0["chassis.pos.y"])
    assert abs(s1["chassis.yaw"] - s0["chassis.yaw"]) < 0.05


def test_left_turn_turns_left(drive):
    _, url, page = drive
    page.keyboard.press("Space")     # brake: come to rest first
    s0 = state(url)
    _hold(page, "ArrowLeft", 1.0)
    s1 = state(url)
    # No throttle: the tracks counter-rotate at +-0.267 m/s, a pivot turn to the left (yaw grows,
    # ISO 8855) at up to 2 v / gauge = 1.4 rad/s; /api/state's yaw is unwrapped like a Result's.
    assert s1["time"] > s0["time"]
    assert 0.05 < s1["chassis.yaw"] - s0["chassis.yaw"] < 1.5 * (s1["time"] - s0["time"]) + 0.1
    assert math.hypot(s1["chassis.pos.x"] - s0["chassis.pos.x"], s1["chassis.pos.y"] - s0["chassis.pos.y"]) < 0.1


def test_the_drive_is_paced_by_run_realtime(drive):
    _, url, page = drive
    runs = state(url)["pacer"]["runs"]
    page.keyboard.press("KeyP")          # pause: the paced run ends and reports its stats
    assert wait_for(lambda: state(url)["pacer"]["runs"] > runs, timeout=30.0)
    s = state(url)
    p = s["pacer"]
    # Every simulated millisecond was a 1 ms frame of sim/realtime.py (the robot steps 1 ms): the
    # frames released cover the simulated time but for the one the pause stopped.
    assert abs(p["frames"] * 1e-3 - s["time"]) <= 1e-3 + 1e-9, (p, s["time"])
    # The HUD's overruns are the pacer's (the page shows what /api/state says).
    assert s["overruns"] == p["overruns"]
    page.wait_for_function("__console.frame.hud.paused", timeout=30_000)
    page.keyboard.press("KeyP")
    assert wait_for(lambda: not state(url)["paused"], timeout=30.0)


def test_onboard_camera_changes_the_picture(drive):
    _, _, page = drive
    chase = shot(page, "document.getElementById('cam-chase').click()")
    onboard = shot(page, "document.getElementById('cam-onboard').click()")
    assert page.evaluate("document.getElementById('cam-onboard').classList.contains('on')")
    # Mean change per pixel and channel, of 255: the views share little but the sky.
    assert np.abs(onboard - chase).mean() > 8.0
    page.click("#cam-chase")


def test_scene_picker_loads_the_stairs_scene(drive):
    source, url, page = drive
    options = page.eval_on_selector_all("#scene option", "os => os.map(o => o.value)")
    assert "robot_stairs" in options and "robot_urban_course" in options
    page.select_option("#scene", "robot_stairs")
    assert wait_for(lambda: state(url)["scenario"] == "robot_stairs", timeout=120.0)
    page.wait_for_function("__console.scene && __console.scene.title === 'robot_stairs'", timeout=120_000)
    # The stairs scene's ground is the flight: 6 risers of 0.17 m, up to 1.02 m.
    z = np.array(page.evaluate("__console.scene.terrain.vertices"))[2::3]
    assert z.max() == pytest.approx(6 * 0.17, abs=1e-6)
    # What was driven before the switch was saved as a Result, inputs included.
    assert source.saved is not None and source.saved.exists()
    saved = grouser.load_result(source.saved)
    assert np.nanmax(saved["left.sprocket.speed"]) > 0.0
