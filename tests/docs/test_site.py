"""The documentation: the site builds with ``mkdocs build --strict`` (a broken link, a missing
page or a bad docstring reference fails it), its generated pages say what the code says, and every
code block of the docs and the README runs.

How a block is run, by its language:

- ``python``: executed; the blocks of one page share a namespace, in page order;
- ``bash``: each line starting with ``grouser`` runs through the CLI (typer's test runner) and must
  exit 0; ``make demo`` is ``grouser demo`` (the Makefile's recipe, checked below), run once per
  test process; ``make test``,
  ``make venv`` and ``make docs`` are not run (the first is what runs this test, the others set up
  the environment it runs in or serve pages forever); any other line fails the test;
- ``yaml``: parsed, then validated as the file it is (a scenario, or a fragment of one on the
  M113; a soil; a study); one named like a library file must match it key for key;
  ``<!-- file: NAME -->`` before it also writes it to NAME for later blocks;
- ``text``: printed output or usage, shown, not run.

A page's blocks run in a fresh folder holding ``examples/`` (a link to the repository's), so paths
such as ``examples/m113_flat.yaml`` and ``out/...`` work as in a clone. ``<!-- exit: N -->``
before a block expects exit code N from its commands. ``<!-- not-run: REASON -->`` skips a block;
it is allowed only for blocks that need a cluster or a long run, and REASON must say which.
"""
from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
PAGES = sorted(p for p in DOCS.rglob("*.md")) + [ROOT / "README.md"]

FENCE = re.compile(r"^```(\w*)[^\n]*\n(.*?)^```\s*$", re.S | re.M)
MARKER = re.compile(r"<!--\s*(file|not-run|exit):\s*(.*?)\s*-->\s*$")
LANGUAGES = {"python", "bash", "yaml", "text"}
SETUP = {"make test": "runs this test", "make venv": "sets up the environment this test runs in",
         "make docs": "serves the pages until stopped"}
# Why a block may be left out: it needs what a test machine does not have, or runs for minutes.
NOT_RUN_REASONS = ("cluster", "server", "runs every experiment for minutes")


def blocks(path: Path):
    """(language, code, markers, line) of each fenced block; markers from the comment lines
    directly above it."""
    text = path.read_text()
    out = []
    for m in FENCE.finditer(text):
        before = text[:m.start()].rstrip("\n").splitlines()
        markers = {}
        for line in reversed(before):
            mm = MARKER.search(line.strip())
            if not mm:
                break
            markers[mm.group(1)] = mm.group(2)
        out.append((m.group(1), m.group(2), markers, text[:m.start()].count("\n") + 1))
    return out


def _id(path: Path) -> str:
    return str(path.relative_to(ROOT))


@pytest.mark.parametrize("page", PAGES, ids=_id)
def test_every_block_has_a_known_language(page):
    for lang, _, markers, line in blocks(page):
        assert lang in LANGUAGES, f"{_id(page)}:{line}: code block language {lang!r} (use one of {LANGUAGES})"
        if "not-run" in markers:
            reason = markers["not-run"]
            assert any(r in reason for r in NOT_RUN_REASONS), \
                f"{_id(page)}:{line}: a block is left out only for a cluster, a server or a long run: {reason!r}"


def test_make_demo_is_grouser_demo():
    # The docs' `make demo` is run as `grouser demo`: check that it is what the Makefile does.
    recipe = re.search(r"^demo:.*\n\t(.*)$", (ROOT / "Makefile").read_text(), re.M).group(1)
    assert recipe.strip() == "$(BIN)/grouser demo"


def _shell_lines(code: str):
    joined = code.replace("\\\n", " ")
    for raw in joined.splitlines():
        words = shlex.split(raw, comments=True)
        if words:
            yield raw.strip(), words


def _run_cli(words, expect: int, where: str):
    from typer.testing import CliRunner

    from grouser.cli import app

    result = CliRunner().invoke(app, words[1:])
    assert "Traceback" not in result.output, f"{where}: {' '.join(words)}\n{result.output}"
    assert result.exit_code == expect, \
        f"{where}: `{' '.join(words)}` exited {result.exit_code}, expected {expect}\n{result.output}"
    return result


_DEMO: list[Path] = []


def _demo_once(where: str):
    """``make demo`` (= ``grouser demo``, test_make_demo_is_grouser_demo) runs once per test
    process; a later page gets a copy of its out/demo, as a reader who ran it once has."""
    import shutil

    if not _DEMO:
        _run_cli(["grouser", "demo"], 0, where)
        _DEMO.append(Path("out/demo").resolve())
    elif not Path("out/demo").exists():
        shutil.copytree(_DEMO[0], "out/demo")
    assert {"overview.png", "animation.gif", "result.h5"} <= {p.name for p in Path("out/demo").iterdir()}


def _check_yaml(code: str, markers: dict, where: str):
    from grouser.errors import SpecError

    data = yaml.safe_load(code)
    assert isinstance(data, dict), f"{where}: a YAML block is a mapping"
    name = markers.get("file")
    if name:
        Path(name).write_text(code)
    _same_as_library(data, where)
    try:
        if "bekker" in data:
            from grouser.spec.soil import load_soil

            load_soil(data)
        elif "parameters" in data:
            from grouser.study import load_study

            path = Path(name or "block_study.yaml")
            path.write_text(code)
            load_study(str(path))
        else:
            import grouser

            grouser.load_scenario({"vehicle": "m113", **data} if "vehicle" not in data else data)
    except SpecError as exc:
        pytest.fail(f"{where}: the YAML block is not valid: {exc}")


def _same_as_library(data: dict, where: str):
    """A block named like a library file shows that file: each key it writes has the file's value."""
    from grouser.spec.library import KINDS, find

    for kind in KINDS[:-1]:
        try:
            entry = find(kind, str(data.get("name")))
        except Exception:
            continue
        lib = yaml.safe_load(entry.path.read_text())
        differs = {k for k in data if lib.get(k) != data[k]}
        assert not differs, f"{where}: the block names library {kind[:-1]} {entry.name} but differs in {differs}"


@pytest.mark.parametrize("page", [p for p in PAGES if blocks(p)], ids=_id)
def test_code_blocks_run(page, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    namespace: dict = {"__name__": "__docs__"}
    for lang, code, markers, line in blocks(page):
        where = f"{_id(page)}:{line}"
        if "not-run" in markers or lang == "text":
            continue
        if lang == "python":
            exec(compile(code, where, "exec"), namespace)
        elif lang == "yaml":
            _check_yaml(code, markers, where)
        elif lang == "bash":
            expect = int(markers.get("exit", 0))
            for raw, words in _shell_lines(code):
                if raw in SETUP or " ".join(words) in SETUP:
                    continue
                if words[:2] == ["make", "demo"]:
                    _demo_once(where)
                    continue
                assert words[0] == "grouser", f"{where}: `{raw}` is not a grouser command; mark the block " \
                                              "not-run with the reason, or show it as text"
                _run_cli(words, expect, where)


def test_reference_lists_every_field():
    """Each block of each file kind has a table with every field of its model."""
    from grouser.spec.schema import KINDS, json_schema, reference_markdown

    for kind in KINDS:
        schema = json_schema(kind)
        text = reference_markdown(kind)
        for name, d in [(schema["title"], schema), *schema.get("$defs", {}).items()]:
            section = text.split(f"### {name}\n", 1)[1].split("\n### ", 1)[0]
            for field in d.get("properties", {}):
                assert f"| `{field}` |" in section, f"{kind}: {name}.{field} missing from the reference"


def test_reference_gives_units_and_defaults():
    from grouser.spec.schema import reference_markdown

    text = reference_markdown("scenario")
    scenario = text.split("### Scenario\n", 1)[1].split("\n### ", 1)[0]
    # duration: a quantity in s, 10 s by default, positive (grouser.spec.scenario.Scenario).
    assert re.search(r"\| `duration` \| quantity \| s \| `10.0` \| > 0; ≤ 1000000.0 \|", scenario)
    from grouser.spec.scenario import TRACK_MODELS

    assert ", ".join(f"`{m}`" for m in TRACK_MODELS) in scenario


def test_site_builds_strict(tmp_path):
    site = tmp_path / "site"
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    proc = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(site)],
                          cwd=ROOT, capture_output=True, text=True, env=env, timeout=600)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    from grouser.spec.schema import KINDS, json_schema

    for kind in KINDS:
        published = json.loads((site / "schemas" / f"{kind}.schema.json").read_text())
        assert published == json_schema(kind)
        assert (site / "reference" / kind / "index.html").is_file()
    cli = (site / "reference" / "cli" / "index.html").read_text()
    for command in ("run", "list", "show", "new", "schema", "channels", "plot", "sweep", "report"):
        assert f'id="{command}"' in cli, f"the CLI reference has no section for {command}"
    for option in ("--track-model", "--t-end", "--from", "--force", "--scheduler", "--sinkage-map"):
        assert f"<code>{option}</code>" in cli, f"the CLI reference does not list {option}"
    channels = (site / "reference" / "channels" / "index.html").read_text()
    assert "left.shoe&lt;k&gt;.bushing.force" in channels and "left.sinkage" in channels
    library = (site / "reference" / "library" / "index.html").read_text()
    assert "hill.png" in library and "dry_sand" in library
    assert (site / "architecture" / "index.html").is_file()
    assert not (site / "hooks.py").exists()
