"""The report: the page of a result directory, of a plan, of an optimization, inline in Jupyter."""
import html
import json
import re

import numpy as np
import pytest

import glissade
from conftest import scenario_file

pytestmark = pytest.mark.skipif(not glissade.with_report, reason="built without the report component")


def page_data(page):
    """The data the page embeds (<script type="application/json" id="glissade-data">)."""
    match = re.search(r'<script type="application/json" id="glissade-data">(.*?)</script>', page, re.S)
    assert match, "no embedded data"
    return json.loads(match.group(1))


@pytest.fixture(scope="module")
def optimized():
    scenario = glissade.load_scenario(scenario_file("emerging_gait"), {"horizon": "0.5"})
    return scenario, glissade.optimize_scenario(scenario, max_iterations=3)


def test_plan_report_writes_a_page_of_the_plan(optimized, tmp_path):
    scenario, outcome = optimized
    plan = outcome.plan
    path = plan.report(tmp_path / "plan.html")
    assert path == str(tmp_path / "plan.html")
    data = page_data(open(path, encoding="utf-8").read())
    assert data["plan"]["scenario"] == "emerging_gait" and data["plan"]["knots"] == plan.knots
    assert data["plan"]["robot"]["name"] == "anymal" and data["summary"] is None
    np.testing.assert_allclose(np.array(data["plan"]["q"]), plan.q, rtol=1e-5, atol=1e-6)  # six digits
    stepped = glissade.rollout_plan(glissade.Stepper(scenario.model, scenario.stepper), scenario.x0, outcome.controls)
    assert page_data(glissade.Report.of_plan(stepped).page)["plan"]["knots"] == plan.knots
    bare, _, _ = glissade.read_plan(_written_plan(scenario, outcome, tmp_path))
    with pytest.raises(ValueError, match="model="):
        bare.report(tmp_path / "bare.html")
    assert page_data(open(bare.report(tmp_path / "bare.html", model=scenario.model)).read())["plan"]["knots"] == plan.knots


def _written_plan(scenario, outcome, tmp_path):
    directory = tmp_path / "written"
    glissade.write_optimization_outputs(str(directory), scenario, outcome)
    return str(directory / "plan.json")


def test_outcome_report_has_the_header_and_the_cost_history(optimized, tmp_path):
    scenario, outcome = optimized
    data = page_data(open(outcome.report(tmp_path / "outcome.html"), encoding="utf-8").read())
    summary = data["summary"]
    assert summary["iterations"] == len(outcome.iterations) and summary["status"] == outcome.status.description
    assert len(summary["history"]["iteration"]) == len(outcome.iterations)
    unknown = glissade._glissade.optimize_scenario(scenario, 1, 1, None)  # made without the wrapper
    with pytest.raises(ValueError, match="does not know its scenario"):
        unknown.report(tmp_path / "unknown.html")
    report = glissade.Report.of_outcome(scenario, outcome)
    assert page_data(report.page)["summary"]["final_cost"] == pytest.approx(outcome.final_cost, rel=1e-5)


def test_directory_reports_and_jupyter_display(optimized, tmp_path):
    scenario, outcome = optimized
    glissade.write_optimization_outputs(str(tmp_path), scenario, outcome)
    page = glissade.report_html(str(tmp_path))
    report = glissade.Report.of_directory(tmp_path)
    assert report.page == page and page.startswith("<!doctype html>")
    inline = report._repr_html_()
    assert inline.startswith("<iframe") and html.unescape(re.search(r'srcdoc="(.*)"', inline, re.S).group(1)) == page
    assert glissade.write_report(str(tmp_path)) == str(tmp_path / "report.html")
    assert (tmp_path / "report.html").read_text(encoding="utf-8") == page
    other = tmp_path / "deep" / "other.html"
    assert glissade.write_report(str(tmp_path), str(other)) == str(other) and other.exists()
    assert report.save(tmp_path / "saved.html") == str(tmp_path / "saved.html")
    assert (tmp_path / "saved.html").read_text(encoding="utf-8") == page
    # The page of the files in memory is the page of the directory; writing the outputs again
    # replaces the result directory as a whole, so the earlier report goes with the old files.
    assert glissade.Report.of_outcome(scenario, outcome).page == page
    files = glissade.optimization_files(scenario, outcome)
    assert sorted(files) == ["plan.json", "summary.json"] and glissade.report_html_of_files(files) == page
    with pytest.raises(glissade.InputError, match="plan.json: a file"):
        glissade.report_html_of_files({"summary.json": files["summary.json"]})
    glissade.write_optimization_outputs(str(tmp_path), scenario, outcome)
    assert not (tmp_path / "report.html").exists() and (tmp_path / "saved.html").exists()


def test_missing_plan_is_an_input_error(tmp_path):
    with pytest.raises(glissade.InputError) as error:
        glissade.report_html(str(tmp_path))
    assert error.value.file == str(tmp_path / "plan.json")


def test_write_output_file_is_atomic_and_names_a_bad_path(tmp_path):
    target = tmp_path / "a" / "b.txt"
    glissade.write_output_file(str(target), "text")
    assert target.read_text() == "text" and sorted(p.name for p in target.parent.iterdir()) == ["b.txt"]
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(glissade.WriteError, match="Not a directory") as error:
        glissade.write_output_file(str(blocker / "x.txt"), "text")
    assert isinstance(error.value, OSError) and str(blocker) in str(error.value)
