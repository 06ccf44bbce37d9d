// `glissade check-model`, run as the built binary: exit codes, messages and the JSON file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "command_runner.hpp"

namespace {

namespace fs = std::filesystem;

using glissade::testing::CommandRun;
using glissade::testing::runGlissade;

class CheckModelCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = glissade::testing::scratchDirectory("glissade_check_model_cli");
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string robot(const std::string& name) {
    return std::string(GLISSADE_SOURCE_DIR) + "/models/" + name + "/" + name + ".yaml";
  }
  fs::path dir_;
};

TEST_F(CheckModelCli, AnymalPassesAndWritesJson) {
  const std::string json = (dir_ / "out.json").string();
  const CommandRun run = runGlissade({"check-model", robot("anymal"), "--samples", "20", "--json", json});
  EXPECT_EQ(run.exitCode, 0) << run.output;
  for (const char* label : {"mass matrix", "bias forces", "contact positions", "contact Jacobians", "PASSED"})
    EXPECT_NE(run.output.find(label), std::string::npos) << label << "\n" << run.output;
  std::ifstream in(json);
  ASSERT_TRUE(in) << json;
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("model"), "anymal");
  EXPECT_EQ(j.at("samples"), 20);
  EXPECT_EQ(j.at("passed"), true);
  for (const char* key : {"mass_matrix", "bias_forces", "contact_positions", "contact_jacobians"}) {
    const nlohmann::json& q = j.at("quantities").at(key);
    EXPECT_LE(q.at("worst_relative_error").get<double>(), 1e-9) << key;
    EXPECT_EQ(q.at("passed"), true) << key;
  }
}

TEST_F(CheckModelCli, HopperPasses) {
  const CommandRun run = runGlissade({"check-model", robot("hopper"), "--samples", "20"});
  EXPECT_EQ(run.exitCode, 0) << run.output;
}

TEST_F(CheckModelCli, ZeroToleranceFails) {
  // Two independent implementations never agree to the last bit on every entry of M.
  const std::string json = (dir_ / "strict.json").string();
  const CommandRun run = runGlissade({"check-model", robot("anymal"), "--samples", "5", "--tol", "0", "--json", json});
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("FAILED"), std::string::npos) << run.output;
  std::ifstream in(json);
  ASSERT_TRUE(in) << "the report is written also when the check fails";
  EXPECT_EQ(nlohmann::json::parse(in).at("passed"), false);
}

TEST_F(CheckModelCli, MissingFileIsBadInput) {
  const std::string missing = (dir_ / "no_such_robot.yaml").string();
  const CommandRun run = runGlissade({"check-model", missing});
  EXPECT_EQ(run.exitCode, 2) << run.output;
  EXPECT_NE(run.output.find(missing), std::string::npos) << run.output;
}

TEST_F(CheckModelCli, MalformedYamlIsBadInput) {
  const std::string bad = (dir_ / "malformed.yaml").string();
  std::ofstream(bad) << "name: anymal\nurdf: [unclosed\n";
  const CommandRun run = runGlissade({"check-model", bad});
  EXPECT_EQ(run.exitCode, 2) << run.output;
  EXPECT_NE(run.output.find(bad), std::string::npos) << run.output;
}

TEST_F(CheckModelCli, BadFlagsAreBadInput) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"check-model", robot("anymal"), "--samples", "0"},
           {"check-model", robot("anymal"), "--tol", "-1"},
           {"check-model", robot("anymal"), "--tol", "tight"},
           {"check-model", robot("anymal"), "--no-such-flag"},
           {"check-model"}}) {
    const CommandRun run = runGlissade(args);
    EXPECT_EQ(run.exitCode, 2) << args.back() << "\n" << run.output;
  }
}

// A --json file that cannot be written is a failure of the work (exit 1) naming the path and the
// system's reason, not bad input.
TEST_F(CheckModelCli, UnwritableJsonPathIsAWriteFailure) {
  std::ofstream(dir_ / "a_file") << "not a directory";
  const std::string json = (dir_ / "a_file" / "out.json").string();
  const CommandRun run = runGlissade({"check-model", robot("hopper"), "--samples", "2", "--json", json});
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("error: cannot create the directory '" + (dir_ / "a_file").string() + "': Not a directory"),
            std::string::npos) << run.output;
}

}  // namespace
