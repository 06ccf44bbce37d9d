#pragma once
// Parameter sweeps (glissade sweep): one optimization per combination of scenario overrides,
// run in parallel, collected into one table. This is how weights are tuned by hand (paper III-B).
//
// Each axis is a dotted scenario key with a list of YAML values; several axes form their
// Cartesian product. Run k writes DIR/<label>/plan.json and summary.json, where <label> joins
// "key=value" of its overrides ('/', ' ', brackets, braces, ':', '~', '\' and control characters
// become '_'); a label that another run already has, or longer than kMaxLabelBytes, ends in
// "~k" instead (cut to fit). The table goes to DIR/sweep.csv and DIR/sweep.json.
//
// Every combination is loaded before anything runs: bad input in any of them is an InputError
// naming the file, the key and the run, and nothing runs. A run that fails (diverges, cannot be
// written) is recorded in its row and never ends the sweep. The runs write into a hidden staging
// folder in DIR; at the end, when every run succeeded (or writeFailed is set), the run
// directories and the table move into DIR together (io/result_files.hpp: commitStagedEntries),
// replacing those of the same names; otherwise nothing in DIR changes.
#include <string>
#include <vector>

#include "glissade/io/optimization.hpp"
#include "glissade/io/scenario.hpp"

namespace glissade {

/// Longest run directory name [bytes] (file systems allow 255).
inline constexpr std::size_t kMaxLabelBytes = 120;
/// Most runs of one sweep (the product of the axes' value counts).
inline constexpr std::size_t kMaxSweepRuns = 10000;

struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  ///< YAML values
};

/// "key=v1,v2,..." with commas inside brackets kept (e.g. "costs.goal.base_displacement=[0.5,0,0],[1,0,0]").
SweepAxis parseSweepAxis(const std::string& text);

struct SweepRow {
  std::vector<ScenarioOverride> overrides;
  std::string label;
  std::string status;
  bool converged = false;
  int iterations = 0;
  double finalCost = 0.0;
  double wallTime = 0.0;
  PlanMetrics metrics;
  std::string error;    ///< non-empty when the run could not start (bad input for this combination)
  std::string failure;  ///< non-empty when the run failed otherwise (outcomeFailure or the error); nothing written for it
};

struct SweepOptions {
  int jobs = 1;         ///< concurrent optimizations
  int threadsPerJob = 1;
  bool writeFailed = false;  ///< commit the runs that succeeded and the table even when a run failed
};

/// Runs every combination and commits the outputs as above; rows in combination order. Throws
/// InputError for bad input in any combination, more than kMaxSweepRuns runs, or an empty
/// outputDirectory or one that is a file (--out); WriteError when the commit fails (DIR then as
/// before). `progress` (optional) is called after each finished run.
std::vector<SweepRow> runSweep(const std::string& scenarioFile, const std::vector<SweepAxis>& axes,
                               const std::string& outputDirectory, const SweepOptions& options,
                               const std::function<void(const SweepRow&)>& progress = {});

/// The table as CSV (one row per run) and JSON.
std::string sweepCsv(const std::vector<SweepRow>& rows);
std::string sweepJson(const std::vector<SweepRow>& rows);

}  // namespace glissade
