// `glissade mpc`, run as the built binary: bad input exits 2 naming the file and key, and a short
// run on our own stepper writes mpc.json (plan.json layout plus the per-update record),
// plan.json (the first plan), summary.json and report.html.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_runner.hpp"

namespace {

namespace fs = std::filesystem;
using glissade::testing::CommandRun;
using glissade::testing::runGlissade;
using nlohmann::json;

const std::string kScenario = std::string(GLISSADE_SOURCE_DIR) + "/scenarios/push_recovery.yaml";

json readJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return json::parse(in);
}

class MpcCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = glissade::testing::scratchDirectory("glissade_mpc_cli"); }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path MpcCli::dir_;

TEST_F(MpcCli, BadInputExitsTwoNamingFileAndKey) {
  // Update period not a multiple of dt: the warm start shifts by whole knots.
  CommandRun run = runGlissade({"mpc", kScenario, "--set", "mpc.update_period=0.015", "--out", (dir_ / "a").string()});
  EXPECT_EQ(run.exitCode, 2) << run.output;
  EXPECT_NE(run.output.find("push_recovery.yaml"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("mpc.update_period"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("a multiple of dt"), std::string::npos) << run.output;

  run = runGlissade({"mpc", kScenario, "--set", "mpc.disturbances.0.force=[0, 1]", "--out", (dir_ / "b").string()});
  EXPECT_EQ(run.exitCode, 2) << run.output;
  EXPECT_NE(run.output.find("mpc.disturbances[0].force"), std::string::npos) << run.output;

  run = runGlissade({"mpc", kScenario, "--set", "costs.foot_heights=[{foot: LX, height: 0.1, weight: 1, windows: [[0, 0.1]]}]",
                     "--out", (dir_ / "c").string()});
  EXPECT_EQ(run.exitCode, 2) << run.output;
  EXPECT_NE(run.output.find("costs.foot_heights[0].foot"), std::string::npos) << run.output;

  run = runGlissade({"mpc", kScenario, "--engine", "bullet", "--out", (dir_ / "d").string()});
  EXPECT_EQ(run.exitCode, 2) << run.output;
  run = runGlissade({"mpc", (dir_ / "missing.yaml").string(), "--out", (dir_ / "e").string()});
  EXPECT_EQ(run.exitCode, 2) << run.output;
  EXPECT_NE(run.output.find("missing.yaml"), std::string::npos) << run.output;

  // Work past the documented limits (io/scenario.hpp) is bad input, never an overflow or a hang.
  const std::vector<std::pair<std::vector<std::string>, std::string>> limits = {
      {{"--set", "mpc.update_period=1e10"}, "mpc.update_period"},
      {{"--set", "mpc.duration=1e7"}, "mpc.duration"},
      {{"--set", "mpc.plant_rate=100000", "--set", "mpc.duration=1000"}, "control ticks"},
      {{"--duration", "1e7"}, "--duration"},
      {{"--threads", "10000"}, "--threads"},
  };
  for (const auto& [extra, message] : limits) {
    std::vector<std::string> args = {"mpc", kScenario, "--out", (dir_ / "f").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    run = runGlissade(args);
    EXPECT_EQ(run.exitCode, 2) << extra.front() << " " << extra.back() << "\n" << run.output;
    EXPECT_NE(run.output.find(message), std::string::npos) << run.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "f"));
  EXPECT_FALSE(fs::exists(dir_ / "a" / "mpc.json"));
}

TEST_F(MpcCli, ShortInternalRunWritesItsFilesAndTheReport) {
  const fs::path out = dir_ / "run";
  const CommandRun run = runGlissade({"mpc", kScenario, "--engine", "internal", "--duration", "0.1", "--threads", "1",
                                      "--every", "5", "--out", out.string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("did not fall"), std::string::npos) << run.output;
  const json m = readJson(out / "mpc.json");
  EXPECT_EQ(m["format"], "glissade-plan-2");
  EXPECT_EQ(m["knots"], 10);
  EXPECT_EQ(m["q"].size(), 11u);
  EXPECT_EQ(m["contact_forces"].size(), 10u);
  const json& u = m["mpc"];
  EXPECT_EQ(u["compute_ms"].size(), 10u);
  EXPECT_EQ(u["planned_contact_forces"].size(), 10u);
  EXPECT_EQ(u["planned_contact_forces"][0].size(), 4u);
  // Update 0 starts from the converged first plan; later updates take their one iteration.
  EXPECT_EQ(u["status"][0], "converged (expected decrease)");
  EXPECT_EQ(u["status"][5], "iteration limit");
  for (const json& c : u["cost"]) EXPECT_TRUE(c.is_number());
  const json s = readJson(out / "summary.json");
  EXPECT_EQ(s["engine"], "internal");
  EXPECT_EQ(s["updates"], 10);
  EXPECT_FALSE(s["fell"].get<bool>());
  EXPECT_TRUE(s["compute"]["time"]["median"].is_number());
  EXPECT_TRUE(s["compute"]["realtime_share"].is_number());
  EXPECT_TRUE(s["recovery"]["max_deviation"].is_number());
  EXPECT_EQ(s["contacts"].size(), 4u);
  // The first plan, in the plan.json layout over the scenario's horizon, and the report of both.
  const json p = readJson(out / "plan.json");
  EXPECT_EQ(p["format"], "glissade-plan-2");
  EXPECT_EQ(p["knots"], 50);
  EXPECT_TRUE(fs::is_regular_file(out / "report.html"));
  EXPECT_NE(run.output.find("report: "), std::string::npos) << run.output;
}

// A push of 100 times the robot's weight (the largest a scenario may give) throws it over: exit 1
// with the reason in one line (also with --quiet) and nothing written; with --write-failed the
// outputs up to the fall, finite.
TEST_F(MpcCli, AFallSaysSoInOneLineAndWritesOnlyWhenAsked) {
  const std::vector<std::string> args = {"mpc", kScenario, "--set", "mpc.disturbances=[{force: [0, 29000, 0], start: 0.05, duration: 0.1}]",
                                         "--duration", "0.3", "--threads", "1", "--quiet", "--out"};
  std::vector<std::string> quiet = args;
  quiet.push_back((dir_ / "thrown_quiet").string());
  const CommandRun nothing = runGlissade(quiet);
  EXPECT_EQ(nothing.exitCode, 1) << nothing.output;
  EXPECT_NE(nothing.output.find("error: " + kScenario + ": the robot fell at "), std::string::npos) << nothing.output;
  EXPECT_NE(nothing.output.find("nothing written to"), std::string::npos) << nothing.output;
  EXPECT_FALSE(fs::exists(dir_ / "thrown_quiet"));

  const fs::path out = dir_ / "thrown";
  std::vector<std::string> written = args;
  written.insert(written.end(), {out.string(), "--write-failed"});
  const CommandRun run = runGlissade(written);
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("; wrote " + out.string()), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(fs::current_path() / "MUJOCO_LOG.TXT"));
  const json s = readJson(out / "summary.json");
  EXPECT_TRUE(s["fell"].get<bool>());
  const json m = readJson(out / "mpc.json");
  for (const json& q : m["q"])
    for (const json& x : q) EXPECT_TRUE(x.is_number()) << x;
  EXPECT_TRUE(fs::is_regular_file(out / "report.html"));
}

}  // namespace
