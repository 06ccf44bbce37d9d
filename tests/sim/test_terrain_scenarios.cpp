// Acceptance (issue 14): ANYmal plans through terrain with no contact schedule and no foot
// placement, and the plan replays in MuJoCo on the same terrain (glissade track builds it from
// the plan's ground) without falling.
//   - scenarios/slope.yaml: 0.5 m up a 20 degree incline;
//   - scenarios/rough.yaml: 1 m across a heightfield of +-4 cm bumps.
// Each reaches its goal within 5% of the distance, with no cone violation, no penetration beyond
// the flat-ground scenarios' (at most 4.0 mm, docs/scenarios.md) and feet that lift off.
// Every run goes through the built command, as a user runs it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "command_runner.hpp"

namespace {

namespace fs = std::filesystem;
using glissade::testing::CommandRun;
using glissade::testing::runGlissade;

const fs::path kSource = GLISSADE_SOURCE_DIR;
constexpr double kFlatGroundPenetration = 4.0e-3;  // [m], the largest of the flat-ground scenarios

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  return nlohmann::json::parse(in);
}

struct TerrainCase {
  const char* scenario;
  double goal[3];  // base displacement of the goal [m]
  const char* feedback;
};

std::ostream& operator<<(std::ostream& os, const TerrainCase& c) { return os << c.scenario; }

class TerrainScenario : public ::testing::TestWithParam<TerrainCase> {};

TEST_P(TerrainScenario, ReachesItsGoalAndReplaysInMuJoCoOnTheSameTerrain) {
  const TerrainCase& c = GetParam();
  const fs::path dir = glissade::testing::scratchDirectory(std::string("glissade_terrain_") + c.scenario);
  const fs::path scenario = kSource / "scenarios" / (std::string(c.scenario) + ".yaml");
  const CommandRun optimize = runGlissade({"optimize", scenario.string(), "--out", dir.string(), "--quiet", "--no-report"});
  ASSERT_EQ(optimize.exitCode, 0) << optimize.output;
  const nlohmann::json summary = readJson(dir / "summary.json");
  ASSERT_FALSE(summary.is_null());
  const nlohmann::json& m = summary.at("metrics");
  double error2 = 0.0, goal2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double d = m.at("base_displacement").at(i).get<double>();
    error2 += (d - c.goal[i]) * (d - c.goal[i]);
    goal2 += c.goal[i] * c.goal[i];
  }
  const double error = std::sqrt(error2 / goal2);
  const double penetration = m.at("max_penetration").get<double>(), cone = m.at("max_cone_violation").get<double>();
  EXPECT_LT(error, 0.05) << c.scenario << ": " << m.at("base_displacement");
  EXPECT_LT(cone, 1e-6) << c.scenario;
  EXPECT_LT(penetration, kFlatGroundPenetration) << c.scenario;
  EXPECT_GE(m.at("lift_off_events").size(), 4u) << c.scenario;
  // The plan records the terrain, and the replay runs on it.
  const nlohmann::json plan = readJson(dir / "plan.json");
  ASSERT_EQ(plan.at("ground").at("type"), "terrain");
  const CommandRun track = runGlissade({"track", (dir / "plan.json").string(), "--feedback", c.feedback, "--out", dir.string()});
  std::printf("%s", track.output.c_str());
  EXPECT_EQ(track.exitCode, 0) << track.output;
  const nlohmann::json tracking = readJson(dir / "tracking.json");
  ASSERT_FALSE(tracking.is_null()) << track.output;
  EXPECT_EQ(tracking.at("fell"), false) << c.scenario << ": the replay fell";
  EXPECT_EQ(tracking.at("diverged"), false) << c.scenario;
  std::printf("%s: goal error %.2f%%, penetration %.2f mm, cone violation %.1e, %zu lift-offs; MuJoCo (%s): "
              "displacement error %.2f%%\n",
              c.scenario, 100.0 * error, 1e3 * penetration, cone, m.at("lift_off_events").size(), c.feedback,
              tracking.at("task").at("relative_error").is_null()
                  ? -1.0
                  : 100.0 * tracking.at("task").at("relative_error").get<double>());
  if (!HasFailure()) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Anymal, TerrainScenario,
                         ::testing::Values(TerrainCase{"slope", {0.46984631, 0.0, 0.17101007}, "joint_pd"},
                                           TerrainCase{"rough", {1.0, 0.0, 0.0}, "joint_pd"}),
                         [](const ::testing::TestParamInfo<TerrainCase>& info) { return std::string(info.param.scenario); });

}  // namespace
