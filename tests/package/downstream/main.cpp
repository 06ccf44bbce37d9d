// downstream SCENARIO.yaml OUTPUT_DIR: loads a scenario through the installed glissade core, steps
// the contact model once from its initial state and optimizes a short version of it; with the
// mujoco component it executes the plan in MuJoCo, with the report component it writes the
// report of the result into OUTPUT_DIR.
#include <cstdio>
#include <exception>
#include <string>

#include "glissade/io/input_error.hpp"
#include "glissade/io/optimization.hpp"
#include "glissade/io/scenario.hpp"
#if DOWNSTREAM_WITH_MUJOCO
#include "glissade/sim/tracking.hpp"
#endif
#if DOWNSTREAM_WITH_REPORT
#include "glissade/report/report.hpp"
#endif

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: downstream SCENARIO.yaml OUTPUT_DIR\n");
    return 2;
  }
  try {
    const glissade::Scenario s = glissade::loadScenario(argv[1], {{"horizon", "0.1"}, {"solver.max_iterations", "3"}});
    const glissade::Stepper stepper(*s.model, s.stepper);
    glissade::StepperData data = stepper.createData();
    Eigen::VectorXd next(s.x0.size());
    const glissade::StepStatus step = stepper.step(data, s.x0, Eigen::VectorXd::Zero(s.model->nu()), next);
    const glissade::OptimizationOutcome o = glissade::optimizeScenario(s);
    std::printf("robot %s, step: %s, knots: %d, status: %s, cost %.6g\n", s.model->name().c_str(),
                glissade::toString(step), o.plan.knots(), glissade::toString(o.status), o.finalCost);
#if DOWNSTREAM_WITH_MUJOCO
    const glissade::TrackingReport tracked = glissade::trackPlan(*s.model, o.plan, {});
    std::printf("mujoco: %d steps executed, completed: %s\n", tracked.executed.knots(), tracked.completed ? "yes" : "no");
#endif
#if DOWNSTREAM_WITH_REPORT
    glissade::ResultFiles files = glissade::optimizationResultFiles(argv[2], s, o);
    files.set("report.html", glissade::reportHtml(files));
    glissade::commitResultFiles(files);
    const std::string page = files.path("report.html");
    std::printf("report: %s\n", page.c_str());
#endif
    return 0;
  } catch (const glissade::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
