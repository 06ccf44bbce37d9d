#include "glissade/io/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "glissade/io/atomic_file.hpp"
#include "glissade/io/result_files.hpp"
#include "glissade/io/input_error.hpp"

namespace glissade {

SweepAxis parseSweepAxis(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("", "--set " + text, "key=value1,value2,... (e.g. mu=0.3,0.5,0.7,1.0)");
  SweepAxis axis{text.substr(0, eq), {}};
  int depth = 0;
  std::string current;
  for (char ch : text.substr(eq + 1)) {
    if (ch == '[' || ch == '{') ++depth;
    if (ch == ']' || ch == '}') --depth;
    if (ch == ',' && depth == 0) {
      axis.values.push_back(current);
      current.clear();
    } else {
      current += ch;
    }
  }
  axis.values.push_back(current);
  for (const std::string& v : axis.values)
    if (v.empty()) throw InputError("", "--set " + text, "no empty values between commas");
  return axis;
}

namespace {

std::vector<std::vector<ScenarioOverride>> combinations(const std::vector<SweepAxis>& axes) {
  std::vector<std::vector<ScenarioOverride>> out{{}};
  for (const SweepAxis& axis : axes) {
    std::vector<std::vector<ScenarioOverride>> next;
    for (const auto& partial : out)
      for (const std::string& value : axis.values) {
        auto c = partial;
        c.emplace_back(axis.key, value);
        next.push_back(std::move(c));
      }
    out = std::move(next);
  }
  return out;
}

std::string labelOf(const std::vector<ScenarioOverride>& overrides) {
  std::string label;
  for (const auto& [key, value] : overrides) {
    if (!label.empty()) label += ",";
    label += key + "=" + value;
  }
  for (char& ch : label)
    if (ch == '/' || ch == ' ' || ch == '[' || ch == ']' || ch == '{' || ch == '}' || ch == ':' || ch == '~' || ch == '\\' ||
        static_cast<unsigned char>(ch) < 0x20)
      ch = '_';
  return label.empty() ? "base" : label;
}

// The runs' directory names: their labels, made unique and at most kMaxLabelBytes long by a
// "~<run index>" suffix (labels hold no '~' of their own).
std::vector<std::string> uniqueLabels(const std::vector<std::vector<ScenarioOverride>>& combos) {
  std::vector<std::string> labels;
  std::set<std::string> seen;
  for (std::size_t k = 0; k < combos.size(); ++k) {
    std::string label = labelOf(combos[k]);
    if (label.size() > kMaxLabelBytes || label == "." || label == ".." || seen.count(label) > 0) {
      const std::string suffix = "~" + std::to_string(k);
      label = label.substr(0, std::min(label.size(), kMaxLabelBytes - suffix.size())) + suffix;
    }
    seen.insert(label);
    labels.push_back(std::move(label));
  }
  return labels;
}

}  // namespace

std::vector<SweepRow> runSweep(const std::string& scenarioFile, const std::vector<SweepAxis>& axes,
                               const std::string& outputDirectory, const SweepOptions& options,
                               const std::function<void(const SweepRow&)>& progress) {
  if (const std::string problem = outputDirectoryProblem(outputDirectory); !problem.empty()) throw InputError("", "--out", problem);
  std::size_t runs = 1;
  for (const SweepAxis& axis : axes) {
    runs = axis.values.size() > kMaxSweepRuns ? kMaxSweepRuns + 1 : std::min(runs * axis.values.size(), kMaxSweepRuns + 1);
    if (runs > kMaxSweepRuns)
      throw InputError("", "--set", "at most " + std::to_string(kMaxSweepRuns) + " runs (the product of the value counts)");
  }
  const auto combos = combinations(axes);
  const std::vector<std::string> labels = uniqueLabels(combos);
  // Bad input in any run ends the sweep before it starts: nothing is run or written.
  for (std::size_t k = 0; k < combos.size(); ++k) {
    try {
      loadScenario(scenarioFile, combos[k]);
    } catch (const InputError& e) {
      throw InputError(e.file(), e.key(), e.expected() + " (in run " + labels[k] + ")");
    }
  }
  const std::string staging = stagingDirectory(outputDirectory);
  std::vector<SweepRow> rows(combos.size());
  std::atomic<std::size_t> next{0};
  std::mutex progressMutex;
  auto worker = [&] {
    for (std::size_t k = next++; k < combos.size(); k = next++) {
      SweepRow& row = rows[k];
      row.overrides = combos[k];
      row.label = labels[k];
      try {
        const Scenario scenario = loadScenario(scenarioFile, combos[k]);
        OptimizeOptions o;
        o.threads = options.threadsPerJob;
        const OptimizationOutcome outcome = optimizeScenario(scenario, o);
        row.failure = outcomeFailure(outcome);
        if (row.failure.empty())
          commitResultFiles(optimizationResultFiles((std::filesystem::path(staging) / row.label).string(), scenario, outcome));
        row.status = toString(outcome.status);
        row.converged = converged(outcome.status);
        row.iterations = static_cast<int>(outcome.iterations.size());
        row.finalCost = outcome.finalCost;
        row.wallTime = outcome.wallTime;
        row.metrics = outcome.metrics;
      } catch (const InputError& e) {  // the scenario changed on disk since it was checked
        row.status = "bad input";
        row.error = e.what();
      } catch (const std::exception& e) {  // the work failed (e.g. memory): this run only, never the sweep
        row.status = "failed";
        row.failure = e.what();
      }
      if (progress) {
        const std::lock_guard<std::mutex> lock(progressMutex);
        progress(row);
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, options.jobs); ++j) {
    try {
      threads.emplace_back(worker);
    } catch (const std::system_error&) {  // the system has no more threads: fewer jobs run the runs
      break;
    }
  }
  worker();
  for (std::thread& t : threads) t.join();

  const bool allSucceeded =
      std::all_of(rows.begin(), rows.end(), [](const SweepRow& r) { return r.error.empty() && r.failure.empty(); });
  if (!allSucceeded && !options.writeFailed) {
    std::error_code ignored;
    std::filesystem::remove_all(staging, ignored);
    return rows;
  }
  ResultFiles table(staging);
  table.set("sweep.csv", sweepCsv(rows));
  table.set("sweep.json", sweepJson(rows));
  try {
    commitResultFiles(table);
  } catch (const WriteError&) {
    std::error_code ignored;
    std::filesystem::remove_all(staging, ignored);
    throw;
  }
  commitStagedEntries(staging, outputDirectory);
  return rows;
}

std::string sweepCsv(const std::vector<SweepRow>& rows) {
  std::ostringstream os;
  os.precision(10);
  if (!rows.empty())
    for (const auto& [key, value] : rows.front().overrides) os << key << ",";
  os << "status,converged,iterations,final_cost,wall_time,displacement_x,displacement_y,displacement_z,yaw_deg,"
        "lift_offs,slip_distance,loaded_slip_distance,sliding_fraction,longest_flight_steps,com_cop_deviation,"
        "max_penetration,max_cone_violation\n";
  for (const SweepRow& r : rows) {
    for (const auto& [key, value] : r.overrides) os << '"' << value << "\",";
    const PlanMetrics& m = r.metrics;
    const double sliding = m.loadedFootSteps > 0 ? double(m.slidingFootSteps) / m.loadedFootSteps : 0.0;
    os << r.status << "," << r.converged << "," << r.iterations << "," << r.finalCost << "," << r.wallTime << ","
       << m.baseDisplacement.x() << "," << m.baseDisplacement.y() << "," << m.baseDisplacement.z() << "," << m.baseYaw
       << "," << m.liftOffs.size() << "," << m.totalSlipDistance << "," << m.loadedSlipDistance << "," << sliding << ","
       << m.longestFlight << "," << m.comCopDeviation << "," << m.maxPenetration << "," << m.maxConeViolation << "\n";
  }
  return os.str();
}

std::string sweepJson(const std::vector<SweepRow>& rows) {
  using json = nlohmann::json;
  json out = json::array();
  for (const SweepRow& r : rows) {
    json o;
    for (const auto& [key, value] : r.overrides) o["set"][key] = value;
    o["label"] = r.label;
    o["status"] = r.status;
    if (!r.error.empty()) o["error"] = r.error;
    if (!r.failure.empty()) o["failure"] = r.failure;
    o["converged"] = r.converged;
    o["iterations"] = r.iterations;
    o["final_cost"] = r.finalCost;
    o["wall_time"] = r.wallTime;
    const PlanMetrics& m = r.metrics;
    o["base_displacement"] = {m.baseDisplacement.x(), m.baseDisplacement.y(), m.baseDisplacement.z()};
    o["base_yaw_deg"] = m.baseYaw;
    o["lift_offs"] = m.liftOffs.size();
    o["slip_distance"] = m.totalSlipDistance;
    o["loaded_slip_distance"] = m.loadedSlipDistance;
    o["sliding_fraction"] = m.loadedFootSteps > 0 ? double(m.slidingFootSteps) / m.loadedFootSteps : 0.0;
    o["longest_flight_steps"] = m.longestFlight;
    o["com_cop_deviation"] = m.comCopDeviation;
    o["max_penetration"] = m.maxPenetration;
    o["max_cone_violation"] = m.maxConeViolation;
    out.push_back(o);
  }
  return out.dump(2);
}

}  // namespace glissade
