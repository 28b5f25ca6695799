"""Terrain descriptions. Every terrain is rigid; soft soil layers on top of any of them.

Heights are z (up) as a function of (x, y) in the world frame, except meshes, which may overhang.
``friction`` is the track-ground coefficient; left out, the vehicle's track friction is used.

``soil`` (a library soil name, a path, ``{file: path}`` relative to the scenario file, or an inline
soil mapping, grouser.spec.soil) puts soft soil on the terrain: the rigid height is the
undisturbed soil surface, and the track models that support soil (massless, segmented) press
into it by Bekker's law instead of touching the rigid ground. ``soil_grid`` sets the soil's
memory (Madsen et al. 2010, section 5.2.1): cell size and either a fixed ``extent`` or a window
``moving`` with the vehicle; left out, a moving window sized from the vehicle with cells of a
third of the track pitch (build/compile.py).

``road_input: delayed`` (a profile, planar runs; Kim et al., section 3.1 and Fig. 8) makes the
road a time signal: each wheel stands on level ground at the profile's height at its design
station (the hull's travel plus the wheel's design x), so wheel k meets what the front wheel met
after the hull has travelled the design distance d_k between them, d_k / v later at speed v,
whatever its arm or the hull's pitch do; ``geometric`` (the default) is the profile's shape
under each wheel's circle where the wheel is.
"""
from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import Field, field_validator, model_validator

from . import budget
from .base import MAX_WORLD, At, Friction, Spec, bounded
from .soil import Soil
from .units import Angle, Length

#: Tallest terrain feature (a height, a depth, a rise), m.
MAX_HEIGHT = 1e4
#: Finest feature a generated terrain may have (a bump's length, a stair's run, a road's grid), m:
#: below a millimetre no track model resolves it.
MIN_FEATURE = 1e-3
NonNegLength = bounded(Length, 0, MAX_WORLD)
PosLength = bounded(Length, gt=0, hi=MAX_WORLD)
FeatureLength = bounded(Length, MIN_FEATURE, MAX_WORLD)
WorldX = bounded(Length, -MAX_WORLD, MAX_WORLD)
Height = bounded(Length, -MAX_HEIGHT, MAX_HEIGHT)
#: Slopes and banks: strictly inside +-90 deg (tan is finite).
Tilt = bounded(Angle, gt=-1.5707, lt=1.5707)
#: Terrain types that compile to a profile z(x) (terrain/build.py), besides an extruded iso8608.
PROFILE_TYPES = ("profile", "stairs", "step", "bump", "ditch")


class MovingWindow(Spec):
    """A soil window that follows the vehicle; cells that leave it are forgotten."""

    size: tuple[FeatureLength, FeatureLength] | None = Field(
        None, description=f"window size (Lx, Ly) along world x and y, m, centred on the vehicle; default: a "
                          f"square the vehicle's footprint diagonal plus 1 m wide; bounds: each >= {MIN_FEATURE:g} "
                          f"and <= {MAX_WORLD:g} (m)")


class SoilGrid(Spec):
    """Cells that remember the deepest sinkage they reached (Madsen et al. 2010, section 5.2.1)."""

    cell: bounded(Length, 1e-3, 10.0) | None = Field(
        None, description="edge of a square cell, m: each cell remembers the deepest sinkage reached in it; "
                          "default: a third of the track pitch; bounds: >= 0.001 and <= 10 (m)")
    extent: tuple[tuple[WorldX, WorldX], tuple[WorldX, WorldX]] | None = Field(
        None, description=f"a fixed grid over [[x0, x1], [y0, y1]] in world coordinates, m (x1 > x0, y1 > y0); "
                          f"outside it the soil is virgin; give extent or moving, not both; bounds: each within "
                          f"{MAX_WORLD:g} m of the origin")
    moving: MovingWindow | None = Field(
        None, description="a window following the vehicle, whose cells are forgotten once they leave it "
                          "(the default when neither extent nor moving is given)")

    @model_validator(mode="after")
    def _one_kind(self):
        if self.extent is not None and self.moving is not None:
            raise ValueError("give extent (a fixed grid) or moving (a window), not both")
        if self.extent is not None:
            (x0, x1), (y0, y1) = self.extent
            if not (x1 > x0 and y1 > y0):
                raise ValueError(f"extent must be [[x0, x1], [y0, y1]] with x1 > x0 and y1 > y0, got {self.extent}")
        if self.cell is not None:
            windows = [((x1 - x0), (y1 - y0))] if self.extent is not None else (
                [self.moving.size] if self.moving is not None and self.moving.size is not None else [])
            for lx, ly in windows:
                cells = (lx / self.cell + 2) * (ly / self.cell + 2)
                # Each cell keeps a few float64 values (sinkage, rut, memory) and index scratch.
                budget.check_bytes("cell", self.cell, 64.0 * cells, f"a soil grid of {cells:.3g} cells",
                                   "coarsen cell or shrink the grid")
        return self


def _soil_ref(v):
    # A library name or a path (SpecError from load_soil becomes this field's error), or
    # {file: path} (made absolute against the scenario file by spec/io.py), read into a mapping
    # that the nested Soil model then validates with full paths (terrain.soil.bekker.n).
    from ..errors import SpecError
    from .soil import load_soil

    if isinstance(v, dict) and set(v) == {"file"}:
        v = v["file"]
    if isinstance(v, str):
        try:
            return load_soil(v, root="terrain.soil")
        except SpecError as exc:
            raise ValueError(exc.allowed if exc.path == "terrain.soil" else str(exc)) from None
    return v


class _Terrain(Spec):
    friction: Friction | None = Field(
        None, description="track-ground friction coefficient on this terrain's rigid ground, for every track "
                          "model; default none: the vehicle's own (track.massless.friction, or "
                          "track.segmented.friction for the chain); bounds: >= 0 and <= 5")
    soil: Soil | None = Field(
        None, description="soft soil on the terrain, its surface at the rigid height: a library soil name "
                          "(dry_sand), a path, {file: path} or the soil inline; default none: rigid ground")
    soil_grid: SoilGrid | None = Field(
        None, description="the soil's memory of its deepest sinkage, cell by cell (needs soil); default: a "
                          "window moving with the vehicle, cells a third of the track pitch")
    road_input: Literal["geometric", "delayed"] = Field(
        "geometric", description="geometric (the default): each wheel meets the ground's shape where it is; delayed (a "
                                 "profile on rigid ground, planar runs, track models without a track between "
                                 "the wheels: Kim et al., Fig. 8): each wheel stands on level ground at the "
                                 "profile's height at its design station, the road as a time signal delayed "
                                 "by the wheel's design distance behind the front wheel over the speed")

    def is_profile(self) -> bool:
        """Whether the terrain compiles to a profile z(x) (terrain/build.py)."""
        return self.type in PROFILE_TYPES or (self.type == "iso8608" and self.lateral == "extruded")

    @model_validator(mode="after")
    def _delayed_on_a_profile(self):
        if self.road_input == "delayed":
            if not self.is_profile():
                raise At("road_input", f"a delayed road input needs a profile z(x) (type: profile, stairs, step, "
                                       f"bump, ditch, or iso8608 with lateral: extruded), not type: {self.type}")
            if self.soil is not None:
                raise At("road_input", "a delayed road input is rigid ground: leave soil out, or use road_input: "
                                       "geometric")
        return self

    @field_validator("soil", mode="before")
    @classmethod
    def _load_soil(cls, v):
        return None if v is None else _soil_ref(v)

    @field_validator("soil_grid")
    @classmethod
    def _grid_needs_soil(cls, v, info):
        if v is not None and info.data.get("soil") is None:
            raise ValueError("a soil grid needs a soil: name one in terrain.soil (e.g. dry_sand)")
        return v


class Plane(_Terrain):
    """Flat ground through the origin, rising in +x at ``slope`` and tilted in +y at ``bank``."""

    type: Literal["plane"] = Field("plane", description="selects flat, possibly tilted ground")
    slope: Tilt = Field(0.0, description="inclination along x, rad (\"20 deg\"): z = height + tan(slope) x, so "
                                         "a positive slope rises ahead of a vehicle facing +x (uphill); default "
                                         "0: level")
    bank: Tilt = Field(0.0, description="inclination along y, rad: z rises by tan(bank) per metre to the left "
                                        "(+y); default 0: no side slope")
    height: Height = Field(0.0, description="height of the plane at the world origin, m; default 0")


class Profile(_Terrain):
    """A 2-D road profile z(x), extruded across y. Points from a CSV file (x, z) or inline."""

    type: Literal["profile"] = Field("profile", description="selects a road profile z(x), the same across y")
    file: str | None = Field(
        None, description="CSV file of x, z rows in m (a header line and # comments allowed; a repeated x is a "
                          "vertical riser), relative to the scenario file, or a library terrain name "
                          "(washboard.csv); give file or points")
    points: list[tuple[bounded(float, -MAX_WORLD, MAX_WORLD), bounded(float, -MAX_HEIGHT, MAX_HEIGHT)]] | None = Field(
        None, description=f"the profile inline as [[x, z], ...] in m, at least two, linear between points and "
                          f"level beyond the ends; give file or points; bounds: |x| <= {MAX_WORLD:g}, "
                          f"|z| <= {MAX_HEIGHT:g}")

    @model_validator(mode="after")
    def _one_source(self):
        if (self.file is None) == (self.points is None):
            raise ValueError("give exactly one of file (CSV of x, z) or points")
        if self.points is not None and len(self.points) < 2:
            raise ValueError("a profile needs at least two points")
        return self


class Heightmap(_Terrain):
    """A grid of heights: a grayscale image (black = low, white = high; Madsen et al. 2010,
    section 4.3.1.3) spanning ``size`` with heights in ``height_range``, or an inline array."""

    type: Literal["heightmap"] = Field("heightmap", description="selects a grid of heights")
    file: str | None = Field(
        None, description=f"8- or 16-bit grayscale PNG (black low, white high; the image's bottom row at the "
                          f"origin's y), relative to the scenario file, or a library terrain name (hill.png); at "
                          f"most {budget.MAX_PIXELS:g} pixels; give file or heights")
    heights: list[list[Height]] | None = Field(
        None, description=f"the grid inline, m: rows along y (the first at the origin's y), columns along x, "
                          f"all rows of one length, bilinear between samples and level beyond the edges; give "
                          f"file or heights; bounds: each within {MAX_HEIGHT:g} m of 0")
    size: tuple[FeatureLength, FeatureLength] = Field(
        description=f"extent (Lx, Ly) the grid spans along world x and y, first sample to last, m; bounds: "
                    f"each >= {MIN_FEATURE:g} and <= {MAX_WORLD:g}")
    origin: tuple[WorldX, WorldX] = Field(
        (0.0, 0.0), description=f"world (x, y) of the first sample, the grid's corner with the least x and y, m; "
                                f"default (0, 0); bounds: each within {MAX_WORLD:g} m of the origin")
    height_range: tuple[Height, Height] = Field(
        (0.0, 1.0), description=f"heights (black, white) of an image file, m, grays linear between; default "
                                f"(0, 1); bounds: each within {MAX_HEIGHT:g} m of 0")

    @model_validator(mode="after")
    def _one_source(self):
        if (self.file is None) == (self.heights is None):
            raise ValueError("give exactly one of file (grayscale PNG) or heights")
        if self.heights is not None and sum(len(r) for r in self.heights) > budget.MAX_PIXELS:
            raise ValueError(f"more than {budget.MAX_PIXELS} heights; give a PNG file, or fewer")
        return self


class Mesh(_Terrain):
    """A triangle mesh (OBJ/STL), searched through a box tree (RobSim section 3.2)."""

    type: Literal["mesh"] = Field("mesh", description="selects a triangle mesh, which may overhang (a bridge)")
    file: str = Field(description="OBJ or STL file, z up, relative to the scenario file, or a library terrain "
                                  "name (bridge.obj); faces whose normal points up are ground")
    scale: bounded(float, gt=0, hi=1e4) = Field(
        1.0, description="factor on the file's coordinates, applied before offset (0.001 for a file in mm); "
                         "default 1: the file is in metres")
    offset: tuple[WorldX, WorldX, WorldX] = Field(
        (0.0, 0.0, 0.0), description=f"world (x, y, z) added to every scaled vertex, m; default (0, 0, 0); "
                                     f"bounds: each within {MAX_WORLD:g} m of the origin")
    margin: bounded(Length, 0, MAX_HEIGHT) = Field(
        0.5, description="how far above the point asking (a wheel, a shoe) a face may lie and still be its "
                         "ground, m: the highest such face is, so a vehicle under a bridge sees the floor and "
                         "one on the deck the deck; default 0.5 m")


class Stairs(_Terrain):
    """A flight of stairs going up in +x from level ground at z = 0, across the whole width."""

    type: Literal["stairs"] = Field("stairs", description="selects a flight of stairs")
    start: WorldX = Field(2.0, description="x of the first riser, m; default 2 m")
    rise: bounded(Length, gt=0, hi=100.0) = Field(0.17, description="height of each riser, m; default 0.17 m "
                                                                    "(a building stair)")
    run: FeatureLength = Field(0.28, description="depth of each tread, riser to riser, m; default 0.28 m")
    steps: Annotated[int, Field(ge=1, le=10_000)] = Field(6, description="number of risers; default 6")
    landing: NonNegLength = Field(3.0, description="length of the flat top beyond the last riser, m, level "
                                                   "ground after it; default 3 m")

    @model_validator(mode="after")
    def _fits(self):
        if not abs(self.start) + self.steps * self.run + self.landing <= MAX_WORLD:
            raise ValueError(f"the flight ends beyond x = {MAX_WORLD:g} m")
        if not self.steps * self.rise <= MAX_HEIGHT:
            raise ValueError(f"the flight rises {self.steps * self.rise:.3g} m, over {MAX_HEIGHT:g} m")
        return self


class Step(_Terrain):
    """A curb or vertical obstacle: ground steps up (or down, negative height) at x = start."""

    type: Literal["step"] = Field("step", description="selects a single vertical step")
    start: WorldX = Field(2.0, description="x of the step's face, m, level ground at z = 0 before it; default 2 m")
    height: Height = Field(0.1, description="height of the ground after the step, m (negative: a step down); "
                                            "default 0.1 m")


class Bump(_Terrain):
    """A cosine bump across the road."""

    type: Literal["bump"] = Field("bump", description="selects a cosine bump")
    start: WorldX = Field(2.0, description="x where the bump begins, m, level ground at z = 0 either side; "
                                           "default 2 m")
    height: Height = Field(0.1, description="height of the crest, m (negative: a dip), z = height/2 (1 - "
                                            "cos(2 pi (x - start) / length)); default 0.1 m")
    length: FeatureLength = Field(0.5, description="length of the bump along x, m; default 0.5 m")


class Ditch(_Terrain):
    """A trapezoidal ditch across the road."""

    type: Literal["ditch"] = Field("ditch", description="selects a trapezoidal ditch")
    start: WorldX = Field(2.0, description="x of the ditch's near edge, m, level ground at z = 0 either side; "
                                           "default 2 m")
    depth: bounded(Length, gt=0, hi=MAX_HEIGHT) = Field(0.3, description="depth of the flat bottom below the "
                                                                         "ground, m; default 0.3 m")
    width: FeatureLength = Field(1.0, description="width along x at the top, edge to edge, m; it must leave room "
                                                  "for both walls; default 1 m")
    wall_slope: bounded(Angle, gt=0, hi=1.5707963267948966) = Field(
        1.0, description="angle of each wall from the horizontal, rad (pi/2: vertical walls); default 1 rad, "
                         "about 57 deg")


class ISO8608(_Terrain):
    """Random road of ISO 8608 class A-H from its displacement PSD, seeded (reproducible)."""

    type: Literal["iso8608"] = Field("iso8608", description="selects a random road of an ISO 8608 class")
    road_class: Literal["A", "B", "C", "D", "E", "F", "G", "H"] = Field(
        "D", alias="class", description="roughness class from A (very good, Gd(0.1 /m) = 16e-6 m^3) to H, "
                                        "each four times the displacement PSD of the one before (ISO 8608, "
                                        "Table 1); written `class:` in the file; default D (poor)")
    length: FeatureLength = Field(200.0, description="length of the road along x, m, its edge heights held "
                                                     "beyond it; default 200 m")
    width: FeatureLength = Field(6.0, description="width of the road across y, centred on y = 0, m, its edge "
                                                  "heights held beyond it; default 6 m")
    start: WorldX = Field(-20.0, description="x where the road begins, m; default -20 m, so a vehicle starting "
                                             "at the origin is already on it")
    resolution: FeatureLength = Field(0.05, description="grid spacing along x (and y), m, at most length / 4; "
                                                        "default 5 cm")
    seed: Annotated[int, Field(ge=0, le=2 ** 63 - 1)] = Field(
        0, description="random seed of the phases (numpy Generator): the same seed, the same road; default 0")
    lateral: Literal["independent", "extruded"] = Field(
        "independent", description="independent (default): uncorrelated profiles under the left and right "
                                   "wheel paths, blended across; extruded: one profile, the same across y")
    gauge: PosLength | None = Field(
        None, description=f"distance between the independent wheel paths, m, at most width; default width/2; "
                          f"bounds: > 0 and <= {MAX_WORLD:g} (m)")

    @model_validator(mode="after")
    def _gauge_fits(self):
        if self.gauge is not None and self.gauge > self.width:
            raise ValueError(f"gauge ({self.gauge} m) must not exceed width ({self.width} m)")
        nx = self.length / self.resolution + 2
        ny = 1 if self.lateral == "extruded" else self.width / self.resolution + 2
        # The grid, its two paths and their complex spectra (generators.iso8608_grid), float64.
        budget.check_bytes("resolution", self.resolution, 8.0 * nx * (ny + 8),
                           f"a road of {nx:.3g} x {ny:.3g} samples", "coarsen resolution or shorten the road")
        return self


Terrain = Annotated[
    Union[Plane, Profile, Heightmap, Mesh, Stairs, Step, Bump, Ditch, ISO8608],
    Field(discriminator="type"),
]
