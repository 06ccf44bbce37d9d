// `glissade optimize`, run as the built binary: a run that diverges exits 1 with its reason on
// stderr (also with --quiet) and leaves the previous outputs whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "command_runner.hpp"

namespace {

namespace fs = std::filesystem;

using glissade::testing::CommandRun;
using glissade::testing::runGlissade;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(OptimizeCli, ADivergedRunWritesNothingAndSaysWhy) {
  const fs::path dir = glissade::testing::scratchDirectory("glissade_optimize_cli");
  const std::string scenario = std::string(GLISSADE_SOURCE_DIR) + "/scenarios/emerging_gait.yaml";
  const CommandRun good = runGlissade({"optimize", scenario, "--set", "horizon=0.1", "--max-iterations", "2", "--out",
                                       dir.string(), "--quiet", "--no-report"});
  ASSERT_EQ(good.exitCode, 0) << good.output;
  const std::string plan = read(dir / "plan.json"), summary = read(dir / "summary.json");
  const CommandRun bad = runGlissade({"optimize", scenario, "--set", "horizon=0.1", "--set", "contact.c1=1e308", "--out",
                                      dir.string(), "--quiet"});
  EXPECT_EQ(bad.exitCode, 1) << bad.output;
  EXPECT_NE(bad.output.find("emerging_gait.yaml: solver: failed (initial rollout); nothing written to " + dir.string()),
            std::string::npos) << bad.output;
  EXPECT_EQ(read(dir / "plan.json"), plan);  // the previous run's outputs, whole
  EXPECT_EQ(read(dir / "summary.json"), summary);
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  fs::remove_all(dir);
}

}  // namespace
