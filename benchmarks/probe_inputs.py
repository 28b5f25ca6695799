"""Hostile-input probe of ``grouser run`` (grouser issue 17): a corpus of malformed scenario files,
terrain files, overrides and CLI arguments, each run through the command line as a user would,
classified and counted by group.

Each case expects either an error naming a field (``field``: a substring the error message must
contain) or a legal run (``field=None``). A case is

- good: exit 2 with the field named and no traceback, or a legal input that runs (exit 0);
- weak: a clean exit 1 or 2 without the field named (or a legal input refused cleanly);
- bad:  a traceback, a hang (past ``--timeout``), a memory blow-up (past ``--memory`` GiB: the
  process is limited with RLIMIT_AS), or exit 0 on nonsense.

Usage (with the interpreter whose grouser is probed; each case runs in a fork of it)::

    .venv/bin/python benchmarks/probe_inputs.py [--json out.json] [--only GROUP] [--timeout 60]

Runs are shortened with ``--t-end 0.01`` unless the case sets the duration itself. The corpus is
written to a temporary directory; nothing outside it is touched (``-o`` cases use paths inside it,
or /dev/null).
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import struct
import subprocess
import sys
import tempfile
import time
import zlib
from collections import Counter, defaultdict
from pathlib import Path

M113 = ["m113_flat"]
LW = "vehicle.tracks.left"
RW1 = f"{LW}.roadwheels[0]"


def _png_header_only(path: Path, w: int, h: int) -> None:
    # A PNG whose header declares w x h 8-bit gray pixels and whose data is one empty row: a
    # decompression bomb as Pillow sees it, without building the image here.
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"\0" * (w + 1)))
                     + chunk(b"IEND", b""))


def _png_big(path: Path, w: int, h: int) -> None:
    # A real w x h black PNG, written row by row through zlib (small on disk, large decoded).
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    c = zlib.compressobj(9)
    row = b"\0" * (w + 1)
    body = b"".join(c.compress(row) for _ in range(h)) + c.flush()
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
                     + chunk(b"IDAT", body) + chunk(b"IEND", b""))


def corpus(d: Path) -> list[dict]:
    """The cases: dict(group, name, args, field); files are written into ``d``."""
    cases = []

    def add(group, name, args, field, t_end=True):
        cases.append(dict(group=group, name=name, args=list(args), field=field, t_end=t_end))

    def sset(group, name, key, value, field=None, base=M113, t_end=True):
        add(group, name, base + ["--set", f"{key}={value}"], key if field is None else field, t_end)

    def yfile(name, text):
        p = d / name
        p.write_text(text) if isinstance(text, str) else p.write_bytes(text)
        return str(p)

    # --- files: what spec/io.py reads
    good = "vehicle: m113\nterrain: {type: plane}\nduration: 1\n"
    add("files", "latin-1 bytes", [yfile("latin1.yaml", good.encode() + b"name: caf\xe9\n")], "scenario")
    add("files", "utf-16", [yfile("utf16.yaml", good.encode("utf-16"))], "scenario")
    add("files", "binary garbage", [yfile("garbage.yaml", bytes(range(256)) * 8)], "scenario")
    add("files", "NUL bytes", [yfile("nul.yaml", b"vehicle: m113\n\0\0\0\n")], "scenario")
    add("files", "empty", [yfile("empty.yaml", "")], "scenario")
    add("files", "a list", [yfile("list.yaml", "- 1\n- 2\n")], "scenario")
    add("files", "a directory", [str(d)], "scenario")
    add("files", "/dev/zero", ["/dev/zero"], "scenario")
    bomb = "a: &a [x,x,x,x,x,x,x,x,x]\n" + "".join(
        f"{c}: &{c} [*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p}]\n" for p, c in zip("abcdefgh", "bcdefghi"))
    add("files", "alias bomb", [yfile("bomb.yaml", "vehicle: m113\n" + bomb)], "scenario")
    add("files", "nesting 5000 lists", [yfile("deep.yaml", "vehicle: m113\nx: " + "[" * 5000 + "]" * 5000 + "\n")], "scenario")
    add("files", "nesting 3000 maps", [yfile("deepmap.yaml", "vehicle: m113\nx: " + "{a: " * 3000 + "1" + "}" * 3000 + "\n")], "scenario")
    add("files", "bad YAML", [yfile("bad.yaml", "vehicle: [m113\n")], "scenario")
    add("files", "vehicle file binary", [yfile("vbin.yaml", "vehicle: vbin_v.yaml\n")], "vehicle")
    yfile("vbin_v.yaml", b"\xff\xfe\x00garbage\x81")
    add("files", "vehicle file missing", [yfile("vmiss.yaml", "vehicle: nonexistent_v.yaml\n")], "vehicle")
    add("files", "scenario missing", [str(d / "no_such.yaml")], "scenario")
    add("files", "unknown key", [yfile("unk.yaml", good + "durashun: 3\n")], "durashun")
    add("files", "legal file", [yfile("ok.yaml", good)], None)

    # --- numbers: NaN, infinity, absurd sizes through --set and the CLI
    for v in (".nan", ".inf", "-.inf"):
        sset("numbers", f"duration {v}", "duration", v, t_end=False)
        sset("numbers", f"hull.mass {v}", "vehicle.hull.mass", v)
        sset("numbers", f"initial.yaw {v}", "initial.yaw", v)
        sset("numbers", f"wheel x {v}", f"{RW1}.position", f"[{v}, -0.215]")
        sset("numbers", f"plane height {v}", "terrain.height", v)
        sset("numbers", f"kappa {v}", f"{LW}.track.massless.stiffness", v)
    sset("numbers", "gravity -9.81", "gravity", "-9.81")
    sset("numbers", "gravity 0", "gravity", "0")
    sset("numbers", "gravity 1e30", "gravity", "1e30")
    sset("numbers", "gravity nan", "gravity", ".nan")
    sset("numbers", "hull.mass 1e30", "vehicle.hull.mass", "1e30")
    sset("numbers", "hull.mass -1", "vehicle.hull.mass", "-1")
    sset("numbers", "duration 1e7", "duration", "1e7", t_end=False)
    sset("numbers", "step 1e-12", "step", "1e-12")
    sset("numbers", "output_step 1e-12", "output_step", "1e-12")
    sset("numbers", "sample_spacing 1e-9", f"{LW}.track.massless.sample_spacing", "1e-9")
    sset("numbers", "initial.position 1e300", "initial.position", "[1e300, 0]")
    sset("numbers", "drop_height inf", "initial.drop_height", ".inf", base=M113 + ["--set", "initial.settle=false"])
    sset("numbers", "drop_height 1e6", "initial.drop_height", "1e6", base=M113 + ["--set", "initial.settle=false"])
    sset("numbers", "plane height 1e300", "terrain.height", "1e300")
    sset("numbers", "initial.speed 1e300", "initial.speed", "1e300")
    sset("numbers", "sprocket speed 1e300", "driver.left", "1e300")
    sset("numbers", "driver table NaN time", "driver.left", "{table: [[0, 0], [.nan, 1]]}")
    sset("numbers", "hull inertia nan", "vehicle.hull.inertia", "[.nan, 1, 1]")
    sset("numbers", "cg 1e300", "vehicle.hull.cg", "[1e300, 0, 0]")
    sset("numbers", "torsion stiffness inf", f"{RW1}.suspension.stiffness", ".inf")
    sset("numbers", "friction nan", "terrain.friction", ".nan")
    add("numbers", "--t-end 1e400", M113 + ["--t-end", "1e400"], "duration", t_end=False)
    add("numbers", "--t-end -1", M113 + ["--t-end", "-1"], "duration", t_end=False)
    add("numbers", "--t-end nan", M113 + ["--t-end", "nan"], "duration", t_end=False)
    add("numbers", "--dt 0", M113 + ["--dt", "0"], "step")
    add("numbers", "--dt 1e-300", M113 + ["--dt", "1e-300"], "step")
    add("numbers", "legal --set mass", M113 + ["--set", "vehicle.hull.mass=9000"], None)

    # --- units and types
    sset("units", "speed in kg", "driver.left", "5 kg")
    sset("units", "length in s", f"{RW1}.radius", "3 s")
    sset("units", "unknown unit", "duration", "3 parsecs per fortnight", t_end=False)
    sset("units", "string number", "vehicle.hull.mass", "heavy")
    sset("units", "bool", "vehicle.hull.mass", "true")
    sset("units", "list for scalar", "vehicle.hull.mass", "[1, 2]")
    sset("units", "dict for scalar", "duration", "{a: 1}", t_end=False)
    sset("units", "teeth float", f"{LW}.sprocket.teeth", "10.5")
    sset("units", "track model", "track_model", "hover")
    sset("units", "terrain type", "terrain.type", "lava", field="terrain")  # the union is named (DESIGN)
    add("units", "legal units", M113 + ["--set", "vehicle.hull.mass='8 t'"], None)
    add("units", "bad --set path", M113 + ["--set", "vehicle..hull=1"], "overrides")
    add("units", "--set no =", M113 + ["--set", "vehicle"], "--set")
    add("units", "--t-end in kg", M113 + ["--t-end", "5 kg"], "duration", t_end=False)
    add("units", "--track-model bad", M113 + ["--track-model", "hover"], "track_model")

    # --- sizes: what the compiler would allocate
    iso = ["m113_iso_d"]
    sset("sizes", "iso length 1e9", "terrain.length", "1e9", base=iso)
    sset("sizes", "iso resolution 1e-6", "terrain.resolution", "1e-6", base=iso)
    sset("sizes", "iso width 1e7", "terrain.width", "1e7", base=iso)
    sset("sizes", "iso seed -1", "terrain.seed", "-1", base=iso)
    sset("sizes", "iso seed 1e30", "terrain.seed", "1e30", base=iso)
    stairs = ["robot_stairs"]
    sset("sizes", "stairs steps 1e9", "terrain.steps", "1e9", base=stairs)
    sset("sizes", "stairs run 1e-12", "terrain.run", "1e-12", base=stairs)
    sand = ["m113_sand"]
    sset("sizes", "soil cell 1e-5", "terrain.soil_grid.cell", "1e-5", base=sand)
    sset("sizes", "soil extent huge", "terrain.soil_grid", "{extent: [[-1e6, 1e6], [-1e6, 1e6]]}", base=sand)
    sset("sizes", "bump length 1e-300", "terrain", "{type: bump, length: 1e-300}", field="terrain.length")
    sset("sizes", "output 1e9 samples", "output_step", "1e-6", base=M113 + ["--set", "step=1e-6"], t_end=False)
    sset("sizes", "shoes 1e9", f"{LW}.track.shoes", "1000000000")
    sset("sizes", "planes 100", f"{LW}.track.massless.planes", "100")

    # --- terrain files
    def tfile(name, content, ttype, extra=""):
        p = yfile(name, content)
        extra = extra or ("size: [10, 10]" if ttype == "heightmap" else "")
        return yfile(f"scen_{name}.yaml", f"vehicle: m113\nterrain: {{type: {ttype}, file: {p}{', ' + extra if extra else ''}}}\nduration: 1\n")
    add("terrain", "csv garbage", [tfile("g.csv", bytes(range(256)) * 4, "profile")], "terrain.file")
    add("terrain", "csv nan", [tfile("nan.csv", "x,z\n0,0\nnan,1\n", "profile")], "terrain.file")
    add("terrain", "csv decreasing", [tfile("dec.csv", "0,0\n2,0\n1,0\n", "profile")], "terrain.file")
    add("terrain", "csv one row", [tfile("one.csv", "0,0\n", "profile")], "terrain.file")
    add("terrain", "csv 1e300 x", [tfile("big.csv", "0,0\n1e300,0\n", "profile")], "terrain.file")
    add("terrain", "csv 1e300 z", [tfile("bigz.csv", "0,0\n10,1e300\n", "profile")], "terrain.file")
    add("terrain", "png garbage", [tfile("g.png", b"\x89PNG garbage" * 10, "heightmap")], "terrain.file")
    add("terrain", "png is text", [tfile("t.png", "hello", "heightmap")], "terrain.file")
    p = d / "bomb30k.png"
    _png_header_only(p, 30000, 30000)
    add("terrain", "png 30000^2 header", [yfile("scen_bomb30k.yaml", f"vehicle: m113\nterrain: {{type: heightmap, file: {p}, size: [10, 10]}}\n")], "terrain.file")
    p = d / "big12k.png"
    _png_big(p, 12000, 12000)
    add("terrain", "png 12000^2", [yfile("scen_big12k.yaml", f"vehicle: m113\nterrain: {{type: heightmap, file: {p}, size: [10, 10]}}\n")], "terrain.file")
    add("terrain", "png 1x1", [tfile("one.png", b"", "heightmap")], "terrain.file")
    from_png = d / "one.png"
    _png_big(from_png, 1, 1)
    add("terrain", "obj garbage", [tfile("g.obj", bytes(range(256)) * 4, "mesh")], "terrain.file")
    add("terrain", "obj empty", [tfile("e.obj", "", "mesh")], "terrain.file")
    add("terrain", "obj nan vertex", [tfile("n.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n", "mesh")], "terrain.file")
    add("terrain", "obj bad index", [tfile("i.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n", "mesh")], "terrain.file")
    add("terrain", "stl garbage", [tfile("g.stl", b"solid x\n" + bytes(range(256)) * 4, "mesh")], "terrain.file")
    add("terrain", "file is a directory", [yfile("scen_dir.yaml", f"vehicle: m113\nterrain: {{type: profile, file: {d}}}\n")], "terrain.file")
    add("terrain", "file /dev/zero", [yfile("scen_zero.yaml", "vehicle: m113\nterrain: {type: profile, file: /dev/zero}\n")], "terrain.file")
    add("terrain", "heights nan", [yfile("scen_hnan.yaml", "vehicle: m113\nterrain: {type: heightmap, size: [10, 10], heights: [[0, .nan], [0, 0]]}\n")], "terrain.heights")
    add("terrain", "heights ragged", [yfile("scen_hrag.yaml", "vehicle: m113\nterrain: {type: heightmap, size: [10, 10], heights: [[0, 0], [0]]}\n")], "terrain.heights")
    add("terrain", "mesh scale inf", [yfile("scen_minf.yaml", "vehicle: m113\nterrain: {type: mesh, file: bridge.obj, scale: .inf}\n")], "terrain.scale")
    add("terrain", "legal library csv", [yfile("scen_wash.yaml", "vehicle: m113\nterrain: {type: profile, file: washboard.csv}\n")], None)

    # --- geometry: nonsense that validates as numbers
    sset("geometry", "travel nan", f"{RW1}.suspension.travel", "[.nan, .nan]")
    sset("geometry", "travel reversed", f"{RW1}.suspension.travel", "[0.5, -0.6]")
    sset("geometry", "pitch 1e6", f"{LW}.track.pitch", "1e6")
    sset("geometry", "teeth 1e12", f"{LW}.sprocket.teeth", "1000000000000")
    sset("geometry", "wheels overlap", f"vehicle.tracks.left.roadwheels[1].position", "[-0.7, -0.215]",
         field="roadwheels")
    sset("geometry", "wheel radius 10", f"{RW1}.radius", "10", field="roadwheels")
    sset("geometry", "idler in sprocket", f"{LW}.idler.position", "[-0.1, 0.0]", field="idler")
    sset("geometry", "idler travel reversed", f"{LW}.idler.mount.travel", "[0.1, -0.1]")
    sset("geometry", "sides swapped", f"{LW}.y", "-2", field="y")

    # --- output: -o problems
    f = d / "afile"
    f.write_text("x")
    add("output", "-o existing file", M113 + ["-o", str(f)], "-o")
    add("output", "-o under /dev/null", M113 + ["-o", "/dev/null/run"], "-o")
    add("output", "-o under a file", M113 + ["-o", str(f / "run")], "-o")
    ro = d / "readonly"
    ro.mkdir(exist_ok=True)
    ro.chmod(0o500)
    # root writes anywhere: there the run is legal.
    add("output", "-o read-only parent", M113 + ["-o", str(ro / "run")], None if os.geteuid() == 0 else "-o")
    add("output", "-o fresh dir", M113 + ["-o", str(d / "fresh" / "run")], None)
    return cases


def classify(case, rc, out, err, timed_out, wall):
    text = out + err
    if timed_out:
        return "bad", "hang"
    if "Traceback" in text or rc not in (0, 1, 2):  # 98: an exception the CLI let through
        last = [ln for ln in err.strip().splitlines() if ln.strip()][-1:] or [f"rc {rc}"]
        return "bad", "traceback: " + last[0][:160]
    if case["field"] is None:
        return ("good", "ran") if rc == 0 else ("weak", "refused: " + " ".join(err.split())[:160])
    if rc == 0:
        return "bad", "exit 0 on nonsense"
    if case["field"] in text:
        return "good", " ".join(err.split())[:160]
    return "weak", "field not named: " + " ".join(err.split())[:160]


def _run_forked(cmd, timeout, limit, tmp):
    """Run ``grouser <cmd>`` in a forked child of this process (grouser already imported, so a case
    costs its own work, not an interpreter start); (rc, stdout, stderr, timed_out)."""
    out_f, err_f = Path(tmp) / ".probe_out", Path(tmp) / ".probe_err"
    pid = os.fork()
    if pid == 0:  # the child
        code = 99
        try:
            os.chdir(tmp)
            for fd, f in ((1, out_f), (2, err_f)):
                h = os.open(f, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
                os.dup2(h, fd)
            sys.stdout = open(1, "w", closefd=False)
            sys.stderr = open(2, "w", closefd=False)
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
            from grouser.cli import app
            try:
                app(args=cmd, prog_name="grouser", standalone_mode=True)
                code = 0
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
            except BaseException:
                import traceback
                sys.stderr.write(traceback.format_exc())
                code = 98
        finally:
            try:
                sys.stdout.flush()
                sys.stderr.flush()
            finally:
                os._exit(code)
    t0 = time.perf_counter()
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        if time.perf_counter() - t0 > timeout:
            os.kill(pid, 9)
            os.waitpid(pid, 0)
            return None, "", "", True
        time.sleep(0.02)
    rc = os.waitstatus_to_exitcode(status)
    read = lambda f: f.read_text(errors="replace") if f.exists() else ""
    return rc, read(out_f), read(err_f), False


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--grouser", help="run this grouser executable per case (slow: an interpreter "
                                      "start each) instead of forking this interpreter's grouser")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds before a case is a hang")
    ap.add_argument("--memory", type=float, default=4.0, help="GiB of address space per case")
    ap.add_argument("--only", help="run only this group")
    ap.add_argument("--names", help="run only the cases of these names (comma-separated)")
    ap.add_argument("--json", help="write every case's outcome here")
    args = ap.parse_args(argv)
    limit = int(args.memory * 2 ** 30)
    if not args.grouser:
        import grouser.cli  # noqa: F401  (imported once, before the forks)
        import grouser.sim.run  # noqa: F401

    def preexec():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    with tempfile.TemporaryDirectory(prefix="grouser-probe-") as tmp:
        d = Path(tmp)
        names = set(args.names.split(",")) if args.names else None
        cases = [c for c in corpus(d) if (not args.only or c["group"] == args.only)
                 and (names is None or c["name"] in names)]
        rows = []
        for i, c in enumerate(cases):
            cmd = ["run", *c["args"]]
            if "-o" not in c["args"]:
                cmd += ["-o", str(d / "out" / f"case{i}")]
            if c["t_end"] and "--t-end" not in c["args"]:
                cmd += ["--t-end", "0.01"]
            t0 = time.perf_counter()
            if args.grouser:
                try:
                    p = subprocess.run([args.grouser, *cmd], capture_output=True, text=True, errors="replace",
                                       timeout=args.timeout, preexec_fn=preexec, cwd=tmp,
                                       env={**os.environ, "COLUMNS": "200"})
                    rc, out, err, to = p.returncode, p.stdout, p.stderr, False
                except subprocess.TimeoutExpired:
                    rc, out, err, to = None, "", "", True
            else:
                rc, out, err, to = _run_forked(cmd, args.timeout, limit, tmp)
            verdict, why = classify(c, rc, out, err, to, time.perf_counter() - t0)
            rows.append(dict(group=c["group"], name=c["name"], verdict=verdict, why=why, rc=rc,
                             wall=round(time.perf_counter() - t0, 2)))
            print(f"{verdict:4s} {c['group']:9s} {c['name']:28s} {why}", flush=True)
        (d / "readonly").chmod(0o700)
    counts = defaultdict(Counter)
    for r in rows:
        counts[r["group"]][r["verdict"]] += 1
        counts["all"][r["verdict"]] += 1
    print(f"\n{'group':10s} {'tried':>5s} {'good':>5s} {'weak':>5s} {'bad':>5s}")
    for g, c in counts.items():
        print(f"{g:10s} {sum(c.values()):5d} {c['good']:5d} {c['weak']:5d} {c['bad']:5d}")
    if args.json:
        Path(args.json).write_text(json.dumps({"cases": rows, "counts": {g: dict(c) for g, c in counts.items()}},
                                              indent=1))


if __name__ == "__main__":
    main()
