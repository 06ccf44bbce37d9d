// checkModel: our dynamics agree with MuJoCo's on random trees and the shipped robots, and a
// model that differs from MuJoCo's in one physical parameter is caught by the quantity it affects.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "dynamics_fixture.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/sim/check_model.hpp"
#include "glissade/sim/mjcf.hpp"
#include "random_model.hpp"

namespace glissade {
namespace {

using testing::specOf;

constexpr int kRandomTrees = 24;
constexpr int kAnymal = kRandomTrees;

std::vector<testing::TestRobot>& robots() {
  static std::vector<testing::TestRobot> r = testing::testRobots(kRandomTrees, 13);
  return r;
}

// Compares `model` with MuJoCo running the MJCF of `model` changed by `change`.
template <class Change>
CheckModelReport compareWithChanged(const Model& model, Change change) {
  ModelSpec spec = specOf(model);
  change(spec);
  MujocoModel mujoco = MujocoModel::fromXml(toMjcf(Model::build(std::move(spec))));
  CheckModelOptions options;
  options.samples = 20;
  return compareWithMujoco(model, mujoco, options);
}

std::string summary(const CheckModelReport& r) {
  std::ostringstream os;
  for (int k = 0; k < kCheckedQuantityCount; ++k) {
    const auto q = static_cast<CheckedQuantity>(k);
    os << " " << checkedQuantityKey(q) << " " << r[q].relative;
  }
  return os.str();
}

class CheckModelRobot : public ::testing::TestWithParam<int> {};

TEST_P(CheckModelRobot, AgreesWithMujocoToTheTolerance) {
  const auto& [label, model] = robots()[GetParam()];
  CheckModelOptions options;
  options.samples = 100;
  const CheckModelReport report = checkModel(model, options);
  std::cout << "[ errors   ] " << label << " (nv " << model.nv() << "):" << summary(report) << "\n";
  EXPECT_TRUE(report.passed()) << label << summary(report);
  for (const WorstError& w : report.worst) EXPECT_GE(w.sample, 0);
}

INSTANTIATE_TEST_SUITE_P(Robots, CheckModelRobot, ::testing::Range(0, kRandomTrees + 2));

// The other shipped robots (models/): example-robot-data's Solo12 and Bolt, and the project's
// quadruped13 and humanoid, with ANYmal's samples and tolerance.
struct ShippedRobot {
  const char* name;
  const char* leaf;  ///< the last body in depth-first order (a leaf)
};

class CheckModelShippedRobot : public ::testing::TestWithParam<ShippedRobot> {};

TEST_P(CheckModelShippedRobot, AgreesWithMujocoToTheTolerance) {
  const std::string name = GetParam().name;
  const Model model = loadRobot(std::string(GLISSADE_SOURCE_DIR) + "/models/" + name + "/" + name + ".yaml");
  CheckModelOptions options;
  options.samples = 100;
  const CheckModelReport report = checkModel(model, options);
  std::cout << "[ errors   ] " << name << " (nv " << model.nv() << "):" << summary(report) << "\n";
  EXPECT_EQ(report.options.tolerance, 1e-9);
  EXPECT_TRUE(report.passed()) << name << summary(report);
  for (const WorstError& w : report.worst) EXPECT_GE(w.sample, 0);

  // Light robots and light leaves (Solo12's and Bolt's lower legs weigh 31 to 38 g, quadruped13's
  // shank 0.2 kg, the humanoid's forearm 0.99 kg of 45): the tolerance still catches a leaf 0.1 %
  // too heavy, in the mass matrix and bias forces only.
  const int leaf = model.nbodies() - 1;
  ASSERT_EQ(model.body(leaf).name, GetParam().leaf);
  const CheckModelReport mass = compareWithChanged(model, [&](ModelSpec& s) { s.bodies[leaf].inertia.mass *= 1.001; });
  EXPECT_FALSE(mass.passed(CheckedQuantity::MassMatrix)) << name << summary(mass);
  EXPECT_FALSE(mass.passed(CheckedQuantity::BiasForces)) << name << summary(mass);
  EXPECT_TRUE(mass.passed(CheckedQuantity::ContactPositions)) << name << summary(mass);
  EXPECT_TRUE(mass.passed(CheckedQuantity::ContactJacobians)) << name << summary(mass);
}

INSTANTIATE_TEST_SUITE_P(Models, CheckModelShippedRobot,
                         ::testing::Values(ShippedRobot{"solo12", "HR_LOWER_LEG"}, ShippedRobot{"bolt", "FR_LOWER_LEG"},
                                           ShippedRobot{"quadruped13", "RH_SHANK"},
                                           ShippedRobot{"humanoid", "R_FOREARM"}),
                         [](const auto& info) { return std::string(info.param.name); });

// Eight contact points, four on each of the humanoid's feet: one corner moved by 1 um is seen in the
// contact positions only.
TEST(CheckModel, CatchesAHumanoidSoleCornerOneMicrometreOff) {
  const Model model = loadRobot(std::string(GLISSADE_SOURCE_DIR) + "/models/humanoid/humanoid.yaml");
  const CheckModelReport corner = compareWithChanged(model, [](ModelSpec& s) { s.contacts[5].offset.x() += 1e-6; });
  EXPECT_FALSE(corner.passed(CheckedQuantity::ContactPositions)) << summary(corner);
  EXPECT_TRUE(corner.passed(CheckedQuantity::MassMatrix)) << summary(corner);
  EXPECT_TRUE(corner.passed(CheckedQuantity::BiasForces)) << summary(corner);
}

TEST(CheckModel, DetectsAWrongInertia) {
  for (int r : {0, 1, kAnymal}) {
    const Model& model = robots()[r].model;
    const int leaf = model.nbodies() - 1;  // last in depth-first order: a leaf
    const CheckModelReport mass = compareWithChanged(model, [&](ModelSpec& s) { s.bodies[leaf].inertia.mass *= 1.001; });
    EXPECT_FALSE(mass.passed()) << robots()[r].label;
    EXPECT_FALSE(mass.passed(CheckedQuantity::MassMatrix)) << robots()[r].label << summary(mass);
    EXPECT_FALSE(mass.passed(CheckedQuantity::BiasForces)) << robots()[r].label << summary(mass);
    EXPECT_TRUE(mass.passed(CheckedQuantity::ContactPositions)) << robots()[r].label << summary(mass);
    EXPECT_TRUE(mass.passed(CheckedQuantity::ContactJacobians)) << robots()[r].label << summary(mass);

    const CheckModelReport rotational = compareWithChanged(model, [&](ModelSpec& s) {
      s.bodies[0].inertia.inertiaCom(0, 0) *= 1.0001;
    });
    EXPECT_FALSE(rotational.passed(CheckedQuantity::MassMatrix)) << robots()[r].label << summary(rotational);
  }
}

TEST(CheckModel, DetectsWrongGeometry) {
  const Model& model = robots()[kAnymal].model;
  const CheckModelReport foot = compareWithChanged(model, [](ModelSpec& s) { s.contacts[0].offset.z() += 1e-6; });
  EXPECT_FALSE(foot.passed(CheckedQuantity::ContactPositions)) << summary(foot);
  EXPECT_TRUE(foot.passed(CheckedQuantity::MassMatrix)) << summary(foot);

  const CheckModelReport placement = compareWithChanged(model, [](ModelSpec& s) { s.bodies[2].placement.p.x() += 1e-6; });
  EXPECT_FALSE(placement.passed(CheckedQuantity::MassMatrix)) << summary(placement);
  EXPECT_FALSE(placement.passed(CheckedQuantity::ContactPositions)) << summary(placement);

  const CheckModelReport gravity = compareWithChanged(model, [](ModelSpec& s) { s.gravity.z() = -9.80; });
  EXPECT_FALSE(gravity.passed(CheckedQuantity::BiasForces)) << summary(gravity);
  EXPECT_TRUE(gravity.passed(CheckedQuantity::MassMatrix)) << summary(gravity);
}

TEST(CheckModel, RejectsAMujocoModelOfAnotherStructure) {
  MujocoModel other = MujocoModel::fromXml(toMjcf(robots()[0].model));
  EXPECT_THROW(compareWithMujoco(robots()[kAnymal].model, other), std::invalid_argument);

  const Model& model = robots()[kAnymal].model;
  ModelSpec renamed = specOf(model);
  renamed.bodies[1].jointName = "renamed";
  MujocoModel mujoco = MujocoModel::fromXml(toMjcf(Model::build(std::move(renamed))));
  try {
    compareWithMujoco(model, mujoco);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(model.body(1).jointName), std::string::npos) << e.what();
  }
}

TEST(CheckModel, RejectsOutOfRangeOptions) {
  CheckModelOptions options;
  options.samples = 0;
  EXPECT_THROW(checkModel(robots()[0].model, options), std::invalid_argument);
  options.samples = 1;
  options.tolerance = -1.0;
  EXPECT_THROW(checkModel(robots()[0].model, options), std::invalid_argument);
}

TEST(CheckModel, IsReproducibleForASeed) {
  CheckModelOptions options;
  options.samples = 10;
  options.seed = 5;
  const CheckModelReport a = checkModel(robots()[2].model, options), b = checkModel(robots()[2].model, options);
  for (int k = 0; k < kCheckedQuantityCount; ++k) {
    EXPECT_EQ(a.worst[k].relative, b.worst[k].relative);
    EXPECT_EQ(a.worst[k].sample, b.worst[k].sample);
  }
}

TEST(CheckModelJson, HasTheFourQuantitiesAndTheVerdict) {
  CheckModelOptions options;
  options.samples = 5;
  const CheckModelReport report = checkModel(robots()[kAnymal].model, options);
  const nlohmann::json j = nlohmann::json::parse(toJson(report));
  EXPECT_EQ(j.at("model"), "anymal");
  EXPECT_EQ(j.at("samples"), 5);
  EXPECT_EQ(j.at("tolerance"), 1e-9);
  EXPECT_EQ(j.at("passed"), report.passed());
  ASSERT_EQ(j.at("quantities").size(), 4u);
  for (int k = 0; k < kCheckedQuantityCount; ++k) {
    const auto q = static_cast<CheckedQuantity>(k);
    const nlohmann::json& e = j.at("quantities").at(std::string(checkedQuantityKey(q)));
    EXPECT_EQ(e.at("worst_relative_error").get<double>(), report[q].relative);
    EXPECT_EQ(e.at("sample"), report[q].sample);
    EXPECT_EQ(e.at("passed"), report.passed(q));
  }
}

}  // namespace
}  // namespace glissade
