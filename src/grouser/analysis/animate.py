"""Animation of a Result: a side view (x-z) and a top view (x-y) that follow the hull, as a GIF.

Side view: the ground (Result.ground, else the plane z = 0), the hull box's silhouette, the left
track's wheels as circles and the track as the convex hull of those circles. Top view: the hull's
footprint, both tracks as rectangles spanning their wheels, and the path driven so far. ISO 8855
axes (x forward, y left, z up), drawn to scale.

The camera follows the hull: axes are in metres from the hull centre (side view: height above the
ground under it), and a grid moving with the world shows the motion. Because the axes, ticks and
labels then never change, they are drawn once and every frame only blits the moving artists onto
that background. Full redraws cost ~50 ms a frame (ticks and text); blitting costs a few ms. The
frames go to Pillow directly: matplotlib's PillowWriter.grab_frame would redraw the whole figure.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Polygon
from PIL import Image

from ..errors import SpecError
from ..results.frames import to_body, to_world
from ..results.io import atomic_path
from ..results.result import Result

DPI = 80
# The view spans _SPAN hull lengths; view heights are fractions of that width.
_SPAN, _SIDE_HEIGHT, _TOP_HEIGHT = 2.0, 0.32, 0.42
_GRID = 1.0  # m between the moving grid lines
_CIRCLE = np.linspace(0.0, 2 * np.pi, 24, endpoint=False)
_SIDE = "left"
_COLOURS = 128  # GIF palette size
_HULL_STYLE = {"fc": "#8fa37a", "ec": "#2f3b24", "closed": True, "animated": True}


def animate(result: Result, out_gif, fps: int = 20, max_frames: int = 200) -> Path:
    """Write a GIF of at most ``max_frames`` frames, evenly spaced in time, at ``fps`` frames/s.

    Needs a body of kind 'hull' with a recorded pose; wheels (kind 'wheel') are drawn if present.
    Returns the path written.
    """
    hull = next((n for n, b in result.bodies.items() if b.get("kind") == "hull"), None)
    if hull not in result.poses:
        raise SpecError("result", "bodies", "the animation needs a body of kind 'hull' with a recorded pose")
    if len(result) == 0:
        raise SpecError("result", "time", "the result holds no samples to animate")
    idx = np.unique(np.linspace(0, len(result) - 1, max(1, min(max_frames, len(result)))).round().astype(int))
    geo = _geometry(result, hull, idx)

    fig = Figure(figsize=(8, 6.4), dpi=DPI, layout="constrained")
    canvas = FigureCanvasAgg(fig)
    side, top = fig.subplots(2, 1, height_ratios=[_SIDE_HEIGHT, _TOP_HEIGHT])
    art = _artists(side, top, geo)
    # Lay out and draw the static part once, then freeze the layout for the blits.
    canvas.draw()
    fig.set_layout_engine("none")
    background = canvas.copy_from_bbox(fig.bbox)

    def frame(k: int) -> Image.Image:
        canvas.restore_region(background)
        for a in _update(art, geo, k, result.time[idx[k]]):
            fig.draw_artist(a)
        return Image.frombuffer("RGBA", canvas.get_width_height(), bytes(canvas.buffer_rgba()),
                                "raw", "RGBA", 0, 1).convert("RGB")

    # One palette for all frames, from the first and last (which hold every colour drawn): mapping
    # onto a fixed palette is ~40x faster than quantizing each frame and does not flicker.
    first, last = frame(0), frame(len(idx) - 1)
    both = Image.new("RGB", (first.width, 2 * first.height))
    both.paste(first, (0, 0))
    both.paste(last, (0, first.height))
    palette = both.quantize(colors=_COLOURS)
    frames = [frame(k).quantize(palette=palette, dither=Image.Dither.NONE) for k in range(len(idx))]
    with atomic_path(out_gif) as tmp:
        frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:],
                       duration=round(1000 / fps), loop=0)
    return Path(out_gif)


def _geometry(result: Result, hull: str, idx: np.ndarray) -> dict:
    """Per-frame outlines for all frames at once, in camera coordinates (metres from the camera)."""
    pose = result.poses[hull][idx]
    x0, x1, y0, y1, z0, z1 = result.bodies[hull]["box"]
    corners = np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)])
    box = to_world(pose, corners)
    centre = to_world(pose, np.array([[(x0 + x1) / 2, 0.0, (z0 + z1) / 2]]))[:, 0, :]
    # Camera: over the hull centre; the side view's height is measured from the ground under it.
    ground_z = np.interp(centre[:, 0], result.ground["x"], result.ground["z"]) if result.ground else 0 * centre[:, 0]
    cam_side = np.column_stack([centre[:, 0], ground_z])
    cam_top = centre[:, :2]
    wheels = {n: b for n, b in result.bodies.items() if b.get("kind") == "wheel" and n in result.poses}
    near = [(result.poses[n][idx][:, [0, 2]] - cam_side, b["radius"]) for n, b in wheels.items()
            if b.get("side") == _SIDE]
    rims = [p[:, None, :] + r * np.stack([np.cos(_CIRCLE), np.sin(_CIRCLE)], -1) for p, r in near]
    tracks = [_track_rect(pose, [(result.poses[n][idx], b) for n, b in wheels.items() if b.get("side") == s])
              for s in ("left", "right")]
    return {
        "side_hull": [_convex_hull(b[:, [0, 2]] - c) for b, c in zip(box, cam_side)],
        "top_hull": [_convex_hull(b[:, [0, 1]] - c) for b, c in zip(box, cam_top)],
        "wheels": near,
        "track_side": [_convex_hull(np.concatenate(pts)) for pts in zip(*rims)] if rims else [],
        "tracks": [r - cam_top[:, None, :] for r in tracks if r is not None],
        "path": pose[:, :2], "cam_side": cam_side, "cam_top": cam_top, "ground": result.ground,
        "width": _SPAN * (x1 - x0), "world_x": centre[:, 0],
    }


def _track_rect(pose, wheels) -> np.ndarray | None:
    """(n, 4, 2) world top-view rectangle of one track: front to rear wheel, the track's width."""
    if not wheels:
        return None
    local = to_body(pose, np.stack([p[:, :3] for p, _ in wheels], axis=1))
    radius = np.array([b["radius"] for _, b in wheels])
    half = max(b.get("width", 0.2) for _, b in wheels) / 2
    front, rear = (local[:, :, 0] + radius).max(1), (local[:, :, 0] - radius).min(1)
    y, z = local[:, :, 1].mean(1), local[:, :, 2].mean(1)
    rect = np.stack([np.stack([front, y + half, z], -1), np.stack([rear, y + half, z], -1),
                     np.stack([rear, y - half, z], -1), np.stack([front, y - half, z], -1)], axis=1)
    return to_world(pose, rect)[:, :, :2]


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


def _artists(side, top, geo: dict) -> dict:
    """Static decorations, and every moving artist (animated=True: left out of the background)."""
    w = geo["width"]
    limits = ((side, (-0.2 * _SIDE_HEIGHT * w, 0.8 * _SIDE_HEIGHT * w), "side view (left track)",
               "height above ground [m]"),
              (top, (-_TOP_HEIGHT * w / 2, _TOP_HEIGHT * w / 2), "top view", "y from hull centre [m]"))
    for ax, ylim, title, ylabel in limits:
        ax.set_xlim(-w / 2, w / 2)
        ax.set_ylim(*ylim)
        ax.set_aspect("equal", adjustable="box")
        ax.set_title(title, fontsize="medium")
        ax.set_ylabel(ylabel)
        ax.set_xlabel("x from hull centre [m]")
    def grid(ax):
        return ax.add_collection(LineCollection([], colors="0.85", linewidths=0.8, animated=True))
    return {
        "grid_side": grid(side), "grid_top": grid(top),
        "ground_fill": side.add_patch(Polygon(np.zeros((3, 2)), fc="#d8cdb8", ec="none", animated=True)),
        "ground": side.plot([], [], color="#6b5a3e", linewidth=1.5, animated=True)[0],
        "side_hull": side.add_patch(Polygon(geo["side_hull"][0], **_HULL_STYLE)),
        "track_side": side.plot([], [], color="#222222", linewidth=2.5, animated=True)[0],
        "wheels": [side.add_patch(Circle((0.0, 0.0), r, fc="#b0b0b0", ec="#333333", animated=True))
                   for _, r in geo["wheels"]],
        "path": top.plot([], [], color="C0", linewidth=1.2, animated=True)[0],
        "tracks": [top.add_patch(Polygon(np.zeros((4, 2)), closed=True, fc="#444444", ec="#111111",
                                         animated=True)) for _ in geo["tracks"]],
        "top_hull": top.add_patch(Polygon(geo["top_hull"][0], alpha=0.85, **_HULL_STYLE)),
        "clock": side.text(0.01, 0.95, "", transform=side.transAxes, va="top", family="monospace",
                           animated=True),
    }


def _update(art: dict, geo: dict, k: int, t: float) -> list:
    """Move the artists to frame ``k`` (time ``t``, s); returns them in drawing order."""
    cs, ct, w = geo["cam_side"][k], geo["cam_top"][k], geo["width"]
    art["grid_side"].set_segments(_grid_lines(cs, w, _SIDE_HEIGHT * w))
    art["grid_top"].set_segments(_grid_lines(ct, w, _TOP_HEIGHT * w))
    g = geo["ground"]
    gx, gz = (g["x"] - cs[0], g["z"] - cs[1]) if g else (np.array([-w, w]), np.zeros(2) - cs[1])
    art["ground"].set_data(gx, gz)
    art["ground_fill"].set_xy(np.column_stack([np.r_[gx, gx[-1], gx[0]], np.r_[gz, -2 * w, -2 * w]]))
    art["side_hull"].set_xy(geo["side_hull"][k])
    art["top_hull"].set_xy(geo["top_hull"][k])
    for circle, (p, _) in zip(art["wheels"], geo["wheels"]):
        circle.set_center(p[k])
    if geo["track_side"]:
        loop = geo["track_side"][k]
        art["track_side"].set_data(np.r_[loop[:, 0], loop[0, 0]], np.r_[loop[:, 1], loop[0, 1]])
    for patch, rect in zip(art["tracks"], geo["tracks"]):
        patch.set_xy(rect[k])
    art["path"].set_data(geo["path"][: k + 1, 0] - ct[0], geo["path"][: k + 1, 1] - ct[1])
    art["clock"].set_text(f"t = {t:6.2f} s   x = {geo['world_x'][k]:7.2f} m")
    order = ["grid_side", "ground_fill", "ground", "side_hull", "track_side", "wheels", "grid_top",
             "path", "top_hull", "tracks", "clock"]
    return [a for name in order for a in (art[name] if isinstance(art[name], list) else [art[name]])]


def _grid_lines(cam, width: float, height: float) -> list:
    """Segments of a world-fixed grid (every _GRID m) around camera ``cam``, camera coordinates."""
    r = max(width, height)
    xs = np.arange(np.floor((cam[0] - r) / _GRID), np.ceil((cam[0] + r) / _GRID) + 1) * _GRID - cam[0]
    ys = np.arange(np.floor((cam[1] - r) / _GRID), np.ceil((cam[1] + r) / _GRID) + 1) * _GRID - cam[1]
    return [[(x, -r), (x, r)] for x in xs] + [[(-r, y), (r, y)] for y in ys]
