"""Animation of a Result in the hull's own frame: a side view and a top view, as a GIF or an MP4.

The views follow the hull. Both are drawn in its heading frame: u along the hull's x axis
projected on the horizontal, v to its left, w up (ISO 8855 axes, x forward, y left, z up), with
the origin at the hull centre (side view: height above the ground under it). Projecting on the
hull's axis, not on world x, keeps the running gear on the hull in a pivot turn; the top view
turns with the hull (the world's grid and the path turn instead, with an arrow for world x), and
the side view keeps the world's vertical, so pitch on a slope shows. Every view's extent comes
from the bodies' actual positions in that frame over the whole run: nothing is clipped.

Side view: the ground along the hull's heading line (Result.ground is the ground height along
the path's x, exact on ground that varies along x only), the hull box's silhouette, the near
(right) track's wheels with spokes turning at the wheel's spin angle (sprocket: its recorded
speed integrated; idler and road wheels: the track speed over their radius, rolling on the
belt), and the track: every shoe of a segmented chain as a plate at its recorded pose, else
the convex hull of the wheel circles. Top view: the hull, both tracks (shoes, or a rectangle
spanning the wheels) and the path.

Playback is at real time by default: frames are ``1/fps`` s apart on screen and ``speed/fps``
s apart in the run; the title says the speed. Axes never change, so they are drawn once and each
frame blits only the moving artists onto that background (a full redraw is ~50 ms a frame, a
blit a few ms). GIF frames go to Pillow (one palette for all frames), MP4 frames to ffmpeg
(imageio-ffmpeg's binary).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.figure import Figure
from matplotlib.font_manager import FontProperties, findfont
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon
from matplotlib.transforms import IdentityTransform
from PIL import Image, ImageDraw, ImageFont

from ..errors import SpecError
from ..results.frames import rotate, to_body, to_world
from ..results.io import atomic_path
from ..results.result import Result
from .labels import axis_label

DPI = 80
FORMATS = (".gif", ".mp4")
_GRID = 1.0        # m between the world-fixed grid lines
_MARGIN = 0.25     # m around the bodies in every view
_CIRCLE = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
_RIM_ANGLE = np.linspace(0.0, 2 * np.pi, 48, endpoint=False)
_RIM = np.column_stack([np.cos(_RIM_ANGLE), np.sin(_RIM_ANGLE)])   # a wheel's outline, unit radius
_HEAD = 7.0        # px: the world-x arrow's head, length and width
_SPOKES = 3        # marks per wheel, so a turning wheel is seen to turn
_NEAR = "right"    # the side facing a viewer of the x-z view (x right, z up: looking along +y)
_NORTH = (1.07, 0.5)   # axes fraction of the top view's world-x arrow (right of the view)
_COLOURS = 128     # GIF palette size
_HULL_STYLE = {"fc": "#8fa37a", "ec": "#2f3b24", "closed": True, "animated": True}
_SHOE_STYLE = {"facecolors": "#3a3a3a", "edgecolors": "#111111", "linewidths": 0.4, "animated": True}


def frame_plan(duration: float, fps: int = 20, speed: float = 1.0, max_frames: int = 300):
    """(times, delay, fps, speed): the run times of the frames (s from the start), the delay
    between frames on screen (s, a whole number of centiseconds, GIF's unit: at most 50 frames/s),
    the frame rate (rounded) and the playback speed: ``speed`` times real time, faster where that
    needs more than ``max_frames`` frames (the frames then span the run at the rate asked)."""
    if speed <= 0:
        raise SpecError("speed", speed, "a playback factor > 0 (1: real time)")
    # At most 50 frames/s: browsers play GIF delays under 2 cs as 10 cs, far slower than asked.
    delay = max(2, round(100 / max(1, min(int(fps), 50)))) / 100
    if duration / (delay * speed) + 1 > max_frames + 1e-9:
        speed = duration / (delay * max(max_frames - 1, 1))
    step = delay * speed
    times = np.arange(int(np.floor(duration / step + 1e-9)) + 1) * step
    return times, delay, round(1 / delay), speed


def animate(result: Result, out, fps: int = 20, max_frames: int = 300, speed: float = 1.0) -> Path:
    """Write the animation to ``out`` (``.gif`` or ``.mp4`` by its suffix), ``speed`` times real
    time (1: real time) at ``fps`` frames/s, at most ``max_frames`` frames (``frame_plan``).

    Needs a body of kind 'hull' with a recorded pose; wheels (kind 'wheel') and shoes
    (``<side>.shoe<k>`` poses) are drawn if present. Returns the path written.
    """
    out = Path(out)
    if out.suffix.lower() not in FORMATS:
        raise SpecError("out", str(out), f"allowed suffixes: {', '.join(FORMATS)}")
    hull = next((n for n, b in result.bodies.items() if b.get("kind") == "hull"), None)
    if hull not in result.poses:
        raise SpecError("result", "bodies", "the animation needs a body of kind 'hull' with a recorded pose")
    if len(result) == 0:
        raise SpecError("result", "time", "the result holds no samples to animate")
    times, delay, fps, speed = frame_plan(result.duration, fps, speed, max_frames)
    t = result.time - result.time[0]
    idx = np.clip(np.searchsorted(t, times - 1e-9), 0, len(result) - 1)
    geo = geometry(result, hull, idx)

    fig = Figure(figsize=(8, 6.4), dpi=DPI, layout="constrained")
    canvas = FigureCanvasAgg(fig)
    side, top = fig.subplots(2, 1, height_ratios=[geo["side_box"][3] - geo["side_box"][2],
                                                  geo["top_box"][3] - geo["top_box"][2]])
    art = _artists(side, top, geo)
    fig.suptitle(f"{_what(result)} · playback {_speed_text(speed)} ({fps} frames/s)", fontsize="medium")
    # Lay out and draw the static part once, then freeze the layout for the blits.
    canvas.draw()
    fig.set_layout_engine("none")
    background = canvas.copy_from_bbox(fig.bbox)

    clock = _Clock(fig, side)

    def frame(k: int) -> Image.Image:
        canvas.restore_region(background)
        for a in _update(art, geo, k, times[k]):
            fig.draw_artist(a)
        im = Image.frombuffer("RGBA", canvas.get_width_height(), canvas.buffer_rgba(), "raw", "RGBA", 0, 1).convert("RGB")
        clock.draw(im, f"t = {times[k]:6.2f} s   x = {geo['world_x'][k]:7.2f} m   "
                       f"yaw = {np.degrees(geo['yaw'][k]):6.1f}°")
        return im

    if out.suffix.lower() == ".mp4":
        return _write_mp4(out, (frame(k) for k in range(len(idx))), 1 / delay, canvas.get_width_height())
    # One palette for all frames, from the first and last (which hold every colour drawn): mapping
    # onto a fixed palette is ~40x faster than quantizing each frame and does not flicker.
    first, last = frame(0), frame(len(idx) - 1)
    both = Image.new("RGB", (first.width, 2 * first.height))
    both.paste(first, (0, 0))
    both.paste(last, (0, first.height))
    palette = both.quantize(colors=_COLOURS)
    frames = [frame(k).quantize(palette=palette, dither=Image.Dither.NONE) for k in range(len(idx))]
    with atomic_path(out) as tmp:
        frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:],
                       duration=round(1000 * delay), loop=0)
    return out


class _Clock:
    """The frame's clock line in the side view's top-left corner, drawn by Pillow onto the grabbed
    frame in matplotlib's own monospace font at the size matplotlib would draw it ('small'):
    laying out and rendering a changing text in matplotlib cost half of every frame."""

    def __init__(self, fig, ax):
        prop = FontProperties(family="monospace", size="small")
        self.font = ImageFont.truetype(findfont(prop), round(prop.get_size_in_points() * fig.dpi / 72))
        x, y = ax.transAxes.transform((0.01, 0.97))
        self.xy = (x, fig.bbox.height - y)

    def draw(self, im: Image.Image, text: str) -> None:
        ImageDraw.Draw(im).text(self.xy, text, font=self.font, fill=(0, 0, 0), anchor="la")


def _write_mp4(out: Path, frames, fps: float, size) -> Path:
    """H.264 MP4 through the ffmpeg binary imageio-ffmpeg ships; a SpecError without it."""
    try:
        import imageio_ffmpeg

        imageio_ffmpeg.get_ffmpeg_exe()
    except (ImportError, RuntimeError) as exc:
        raise SpecError("out", str(out), f"MP4 needs ffmpeg (pip install imageio-ffmpeg: {exc}); "
                                         "write a .gif instead") from None
    with atomic_path(out) as tmp:
        writer = imageio_ffmpeg.write_frames(str(tmp), size, fps=fps, codec="libx264", pix_fmt_in="rgb24",
                                             quality=7, macro_block_size=16, ffmpeg_log_level="error")
        writer.send(None)
        for im in frames:
            writer.send(im.tobytes())
        writer.close()
    return out


def _speed_text(speed: float) -> str:
    return "real time (1x)" if abs(speed - 1.0) < 1e-9 else f"{speed:.3g}x real time"


def _what(result: Result) -> str:
    parts = [str(result.meta[k]) for k in ("vehicle", "track_model") if result.meta.get(k)]
    return " · ".join(parts) or "result"


# --- the hull's heading frame ------------------------------------------------------------------

def heading_frame(result: Result, hull: str, idx: np.ndarray):
    """(centre (n, 3), yaw (n,), ground height under the centre (n,)) of frames ``idx``: the
    frame's origin is the hull box's centre, its u axis the hull's x axis on the horizontal."""
    pose = result.poses[hull][idx]
    x0, x1, y0, y1, z0, z1 = result.bodies[hull]["box"]
    centre = to_world(pose, np.array([[(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2]]))[:, 0, :]
    ax = rotate(pose[:, 3:], np.array([[1.0, 0.0, 0.0]]))[:, 0, :]
    yaw = np.arctan2(ax[:, 1], ax[:, 0])
    ground = _ground_z(result, centre[:, 0]) if result.ground else np.zeros(len(idx))
    return centre, yaw, ground


def to_heading(points: np.ndarray, centre: np.ndarray, yaw: np.ndarray, ground: np.ndarray) -> np.ndarray:
    """World points (n, m, 3) -> (n, m, 3) heading-frame (u, v, w): u along the hull's heading,
    v to its left, w the height above the ground under the hull centre."""
    d = points - centre[:, None, :]
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1],
                     points[..., 2] - ground[:, None]], axis=-1)


def _ground_z(result: Result, x):
    return np.interp(x, result.ground["x"], result.ground["z"])


def _shoes(result: Result) -> dict[str, list[str]]:
    """Per side, the shoe bodies with recorded poses, in chain order."""
    out: dict[str, list[str]] = {}
    for side in ("left", "right"):
        names, k = [], 1
        while f"{side}.shoe{k}" in result.poses:
            names.append(f"{side}.shoe{k}")
            k += 1
        if names:
            out[side] = names
    return out


def _shoe_size(result: Result, side: str, names: list[str]) -> tuple[float, float, float]:
    """(length along the chain, width, thickness) of one side's shoes, m: the track's pitch and
    width from the scenario where it says, else the spacing of the shoes' centres."""
    tracks = (result.scenario.get("vehicle") or {}).get("tracks") or {}
    # vehicle.tracks.<side>.track; a mirrored right side ('right: mirror') is the left's.
    assembly = tracks.get(side) if isinstance(tracks.get(side), dict) else tracks.get("left")
    track = (assembly.get("track") if isinstance(assembly, dict) else None) or {}
    first = np.stack([result.poses[n][0, :3] for n in names])
    spacing = float(np.median(np.linalg.norm(np.diff(first, axis=0), axis=1))) if len(names) > 1 else 0.15
    pitch = float(track.get("pitch") or spacing)
    width = float(track.get("width") or 2.5 * pitch)
    return pitch, width, 0.25 * pitch


def _spin(result: Result, name: str, body: dict) -> np.ndarray:
    """(nt,) spin angle of a wheel about the hull's y axis, rad (positive: rolling forward): its
    own angular speed channel integrated (``<wheel>.speed``; a sprocket's is recorded), else the
    track speed over its radius (a wheel rolling on the belt), else zero."""
    side = body.get("side", "")
    own = f"{name}.speed"
    if own in result.data and result.units.get(own) == "rad/s":
        w = result[own]
    elif f"{side}.track.speed" in result.data:
        w = result[f"{side}.track.speed"] / max(float(body.get("radius", 1.0)), 1e-6)
    else:
        return np.zeros(len(result))
    w = np.nan_to_num(w)
    return np.concatenate([[0.0], np.cumsum(0.5 * (w[1:] + w[:-1]) * np.diff(result.time))])


def geometry(result: Result, hull: str, idx: np.ndarray) -> dict:
    """Every outline of every frame ``idx`` in the heading frame, and each view's extent."""
    pose = result.poses[hull][idx]
    centre, yaw, ground = heading_frame(result, hull, idx)
    view = lambda pts: to_heading(pts, centre, yaw, ground)  # noqa: E731
    x0, x1, y0, y1, z0, z1 = result.bodies[hull]["box"]
    corners = np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)])
    box = view(to_world(pose, corners))
    wheels = {n: b for n, b in result.bodies.items() if b.get("kind") == "wheel" and n in result.poses}
    # Hull pitch in the side view: the angle of the hull's x axis in the (u, w) plane.
    ax = view(to_world(pose, np.array([[1.0, 0.0, 0.0]])))[:, 0, :] - view(pose[:, None, :3])[:, 0, :]
    tilt = np.arctan2(ax[:, 2], ax[:, 0])
    # The near side faces the viewer; a planar half-vehicle has only one side, drawn whichever.
    sides = {b.get("side") for b in wheels.values()} | set(_shoes(result))
    near_side = _NEAR if _NEAR in sides or not sides else sorted(sides)[0]
    near = []
    for n, b in wheels.items():
        if b.get("side") != near_side:
            continue
        c = view(result.poses[n][idx][:, None, :3])[:, 0, :]
        near.append({"name": n, "centre": c[:, [0, 2]], "radius": float(b["radius"]),
                     "angle": tilt - _spin(result, n, b)[idx]})
    shoes = _shoes(result)
    shoe_side, shoe_top = [], []
    for side, names in shoes.items():
        length, width, thick = _shoe_size(result, side, names)
        plate = np.array([[-length / 2, -width / 2, -thick], [length / 2, -width / 2, -thick],
                          [length / 2, width / 2, -thick], [-length / 2, width / 2, -thick]])
        for n in names:
            p = result.poses[n][idx]
            if side == near_side:
                face = np.array([[-length / 2, 0, -thick], [length / 2, 0, -thick], [length / 2, 0, 0],
                                 [-length / 2, 0, 0]]) * [0.92, 1, 1]
                shoe_side.append(view(to_world(p, face))[:, :, [0, 2]])
            shoe_top.append(view(to_world(p, plate * [0.92, 1, 1]))[:, :, :2])
    rims = [w["centre"][:, None, :] + w["radius"] * np.stack([np.cos(_CIRCLE), np.sin(_CIRCLE)], -1)
            for w in near]
    tracks = [] if shoes else [r for r in (_track_rect(pose, [(result.poses[n][idx], b) for n, b in wheels.items()
                                                              if b.get("side") == s]) for s in ("left", "right"))
                               if r is not None]
    tracks = [view(r)[:, :, :2] for r in tracks]
    geo = {
        "side_hull": [_convex_hull(b[:, [0, 2]]) for b in box],
        "top_hull": [_convex_hull(b[:, [0, 1]]) for b in box],
        "wheels": near,
        "track_side": [] if shoes or not rims else [_convex_hull(np.concatenate(pts)) for pts in zip(*rims)],
        "shoe_side": np.stack(shoe_side, 1) if shoe_side else None,   # (n, nshoe, 4, 2)
        "shoe_top": np.stack(shoe_top, 1) if shoe_top else None,
        "tracks": tracks,
        "ground_xz": (result.ground["x"], result.ground["z"]) if result.ground else None,
        "tilt": tilt, "path": pose[:, :3], "centre": centre, "yaw": yaw, "ground": ground, "world_x": centre[:, 0],
    }
    # Extents over the whole run, from everything drawn, with a margin.
    side_pts = [box[:, :, [0, 2]].reshape(-1, 2)] + [r.reshape(-1, 2) for r in rims]
    top_pts = [box[:, :, :2].reshape(-1, 2)] + [r.reshape(-1, 2) for r in tracks]
    if shoe_side:
        side_pts.append(geo["shoe_side"].reshape(-1, 2))
    if shoe_top:
        top_pts.append(geo["shoe_top"].reshape(-1, 2))
    side_pts.append(np.array([[0.0, 0.0]]))  # the ground under the hull
    geo["side_box"] = _extent(np.concatenate(side_pts))
    geo["top_box"] = _extent(np.concatenate(top_pts))
    return geo


def _extent(points: np.ndarray) -> tuple[float, float, float, float]:
    finite = points[np.all(np.isfinite(points), axis=1)]
    lo, hi = finite.min(0) - _MARGIN, finite.max(0) + _MARGIN
    return float(lo[0]), float(hi[0]), float(lo[1]), float(hi[1])


def _track_rect(pose, wheels) -> np.ndarray | None:
    """(n, 4, 3) world rectangle of one track seen from above: front to rear wheel, its width."""
    if not wheels:
        return None
    local = to_body(pose, np.stack([p[:, :3] for p, _ in wheels], axis=1))
    radius = np.array([b["radius"] for _, b in wheels])
    half = max(b.get("width", 0.2) for _, b in wheels) / 2
    front, rear = (local[:, :, 0] + radius).max(1), (local[:, :, 0] - radius).min(1)
    y, z = local[:, :, 1].mean(1), local[:, :, 2].mean(1)
    rect = np.stack([np.stack([front, y + half, z], -1), np.stack([rear, y + half, z], -1),
                     np.stack([rear, y - half, z], -1), np.stack([front, y - half, z], -1)], axis=1)
    return to_world(pose, rect)


def _convex_hull(points: np.ndarray) -> np.ndarray:
    """Andrew's monotone chain: the hull of (m, 2) points, counter-clockwise, (k, 2)."""
    pts = sorted(map(tuple, points))

    def half(seq):
        out: list = []
        for p in seq:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (p[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return np.array(half(pts) + half(reversed(pts)))


# --- drawing -----------------------------------------------------------------------------------

def _artists(side, top, geo: dict) -> dict:
    """Static decorations, and every moving artist (animated=True: left out of the background)."""
    for ax, box, title, ylabel in ((side, geo["side_box"], "side view from the right, in the hull's heading",
                                    axis_label("height above ground", "m")),
                                   (top, geo["top_box"], "top view, turning with the hull",
                                    axis_label("left of the hull centre", "m"))):
        ax.set_xlim(box[0], box[1])
        ax.set_ylim(box[2], box[3])
        ax.set_aspect("equal", adjustable="box")
        ax.set_title(title, fontsize="small")
        ax.set_ylabel(ylabel, fontsize="small")
        ax.set_xlabel(axis_label("ahead of the hull centre", "m"), fontsize="small")
        ax.tick_params(labelsize="x-small")

    def grid(ax):
        return ax.add_collection(LineCollection([], colors="0.85", linewidths=0.8, animated=True))
    shoe = lambda ax: ax.add_collection(PolyCollection([], **_SHOE_STYLE))  # noqa: E731
    return {
        "grid_side": grid(side), "grid_top": grid(top),
        "ground_fill": side.add_patch(Polygon(np.zeros((3, 2)), fc="#d8cdb8", ec="none", animated=True)),
        "ground": side.plot([], [], color="#6b5a3e", linewidth=1.5, animated=True)[0],
        "side_hull": side.add_patch(Polygon(geo["side_hull"][0], **_HULL_STYLE)),
        "track_side": side.plot([], [], color="#222222", linewidth=2.5, animated=True)[0],
        "shoe_side": shoe(side),
        # One collection for all the wheels, as 48-gons: a Circle patch each was a fifth of a
        # frame's drawing.
        "wheels": side.add_collection(PolyCollection([], facecolors="#b0b0b0", edgecolors="#333333", linewidths=1.0,
                                                     animated=True)),
        "spokes": side.add_collection(LineCollection([], colors="#333333", linewidths=1.3, animated=True)),
        "path": top.plot([], [], color="C0", linewidth=1.2, animated=True)[0],
        "tracks": [top.add_patch(Polygon(np.zeros((4, 2)), closed=True, fc="#444444", ec="#111111",
                                         animated=True)) for _ in geo["tracks"]],
        "shoe_top": shoe(top),
        "top_hull": top.add_patch(Polygon(geo["top_hull"][0], alpha=0.8, **_HULL_STYLE)),
        # A line in pixels with an open head, not an annotation (text costs most of a frame's
        # drawing) nor a FancyArrowPatch (a sixth of it).
        "north": top.add_artist(Line2D([], [], transform=IdentityTransform(), color="C3", lw=1.5, clip_on=False,
                                       solid_capstyle="butt", animated=True)),
        "north_text": top.text(_NORTH[0], _NORTH[1] + 0.1, "world x", transform=top.transAxes, color="C3",
                               fontsize="x-small", ha="center", va="center"),
    }


def _update(art: dict, geo: dict, k: int, t: float) -> list:
    """Move the artists to frame ``k`` (run time ``t``, s); returns them in drawing order."""
    c, yaw, gz = geo["centre"][k], geo["yaw"][k], geo["ground"][k]
    sb, tb = geo["side_box"], geo["top_box"]
    cy, sy = np.cos(yaw), np.sin(yaw)
    # World grid lines through the views: side view, the heading line's crossings of x = const
    # shown as vertical lines; top view, the world's grid turned into the heading frame.
    art["grid_side"].set_segments(_side_grid(c, cy, sy, sb))
    art["grid_top"].set_segments(_top_grid(c, cy, sy, tb))
    us = np.linspace(sb[0] - 1.0, sb[1] + 1.0, 120)
    g = geo["ground_xz"]
    gw = (np.interp(c[0] + cy * us, g[0], g[1]) if g is not None else 0 * us) - gz
    art["ground"].set_data(us, gw)
    art["ground_fill"].set_xy(np.column_stack([np.r_[us, us[-1], us[0]], np.r_[gw, sb[2] - 5, sb[2] - 5]]))
    art["side_hull"].set_xy(geo["side_hull"][k])
    art["top_hull"].set_xy(geo["top_hull"][k])
    spokes, rims = [], []
    for w in geo["wheels"]:
        p = w["centre"][k]
        rims.append(p + w["radius"] * _RIM)
        a = w["angle"][k] + np.arange(_SPOKES) * 2 * np.pi / _SPOKES
        tip = p + 0.85 * w["radius"] * np.column_stack([np.cos(a), np.sin(a)])
        spokes += [[tuple(p), tuple(q)] for q in tip]
    art["wheels"].set_verts(rims)
    art["spokes"].set_segments(spokes)
    if geo["track_side"]:
        loop = geo["track_side"][k]
        art["track_side"].set_data(np.r_[loop[:, 0], loop[0, 0]], np.r_[loop[:, 1], loop[0, 1]])
    if geo["shoe_side"] is not None:
        art["shoe_side"].set_verts(geo["shoe_side"][k])
        art["shoe_top"].set_verts(geo["shoe_top"][k])
    for patch, rect in zip(art["tracks"], geo["tracks"]):
        patch.set_xy(rect[k])
    d = geo["path"][: k + 1, :2] - c[:2]
    art["path"].set_data(cy * d[:, 0] + sy * d[:, 1], -sy * d[:, 0] + cy * d[:, 1])
    # World x in the turning top view: an arrow in the corner.
    o, r = np.array(_NORTH), 0.05
    tail, tip = art["north"].axes.transAxes.transform([o - r * np.array([cy, -sy]), o + r * np.array([cy, -sy])])
    u = (tip - tail) / max(float(np.hypot(*(tip - tail))), 1e-9)
    n = np.array([-u[1], u[0]])
    head = _HEAD * u
    line = np.array([tail, tip, [np.nan, np.nan], tip - head + 0.5 * _HEAD * n, tip, tip - head - 0.5 * _HEAD * n])
    art["north"].set_data(line[:, 0], line[:, 1])
    order = ["grid_side", "ground_fill", "ground", "side_hull", "track_side", "wheels", "spokes", "shoe_side",
             "grid_top", "path", "top_hull", "tracks", "shoe_top", "north"]
    return [a for name in order for a in (art[name] if isinstance(art[name], list) else [art[name]])]


def _side_grid(c, cy, sy, box) -> list:
    """Vertical lines where the heading line crosses world x = k * _GRID (every line when the
    hull runs along x; fewer as it turns away), heading-frame u."""
    lo, hi = box[0] - 1.0, box[1] + 1.0
    if abs(cy) < 1e-3:
        return []
    xs = c[0] + cy * np.array([lo, hi])
    ks = np.arange(np.ceil(xs.min() / _GRID), np.floor(xs.max() / _GRID) + 1) * _GRID
    us = (ks - c[0]) / cy
    return [[(u, box[2] - 5), (u, box[3] + 5)] for u in us]


def _top_grid(c, cy, sy, box) -> list:
    """The world's x and y grid lines around the hull, turned into the heading frame."""
    r = np.hypot(max(abs(box[0]), abs(box[1])), max(abs(box[2]), abs(box[3]))) + _GRID
    xs = np.arange(np.floor((c[0] - r) / _GRID), np.ceil((c[0] + r) / _GRID) + 1) * _GRID - c[0]
    ys = np.arange(np.floor((c[1] - r) / _GRID), np.ceil((c[1] + r) / _GRID) + 1) * _GRID - c[1]
    seg = [((x, -r), (x, r)) for x in xs] + [((-r, y), (r, y)) for y in ys]
    return [[(cy * a + sy * b, -sy * a + cy * b) for a, b in s] for s in seg]
