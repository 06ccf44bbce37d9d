// glissade track PLAN.json [--engine mujoco|internal] [--rate HZ] [--feedback joint_pd|policy]
//                          [--gains FILE] [--loops K] [--metric auto|displacement|yaw]
//                          [--robot ROBOT.yaml] --out DIR
// A plan executed by the paper's tracking controller or with the optimizer's feedback policy
// (sim/tracking.hpp, docs/tracking.md).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/plan_io.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/io/yaml_reader.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/sim/mujoco_model.hpp"
#include "glissade/sim/tracking.hpp"

namespace glissade::cli {

namespace {

struct TrackArguments {
  std::string plan, out, gains, robot;
  std::string engine = "mujoco", metric = "auto", feedback = "joint_pd";
  double rate = 400.0;
  int loops = 1;
  bool quiet = false, writeFailed = false;
};

// The robot YAML of a plan: --robot, else the plan's robot.file (relative to the plan's folder).
std::string robotFile(const TrackArguments& args, const LoadedPlan& loaded) {
  if (!args.robot.empty()) return args.robot;
  const std::filesystem::path file(loaded.info.robotFile);
  if (file.empty()) throw InputError(args.plan, "robot.file", "the robot YAML file of the plan (or pass --robot)");
  return file.is_absolute() ? file.string() : (std::filesystem::path(args.plan).parent_path() / file).string();
}

void print(const Model& model, const TrackingReport& r, const std::string& scenario) {
  const TaskReport& t = r.task;
  std::printf("track %s (%s): engine %s, feedback %s, %.0f Hz control, %.3g ms step, %d loop%s%s\n",
              scenario.c_str(), model.name().c_str(), toString(r.engine), toString(r.feedback), r.controlRate,
              1e3 * r.timestep, r.loops, r.loops == 1 ? "" : "s", r.completed ? "" : " (stopped early)");
  const bool yaw = t.metric == TaskMetric::Yaw;
  std::printf("task: %s planned %.4g %s, executed %.4g %s, relative error ", yaw ? "turned angle" : "forward displacement",
              t.planned, yaw ? "deg" : "m", t.executed, yaw ? "deg" : "m");
  if (t.relativeError)
    std::printf("%.2f%%\n", 100.0 * *t.relativeError);
  else
    std::printf("undefined (nothing planned)\n");
  if (t.loops.size() > 1)
    for (std::size_t k = 0; k < t.loops.size(); ++k)
      std::printf("  loop %zu: displacement (%.3f, %.3f) m, yaw %.2f deg\n", k + 1, t.loops[k].executed.displacement.x(),
                  t.loops[k].executed.displacement.y(), t.loops[k].executed.yaw);
  if (t.plannedCircle && t.executedCircle)
    std::printf("circle radius: planned %.3f m, executed %.3f m\n", t.plannedCircle->radius, t.executedCircle->radius);
  const ErrorStatistics& e = r.joints;
  std::printf("joint error [rad]: mean %.4f, median %.4f, p95 %.4f, max %.4f; torque clipped on %.1f%% of the ticks\n",
              e.mean, e.median, e.p95, e.max, 100.0 * r.saturatedFraction);
  std::printf("normal force:");
  for (const ContactForceReport& f : r.contacts) {
    std::printf(" %s rms %.1f N", f.contact.c_str(), f.rmsError);
    if (f.correlation) std::printf(" (r %.2f)", *f.correlation);
    std::printf(";");
  }
  std::printf("\nbase: lowest %.3f m (fall below %.3f m), max tilt %.1f deg: ", r.minBaseHeight, r.fallHeight, r.maxTilt);
  if (r.diverged)
    std::printf("SIMULATION BROKE DOWN\n");
  else if (r.fell)
    std::printf("FELL at %.3f s (%s)\n", *r.fallTime, r.fallReason.c_str());
  else
    std::printf("did not fall\n");
}

}  // namespace

Command addTrack(CLI::App& app) {
  auto args = std::make_shared<TrackArguments>();
  CLI::App* sub = app.add_subcommand(
      "track", "Execute a plan with the tracking controller; writes DIR/tracking.json and DIR/trajectory.json");
  sub->add_option("plan", args->plan, "plan.json written by glissade optimize")->required()->type_name("PLAN.json");
  sub->add_option("--out", args->out, "output directory")->required()->check(outputDirectory())->type_name("DIR");
  sub->add_option("--engine", args->engine, "mujoco (independent physics) or internal (our stepper at the plan's dt)")
      ->check(CLI::IsMember({"mujoco", "internal"}))
      ->capture_default_str();
  CLI::Option* rate = sub->add_option("--rate", args->rate, "control rate [Hz] of the mujoco engine, a multiple of 1/dt")
                          ->check(numberIn(1.0, kMaxPlantRate))
                          ->capture_default_str();
  sub->add_option("--feedback", args->feedback,
                  "joint_pd (the paper's controller: planned torques and a joint PD) or policy (the optimizer's "
                  "time-varying feedback gains of the plan on the whole state)")
      ->check(CLI::IsMember({"joint_pd", "policy"}))
      ->capture_default_str();
  sub->add_option("--gains", args->gains,
                  "joint PD gains (YAML: kp, kd); default derived from the robot's lightest joint and the control rate "
                  "(docs/tracking.md)")
      ->type_name("FILE");
  sub->add_option("--loops", args->loops, "replay the plan K times back to back")
      ->check(numberIn(1, 1000))
      ->type_name("K")
      ->capture_default_str();
  sub->add_option("--metric", args->metric, "task metric: auto (from the plan's motion), displacement or yaw")
      ->check(CLI::IsMember({"auto", "displacement", "yaw"}))
      ->capture_default_str();
  sub->add_option("--robot", args->robot, "robot YAML (default: the plan's robot.file)")->type_name("ROBOT.yaml");
  sub->add_flag("--quiet", args->quiet, "no summary on stdout");
  sub->add_flag("--write-failed", args->writeFailed,
                "also write the outputs of a run that fell or broke down (to look at it; the exit code is still 1)");
  return {sub, [args, rate] {
            const LoadedPlan loaded = readPlanJson(args->plan);
            const Model model = loadRobot(robotFile(*args, loaded));
            TrackingOptions options;
            if (args->feedback == "policy") {
              options.feedback = TrackingFeedback::Policy;
              if (!args->gains.empty())
                throw InputError("", "--gains", "no joint gains with --feedback policy (the plan's gains are used)");
            }
            checkPlanFits(model, loaded.plan, args->plan, options.feedback);
            options.engine = args->engine == "internal" ? TrackingEngine::Internal : TrackingEngine::Mujoco;
            options.loops = args->loops;
            options.metric = args->metric == "yaw"            ? TaskMetric::Yaw
                             : args->metric == "displacement" ? TaskMetric::Displacement
                                                              : TaskMetric::Auto;
            if (options.engine == TrackingEngine::Internal) {
              if (rate->count() > 0)
                throw InputError("", "--rate", "no rate with --engine internal (it steps at the plan's dt)");
            } else {
              requireMujocoGround(*loaded.plan.contact.ground, args->plan, "ground");
              options.rate = args->rate;
              if (!controlTicksPerStep(args->rate, loaded.plan.dt))
                throw InputError("", "--rate", "a multiple of the plan's knot rate 1/dt = " +
                                                   formatNumber(1.0 / loaded.plan.dt) + " Hz (got " +
                                                   formatNumber(args->rate) + ")");
            }
            const double simulated = loaded.plan.dt * loaded.plan.knots() * options.loops;
            if (const std::string problem = simulatedWorkProblem(simulated, trackingControlRate(options, loaded.plan.dt));
                !problem.empty())
              throw InputError("", options.loops > 1 ? "--loops" : "--rate", problem);
            if (!args->gains.empty())
              options.gains = loadTrackingGains(args->gains, model, trackingControlRate(options, loaded.plan.dt));
            TrackingReport report;
            try {
              report = trackPlan(model, loaded.plan, options);
            } catch (const MujocoLoadError& e) {
              std::cerr << "error: MuJoCo cannot simulate robot '" << model.name() << "': " << e.what() << "\n";
              return 1;
            }
            const std::string failure =
                report.failed() ? failureReason(report.diverged, report.fallTime, report.fallReason) : std::string();
            if (!args->quiet) print(model, report, loaded.info.scenario);
            if (!failure.empty() && !args->writeFailed) {  // also with --quiet: the one-line reason
              std::fprintf(stderr, "error: %s: %s; nothing written to %s (--write-failed writes the run)\n",
                           args->plan.c_str(), failure.c_str(), args->out.c_str());
              return 1;
            }
            commitResultFiles(trackingResultFiles(args->out, model, report, TrackingSource{args->plan, loaded.info}));
            if (!args->quiet)
              std::printf("wrote %s/tracking.json and %s/trajectory.json\n", args->out.c_str(), args->out.c_str());
            if (!failure.empty())
              std::fprintf(stderr, "error: %s: %s; wrote %s\n", args->plan.c_str(), failure.c_str(), args->out.c_str());
            return report.failed() ? 1 : 0;
          }};
}

}  // namespace glissade::cli
