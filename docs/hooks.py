"""MkDocs hook: the pages that are generated from the code at every build, so they cannot go stale.

- ``reference/<kind>.md`` for scenario, vehicle, soil and study files, from the pydantic schemas
  (``grouser.spec.schema.reference_markdown``), and ``schemas/<kind>.schema.json`` for editors;
- ``reference/cli.md``, walking the click command tree typer builds from ``grouser.cli.app``;
- ``reference/channels.md``'s tables, from the channel layout of library scenarios' builds;
- ``reference/library.md``, the library's entries with their one-line descriptions;
- the report's page list on ``validation.md``, from the report's registry.

Wired in mkdocs.yml under ``hooks:``; ``exclude_docs`` keeps this file out of the site.
"""
from __future__ import annotations

import re

from mkdocs.structure.files import File

KINDS = ("scenario", "vehicle", "soil", "study")


def on_files(files, config):
    from grouser.spec.schema import json_schema_text, reference_markdown

    for kind in KINDS:
        intro = (f"# {kind.capitalize()} file reference\n\n"
                 f"Generated from the schema grouser validates a {kind} file with, at every build of "
                 f"these pages. Quantities (unit column) take a bare number in that SI unit or a "
                 f"string with units, `\"15 km/h\"`. A JSON Schema for editors: "
                 f"[{kind}.schema.json](../schemas/{kind}.schema.json) "
                 f"(`grouser schema {kind} -o {kind}.schema.json`).\n\n")
        body = without_repeated_bounds(reference_markdown(kind).split("\n", 2)[2])
        _add(files, config, f"reference/{kind}.md", intro + body)
        _add(files, config, f"schemas/{kind}.schema.json", json_schema_text(kind))
    _add(files, config, "reference/cli.md", cli_markdown())
    _add(files, config, "reference/library.md", library_markdown())
    return files


# A scalar's bounds as spec/base.py appends them to its description (for `grouser show` and
# editors' hovers): "; bounds: > 0 and <= 20 (m)". Bounds written out by hand (a tuple's, a table's)
# read otherwise and are kept.
_SCALAR_BOUNDS = re.compile(r"; bounds: [<>]=? \S+( and [<>]=? \S+)?( \([^)]*\))?$")


def without_repeated_bounds(markdown: str) -> str:
    """The reference's field tables with a scalar's bounds left out of its description where the
    row's "allowed" column already shows them, so a row does not state them twice."""
    out = []
    for line in markdown.split("\n"):
        cells = re.split(r"(?<!\\)\|", line) if line.startswith("| `") else []
        # ['', field, type, unit, default, allowed, description, '']
        if len(cells) == 8 and cells[5].strip():
            cells[6] = " " + _SCALAR_BOUNDS.sub("", cells[6].strip()) + " "
            line = "|".join(cells)
        out.append(line)
    return "\n".join(out)


def on_page_markdown(markdown, page, config, files):
    # The channel tables go where the hand-written page asks for them.
    if "<!-- channel-tables -->" in markdown:
        markdown = markdown.replace("<!-- channel-tables -->", channels_markdown())
    if "<!-- report-pages -->" in markdown:
        markdown = markdown.replace("<!-- report-pages -->", report_markdown())
    return markdown


def report_markdown() -> str:
    """The report's pages, from its registry: the paper, what it compares, the --only key."""
    from grouser.report import select

    lines = ["| page (`--only`) | paper | what it runs and compares |", "|---|---|---|"]
    for e in select(None):
        lines.append(f"| `{e.key}` | {_cell(e.paper)} | {_cell(e.title)}: {_cell(e.experiment)} |")
    return "\n".join(lines)


def _add(files, config, path, content):
    existing = files.get_file_from_path(path)
    if existing is not None:
        files.remove(existing)
    files.append(File.generated(config, path, content=content))


# ---- the CLI ------------------------------------------------------------------------------------

def cli_markdown() -> str:
    import typer

    from grouser.cli import app

    root = typer.main.get_command(app)
    # typer may vendor its own click: take the classes from the command tree, not `import click`.
    ctx = root.context_class(root, info_name="grouser")
    lines = ["# Command-line reference", "",
             "Generated from the `grouser` command itself at every build of these pages; "
             "`grouser COMMAND --help` prints the same.", "",
             "| command | what it does |", "|---|---|"]
    commands = root.list_commands(ctx)
    for name in commands:
        cmd = root.get_command(ctx, name)
        lines.append(f"| [`{name}`](#{name}) | {_first_line(cmd.help)} |")
    lines += ["", "Global options: `--version` (print grouser's version), `--help`.", ""]
    for name in commands:
        cmd = root.get_command(ctx, name)
        sub = cmd.context_class(cmd, info_name=name, parent=ctx)
        usage = " ".join(cmd.collect_usage_pieces(sub)).replace("{", "").replace("}", "").upper().replace("[OPTIONS]", "[OPTIONS]")
        lines += [f"## {name}", "", f"```text\ngrouser {name} {usage}\n```", "",
                  _clean(cmd.help), ""]
        args = [p for p in cmd.params if p.param_type_name == "argument"]
        opts = [p for p in cmd.params if p.param_type_name == "option" and p.name != "help"]
        if args:
            lines += ["| argument | help |", "|---|---|"]
            for p in args:
                lines.append(f"| `{p.name.upper()}`{'' if p.required else ' (optional)'} | "
                             f"{_cell(getattr(p, 'help', '') or '')} |")
            lines.append("")
        if opts:
            lines += ["| option | type | default | help |", "|---|---|---|---|"]
            for p in opts:
                names = ", ".join(f"`{o}`" for o in p.opts + p.secondary_opts)
                flag = getattr(p, "is_flag", False) or _typename(p, sub) == "bool"
                typ = "flag" if flag else _typename(p, sub)
                default = "" if p.default in (None, False, ()) or flag else f"`{p.default}`"
                more = " (repeatable)" if getattr(p, "multiple", False) else ""
                lines.append(f"| {names} | {typ}{more} | {default} | {_cell(p.help or '')} |")
            lines.append("")
    return "\n".join(lines)


def _typename(p, ctx) -> str:
    """'int', 'path', ... across click's API (``p.type``) and typer's own (``display_type``)."""
    t = getattr(p, "type", None)
    if t is not None and getattr(t, "name", None):
        return t.name.lower()
    try:
        return p.display_type(ctx).strip("<>").replace("list[str]", "text")
    except Exception:
        return ""


def _first_line(text: str | None) -> str:
    return _cell((text or "").strip().split("\n\n")[0].replace("\n", " "))


def _clean(text: str | None) -> str:
    # Docstring paragraphs, re-flowed; typer's \b markers dropped.
    paras = [" ".join(p.split()) for p in (text or "").replace("\b", "").split("\n\n")]
    return "\n\n".join(p.replace("<", "&lt;").replace(">", "&gt;") for p in paras if p)


def _cell(text: str) -> str:
    # Help texts say "out/<scenario>": escape what Markdown would take for HTML.
    return text.replace("<", "&lt;").replace(">", "&gt;").replace("|", "\\|").replace("\n", " ")


# ---- the library --------------------------------------------------------------------------------

def library_markdown() -> str:
    from grouser.spec.library import KINDS as LIB_KINDS, entries

    lines = ["# The library", "",
             "What ships with grouser, listed from the files themselves at every build of these pages "
             "(`grouser list` prints the same). Use a name wherever a file is asked for "
             "(`vehicle: m113`, `soil: dry_sand`, `file: hill.png`); `grouser show KIND NAME` prints the "
             "commented file and `grouser new KIND MINE --from NAME` copies it to edit.", ""]
    for kind in LIB_KINDS:
        lines += [f"## {kind.capitalize()}", "", "| name | description |", "|---|---|"]
        lines += [f"| `{e.name}` | {_cell(e.description)} |" for e in entries(kind)]
        lines.append("")
    return "\n".join(lines)


# ---- channels -----------------------------------------------------------------------------------

#: (title, scenario, settings): the library runs whose channels the tables list. The segmented
#: run takes a step inside the M113 chain's stable one, so that the build accepts it.
CHANNEL_CASES = (
    ("Massless track, rigid ground (`m113_flat`)", "m113_flat", {}),
    ("Segmented track, rigid ground (`m113_flat --track-model segmented`)", "m113_flat",
     {"track_model": "segmented", "step": 1e-4}),
    ("Massless track on soft soil (`m113_sand`)", "m113_sand", {}),
)


def channels_markdown() -> str:
    import grouser
    from grouser.sim.recorder import channel_layout
    from grouser.sim.run import build

    out = []
    seen: set[str] = set()
    for title, name, settings in CHANNEL_CASES:
        b = build(grouser.load_scenario(name, **settings))
        layout = channel_layout(b.wheel_names, b.link_names, b.chain_names, b.soil_names)
        rows = _patterns(layout)
        new = [(p, u, n) for p, u, n in rows if p not in seen]
        seen.update(p for p, _, _ in rows)
        out += [f"### {title}", "",
                f"{len(layout)} channels; " + ("the ones not listed above:" if out else "all of them:"), "",
                "| channel | unit | how many |", "|---|---|---|"]
        out += [f"| `{p}` | {u} | {n} |" for p, u, n in new]
        out.append("")
    return "\n".join(out)


def _patterns(layout):
    """Channels with their numbers folded: left.roadwheel1.load ... -> left.roadwheel<k>.load."""
    found: dict[str, list] = {}
    for name, unit in layout:
        pattern = re.sub(r"(roadwheel|arm|shoe|roller)\d+", r"\1<k>", name)
        pattern = re.sub(r"\.span\.[a-z0-9_]+\.tension", ".span.<a>_<b>.tension", pattern)
        entry = found.setdefault(pattern, [unit, 0])
        entry[1] += 1
    return [(p, u, n) for p, (u, n) in found.items()]
