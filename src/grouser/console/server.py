"""The console's web server: one aiohttp application on one asyncio loop (grouser drive / view).

    GET /              the page (static/index.html; three.js is vendored in static/vendor)
    GET /api/state     JSON: time and the chassis channels (chassis.pos.x, chassis.yaw, ...)
    GET /api/scenes    JSON: the training scenes the picker lists
    GET /ws            websocket: the scene once (and again after a scene change), then frames
                       at FRAME_HZ and the soil's changed cells at RUT_HZ; the page sends its
                       controls back as small JSON messages

Why aiohttp: HTTP, static files and websockets in one well-kept asyncio package, with no
framework around it. The page only draws and sends inputs; the physics stays in this process.

A drive is paced by sim/realtime.py run_realtime, 1 ms frames, the pacer ``grouser realtime``
uses, so the HUD's overruns are its overruns. Everything else runs in the frames' slack, on the
same thread (``Console._slack``): each frame, after its steps, the jobs that are due and whose
last cost fits before the deadline less the pacer's spin run: the page's controls into the
inputs, a frame (peek, JSON) every 1 / FRAME_HZ, the changed soil cells every 1 / RUT_HZ, and
one turn of the asyncio loop (sockets, HTTP). One thread, so the simulation, the sockets and
/api/state never race and nothing waits for the GIL: a server thread beside the pacer would
hold the GIL up to Python's 5 ms switch interval whenever the pacer wakes. A pause, reset or
scene change ends the paced run; the server does it and starts another.
"""
from __future__ import annotations

import asyncio
import json
import math
import threading
import time as _time
from importlib import resources

from aiohttp import WSMsgType, web

from ..errors import SpecError

FRAME_HZ = 40.0        # frames a second to the page (the issue asks for >= 30)
RUT_HZ = 5.0           # soil updates a second: ruts deepen over seconds, not frames
PERIOD = 1e-3          # s, the pacer's frame
MARGIN = 2.0           # a slack job runs where twice its last cost fits: its cost varies
SEGMENT = 60.0         # s of simulated time one run_realtime covers (its stats' arrays)


def _dumps(msg) -> str:
    return json.dumps(msg, separators=(",", ":"), allow_nan=False, default=_nan_safe)


def _frame_text(msg) -> str:
    """A frame's JSON; NaN and inf (a diverged run) cleaned only where there are any."""
    text = json.dumps(msg, separators=(",", ":"))
    return _dumps(_clean(msg)) if ("NaN" in text or "Infinity" in text) else text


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

    def __init__(self, source, threaded: bool = False, priority: int | None = None):
        self.source = source
        #: the pacer's SCHED_FIFO priority (sim/realtime.py; None: the normal scheduler)
        self.priority = priority
        #: the asyncio loop in a thread of its own beside the pacer (measured against the
        #: default, the loop turned in the frames' slack: benchmarks/console_realtime.py)
        self.threaded = threaded
        self.sockets: set = set()
        self.bytes_sent = 0
        self.frames_sent = 0
        self.rut_bytes = 0
        self.ruts_sent = 0
        self.stopping = False
        self._scene = None
        self._loop = None
        self._loop_thread = None
        self.cost = {"frame": 2e-4, "ruts": 3e-4, "loop": 1e-4}   # s, each slack job's last cost
        self.skipped = dict.fromkeys(self.cost, 0)                  # frames a due job waited
        self.late = dict.fromkeys(self.cost, 0)                     # jobs that ended past the deadline

    def scene_text(self) -> str:
        if self._scene is None:
            self._scene = _dumps(_clean(self.source.scene()))
        return self._scene

    # -- handlers --------------------------------------------------------------------------

    async def index(self, request):
        return self._file("index.html")

    async def static(self, request):
        return self._file(request.match_info["name"])

    def _file(self, name: str):
        """The page's files from memory: aiohttp's file responses stat and read the file in the
        default executor's threads, whose turns (and the GIL they take) fell inside the paced
        frames while the page loaded."""
        body = STATIC.get(name)
        if body is None:
            raise web.HTTPNotFound()
        kind = _TYPES.get(name.rsplit(".", 1)[-1], "application/octet-stream")
        return web.Response(body=body, content_type=kind, charset="utf-8" if kind.startswith("text/") else None)

    async def state(self, request):
        st = self.source.state()
        st.update(bytes_per_frame=(self.bytes_sent / self.frames_sent) if self.frames_sent else None,
                  frames_sent=self.frames_sent, clients=len(self.sockets),
                  bytes_per_ruts=(self.rut_bytes / self.ruts_sent) if self.ruts_sent else None,
                  ruts_sent=self.ruts_sent, slack={"skipped": self.skipped, "late": self.late})
        return web.json_response(_clean(st), dumps=_dumps)

    async def scenes(self, request):
        return web.json_response(self.source.scene().get("scenes", []) if self.source.mode == "drive" else [])

    async def socket(self, request):
        ws = web.WebSocketResponse(heartbeat=30.0)
        await ws.prepare(request)
        await self._send_scene(ws, self.source.ruts(everything=True))
        self.sockets.add(ws)
        try:
            async for msg in ws:
                if msg.type != WSMsgType.TEXT:
                    continue
                try:
                    self.source.command(json.loads(msg.data))
                except (SpecError, ValueError, TypeError, KeyError) as err:
                    await ws.send_str(_dumps({"type": "error", "message": str(err)}))
        finally:
            self.sockets.discard(ws)
        return ws

    async def _send_scene(self, ws, ruts) -> None:
        """The scene, then the soil's cells ``ruts`` (source.ruts(everything=True)) if any: what
        a page needs to draw, on connecting or after a scene change."""
        await ws.send_str(self.scene_text())
        if ruts:
            await ws.send_str(_dumps(ruts))

    def _broadcast(self, text: str) -> None:
        """Queue ``text`` to every open socket (sent in the loop's next turn)."""
        if self.threaded and threading.current_thread() is not self._loop_thread:
            self._loop.call_soon_threadsafe(self._queue, text)
        else:
            self._queue(text)

    def _queue(self, text: str) -> None:
        for ws in list(self.sockets):
            if not ws.closed:
                self._loop.create_task(ws.send_str(text))

    def _send_frame(self) -> None:
        text = _frame_text(self.source.frame())
        self._broadcast(text)
        self.bytes_sent += len(text)
        self.frames_sent += 1

    def _send_ruts(self) -> None:
        msg = self.source.ruts()
        if msg:
            text = _dumps(msg)
            self._broadcast(text)
            self.rut_bytes += len(text)
            self.ruts_sent += 1

    # -- running -----------------------------------------------------------------------------

    def run(self, loop) -> None:
        """Serve until ``stopping`` (or Ctrl-C): a drive paced by run_realtime, a replay by
        the loop's own clock."""
        self._loop = loop
        if self.source.mode != "drive":
            loop.run_until_complete(self._replay())
        elif not self.threaded:
            self._drive()
        else:
            self._loop_thread = threading.Thread(target=loop.run_forever, daemon=True)
            self._loop_thread.start()
            try:
                self._drive()
            finally:
                loop.call_soon_threadsafe(loop.stop)
                self._loop_thread.join(30.0)

    def _await(self, coro):
        """Run ``coro`` on the loop, from the pacer's thread, and wait for it."""
        if self.threaded:
            return asyncio.run_coroutine_threadsafe(coro, self._loop).result()
        return self._loop.run_until_complete(coro)

    def _drive(self) -> None:
        from ..sim.realtime import run_realtime

        src = self.source
        while not self.stopping:
            if src.apply_pending() == "scene":
                self._scene = None
                ruts = src.ruts(everything=True)
                for ws in list(self.sockets):
                    self._await(self._send_scene(ws, ruts))
            if src.paused:
                self._await(self._idle())
                continue
            sim = src.sim
            # The history buffer grows here, between runs, not by a copy inside a frame.
            need = sim._rec + int(SEGMENT / (sim._rec_every * sim.dt)) + 2
            if sim._record and need > sim._out.shape[0]:
                sim._grow(need)
            self._due = {"frame": 0.0, "ruts": 0.0}
            # The scene's text is built here, between runs: built in a frame, for the first page
            # that connects, it took a few milliseconds of one frame's slack.
            self.scene_text()
            # 1 ms frames; a scenario whose step is longer (soft soil's 2 ms) a step a frame.
            stats = run_realtime(sim, period=max(PERIOD, sim.dt), duration=SEGMENT, slack=self._slack,
                                 priority=self.priority)
            src.add_pacer(stats)
            if stats["interrupted"]:
                raise KeyboardInterrupt

    def _slack(self, k: int, deadline: float, overruns: int) -> bool:
        """run_realtime's hook (see the module docstring); True ends the paced run."""
        from ..sim.realtime import SPIN

        src = self.source
        if self.stopping or src.pending is not None or src.paused:
            return True
        src.live_overruns = overruns
        if src.dirty:
            src.push_inputs()
        clock = _time.perf_counter
        for job, every in (("frame", 1.0 / FRAME_HZ), ("ruts", 1.0 / RUT_HZ), ("loop", 0.0)):
            now = clock()
            if job != "loop" and now < self._due[job]:
                continue
            if job == "loop" and self.threaded:
                continue
            if deadline - now - SPIN < MARGIN * self.cost[job]:
                # Waits for a frame with room; a cost once measured high decays, so a stall
                # (the scheduler took the core mid-job) does not shut the job out for good.
                self.skipped[job] += 1
                self.cost[job] *= 0.97
                continue
            if job == "frame":
                src.refresh()          # /api/state reads these values too
                if self.sockets:
                    self._send_frame()
            elif job == "ruts":
                self._send_ruts()
            else:
                self._loop.call_soon(self._loop.stop)
                self._loop.run_forever()
            end = clock()
            spent = end - now
            if end > deadline:
                self.late[job] += 1
            self.cost[job] = 0.7 * self.cost[job] + 0.3 * spent
            if job != "loop":
                self._due[job] = max(self._due[job] + every, now)
        return False

    async def _idle(self):
        """Paused: the page still gets frames (its HUD says PAUSED) until resumed."""
        src = self.source
        while not self.stopping and src.paused and src.pending is None:
            src.refresh()
            self._send_frame()
            await asyncio.sleep(1.0 / FRAME_HZ)

    async def _replay(self):
        period = 1.0 / FRAME_HZ
        last = _time.perf_counter()
        while not self.stopping:
            now = _time.perf_counter()
            self.source.advance(now - last)
            last = now
            if self.sockets:
                self._send_frame()
            await asyncio.sleep(max(0.0, period - (_time.perf_counter() - now)))

    async def shutdown(self):
        for ws in list(self.sockets):
            await ws.close()
        self.source.save()

    def app(self) -> web.Application:
        app = web.Application()
        app.router.add_get("/", self.index)
        app.router.add_get("/api/state", self.state)
        app.router.add_get("/api/scenes", self.scenes)
        app.router.add_get("/ws", self.socket)
        app.router.add_get("/static/{name:.+}", self.static)
        return app


def _files() -> dict[str, bytes]:
    """Every file of the page (console/static), by its path under it, read once at import."""
    root = resources.files("grouser.console") / "static"
    out, todo = {}, [(root, "")]
    while todo:
        folder, prefix = todo.pop()
        for item in folder.iterdir():
            if item.is_dir():
                todo.append((item, prefix + item.name + "/"))
            else:
                out[prefix + item.name] = item.read_bytes()
    return out


STATIC = _files()
_TYPES = {"html": "text/html", "js": "text/javascript", "css": "text/css", "png": "image/png", "json": "application/json"}


def _start(console, loop, host, port):
    """The app's runner and site on ``loop``; returns (runner, url)."""
    runner = web.AppRunner(console.app(), handle_signals=False)
    loop.run_until_complete(runner.setup())
    site = web.TCPSite(runner, host, port)
    loop.run_until_complete(site.start())
    bound = site._server.sockets[0].getsockname()
    return runner, f"http://{host}:{bound[1]}/"


def _finish(console, loop, runner):
    loop.run_until_complete(console.shutdown())
    loop.run_until_complete(runner.cleanup())


def serve(source, host: str = "127.0.0.1", port: int = 8765, open_browser: bool = True, print_fn=print,
          threaded: bool = False, priority: int | None = None):
    """Serve the console until interrupted (Ctrl-C); prints the URL (and opens it unless told not to).
    ``priority``: run the drive's pacer under SCHED_FIFO (sim/realtime.py)."""
    console = Console(source, threaded, priority)
    loop = asyncio.new_event_loop()
    asyncio.set_event_loop(loop)
    runner, url = _start(console, loop, host, port)
    print_fn(url)
    if open_browser:
        import webbrowser

        webbrowser.open(url)
    try:
        console.run(loop)
    except KeyboardInterrupt:
        pass
    finally:
        _finish(console, loop, runner)
        loop.close()
    return console


class Background:
    """The console served from a thread of its own (tests, scripts): ``url``, ``stop()``."""

    def __init__(self, source, host: str = "127.0.0.1", port: int = 0):
        self.console = Console(source)
        self.error = None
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
        try:
            runner, self.url = _start(self.console, self._loop, host, port)
        except Exception as exc:  # handed to the starting thread
            self.error = exc
            self._ready.set()
            return
        self._ready.set()
        try:
            self.console.run(self._loop)
        finally:
            _finish(self.console, self._loop, runner)

    def stop(self):
        self.console.stopping = True
        self._thread.join(30.0)
