// Scenario files: the shipped scenarios load; bad input is an InputError naming file, key and
// expectation; overrides; plan and summary JSON round trips.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "glissade/io/input_error.hpp"
#include "glissade/io/optimization.hpp"
#include "glissade/io/plan_io.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/io/sweep.hpp"
#include "glissade/model/robot_loader.hpp"
#include "random_model.hpp"
#include "scenario_checks.hpp"

namespace glissade {
namespace {

namespace fs = std::filesystem;
const std::string kSource = GLISSADE_SOURCE_DIR;

std::vector<std::string> shippedScenarios() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(kSource + "/scenarios"))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// Writes a scenario for `robot` (default the shipped ANYmal) and returns its path.
std::string writeScenario(const std::string& name, const std::string& body,
                          const std::string& robot = kSource + "/models/anymal/anymal.yaml") {
  const fs::path dir = fs::temp_directory_path() / "glissade_scenario_test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "robot: " << robot << "\n" << body;
  return file.string();
}

/// A number as YAML text that reads back to the same double.
std::string exactNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

/// The cost parts of knot 0 and the terminal cost of `scenario` at its initial state with every
/// velocity 0.2 and every control `control`.
Eigen::VectorXd costPartsAtAMovingState(const Scenario& scenario, double control) {
  const StageProblem problem = scenarioProblem(scenario);
  auto ws = problem.createWorkspace();
  Eigen::VectorXd x = scenario.x0;
  x.tail(scenario.model->nv()).setConstant(0.2);
  Eigen::VectorXd next(x.size()), out = Eigen::VectorXd::Zero(problem.costPartCount());
  double cost = 0.0;
  EXPECT_TRUE(problem.step(0, x, Eigen::VectorXd::Constant(scenario.model->nu(), control), *ws, next, cost, out));
  EXPECT_TRUE(problem.terminalCost(x, *ws, cost, out));
  return out;
}

void expectInputError(const std::string& file, const std::string& key, const std::string& expectation,
                      const std::vector<ScenarioOverride>& overrides = {}) {
  try {
    loadScenario(file, overrides);
    FAIL() << "no error for key " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(expectation), std::string::npos) << e.what();
  }
}

TEST(Scenario, EveryShippedScenarioLoads) {
  const auto files = shippedScenarios();
  ASSERT_FALSE(files.empty());
  for (const std::string& f : files) {
    const Scenario s = loadScenario(f);
    EXPECT_EQ(s.name, fs::path(f).stem().string());
    EXPECT_GT(s.knots, 0) << f;
    EXPECT_EQ(s.x0.size(), s.model->nq() + s.model->nv()) << f;
  }
}

TEST(Scenario, DefaultsAndGoalReference) {
  const std::string f = writeScenario("defaults", "horizon: 1.0\ncosts:\n  goal:\n    base_displacement: [0.5, 0.1, 0]\n    base_yaw: 90\n");
  const Scenario s = loadScenario(f);
  EXPECT_DOUBLE_EQ(s.stepper.dt, 0.01);
  EXPECT_DOUBLE_EQ(s.stepper.contact.mu, 0.7);
  EXPECT_EQ(s.knots, 100);
  EXPECT_TRUE(s.stepper.contact.driftCompensation);
  EXPECT_EQ(s.initialGuess, InitialGuess::GravityCompensation);
  const Eigen::VectorXd g = testing::stateReference(s.costs.terminal, "goal");
  EXPECT_NEAR(g[0] - s.x0[0], 0.5, 1e-12);
  EXPECT_NEAR(g[1] - s.x0[1], 0.1, 1e-12);
  // Quaternion of a 90 degree yaw: (0, 0, sin 45, cos 45).
  EXPECT_NEAR(g[5], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(g[6], std::sqrt(0.5), 1e-12);
}

// length_unit: leg_length reads the costs' lengths in the robot's leg length (its nominal base
// height): displacements, contact heights, clearances and commanded linear velocities; weights
// and angles are unchanged.
TEST(Scenario, LengthsInLegLengths) {
  const std::string body =
      "horizon: 1.0\ncosts:\n  goal:\n    base_displacement: [1, 0.5, 0]\n    base_yaw: 90\n"
      "    weights: {base_position: [7, 7, 7]}\n"
      "  foot_heights: [{foot: LF, height: 0.2, weight: 3}]\n"
      "  foot_clearance: {clearance: 0.1, weight: 2}\n"
      "  base_velocity: {linear: [0.5, 0, 0], weights: {linear: [1, 1, 1]}}\n";
  const Scenario m = loadScenario(writeScenario("lengths_m", body));
  const Scenario l = loadScenario(writeScenario("lengths_legs", "length_unit: leg_length\n" + body));
  const double leg = l.model->legLength();
  EXPECT_DOUBLE_EQ(leg, l.model->qNominal()[2]);
  EXPECT_NEAR(leg, 0.488097259246, 1e-12);
  const Eigen::VectorXd gm = testing::stateReference(m.costs.terminal, "goal");
  const Eigen::VectorXd gl = testing::stateReference(l.costs.terminal, "goal");
  EXPECT_NEAR(gm[0] - m.x0[0], 1.0, 1e-12);
  EXPECT_NEAR(gl[0] - l.x0[0], leg, 1e-12);
  EXPECT_NEAR(gl[1] - l.x0[1], 0.5 * leg, 1e-12);
  EXPECT_EQ(gl.segment<4>(3), gm.segment<4>(3));  // the yaw is an angle
  // The same file in metres with every length times the leg length gives the same cost parts
  // on a moving state: heights, clearances and commanded velocities are scaled too.
  const std::string legs = exactNumber(leg);
  const std::string scaledBody =
      "horizon: 1.0\ncosts:\n  goal:\n    base_displacement: [" + legs + ", " + exactNumber(0.5 * leg) +
      ", 0]\n    base_yaw: 90\n    weights: {base_position: [7, 7, 7]}\n"
      "  foot_heights: [{foot: LF, height: " + exactNumber(0.2 * leg) + ", weight: 3}]\n"
      "  foot_clearance: {clearance: " + exactNumber(0.1 * leg) + ", weight: 2}\n"
      "  base_velocity: {linear: [" + exactNumber(0.5 * leg) + ", 0, 0], weights: {linear: [1, 1, 1]}}\n";
  const Scenario scaled = loadScenario(writeScenario("lengths_scaled_m", scaledBody));
  const Eigen::VectorXd pl = costPartsAtAMovingState(l, 0.0), ps = costPartsAtAMovingState(scaled, 0.0),
                        pm = costPartsAtAMovingState(m, 0.0);
  ASSERT_EQ(pl.size(), ps.size());
  for (int i = 0; i < pl.size(); ++i) EXPECT_NEAR(pl[i], ps[i], 1e-12 * std::max(1.0, std::abs(ps[i]))) << i;
  EXPECT_GT((pl - pm).cwiseAbs().maxCoeff(), 1e-6);  // the lengths matter
  const Scenario same = loadScenario(writeScenario("lengths_m_again", "length_unit: m\n" + body));
  EXPECT_EQ(testing::stateReference(same.costs.terminal, "goal"), gm);
  expectInputError(writeScenario("bad_length_unit", "length_unit: ft\n" + body), "length_unit", "m or leg_length");
}

// weight_unit: robot reads every weight per robot unit of its residual (WeightUnits): the same
// cost parts as the file whose weights are converted by hand to SI, w / s^2 with s from the
// robot's mass m, leg length L and gravity g: L for positions and heights, sqrt(g L) for linear
// velocities, sqrt(g / L) for angular and revolute joint velocities, m g L for torques, m g for
// forces, L sqrt(g L) for the clearance residual, 1 for angles. On ANYmal and on a test leg with
// revolute and prismatic joints (joint `slide`).
TEST(Scenario, WeightsInRobotUnits) {
  const auto triple = [&](double v) { return "[" + exactNumber(v) + ", " + exactNumber(v) + ", " + exactNumber(v) + "]"; };
  struct Robot {
    std::string file, contact;
    std::vector<std::string> prismatic;  // joints whose units are lengths and forces
  };
  const std::vector<Robot> robots = {{kSource + "/models/anymal/anymal.yaml", "LF", {}},
                                     {kSource + "/tests/model/data/leg.yaml", "toe", {"slide"}}};
  for (const Robot& robot : robots) {
    SCOPED_TRACE(robot.file);
    const Model model = loadRobot(robot.file);
    const double m = model.totalMass(), L = model.legLength(), g = model.gravity().norm();
    const double V = std::sqrt(g * L), W = std::sqrt(g / L), T = m * g * L, F = m * g;
    // Per-joint values: one for every revolute joint ('*'), one for each prismatic joint.
    const auto joints = [&](double revolute, double prismatic) {
      std::string out = "{'*': " + exactNumber(revolute);
      for (const std::string& j : robot.prismatic) out += ", " + j + ": " + exactNumber(prismatic);
      return out + "}";
    };
    // The cost section with each weight w divided by the square of the unit its residual has
    // (all units 1 gives the file as written).
    const auto body = [&](double L, double V, double W, double T, double F) {
      const auto per = [](double w, double unit) { return w / (unit * unit); };
      const std::string c = robot.contact;
      return "horizon: 1.0\ncosts:\n"
             "  regularization: {base_position: " + triple(per(3, L)) + ", base_orientation: [2, 2, 2], "
             "base_linear_velocity: " + triple(per(5, V)) + ", base_angular_velocity: " + triple(per(7, W)) +
             ", joint_position: " + joints(11, per(11, L)) + ", joint_velocity: " + joints(per(13, W), per(13, V)) + "}\n"
             "  input: " + joints(per(17, T), per(17, F)) + "\n"
             "  goal:\n    base_displacement: [0.3, 0.1, 0]\n    weights: {base_position: " + triple(per(19, L)) +
             ", base_linear_velocity: " + triple(per(23, V)) + "}\n"
             "  references: [{name: r, windows: [[0, 1]], weights: {base_angular_velocity: " + triple(per(29, W)) +
             "}}]\n"
             "  foot_heights: [{contact: " + c + ", height: 0.2, weight: " + exactNumber(per(31, L)) + "}]\n"
             "  joint_limits: {weight: 37, margin: 100}\n"
             "  torque_limits: {weight: " + exactNumber(per(41, T)) + ", fraction: 0.001}\n"
             "  base_velocity: {linear: [0.5, 0, 0], angular: [0, 0, 1], weights: {linear: " + triple(per(43, V)) +
             ", angular: " + triple(per(47, W)) + "}}\n"
             "  foot_clearance: {clearance: 0.3, weight: " + exactNumber(per(53, L * V)) + "}\n";
    };
    const auto load = [&](const std::string& name, const std::string& text) {
      return loadScenario(writeScenario(name, text, robot.file));
    };
    const Scenario robotUnits = load("weights_robot_units", "weight_unit: robot\n" + body(1, 1, 1, 1, 1));
    const Scenario si = load("weights_si", body(L, V, W, T, F));
    const Scenario asWritten = load("weights_as_written", "weight_unit: si\n" + body(1, 1, 1, 1, 1));
    const Eigen::VectorXd pr = costPartsAtAMovingState(robotUnits, 0.5), ps = costPartsAtAMovingState(si, 0.5),
                          pw = costPartsAtAMovingState(asWritten, 0.5);
    ASSERT_EQ(pr.size(), ps.size());
    const StageProblem problem = scenarioProblem(si);
    for (int i = 0; i < pr.size(); ++i) {
      const std::string part = problem.costPartName(i);
      EXPECT_GT(ps[i], 0.0) << part << ": every term is active at the test state";
      // One weight for every joint: on a robot with both joint kinds the SI file cannot state these
      // two; their per-joint scales are checked below.
      if ((part == "joint_limits" || part == "torque_limits") && !robot.prismatic.empty()) continue;
      EXPECT_NEAR(pr[i], ps[i], 1e-12 * std::abs(ps[i])) << part;
      if (part != "joint_limits") {  // the revolute joints' angles have unit 1
        EXPECT_GT(std::abs(pr[i] - pw[i]), 1e-9 * std::abs(pw[i])) << part << ": the unit matters";
      }
    }
    if (!robot.prismatic.empty()) {
      // A prismatic joint's position is per L^2 and its effort per (m g)^2; a revolute joint's per
      // rad^2 and (m g L)^2.
      const int slide = model.jointIndex("slide"), hip = model.jointIndex("hip");
      const CostParseContext context{YamlReader("-"), model, robotUnits.x0, 1.0, WeightUnits::robot(model)};
      const Eigen::VectorXd state = context.stateWeightScale(), effort = context.effortWeightScale();
      EXPECT_DOUBLE_EQ(state[6 + slide], 1.0 / (L * L));
      EXPECT_DOUBLE_EQ(state[model.nv() + 6 + slide], 1.0 / (V * V));
      EXPECT_DOUBLE_EQ(state[6 + hip], 1.0);
      EXPECT_DOUBLE_EQ(state[model.nv() + 6 + hip], 1.0 / (W * W));
      EXPECT_DOUBLE_EQ(effort[slide], 1.0 / (F * F));
      EXPECT_DOUBLE_EQ(effort[hip], 1.0 / (T * T));
    }
  }
  expectInputError(writeScenario("bad_weight_unit", "weight_unit: kg\nhorizon: 1.0\ncosts: {input: 1}\n"), "weight_unit",
                   "si or robot");
}

// Robot units derive from gravity: a model without it (built in code; robot files always have
// it) has none, which WeightUnits::robot refuses.
TEST(WeightUnits, NeedGravity) {
  const Model anymal = loadRobot(kSource + "/models/anymal/anymal.yaml");
  const WeightUnits units = WeightUnits::robot(anymal);
  EXPECT_DOUBLE_EQ(units.torque, anymal.totalMass() * 9.81 * anymal.legLength());
  ModelSpec spec = testing::specOf(anymal);
  spec.gravity.setZero();
  EXPECT_THROW(WeightUnits::robot(Model::build(std::move(spec))), std::invalid_argument);
}

TEST(Scenario, JointPatternsSetWeights) {
  const std::string f = writeScenario("patterns",
                                      "horizon: 1.0\ncosts:\n  regularization:\n    joint_position: {'*': 1, '*_KFE': 5, LF_HAA: 7}\n");
  const Scenario s = loadScenario(f);
  const Model& m = *s.model;
  const Eigen::VectorXd w = testing::termWeights(s.costs.running, "regularization");
  EXPECT_DOUBLE_EQ(w[6 + m.jointIndex("LF_HAA")], 7.0);
  EXPECT_DOUBLE_EQ(w[6 + m.jointIndex("RH_KFE")], 5.0);
  EXPECT_DOUBLE_EQ(w[6 + m.jointIndex("RH_HFE")], 1.0);
}

TEST(Scenario, OverridesApplyBeforeValidation) {
  const std::string f = writeScenario("overrides",
                                      "horizon: 1.0\ncosts:\n  references:\n    - {windows: [[0, 0.5]], joints: {LF_KFE: -1.5}, weight: 3}\n");
  const Scenario s = loadScenario(f, {{"mu", "0.3"}, {"contact.drift_compensation", "false"}, {"costs.references.0.weight", "9"}});
  EXPECT_DOUBLE_EQ(s.stepper.contact.mu, 0.3);
  EXPECT_FALSE(s.stepper.contact.driftCompensation);
  EXPECT_DOUBLE_EQ(testing::termWeights(s.costs.running, "reference 0")[6 + s.model->jointIndex("LF_KFE")], 9.0);
  expectInputError(f, "costs.references.3.weight", "an index below 1", {{"costs.references.3.weight", "1"}});
  // An index past any integer type is the same bad input, not an overflow.
  expectInputError(f, "costs.references.18446744073709551616.weight", "an index below 1",
                   {{"costs.references.18446744073709551616.weight", "1"}});
  expectInputError(f, "mu", "a finite number", {{"mu", "slippery"}});
  expectInputError(f, "mu", "a number in", {{"mu", "-1"}});
}

TEST(Scenario, BadInputNamesFileKeyAndExpectation) {
  expectInputError(writeScenario("unknown_key", "horizon: 1.0\ncosts: {}\nspeed: 3\n"), "speed", "unknown key");
  expectInputError(writeScenario("missing_horizon", "costs: {}\n"), "horizon", "required key");
  expectInputError(writeScenario("missing_costs", "horizon: 1\n"), "costs", "required key");
  expectInputError(writeScenario("negative_horizon", "horizon: -1\ncosts: {}\n"), "horizon", "positive");
  expectInputError(writeScenario("bad_mu", "horizon: 1\nmu: [0.7]\ncosts: {}\n"), "mu", "a finite number");
  expectInputError(writeScenario("bad_dt", "horizon: 1\ndt: 0\ncosts: {}\n"), "dt", "a number in");
  expectInputError(writeScenario("bad_guess", "horizon: 1\ninitial_guess: jump\ncosts: {}\n"), "initial_guess",
                   "zero, gravity_compensation or balance");
  expectInputError(writeScenario("bad_weight", "horizon: 1\ncosts:\n  regularization: {base_position: [1, 2]}\n"),
                   "costs.regularization.base_position", "a list of 3 numbers");
  expectInputError(writeScenario("negative_weight", "horizon: 1\ncosts:\n  input: -1\n"), "costs.input", ">= 0");
  expectInputError(writeScenario("bad_joint", "horizon: 1\ncosts:\n  regularization: {joint_position: {XX_HFE: 1}}\n"),
                   "costs.regularization.joint_position.XX_HFE", "matching a joint");
  expectInputError(writeScenario("bad_reference_joint",
                                 "horizon: 1\ncosts:\n  references:\n    - {windows: [[0, 1]], joints: {LF_KNEE: 1}, weight: 1}\n"),
                   "costs.references[0].joints.LF_KNEE", "a joint of robot 'anymal'");
  expectInputError(writeScenario("bad_window",
                                 "horizon: 1\ncosts:\n  references:\n    - {windows: [[1, 0.5]], joints: {LF_KFE: 1}, weight: 1}\n"),
                   "costs.references[0].windows[0]", "start < end");
  expectInputError(writeScenario("bad_foot", "horizon: 1\ncosts:\n  foot_heights:\n    - {foot: XF, height: 0.1, weight: 1}\n"),
                   "costs.foot_heights[0].foot", "no contact point 'XF'");
  expectInputError(writeScenario("unknown_term", "horizon: 1\ncosts:\n  speed: {weight: 1}\n"), "costs.speed",
                   "a registered cost term (base_velocity, foot_clearance, foot_heights, friction_power, goal, input, joint_limits, "
                   "references, regularization, torque_limits)");
  expectInputError(writeScenario("duplicate_name",
                                 "horizon: 1\ncosts:\n  references:\n    - {name: a, windows: [[0, 1]], joints: {LF_KFE: 1}, weight: 1}\n"
                                 "    - {name: a, windows: [[0, 1]], joints: {LF_KFE: 1}, weight: 1}\n"),
                   "costs.references[1]", "a cost term name used once");
  expectInputError(writeScenario("bad_velocity", "horizon: 1\ncosts:\n  base_velocity: {linear: [0.3, 0, 0]}\n"),
                   "costs.base_velocity.weights", "required key");
  expectInputError(writeScenario("bad_clearance",
                                 "horizon: 1\ncosts:\n  foot_clearance: {clearance: 0.05, weight: 1, contacts: [LF, XF]}\n"),
                   "costs.foot_clearance.contacts[1]", "no contact point 'XF'");
  expectInputError(writeScenario("bad_solver", "horizon: 1\ncosts: {}\nsolver: {max_iterations: 0}\n"),
                   "solver.max_iterations", "an integer in");
  expectInputError(writeScenario("bad_mpc", "horizon: 1\ncosts: {}\nmpc: {update_period: 0.003}\n"),
                   "mpc.update_period", "a multiple of the plant period");
  expectInputError(writeScenario("bad_disturbance", "horizon: 1\ncosts: {}\nmpc: {disturbances: [{force: [0, 1], start: 1, duration: 1}]}\n"),
                   "mpc.disturbances[0].force", "a list of 3 numbers");
}

TEST(Scenario, FrictionModel) {
  const std::string f = writeScenario("friction", "horizon: 1.0\ncosts: {}\n");
  EXPECT_EQ(loadScenario(f).stepper.contact.friction, FrictionModel::Relaxed);
  EXPECT_EQ(loadScenario(f, {{"contact.friction", "coulomb"}}).stepper.contact.friction, FrictionModel::Coulomb);
  EXPECT_EQ(loadScenario(f, {{"contact.friction", "relaxed"}}).stepper.contact.friction, FrictionModel::Relaxed);
  expectInputError(f, "contact.friction", "relaxed or coulomb (got 'Coulomb')", {{"contact.friction", "Coulomb"}});
  expectInputError(f, "contact.friction", "relaxed or coulomb (got 'exact')", {{"contact.friction", "exact"}});
  expectInputError(writeScenario("friction_list", "horizon: 1.0\ncontact: {friction: [coulomb]}\ncosts: {}\n"),
                   "contact.friction", "a string");
}

TEST(Scenario, MissingOrMalformedFiles) {
  const std::string missing = (fs::temp_directory_path() / "glissade_no_such_scenario.yaml").string();
  expectInputError(missing, "", "cannot read");
  const fs::path bad = fs::temp_directory_path() / "glissade_scenario_test" / "malformed.yaml";
  fs::create_directories(bad.parent_path());
  std::ofstream(bad) << "horizon: [1\n";
  expectInputError(bad.string(), "", "valid YAML");
  // A scenario whose robot file is missing: the error names the robot file.
  const std::string noRobot = (fs::temp_directory_path() / "glissade_scenario_test" / "no_robot.yaml").string();
  std::ofstream(noRobot) << "robot: nowhere/robot.yaml\nhorizon: 1\ncosts: {}\n";
  try {
    loadScenario(noRobot);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find("nowhere/robot.yaml"), std::string::npos);
  }
}

TEST(Sweep, AxesKeepBracketedValuesTogether) {
  const SweepAxis a = parseSweepAxis("costs.goal.base_displacement=[0.5,0,0],[1,0,0]");
  EXPECT_EQ(a.key, "costs.goal.base_displacement");
  ASSERT_EQ(a.values.size(), 2u);
  EXPECT_EQ(a.values[0], "[0.5,0,0]");
  EXPECT_EQ(parseSweepAxis("mu=0.3,0.5,0.7,1.0").values.size(), 4u);
  EXPECT_THROW(parseSweepAxis("mu"), InputError);
  EXPECT_THROW(parseSweepAxis("mu=0.3,,0.5"), InputError);
}

// Runs whose labels would collide ('/' and '_' both become '_') or are too long for a file name
// get directories of their own ("~k"), and every run writes its outputs there.
TEST(Sweep, CollidingAndLongLabelsGetDirectoriesOfTheirOwn) {
  const std::string f = writeScenario("sweep_labels", "horizon: 0.03\ncosts:\n  input: 1e-3\nsolver: {max_iterations: 1}\n");
  const std::string longName(200, 'x');  // past kMaxLabelBytes, within a name's kMaxNameBytes
  const fs::path dir = fs::temp_directory_path() / "glissade_scenario_test" / "sweep_labels_out";
  fs::remove_all(dir);
  const std::vector<SweepRow> rows = runSweep(f, {parseSweepAxis("name=a/b,a_b," + longName + ",a~b")}, dir.string(), SweepOptions{2, 1});
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].label, "name=a_b");
  EXPECT_EQ(rows[1].label, "name=a_b~1");
  EXPECT_EQ(rows[2].label, "name=" + std::string(kMaxLabelBytes - 5 - 2, 'x') + "~2");
  EXPECT_EQ(rows[3].label, "name=a_b~3");  // '~' is not kept, so suffixes never collide with labels
  for (const SweepRow& r : rows) {
    EXPECT_TRUE(r.error.empty() && r.failure.empty()) << r.label << ": " << r.error << r.failure;
    EXPECT_LE(r.label.size(), kMaxLabelBytes);
    EXPECT_TRUE(fs::exists(dir / r.label / "plan.json")) << r.label;
    EXPECT_EQ(r.overrides.at(0).second.size() == longName.size(), &r == &rows[2]);
  }
}

// A run that diverges: its row says why, and the other runs go on; by default nothing is written
// (the sweep failed), with writeFailed the runs that succeeded and the table. (The ground 10 m
// above the robot: valid input whose first rollout diverges.)
TEST(Sweep, ADivergedRunFailsTheSweepAndWritesOnlyWhenAsked) {
  const std::string f = writeScenario("sweep_diverged", "horizon: 0.1\ncosts: {input: 1e-3}\nsolver: {max_iterations: 1}\n");
  const fs::path dir = fs::temp_directory_path() / "glissade_scenario_test" / "sweep_diverged_out";
  fs::remove_all(dir);
  const std::vector<SweepRow> rows = runSweep(f, {parseSweepAxis("contact.ground_height=10,0")}, dir.string(), SweepOptions{1, 1});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].failure.rfind("solver: failed (initial rollout): ", 0), 0u) << rows[0].failure;
  EXPECT_NE(rows[0].failure.find(" 10 m inside the ground"), std::string::npos) << rows[0].failure;
  EXPECT_TRUE(rows[1].failure.empty()) << rows[1].failure;
  EXPECT_TRUE(fs::is_empty(dir)) << "a failed sweep leaves its directory as it was";
  SweepOptions keep{1, 1};
  keep.writeFailed = true;
  const std::vector<SweepRow> again = runSweep(f, {parseSweepAxis("contact.ground_height=10,0")}, dir.string(), keep);
  EXPECT_FALSE(fs::exists(dir / again[0].label));
  EXPECT_TRUE(fs::exists(dir / again[1].label / "plan.json"));
  EXPECT_TRUE(fs::exists(dir / "sweep.csv"));
}

TEST(Sweep, OutputMustBeADirectory) {
  const std::string f = writeScenario("sweep_out", "horizon: 0.03\ncosts: {input: 1e-3}\n");
  const fs::path file = fs::temp_directory_path() / "glissade_scenario_test" / "sweep_out_is_a_file";
  std::ofstream(file) << "x";
  for (const std::string& out : {file.string(), std::string()}) {
    try {
      runSweep(f, {parseSweepAxis("mu=0.5")}, out, SweepOptions{});
      FAIL() << "no error for --out '" << out << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "--out") << e.what();
    }
  }
}

// Bad input in any run, or more runs than kMaxSweepRuns, ends the sweep before anything runs.
TEST(Sweep, BadInputInAnyRunEndsTheSweepBeforeItStarts) {
  const std::string f = writeScenario("sweep_bad", "horizon: 0.03\ncosts: {input: 1e-3}\nsolver: {max_iterations: 1}\n");
  const fs::path dir = fs::temp_directory_path() / "glissade_scenario_test" / "sweep_bad_out";
  fs::remove_all(dir);
  try {
    runSweep(f, {parseSweepAxis("mu=0.5,-1")}, dir.string(), SweepOptions{});
    FAIL() << "no error for mu=-1";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "mu") << e.what();
    EXPECT_NE(std::string(e.what()).find("(in run mu=-1)"), std::string::npos) << e.what();
  }
  std::string many;
  for (int k = 0; k < 101; ++k) {
    if (k) many += ',';
    many += std::to_string(0.1 + 0.001 * k);
  }
  try {
    runSweep(f, {parseSweepAxis("mu=" + many), parseSweepAxis("contact.c2=" + many)}, dir.string(), SweepOptions{});
    FAIL() << "no error for 10201 runs";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--set") << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
}

// A sweep replaces the entries of an earlier one with the same names together: the run
// directories and the table; other entries stay, and no staging folder is left.
TEST(Sweep, TheRunsAndTheTableReplaceTheEarlierOnesTogether) {
  const std::string f = writeScenario("sweep_again", "horizon: 0.03\ncosts: {input: 1e-3}\nsolver: {max_iterations: 1}\n");
  const fs::path dir = fs::temp_directory_path() / "glissade_scenario_test" / "sweep_again_out";
  fs::remove_all(dir);
  fs::create_directories(dir / "mu=0.6");
  std::ofstream(dir / "mu=0.5") << "a file where the run's directory goes";
  std::ofstream(dir / "mu=0.6" / "plan.json") << "an earlier run";
  std::ofstream(dir / "sweep.csv") << "an earlier table";
  std::ofstream(dir / "notes.txt") << "the user's own file";
  const std::vector<SweepRow> rows = runSweep(f, {parseSweepAxis("mu=0.5,0.6")}, dir.string(), SweepOptions{2, 1});
  ASSERT_EQ(rows.size(), 2u);
  for (const SweepRow& r : rows) EXPECT_TRUE(r.error.empty() && r.failure.empty()) << r.error << r.failure;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"mu=0.5", "mu=0.6", "notes.txt", "sweep.csv", "sweep.json"}));
  EXPECT_TRUE(fs::exists(dir / "mu=0.5" / "plan.json"));
  EXPECT_TRUE(fs::exists(dir / "mu=0.6" / "summary.json"));
  std::ifstream table(dir / "sweep.csv");
  std::string header;
  std::getline(table, header);
  EXPECT_EQ(header.rfind("mu,status", 0), 0u) << header;
}

// A short optimization through the whole pipeline: the plan file reads back as written (with the
// contact model, here not the defaults), and the summary has the documented fields.
TEST(Optimization, PlanAndSummaryRoundTrip) {
  const std::string f = writeScenario("short", "horizon: 0.2\ncosts:\n  goal: {base_displacement: [0.02, 0, 0], weights: {base_position: [100, 100, 100]}}\n  input: 1e-3\nsolver: {max_iterations: 3}\n");
  const Scenario s = loadScenario(f, {{"contact.friction", "coulomb"}, {"contact.c2", "25"}, {"contact.drift_compensation", "false"}});
  const OptimizationOutcome o = optimizeScenario(s);
  const fs::path dir = fs::temp_directory_path() / "glissade_scenario_test" / "short_out";
  commitResultFiles(optimizationResultFiles(dir.string(), s, o));
  const LoadedPlan back = readPlanJson((dir / "plan.json").string());
  ASSERT_EQ(back.plan.knots(), s.knots);
  for (int n = 0; n <= s.knots; ++n) EXPECT_LT((back.plan.q[n] - o.plan.q[n]).cwiseAbs().maxCoeff(), 1e-12);
  for (int n = 0; n < s.knots; ++n) EXPECT_LT((back.plan.u[n] - o.plan.u[n]).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(back.plan.modes, o.plan.modes);
  const ContactOptions& c = back.plan.contact;
  EXPECT_EQ(c.friction, FrictionModel::Coulomb);
  EXPECT_EQ(c.c2, 25.0);
  EXPECT_FALSE(c.driftCompensation);
  EXPECT_EQ(c.mu, s.stepper.contact.mu);
  EXPECT_EQ(c.c1, s.stepper.contact.c1);
  EXPECT_EQ(c.c3, s.stepper.contact.c3);
  EXPECT_EQ(c.ground->type(), "flat");
  EXPECT_EQ(c.ground->height(0.0, 0.0), s.stepper.contact.ground->height(0.0, 0.0));
  std::ifstream in(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  for (const char* key : {"scenario", "converged", "iterations", "final_cost", "wall_time", "mean_iteration_rate", "metrics", "history"})
    EXPECT_TRUE(summary.contains(key)) << key;
  for (const char* key : {"base_displacement", "base_yaw_deg", "contacts", "slip_distance", "max_cone_violation", "max_penetration"})
    EXPECT_TRUE(summary["metrics"].contains(key)) << key;
  EXPECT_EQ(summary["metrics"]["contacts"].size(), 4u);
  EXPECT_THROW(readPlanJson((dir / "summary.json").string()), InputError);
  // Every cost term is reported by its name.
  EXPECT_TRUE(summary["final_cost_parts"].contains("goal"));
  EXPECT_TRUE(summary["final_cost_parts"].contains("input"));
  EXPECT_EQ(summary["final_cost_parts"].size(), 2u);

  // A plan of an earlier version (glissade-plan-1: feet, flat ground at contact_model.ground_height)
  // reads back the same, with vertical normals and its ground.
  nlohmann::json old = nlohmann::json::parse(std::ifstream(dir / "plan.json"));
  old["format"] = "glissade-plan-1";
  for (const auto& [from, to] : {std::pair{"contact_positions", "foot_positions"}, std::pair{"contact_forces", "foot_forces"},
                                 std::pair{"contact_velocities", "foot_velocities"}}) {
    old[to] = old[from];
    old.erase(from);
  }
  old["robot"]["feet"] = old["robot"]["contacts"];
  old["robot"].erase("contacts");
  old.erase("contact_normals");
  old.erase("ground");
  old["contact_model"]["ground_height"] = -0.05;
  std::ofstream(dir / "old_plan.json") << old.dump();
  const LoadedPlan earlier = readPlanJson((dir / "old_plan.json").string());
  ASSERT_EQ(earlier.plan.knots(), s.knots);
  EXPECT_EQ(earlier.plan.q, back.plan.q);
  EXPECT_EQ(earlier.plan.contactForces, back.plan.contactForces);
  EXPECT_EQ(earlier.plan.contact.ground->type(), "flat");
  EXPECT_EQ(earlier.plan.contact.ground->height(0.0, 0.0), -0.05);
  for (const Matrix3X& normals : earlier.plan.contactNormals) EXPECT_TRUE(normals.row(2).isOnes(0.0));
}

}  // namespace
}  // namespace glissade
