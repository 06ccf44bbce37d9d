// The limits of io/scenario.hpp and io/yaml_reader.hpp: values that pass a type check but are
// absurd (past the robot-derived limits, contradicting each other, past kMaxInputMagnitude) are
// refused by the parser, naming the file and the key; values just inside the limits load.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "glissade/io/input_error.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/io/yaml_reader.hpp"

namespace glissade {
namespace {

namespace fs = std::filesystem;
const std::string kSource = GLISSADE_SOURCE_DIR;

/// A hopper scenario (models/hopper: 2.75 kg, joints HAA [-0.6, 0.6], HFE [-1.6, 1.6],
/// KFE [-2.6, 0.1], 20 rad/s) with `body` after its robot (and a 0.05 s horizon unless `body`
/// starts with one).
std::string writeScenario(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / "glissade_scenario_limits_test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  const bool horizon = body.rfind("horizon:", 0) == 0;
  std::ofstream(file) << "robot: " << kSource << "/models/hopper/hopper.yaml\n" << (horizon ? "" : "horizon: 0.05\n")
                      << "costs: {input: 1e-3}\n" << body;
  return file.string();
}

struct Refused {
  const char* name;
  const char* body;      ///< scenario lines after robot, horizon and costs
  const char* key;       ///< InputError::key()
  const char* expected;  ///< part of InputError::expected()
};

std::ostream& operator<<(std::ostream& os, const Refused& r) { return os << r.name; }

class AbsurdScenario : public ::testing::TestWithParam<Refused> {};

TEST_P(AbsurdScenario, IsRefusedNamingFileAndKey) {
  const Refused& c = GetParam();
  const std::string file = writeScenario(c.name, c.body);
  try {
    loadScenario(file);
    FAIL() << "accepted: " << c.body;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.expected().find(c.expected), std::string::npos) << e.what();
  }
}

// clang-format off
const Refused kAbsurd[] = {
  // Rounded into an int first, 2^32 + 100 steps would be a valid-looking 100.
  {"horizon_wraps_int", "horizon: 42949673.96\n", "horizon", "at most 100000 time steps"},
  {"horizon_1e308", "horizon: 1e308\n", "horizon", "at most 1e+15"},
  {"base_yaw_1e308", "initial_state: {base_yaw: 1e308}\n", "initial_state.base_yaw", "magnitude at most 1e+15"},
  {"base_yaw_two_turns", "initial_state: {base_yaw: 720}\n", "initial_state.base_yaw", "a number in [-360, 360]"},
  {"joint_above_limit", "initial_state: {joints: {HFE: 5}}\n", "initial_state.joints.HFE",
   "within the joint limits [-1.6, 1.6] of robot 'hopper' (got 5)"},
  {"joint_below_limit", "initial_state: {joints: {KFE: -2.7}}\n", "initial_state.joints.KFE", "within the joint limits"},
  {"joint_past_tolerance", "initial_state: {joints: {KFE: 0.10001}}\n", "initial_state.joints.KFE", "within the joint limits"},
  {"joint_velocity_past_limit", "initial_state: {joint_velocities: {HAA: -21}}\n", "initial_state.joint_velocities.HAA",
   "within the velocity limit 20"},
  {"base_far_away", "initial_state: {base_position: [0, 1e5, 0.45]}\n", "initial_state.base_position[1]",
   "m from the origin (10000 L"},
  {"base_too_fast", "initial_state: {base_linear_velocity: [0, 0, -1000]}\n", "initial_state.base_linear_velocity[2]",
   "m/s (100 L"},
  {"base_spinning", "initial_state: {base_angular_velocity: [200, 0, 0]}\n", "initial_state.base_angular_velocity[0]",
   "at most 100 rad/s"},
  {"c1_overflows", "contact: {c1: 1000}\n", "contact.c1", "a number in [-50, 50]"},
  {"c1_1e308", "contact: {c1: 1e308}\n", "contact.c1", "magnitude at most"},
  {"c2_sharp", "contact: {c2: 1e9}\n", "contact.c2", "the size of robot 'hopper'"},
  {"c3_heavy", "contact: {c3: 1e8}\n", "contact.c3", "a mass in [2.75e-06, 2.75e+06] kg"},
  {"c3_light", "contact: {c3: 1e-300}\n", "contact.c3", "a mass in ["},
  {"ground_far", "contact: {ground_height: 1e6}\n", "contact.ground_height", "m from the origin"},
  {"regularization_min_above_max", "solver: {regularization_min: 10, regularization_max: 1}\n", "solver.regularization_max",
   "a value >= solver.regularization_min (10; got 1)"},
  {"regularization_min_above_default_max", "solver: {regularization_min: 1e10}\n", "solver.regularization_min",
   "a value <= solver.regularization_max (1e+09; got 1e+10)"},
  {"regularization_initial_above_max", "solver: {regularization_initial: 1e12}\n", "solver.regularization_initial",
   "solver.regularization_initial <= solver.regularization_max"},
  {"regularization_max_below_initial", "solver: {regularization_min: 1e-12, regularization_max: 1e-10}\n",
   "solver.regularization_max", "solver.regularization_initial <= solver.regularization_max"},
  {"push_past_weights", "mpc: {disturbances: [{force: [0, 1e4, 0], start: 0, duration: 1}]}\n", "mpc.disturbances[0].force",
   "100 times the 26.9775 N weight of robot 'hopper'"},
  {"push_1e30", "mpc: {disturbances: [{force: [1e30, 0, 0], start: 0, duration: 1}]}\n", "mpc.disturbances[0].force[0]",
   "magnitude at most"},
  {"push_after_every_run", "mpc: {disturbances: [{force: [0, 1, 0], start: 1e5, duration: 1}]}\n", "mpc.disturbances[0].start",
   "a number in [0, 3600]"},
  {"push_forever", "mpc: {disturbances: [{force: [0, 1, 0], start: 0, duration: 1e5}]}\n", "mpc.disturbances[0].duration",
   "at most 3600 s"},
  {"name_control_character", "name: \"bell\\a\"\n", "name", "without control characters"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Limits, AbsurdScenario, ::testing::ValuesIn(kAbsurd),
                         [](const ::testing::TestParamInfo<Refused>& info) { return std::string(info.param.name); });

// Every number of a scenario is at most kMaxInputMagnitude, also in keys the scenario parser
// hands on (cost terms) and in overrides.
TEST(ScenarioLimits, EveryNumberIsBoundedInMagnitude) {
  const std::string file = writeScenario("magnitudes", "");
  for (const std::string key : {"costs.input", "costs.goal.base_yaw", "costs.regularization.joint_position", "mu"}) {
    try {
      loadScenario(file, {{key, "1e308"}});
      FAIL() << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(e.expected().find("a number of magnitude at most 1e+15 (got 1e+308)"), std::string::npos) << e.what();
    }
  }
}

TEST(ScenarioLimits, NamesAreShortAndPrintable) {
  for (const auto& [name, expected] : std::vector<std::pair<std::string, std::string>>{
           {std::string(257, 'n'), "a name of 1 to 256 bytes (got 257)"}, {"\"\"", "a name of 1 to 256 bytes (got 0)"}}) {
    const std::string file = writeScenario("name", "name: " + name + "\n");
    try {
      loadScenario(file);
      FAIL() << name;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "name");
      EXPECT_NE(e.expected().find(expected), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(loadScenario(writeScenario("name", "name: " + std::string(256, 'n') + "\n")).name, std::string(256, 'n'));
}

// Just inside the limits loads: the limits refuse the absurd, not the unusual.
TEST(ScenarioLimits, ValuesAtTheLimitsLoad) {
  const std::string file = writeScenario(
      "at_limits",
      "initial_state: {base_yaw: -360, joints: {KFE: 0.1000005, HFE: -1.6}, joint_velocities: {HAA: 20},\n"
      "                base_angular_velocity: [0, 0, 100]}\n"
      "contact: {c1: -50, c3: 2.7e6}\n"
      "solver: {regularization_initial: 0, regularization_min: 1e-3, regularization_max: 1e-3}\n"
      "mpc: {update_period: 0.01, plant_rate: 100, duration: 0.05,\n"
      "      disturbances: [{force: [0, 2697, 0], start: 3600, duration: 3600}]}\n");
  const Scenario s = loadScenario(file);
  EXPECT_DOUBLE_EQ(s.x0[7 + s.model->jointIndex("KFE")], 0.1000005);
  EXPECT_DOUBLE_EQ(s.stepper.contact.c1, -50.0);
  EXPECT_DOUBLE_EQ(s.mpc.disturbances.at(0).force.y(), 2697.0);
}

TEST(ScenarioLimits, RobotSizeIsTheReachOfTheTree) {
  // Hopper: the foot frame hangs 0.05 + 0.03 + 0.2 + 0.2 m below the base origin, the sphere's
  // radius is 0.02 m; that is more than the nominal base height 0.451 m.
  const Scenario s = loadScenario(writeScenario("size", ""));
  EXPECT_NEAR(s.model->reach(), 0.48, 1e-12);
  EXPECT_NEAR(robotSize(*s.model), 0.5, 1e-12);
}

// The YAML reader at the boundary: a file whose reading fails part way, nesting past the
// parser's limit, and a megabyte-long value in a message.
TEST(YamlReaderLimits, AFileThatFailsToReadIsCannotRead) {
  EXPECT_FALSE(readTextFile("/proc/self/mem").has_value());  // regular, but reading it fails (EIO)
  try {
    loadYamlFile("/proc/self/mem", "scenario file");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/proc/self/mem");
    EXPECT_NE(e.expected().find("a readable scenario file (cannot read it)"), std::string::npos) << e.what();
  }
}

TEST(YamlReaderLimits, DeepNestingAndLongValuesGiveShortMessages) {
  const fs::path dir = fs::temp_directory_path() / "glissade_scenario_limits_test";
  fs::create_directories(dir);
  std::ofstream(dir / "deep.yaml") << "horizon: " << std::string(100000, '[') << std::string(100000, ']') << "\n";
  try {
    loadYamlFile((dir / "deep.yaml").string(), "scenario file");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.expected().find("YAML nested less deeply (line 1"), std::string::npos) << e.what();
  }
  const std::string file = writeScenario("long_value", "name: " + std::string(1000000, 'x') + "\n");
  try {
    loadScenario(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "name");
    EXPECT_LT(std::string(e.what()).size(), 300u) << "the message repeats the value";
  }
  const YAML::Node huge = YAML::Load("path: " + std::string(5000, 'p'));
  EXPECT_THROW(YamlReader("in.yaml").string(huge["path"], "path"), InputError);
  EXPECT_EQ(YamlReader::found(huge["path"]), " (got a scalar of 5000 bytes starting '" + std::string(40, 'p') + "', line 1)");
}

}  // namespace
}  // namespace glissade
