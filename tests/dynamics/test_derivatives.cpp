// Analytic derivatives of the RNEA (with foot forces) and of the foot kinematics against central
// finite differences on the configuration manifold (q (+) dq), on random trees and shipped robots.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "dynamics_fixture.hpp"
#include "glissade/dynamics/crba.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/dynamics/kinematics_derivatives.hpp"
#include "glissade/dynamics/rnea.hpp"
#include "glissade/dynamics/rnea_derivatives.hpp"
#include "glissade/model/data.hpp"
#include "glissade/numerics/finite_differences.hpp"

namespace glissade {
namespace {

using testing::randomVector;

std::vector<testing::TestRobot>& robots() {
  static std::vector<testing::TestRobot> r = testing::testRobots(8, 7);
  return r;
}

class Derivatives : public ::testing::TestWithParam<int> {
 protected:
  const Model& model() const { return robots()[GetParam()].model; }
  const std::string& label() const { return robots()[GetParam()].label; }
};

constexpr double kTolerance = 1e-7;  // FD with h = 1e-6: truncation ~1e-12 x third derivative

TEST_P(Derivatives, RneaMatchesFiniteDifferences) {
  const Model& m = model();
  Data data = m.createData();
  std::mt19937 rng(11);
  const int nv = m.nv();
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(m, rng);
    const Eigen::VectorXd v = randomVector(nv, rng), a = randomVector(nv, rng);
    const Eigen::VectorXd F = randomVector(3 * m.ncontacts(), rng, 20.0);
    forwardKinematics(m, data, q);
    contactKinematics(m, data);
    rneaDerivatives(m, data, v, a, F);
    const Eigen::MatrixXd dq = data.dtau_dq, dv = data.dtau_dv, da = data.M;
    const Eigen::VectorXd tau = data.tau;

    auto tauOf = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv, const Eigen::VectorXd& aa) {
      forwardKinematics(m, data, qq);
      contactKinematics(m, data);
      rnea(m, data, vv, aa, F);
      return Eigen::VectorXd(data.tau);
    };
    EXPECT_LT(fd::relativeError(tau, tauOf(q, v, a)), 1e-12) << label();
    const Eigen::MatrixXd dqFd = fd::centralDifference(
        [&](const Eigen::VectorXd& qq, Eigen::VectorXd& y) { y = tauOf(qq, v, a); }, q, nv,
        fd::configurationRetraction(m), nv, fd::euclideanDifference());
    const Eigen::MatrixXd dvFd =
        fd::centralDifference([&](const Eigen::VectorXd& vv, Eigen::VectorXd& y) { y = tauOf(q, vv, a); }, v);
    const Eigen::MatrixXd daFd =
        fd::centralDifference([&](const Eigen::VectorXd& aa, Eigen::VectorXd& y) { y = tauOf(q, v, aa); }, a);
    EXPECT_LT(fd::relativeError(dq, dqFd), kTolerance) << label();
    EXPECT_LT(fd::relativeError(dv, dvFd), kTolerance) << label();
    EXPECT_LT(fd::relativeError(da, daFd), kTolerance) << label();
  }
}

TEST_P(Derivatives, RneaWithoutFootForcesMatchesFiniteDifferences) {
  const Model& m = model();
  Data data = m.createData();
  std::mt19937 rng(12);
  const int nv = m.nv();
  const Eigen::VectorXd q = randomConfiguration(m, rng);
  const Eigen::VectorXd v = randomVector(nv, rng), a = randomVector(nv, rng);
  forwardKinematics(m, data, q);
  rneaDerivatives(m, data, v, a);
  const Eigen::MatrixXd dq = data.dtau_dq;
  const Eigen::MatrixXd dqFd = fd::centralDifference(
      [&](const Eigen::VectorXd& qq, Eigen::VectorXd& y) {
        forwardKinematics(m, data, qq);
        rnea(m, data, v, a);
        y = data.tau;
      },
      q, nv, fd::configurationRetraction(m), nv, fd::euclideanDifference());
  EXPECT_LT(fd::relativeError(dq, dqFd), kTolerance) << label();
}

TEST_P(Derivatives, FootVelocityMatchesFiniteDifferences) {
  const Model& m = model();
  Data data = m.createData();
  std::mt19937 rng(13);
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(m, rng);
    const Eigen::VectorXd v = randomVector(m.nv(), rng);
    forwardKinematics(m, data, q);
    contactKinematics(m, data);
    contactVelocityDerivative(m, data, v);
    const Eigen::MatrixXd d = data.dContactVelocity_dq;
    const Eigen::MatrixXd dFd = fd::centralDifference(
        [&](const Eigen::VectorXd& qq, Eigen::VectorXd& y) {
          forwardKinematics(m, data, qq);
          contactKinematics(m, data);
          y = data.contactJacobian * v;
        },
        q, m.nv(), fd::configurationRetraction(m), 3 * m.ncontacts(), fd::euclideanDifference());
    EXPECT_LT(fd::relativeError(d, dFd), kTolerance) << label();
  }
}

TEST_P(Derivatives, FootForceMatchesFiniteDifferences) {
  const Model& m = model();
  Data data = m.createData();
  std::mt19937 rng(14);
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(m, rng);
    const Eigen::VectorXd F = randomVector(3 * m.ncontacts(), rng, 20.0);
    forwardKinematics(m, data, q);
    contactKinematics(m, data);
    contactForceDerivative(m, data, F);
    const Eigen::MatrixXd d = data.dContactForce_dq;
    const Eigen::MatrixXd dFd = fd::centralDifference(
        [&](const Eigen::VectorXd& qq, Eigen::VectorXd& y) {
          forwardKinematics(m, data, qq);
          contactKinematics(m, data);
          y = data.contactJacobian.transpose() * F;
        },
        q, m.nv(), fd::configurationRetraction(m), m.nv(), fd::euclideanDifference());
    EXPECT_LT(fd::relativeError(d, dFd), kTolerance) << label();
  }
}

TEST_P(Derivatives, NothingAllocates) {
  const Model& m = model();
  Data data = m.createData();
  std::mt19937 rng(15);
  const Eigen::VectorXd q = randomConfiguration(m, rng);
  const Eigen::VectorXd v = randomVector(m.nv(), rng), a = randomVector(m.nv(), rng);
  const Eigen::VectorXd F = randomVector(3 * m.ncontacts(), rng);
  testing::AllocationCounter counter;
  forwardKinematics(m, data, q);
  contactKinematics(m, data);
  rneaDerivatives(m, data, v, a, F);
  rneaDerivatives(m, data, v, a);
  contactVelocityDerivative(m, data, v);
  contactForceDerivative(m, data, F);
  EXPECT_EQ(counter.count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Robots, Derivatives, ::testing::Range(0, 10));

}  // namespace
}  // namespace glissade
