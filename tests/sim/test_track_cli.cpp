// `glissade track`, run as the built binary on a plan that `glissade optimize` makes from
// tests/sim/data/short_walk.yaml: exit codes (0 ok, 1 fell, 2 bad input), the JSON outputs, and
// the internal replay with zero gains reproducing the plan.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "command_runner.hpp"

namespace {

namespace fs = std::filesystem;
using glissade::testing::CommandRun;
using glissade::testing::runGlissade;
using nlohmann::json;

json readJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return json::parse(in);
}

class TrackCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = glissade::testing::scratchDirectory("glissade_track_cli");
    const std::string scenario = std::string(GLISSADE_SOURCE_DIR) + "/tests/sim/data/short_walk.yaml";
    const CommandRun run = runGlissade({"optimize", scenario, "--out", (dir_ / "plan").string(), "--quiet"});
    ASSERT_EQ(run.exitCode, 0) << run.output;
    plan_ = (dir_ / "plan" / "plan.json").string();
    std::ofstream(dir_ / "zero.yaml") << "kp: 0\nkd: 0\n";
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::string file(const std::string& name, const std::string& content) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << content;
    return path.string();
  }
  static std::string out(const std::string& name) { return (dir_ / name).string(); }

  static fs::path dir_;
  static std::string plan_;
};

fs::path TrackCli::dir_;
std::string TrackCli::plan_;

TEST_F(TrackCli, InternalEngineWithZeroGainsReproducesThePlan) {
  const CommandRun run =
      runGlissade({"track", plan_, "--engine", "internal", "--gains", (dir_ / "zero.yaml").string(), "--out", out("internal")});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const json plan = readJson(plan_), executed = readJson(out("internal") + "/trajectory.json");
  ASSERT_EQ(executed.at("knots"), plan.at("knots"));
  for (const char* key : {"q", "v", "u", "contact_positions", "gaps"})
    EXPECT_EQ(executed.at(key), plan.at(key)) << key;  // bit for bit, through the JSON text
  const json tracking = readJson(out("internal") + "/tracking.json");
  EXPECT_EQ(tracking.at("engine"), "internal");
  EXPECT_EQ(tracking.at("control_rate"), 100.0);
  EXPECT_EQ(tracking.at("task").at("relative_error"), 0.0);
  EXPECT_EQ(tracking.at("joint_tracking").at("overall").at("max"), 0.0);
}

TEST_F(TrackCli, MujocoEngineWritesTrackingAndTrajectory) {
  const CommandRun run = runGlissade({"track", plan_, "--out", out("mujoco")});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  for (const char* text : {"forward displacement", "relative error", "joint error", "did not fall", "tracking.json"})
    EXPECT_NE(run.output.find(text), std::string::npos) << text << "\n" << run.output;
  const json t = readJson(out("mujoco") + "/tracking.json");
  for (const char* key : {"format", "plan", "scenario", "robot", "engine", "mujoco_version", "control_rate", "timestep",
                          "loops", "duration", "gains", "completed", "fell", "diverged", "fall", "base", "task",
                          "joint_tracking", "contact_forces", "saturated_fraction"})
    EXPECT_TRUE(t.contains(key)) << key;
  EXPECT_EQ(t.at("format"), "glissade-tracking-1");
  EXPECT_EQ(t.at("engine"), "mujoco");
  EXPECT_EQ(t.at("scenario"), "short_walk");
  EXPECT_EQ(t.at("control_rate"), 400.0);
  EXPECT_EQ(t.at("completed"), true);
  EXPECT_EQ(t.at("fell"), false);
  EXPECT_TRUE(t.at("fall").is_null());
  const json& task = t.at("task");
  EXPECT_EQ(task.at("metric"), "displacement");
  EXPECT_EQ(task.at("forced"), false);
  EXPECT_EQ(task.at("unit"), "m");
  EXPECT_GT(task.at("planned").get<double>(), 0.01);
  EXPECT_LT(task.at("relative_error").get<double>(), 0.5);
  EXPECT_EQ(task.at("loops").size(), 1u);
  const json& joints = t.at("joint_tracking");
  EXPECT_EQ(joints.at("joints").size(), 12u);
  for (const char* key : {"samples", "mean", "rms", "p25", "median", "p75", "p95", "max"})
    EXPECT_TRUE(joints.at("overall").contains(key)) << key;
  EXPECT_LE(joints.at("overall").at("median").get<double>(), joints.at("overall").at("p95").get<double>());
  EXPECT_LE(joints.at("overall").at("p95").get<double>(), joints.at("overall").at("max").get<double>());
  for (const char* foot : {"LF", "LH", "RF", "RH"}) {
    const json& f = t.at("contact_forces").at("contacts").at(foot);
    for (const char* key : {"rms_error", "correlation", "planned_mean", "executed_mean", "planned_peak", "executed_peak",
                            "contact_agreement", "planned_at_distance"})
      EXPECT_TRUE(f.contains(key)) << foot << " " << key;
  }
  const json plan = readJson(plan_), executed = readJson(out("mujoco") + "/trajectory.json");
  EXPECT_EQ(executed.at("format"), "glissade-plan-2");
  EXPECT_EQ(executed.at("knots"), plan.at("knots"));
  for (const char* key : {"time", "q", "v", "u", "control", "body_positions", "contact_positions", "contact_forces",
                          "contact_velocities", "contact_normals", "gaps", "contact"})
    EXPECT_EQ(executed.at(key).size(), plan.at(key).size()) << key;
}

TEST_F(TrackCli, ForcedMetricAndLoops) {
  const CommandRun run = runGlissade({"track", plan_, "--metric", "yaw", "--loops", "2", "--rate", "200", "--out", out("loops")});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const json t = readJson(out("loops") + "/tracking.json");
  EXPECT_EQ(t.at("control_rate"), 200.0);
  EXPECT_EQ(t.at("loops"), 2);
  EXPECT_EQ(t.at("task").at("metric"), "yaw");
  EXPECT_EQ(t.at("task").at("forced"), true);
  EXPECT_EQ(t.at("task").at("unit"), "deg");
  EXPECT_EQ(t.at("task").at("loops").size(), 2u);
  EXPECT_TRUE(t.at("task").contains("executed_circle"));
  const json executed = readJson(out("loops") + "/trajectory.json");
  EXPECT_EQ(executed.at("knots"), 2 * readJson(plan_).at("knots").get<int>());
}

// A fall is a failure of the run: exit 1 with the reason in one line on stderr (also with
// --quiet) and nothing written, unless --write-failed asks for the run's files.
TEST_F(TrackCli, FallExitsOne) {
  json plan = readJson(plan_);
  for (json& u : plan.at("u"))
    for (json& x : u) x = 0.0;
  const std::string limp = file("limp.json", plan.dump());
  const CommandRun run = runGlissade({"track", limp, "--gains", (dir_ / "zero.yaml").string(), "--out", out("limp"), "--write-failed"});
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("FELL"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(base height); wrote " + out("limp")), std::string::npos) << run.output;
  const json t = readJson(out("limp") + "/tracking.json");
  EXPECT_EQ(t.at("fell"), true);
  EXPECT_EQ(t.at("completed"), false);
  EXPECT_EQ(t.at("fall").at("reason"), "base height");
  EXPECT_TRUE(fs::exists(out("limp") + "/trajectory.json"));

  const CommandRun quiet = runGlissade({"track", limp, "--gains", (dir_ / "zero.yaml").string(), "--out", out("limp_quiet"), "--quiet"});
  EXPECT_EQ(quiet.exitCode, 1) << quiet.output;
  EXPECT_NE(quiet.output.find("error: " + limp + ": the robot fell at "), std::string::npos) << quiet.output;
  EXPECT_NE(quiet.output.find("(base height); nothing written to " + out("limp_quiet")), std::string::npos) << quiet.output;
  EXPECT_FALSE(fs::exists(out("limp_quiet")));
}

TEST_F(TrackCli, BadInputExitsTwo) {
  const std::string hopper = std::string(GLISSADE_SOURCE_DIR) + "/models/hopper/hopper.yaml";
  const std::string malformed = file("malformed.json", "{\"format\": \"glissade-plan-2\", ");
  const std::string notPlan = file("not_plan.json", "{\"format\": \"something else\"}");
  json plan = readJson(plan_);
  plan.at("q").at(3).erase(0);
  const std::string shortRow = file("short_row.json", plan.dump());
  plan = readJson(plan_);
  plan["robot"]["file"] = "no/such/robot.yaml";
  const std::string noRobot = file("no_robot.json", plan.dump());
  const std::string negative = file("negative.yaml", "kp: -5\n");
  const std::string unknownKey = file("unknown.yaml", "kp: 100\nki: 1\n");
  const std::string noJoint = file("no_joint.yaml", "kd: {XX_KFE: 1}\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"track", out("missing.json"), "--out", out("bad")}, "missing.json"},
      {{"track", malformed, "--out", out("bad")}, "valid JSON"},
      {{"track", notPlan, "--out", out("bad")}, "format"},
      {{"track", shortRow, "--out", out("bad")}, "q[3]"},
      {{"track", noRobot, "--out", out("bad")}, "robot.yaml"},
      {{"track", plan_, "--robot", hopper, "--out", out("bad")}, "robot 'hopper'"},
      {{"track", plan_, "--engine", "bullet", "--out", out("bad")}, "--engine"},
      {{"track", plan_, "--rate", "150", "--out", out("bad")}, "--rate"},
      {{"track", plan_, "--rate", "0", "--out", out("bad")}, "--rate"},
      {{"track", plan_, "--rate", "1e8", "--out", out("bad")}, "--rate"},           // past the plant-rate limit
      {{"track", plan_, "--rate", "100000", "--loops", "1000", "--out", out("bad")}, "control ticks"},  // too much work
      {{"track", plan_, "--engine", "internal", "--rate", "400", "--out", out("bad")}, "--rate"},
      {{"track", plan_, "--gains", out("none.yaml"), "--out", out("bad")}, "none.yaml"},
      {{"track", plan_, "--gains", negative, "--out", out("bad")}, "kp"},
      {{"track", plan_, "--gains", unknownKey, "--out", out("bad")}, "ki"},
      {{"track", plan_, "--gains", noJoint, "--out", out("bad")}, "XX_KFE"},
      {{"track", plan_, "--loops", "0", "--out", out("bad")}, "--loops"},
      {{"track", plan_, "--metric", "speed", "--out", out("bad")}, "--metric"},
      {{"track", plan_}, "--out"},
      {{"track", plan_, "--out", ""}, "the path is empty"},
      {{"track", plan_, "--out", plan_}, "exists and is not a directory"},
  };
  for (const auto& [args, message] : cases) {
    const CommandRun run = runGlissade(args);
    std::string line;
    for (const std::string& a : args) line += a + " ";
    EXPECT_EQ(run.exitCode, 2) << line << "\n" << run.output;
    EXPECT_NE(run.output.find(message), std::string::npos) << line << "\nexpected '" << message << "' in\n" << run.output;
  }
  EXPECT_FALSE(fs::exists(out("bad")));
}

}  // namespace
