// The iLQR solver (include/glissade/solver/ilqr.hpp). solve() and iterate() release the GIL;
// the per-iteration callback takes it back.
#include "bindings.hpp"

#include "glissade/solver/ilqr.hpp"

namespace glissade::python {

namespace {

/// A warm start from optional (N, nu) controls, (N + 1, nx) states and (N, nu, ndx) gains.
struct Guess {
  std::vector<Eigen::VectorXd> us, xs;
  std::vector<Eigen::MatrixXd> Ks;
  WarmStart start() const { return WarmStart{us, xs, Ks}; }
};

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Guess guessOf(const std::optional<RowMatrix>& us, const std::optional<RowMatrix>& xs,
              const std::optional<std::vector<Eigen::MatrixXd>>& Ks) {
  Guess g;
  if (us) g.us = rowsOf(*us);
  if (xs) g.xs = rowsOf(*xs);
  if (Ks) g.Ks = *Ks;
  return g;
}


}  // namespace

std::vector<std::string> costPartNames(const ShootingProblem& problem) {
  std::vector<std::string> names;
  for (int i = 0; i < problem.costPartCount(); ++i) names.push_back(problem.costPartName(i));
  return names;
}

py::dict iterationDict(const IterationStatistics& s, const std::vector<std::string>& partNames) {
  py::dict d;
  d["iteration"] = s.iteration;
  d["cost"] = s.cost;
  py::dict parts;
  for (std::size_t i = 0; i < partNames.size() && i < static_cast<std::size_t>(s.costParts.size()); ++i)
    parts[py::str(partNames[i])] = s.costParts[static_cast<Eigen::Index>(i)];
  d["cost_parts"] = parts;
  d["step"] = s.stepSize;
  d["regularization"] = s.regularization;
  d["expected_full_step_decrease"] = s.expectedFullStepDecrease;
  d["expected_decrease"] = s.expectedDecrease;
  d["actual_decrease"] = s.actualDecrease;
  d["control_step"] = s.controlStep;
  d["control_magnitude"] = s.controlMagnitude;
  d["line_search_trials"] = s.lineSearchTrials;
  d["rollout_failures"] = s.rolloutFailures;
  d["factorization_failures"] = s.factorizationFailures;
  d["linearization_failures"] = s.linearizationFailures;
  d["rollout_ms"] = s.rolloutMs;
  d["linearization_ms"] = s.linearizationMs;
  d["backward_pass_ms"] = s.backwardPassMs;
  d["line_search_ms"] = s.lineSearchMs;
  return d;
}

void bindSolver(py::module_& m) {
  py::enum_<SolverStatus>(m, "SolverStatus")
      .value("CONVERGED_EXPECTED_DECREASE", SolverStatus::ConvergedExpectedDecrease)
      .value("CONVERGED_COST_DECREASE", SolverStatus::ConvergedCostDecrease)
      .value("CONVERGED_COST_STATIONARY", SolverStatus::ConvergedCostStationary)
      .value("CONVERGED_CONTROL_STEP", SolverStatus::ConvergedControlStep)
      .value("ITERATION_LIMIT", SolverStatus::IterationLimit)
      .value("FAILED_INITIAL_ROLLOUT", SolverStatus::FailedInitialRollout)
      .value("FAILED_LINEARIZATION", SolverStatus::FailedLinearization)
      .value("STALLED", SolverStatus::Stalled)
      .value("FAILED_REGULARIZATION", SolverStatus::FailedRegularization)
      .def_property_readonly("converged", [](SolverStatus s) { return converged(s); })
      .def_property_readonly("failed", [](SolverStatus s) { return failed(s); })
      .def_property_readonly("description", [](SolverStatus s) { return std::string(toString(s)); });

  py::class_<SolverOptions>(m, "SolverOptions", "iLQR options (include/glissade/solver/ilqr.hpp).")
      .def(py::init<>())
      .def_readwrite("max_iterations", &SolverOptions::maxIterations)
      .def_readwrite("threads", &SolverOptions::threads, "0: the hardware's")
      .def_readwrite("cost_tolerance", &SolverOptions::costTolerance)
      .def_readwrite("expected_decrease_tolerance", &SolverOptions::expectedDecreaseTolerance)
      .def_readwrite("regularization_initial", &SolverOptions::regularizationInitial)
      .def_readwrite("regularization_min", &SolverOptions::regularizationMin)
      .def_readwrite("regularization_max", &SolverOptions::regularizationMax)
      .def_readwrite("line_search_trials", &SolverOptions::lineSearchMaxTrials)
      .def_readwrite("stationary_window", &SolverOptions::stationaryWindow, "iterations of the cost-stationarity rule")
      .def_readwrite("stationary_tolerance", &SolverOptions::stationaryTolerance,
                     "relative cost change over the window that ends a solve as converged")
      .def_readwrite("control_step_tolerance", &SolverOptions::controlStepTolerance,
                     "relative control step below which no descent at maximum regularization is convergence")
      .def_readwrite("policy_regularization", &SolverOptions::policyRegularization,
                     "mu of the feedback policy at the solution (compute_policy) [units of l_uu]");

  py::class_<IlqrSolver>(m, "IlqrSolver", "iLQR by single shooting on a problem (which it keeps alive).")
      .def(py::init<const ShootingProblem&, const SolverOptions&>(), py::arg("problem"), py::arg("options") = SolverOptions{},
           py::keep_alive<1, 2>())
      .def("solve", [](IlqrSolver& s, const Eigen::VectorXd& x0, std::optional<RowMatrix> us, std::optional<RowMatrix> xs,
                       std::optional<std::vector<Eigen::MatrixXd>> Ks) {
        const Guess g = guessOf(us, xs, Ks);
        py::gil_scoped_release release;
        return s.solve(x0, g.start());
      }, py::arg("x0"), py::arg("us") = py::none(), py::arg("xs") = py::none(), py::arg("Ks") = py::none(),
         "Iterates from x0 and the guess: us (N, nu) controls before saturation, with xs (N + 1, nx) and Ks [N x (nu, "
         "ndx)] a closed-loop first rollout. Releases the GIL.")
      .def("iterate", [](IlqrSolver& s, const Eigen::VectorXd& x0, std::optional<RowMatrix> us, std::optional<RowMatrix> xs,
                         std::optional<std::vector<Eigen::MatrixXd>> Ks) {
        const Guess g = guessOf(us, xs, Ks);
        py::gil_scoped_release release;
        return s.iterate(x0, g.start());
      }, py::arg("x0"), py::arg("us") = py::none(), py::arg("xs") = py::none(), py::arg("Ks") = py::none(),
         "One iteration (MPC): rollout of the guess, linearization, backward pass, line search. Releases the GIL.")
      .def("set_callback", [](IlqrSolver& s, py::object callback) {
        if (callback.is_none()) {
          s.setCallback({});
          return;
        }
        s.setCallback([callback, names = costPartNames(s.problem())](const IterationStatistics& it) {
          py::gil_scoped_acquire gil;
          callback(iterationDict(it, names));
        });
      }, py::arg("callback"), "callback(statistics: dict) after every iteration, on the calling thread; None removes it")
      .def("compute_policy", [](IlqrSolver& s, double regularization) {
        py::gil_scoped_release release;
        return s.computePolicy(regularization);
      }, py::arg("regularization"),
         "Relinearizes at the result and runs the backward pass with mu = regularization, so that Ks is the feedback "
         "policy around it; False (zero gains) when that fails. Releases the GIL.")
      .def_property_readonly("status", &IlqrSolver::status)
      .def_property_readonly("stop_criterion", [](const IlqrSolver& s) {
        py::dict d;
        d["value"] = s.stopCriterion().value;
        d["threshold"] = s.stopCriterion().threshold;
        return d;
      }, "{'value', 'threshold'}: what the rule that ended the last solve measured (relative), and its tolerance")
      .def_property_readonly("xs", [](const IlqrSolver& s) {
        return stackRows(s.xs(), s.problem().nx());
      }, "(N + 1, nx) states of the last trajectory")
      .def_property_readonly("us", [](const IlqrSolver& s) {
        return stackRows(s.us(), s.problem().nu());
      }, "(N, nu) controls before saturation")
      .def_property_readonly("Ks", [](const IlqrSolver& s) { return std::vector<Eigen::MatrixXd>(s.Ks().begin(), s.Ks().end()); },
                             "N feedback gains (nu, ndx) of the last backward pass")
      .def_property_readonly("cost", &IlqrSolver::cost)
      .def_property_readonly("initial_cost", &IlqrSolver::initialCost)
      .def_property_readonly("cost_parts", [](const IlqrSolver& s) {
        py::dict parts;
        for (int i = 0; i < s.problem().costPartCount(); ++i) parts[py::str(s.problem().costPartName(i))] = s.costParts()[i];
        return parts;
      }, "{term name: value}")
      .def_property_readonly("iterations", [](const IlqrSolver& s) {
        py::list out;
        const std::vector<std::string> names = costPartNames(s.problem());
        for (const IterationStatistics& it : s.iterations()) out.append(iterationDict(it, names));
        return out;
      }, "statistics of every iteration (dicts)")
      .def_property_readonly("threads", &IlqrSolver::threads);
}

}  // namespace glissade::python
