// `glissade bench`, run as the built binary: a tiny horizon and one timed iteration, then the
// fields of the JSON file. A build with assertions must refuse to report timings (exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "command_runner.hpp"

namespace {

namespace fs = std::filesystem;

using glissade::testing::CommandRun;
using glissade::testing::runGlissade;

class BenchCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = glissade::testing::scratchDirectory("glissade_bench_cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(BenchCli, TinyHorizonWritesEveryField) {
  const std::string json = (dir_ / "bench.json").string();
  const std::string robot = std::string(GLISSADE_SOURCE_DIR) + "/models/anymal/anymal.yaml";
  const CommandRun run = runGlissade(
      {"bench", "--robot", robot, "--horizons", "0.05", "--threads", "1,2", "--iterations", "1", "--json", json});
#ifndef NDEBUG
  EXPECT_EQ(run.exitCode, 2) << run.output;
  EXPECT_NE(run.output.find("Debug"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(json));
#else
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("per iteration"), std::string::npos) << run.output;
  std::ifstream in(json);
  ASSERT_TRUE(in) << json;
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("robot"), "anymal");
  EXPECT_DOUBLE_EQ(j.at("dt").get<double>(), 0.01);
  EXPECT_EQ(j.at("timed_iterations"), 1);
  EXPECT_GE(j.at("warm_up_iterations").get<int>(), 1);
  for (const char* key : {"simd", "hardware_threads"}) EXPECT_TRUE(j.contains(key)) << key;
  const nlohmann::json& runs = j.at("runs");
  ASSERT_EQ(runs.size(), 2u);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const nlohmann::json& r = runs[i];
    SCOPED_TRACE(r.dump());
    EXPECT_DOUBLE_EQ(r.at("horizon").get<double>(), 0.05);
    EXPECT_EQ(r.at("knots"), 5);
    EXPECT_EQ(r.at("threads"), static_cast<int>(i) + 1);
    EXPECT_EQ(r.at("timed_iterations"), 1);
    EXPECT_TRUE(r.at("status").is_string());
    for (const char* key : {"rollout_ms", "linearization_ms", "line_search_ms", "iteration_ms", "iteration_rate_hz"})
      EXPECT_GT(r.at(key).get<double>(), 0.0) << key;
    EXPECT_GE(r.at("backward_pass_ms").get<double>(), 0.0);  // 0 when the pass ran behind the linearization
    EXPECT_GE(r.at("line_search_trials").get<double>(), 1.0);
    const double parts = r.at("linearization_ms").get<double>() + r.at("backward_pass_ms").get<double>() +
                         r.at("line_search_ms").get<double>();
    EXPECT_NEAR(r.at("iteration_ms").get<double>(), parts, 1e-12 * parts);
    EXPECT_NEAR(r.at("iteration_rate_hz").get<double>(), 1e3 / parts, 1e-9 * (1e3 / parts));
  }
  // Written atomically: no temporary file is left next to it.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
#endif
}

TEST_F(BenchCli, RejectsBadArguments) {
  EXPECT_EQ(runGlissade({"bench", "--horizons", "0"}).exitCode, 2);
  EXPECT_EQ(runGlissade({"bench", "--threads", "0"}).exitCode, 2);
  EXPECT_EQ(runGlissade({"bench", "--iterations", "0"}).exitCode, 2);
  // Work past the documented limits (io/scenario.hpp).
  for (const std::vector<std::string>& args : {std::vector<std::string>{"bench", "--horizons", "1e9"},
                                               std::vector<std::string>{"bench", "--threads", "10000"},
                                               std::vector<std::string>{"bench", "--iterations", "1000000000"}}) {
    const CommandRun run = runGlissade(args);
    EXPECT_EQ(run.exitCode, 2) << args[1] << " " << args[2] << "\n" << run.output;
#ifdef NDEBUG  // a build with assertions refuses before it reads its flags' values
    EXPECT_NE(run.output.find(args[1]), std::string::npos) << run.output;
#endif
  }
}

}  // namespace
