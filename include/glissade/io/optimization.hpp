#pragma once
// The main job: optimize a scenario from its standing initial guess, roll the result out into a
// plan, measure it; DIR/plan.json and DIR/summary.json are its files.
//
// summary.json: scenario, robot, status, converged, iterations, initial and final cost (and its
// parts), wall time [s], mean iteration rate [Hz], per-iteration statistics (cost normalized by
// the initial cost, step, regularization, expected and actual decrease, phase times), and the task
// metrics of problem/plan.hpp (base displacement and yaw, lift-offs per contact, clearance, slip
// distance, cone violation, penetration, flight, COM-COP deviation).
#include <optional>
#include <string>
#include <vector>

#include "glissade/io/result_files.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/problem/initial_guess.hpp"
#include "glissade/problem/stage_problem.hpp"
#include "glissade/problem/plan.hpp"
#include "glissade/problem/rollout_diagnosis.hpp"
#include "glissade/solver/ilqr.hpp"

namespace glissade {

struct OptimizeOptions {
  int maxIterations = -1;     ///< < 0: the scenario's solver.max_iterations
  int threads = -1;           ///< < 0: the scenario's solver.threads
  IterationCallback callback; ///< progress (one call per iteration)
};

struct OptimizationOutcome {
  SolverStatus status = SolverStatus::IterationLimit;
  StopCriterion stopCriterion;  ///< what the rule that ended the solve measured
  double initialCost = 0.0;
  double finalCost = 0.0;
  Eigen::VectorXd costParts;
  std::vector<std::string> costPartNames;
  std::vector<IterationStatistics> iterations;
  double wallTime = 0.0;           ///< [s]
  double meanIterationRate = 0.0;  ///< [Hz]
  int threads = 1;
  std::vector<Eigen::VectorXd> controls;  ///< optimizer controls (before saturation)
  Plan plan;
  PlanMetrics metrics;
  StandingGains guessGains;      ///< the joint PD of the guess' closed-loop rollout
  /// mu of the plan's feedback gains (IlqrSolver::computePolicy); none when the plan has none.
  std::optional<double> policyRegularization;
  /// Failed outcomes: where the failing rollout (the solver's for FailedInitialRollout, else the
  /// plan) left the robot's physical states (problem/rollout_diagnosis.hpp), and the likely cause
  /// in words; empty otherwise.
  RolloutDiagnosis divergence;
  std::string likelyCause;
};

/// The scenario's optimal control problem: its model, stepper options, cost stacks and N knots.
StageProblem scenarioProblem(const Scenario& scenario);
/// The scenario's initial guess (initial_guess) from its initial state x0. For `balance` the
/// gravity-compensating guess whose closed-loop first rollout uses the scenario problem's own
/// regulator instead of the joint PD, which holds robots the joint PD cannot (a point-footed
/// biped): solver/feedback_policy.hpp regulatorGains, the LQR of the scenario's costs and dynamics
/// linearized at the robot resting on its supports (supportState, problem/initial_guess.hpp),
/// which is also the rollout's reference. Where that linearization fails it keeps the joint PD.
/// `problem` is the scenario's (scenarioProblem, possibly with the MPC's contact options); the
/// one-argument form builds it.
StandingGuess scenarioGuess(const Scenario& scenario, const ShootingProblem& problem);
StandingGuess scenarioGuess(const Scenario& scenario);
/// The scenario's solver options with the overrides of `options` (maxIterations, threads).
SolverOptions scenarioSolverOptions(const Scenario& scenario, const OptimizeOptions& options);

OptimizationOutcome optimizeScenario(const Scenario& scenario, const OptimizeOptions& options = {});

std::string summaryToJson(const Scenario& scenario, const OptimizationOutcome& outcome);

/// Why an outcome is no plan to write or use: the solver failed (its status in words) or the plan
/// holds a non-finite number (the step), then where the rollout diverged and the likely cause;
/// empty when it is usable. Commands write no plan and exit 1 for such an outcome
/// (`glissade optimize` writes failureSummaryToJson as DIR/summary.json).
std::string outcomeFailure(const OptimizationOutcome& outcome);

/// summary.json of a failed outcome: scenario, robot, status, converged (false), "failure" (the
/// text of outcomeFailure) and "divergence" {knot, time, quantity, value, bound, unit, non_finite}
/// when one was found; no cost or plan figures (they would not be finite).
std::string failureSummaryToJson(const Scenario& scenario, const OptimizationOutcome& outcome);

/// DIR/plan.json and DIR/summary.json of an outcome, to commit (io/result_files.hpp) with any
/// further file of the run (the report).
ResultFiles optimizationResultFiles(const std::string& directory, const Scenario& scenario,
                                    const OptimizationOutcome& outcome);

}  // namespace glissade
