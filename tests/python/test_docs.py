"""The example of docs/python.md runs as written (from a directory with the checkout's models
and scenarios)."""
import contextlib
import io
import os
import re

from conftest import ROOT


def test_the_api_example_of_the_documentation_runs(tmp_path):
    text = (ROOT / "docs" / "python.md").read_text(encoding="utf-8")
    (code,) = [block for block in re.findall(r"```python\n(.*?)```", text, re.S)]
    for name in ("models", "scenarios"):
        os.symlink(ROOT / name, tmp_path / name)
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            namespace = {}
            exec(compile(code, "docs/python.md", "exec"), namespace)
    finally:
        os.chdir(cwd)
    assert (tmp_path / "gait.html").exists()
    assert namespace["status"].usable and namespace["A"].shape == (36, 36)
    assert namespace["report"].completed and namespace["mpc"].completed and not namespace["mpc"].fell
    assert namespace["solver"].cost < namespace["solver"].initial_cost
    assert namespace["A_fd"].shape == (36, 36)
