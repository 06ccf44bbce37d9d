// The shipped robots' nominal poses, through glissade's own kinematics: every foot sphere just
// touches the ground, and ANYmal stands as the public model does.
#include <string>

#include <gtest/gtest.h>

#include "glissade/dynamics/kinematics.hpp"
#include "glissade/model/robot_loader.hpp"

namespace glissade {
namespace {

std::string shipped(const std::string& name) {
  return std::string(GLISSADE_SOURCE_DIR) + "/models/" + name + "/" + name + ".yaml";
}

/// World centre of mass (requires forwardKinematics).
Vec3 centerOfMass(const Model& m, const Data& d) {
  Vec3 c = Vec3::Zero();
  for (int i = 0; i < m.nbodies(); ++i) c += m.body(i).inertia.mass * d.oMi[i].apply(m.body(i).inertia.com);
  return c / m.totalMass();
}

class StandingPose : public ::testing::TestWithParam<const char*> {};

TEST_P(StandingPose, EverySphereTouchesTheGround) {
  const Model m = loadRobot(shipped(GetParam()));
  Data d = m.createData();
  forwardKinematics(m, d, m.qNominal());
  contactKinematics(m, d);
  for (int f = 0; f < m.ncontacts(); ++f)
    EXPECT_NEAR(d.contactPosition(2, f) - m.contacts()[f].radius, 0.0, 1e-9) << m.contacts()[f].name;
}

INSTANTIATE_TEST_SUITE_P(Shipped, StandingPose, ::testing::Values("anymal", "hopper"),
                         [](const auto& info) { return std::string(info.param); });

TEST(AnymalStanding, MatchesThePublicStandingPose) {
  // Public facts (base at z = 0.4792): foot frames at (+-0.3699, +-0.1986, 0), CoM at
  // (-0.0010, -0.0007, 0.4578). glissade stands 0.488097259246 - 0.4792 higher.
  const Model m = loadRobot(shipped("anymal"));
  Data d = m.createData();
  forwardKinematics(m, d, m.qNominal());
  const double lift = m.qNominal()[2] - 0.4792;
  EXPECT_NEAR(lift, 0.0089, 1e-4);
  for (const ContactPoint& foot : m.contacts()) {
    SCOPED_TRACE(foot.name);
    const double sx = foot.name[1] == 'F' ? 1.0 : -1.0, sy = foot.name[0] == 'L' ? 1.0 : -1.0;
    const Vec3 frame = d.oMi[foot.body].apply(foot.offset - Vec3(0.0, 0.0, 0.02325));
    EXPECT_LT((frame - Vec3(0.3699 * sx, 0.1986 * sy, lift)).cwiseAbs().maxCoeff(), 1e-4) << frame.transpose();
  }
  const Vec3 com = centerOfMass(m, d);
  EXPECT_LT((com - Vec3(-0.0010, -0.0007, 0.4578 + lift)).cwiseAbs().maxCoeff(), 1e-4) << com.transpose();
}

TEST(HopperStanding, CenterOfMassAboveTheFoot) {
  const Model m = loadRobot(shipped("hopper"));
  Data d = m.createData();
  forwardKinematics(m, d, m.qNominal());
  contactKinematics(m, d);
  const Vec3 com = centerOfMass(m, d);
  EXPECT_NEAR(com.x(), d.contactPosition(0, 0), 1e-3);
  EXPECT_NEAR(com.y(), d.contactPosition(1, 0), 1e-12);
}

}  // namespace
}  // namespace glissade
