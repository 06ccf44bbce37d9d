"""Scenarios: loading, overrides, building in code, and bad input named by file and key."""
import numpy as np
import pytest

import glissade
from conftest import robot_file, scenario_file


def test_load_scenario_reads_the_file():
    scenario = glissade.load_scenario(scenario_file("emerging_gait"))
    assert isinstance(scenario, glissade.Scenario)
    assert scenario.name == "emerging_gait" and scenario.file == scenario_file("emerging_gait")
    assert scenario.robot_file.endswith("anymal.yaml") and scenario.model.name == "anymal"
    assert (scenario.horizon, scenario.knots, scenario.stepper.dt) == (2.0, 200, 0.01)
    assert scenario.stepper.contact.mu == 0.7 and scenario.solver.max_iterations == 300
    assert scenario.initial_guess == glissade.InitialGuess.GRAVITY_COMPENSATION
    assert scenario.costs.running.names == ["regularization", "input"] and scenario.costs.terminal.names == ["goal"]
    np.testing.assert_array_equal(scenario.x0[:scenario.model.nq], scenario.model.q_nominal)


def test_the_balance_guess_feeds_back_the_base():
    scenario = glissade.load_scenario(scenario_file("stand"))
    assert scenario.initial_guess == glissade.InitialGuess.BALANCE
    balance = glissade.scenario_guess(scenario)
    pd = glissade.scenario_guess(glissade.load_scenario(scenario_file("stand"), {"initial_guess": "gravity_compensation"}))
    np.testing.assert_array_equal(balance.us, pd.us)
    assert len(balance.Ks) == scenario.knots and np.abs(balance.Ks[0][:, :6]).max() > 1.0
    assert np.abs(pd.Ks[0][:, :6]).max() == 0.0


def test_overrides_apply_as_the_command_line_set_does():
    scenario = glissade.load_scenario(scenario_file("emerging_gait"),
                                      {"horizon": "0.5", "mu": 0.4, "solver.max_iterations": "7",
                                       "costs.goal.base_displacement": "[0.2, 0, 0]"})
    assert (scenario.horizon, scenario.knots, scenario.stepper.contact.mu, scenario.solver.max_iterations) == (0.5, 50, 0.4, 7)
    assert glissade.load_scenario(scenario_file("emerging_gait"), [("dt", "0.02")]).knots == 100


@pytest.mark.parametrize("overrides, key, expected", [
    ({"solver.max_iterations": "-3"}, "solver.max_iterations", "an integer in [1, 100000]"),
    ({"no_such": "1"}, "no_such", "one of the keys name, robot, horizon"),
    ({"costs.goal.weight": "1"}, "costs.goal.weight", "one of the keys base_displacement"),
])
def test_bad_overrides_name_file_and_key(overrides, key, expected):
    with pytest.raises(glissade.InputError) as error:
        glissade.load_scenario(scenario_file("emerging_gait"), overrides)
    assert isinstance(error.value, ValueError)
    assert error.value.file == scenario_file("emerging_gait") and error.value.key == key
    assert error.value.expected.startswith(expected)
    assert str(error.value).startswith(scenario_file("emerging_gait") + ": " + key + ": " + expected)


def test_bad_scenario_file(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("robot: ../models/anymal/anymal.yaml\nhorizon: [1\n")
    with pytest.raises(glissade.InputError) as error:
        glissade.load_scenario(str(path))
    assert error.value.file == str(path)
    path.write_text("robot: no_robot.yaml\nhorizon: 1\n")
    with pytest.raises(glissade.InputError, match="no_robot.yaml"):
        glissade.load_scenario(str(path))


def test_scenario_built_in_code_optimizes(anymal, standing):
    running = glissade.CostStack()
    running.add("control", glissade.ControlTerm(anymal), glissade.Activation.quadratic(1e-3 * np.ones(anymal.nu)))
    running.add("posture", glissade.StateTerm(anymal, standing), glissade.Activation.quadratic(np.ones(anymal.ndx)))
    terminal = glissade.CostStack()
    goal = standing.copy()
    goal[0] += 0.05
    terminal.add("goal", glissade.StateTerm(anymal, goal), glissade.Activation.quadratic(1e3 * np.ones(anymal.ndx)))
    solver = glissade.SolverOptions()
    solver.max_iterations = 5
    scenario = glissade.Scenario.build(anymal, glissade.ScenarioCosts(running, terminal), 0.2, solver=solver, name="shift")
    assert (scenario.name, scenario.knots, scenario.model.name) == ("shift", 20, "anymal")
    np.testing.assert_array_equal(scenario.x0, standing)
    outcome = glissade.optimize_scenario(scenario)
    assert outcome.final_cost < outcome.initial_cost and len(outcome.iterations) <= 5
    assert outcome.metrics.base_displacement[0] > 0.0
    with pytest.raises(ValueError, match="horizon"):
        glissade.Scenario.build(anymal, glissade.ScenarioCosts(running, terminal), 0.0)
    with pytest.raises(ValueError, match="x0"):
        glissade.Scenario.build(anymal, glissade.ScenarioCosts(running, terminal), 0.2, x0=np.zeros(3))


def test_scenario_fields_are_writable():
    scenario = glissade.load_scenario(scenario_file("emerging_gait"))
    scenario.initial_guess = glissade.InitialGuess.ZERO
    assert scenario.initial_guess == glissade.InitialGuess.ZERO
    x0 = scenario.x0.copy()
    x0[0] = 1.0
    scenario.x0 = x0
    assert scenario.x0[0] == 1.0
    stepper = scenario.stepper
    stepper.contact.mu = 0.3
    scenario.stepper = stepper
    assert scenario.stepper.contact.mu == 0.3


def test_contact_coefficients_derive_from_the_robot():
    """c2 and c3 of eq. (2) are the robot's unless the scenario gives them; ANYmal gets the paper's."""
    assert glissade.robot_contact_coefficients(glissade.load_robot(robot_file("anymal"))) == (20.0, 10.0)
    bolt = glissade.load_robot(robot_file("bolt"))
    assert glissade.robot_contact_coefficients(bolt) == (31.0, 0.73)
    scenario = glissade.load_scenario(scenario_file("bolt_side_shift"))
    assert (scenario.stepper.contact.c2, scenario.stepper.contact.c3) == (31.0, 0.73)
    given = glissade.load_scenario(scenario_file("bolt_side_shift"), {"contact.c3": "2"})
    assert given.stepper.contact.c3 == 2.0
