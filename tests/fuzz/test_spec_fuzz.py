"""Property-based hostile input (grouser issue 17): scenario and vehicle data generated from the
schemas' field names and from mutations of every library file (wrong types, NaN and infinity,
huge, tiny and negative numbers, bad units, deleted and unknown keys), and garbage bytes as files.

The property: loading, validating and compiling (the compiler's size checks and allocations, no
stepping) either succeeds or raises a SpecError whose path names a field; never another exception,
never past a time or memory budget (RLIMIT_AS is not set here: the budgets are the schema's own,
grouser.spec.budget, and each example is timed)."""
import copy
import math
import resource
import time

from hypothesis import given, note
from hypothesis import strategies as st

from grouser.errors import SpecError
from grouser.spec.io import (_read_yaml, bounded_load, library_names, load_scenario, load_vehicle,
                             scenario_dict, vehicle_dict)
from grouser.spec.scenario import Scenario
from grouser.spec.vehicle import Vehicle

#: Seconds one example may take (load + validate + compile): the slowest legal library compile is
#: well under a second; the margin is for a loaded machine and the first compile of a process.
EXAMPLE_BUDGET_S = 60.0
#: Growth of this process's peak memory one example may cause, bytes.
EXAMPLE_MEMORY = 1.5 * 2 ** 30

ROOTS = set(Scenario.model_fields) | {"scenario", "vehicle", "overrides", "--set", "terrain", "kind"}


def _scenario_data(name):
    data, base = scenario_dict(name)
    from grouser.spec.io import _absolutize_files

    data = _absolutize_files(data, base)
    data["vehicle"] = vehicle_dict(data["vehicle"], base) if isinstance(data["vehicle"], str) else data["vehicle"]
    data.pop("overrides", None)
    return data


SCENARIOS = {n: _scenario_data(n) for n in library_names("scenarios")}
VEHICLES = {n: vehicle_dict(n) for n in library_names("vehicles")}


def _leaves(d, prefix=()):
    """Every path into nested dicts and lists (leaves and inner nodes)."""
    out = []
    if isinstance(d, dict):
        for k, v in d.items():
            out.append(prefix + (k,))
            out += _leaves(v, prefix + (k,))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            out.append(prefix + (i,))
            out += _leaves(v, prefix + (i,))
    return out


NASTY = st.sampled_from([math.nan, math.inf, -math.inf, 1e300, -1e300, 1e30, -1.0, 0.0, 1e-300, -0.0,
                         10 ** 12, -(10 ** 12), 2 ** 63, True, None, "", "abc", "3 kg", "1e400 m",
                         "nan", "-inf s", "15 km/h", "2 deg", [], [1.0], [math.nan, 1.0], {}, {"a": 1},
                         "mirror", [[0, 0], [math.nan, 1]], [1e300, 1e300, 1e300]])
JSONISH = st.recursive(
    st.none() | st.booleans() | st.floats(allow_nan=True, allow_infinity=True) | st.integers()
    | st.text(max_size=12),
    lambda kids: st.lists(kids, max_size=4) | st.dictionaries(st.text(max_size=8), kids, max_size=4),
    max_leaves=12)


@st.composite
def mutated(draw, library):
    name = draw(st.sampled_from(sorted(library)))
    data = copy.deepcopy(library[name])
    for _ in range(draw(st.integers(1, 3))):
        paths = _leaves(data)
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        node = data
        for k in path[:-1]:
            node = node[k]
        how = draw(st.sampled_from(["value", "value", "delete", "unknown", "jsonish"]))
        if how == "delete":
            del node[path[-1]]
        elif how == "unknown" and isinstance(node, dict):
            node[draw(st.text(min_size=1, max_size=8))] = draw(NASTY)
        elif how == "jsonish":
            node[path[-1]] = draw(JSONISH)
        else:
            node[path[-1]] = draw(NASTY)
    note(f"from {name}")
    return data


def _peak():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def _check(load, data):
    t0, m0 = time.perf_counter(), _peak()
    try:
        spec = load(data)
        if isinstance(spec, Scenario):
            from grouser.sim.run import build

            build(spec)   # the compiler: terrain, soil grid, model arrays; no stepping
    except SpecError as exc:
        assert exc.path, f"a SpecError without a field: {exc}"
        root = exc.path.split(".")[0].split("[")[0]
        # A schema field, or a key the data holds (an unknown key is named as written).
        written = set(map(str, data)) if isinstance(data, dict) else set()
        assert root in ROOTS | written or exc.path.startswith(("/", "vehicle")) or (
            exc.path.startswith(("hull", "tracks", "name", "description", "source"))), \
            f"unexpected field path {exc.path!r}"
        assert str(exc)
    finally:
        assert time.perf_counter() - t0 < EXAMPLE_BUDGET_S
        assert _peak() - m0 < EXAMPLE_MEMORY


@given(mutated(SCENARIOS))
def test_mutated_library_scenarios(data):
    _check(load_scenario, data)


@given(mutated(VEHICLES))
def test_mutated_library_vehicles(data):
    _check(load_vehicle, data)


@given(st.sampled_from(sorted(SCENARIOS)),
       st.dictionaries(st.sampled_from(sorted(Scenario.model_fields)), JSONISH | NASTY, min_size=1, max_size=4))
def test_schema_fields_with_any_value(name, fields):
    # Each top-level field of the Scenario schema set to arbitrary data.
    data = {**copy.deepcopy(SCENARIOS[name]), **fields}
    _check(load_scenario, data)


@given(st.dictionaries(st.sampled_from(sorted(Vehicle.model_fields)), JSONISH | NASTY, max_size=5))
def test_vehicle_schema_fields_with_any_value(fields):
    _check(load_vehicle, fields)


@given(st.binary(max_size=400) | st.text(max_size=400).map(lambda t: t.encode("utf-8"))
       | st.text(max_size=200).map(lambda t: t.encode("utf-16")))
def test_garbage_files(tmp_path_factory, raw):
    p = tmp_path_factory.mktemp("garbage") / "s.yaml"
    p.write_bytes(raw)
    try:
        data = _read_yaml(p, "scenario")
    except SpecError as exc:
        assert exc.path == "scenario"
        return
    assert isinstance(data, dict)
    _check(load_scenario, data)


@given(st.integers(1, 12), st.integers(1, 12))
def test_alias_bombs_and_deep_nesting(width, depth):
    # A "billion laughs" of width**depth nodes, and nesting `depth * 20` deep: refused (or loaded
    # when small), always at once.
    names = [f"a{i}" for i in range(depth)]
    text = f"{names[0]}: &{names[0]} [{', '.join(['x'] * width)}]\n" + "".join(
        f"{b}: &{b} [{', '.join([f'*{a}'] * width)}]\n" for a, b in zip(names, names[1:]))
    t0 = time.perf_counter()
    try:
        bounded_load(text, "scenario")
    except SpecError as exc:
        assert "aliases" in exc.allowed
        assert width ** depth > 10 ** 5
    deep = "x: " + "[" * (depth * 20) + "]" * (depth * 20)
    try:
        bounded_load(deep, "scenario")
        assert depth * 20 < 100
    except SpecError as exc:
        assert "deeper than" in exc.allowed
    assert time.perf_counter() - t0 < 5.0
