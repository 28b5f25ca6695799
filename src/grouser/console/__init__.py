"""The operator's console in the browser (RobSim, Fig. 2: drive from the onboard cameras' pictures
with a virtual control panel): ``grouser drive SCENARIO`` serves a live 3-D view with onboard,
chase and orbit cameras, keyboard, on-screen and gamepad controls and a HUD; ``grouser view
RESULT.h5`` replays a saved run in the same page.

server.py   the aiohttp server: page, /api/state, websocket (scene once, frames at 40 Hz)
sources.py  what it shows: a live grouser.Simulation paced by the wall clock, or a Result
scene.py    the JSON the page draws: terrain mesh of every terrain kind, hull box, wheels, belts
static/     the page (index.html, console.js) and three.js vendored from its npm package
"""
