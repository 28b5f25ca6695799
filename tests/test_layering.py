"""The package layering (docs/architecture.md): model/ is a leaf, kernels never import the
compiler, and no module imports one that (directly or not) imports it back. Imports inside
functions count: a lazy import hides a cycle from the interpreter, not from a reader."""
import ast
from pathlib import Path

import grouser

ROOT = Path(grouser.__file__).parent


def _module(path: Path) -> str:
    parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _graph():
    graph = {}
    for path in sorted(ROOT.rglob("*.py")):
        name = _module(path)
        pkg = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        deps = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = pkg.split(".")
                    base = base[: len(base) - node.level + 1]
                    mod = ".".join(base + ([node.module] if node.module else []))
                else:
                    mod = node.module or ""
                if not mod.startswith("grouser"):
                    continue
                for alias in node.names:
                    deps.add(mod + "." + alias.name if (mod + "." + alias.name) in _MODULES else mod)
            elif isinstance(node, ast.Import):
                deps.update(a.name for a in node.names if a.name.startswith("grouser"))
        graph[name] = {d for d in deps if d in _MODULES and d != name}
    return graph


PATHS = {_module(p): p for p in ROOT.rglob("*.py")}
_MODULES = set(PATHS)
GRAPH = _graph()


def _kernel_modules():
    return [m for m in GRAPH if "@njit" in PATHS[m].read_text()]


def test_model_schema_is_a_leaf():
    leaf = {m: d for m, d in GRAPH.items() if m.startswith("grouser.model")}
    assert leaf, "no grouser.model package"
    for m, deps in leaf.items():
        assert all(d.startswith("grouser.model") for d in deps), f"{m} imports {deps}"


def test_kernels_never_import_the_compiler():
    kernels = _kernel_modules()
    assert len(kernels) > 10
    for m in kernels:
        assert not any(d.startswith("grouser.compiler") for d in GRAPH[m]), f"kernel module {m} imports {GRAPH[m]}"


def test_no_module_cycles():
    """Tarjan's strongly connected components: every one must be a single module."""
    index, low, stack, on, comps = {}, {}, [], set(), []
    counter = [0]

    def edges(m):
        return GRAPH[m]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges(v):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            comps.append(comp)

    for v in GRAPH:
        if v not in index:
            visit(v)
    cycles = [sorted(c) for c in comps if len(c) > 1]
    assert not cycles, f"module cycles: {cycles}"
