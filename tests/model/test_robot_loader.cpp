// loadRobot on the shipped robots and on hand-written fixtures (tests/model/data): joint kinds,
// fixed-joint merging, locked joints, body order, limits, feet, nominal pose.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "glissade/model/robot_loader.hpp"

namespace glissade {
namespace {

const std::string kSource = GLISSADE_SOURCE_DIR;
std::string shipped(const std::string& name) { return kSource + "/models/" + name + "/" + name + ".yaml"; }
std::string fixture(const std::string& file) { return kSource + "/tests/model/data/" + file; }

Mat3 Rx(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 Ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 Rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

/// Rotational inertia about the centre of mass, in the body frame.
Vec3 inertiaDiagonal(const BodySpec& b) { return b.inertia.inertiaCom.diagonal(); }

/// Every joint of the nominal pose within its limits, and a unit quaternion.
void expectValidNominal(const Model& m) {
  const Eigen::VectorXd& q = m.qNominal();
  ASSERT_EQ(q.size(), m.nq());
  EXPECT_NEAR(q.segment<4>(3).norm(), 1.0, 1e-12);
  for (int j = 0; j < m.nu(); ++j) {
    EXPECT_GE(q[7 + j], m.positionLower()[j]) << m.jointNames()[j];
    EXPECT_LE(q[7 + j], m.positionUpper()[j]) << m.jointNames()[j];
  }
}

// ------------------------------------------------------------------------------------------
// ANYmal B: the "Pinocchio view" table of the public facts.

struct PinocchioBody {
  const char* joint;
  double mass;
  Vec3 com;
  Vec3 inertiaDiag;
};

TEST(AnymalModel, SizesAndJointOrder) {
  const Model m = loadRobot(shipped("anymal"));
  EXPECT_EQ(m.name(), "anymal");
  EXPECT_EQ(m.nq(), 19);
  EXPECT_EQ(m.nv(), 18);
  EXPECT_EQ(m.nu(), 12);
  EXPECT_EQ(m.nbodies(), 13);
  EXPECT_THAT(m.jointNames(), ::testing::ElementsAre("LF_HAA", "LF_HFE", "LF_KFE", "LH_HAA", "LH_HFE", "LH_KFE",
                                                      "RF_HAA", "RF_HFE", "RF_KFE", "RH_HAA", "RH_HFE", "RH_KFE"));
  EXPECT_EQ(m.body(0).name, "base");
  EXPECT_TRUE(m.lockedJoints().empty());
}

TEST(AnymalModel, MergedBodiesMatchPinocchio) {
  const Model m = loadRobot(shipped("anymal"));
  EXPECT_NEAR(m.totalMass(), 30.4754, 1e-4);
  const BodySpec& base = m.body(0);
  EXPECT_NEAR(base.inertia.mass, 16.8435, 1e-4);
  EXPECT_LT((base.inertia.com - Vec3(-0.0018, -0.0012, 0.0506)).cwiseAbs().maxCoeff(), 1e-4)
      << base.inertia.com.transpose();
  EXPECT_LT((inertiaDiagonal(base) - Vec3(0.2185, 0.6404, 0.6244)).cwiseAbs().maxCoeff(), 1e-4);

  const std::vector<PinocchioBody> table = {
      {"LF_HAA", 1.4246, {0.0645, -0.0038, -0.0002}, {0.0024, 0.0023, 0.0020}},
      {"LF_HFE", 1.6350, {-0.0039, 0.0542, -0.2146}, {0.0120, 0.0121, 0.0025}},
      {"LF_KFE", 0.3484, {0.0589, -0.0109, -0.0987}, {0.0069, 0.0078, 0.0010}},
      {"LH_HAA", 1.4246, {-0.0645, -0.0038, -0.0002}, {0.0024, 0.0023, 0.0020}},
      {"LH_HFE", 1.6350, {0.0039, 0.0542, -0.2146}, {0.0120, 0.0121, 0.0025}},
      {"LH_KFE", 0.3484, {-0.0589, -0.0109, -0.0987}, {0.0069, 0.0078, 0.0010}},
      {"RF_HAA", 1.4246, {0.0645, 0.0038, -0.0002}, {0.0024, 0.0023, 0.0020}},
      {"RF_HFE", 1.6350, {-0.0039, -0.0542, -0.2146}, {0.0120, 0.0121, 0.0025}},
      {"RF_KFE", 0.3484, {0.0589, 0.0109, -0.0987}, {0.0069, 0.0078, 0.0010}},
      {"RH_HAA", 1.4246, {-0.0645, 0.0038, -0.0002}, {0.0024, 0.0023, 0.0020}},
      {"RH_HFE", 1.6350, {0.0039, -0.0542, -0.2146}, {0.0120, 0.0121, 0.0025}},
      {"RH_KFE", 0.3484, {-0.0589, 0.0109, -0.0987}, {0.0069, 0.0078, 0.0010}},
  };
  for (const PinocchioBody& row : table) {
    SCOPED_TRACE(row.joint);
    const int j = m.jointIndex(row.joint);
    ASSERT_GE(j, 0);
    const BodySpec& b = m.body(j + 1);
    EXPECT_NEAR(b.inertia.mass, row.mass, 1e-4);
    // The facts round the merged COMs to 1e-4 and the per-link COMs they are merged from too.
    EXPECT_LT((b.inertia.com - row.com).cwiseAbs().maxCoeff(), 1e-4) << b.inertia.com.transpose();
    EXPECT_LT((inertiaDiagonal(b) - row.inertiaDiag).cwiseAbs().maxCoeff(), 1e-4) << inertiaDiagonal(b).transpose();
  }
}

TEST(AnymalModel, JointPlacementsAxesAndLimits) {
  const Model m = loadRobot(shipped("anymal"));
  for (const char* leg : {"LF", "LH", "RF", "RH"}) {
    SCOPED_TRACE(leg);
    const double sx = leg[1] == 'F' ? 1.0 : -1.0, sy = leg[0] == 'L' ? 1.0 : -1.0;
    const std::string prefix = leg;
    const int haa = m.jointIndex(prefix + "_HAA") + 1, hfe = m.jointIndex(prefix + "_HFE") + 1,
              kfe = m.jointIndex(prefix + "_KFE") + 1;
    EXPECT_EQ(m.body(haa).parent, 0);
    EXPECT_EQ(m.body(hfe).parent, haa);
    EXPECT_EQ(m.body(kfe).parent, hfe);
    EXPECT_EQ(m.body(haa).name, prefix + "_HIP");
    EXPECT_EQ(m.body(kfe).name, prefix + "_SHANK");
    EXPECT_TRUE(m.body(haa).placement.p.isApprox(Vec3(0.277 * sx, 0.116 * sy, 0.0), 1e-12));
    EXPECT_TRUE(m.body(hfe).placement.p.isApprox(Vec3(0.0635 * sx, 0.041 * sy, 0.0), 1e-12));
    EXPECT_TRUE(m.body(kfe).placement.p.isApprox(Vec3(0.0, 0.109 * sy, -0.25), 1e-12));
    for (int i : {haa, hfe, kfe}) {
      EXPECT_TRUE(m.body(i).placement.R.isIdentity(1e-15));
      EXPECT_EQ(m.body(i).jointType, JointType::Revolute);
    }
    EXPECT_EQ(m.body(haa).axis, Vec3::UnitX());
    EXPECT_EQ(m.body(hfe).axis, Vec3::UnitY());
    EXPECT_EQ(m.body(kfe).axis, Vec3::UnitY());
  }
  EXPECT_TRUE(m.positionLower().isConstant(-9.42));
  EXPECT_TRUE(m.positionUpper().isConstant(9.42));
  EXPECT_TRUE(m.velocityLimit().isConstant(15.0));
  EXPECT_TRUE(m.effortLimit().isConstant(80.0));
}

TEST(AnymalModel, FeetAndNominalPose) {
  const Model m = loadRobot(shipped("anymal"));
  ASSERT_EQ(m.ncontacts(), 4);
  const std::vector<std::string> names = {"LF", "LH", "RF", "RH"};
  for (int f = 0; f < 4; ++f) {
    const ContactPoint& foot = m.contacts()[f];
    SCOPED_TRACE(names[f]);
    EXPECT_EQ(foot.name, names[f]);
    EXPECT_EQ(foot.radius, 0.031);
    EXPECT_EQ(m.body(foot.body).jointName, names[f] + "_KFE");
    // shank -> adapter -> foot frame, then 0.02325 up the foot frame's z.
    const double sx = names[f][1] == 'F' ? 1.0 : -1.0, sy = names[f][0] == 'L' ? 1.0 : -1.0;
    EXPECT_TRUE(foot.offset.isApprox(Vec3(0.1 * sx, -0.02 * sy, -0.32125 + 0.02325), 1e-12)) << foot.offset.transpose();
  }
  expectValidNominal(m);
  Eigen::VectorXd q(19);
  q << 0, 0, 0.488097259246, 0, 0, 0, 1,  //
      -0.1, 0.7, -1.0, -0.1, -0.7, 1.0, 0.1, 0.7, -1.0, 0.1, -0.7, 1.0;
  EXPECT_EQ(m.qNominal(), q);
}

// ------------------------------------------------------------------------------------------
// Hopper.

TEST(HopperModel, Everything) {
  const Model m = loadRobot(shipped("hopper"));
  EXPECT_EQ(m.name(), "hopper");
  EXPECT_EQ(m.nq(), 10);
  EXPECT_EQ(m.nv(), 9);
  EXPECT_EQ(m.nu(), 3);
  EXPECT_THAT(m.jointNames(), ::testing::ElementsAre("HAA", "HFE", "KFE"));
  EXPECT_NEAR(m.totalMass(), 2.75, 1e-12);
  EXPECT_EQ(m.body(1).axis, Vec3::UnitX());
  EXPECT_EQ(m.body(2).axis, Vec3::UnitY());
  EXPECT_EQ(m.body(3).axis, Vec3::UnitY());
  ASSERT_EQ(m.ncontacts(), 1);
  EXPECT_EQ(m.contacts()[0].name, "foot");
  EXPECT_EQ(m.contacts()[0].body, 3);
  EXPECT_EQ(m.contacts()[0].radius, 0.02);
  EXPECT_TRUE(m.contacts()[0].offset.isApprox(Vec3(0.0, 0.0, -0.2), 1e-15));
  EXPECT_EQ(m.effortLimit(), Eigen::Vector3d(10, 15, 15));
  EXPECT_TRUE(m.velocityLimit().isConstant(20.0));
  EXPECT_EQ(m.positionLower(), Eigen::Vector3d(-0.6, -1.6, -2.6));
  EXPECT_EQ(m.positionUpper(), Eigen::Vector3d(0.6, 1.6, 0.1));
  expectValidNominal(m);
  EXPECT_EQ(m.qNominal().tail<3>(), Eigen::Vector3d(0.0, 0.5, -1.0));
}

// ------------------------------------------------------------------------------------------
// The fixture robot tests/model/data/leg.urdf.

TEST(LoadRobot, BodyOrderFollowsTheFile) {
  // Sorted by joint name (as urdfdom and Pinocchio list children) base_to_mount -> hip would come
  // before tail; the file has the tail first.
  const Model m = loadRobot(fixture("leg.yaml"));
  EXPECT_THAT(m.jointNames(), ::testing::ElementsAre("tail", "hip", "knee", "slide"));
  EXPECT_EQ(m.nq(), 11);
  EXPECT_EQ(m.nv(), 10);
  EXPECT_EQ(m.nbodies(), 5);
  EXPECT_EQ(m.body(1).name, "tail");
  EXPECT_EQ(m.body(2).name, "hip");
  EXPECT_EQ(m.body(2).parent, 0);
  EXPECT_EQ(m.body(3).parent, 2);
  EXPECT_EQ(m.body(4).parent, 3);
}

TEST(LoadRobot, FixedJointMergeMatchesHandComputation) {
  const Model m = loadRobot(fixture("leg.yaml"));
  // base (2 kg at 0, diag .1 .2 .3) + payload (2 kg at (0.2, 0, 0), diag .01 .02 .03 turned 90 deg
  // about z, i.e. diag .02 .01 .03) + mount (no inertial). COM (0.1, 0, 0); each mass is 0.1 m
  // from it along x: 2 * 2 kg * 0.01 m^2 = 0.04 added about y and z.
  const Inertia& I = m.body(0).inertia;
  EXPECT_DOUBLE_EQ(I.mass, 4.0);
  EXPECT_TRUE(I.com.isApprox(Vec3(0.1, 0.0, 0.0), 1e-15));
  const Mat3 expected = Vec3(0.12, 0.25, 0.37).asDiagonal();
  EXPECT_TRUE(I.inertiaCom.isApprox(expected, 1e-12)) << I.inertiaCom;
  EXPECT_NEAR(m.totalMass(), 4.7, 1e-12);
}

TEST(LoadRobot, PlacementsComposeThroughFixedFrames) {
  const Model m = loadRobot(fixture("leg.yaml"));
  // hip hangs from mount (base + (0.1, 0, 0), Rz(pi/2)); its origin is (0, 0.05, 0) with
  // rpy (0.3, -0.2, 0.5), i.e. R = Rz(0.5) Ry(-0.2) Rx(0.3).
  const SE3& X = m.body(2).placement;
  EXPECT_TRUE(X.p.isApprox(Vec3(0.05, 0.0, 0.0), 1e-15)) << X.p.transpose();
  EXPECT_TRUE(X.R.isApprox(Rz(M_PI / 2) * Rz(0.5) * Ry(-0.2) * Rx(0.3), 1e-15));
  EXPECT_FALSE(X.R.isApprox(Rz(M_PI / 2) * Rx(0.3) * Ry(-0.2) * Rz(0.5), 1e-3));
  // A foot on a fixed link of the base: payload frame offset (0.1, 0, 0) is base (0.2, 0.1, 0).
  ASSERT_EQ(m.ncontacts(), 2);
  const ContactPoint& nose = m.contacts()[1];
  EXPECT_EQ(nose.name, "nose");
  EXPECT_EQ(nose.body, 0);
  EXPECT_TRUE(nose.offset.isApprox(Vec3(0.2, 0.1, 0.0), 1e-15)) << nose.offset.transpose();
  EXPECT_EQ(nose.radius, 0.05);
  // A foot two fixed joints below the slide: rod -> ankle (0, 0, -0.1) -> toe (0.02, 0, 0).
  const ContactPoint& toe = m.contacts()[0];
  EXPECT_EQ(toe.body, 4);
  EXPECT_TRUE(toe.offset.isApprox(Vec3(0.02, 0.0, -0.1), 1e-15));
  EXPECT_EQ(toe.radius, 0.01);
}

TEST(LoadRobot, JointKindsAxesAndLimits) {
  const Model m = loadRobot(fixture("leg.yaml"));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(m.body(2).axis, Vec3::UnitX());  // "2 0 0" normalized
  EXPECT_EQ(m.body(2).jointType, JointType::Revolute);
  EXPECT_EQ(m.body(3).jointType, JointType::Revolute);  // continuous
  EXPECT_EQ(m.body(4).jointType, JointType::Prismatic);
  EXPECT_EQ(m.body(4).axis, Vec3(0.0, 0.0, -1.0));
  EXPECT_EQ(m.positionLower(), Eigen::Vector4d(-0.5, -1.0, -inf, 0.0));
  EXPECT_EQ(m.positionUpper(), Eigen::Vector4d(0.5, 1.0, inf, 0.05));
  EXPECT_EQ(m.effortLimit(), Eigen::Vector4d(1, 10, 8, 50));  // map, permuted to the joint order
  EXPECT_TRUE(m.velocityLimit().isConstant(5.0));
  Eigen::VectorXd q(11);
  q << 0, 0, 0.5, 0, 0, 0, 1, 0.0, 0.0, 0.3, 0.01;
  EXPECT_EQ(m.qNominal(), q);  // base_orientation defaults to identity
}

TEST(LoadRobot, LockedJointsAreMergedAtTheirValue) {
  const Model m = loadRobot(fixture("leg_locked.yaml"));
  EXPECT_THAT(m.jointNames(), ::testing::ElementsAre("tail", "hip"));
  EXPECT_EQ(m.nv(), 8);
  EXPECT_EQ(m.nq(), 9);
  ASSERT_EQ(m.lockedJoints().size(), 2u);
  EXPECT_EQ(m.lockedJoints()[0].name, "knee");
  EXPECT_EQ(m.lockedJoints()[0].value, 0.5);
  EXPECT_EQ(m.lockedJoints()[1].name, "slide");
  EXPECT_EQ(m.lockedJoints()[1].value, 0.03);
  EXPECT_EQ(m.effortLimit(), Eigen::Vector2d(1, 10));

  // The toe is now on the hip body: knee origin (0, 0, -0.2), Ry(0.5), then in the shin
  // slide origin (0, 0, -0.1), slide by 0.03 along -z, ankle (0, 0, -0.1), toe (0.02, 0, 0).
  const Vec3 kneeOrigin(0.0, 0.0, -0.2);
  const Vec3 toeInShin(0.02, 0.0, -0.23);
  const ContactPoint& toe = m.contacts()[0];
  EXPECT_EQ(toe.body, 2);
  EXPECT_TRUE(toe.offset.isApprox(kneeOrigin + Ry(0.5) * toeInShin, 1e-15)) << toe.offset.transpose();

  // Hip body = hip (0.3 kg) + shin (0.2 kg) + rod (0.1 kg) at their locked places.
  const Inertia& I = m.body(2).inertia;
  EXPECT_DOUBLE_EQ(I.mass, 0.6);
  const Vec3 hipCom(0.0, 0.0, -0.05);
  const Vec3 shinCom = kneeOrigin + Ry(0.5) * Vec3(0.0, 0.0, -0.05);
  const Vec3 rodCom = kneeOrigin + Ry(0.5) * Vec3(0.0, 0.0, -0.1 - 0.03 - 0.05);
  EXPECT_TRUE(I.com.isApprox((0.3 * hipCom + 0.2 * shinCom + 0.1 * rodCom) / 0.6, 1e-14)) << I.com.transpose();

  const Eigen::Vector4d quat(0.0, 0.0, 0.6, 0.8);
  EXPECT_EQ(m.qNominal().segment<4>(3), quat);
}

}  // namespace
}  // namespace glissade
