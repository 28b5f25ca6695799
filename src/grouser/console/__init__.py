"""The operator's console in the browser (RobSim, Fig. 2: drive from the onboard cameras' pictures
with a virtual control panel): ``grouser drive SCENARIO`` serves a live 3-D view with onboard,
chase and orbit cameras, keyboard, on-screen and gamepad controls and a HUD; ``grouser view
RESULT.h5`` replays a saved run in the same page.

server.py   the aiohttp server: page, /api/state, websocket (scene once, frames at 40 Hz, soil
            ruts at 5 Hz), a drive paced by sim/realtime.py with the serving in its frames' slack
sources.py  what it shows: a live grouser.Simulation driven from the page, or a Result
scene.py    the JSON the page draws: terrain mesh of every terrain kind (a mesh's walls too),
            hull box, wheels, the soil lattice and its changed cells
static/     the page (index.html, console.js) and three.js vendored from its npm package
"""
