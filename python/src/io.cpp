// Scenarios, initial guesses, plans and their metrics, the optimize pipeline
// (include/glissade/io, problem/plan.hpp, problem/initial_guess.hpp).
#include "bindings.hpp"

#include <cmath>

#include "glissade/io/atomic_file.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/optimization.hpp"
#include "glissade/io/plan_io.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/io/sweep.hpp"

namespace glissade::python {

namespace {

std::vector<ScenarioOverride> overridesOf(const py::object& overrides) {
  std::vector<ScenarioOverride> out;
  if (overrides.is_none()) return out;
  if (py::isinstance<py::dict>(overrides)) {
    for (const auto& [key, value] : py::cast<py::dict>(overrides))
      out.emplace_back(py::cast<std::string>(py::str(key)), py::cast<std::string>(py::str(value)));
    return out;
  }
  for (const py::handle item : overrides) {
    const auto pair = py::cast<std::pair<std::string, std::string>>(item);
    out.push_back(pair);
  }
  return out;
}

py::list modesOf(const Plan& p) {
  py::list steps;
  for (const std::vector<ContactMode>& step : p.modes) {
    py::list modes;
    for (const ContactMode mode : step) modes.append(toString(mode));
    steps.append(modes);
  }
  return steps;
}

py::dict partsOf(const OptimizationOutcome& o) {
  py::dict parts;
  for (std::size_t i = 0; i < o.costPartNames.size(); ++i) parts[py::str(o.costPartNames[i])] = o.costParts[static_cast<Eigen::Index>(i)];
  return parts;
}

}  // namespace

void bindIo(py::module_& m) {
  py::enum_<InitialGuess>(m, "InitialGuess")
      .value("ZERO", InitialGuess::Zero)
      .value("GRAVITY_COMPENSATION", InitialGuess::GravityCompensation)
      .value("BALANCE", InitialGuess::Balance);

  py::class_<Scenario>(m, "Scenario", "Everything one optimization needs (include/glissade/io/scenario.hpp).")
      .def_static("build", [](std::shared_ptr<Model> model, const ScenarioCosts& costs, double horizon,
                              std::optional<Eigen::VectorXd> x0, const StepperOptions& stepper, const SolverOptions& solver,
                              InitialGuess guess, const std::string& name) {
        if (!(horizon > 0.0) || !(stepper.dt > 0.0)) throw py::value_error("horizon and dt: > 0 s");
        Scenario s;
        s.name = name;
        s.file = name;
        s.model = model;
        s.horizon = horizon;
        s.knots = static_cast<int>(std::lround(horizon / stepper.dt));
        if (s.knots < 1) throw py::value_error("horizon: at least one time step dt");
        s.stepper = stepper;
        if (x0) {
          if (x0->size() != model->nq() + model->nv()) throw py::value_error("x0: (nx,) expected");
          s.x0 = *x0;
        } else {
          s.x0 = Eigen::VectorXd::Zero(model->nq() + model->nv());
          s.x0.head(model->nq()) = model->qNominal();
        }
        s.initialGuess = guess;
        s.costs = costs;
        s.solver = solver;
        return s;
      }, py::arg("model"), py::arg("costs"), py::arg("horizon"), py::arg("x0") = py::none(),
         py::arg("stepper") = StepperOptions{}, py::arg("solver") = SolverOptions{},
         py::arg("initial_guess") = InitialGuess::GravityCompensation, py::arg("name") = "scenario",
         "A scenario built in code: the model, the cost stacks, the horizon [s]; x0 defaults to the nominal pose at rest.")
      .def_readonly("file", &Scenario::file)
      .def_readonly("name", &Scenario::name)
      .def_readonly("robot_file", &Scenario::robotFile)
      .def_property_readonly("model", [](const Scenario& s) { return std::const_pointer_cast<Model>(s.model); })
      .def_readonly("horizon", &Scenario::horizon, "[s]")
      .def_readonly("knots", &Scenario::knots, "N")
      .def_readwrite("stepper", &Scenario::stepper)
      .def_readwrite("x0", &Scenario::x0, "(nx,) initial state")
      .def_readwrite("initial_guess", &Scenario::initialGuess)
      .def_readwrite("costs", &Scenario::costs)
      .def_readwrite("solver", &Scenario::solver);

  m.def("parse_sweep_axis", [](const std::string& text) {
    const SweepAxis axis = parseSweepAxis(text);
    return std::make_pair(axis.key, axis.values);
  }, py::arg("text"),
     "'key=v1,v2,...' (glissade sweep --set) as (key, [YAML values]); commas inside brackets are kept. Raises InputError.");

  m.def("load_scenario", [](const std::string& path, const py::object& overrides) {
    return loadScenario(path, overridesOf(overrides));
  }, py::arg("path"), py::arg("overrides") = py::none(),
     "Loads a scenario YAML file; overrides {'dotted.key': 'YAML value'} are applied first (as --set). Raises InputError.");

  py::class_<StandingGuess>(m, "StandingGuess", "The standing initial guess (problem/initial_guess.hpp).")
      .def_property_readonly("us", [](const StandingGuess& g) { return stackRows(g.us); })
      .def_property_readonly("xs", [](const StandingGuess& g) { return stackRows(g.xs); })
      .def_readonly("Ks", &StandingGuess::Ks);
  m.def("scenario_guess", py::overload_cast<const Scenario&>(&scenarioGuess), py::arg("scenario"), "the scenario's initial guess");
  m.def("scenario_problem", &scenarioProblem, py::arg("scenario"), py::keep_alive<0, 1>(),
        "the scenario's StageProblem (keeps the scenario alive)");

  py::class_<Plan>(m, "Plan", py::dynamic_attr(),
                   "A motion plan (problem/plan.hpp) as numpy arrays: N steps, N + 1 states, nc contact points; "
                   "forces [N] and velocities [m/s] in the world frame.")
      .def_readonly("dt", &Plan::dt, "[s]")
      .def_property_readonly("knots", &Plan::knots, "N")
      .def_property_readonly("q", [](const Plan& p) { return stackRows(p.q); }, "(N + 1, nq)")
      .def_property_readonly("v", [](const Plan& p) { return stackRows(p.v); }, "(N + 1, nv)")
      .def_property_readonly("u", [](const Plan& p) { return stackRows(p.u); },
                             "(N, nu) applied torques after saturation [N m]")
      .def_property_readonly("control", [](const Plan& p) { return stackRows(p.control); },
                             "(N, nu) optimizer controls before saturation")
      .def_property_readonly("contact_positions", [](const Plan& p) {
        return stackPoints(p.contactPositions);
      }, "(N + 1, nc, 3) sphere centres [m]")
      .def_property_readonly("contact_forces", [](const Plan& p) {
        return stackPoints(p.contactForces);
      }, "(N, nc, 3) [N]")
      .def_property_readonly("contact_velocities", [](const Plan& p) {
        return stackPoints(p.contactVelocities);
      }, "(N, nc, 3) after the step [m/s]")
      .def_property_readonly("contact_normals", [](const Plan& p) {
        return stackPoints(p.contactNormals);
      }, "(N, nc, 3) ground normals")
      .def_property_readonly("gaps", [](const Plan& p) { return stackRows(p.gaps); },
                             "(N, nc) [m] at the half steps")
      .def_property_readonly("friction", [](const Plan& p) { return stackRows(p.friction); },
                             "(N, nc) each contact's Coulomb coefficient over the step (a friction patch's, else mu)")
      .def_property_readonly("feedback", [](const Plan& p) {
        const py::ssize_t rows = p.feedback.empty() ? 0 : p.feedback.front().rows();
        const py::ssize_t cols = p.feedback.empty() ? 0 : p.feedback.front().cols();
        py::array_t<double> out({static_cast<py::ssize_t>(p.feedback.size()), rows, cols});
        auto a = out.mutable_unchecked<3>();
        for (std::size_t n = 0; n < p.feedback.size(); ++n)
          for (py::ssize_t i = 0; i < rows; ++i)
            for (py::ssize_t k = 0; k < cols; ++k) a(n, i, k) = p.feedback[n](i, k);
        return out;
      }, "(N, nu, 2 nv) the optimizer's feedback gains on the applied torque; (0, 0, 0) when the plan has none")
      .def_property_readonly("modes", &modesOf, "N lists of 'open' | 'stick' | 'slip'")
      .def_property_readonly("status", [](const Plan& p) { return p.status; })
      .def_property_readonly("contact", [](const Plan& p) { return p.contact; }, "the contact model of the plan")
      .def("__repr__", [](const Plan& p) { return "Plan(" + std::to_string(p.knots()) + " steps of " + std::to_string(p.dt) + " s)"; });

  m.def("rollout_plan", [](const Stepper& stepper, const Eigen::VectorXd& x0, const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>& controls) {
    if (x0.size() != stepper.nx() || controls.cols() != stepper.nu()) throw py::value_error("x0: (nx,), controls: (N, nu) expected");
    const std::vector<Eigen::VectorXd> us = rowsOf(controls);
    py::gil_scoped_release release;
    return rolloutPlan(stepper, x0, us);
  }, py::arg("stepper"), py::arg("x0"), py::arg("controls"), "The plan of controls (N, nu) simulated from x0.");

  py::class_<PlanMetrics>(m, "PlanMetrics", "Task metrics of a plan (problem/plan.hpp).")
      .def_readonly("base_displacement", &PlanMetrics::baseDisplacement, "(3,) [m], world")
      .def_readonly("base_yaw", &PlanMetrics::baseYaw, "[deg]")
      .def_readonly("lift_off_count", &PlanMetrics::liftOffCount, "per contact point")
      .def_readonly("max_clearance", &PlanMetrics::maxClearance, "per contact point [m]")
      .def_readonly("slip_distance", &PlanMetrics::slipDistance, "per contact point [m]")
      .def_readonly("total_slip_distance", &PlanMetrics::totalSlipDistance, "[m]")
      .def_readonly("loaded_slip_distance", &PlanMetrics::loadedSlipDistance, "[m]")
      .def_readonly("longest_flight", &PlanMetrics::longestFlight, "[steps]")
      .def_readonly("max_cone_violation", &PlanMetrics::maxConeViolation, "[N]")
      .def_readonly("max_penetration", &PlanMetrics::maxPenetration, "[m]")
      .def_readonly("com_cop_deviation", &PlanMetrics::comCopDeviation, "[m s]");
  m.def("compute_metrics", [](const Model& model, const Plan& plan) { return computeMetrics(model, plan); },
        py::arg("model"), py::arg("plan"), "The task metrics of a plan of `model` (displacement, lift-offs, slip, ...).");

  py::class_<OptimizationOutcome>(m, "OptimizationOutcome", py::dynamic_attr(), "The result of optimize_scenario (io/optimization.hpp).")
      .def_readonly("status", &OptimizationOutcome::status)
      .def_readonly("initial_cost", &OptimizationOutcome::initialCost)
      .def_readonly("final_cost", &OptimizationOutcome::finalCost)
      .def_property_readonly("cost_parts", &partsOf, "{term name: value} of the final trajectory")
      .def_property_readonly("iterations", [](const OptimizationOutcome& o) {
        py::list out;
        for (const IterationStatistics& s : o.iterations) out.append(iterationDict(s, o.costPartNames));
        return out;
      }, "statistics of every iteration (dicts, as IlqrSolver.iterations)")
      .def_readonly("wall_time", &OptimizationOutcome::wallTime, "[s]")
      .def_readonly("mean_iteration_rate", &OptimizationOutcome::meanIterationRate, "[Hz]")
      .def_readonly("threads", &OptimizationOutcome::threads)
      .def_property_readonly("controls", [](const OptimizationOutcome& o) {
        return stackRows(o.controls);
      }, "(N, nu) before saturation")
      .def_readonly("plan", &OptimizationOutcome::plan)
      .def_readonly("metrics", &OptimizationOutcome::metrics);

  m.def("optimize_scenario", [](const Scenario& s, int maxIterations, int threads, py::object callback) {
    if (maxIterations > kMaxIterations) throw InputError("", "max_iterations", "at most " + std::to_string(kMaxIterations));
    if (threads > kMaxThreads) throw InputError("", "threads", "at most " + std::to_string(kMaxThreads));
    OptimizeOptions options;
    options.maxIterations = maxIterations;
    options.threads = threads;
    if (!callback.is_none())
      options.callback = [callback, names = costPartNames(scenarioProblem(s))](const IterationStatistics& it) {
        py::gil_scoped_acquire gil;
        callback(iterationDict(it, names));
      };
    py::gil_scoped_release release;
    return optimizeScenario(s, options);
  }, py::arg("scenario"), py::arg("max_iterations") = -1, py::arg("threads") = -1, py::arg("callback") = py::none(),
     "Optimizes a scenario from its initial guess (what `glissade optimize` does); callback(statistics: dict, as "
     "IlqrSolver.set_callback) after every iteration. Releases the GIL.");
  m.def("outcome_failure", &outcomeFailure, py::arg("outcome"),
        "Why an outcome is no plan to use: the solver failed, or the plan holds non-finite numbers; '' when usable.");
  m.def("summary_json", &summaryToJson, py::arg("scenario"), py::arg("outcome"), "summary.json as text");
  m.def("optimization_files", [](const Scenario& s, const OptimizationOutcome& o) {
    return optimizationResultFiles("", s, o).files();
  }, py::arg("scenario"), py::arg("outcome"), "{'plan.json': text, 'summary.json': text} of an outcome");
  m.def("write_optimization_outputs", [](const std::string& directory, const Scenario& s, const OptimizationOutcome& o) {
    commitResultFiles(optimizationResultFiles(directory, s, o), resultDirectoryFiles());
  }, py::arg("directory"), py::arg("scenario"), py::arg("outcome"),
     "DIR/plan.json and DIR/summary.json, committed together; replaces the result files of an earlier run in DIR "
     "(report.html, mpc.json, trajectory.json, tracking.json are removed). Raises WriteError (an OSError).");
  m.def("plan_to_json", [](const Model& model, const Plan& plan, const std::string& scenario, const std::string& robotFile) {
    return planToJson(model, plan, {scenario, robotFile});
  }, py::arg("model"), py::arg("plan"), py::arg("scenario") = "", py::arg("robot_file") = "", "plan.json as text");
  m.def("write_output_file", &writeFileAtomically, py::arg("path"), py::arg("content"),
        "Writes text to `path` atomically (temporary file + rename), creating parent directories. Raises WriteError "
        "(an OSError) naming the path and the reason.");
  m.def("read_plan", [](const std::string& path) {
    LoadedPlan loaded = readPlanJson(path);
    return py::make_tuple(std::move(loaded.plan), loaded.info.scenario, loaded.info.robotFile);
  }, py::arg("path"), "(Plan, scenario name, robot file) of a plan.json. Raises InputError.");
}

}  // namespace glissade::python
