#pragma once
// Parameter sweeps (glissade sweep): one optimization per combination of scenario overrides,
// run in parallel, collected into one table. This is how weights are tuned by hand (paper III-B).
//
// Each axis is a dotted scenario key with a list of YAML values; several axes form their
// Cartesian product. Run k writes DIR/<label>/plan.json and summary.json, where <label> joins
// "key=value" of its overrides ('/', ' ', brackets, braces, ':', '~', '\' and control characters
// become '_'); a label that another run already has, or longer than kMaxLabelBytes, ends in
// "~k" instead (cut to fit). The table goes to DIR/sweep.csv and DIR/sweep.json. A run that
// fails is recorded in its row (error: bad input; failure: anything else), never ends the sweep.
#include <string>
#include <vector>

#include "glissade/io/optimization.hpp"
#include "glissade/io/scenario.hpp"

namespace glissade {

/// Longest run directory name [bytes] (file systems allow 255).
inline constexpr std::size_t kMaxLabelBytes = 120;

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
};

/// Runs every combination; rows in combination order. InputErrors of a combination are recorded
/// in its row, not thrown; an empty outputDirectory or one that is a file throws InputError (--out). `progress` (optional) is called after each finished run.
std::vector<SweepRow> runSweep(const std::string& scenarioFile, const std::vector<SweepAxis>& axes,
                               const std::string& outputDirectory, const SweepOptions& options,
                               const std::function<void(const SweepRow&)>& progress = {});

/// The table as CSV (one row per run) and JSON; both written by writeSweepTable.
std::string sweepCsv(const std::vector<SweepRow>& rows);
std::string sweepJson(const std::vector<SweepRow>& rows);
void writeSweepTable(const std::string& outputDirectory, const std::vector<SweepRow>& rows);

}  // namespace glissade
