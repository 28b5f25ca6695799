"""Every shipped YAML loads, and every library vehicle is self-consistent: belt length against
shoes x pitch, mass, cg, static arm angles inside the travel, and each paper's key numbers."""
import math
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

import grouser
from grouser.spec import io
from grouser.spec.derived import belt_geometry, mass_properties

LIBRARY = Path(str(resources.files("grouser") / "library"))
G = 9.81


def _files(kind):
    return sorted((LIBRARY / kind).glob("*.yaml"))


# --- everything shipped loads ------------------------------------------------------------------

@pytest.mark.parametrize("path", _files("vehicles"), ids=lambda p: p.stem)
def test_library_vehicle_loads_and_is_named_after_its_file(path):
    v = grouser.load_vehicle(path)
    assert v.name == path.stem
    assert grouser.load_vehicle(path.stem) == v
    assert v.description and v.source


@pytest.mark.parametrize("path", _files("scenarios"), ids=lambda p: p.stem)
def test_library_scenario_loads(path):
    s = grouser.load_scenario(path)
    assert grouser.load_scenario(path.stem) == s


@pytest.mark.parametrize("path", _files("soils"), ids=lambda p: p.stem)
def test_library_soil_loads_and_is_named_after_its_file(path):
    from grouser.spec.soil import load_soil

    s = load_soil(path)
    assert s.name == path.stem
    assert load_soil(path.stem) == s
    assert s.description and s.source


def test_the_library_holds_the_paper_soils():
    # Madsen et al. 2010: Table 2's dry sand, Table 1's heavy clay and snow.
    assert {"dry_sand", "heavy_clay", "snow"} <= set(io.library_names("soils"))


@pytest.mark.parametrize("path", _files("terrains"), ids=lambda p: p.stem)
def test_library_terrain_loads(path):
    from pydantic import TypeAdapter

    from grouser.spec.terrain import Terrain

    data = io._read_yaml(path, "terrain")
    TypeAdapter(Terrain).validate_python(io._absolutize_files(data, path.parent))


def test_the_library_holds_the_paper_vehicles():
    assert {"m113", "hsv50", "farm40", "crawler46", "robot"} <= set(io.library_names("vehicles"))


# --- consistency of every vehicle --------------------------------------------------------------

VEHICLES = io.library_names("vehicles")


@pytest.mark.parametrize("name", VEHICLES)
def test_belt_length_matches_shoes_times_pitch(name):
    v = grouser.load_vehicle(name)
    for side in ("left", "right"):
        a = getattr(v.tracks, side)
        belt, chain = belt_geometry(a)["length"], a.track.shoes * a.track.pitch
        assert abs(belt / chain - 1) < 0.03, f"{name}.{side}: belt {belt:.4f} m vs shoes*pitch {chain:.4f} m"


# (total mass kg, relative tolerance) and the belt length measured when the files were written
EXPECTED = {
    "m113": (11324.84, 1e-9, 9.5880),
    "hsv50": (50000.0, 0.05, 13.3044),
    "farm40": (1500.0, 0.2, 4.0000),
    "crawler46": (60000.0, 0.2, 11.5206),
    "robot": (80.0, 0.25, 2.9592),
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_total_mass_and_belt_length(name):
    v = grouser.load_vehicle(name)
    mass, rel, belt = EXPECTED[name]
    assert mass_properties(v).total_mass == pytest.approx(mass, rel=rel)
    assert belt_geometry(v.tracks.left)["length"] == pytest.approx(belt, abs=5e-5)


@pytest.mark.parametrize("name", VEHICLES)
def test_cg_is_sensible(name):
    v = grouser.load_vehicle(name)
    mp = mass_properties(v)
    for side in ("left", "right"):
        a = getattr(v.tracks, side)
        xs = [w.position[0] for w in a.roadwheels]
        assert xs == sorted(xs, reverse=True)                       # front to back
        assert xs[-1] < mp.cg[0] < xs[0]                            # over the road wheels
        assert mp.cg[2] > max(w.position[1] for w in a.roadwheels)  # above the wheel centres
    assert v.tracks.left.y == -v.tracks.right.y
    assert mp.cg[1] == 0.0


def _static_arm_angles(v):
    """Heave-pitch estimate of the static torsion-arm angles (rad, + lifts the wheel), left side.

    The sprung weight (all but the wheels, half the arms and half the track) rests on linear wheel
    rates k = K / lever^2 with preload forces P = preload / lever; track tension is left out.
    """
    mp = mass_properties(v)
    sprung, rows = mp.total_mass, []
    for side in ("left", "right"):
        a = getattr(v.tracks, side)
        sprung -= 0.5 * a.track.shoes * a.track.shoe_mass
        for w in a.roadwheels:
            s = w.suspension
            sprung -= w.mass + (0.5 * s.mass if s.type == "torsion_arm" else 0.0)
            if s.type == "torsion_arm":
                lever = abs(w.position[0] - s.pivot[0])
                rows.append((w.position[0], s.stiffness / lever ** 2, s.preload / lever, lever, side))
    # Wheel spring force F = P + k (phi x - w), w the hull's heave and phi its pitch (nose down).
    A, b = np.zeros((2, 2)), np.zeros(2)
    for x, k, p, _, _ in rows:
        A += [[-k, k * x], [-k * x, k * x * x]]
        b -= [p, p * x]
    b += [sprung * G, sprung * G * mp.cg[0]]
    w, phi = np.linalg.solve(A, b)
    return [(phi * x - w) / lever for x, _, _, lever, side in rows if side == "left"], sprung


# expected static arm angles (rad), as documented in each file's comments
STATIC = {"m113": (-0.31, -0.27), "hsv50": (-0.035, 0.025), "farm40": (-0.01, 0.01)}


@pytest.mark.parametrize("name", sorted(STATIC))
def test_torsion_arms_hold_the_static_load_inside_their_travel(name):
    v = grouser.load_vehicle(name)
    angles, _ = _static_arm_angles(v)
    lo, hi = STATIC[name]
    for ang, w in zip(angles, v.tracks.left.roadwheels):
        assert lo < ang < hi
        t0, t1 = w.suspension.travel
        assert t0 + 0.1 < ang < t1 - 0.1


def _track_tension(v):
    """Track tension (N) the tensioner's force sets against the belt's pull on the idler."""
    a = v.tracks.left
    g = belt_geometry(a)
    k = g["names"].index("idler")
    pull = np.subtract(g["directions"][k - 1], g["directions"][k])   # tensioner works along this
    t = a.idler.tensioner
    force = t.force if t.type == "constant_force" else t.preload
    m = a.idler.mount
    if m.type == "slider":
        along = np.asarray(m.direction) / np.hypot(*m.direction)
    else:
        arm = np.subtract(a.idler.position, m.pivot)
        along = np.array([-arm[1], arm[0]]) / np.hypot(*arm)
    return force / abs(pull @ along)


# --- each paper's key numbers ------------------------------------------------------------------

def test_hsv50_seed_000():
    v = grouser.load_vehicle("hsv50")
    a = v.tracks.left
    assert len(a.roadwheels) == 6 and len(a.support_rollers) == 3
    assert {w.suspension.type for w in a.roadwheels} == {"torsion_arm"}
    assert a.sprocket.position[0] < a.roadwheels[-1].position[0] < a.roadwheels[0].position[0] < a.idler.position[0]
    assert a.idler.mount.type == "arm" and a.idler.tensioner.type == "spring"
    assert a.track.shoes == 76 and a.track.width == pytest.approx(0.635)
    assert [w.radius for w in a.roadwheels] == [0.33] * 6
    assert belt_geometry(a)["names"][1:4] == ["roller3", "roller2", "roller1"]   # top run on all three
    weight = mass_properties(v).total_mass * G
    # Pre-tension ~10 % of the weight (Kim et al.), at the static geometry the parked chain settles
    # in (the massless model's closed form; the settled segmented chain: 49.1 kN,
    # tests/track/test_segmented.py): 5 %, the closed form's own agreement with the settled chain.
    from grouser.track.massless import pretension

    n_rw = 2 * len(a.roadwheels)
    tension, _ = pretension(a, weight, 2, n_rw, mass_properties(v).cg[0], G)
    assert tension == pytest.approx(0.10 * weight, rel=0.05)
    # body bounce 1.2-1.5 Hz on the torsion bars
    _, sprung = _static_arm_angles(v)
    k = 2 * sum(w.suspension.stiffness / (w.position[0] - w.suspension.pivot[0]) ** 2 for w in a.roadwheels)
    assert 1.2 < math.sqrt(k / sprung) / (2 * math.pi) < 1.5


def test_farm40_seed_003():
    v = grouser.load_vehicle("farm40")
    a = v.tracks.left
    assert a.track.shoes == 40 and a.track.width == pytest.approx(0.3)
    assert a.idler.tensioner.type == "constant_force" and a.idler.tensioner.force == 5100.0
    assert a.idler.mount.type == "slider" and a.idler.mount.direction == (1.0, 0.0)
    assert a.support_rollers == []
    assert _track_tension(v) == pytest.approx(2594.0, rel=0.01)


def test_crawler46_seed_002_section_8_2():
    v = grouser.load_vehicle("crawler46")
    a = v.tracks.left
    p = a.track.pitch
    assert a.track.shoes == 46 == 14 + 14 + 9 + 9
    assert len(a.roadwheels) == 5 and len(a.support_rollers) == 3
    assert {w.suspension.type for w in a.roadwheels} == {"rigid"}
    assert a.idler.mount.type == "slider" and a.idler.tensioner.type == "spring"
    # 9-shoe end arcs at 18 deg: pin circle radius p / (2 sin 9 deg); 14 straight shoes: C = 13 p
    r_arc = p / (2 * math.sin(math.radians(9)))
    assert a.sprocket.radius == pytest.approx(r_arc, abs=1e-5)
    assert a.idler.radius == pytest.approx(r_arc, abs=1e-5)
    assert a.idler.position[0] - a.sprocket.position[0] == pytest.approx(13 * p, abs=1e-12)
    assert a.sprocket.teeth == 20
    g = belt_geometry(a)
    top = sum(g["spans"][:4])       # sprocket -> rollers -> idler
    bottom = sum(g["spans"][4:])    # idler -> road wheels -> sprocket
    assert top == pytest.approx(13 * p, abs=1e-4) and bottom == pytest.approx(13 * p, abs=1e-4)
    assert g["wrap"][0] == pytest.approx(math.pi, abs=1e-4) and g["wrap"][4] == pytest.approx(math.pi, abs=1e-4)
    assert _track_tension(v) == pytest.approx(0.05 * mass_properties(v).total_mass * G, rel=0.01)


def test_robot_climbs_017_by_028_stairs():
    v = grouser.load_vehicle("robot")
    a = v.tracks.left
    assert 6 <= len(a.roadwheels) <= 8
    assert {w.suspension.type for w in a.roadwheels} == {"rigid"}
    assert 60.0 <= mass_properties(v).total_mass <= 100.0
    rise, run = 0.17, 0.28
    nose_spacing = math.hypot(rise, run)
    contact = a.roadwheels[0].position[0] - a.roadwheels[-1].position[0]
    assert contact > 0.7 and contact > 2 * nose_spacing
    # raised front sprocket and rear idler: ramps steeper than the stairs, reaching above a riser
    g = belt_geometry(a)
    front = g["directions"][0]                          # sprocket -> road wheel 1
    rear = g["directions"][g["names"].index("idler") - 1]  # last road wheel -> idler
    stairs = math.atan2(rise, run)
    assert math.atan2(-front[1], -front[0]) > stairs
    assert math.atan2(rear[1], -rear[0]) > stairs
    ground = min(w.position[1] - w.radius for w in a.roadwheels)
    assert a.sprocket.position[1] + a.sprocket.radius - ground > rise
    assert a.sprocket.position[1] - a.sprocket.radius - ground > 0.1
    assert a.idler.position[1] - a.idler.radius - ground > 0.1
