"""The iLQR solver on a scenario's problem: the per-iteration callback, warm starts, one
iteration at a time (MPC), determinism across thread counts."""
import numpy as np
import pytest

import glissade
from conftest import scenario_file


def emerging_gait():
    return glissade.load_scenario(scenario_file("emerging_gait"), {"solver.max_iterations": 4})


def test_solver_on_the_scenario_problem_is_the_optimize_pipeline():
    scenario = emerging_gait()
    problem = glissade.scenario_problem(scenario)
    assert problem.horizon == scenario.knots and isinstance(problem, glissade.StageProblem)
    guess = glissade.scenario_guess(scenario)
    assert isinstance(guess, glissade.StandingGuess)
    assert guess.us.shape == (scenario.knots, problem.nu) and guess.xs.shape == (scenario.knots + 1, problem.nx)
    assert len(guess.Ks) == scenario.knots and guess.Ks[0].shape == (problem.nu, problem.ndx)
    options = scenario.solver
    options.threads = 2
    solver = glissade.IlqrSolver(problem, options)
    seen = []
    solver.set_callback(seen.append)
    status = solver.solve(scenario.x0, guess.us, guess.xs, guess.Ks)
    assert isinstance(status, glissade.SolverStatus) and not status.failed
    assert [s["iteration"] for s in seen] == list(range(len(solver.iterations)))
    assert len(seen) == 4 or status.converged
    expected_keys = {"iteration", "cost", "cost_parts", "step", "regularization", "expected_full_step_decrease",
                     "expected_decrease", "actual_decrease", "control_step", "control_magnitude", "factorization_failures", "linearization_failures", "rollout_ms",
                     "line_search_trials", "rollout_failures", "linearization_ms", "backward_pass_ms", "line_search_ms"}
    assert set(seen[0]) == expected_keys and set(seen[0]["cost_parts"]) == set(problem.cost_part_names)
    costs = [s["cost"] for s in seen]
    assert all(b <= a for a, b in zip([solver.initial_cost] + costs, costs))  # the line search only accepts descent
    assert solver.cost == costs[-1] and solver.cost < solver.initial_cost
    assert np.isclose(sum(solver.cost_parts.values()), solver.cost, rtol=1e-12)
    assert solver.threads == 2
    assert solver.xs.shape == (problem.horizon + 1, problem.nx) and solver.us.shape == (problem.horizon, problem.nu)
    assert len(solver.Ks) == problem.horizon
    criterion = solver.stop_criterion
    assert set(criterion) == {"value", "threshold"}
    if status.converged:  # the rule that fired measured at most its tolerance
        assert 0 <= criterion["value"] <= criterion["threshold"]

    outcome = glissade.optimize_scenario(scenario, threads=1)  # other thread count, same result
    np.testing.assert_array_equal(outcome.controls, solver.us)
    assert outcome.final_cost == solver.cost and outcome.status == status
    # The feedback policy around the result, as glissade optimize writes it into plan.json: the
    # gains on the applied torque, K scaled by the slope of the input saturation (eq. 7).
    assert solver.compute_policy(scenario.solver.policy_regularization) and scenario.solver.policy_regularization == 0.02
    limit = scenario.model.effort_limit
    for n in (0, 17, problem.horizon - 1):
        slope = 2.0 * (1.0 - (outcome.plan.u[n] / limit) ** 2)
        np.testing.assert_allclose(outcome.plan.feedback[n], slope[:, None] * solver.Ks[n], rtol=1e-9, atol=1e-12)
    with pytest.raises(ValueError, match="regularization"):
        solver.compute_policy(-1.0)


def test_iterate_and_open_loop_warm_start():
    scenario = emerging_gait()
    problem = glissade.scenario_problem(scenario)
    guess = glissade.scenario_guess(scenario)
    solver = glissade.IlqrSolver(problem)
    solver.iterate(scenario.x0, guess.us, guess.xs, guess.Ks)
    assert len(solver.iterations) == 1 and solver.cost < solver.initial_cost
    first = solver.us
    solver.set_callback(None)
    solver.iterate(scenario.x0, first)  # open loop from the previous controls
    assert len(solver.iterations) == 1 and solver.cost <= solver.initial_cost
    fresh = glissade.IlqrSolver(problem)
    fresh.iterate(scenario.x0, first)
    assert fresh.cost == solver.cost  # one iteration is a function of its inputs
    np.testing.assert_array_equal(fresh.us, solver.us)


def test_solver_options():
    options = glissade.SolverOptions()
    assert options.max_iterations > 0 and options.cost_tolerance > 0 and options.expected_decrease_tolerance > 0
    assert 0 < options.regularization_min <= options.regularization_initial <= options.regularization_max
    assert options.line_search_trials > 0 and options.threads >= 0
    assert options.stationary_window > 0 and options.stationary_tolerance > 0 and options.control_step_tolerance > 0
    options.max_iterations = 3
    assert options.max_iterations == 3
    statuses = [glissade.SolverStatus.CONVERGED_EXPECTED_DECREASE, glissade.SolverStatus.CONVERGED_COST_DECREASE,
                glissade.SolverStatus.CONVERGED_COST_STATIONARY, glissade.SolverStatus.CONVERGED_CONTROL_STEP,
                glissade.SolverStatus.ITERATION_LIMIT, glissade.SolverStatus.FAILED_INITIAL_ROLLOUT,
                glissade.SolverStatus.FAILED_LINEARIZATION, glissade.SolverStatus.STALLED,
                glissade.SolverStatus.FAILED_REGULARIZATION]
    assert [s.converged for s in statuses] == [True, True, True, True, False, False, False, False, False]
    assert [s.failed for s in statuses] == [False, False, False, False, False, True, True, False, True]
    assert all(s.description for s in statuses)
