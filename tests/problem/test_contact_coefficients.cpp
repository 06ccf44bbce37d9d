// The contact coefficients derived from the robot (problem/contact_coefficients.hpp): ANYmal gets
// the paper's values exactly; every shipped robot gets c3 G_nn = 30 and c2 L = 10 up to the
// rounding, with G_nn computed here by the textbook formula; mass-scaled copies scale c3 with
// their mass and keep c2; scenarios take them as defaults and keep a value the file gives.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <Eigen/Dense>

#include "glissade/dynamics/crba.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/io/scenario.hpp"
#include "glissade/model/robot_loader.hpp"
#include "glissade/problem/contact_coefficients.hpp"
#include "scaled_robot.hpp"

namespace glissade {
namespace {

const std::string kSource = GLISSADE_SOURCE_DIR;

std::string robotFile(const std::string& name) { return kSource + "/models/" + name + "/" + name + ".yaml"; }

// Mean of e_z^T J M^-1 J^T e_z over the contact points within 1 cm of the lowest at the nominal
// pose, with the dense inverse.
double denseFootMobility(const Model& m) {
  Data data = m.createData();
  forwardKinematics(m, data, m.qNominal());
  contactKinematics(m, data);
  crba(m, data);
  const Eigen::MatrixXd G = data.contactJacobian * data.M.inverse() * data.contactJacobian.transpose();
  Eigen::VectorXd height(m.ncontacts());
  for (int c = 0; c < m.ncontacts(); ++c) height[c] = data.contactPosition(2, c) - m.contact(c).radius;
  double sum = 0.0;
  int n = 0;
  for (int c = 0; c < m.ncontacts(); ++c)
    if (height[c] < height.minCoeff() + 0.01) {
      sum += G(3 * c + 2, 3 * c + 2);
      ++n;
    }
  return sum / n;
}

TEST(ContactCoefficients, AnymalGetsThePapersValues) {
  for (const std::string& file : {robotFile("anymal"), kSource + "/models/anymal/anymal_locked_haa.yaml"}) {
    const ContactCoefficients c = robotContactCoefficients(loadRobot(file));
    EXPECT_EQ(c.c2, 20.0) << file;
    EXPECT_EQ(c.c3, 10.0) << file;
  }
}

TEST(ContactCoefficients, GiveEveryShippedRobotTheSameRelativeCorrection) {
  struct Expected {
    const char* robot;
    double c2, c3;
  };
  for (const Expected& e : {Expected{"anymal", 20, 10}, Expected{"solo12", 46, 1.0}, Expected{"quadruped13", 33, 5.0},
                            Expected{"bolt", 31, 0.73}, Expected{"humanoid", 14, 6.5}, Expected{"hopper", 22, 3.3}}) {
    const Model m = loadRobot(robotFile(e.robot));
    const ContactCoefficients c = robotContactCoefficients(m);
    EXPECT_EQ(c.c2, e.c2) << e.robot;
    EXPECT_EQ(c.c3, e.c3) << e.robot;
    // Two significant digits: within 5% of the unrounded rule.
    EXPECT_NEAR(c.c3 * denseFootMobility(m) / kCorrectionRatio, 1.0, 0.05) << e.robot;
    EXPECT_NEAR(c.c2 * m.legLength() / kSharpnessLegLengths, 1.0, 0.05) << e.robot;
  }
}

TEST(ContactCoefficients, ScaleWithTheMassOfAScaledCopy) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "glissade_contact_coefficients";
  std::filesystem::create_directories(dir);
  for (const double scale : {1.0 / 30.48, 100.0 / 30.48}) {
    const Model m = loadRobot(testing::writeMassScaledRobot(robotFile("anymal"), scale, dir).string());
    const ContactCoefficients c = robotContactCoefficients(m);
    EXPECT_EQ(c.c2, 20.0);
    EXPECT_NEAR(c.c3 / (10.0 * scale), 1.0, 0.05) << m.totalMass() << " kg";
  }
  std::filesystem::remove_all(dir);
}

TEST(ContactCoefficients, AreTheScenarioDefaultsAndTheFileWins) {
  const std::string bolt = kSource + "/scenarios/bolt_side_shift.yaml";
  const Scenario own = loadScenario(bolt);
  EXPECT_EQ(own.stepper.contact.c2, 31.0);
  EXPECT_EQ(own.stepper.contact.c3, 0.73);
  const Scenario given = loadScenario(bolt, {{"contact.c3", "2"}, {"contact.c2", "25"}});
  EXPECT_EQ(given.stepper.contact.c2, 25.0);
  EXPECT_EQ(given.stepper.contact.c3, 2.0);
}

}  // namespace
}  // namespace glissade
