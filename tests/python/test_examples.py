"""The examples of examples/python run and do what they say."""
import re
import subprocess
import sys

from conftest import ROOT, run_cli, scenario_file

EXAMPLES = ROOT / "examples" / "python"


def run_example(name, *args, cwd):
    result = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], cwd=cwd, capture_output=True,
                            text=True, timeout=900)
    assert result.returncode == 0, result.stdout + result.stderr
    return result.stdout


def test_emerging_gait_in_ten_lines(tmp_path):
    assert len((EXAMPLES / "emerging_gait.py").read_text().splitlines()) <= 10
    out = run_example("emerging_gait.py", cwd=tmp_path)
    forward, lift_offs = re.search(r"base (\S+) m forward, (\d+) lift-offs", out).groups()
    assert float(forward) > 0.4 and int(lift_offs) >= 4  # the gait emerged (docs/scenarios.md)
    assert (tmp_path / "emerging_gait.html").read_text(encoding="utf-8").startswith("<!doctype html>")


def test_friction_sweep_draws_the_figure(tmp_path):
    out = run_example("friction_sweep.py", "--mu", "0.3", "1.0", "--iterations", "8", "--out", "sweep.png", cwd=tmp_path)
    rows = re.findall(r"^\s*(0\.30|1\.00)\s+(\S+)\s+(\d+)\s+(\S+)\s+(\S+)$", out, re.M)
    assert [r[0] for r in rows] == ["0.30", "1.00"]
    assert all(float(r[4]) > 0 for r in rows)
    assert (tmp_path / "sweep.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_step_loop_reproduces_the_command_plan(cli, tmp_path):
    run_cli(cli, "optimize", scenario_file("emerging_gait"), "--out", str(tmp_path / "plan"), "--max-iterations", "5",
            "--quiet", "--no-report")
    out = run_example("step_loop.py", scenario_file("emerging_gait"), tmp_path / "plan" / "plan.json", cwd=tmp_path)
    assert "200 steps of 0.01 s: largest difference from the plan 0\n" in out
    assert len(re.findall(r"^\s*(LF|LH|RF|RH) [#.]+$", out, re.M)) == 4


def test_friction_dataset_makes_the_figure_from_the_dataset(tmp_path):
    args = ("--iterations", "3", "--horizon", "0.3", "--dataset", "grid.zarr", "--out", "grid.png")
    out = run_example("friction_dataset.py", *args, cwd=tmp_path)
    assert "16 runs stored, 0 already in grid.zarr" in out
    assert len(re.findall(r"^goal 0\.[2-5] m  mu [01]\.\d  ok ", out, re.M)) == 16
    assert (tmp_path / "grid.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    again = run_example("friction_dataset.py", *args, cwd=tmp_path)
    assert "0 runs stored, 16 already in grid.zarr" in again
