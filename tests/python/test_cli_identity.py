"""The bindings give the command's results bit for bit: the same scenario optimized by
`glissade optimize` and by glissade.optimize_scenario writes the same plan.json, whatever the
thread counts."""
import json

import numpy as np

import glissade
from conftest import run_cli, scenario_file

PLAN_FIELDS = ["q", "v", "u", "control", "contact_positions", "contact_forces", "contact_velocities", "contact_normals", "gaps"]


def test_optimize_matches_the_command_bit_for_bit(cli, tmp_path):
    command_dir, python_dir = tmp_path / "cli", tmp_path / "python"
    run_cli(cli, "optimize", scenario_file("emerging_gait"), "--out", str(command_dir), "--max-iterations", "6",
            "--threads", "1", "--set", "mu=0.5", "--quiet", "--no-report")
    scenario = glissade.load_scenario(scenario_file("emerging_gait"), {"mu": "0.5"})
    outcome = glissade.optimize_scenario(scenario, max_iterations=6, threads=2)
    glissade.write_optimization_outputs(str(python_dir), scenario, outcome)

    assert (python_dir / "plan.json").read_bytes() == (command_dir / "plan.json").read_bytes()
    plan, name, robot = glissade.read_plan(str(command_dir / "plan.json"))
    assert name == "emerging_gait" and robot.endswith("anymal.yaml")
    mine = outcome.plan
    assert plan.knots == mine.knots == scenario.knots and plan.dt == mine.dt
    for field in PLAN_FIELDS:
        np.testing.assert_array_equal(getattr(plan, field), getattr(mine, field), err_msg=field)
    assert plan.modes == mine.modes
    assert isinstance(outcome, glissade.OptimizationOutcome) and outcome.wall_time > 0 and outcome.mean_iteration_rate > 0
    text = glissade.plan_to_json(scenario.model, mine, scenario.name, scenario.robot_file)
    assert text == (command_dir / "plan.json").read_text(encoding="utf-8")

    metrics = glissade.compute_metrics(scenario.model, plan)
    assert isinstance(metrics, glissade.PlanMetrics)
    expected = outcome.metrics
    assert metrics.max_clearance == expected.max_clearance and metrics.slip_distance == expected.slip_distance
    assert metrics.lift_off_count == expected.lift_off_count
    np.testing.assert_array_equal(metrics.base_displacement, expected.base_displacement)
    assert metrics.base_yaw == expected.base_yaw and metrics.longest_flight == expected.longest_flight
    assert metrics.max_cone_violation == expected.max_cone_violation and metrics.max_penetration == expected.max_penetration
    assert metrics.total_slip_distance == expected.total_slip_distance
    assert metrics.loaded_slip_distance == expected.loaded_slip_distance
    assert metrics.com_cop_deviation == expected.com_cop_deviation

    summary = json.loads((command_dir / "summary.json").read_text())
    mine_summary = json.loads(glissade.summary_json(scenario, outcome))
    assert json.loads((python_dir / "summary.json").read_text())["final_cost"] == mine_summary["final_cost"]
    for key in ("initial_cost", "final_cost", "status", "final_cost_parts", "metrics", "iterations"):
        assert summary[key] == mine_summary[key], key
    assert [i["cost"] for i in summary["history"]] == [i["cost"] for i in outcome.iterations]
    assert summary["final_cost"] == outcome.final_cost and summary["final_cost_parts"] == outcome.cost_parts
    assert outcome.threads == 2 and summary["threads"] == 1
