// Any robot (docs/models.md): one scenario file per task serves every shipped robot of its kind.
//   - scenarios/quadruped_gait.yaml (the emerging gait, goal one leg length ahead in 2 s) on each
//     shipped quadruped: the base within 5% of the goal, feet lifting off, no cone violation, and
//     the plan replayed in MuJoCo with the derived tracking gains without falling (its Table I-style
//     error printed);
//   - scenarios/stand.yaml on mass-scaled copies of ANYmal of 1 kg and 100 kg (made here): the
//     solve succeeds, the base stays within 1 cm of where it started, and the replay stands;
//   - the humanoid standing (stand.yaml) and squatting 10 cm (humanoid_squat.yaml) on four-corner
//     soles, Bolt balancing on point feet and shifting its base 5 cm sideways (bolt_side_shift.yaml),
//     each replayed in MuJoCo with the plan's feedback policy without falling;
//   - Bolt stepping (bolt_step.yaml): its right foot lifts 3 cm once and is set down, the left foot
//     stays down, in the plan and in its MuJoCo policy replay.
// Every run goes through the built command, as a user runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command_runner.hpp"
#include "scaled_robot.hpp"

namespace {

namespace fs = std::filesystem;
using glissade::testing::CommandRun;
using glissade::testing::runGlissade;

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  return nlohmann::json::parse(in);
}

const fs::path kSource = GLISSADE_SOURCE_DIR;

// Optimizes `scenario` on `robot` into dir, then replays it in MuJoCo with `feedback` (joint_pd or
// policy); returns the summary and the tracking report (null on failure, with the test failed).
std::pair<nlohmann::json, nlohmann::json> optimizeAndTrack(const fs::path& scenario, const fs::path& robot,
                                                          const fs::path& dir, const std::string& feedback = "joint_pd") {
  const CommandRun optimize = runGlissade({"optimize", scenario.string(), "--set", "robot=" + robot.string(), "--out",
                                           dir.string(), "--quiet", "--no-report"});
  EXPECT_EQ(optimize.exitCode, 0) << optimize.output;
  if (optimize.exitCode != 0) return {};
  const CommandRun track = runGlissade({"track", (dir / "plan.json").string(), "--robot", robot.string(), "--feedback",
                                        feedback, "--out", dir.string()});
  std::printf("%s", track.output.c_str());
  EXPECT_NE(track.exitCode, 2) << track.output;
  nlohmann::json tracking = readJson(dir / "tracking.json");
  EXPECT_FALSE(tracking.is_null()) << track.output;
  if (!tracking.is_null()) {
    EXPECT_EQ(tracking.at("fell"), false) << robot << ": the replay fell";
    EXPECT_EQ(tracking.at("diverged"), false) << robot << ": the simulation broke down";
  }
  return {readJson(dir / "summary.json"), tracking};
}

class QuadrupedGait : public ::testing::TestWithParam<const char*> {};

TEST_P(QuadrupedGait, ReachesOneLegLengthAheadLiftingItsFeetAndReplaysStanding) {
  const fs::path robot = kSource / "models" / GetParam() / (std::string(GetParam()) + ".yaml");
  ASSERT_TRUE(fs::exists(robot)) << robot;
  const fs::path dir = glissade::testing::scratchDirectory(std::string("glissade_any_robot_") + GetParam());
  const auto [summary, tracking] = optimizeAndTrack(kSource / "scenarios" / "quadruped_gait.yaml", robot, dir);
  ASSERT_FALSE(summary.is_null());
  const nlohmann::json& m = summary.at("metrics");
  // The goal: one leg length, the nominal base height of the robot YAML.
  const double leg = readJson(dir / "plan.json").at("q").at(0).at(2).get<double>();
  const double dx = m.at("base_displacement").at(0).get<double>();
  EXPECT_LT(std::abs(dx - leg) / leg, 0.05) << GetParam() << ": " << dx << " m of " << leg;
  EXPECT_GE(m.at("lift_off_events").size(), 2u) << GetParam();
  EXPECT_LT(m.at("max_cone_violation").get<double>(), 1e-6) << GetParam();
  // With the weights in robot units every replay stays close to its plan (at most 2.1% measured).
  if (!tracking.is_null()) {
    EXPECT_LT(tracking.at("task").at("relative_error").get<double>(), 0.05) << GetParam();
  }
  if (!tracking.is_null() && !tracking.at("task").at("relative_error").is_null())
    std::printf("%s: Table I-style displacement error %.2f%% (%s after %d iterations)\n", GetParam(),
                100.0 * tracking.at("task").at("relative_error").get<double>(),
                summary.at("status").get<std::string>().c_str(), summary.at("iterations").get<int>());
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Shipped, QuadrupedGait, ::testing::Values("anymal", "solo12", "quadruped13"),
                         [](const ::testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

class ScaledStand : public ::testing::TestWithParam<double> {};

TEST_P(ScaledStand, StandsWithTheSameFile) {
  const double mass = GetParam();
  const fs::path dir = glissade::testing::scratchDirectory("glissade_scaled_stand_" + std::to_string(int(mass)));
  const fs::path robot =
      glissade::testing::writeMassScaledRobot(kSource / "models" / "anymal" / "anymal.yaml", mass / 30.475408758, dir);
  const auto [summary, tracking] = optimizeAndTrack(kSource / "scenarios" / "stand.yaml", robot, dir / "out");
  ASSERT_FALSE(summary.is_null());
  EXPECT_NE(summary.at("status").get<std::string>().rfind("failed", 0), 0u) << summary.at("status");
  const nlohmann::json& d = summary.at("metrics").at("base_displacement");
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(d.at(i).get<double>()), 0.01) << mass << " kg, axis " << i;
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(OneAndOneHundredKilograms, ScaledStand, ::testing::Values(1.0, 100.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return std::to_string(static_cast<int>(info.param)) + "kg";
                         });


// The base positions of a trajectory file (plan.json layout): knot by knot.
std::vector<std::array<double, 3>> basePositions(const fs::path& file) {
  std::vector<std::array<double, 3>> out;
  const nlohmann::json plan = readJson(file);
  if (plan.is_null()) return out;
  for (const nlohmann::json& q : plan.at("q")) out.push_back({q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>()});
  return out;
}

// The largest change of base coordinate `axis` from the start (signed: the extreme).
double extremeShift(const std::vector<std::array<double, 3>>& p, int axis) {
  double extreme = 0.0;
  for (const auto& x : p)
    if (std::abs(x[axis] - p.front()[axis]) > std::abs(extreme)) extreme = x[axis] - p.front()[axis];
  return extreme;
}

// Steps (of the N in the plan) in which at least one contact point is open.
int stepsWithAnOpenContact(const fs::path& plan) {
  int open = 0;
  for (const nlohmann::json& row : readJson(plan).at("contact"))
    open += std::any_of(row.begin(), row.end(), [](const nlohmann::json& m) { return m == "open"; });
  return open;
}

// The plan in dir (plan.json) moves its base along `axis` to `target` from the start (signed,
// within `tolerance`) and back to within `back`; its MuJoCo execution (trajectory.json) goes as
// far within 10% and comes back to within 1 cm. Prints the four figures.
void checkExcursionAndReturn(const fs::path& dir, const char* what, int axis, double target, double tolerance,
                             double back) {
  const auto planned = basePositions(dir / "plan.json"), executed = basePositions(dir / "trajectory.json");
  ASSERT_FALSE(planned.empty());
  ASSERT_FALSE(executed.empty());
  const double reach = extremeShift(planned, axis), executedReach = extremeShift(executed, axis);
  const double end = planned.back()[axis] - planned.front()[axis], executedEnd = executed.back()[axis] - executed.front()[axis];
  std::printf("%s: planned %.2f cm, executed in MuJoCo %.2f cm; back to %.2f cm (plan), %.2f cm (MuJoCo)\n", what,
              100 * reach, 100 * executedReach, 100 * end, 100 * executedEnd);
  EXPECT_NEAR(reach, target, tolerance) << what << " [m]";
  EXPECT_LT(std::abs(end), back) << what << " [m]: back";
  EXPECT_NEAR(executedReach, reach, 0.1 * std::abs(reach)) << what << " [m]";
  EXPECT_LT(std::abs(executedEnd), 0.01) << what << " [m]";
}

const fs::path kHumanoid = kSource / "models" / "humanoid" / "humanoid.yaml";

// The humanoid stands 2 s on its flat soles (stand.yaml, the balance guess) with all eight sole
// corners loaded, and its policy replay in MuJoCo stands too.
TEST(HumanoidMotion, StandsTwoSecondsOnFourCornerSoles) {
  const fs::path dir = glissade::testing::scratchDirectory("glissade_humanoid_stand");
  const auto [summary, tracking] = optimizeAndTrack(kSource / "scenarios" / "stand.yaml", kHumanoid, dir, "policy");
  ASSERT_FALSE(summary.is_null());
  EXPECT_TRUE(summary.at("converged").get<bool>()) << summary.at("status");
  const nlohmann::json& m = summary.at("metrics");
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(m.at("base_displacement").at(i).get<double>()), 0.01) << "axis " << i;
  EXPECT_EQ(stepsWithAnOpenContact(dir / "plan.json"), 0) << "every sole corner carries load at every step";
  EXPECT_LT(m.at("max_cone_violation").get<double>(), 1e-6);
  if (!tracking.is_null()) {
    EXPECT_LT(tracking.at("base").at("max_tilt_deg").get<double>(), 5.0);
  }
  if (!HasFailure()) fs::remove_all(dir);
}

// The humanoid squats 10 cm and stands up again (humanoid_squat.yaml) on flat soles, and the plan
// replays in MuJoCo with its policy without falling, squatting as deep.
TEST(HumanoidMotion, SquatsTenCentimetresAndBack) {
  const fs::path dir = glissade::testing::scratchDirectory("glissade_humanoid_squat");
  const auto [summary, tracking] = optimizeAndTrack(kSource / "scenarios" / "humanoid_squat.yaml", kHumanoid, dir, "policy");
  ASSERT_FALSE(summary.is_null());
  EXPECT_TRUE(summary.at("converged").get<bool>()) << summary.at("status");
  checkExcursionAndReturn(dir, "humanoid squat", 2, -0.10, 0.005, 0.01);
  EXPECT_EQ(stepsWithAnOpenContact(dir / "plan.json"), 0) << "the soles stay flat on the ground";
  EXPECT_LT(summary.at("metrics").at("max_cone_violation").get<double>(), 1e-6);
  if (!HasFailure()) fs::remove_all(dir);
}

const fs::path kBolt = kSource / "models" / "bolt" / "bolt.yaml";

// Replays the plan in dir with the joint PD and prints whether Bolt stands: the joint PD has no
// base feedback, which a point-footed biped (an inverted pendulum) needs, so it is not required.
void printJointPdReplay(const fs::path& dir, const char* what) {
  const CommandRun pd = runGlissade({"track", (dir / "plan.json").string(), "--out", (dir / "pd").string(), "--quiet"});
  std::printf("%s with the joint PD: %s\n", what, pd.exitCode == 0 ? "stands" : "falls");
  EXPECT_NE(pd.exitCode, 2) << pd.output;
}

// Bolt, point-footed, balances on its two feet, shifts its base 5 cm to its left and back
// (bolt_side_shift.yaml), and the plan replays in MuJoCo with its policy without falling. The
// joint PD replay is printed, not required.
TEST(BoltMotion, BalancesAndShiftsItsBaseFiveCentimetresSidewaysAndBack) {
  const fs::path dir = glissade::testing::scratchDirectory("glissade_bolt_side_shift");
  const auto [summary, tracking] = optimizeAndTrack(kSource / "scenarios" / "bolt_side_shift.yaml", kBolt, dir, "policy");
  ASSERT_FALSE(summary.is_null());
  EXPECT_TRUE(summary.at("converged").get<bool>()) << summary.at("status");
  checkExcursionAndReturn(dir, "bolt side shift", 1, 0.05, 0.0025, 0.005);
  EXPECT_LT(summary.at("metrics").at("max_cone_violation").get<double>(), 1e-6);
  printJointPdReplay(dir, "bolt side shift");
  if (!HasFailure()) fs::remove_all(dir);
}

// Per contact point of a trajectory file (plan.json layout): the heights [m] of its sphere
// centre, knot by knot.
std::vector<std::vector<double>> contactHeights(const fs::path& file) {
  std::vector<std::vector<double>> out;
  const nlohmann::json plan = readJson(file);
  if (plan.is_null()) return out;
  for (const nlohmann::json& knot : plan.at("contact_positions")) {
    out.resize(knot.size());
    for (std::size_t c = 0; c < knot.size(); ++c) out[c].push_back(knot.at(c).at(2).get<double>());
  }
  return out;
}

// Bolt takes one step (bolt_step.yaml): the plan lifts the right foot once, 3 cm, over the cost's
// window and sets it down, the left foot never lifts, and the base ends within 1 cm of its start.
// The MuJoCo replay with the plan's policy does not fall and takes the same step: the right foot
// rises at least 2.5 cm and is back on the ground at the end, the left foot stays within 5 mm of
// it. The joint PD replay is printed, not required.
TEST(BoltMotion, StepsItsRightFootThreeCentimetresUpAndDownInThePlanAndInMujoco) {
  const fs::path dir = glissade::testing::scratchDirectory("glissade_bolt_step");
  const auto [summary, tracking] = optimizeAndTrack(kSource / "scenarios" / "bolt_step.yaml", kBolt, dir, "policy");
  ASSERT_FALSE(summary.is_null());
  EXPECT_TRUE(summary.at("converged").get<bool>()) << summary.at("status");
  const nlohmann::json& m = summary.at("metrics");
  const nlohmann::json& lifts = m.at("lift_off_events");
  ASSERT_EQ(lifts.size(), 1u) << lifts.dump();
  EXPECT_EQ(lifts.at(0).at("contact"), "FR");
  EXPECT_NEAR(lifts.at(0).at("clearance").get<double>(), 0.03, 0.003) << "m";
  EXPECT_NEAR(lifts.at(0).at("start").get<double>(), 0.9, 0.05) << "s";
  EXPECT_NEAR(lifts.at(0).at("end").get<double>(), 1.05, 0.05) << "s";
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(m.at("base_displacement").at(i).get<double>()), 0.01) << "axis " << i;
  EXPECT_LT(m.at("max_cone_violation").get<double>(), 1e-6);

  const std::vector<std::vector<double>> executed = contactHeights(dir / "trajectory.json");
  ASSERT_EQ(executed.size(), 2u);  // FL, FR in the robot file's order
  const double left = *std::max_element(executed[0].begin(), executed[0].end());
  const double right = *std::max_element(executed[1].begin(), executed[1].end());
  std::printf("bolt step in MuJoCo: right foot up %.1f mm, back to %.2f mm; left foot at most %.2f mm up\n",
              1e3 * right, 1e3 * executed[1].back(), 1e3 * left);
  EXPECT_GE(right, 0.025) << "m";
  EXPECT_LT(executed[1].back(), 0.002) << "m: set down";
  EXPECT_LT(left, 0.005) << "m";
  printJointPdReplay(dir, "bolt step");
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
