"""The console's web server: one aiohttp application on one asyncio loop (grouser drive / view).

    GET /              the page (static/index.html; three.js is vendored in static/vendor)
    GET /api/state     JSON: time and the chassis channels (chassis.pos.x, chassis.yaw, ...)
    GET /api/scenes    JSON: the training scenes the picker lists
    GET /ws            websocket: the scene once (and again after a scene change), then frames
                       at FRAME_HZ; the page sends its controls back as small JSON messages

Why aiohttp: HTTP, static files and websockets in one well-kept asyncio package, with no
framework around it. The page only draws and sends inputs; the physics stays in this process.

One loop does everything, so the simulation, the sockets and /api/state never race: a tick
advances the source by the wall time since the last tick (sources.py keeps the pace), then
sends the frame to every open socket.
"""
from __future__ import annotations

import asyncio
import json
import math
import time as _time
from importlib import resources

from aiohttp import WSMsgType, web

from ..errors import SpecError

FRAME_HZ = 40.0        # frames a second to the page (the issue asks for >= 30)


def _dumps(msg) -> str:
    return json.dumps(msg, separators=(",", ":"), allow_nan=False, default=_nan_safe)


def _nan_safe(o):
    return None


def _clean(obj):
    """NaN and inf are not JSON: None in their place."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_clean(v) for v in obj]
    return obj


class Console:
    """The server around one source (sources.LiveSource or ReplaySource)."""

    def __init__(self, source):
        self.source = source
        self.sockets: set = set()
        self.bytes_sent = 0
        self.frames_sent = 0
        self._scene = None
        self._task = None

    def scene_text(self) -> str:
        if self._scene is None:
            self._scene = _dumps(_clean(self.source.scene()))
        return self._scene

    # -- handlers --------------------------------------------------------------------------

    async def index(self, request):
        return web.Response(text=_static("index.html"), content_type="text/html")

    async def state(self, request):
        st = self.source.state()
        st.update(bytes_per_frame=(self.bytes_sent / self.frames_sent) if self.frames_sent else None,
                  frames_sent=self.frames_sent, clients=len(self.sockets))
        return web.json_response(_clean(st), dumps=_dumps)

    async def scenes(self, request):
        return web.json_response(self.source.scene().get("scenes", []) if self.source.mode == "drive" else [])

    async def socket(self, request):
        ws = web.WebSocketResponse(heartbeat=30.0)
        await ws.prepare(request)
        await ws.send_str(self.scene_text())
        self.sockets.add(ws)
        try:
            async for msg in ws:
                if msg.type != WSMsgType.TEXT:
                    continue
                try:
                    what = self.source.command(json.loads(msg.data))
                except (SpecError, ValueError, TypeError, KeyError) as err:
                    await ws.send_str(_dumps({"type": "error", "message": str(err)}))
                    continue
                if what == "scene":
                    self._scene = None
                    text = self.scene_text()
                    for other in list(self.sockets):
                        await other.send_str(text)
        finally:
            self.sockets.discard(ws)
        return ws

    # -- the loop ----------------------------------------------------------------------------

    async def ticker(self):
        period = 1.0 / FRAME_HZ
        last = _time.perf_counter()
        while True:
            now = _time.perf_counter()
            self.source.advance(now - last)
            last = now
            if self.sockets:
                text = _dumps(_clean(self.source.frame()))
                for ws in list(self.sockets):
                    if not ws.closed:
                        await ws.send_str(text)
                self.bytes_sent += len(text)
                self.frames_sent += 1
            await asyncio.sleep(max(0.0, period - (_time.perf_counter() - now)))

    async def _start(self, app):
        self._task = asyncio.get_running_loop().create_task(self.ticker())

    async def _stop(self, app):
        if self._task:
            self._task.cancel()
        for ws in list(self.sockets):
            await ws.close()
        self.source.save()

    def app(self) -> web.Application:
        app = web.Application()
        app.router.add_get("/", self.index)
        app.router.add_get("/api/state", self.state)
        app.router.add_get("/api/scenes", self.scenes)
        app.router.add_get("/ws", self.socket)
        app.router.add_static("/static/", str(resources.files("grouser.console") / "static"))
        app.on_startup.append(self._start)
        app.on_shutdown.append(self._stop)
        return app


def _static(name: str) -> str:
    return (resources.files("grouser.console") / "static" / name).read_text(encoding="utf-8")


def serve(source, host: str = "127.0.0.1", port: int = 8765, open_browser: bool = True, print_fn=print):
    """Serve the console until interrupted; prints the URL (and opens it unless told not to)."""
    console = Console(source)
    url = f"http://{host}:{port}/"

    async def announce(app):
        print_fn(url)
        if open_browser:
            import webbrowser

            webbrowser.open(url)

    app = console.app()
    app.on_startup.append(announce)
    web.run_app(app, host=host, port=port, print=None, handle_signals=True)
    return console


class Background:
    """The console served from a thread of its own (tests, scripts): ``url``, ``stop()``."""

    def __init__(self, source, host: str = "127.0.0.1", port: int = 0):
        import threading

        self.console = Console(source)
        self._ready = threading.Event()
        self._loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self._run, args=(host, port), daemon=True)
        self._thread.start()
        if not self._ready.wait(60.0):
            raise RuntimeError("the console server did not start")
        if self.error is not None:
            raise self.error

    def _run(self, host, port):
        asyncio.set_event_loop(self._loop)
        self.error = None
        try:
            self._runner = web.AppRunner(self.console.app())
            self._loop.run_until_complete(self._runner.setup())
            site = web.TCPSite(self._runner, host, port)
            self._loop.run_until_complete(site.start())
            sock = site._server.sockets[0].getsockname()
            self.url = f"http://{host}:{sock[1]}/"
        except Exception as exc:  # handed to the starting thread
            self.error = exc
            self._ready.set()
            return
        self._ready.set()
        self._loop.run_forever()
        self._loop.run_until_complete(self._runner.cleanup())

    def stop(self):
        self._loop.call_soon_threadsafe(self._loop.stop)
        self._thread.join(30.0)
