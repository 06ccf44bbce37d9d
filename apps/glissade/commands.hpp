#pragma once
// Each glissade subcommand lives in its own file: `add<Name>(app)` declares the subcommand and
// its options on `app` and returns the function that runs it once parsed (returns the exit code:
// 0 success, 1 the work itself failed, 2 bad input).
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "glissade/contact/ground.hpp"
#include "glissade/io/atomic_file.hpp"
#include "glissade/io/input_error.hpp"
#include "glissade/io/result_files.hpp"
#include "glissade/report/report.hpp"
#include "glissade/sim/mjcf.hpp"

namespace glissade::cli {

using Runner = std::function<int()>;

struct Command {
  CLI::App* subcommand;
  Runner run;
};

/// Accepts a number in [lower, upper] (no upper bound when upper is infinite); the message says
/// what was expected, with the bounds as short numbers, and what was found.
inline CLI::Validator numberIn(double lower, double upper = std::numeric_limits<double>::infinity()) {
  const auto text = [](double x) {
    std::ostringstream os;
    os << x;
    return os.str();
  };
  const std::string expected =
      std::isinf(upper) ? "a number >= " + text(lower) : "a number in [" + text(lower) + ", " + text(upper) + "]";
  return CLI::Validator(
      [expected, lower, upper](std::string& input) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(input.c_str(), &end);
        if (input.empty() || *end != '\0' || !(value >= lower && value <= upper))
          return "expected " + expected + ", got '" + (input.size() > 40 ? input.substr(0, 40) + "...'" : input + "'");
        return {};
      },
      "");
}

/// The check of every --out DIR (io/atomic_file.hpp): not empty, absent or a directory.
inline CLI::Validator outputDirectory() {
  return CLI::Validator([](std::string& path) { return outputDirectoryProblem(path); }, "DIR");
}

/// The check of every output FILE (--json, report --out): a non-empty path that is not a directory.
inline CLI::Validator outputFile() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        if (path.empty()) return "an output file (the path is empty)";
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec)) return "an output file ('" + path + "' is a directory)";
        return {};
      },
      "FILE");
}

/// The check of `--engine mujoco` (track, mpc): the ground, read from `key` of `file`, is one
/// MuJoCo can simulate (sim/mjcf.hpp mujocoGroundProblem); an InputError saying why otherwise.
inline void requireMujocoGround(const Ground& ground, const std::string& file, const std::string& key) {
  if (const std::string problem = mujocoGroundProblem(ground.geometry()); !problem.empty())
    throw InputError(file, key, "a ground MuJoCo can simulate (" + problem + "); --engine internal simulates any terrain");
}

/// Why a closed-loop run (track, mpc) failed, in words.
inline std::string failureReason(bool diverged, const std::optional<double>& fallTime, const std::string& fallReason) {
  if (diverged) return "the simulation broke down (a non-finite or exploding state); the run stops there";
  char text[128];
  std::snprintf(text, sizeof text, "the robot fell at %.3f s (%s)", fallTime.value_or(0.0), fallReason.c_str());
  return text;
}

/// Commits a run's files with its report (unless `withReport` is false) as one change that
/// replaces the result directory's files of an earlier run (io/result_files.hpp); returns the
/// report's path, or "" without one. WriteError (exit 1) when the files cannot be written.
inline std::string commitResult(ResultFiles files, bool withReport) {
  std::string page;
  if (withReport) {
    files.set("report.html", reportHtml(files));
    page = files.path("report.html");
  }
  commitResultFiles(files, resultDirectoryFiles());
  return page;
}

}  // namespace glissade::cli
