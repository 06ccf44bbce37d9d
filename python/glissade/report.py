"""The HTML report of plans and optimizations, for files and for Jupyter.

A Report holds one self-contained page (no server, no network: docs/report.md). In a notebook it
is displayed inline (_repr_html_: the page in an iframe); save(path) writes it.
"""
import html
import os

from glissade import _glissade


class Report:
    """A report page. Make it with of_directory, of_plan or of_outcome."""

    def __init__(self, page):
        self.page = page

    @classmethod
    def of_directory(cls, directory):
        """The report of a result directory (plan.json, summary.json, trajectory.json, mpc.json)."""
        return cls(_glissade.report_html(os.fspath(directory)))

    @classmethod
    def of_plan(cls, plan, model=None):
        """The report of a plan of `model` (default: the model the plan was made with)."""
        model = model if model is not None else getattr(plan, "_model", None)
        if model is None:
            raise ValueError("the plan does not know its model: pass model=")
        plan_json = _glissade.plan_to_json(model, plan, getattr(plan, "_scenario_name", ""))
        return cls(_glissade.report_html_of_files({"plan.json": plan_json}))

    @classmethod
    def of_outcome(cls, scenario, outcome):
        """The report of an optimization: its plan, the header metrics and the cost per iteration."""
        return cls(_glissade.report_html_of_files(_glissade.optimization_files(scenario, outcome)))

    def save(self, path):
        """Writes the page to `path` atomically; returns the path."""
        path = os.fspath(path)
        _glissade.write_output_file(path, self.page)
        return path

    def _repr_html_(self):
        return ('<iframe style="width: 100%; height: 720px; border: 0" srcdoc="' + html.escape(self.page, quote=True) +
                '"></iframe>')
