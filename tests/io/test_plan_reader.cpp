// readPlanJson on corrupted plans (io/plan_io.hpp): every defect is an InputError naming the
// file and the key, never a JSON library exception, a silent default or a non-finite number.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "glissade/io/input_error.hpp"
#include "glissade/io/optimization.hpp"
#include "glissade/io/plan_io.hpp"
#include "glissade/io/scenario.hpp"

#include "command_runner.hpp"

namespace glissade {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// One directory per test process: ctest runs the cases as concurrent processes.
const fs::path kDir = glissade::testing::scratchDirectory("glissade_plan_reader_test");

/// The plan of one iteration on the hopper (5 steps): written once, read as JSON by every case.
const json& validPlan() {
  static const json plan = [] {
    fs::create_directories(kDir);
    const fs::path scenario = kDir / "hopper.yaml";
    std::ofstream(scenario) << "robot: " << GLISSADE_SOURCE_DIR << "/models/hopper/hopper.yaml\nhorizon: 0.05\n"
                            << "costs: {input: 1e-3}\nsolver: {max_iterations: 1, threads: 1}\n";
    const Scenario s = loadScenario(scenario.string());
    const OptimizationOutcome o = optimizeScenario(s);
    std::ofstream(kDir / "plan.json") << planToJson(*s.model, o.plan, {s.name, s.robotFile});
    std::ifstream in(kDir / "plan.json");
    return json::parse(in);
  }();
  return plan;
}

struct Corruption {
  const char* name;
  std::function<void(json&)> change;
  const char* key;       ///< InputError::key()
  const char* expected;  ///< part of InputError::expected()
};

std::ostream& operator<<(std::ostream& os, const Corruption& c) { return os << c.name; }

class CorruptedPlan : public ::testing::TestWithParam<Corruption> {};

TEST_P(CorruptedPlan, IsAnInputErrorNamingTheKey) {
  const Corruption& c = GetParam();
  json plan = validPlan();
  c.change(plan);
  const std::string file = (kDir / (std::string(c.name) + ".json")).string();
  std::ofstream(file) << plan.dump();
  try {
    readPlanJson(file);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.expected().find(c.expected), std::string::npos) << e.what();
  }
}

// clang-format off
const Corruption kCorruptions[] = {
  {"format_number", [](json& p) { p["format"] = 2; }, "format", "a glissade plan"},
  {"scenario_missing", [](json& p) { p.erase("scenario"); }, "scenario", "a string (missing)"},
  {"robot_file_number", [](json& p) { p["robot"]["file"] = 7; }, "robot.file", "a string"},
  {"dt_text", [](json& p) { p["dt"] = "fast"; }, "dt", "a finite number"},
  {"dt_1e308", [](json& p) { p["dt"] = 1e308; }, "dt", "a finite number of magnitude at most 1e+15"},
  {"dt_huge", [](json& p) { p["dt"] = 1e6; }, "dt", "a number in [1e-05, 1] (got 1e+06)"},
  {"mu_zero", [](json& p) { p["mu"] = 0; }, "mu", "a number in [0.001, 10]"},
  {"c1_text", [](json& p) { p["contact_model"]["c1"] = "x"; }, "contact_model.c1", "a finite number"},
  {"c1_overflows", [](json& p) { p["contact_model"]["c1"] = 800; }, "contact_model.c1", "a number in [-50, 50]"},
  {"c3_zero", [](json& p) { p["contact_model"]["c3"] = 0; }, "contact_model", "c3 must be finite and > 0"},
  {"drift_number", [](json& p) { p["contact_model"]["drift_compensation"] = 3; }, "contact_model.drift_compensation", "true or false"},
  {"friction_unknown", [](json& p) { p["contact_model"]["friction"] = "exact"; }, "contact_model.friction", "relaxed or coulomb"},
  {"ground_missing", [](json& p) { p.erase("ground"); }, "ground", "(missing)"},
  {"ground_point_text", [](json& p) { p["ground"]["planes"][0]["point"][2] = "low"; }, "ground.planes[0].point[2]", "a finite number"},
  {"knots_text", [](json& p) { p["knots"] = "five"; }, "knots", "an integer in [1, 100000]"},
  {"knots_fraction", [](json& p) { p["knots"] = 4.5; }, "knots", "an integer"},
  {"knots_negative", [](json& p) { p["knots"] = -1; }, "knots", "an integer"},
  {"knots_past_limit", [](json& p) { p["knots"] = 1000000000; }, "knots", "an integer in [1, 100000]"},
  {"q_count", [](json& p) { p["q"].erase(0); }, "q", "an array of 6 rows"},
  {"q_first_row_short", [](json& p) { p["q"][0] = {0, 0, 0.45}; }, "q[0]", "at least 8 numbers"},
  {"q_row_short", [](json& p) { p["q"][3].erase(0); }, "q[3]", "an array of 10 numbers (as every row of q)"},
  {"q_null", [](json& p) { p["q"][2][8] = nullptr; }, "q[2]", "finite numbers of magnitude at most 1e+15 (entry 8)"},
  {"q_1e300", [](json& p) { p["q"][2][8] = 1e300; }, "q[2]", "finite numbers"},
  {"v_width", [](json& p) { for (json& row : p["v"]) row.push_back(0); }, "v[0]", "an array of 9 numbers"},
  {"u_text", [](json& p) { p["u"][1][0] = "strong"; }, "u[1]", "finite numbers"},
  {"control_missing", [](json& p) { p.erase("control"); }, "control", "(missing)"},
  {"contact_positions_scalar", [](json& p) { p["contact_positions"][0] = 3; }, "contact_positions[0]", "at least one 3-vector"},
  {"contact_forces_short", [](json& p) { p["contact_forces"][1][0] = {1, 2}; }, "contact_forces[1]", "1 3-vectors"},
  {"contact_forces_two_contacts", [](json& p) { p["contact_forces"][1].push_back({0, 0, 1}); }, "contact_forces[1]", "1 3-vectors"},
  {"contact_velocities_null", [](json& p) { p["contact_velocities"][0][0][1] = nullptr; }, "contact_velocities[0][0]", "a finite number"},
  {"contact_normals_missing", [](json& p) { p.erase("contact_normals"); }, "contact_normals", "(missing)"},
  {"gaps_empty", [](json& p) { p["gaps"][0] = json::array(); }, "gaps[0]", "an array of 1 numbers"},
  {"friction_zero", [](json& p) { p["friction"][3][0] = 0; }, "friction[3]", "friction coefficients in [0.001, 10]"},
  {"friction_width", [](json& p) { p["friction"][1].push_back(0.7); }, "friction[1]", "an array of 1 numbers"},
  {"friction_nan", [](json& p) { p["friction"][0][0] = nullptr; }, "friction[0]", "finite numbers"},
  {"friction_missing_on_a_patch",
   [](json& p) {
     p.erase("friction");
     p["ground"]["type"] = "terrain";
     p["ground"]["patches"] = json::array({{{"min", {0.0, -1.0}}, {"max", {1.0, 1.0}}, {"mu", 0.1}}});
   },
   "friction", "a plan on a ground with friction patches records them"},
  {"mode_unknown", [](json& p) { p["contact"][2][0] = "flying"; }, "contact[2]", "\"open\", \"stick\" or \"slip\""},
  {"mode_number", [](json& p) { p["contact"][2][0] = 1; }, "contact[2]", "\"open\", \"stick\" or \"slip\""},
  {"modes_short", [](json& p) { p["contact"].erase(4); }, "contact", "an array of 5 rows"},
  {"feedback_count", [](json& p) { p["feedback"].erase(0); }, "feedback", "an array of 5 matrices of 3 rows of 18 numbers"},
  {"feedback_rows", [](json& p) { p["feedback"][2].erase(0); }, "feedback[2]", "a matrix of 3 rows of 18 numbers"},
  {"feedback_width", [](json& p) { p["feedback"][1][0].push_back(0); }, "feedback[1][0]", "an array of 18 numbers (as every row of feedback)"},
  {"feedback_null", [](json& p) { p["feedback"][0][1][4] = nullptr; }, "feedback[0][1]", "finite numbers of magnitude at most 1e+15 (entry 4)"},
};
// clang-format on

INSTANTIATE_TEST_SUITE_P(Plan, CorruptedPlan, ::testing::ValuesIn(kCorruptions),
                         [](const ::testing::TestParamInfo<Corruption>& info) { return std::string(info.param.name); });

TEST(PlanReader, TheValidPlanReadsBack) {
  validPlan();  // writes plan.json
  const LoadedPlan p = readPlanJson((kDir / "plan.json").string());
  ASSERT_EQ(p.plan.knots(), 5);
  EXPECT_EQ(p.plan.q[0].size(), 10);
  EXPECT_EQ(p.plan.modes[0].size(), 1u);
  // The optimizer's feedback gains, to the bit (3 joints, 2 x 9 tangent entries; zero here, as the
  // scenario has no state cost).
  ASSERT_EQ(p.plan.feedback.size(), 5u);
  const json& gains = validPlan().at("feedback");
  for (int n = 0; n < 5; ++n) {
    ASSERT_EQ(p.plan.feedback[n].rows(), 3);
    ASSERT_EQ(p.plan.feedback[n].cols(), 18);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 18; ++k) EXPECT_EQ(p.plan.feedback[n](i, k), gains[n][i][k].get<double>());
  }
  // Without the key (an executed trajectory) the plan has none.
  json without = validPlan();
  without.erase("feedback");
  const std::string file = (kDir / "without_feedback.json").string();
  std::ofstream(file) << without.dump();
  EXPECT_TRUE(readPlanJson(file).plan.feedback.empty());
}

// A number past the largest double is refused by the JSON reader (it would read as infinity),
// with its line.
// Each contact's friction coefficient reads back; a plan written before it was recorded, on a
// ground without friction patches, reads as the plan's mu for every contact.
TEST(PlanReader, FrictionCoefficientsReadBackOrAreThePlansMu) {
  json plan = validPlan();
  ASSERT_TRUE(plan.contains("friction"));
  for (json& row : plan.at("friction")) row[0] = 0.25;
  std::ofstream(kDir / "friction.json") << plan.dump();
  const Plan read = readPlanJson((kDir / "friction.json").string()).plan;
  ASSERT_EQ(read.friction.size(), 5u);
  for (const Eigen::VectorXd& mu : read.friction) EXPECT_EQ(mu, Eigen::VectorXd::Constant(1, 0.25));
  plan.erase("friction");
  plan["mu"] = 0.45;
  std::ofstream(kDir / "no_friction.json") << plan.dump();
  const Plan earlier = readPlanJson((kDir / "no_friction.json").string()).plan;
  ASSERT_EQ(earlier.friction.size(), 5u);
  for (const Eigen::VectorXd& mu : earlier.friction) EXPECT_EQ(mu, Eigen::VectorXd::Constant(1, 0.45));
}

TEST(PlanReader, ANumberPastTheLargestDoubleNamesItsLine) {
  std::string text = validPlan().dump(1);
  text.replace(text.find("\"dt\": ") + 6, 4, "1e400");
  const std::string file = (kDir / "overflow.json").string();
  std::ofstream(file) << text;
  const std::size_t line = 1 + std::count(text.begin(), text.begin() + text.find("1e400"), '\n');
  try {
    readPlanJson(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(e.expected().find("valid JSON with finite numbers"), std::string::npos) << e.what();
    EXPECT_NE(e.expected().find("line " + std::to_string(line)), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glissade
