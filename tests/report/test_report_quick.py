"""`grouser report --quick` on two cheap experiments (massless track, a few seconds simulated):
every page exists with its figures, scenario files that load again, numbers (read from
data-value) and a verdict per comparison, and no placeholder text. The study page's stand-in
study is checked to resolve against its scenario without running it."""
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

import grouser
from grouser.cli import app
from grouser.report import VERDICTS, experiments

PAGES = ["seed003_pivot", "seed001_obstacle"]
PLACEHOLDER = re.compile(r"\bTODO\b|\bnan\b|placeholder|\bTBD\b|\?\?\?", re.IGNORECASE)


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    result = CliRunner().invoke(app, ["report", "-o", str(out), "--quick", "--only", ",".join(PAGES)])
    assert result.exit_code == 0, result.output
    assert "Traceback" not in result.output
    return out


@pytest.mark.parametrize("key", PAGES)
def test_page_has_numbers_verdicts_figures_and_scenarios(report, key):
    page = report / key / "index.html"
    text = page.read_text()
    assert not PLACEHOLDER.search(text), PLACEHOLDER.search(text).group(0)
    rows = re.findall(r"<tr><td>.*?</tr>", text.split('class="comparisons"')[1].split("</table>")[0])
    assert rows
    numbers = [float(v) for v in re.findall(r'class="num ours" data-value="([^"]+)"', text)]
    assert len(numbers) == len(rows)           # every comparison of these pages has our number
    verdicts = re.findall(r'class="verdict [^"]+">([^<]+)</td>', text)
    assert len(verdicts) == len(rows) and set(verdicts) <= set(VERDICTS)
    for src in re.findall(r'<img src="([^"]+)"', text):
        assert (page.parent / src).stat().st_size > 1000
    yamls = re.findall(r'<a href="([^"]+\.yaml)"', text)
    assert yamls
    for name in yamls:
        grouser.load_scenario(page.parent / name)     # each scenario file loads again


def test_index_links_every_page(report):
    index = (report / "index.html").read_text()
    for key in PAGES:
        assert f'href="{key}/index.html"' in index
    assert not PLACEHOLDER.search(index)


def test_bad_only_exits_2():
    result = CliRunner().invoke(app, ["report", "--only", "seed042", "-o", "unused"])
    assert result.exit_code == 2 and "Traceback" not in result.output


def test_lhs_stand_in_study_resolves(tmp_path):
    from grouser.report.core import Context
    from grouser.report.seed002_lhs import load_lhs

    ctx = Context(experiments()["seed002_lhs"], tmp_path, quick=True, scheduler="serial")
    study, sand = load_lhs(ctx)
    plan = study.plan()
    assert plan.envelopes == ("chassis.vel.x", "left.shoe20.bushing.force")
    assert study.design.samples == 3 and study.design.include_nominal
    assert sand or set(plan.names) == {"terrain.friction"}
    assert (Path(ctx.dir) / ("m113_sand_lhs.yaml" if sand else "m113_sand_lhs_standin.yaml")).is_file()
    assert ctx.page.sources and "parameters" in ctx.page.sources[0][1]     # embedded on the page


def test_track_model_switches_every_run_of_a_page_at_step_auto(tmp_path):
    """grouser report --track-model: each run of a page goes to that track model at step auto (the
    page's own step was chosen for its own model), its scenario file says so, and the page notes
    it. The M113 file's step (1 ms) is over the chain's stable step (~0.53 ms): auto takes one
    inside it."""
    from grouser.report.core import Context
    from grouser.report.run import select

    exp = select(["seed001"])[0]
    ctx = Context(exp, tmp_path, quick=True, track_model="segmented")
    r = ctx.run("flat", ctx.scenario("m113_flat", duration=0.02))
    assert r is not None and r.meta["track_model"] == "segmented"
    assert r.meta["step"] < 0.53e-3                      # the report writes auto's step out (core.AUTO_STEP)
    text = (tmp_path / exp.key / "flat.yaml").read_text()
    assert "track_model: segmented" in text and "stability limit" in text
    assert any("track_model: segmented" in n for n in ctx.page.notes)
