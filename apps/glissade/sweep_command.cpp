// glissade sweep SCENARIO.yaml --set key=v1,v2,... --out DIR: one optimization per value.
// With --dataset PATH (and optionally --scheduler ADDRESS) the sweep runs on Dask and goes into a
// Zarr dataset: the command hands over to the Python package (glissade.batch, docs/batch.md).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "commands.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/io/sweep.hpp"

namespace glissade::cli {

namespace {

struct Args {
  std::string scenario, out, dataset, scheduler;
  std::vector<std::string> set;
  int jobs = 0;
  bool quiet = false, writeFailed = false;
};

// Replaces this process by `python -c LAUNCHER ARGS` (the interpreter: $GLISSADE_PYTHON, else
// python3 on PATH). Returns only when the interpreter cannot be started.
int runInPython(const Args& args) {
  static const char* launcher =
      "import sys\n"
      "try:\n"
      "    import glissade.batch\n"
      "except ImportError as e:\n"
      "    sys.stderr.write('error: glissade sweep --dataset needs the glissade Python package (docs/python.md) '\n"
      "                     'importable by ' + sys.executable + ' (set GLISSADE_PYTHON): ' + str(e) + '\\n')\n"
      "    sys.exit(1)\n"
      "sys.exit(glissade.batch.main(sys.argv[1:]))\n";
  const char* env = std::getenv("GLISSADE_PYTHON");
  const std::string python = env != nullptr && *env != '\0' ? env : "python3";
  std::vector<std::string> argv = {python, "-c", launcher, args.scenario};
  for (const std::string& s : args.set) argv.insert(argv.end(), {"--set", s});
  argv.insert(argv.end(), {"--dataset", args.dataset});
  if (!args.scheduler.empty()) argv.insert(argv.end(), {"--scheduler", args.scheduler});
  if (args.jobs > 0) argv.insert(argv.end(), {"--jobs", std::to_string(args.jobs)});
  if (args.quiet) argv.emplace_back("--quiet");
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  std::fflush(stdout);
  execvp(cargv[0], cargv.data());
  std::fprintf(stderr, "error: glissade sweep --dataset: cannot start Python '%s' (GLISSADE_PYTHON): %s\n", python.c_str(),
               std::strerror(errno));
  return 1;
}

}  // namespace

Command addSweep(CLI::App& app) {
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("sweep", "One optimization per value of scenario keys; writes DIR/sweep.csv and DIR/sweep.json, "
                                              "or (--dataset) runs on Dask into a Zarr dataset");
  sub->add_option("scenario", args->scenario, "scenario YAML file")->required();
  sub->add_option("--set", args->set, "key=v1,v2,... (repeat for a Cartesian product)")->required();
  CLI::Option* out = sub->add_option("--out", args->out, "output directory")->check(outputDirectory())->type_name("DIR");
  CLI::Option* dataset = sub->add_option("--dataset", args->dataset, "Zarr dataset of every run's plan, metrics and solver history "
                                                                     "(runs on Dask through the Python package; docs/batch.md)")
                             ->excludes(out);
  sub->add_option("--scheduler", args->scheduler, "Dask scheduler address (default: a local cluster); needs --dataset")->needs(dataset);
  sub->add_option("--jobs", args->jobs, "concurrent optimizations (default: all cores)")->check(numberIn(0, kMaxThreads));
  sub->add_flag("--quiet", args->quiet, "with --dataset: no progress bar");
  sub->add_flag("--write-failed", args->writeFailed,
                "when runs fail, still write the others and the table (the exit code is still 1)")
      ->excludes(dataset);
  return {sub, [args] {
            std::vector<SweepAxis> axes;  // bad --set: exit 2 before anything runs, here or in Python
            for (const std::string& s : args->set) axes.push_back(parseSweepAxis(s));
            if (!args->dataset.empty()) return runInPython(*args);
            if (args->out.empty()) throw InputError("", "--out", "an output directory (or --dataset PATH)");
            SweepOptions options;
            options.jobs = args->jobs > 0 ? args->jobs : std::max(1u, std::thread::hardware_concurrency());
            options.threadsPerJob = 1;
            options.writeFailed = args->writeFailed;
            const auto rows = runSweep(args->scenario, axes, args->out, options, [](const SweepRow& r) {
              const PlanMetrics& m = r.metrics;
              if (!r.error.empty() || !r.failure.empty())
                std::printf("%-40s %s\n", r.label.c_str(), (r.error + r.failure).c_str());
              else
                std::printf("%-40s %-22s it %4d  dx %.3f dy %.3f yaw %6.1f  lift-offs %2zu  slip %.3f  %.1f s\n",
                            r.label.c_str(), r.status.c_str(), r.iterations, m.baseDisplacement.x(), m.baseDisplacement.y(),
                            m.baseYaw, m.liftOffs.size(), m.totalSlipDistance, r.wallTime);
              std::fflush(stdout);
            });
            int code = 0;
            for (const SweepRow& r : rows) {  // every failure on stderr too, one line each
              if (!r.error.empty()) code = 2;
              if (!r.failure.empty() && code == 0) code = 1;
              if (!r.error.empty() || !r.failure.empty())
                std::fprintf(stderr, "error: %s: run %s: %s\n", args->scenario.c_str(), r.label.c_str(),
                             (r.error + r.failure).c_str());
            }
            if (code == 0 || args->writeFailed)
              std::printf("wrote %s/sweep.csv and %s/sweep.json\n", args->out.c_str(), args->out.c_str());
            else
              std::fprintf(stderr, "error: %zu run(s) failed; nothing written to %s (--write-failed writes the others)\n",
                           static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const SweepRow& r) {
                             return !r.error.empty() || !r.failure.empty();
                           })),
                           args->out.c_str());
            return code;
          }};
}

}  // namespace glissade::cli
