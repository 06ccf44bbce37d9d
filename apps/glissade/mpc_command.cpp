// glissade mpc SCENARIO.yaml --out DIR [--engine mujoco|internal] [--duration S] [--threads N]
//                            [--set key=value ...] [--every K] [--quiet]
// Receding-horizon control of the scenario's robot on a plant with the scenario's disturbances
// (mpc/mpc_simulation.hpp, docs/mpc.md). Exit 1 when the robot fell or the simulation broke down.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/mpc/mpc_simulation.hpp"
#include "glissade/report/report.hpp"
#include "glissade/sim/mujoco_model.hpp"
#include "overrides.hpp"

namespace glissade::cli {

namespace {

void print(const MpcReport& r, const std::string& scenario) {
  const RecoveryReport& rec = r.recovery;
  const ComputeReport& c = r.compute;
  std::printf("mpc %s: engine %s, %zu updates every %.3g ms, plant %.0f Hz, horizon %.3g s (%d knots), %d thread%s%s\n",
              scenario.c_str(), toString(r.engine), r.updates.size(), 1e3 * r.updatePeriod, r.plantRate, r.horizon,
              r.knots, r.threads, r.threads == 1 ? "" : "s", r.completed ? "" : " (stopped early)");
  std::printf("base deviation: max %.4f m at %.2f s, final drift %.4f m", rec.peakDeviation, rec.peakTime, rec.drift);
  if (rec.release) {
    std::printf(", release %.2f s, ", *rec.release);
    if (rec.recoveryTime)
      std::printf("within %.3g m after %.2f s", rec.tolerance, *rec.recoveryTime);
    else
      std::printf("not back within %.3g m by the end", rec.tolerance);
    std::printf(", overshoot %.4f m (%.1f%%)", rec.overshoot, 100.0 * rec.overshootFraction);
  }
  std::printf("\ncompute [ms]: median %.2f, p95 %.2f, max %.2f; %.1f%% within the period (%d overruns): %s\n",
              c.ms.median, c.ms.p95, c.ms.max, 100.0 * c.realtimeShare, c.overruns,
              c.keptUp ? "keeps up in real time" : "would NOT keep up in real time");
  std::printf("contacts unloaded (< 1%% of the weight), longest run in updates:");
  for (const ContactLoadReport& f : r.contacts)
    std::printf(" %s %d (planned %d);", f.contact.c_str(), f.longestUnloaded, f.plannedLongestUnloaded);
  if (r.diverged)
    std::printf("\nSIMULATION BROKE DOWN\n");
  else if (r.fell)
    std::printf("\nFELL at %.3f s (%s)\n", *r.fallTime, r.fallReason.c_str());
  else
    std::printf("\ndid not fall\n");
}

}  // namespace

Command addMpc(CLI::App& app) {
  struct Args {
    std::string scenario, out, engine = "mujoco";
    double duration = -1.0;
    int threads = -1, every = 1;
    bool quiet = false;
    bool noReport = false, writeFailed = false;
    std::vector<std::string> set;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "mpc", "Receding-horizon control (one solver iteration per update) with disturbances; writes DIR/mpc.json, plan.json, summary.json and report.html");
  sub->add_option("scenario", args->scenario, "scenario YAML file (its mpc section: update period, plant rate, duration, disturbances)")
      ->required()
      ->type_name("SCENARIO.yaml");
  sub->add_option("--out", args->out, "output directory")->required()->check(outputDirectory())->type_name("DIR");
  sub->add_option("--engine", args->engine, "plant: mujoco (independent physics) or internal (our stepper at the plant rate)")
      ->check(CLI::IsMember({"mujoco", "internal"}))
      ->capture_default_str();
  sub->add_option("--duration", args->duration, "simulated time [s] (default: the scenario's mpc.duration)")
      ->check(numberIn(1e-3, kMaxSimulatedTime))
      ->type_name("S");
  sub->add_option("--threads", args->threads, "solver threads (default: the scenario's solver.threads; 0: all cores)")
      ->check(numberIn(0, kMaxThreads))
      ->type_name("N");
  sub->add_option("--set", args->set, "override a scenario entry, key=value (repeatable)");
  sub->add_option("--every", args->every, "a progress line every K updates")->check(numberIn(1, 1e9))->type_name("K")->capture_default_str();
  sub->add_flag("--quiet", args->quiet, "no progress lines and no summary on stdout");
  sub->add_flag("--no-report", args->noReport, "do not write DIR/report.html");
  sub->add_flag("--write-failed", args->writeFailed,
                "also write the outputs of a run that fell or broke down (to look at it; the exit code is still 1)");
  return {sub, [args] {
            const Scenario scenario = loadScenario(args->scenario, parseOverrides(args->set));
            if (args->duration > 0.0)
              if (const std::string problem = simulatedWorkProblem(args->duration, scenario.mpc.plantRate); !problem.empty())
                throw InputError("", "--duration", problem);
            MpcRunOptions options;
            options.engine = args->engine == "internal" ? TrackingEngine::Internal : TrackingEngine::Mujoco;
            if (options.engine == TrackingEngine::Mujoco)
              requireMujocoGround(*scenario.stepper.contact.ground, args->scenario, "terrain");
            options.duration = args->duration;
            options.threads = args->threads;
            if (!args->quiet) {
              std::printf("%7s %8s %9s %14s %8s %6s %9s %s\n", "update", "time", "ms", "cost", "step", "trials",
                          "dev [mm]", "status");
              const int every = args->every;
              options.progress = [every](const MpcUpdateRecord& u) {
                if (u.index % every != 0) return;
                std::printf("%7d %8.3f %9.3f %14.6e %8.3g %6d %9.2f %s\n", u.index, u.time, u.update.computeMs,
                            u.update.cost, u.update.stepSize, u.update.lineSearchTrials, 1e3 * u.deviation,
                            toString(u.update.status));
                std::fflush(stdout);
              };
            }
            MpcReport report;
            try {
              report = runMpc(scenario, options);
            } catch (const MujocoLoadError& e) {
              std::cerr << "error: MuJoCo cannot simulate robot '" << scenario.model->name() << "': " << e.what() << "\n";
              return 1;
            }
            const std::string failure =
                report.failed() ? failureReason(report.diverged, report.fallTime, report.fallReason) : std::string();
            if (!failure.empty() && !args->writeFailed) {  // also with --quiet: the one-line reason
              if (!args->quiet) print(report, scenario.name);
              std::fprintf(stderr, "error: %s: %s; nothing written to %s (--write-failed writes the run)\n",
                           scenario.file.c_str(), failure.c_str(), args->out.c_str());
              return 1;
            }
            const std::string page = commitResult(mpcResultFiles(args->out, scenario, report), !args->noReport);
            if (!args->quiet) {
              print(report, scenario.name);
              std::printf("wrote %s/mpc.json, %s/plan.json (the first plan) and %s/summary.json\n", args->out.c_str(),
                          args->out.c_str(), args->out.c_str());
              if (!page.empty()) std::printf("report: %s\n", page.c_str());
            }
            if (!failure.empty())
              std::fprintf(stderr, "error: %s: %s; wrote %s\n", scenario.file.c_str(), failure.c_str(), args->out.c_str());
            return report.failed() ? 1 : 0;
          }};
}

}  // namespace glissade::cli
