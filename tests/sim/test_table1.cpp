// Table I of the paper: each motion optimized (`glissade optimize scenarios/<name>.yaml`) and
// executed open loop in MuJoCo (`glissade track`, default controller). A replay that falls, or
// whose task error is not below the paper's simulation row (issue 6: beat every one), fails the
// test; the relative errors are printed next to the paper's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_runner.hpp"

namespace {

namespace fs = std::filesystem;
using glissade::testing::CommandRun;
using glissade::testing::runGlissade;

struct Motion {
  const char* scenario;  ///< scenarios/<scenario>.yaml
  const char* label;     ///< Table I column
  double paperSim;       ///< the paper's simulation row [%]
};

const Motion kMotions[] = {
    {"hinted_trot", "hinted gait", 4.82},
    {"emerging_gait", "emerging gait", 20.4},
    {"skate", "slippery skate", 15.5},
    {"locked_haa_arc", "locked HAA turn", 4.23},
};

class TableI : public ::testing::TestWithParam<Motion> {
 protected:
  static void TearDownTestSuite() {
    if (rows().empty()) return;
    std::printf("\nTable I (simulation), relative error of the task measure:\n%-16s %-12s %12s %12s %8s %8s\n", "motion",
                "metric", "planned", "executed", "ours", "paper");
    for (const auto& [index, row] : rows()) std::printf("%s\n", row.c_str());
  }
  static std::map<int, std::string>& rows() {
    static std::map<int, std::string> r;
    return r;
  }
};

TEST_P(TableI, OptimizedAndExecutedWithoutFalling) {
  const Motion& motion = GetParam();
  const fs::path scenario = fs::path(GLISSADE_SOURCE_DIR) / "scenarios" / (std::string(motion.scenario) + ".yaml");
  ASSERT_TRUE(fs::exists(scenario)) << scenario;
  const fs::path dir = glissade::testing::scratchDirectory("glissade_table1_" + std::string(motion.scenario));
  const CommandRun optimize = runGlissade({"optimize", scenario.string(), "--out", dir.string(), "--quiet"});
  ASSERT_EQ(optimize.exitCode, 0) << optimize.output;
  const CommandRun track = runGlissade({"track", (dir / "plan.json").string(), "--out", dir.string()});
  std::printf("%s", track.output.c_str());
  ASSERT_NE(track.exitCode, 2) << track.output;
  std::ifstream in(dir / "tracking.json");
  ASSERT_TRUE(in) << (dir / "tracking.json");
  const nlohmann::json t = nlohmann::json::parse(in);
  EXPECT_EQ(t.at("fell"), false) << motion.scenario << ": the replay fell";
  EXPECT_EQ(t.at("diverged"), false) << motion.scenario << ": the simulation broke down";
  EXPECT_EQ(track.exitCode, 0) << track.output;
  const nlohmann::json& task = t.at("task");
  char row[256];
  const std::string unit = task.at("unit");
  char error[32] = "n/a";
  const bool measured = !task.at("relative_error").is_null();
  EXPECT_TRUE(measured) << motion.scenario << ": the planned task measure is zero";
  if (measured) {
    const double percent = 100.0 * task.at("relative_error").get<double>();
    std::snprintf(error, sizeof error, "%.2f%%", percent);
    EXPECT_LT(percent, motion.paperSim) << motion.scenario << ": the paper's simulation row is not beaten";
  }
  std::snprintf(row, sizeof row, "%-16s %-12s %8.3f %-3s %8.3f %-3s %8s %7.2f%%", motion.label,
                task.at("metric").get<std::string>().c_str(), task.at("planned").get<double>(), unit.c_str(),
                task.at("executed").get<double>(), unit.c_str(), error, motion.paperSim);
  const auto index = std::find_if(std::begin(kMotions), std::end(kMotions),
                                  [&](const Motion& m) { return std::string(m.scenario) == motion.scenario; });
  rows()[static_cast<int>(index - std::begin(kMotions))] = row;
  RecordProperty("relative_error", error);
  if (!HasFailure()) fs::remove_all(dir);  // kept for inspection when the motion failed
}

INSTANTIATE_TEST_SUITE_P(Motions, TableI, ::testing::ValuesIn(kMotions),
                         [](const ::testing::TestParamInfo<Motion>& info) { return std::string(info.param.scenario); });

}  // namespace

// Issue 6: a 14-step trot (scenarios/trot_14_steps.yaml, the hinted-trot cost over 6 s) executed
// open loop in MuJoCo without falling, and with its feedback policy within 5% of its displacement. A step is a lift-off (>= 3 cm clearance) of both feet of
// a diagonal pair at overlapping times; the pairs must alternate.
TEST(LongWalk, FourteenStepTrotRunsOpenLoopInMujocoWithoutFalling) {
  const fs::path scenario = fs::path(GLISSADE_SOURCE_DIR) / "scenarios" / "trot_14_steps.yaml";
  const fs::path dir = glissade::testing::scratchDirectory("glissade_trot_14_steps");
  const CommandRun optimize = runGlissade({"optimize", scenario.string(), "--out", dir.string(), "--quiet", "--no-report"});
  ASSERT_EQ(optimize.exitCode, 0) << optimize.output;
  std::ifstream summaryFile(dir / "summary.json");
  const nlohmann::json events = nlohmann::json::parse(summaryFile).at("metrics").at("lift_off_events");
  struct Step {
    double start, end;
    int pair;  // 0: LF + RH, 1: RF + LH
  };
  std::vector<Step> steps;
  const std::pair<const char*, const char*> pairs[] = {{"LF", "RH"}, {"RF", "LH"}};
  for (int p = 0; p < 2; ++p)
    for (const nlohmann::json& a : events) {
      if (a.at("contact") != pairs[p].first || a.at("clearance").get<double>() < 0.03) continue;
      const double start = a.at("start"), end = a.at("end");
      for (const nlohmann::json& b : events)
        if (b.at("contact") == pairs[p].second && b.at("clearance").get<double>() >= 0.03 &&
            b.at("start").get<double>() < end && start < b.at("end").get<double>()) {
          steps.push_back({start, end, p});
          break;
        }
    }
  std::sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.start < b.start; });
  EXPECT_GE(steps.size(), 14u) << "diagonal-pair steps in the plan";
  for (std::size_t i = 1; i < steps.size(); ++i)
    EXPECT_NE(steps[i].pair, steps[i - 1].pair) << "steps at " << steps[i - 1].start << " and " << steps[i].start
                                                << " s are made by the same pair";
  const CommandRun track = runGlissade({"track", (dir / "plan.json").string(), "--out", dir.string()});
  std::printf("%s", track.output.c_str());
  EXPECT_EQ(track.exitCode, 0) << "the 14-step trot fell in MuJoCo:\n" << track.output;
  // Executed with the plan's own feedback policy (issue: walking under MPC, plans executed with
  // their policy): the displacement within 5% of the plan's (the joint PD above ends 49-51% short,
  // depending on round-off).
  const fs::path policyDir = dir / "policy";
  const CommandRun policy =
      runGlissade({"track", (dir / "plan.json").string(), "--feedback", "policy", "--out", policyDir.string()});
  std::printf("%s", policy.output.c_str());
  EXPECT_EQ(policy.exitCode, 0) << "the 14-step trot fell in MuJoCo with its policy:\n" << policy.output;
  std::ifstream trackingFile(policyDir / "tracking.json");
  ASSERT_TRUE(trackingFile) << policy.output;
  const nlohmann::json tracking = nlohmann::json::parse(trackingFile);
  EXPECT_EQ(tracking.at("feedback"), "policy");
  EXPECT_LE(tracking.at("task").at("relative_error").get<double>(), 0.05) << policy.output;
  if (!HasFailure()) fs::remove_all(dir);
}
