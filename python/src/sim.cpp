// Plans executed in MuJoCo (sim/tracking.hpp) and the receding-horizon loop (mpc/mpc_simulation.hpp).
// Both release the GIL.
#include "bindings.hpp"

#include "glissade/io/input_error.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/mpc/mpc_simulation.hpp"
#include "glissade/sim/tracking.hpp"

namespace glissade::python {

void bindSim(py::module_& m) {
  py::enum_<TrackingEngine>(m, "TrackingEngine")
      .value("MUJOCO", TrackingEngine::Mujoco)
      .value("INTERNAL", TrackingEngine::Internal);

  py::enum_<TrackingFeedback>(m, "TrackingFeedback")
      .value("JOINT_PD", TrackingFeedback::JointPd)
      .value("POLICY", TrackingFeedback::Policy);

  py::class_<ErrorStatistics>(m, "ErrorStatistics", "Statistics of an error over the samples of an execution (sim/tracking_metrics.hpp).")
      .def_readonly("samples", &ErrorStatistics::samples)
      .def_readonly("mean", &ErrorStatistics::mean)
      .def_readonly("rms", &ErrorStatistics::rms)
      .def_readonly("median", &ErrorStatistics::median)
      .def_readonly("p95", &ErrorStatistics::p95)
      .def_readonly("max", &ErrorStatistics::max);

  py::class_<TrackingOptions>(m, "TrackingOptions", "How a plan is executed (sim/tracking.hpp).")
      .def(py::init<>())
      .def_readwrite("engine", &TrackingOptions::engine)
      .def_readwrite("rate", &TrackingOptions::rate, "control rate of the mujoco engine [Hz]")
      .def_readwrite("loops", &TrackingOptions::loops)
      .def_readwrite("feedback", &TrackingOptions::feedback,
                     "JOINT_PD (planned torques and a joint PD) or POLICY (the plan's feedback gains)")
      .def_property("kp", [](const TrackingOptions& o) { return o.gains.kp; },
                    [](TrackingOptions& o, const Eigen::VectorXd& kp) { o.gains.kp = kp; }, "(nu,) [N m/rad]; empty: the default")
      .def_property("kd", [](const TrackingOptions& o) { return o.gains.kd; },
                    [](TrackingOptions& o, const Eigen::VectorXd& kd) { o.gains.kd = kd; }, "(nu,) [N m s/rad]");

  py::class_<TrackingReport>(m, "TrackingReport", "The execution and how well it followed the plan.")
      .def_readonly("completed", &TrackingReport::completed)
      .def_readonly("fell", &TrackingReport::fell)
      .def_readonly("diverged", &TrackingReport::diverged)
      .def_property_readonly("task_relative_error", [](const TrackingReport& r) { return r.task.relativeError; },
                             "|executed - planned| / |planned| of the task metric (None when planned is 0)")
      .def_property_readonly("task_planned", [](const TrackingReport& r) { return r.task.planned; })
      .def_property_readonly("task_executed", [](const TrackingReport& r) { return r.task.executed; })
      .def_readonly("joints", &TrackingReport::joints, "|q_ref - q| statistics [rad]")
      .def_readonly("executed", &TrackingReport::executed, "the execution as a Plan");

  m.def("track_plan", [](const Model& model, const Plan& plan, const TrackingOptions& options) {
    checkPlanFits(model, plan, "plan", options.feedback);
    const double simulated = plan.dt * plan.knots() * options.loops;
    if (const std::string problem = simulatedWorkProblem(simulated, trackingControlRate(options, plan.dt)); !problem.empty())
      throw InputError("", "options.loops", problem);
    py::gil_scoped_release release;
    return trackPlan(model, plan, options);
  }, py::arg("model"), py::arg("plan"), py::arg("options") = TrackingOptions{},
     "Executes a plan with the tracking controller or the plan's feedback policy (MuJoCo by default). "
     "Releases the GIL.");

  py::class_<MpcRunOptions>(m, "MpcRunOptions", "The receding-horizon loop (mpc/mpc_simulation.hpp).")
      .def(py::init<>())
      .def_readwrite("engine", &MpcRunOptions::engine)
      .def_readwrite("duration", &MpcRunOptions::duration, "[s]; < 0: the scenario's")
      .def_readwrite("threads", &MpcRunOptions::threads, "< 0: the scenario's");

  py::class_<MpcReport>(m, "MpcReport", "What the receding-horizon loop did (mpc/mpc_simulation.hpp).")
      .def_readonly("completed", &MpcReport::completed)
      .def_readonly("fell", &MpcReport::fell)
      .def_readonly("failed_updates", &MpcReport::failedUpdates)
      .def_readonly("dropped_updates", &MpcReport::droppedUpdates, "slots whose update was dropped: the previous plan was still pending (mpc.delay)")
      .def_property_readonly("updates", [](const MpcReport& r) { return r.updates.size(); })
      .def_property_readonly("max_deviation", [](const MpcReport& r) { return r.recovery.peakDeviation; }, "[m]")
      .def_property_readonly("compute_ms", [](const MpcReport& r) {
        std::vector<double> ms;
        for (const MpcUpdateRecord& u : r.updates) ms.push_back(u.update.computeMs);
        return ms;
      }, "compute time of every update [ms]")
      .def_readonly("initial_plan", &MpcReport::initialPlan)
      .def_readonly("executed", &MpcReport::executed, "the executed motion as a Plan (dt: the update period)");

  m.def("run_mpc", [](const Scenario& scenario, const MpcRunOptions& options) {
    if (options.duration > 0.0)
      if (const std::string problem = simulatedWorkProblem(options.duration, scenario.mpc.plantRate); !problem.empty())
        throw InputError("", "options.duration", problem);
    if (options.threads > kMaxThreads) throw InputError("", "options.threads", "at most " + std::to_string(kMaxThreads));
    py::gil_scoped_release release;
    return runMpc(scenario, options);
  }, py::arg("scenario"), py::arg("options") = MpcRunOptions{}, "glissade mpc without files. Releases the GIL.");
}

}  // namespace glissade::python
