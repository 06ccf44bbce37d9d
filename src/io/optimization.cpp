#include "glissade/io/optimization.hpp"

#include <chrono>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "glissade/dynamics/kinematics.hpp"
#include "glissade/io/plan_io.hpp"
#include "glissade/solver/feedback_policy.hpp"

namespace glissade {

StageProblem scenarioProblem(const Scenario& scenario) {
  return StageProblem(*scenario.model, scenario.stepper, scenario.costs.running, scenario.costs.terminal, scenario.knots);
}

StandingGuess scenarioGuess(const Scenario& scenario, const ShootingProblem& problem) {
  StandingGuess guess =
      standingGuess(*scenario.model, scenario.stepper, scenario.x0, scenario.initialGuess, scenario.knots);
  if (scenario.initialGuess != InitialGuess::Balance) return guess;
  const Eigen::VectorXd rest = supportState(*scenario.model, scenario.stepper, scenario.x0);
  std::vector<Eigen::MatrixXd> Ks;
  if (regulatorGains(problem, rest, guess.us.front(), scenario.solver.regularizationMin, Ks)) {
    guess.Ks = std::move(Ks);
    guess.xs.assign(guess.xs.size(), rest);
  }
  return guess;
}

StandingGuess scenarioGuess(const Scenario& scenario) { return scenarioGuess(scenario, scenarioProblem(scenario)); }

namespace {

// The deepest contact point at x0 and its gap [m] (ground.hpp: negative inside the ground).
std::pair<int, double> deepestContact(const Scenario& scenario) {
  const Model& model = *scenario.model;
  Data data = model.createData();
  forwardKinematics(model, data, scenario.x0.head(model.nq()));
  contactKinematics(model, data);
  std::vector<ContactFrame> frames(model.ncontacts());
  contactFrames(model, data, *scenario.stepper.contact.ground, frames);
  std::pair<int, double> deepest{-1, 0.0};
  for (int c = 0; c < model.ncontacts(); ++c)
    if (deepest.first < 0 || frames[c].gap < deepest.second) deepest = {c, frames[c].gap};
  return deepest;
}

// The likely cause of a failed outcome, in words (outcomeFailure appends it).
std::string likelyCause(const Scenario& scenario, const OptimizationOutcome& out) {
  char text[400];
  const double dt = scenario.stepper.dt;
  const auto [contact, gap] = deepestContact(scenario);
  if (contact >= 0 && gap < -kSupportGap)
    std::snprintf(text, sizeof text,
                  "- the robot starts with contact point %s %.3g m inside the ground: place it on the ground "
                  "(the nominal pose, or the scenario's initial state and ground)",
                  scenario.model->contact(contact).name.c_str(), -gap);
  else if (out.status == SolverStatus::FailedInitialRollout && scenario.initialGuess == InitialGuess::GravityCompensation)
    std::snprintf(text, sizeof text,
                  "in the initial rollout of the standing guess (joint PD kp %.3g N m/rad, kd %.3g N m s/rad) - "
                  "the step is unstable at dt = %g s for this robot: try a smaller dt",
                  out.guessGains.stiffness, out.guessGains.damping, dt);
  else if (out.status == SolverStatus::FailedInitialRollout && scenario.initialGuess == InitialGuess::Balance)
    std::snprintf(text, sizeof text,
                  "in the initial rollout of the balance guess (the scenario's regulator at the initial state) - "
                  "the step is unstable at dt = %g s for this robot: try a smaller dt, or initial_guess: "
                  "gravity_compensation",
                  dt);
  else if (out.status == SolverStatus::FailedInitialRollout)
    std::snprintf(text, sizeof text,
                  "in the initial rollout of the zero-torque guess - the step is unstable at dt = %g s for this "
                  "robot: try a smaller dt, or initial_guess: gravity_compensation",
                  dt);
  else if (out.divergence.found())
    std::snprintf(text, sizeof text, "- the step is unstable at dt = %g s along this motion: try a smaller dt", dt);
  else
    return "";
  return text;
}

std::vector<Eigen::VectorXd> planStates(const Plan& plan) {
  std::vector<Eigen::VectorXd> xs(plan.q.size());
  for (std::size_t n = 0; n < xs.size(); ++n) {
    xs[n].resize(plan.q[n].size() + plan.v[n].size());
    xs[n] << plan.q[n], plan.v[n];
  }
  return xs;
}

}  // namespace

SolverOptions scenarioSolverOptions(const Scenario& scenario, const OptimizeOptions& options) {
  SolverOptions solverOptions = scenario.solver;
  if (options.maxIterations >= 0) solverOptions.maxIterations = std::max(1, options.maxIterations);
  if (options.threads >= 0) solverOptions.threads = options.threads;
  return solverOptions;
}

OptimizationOutcome optimizeScenario(const Scenario& scenario, const OptimizeOptions& options) {
  const Model& model = *scenario.model;
  const StageProblem problem = scenarioProblem(scenario);
  IlqrSolver solver(problem, scenarioSolverOptions(scenario, options));
  if (options.callback) solver.setCallback(options.callback);
  const StandingGuess guess = scenarioGuess(scenario, problem);
  const auto start = std::chrono::steady_clock::now();
  OptimizationOutcome out;
  out.status = solver.solve(scenario.x0, WarmStart{guess.us, guess.xs, guess.Ks});
  out.stopCriterion = solver.stopCriterion();
  out.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.threads = solver.threads();
  out.initialCost = solver.initialCost();
  out.finalCost = solver.cost();
  out.costParts = solver.costParts();
  for (int p = 0; p < problem.costPartCount(); ++p) out.costPartNames.push_back(problem.costPartName(p));
  out.iterations.assign(solver.iterations().begin(), solver.iterations().end());
  double iterationTime = 0.0;
  for (const IterationStatistics& s : out.iterations) iterationTime += s.linearizationMs + s.backwardPassMs + s.lineSearchMs;
  out.meanIterationRate = out.iterations.empty() || iterationTime <= 0.0 ? 0.0 : 1e3 * out.iterations.size() / iterationTime;
  out.controls.assign(solver.us().begin(), solver.us().end());
  // The feedback policy around the result (for `glissade track --feedback policy`); none after a failure.
  const bool policy = !failed(out.status) && solver.computePolicy(solver.options().policyRegularization);
  if (policy) out.policyRegularization = solver.options().policyRegularization;
  out.plan = rolloutPlan(problem.stepper(), scenario.x0, out.controls, {},
                         policy ? solver.Ks() : std::span<const Eigen::MatrixXd>{});
  out.metrics = computeMetrics(model, out.plan);
  out.guessGains = guess.gains;
  if (failed(out.status) || firstNonFiniteStep(out.plan) >= 0) {
    const std::vector<Eigen::VectorXd> xs = out.status == SolverStatus::FailedInitialRollout
                                                ? std::vector<Eigen::VectorXd>(solver.xs().begin(), solver.xs().end())
                                                : planStates(out.plan);
    out.divergence = diagnoseRollout(model, xs, scenario.stepper.dt);
    out.likelyCause = likelyCause(scenario, out);
  }
  return out;
}

namespace {

// What every summary.json starts with: the scenario, the robot, the solver's status.
nlohmann::json summaryHead(const Scenario& scenario, const OptimizationOutcome& o) {
  nlohmann::json j;
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.file;
  j["robot"] = scenario.model->name();
  j["status"] = toString(o.status);
  j["converged"] = converged(o.status);
  return j;
}

}  // namespace

std::string summaryToJson(const Scenario& scenario, const OptimizationOutcome& o) {
  using json = nlohmann::json;
  const Model& model = *scenario.model;
  json j = summaryHead(scenario, o);
  j["stop_criterion"] = {{"value", o.stopCriterion.value}, {"threshold", o.stopCriterion.threshold}};
  j["iterations"] = o.iterations.size();
  j["initial_cost"] = o.initialCost;
  j["final_cost"] = o.finalCost;
  json parts;
  for (std::size_t p = 0; p < o.costPartNames.size(); ++p) parts[o.costPartNames[p]] = o.costParts[p];
  j["final_cost_parts"] = parts;
  j["wall_time"] = o.wallTime;
  j["mean_iteration_rate"] = o.meanIterationRate;
  j["threads"] = o.threads;
  j["policy_regularization"] = o.policyRegularization ? json(*o.policyRegularization) : json();
  j["horizon"] = scenario.horizon;
  j["dt"] = scenario.stepper.dt;
  j["mu"] = scenario.stepper.contact.mu;
  json history = json::array();
  for (const IterationStatistics& s : o.iterations)
    history.push_back({{"iteration", s.iteration},
                       {"cost", s.cost},
                       {"normalized_cost", o.initialCost > 0.0 ? s.cost / o.initialCost : 0.0},
                       {"step", s.stepSize},
                       {"regularization", s.regularization},
                       {"expected_decrease", s.expectedDecrease},
                       {"actual_decrease", s.actualDecrease},
                       {"control_step", s.controlStep},
                       {"control_magnitude", s.controlMagnitude},
                       {"line_search_trials", s.lineSearchTrials},
                       {"rollout_failures", s.rolloutFailures},
                       {"factorization_failures", s.factorizationFailures},
                       {"linearization_failures", s.linearizationFailures},
                       {"linearization_ms", s.linearizationMs},
                       {"backward_pass_ms", s.backwardPassMs},
                       {"line_search_ms", s.lineSearchMs}});
  j["history"] = history;
  const PlanMetrics& m = o.metrics;
  json metrics;
  metrics["base_displacement"] = {m.baseDisplacement.x(), m.baseDisplacement.y(), m.baseDisplacement.z()};
  metrics["base_yaw_deg"] = m.baseYaw;
  json contacts = json::array();
  for (int i = 0; i < model.ncontacts(); ++i)
    contacts.push_back({{"name", model.contact(i).name},
                        {"lift_offs", m.liftOffCount[i]},
                        {"max_clearance", m.maxClearance[i]},
                        {"slip_distance", m.slipDistance[i]}});
  metrics["contacts"] = contacts;
  json liftOffs = json::array();
  for (const LiftOff& l : m.liftOffs)
    liftOffs.push_back({{"contact", model.contact(l.contact).name}, {"start", l.start}, {"end", l.end}, {"clearance", l.clearance}});
  metrics["lift_off_events"] = liftOffs;
  metrics["slip_distance"] = m.totalSlipDistance;
  metrics["loaded_slip_distance"] = m.loadedSlipDistance;
  metrics["loaded_foot_steps"] = m.loadedFootSteps;
  metrics["sliding_foot_steps"] = m.slidingFootSteps;
  metrics["longest_flight_steps"] = m.longestFlight;
  metrics["max_cone_violation"] = m.maxConeViolation;
  metrics["max_penetration"] = m.maxPenetration;
  metrics["com_cop_deviation"] = m.comCopDeviation;
  j["metrics"] = metrics;
  return j.dump(2);
}

std::string outcomeFailure(const OptimizationOutcome& outcome) {
  std::string text;
  if (failed(outcome.status))
    text = std::string("solver: ") + toString(outcome.status);
  else if (const int n = firstNonFiniteStep(outcome.plan); n >= 0)
    text = "the plan holds non-finite numbers from step " + std::to_string(n) + " on (it diverged)";
  else
    return "";
  if (outcome.divergence.found()) text += ": " + toString(outcome.divergence);
  if (!outcome.likelyCause.empty()) text += " " + outcome.likelyCause;
  return text;
}

std::string failureSummaryToJson(const Scenario& scenario, const OptimizationOutcome& o) {
  nlohmann::json j = summaryHead(scenario, o);
  j["converged"] = false;  // also when only the plan is non-finite
  j["failure"] = outcomeFailure(o);
  const RolloutDiagnosis& d = o.divergence;
  if (d.found())
    j["divergence"] = {{"knot", d.knot}, {"time", d.time},   {"quantity", d.quantity},  {"value", d.value},
                       {"bound", d.bound}, {"unit", d.unit}, {"non_finite", d.nonFinite}};
  return j.dump(2);
}

ResultFiles optimizationResultFiles(const std::string& directory, const Scenario& scenario,
                                    const OptimizationOutcome& outcome) {
  const std::string robot = std::filesystem::absolute(scenario.robotFile).lexically_normal().string();
  ResultFiles files(directory);
  files.set("plan.json", planToJson(*scenario.model, outcome.plan, {scenario.name, robot}));
  files.set("summary.json", summaryToJson(scenario, outcome));
  return files;
}

}  // namespace glissade
