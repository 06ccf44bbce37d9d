// Kinematics, CRBA, RNEA and the mass-matrix factorization: internal consistency and finite
// differences on the configuration manifold, on random trees and the shipped robots.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "allocation_counter.hpp"
#include "dynamics_fixture.hpp"
#include "glissade/dynamics/crba.hpp"
#include "glissade/dynamics/kinematics.hpp"
#include "glissade/dynamics/mass_matrix_factorization.hpp"
#include "glissade/dynamics/rnea.hpp"
#include "glissade/model/data.hpp"
#include "glissade/numerics/finite_differences.hpp"

namespace glissade {
namespace {

using testing::randomVector;

class Dynamics : public ::testing::TestWithParam<int> {};

std::vector<testing::TestRobot>& robots() {
  static std::vector<testing::TestRobot> r = testing::testRobots(8, 42);
  return r;
}

void computeAll(const Model& model, Data& data, const Eigen::VectorXd& q) {
  forwardKinematics(model, data, q);
  contactKinematics(model, data);
  crba(model, data);
}

TEST_P(Dynamics, FootJacobianMatchesFiniteDifferences) {
  const Model& model = robots()[GetParam()].model;
  Data data = model.createData();
  std::mt19937 rng(1);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    computeAll(model, data, q);
    const Eigen::MatrixXd J = data.contactJacobian;
    auto positions = [&](const Eigen::VectorXd& qq, Eigen::VectorXd& y) {
      forwardKinematics(model, data, qq);
      contactKinematics(model, data);
      y = Eigen::Map<const Eigen::VectorXd>(data.contactPosition.data(), 3 * model.ncontacts());
    };
    const Eigen::MatrixXd Jfd = fd::centralDifference(positions, q, model.nv(), fd::configurationRetraction(model),
                                                      3 * model.ncontacts(), fd::euclideanDifference());
    EXPECT_LT(fd::relativeError(J, Jfd), 1e-8) << robots()[GetParam()].label;
  }
}

TEST_P(Dynamics, MassMatrixIsSymmetricPositiveDefiniteAndMatchesRnea) {
  const Model& model = robots()[GetParam()].model;
  Data data = model.createData();
  std::mt19937 rng(2);
  const int nv = model.nv();
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = randomVector(nv, rng);
    computeAll(model, data, q);
    const Eigen::MatrixXd M = data.M;
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
    // rnea is affine in a with slope M.
    Eigen::VectorXd h(nv);
    nonlinearEffects(model, data, v, h);
    for (int k = 0; k < nv; ++k) {
      rnea(model, data, v, Eigen::VectorXd::Unit(nv, k));
      EXPECT_LT((data.tau - h - M.col(k)).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + M.norm()));
    }
  }
}

// Kinetic energy T = 1/2 v^T M v and Lagrange's equations: along q(t) = q (+) t v with
// acceleration zero, d/dt (dT/dv) - dT/dq + dV/dq = h(q, v). Check h through its gravity part:
// h(q, 0) = dV/dq, V the potential energy, by finite differences.
TEST_P(Dynamics, GravityTermIsTheGradientOfThePotential) {
  const Model& model = robots()[GetParam()].model;
  Data data = model.createData();
  std::mt19937 rng(3);
  auto potential = [&](const Eigen::VectorXd& q, Eigen::VectorXd& y) {
    forwardKinematics(model, data, q);
    double V = 0.0;
    for (int i = 0; i < model.nbodies(); ++i)
      V -= model.body(i).inertia.mass * model.gravity().dot(data.oMi[i].apply(model.body(i).inertia.com));
    y = Eigen::VectorXd::Constant(1, V);
  };
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    forwardKinematics(model, data, q);
    Eigen::VectorXd g(model.nv());
    nonlinearEffects(model, data, Eigen::VectorXd::Zero(model.nv()), g);
    const Eigen::MatrixXd dV = fd::centralDifference(potential, q, model.nv(), fd::configurationRetraction(model), 1,
                                                     fd::euclideanDifference());
    EXPECT_LT(fd::relativeError(g.transpose(), dV), 1e-8) << robots()[GetParam()].label;
  }
}

// Power balance: d/dt T = v^T (tau - g(q)) for the motion with acceleration a, i.e.
// v^T (M a + h(q,v) - g(q)) = d/dt (1/2 v^T M(q) v) with q' = v, v' = a.
TEST_P(Dynamics, CoriolisTermsConserveEnergy) {
  const Model& model = robots()[GetParam()].model;
  Data data = model.createData();
  std::mt19937 rng(4);
  const int nv = model.nv();
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = randomVector(nv, rng), a = randomVector(nv, rng);
    forwardKinematics(model, data, q);
    Eigen::VectorXd g(nv);
    nonlinearEffects(model, data, Eigen::VectorXd::Zero(nv), g);
    rnea(model, data, v, a);
    const double power = v.dot(data.tau - g);
    auto kinetic = [&](const Eigen::VectorXd& t, Eigen::VectorXd& y) {
      Eigen::VectorXd qt(model.nq());
      integrate(model, q, t[0] * v, qt);
      const Eigen::VectorXd vt = v + t[0] * a;
      computeAll(model, data, qt);
      y = Eigen::VectorXd::Constant(1, 0.5 * vt.dot(data.M * vt));
    };
    const double dT = fd::centralDifference(kinetic, Eigen::VectorXd::Zero(1), 1e-5)(0, 0);
    EXPECT_NEAR(power, dT, 1e-7 * (1.0 + std::abs(power))) << robots()[GetParam()].label;
  }
}

TEST_P(Dynamics, FactorizationSolvesTheMassMatrix) {
  const Model& model = robots()[GetParam()].model;
  Data data = model.createData();
  std::mt19937 rng(5);
  const int nv = model.nv();
  for (int trial = 0; trial < 5; ++trial) {
    computeAll(model, data, randomConfiguration(model, rng));
    ASSERT_TRUE(factorizeMassMatrix(model, data));
    const Eigen::VectorXd b = randomVector(nv, rng);
    Eigen::VectorXd x = b;
    solveMassMatrix(model, data, x);
    EXPECT_LT((data.M * x - b).norm(), 1e-10 * (1.0 + b.norm()) * (1.0 + data.M.norm()));
    // The halves: M^-1 = L^-1 D^-1 L^-T.
    Eigen::VectorXd y = b;
    solveLTranspose(model, data, y);
    y.array() /= data.D.array();
    solveL(model, data, y);
    EXPECT_LT((y - x).norm(), 1e-12 * (1.0 + x.norm()));
    Eigen::MatrixXd B = Eigen::MatrixXd::Identity(nv, nv);
    solveMassMatrixColumns(model, data, B);
    EXPECT_LT((data.M * B - Eigen::MatrixXd::Identity(nv, nv)).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST_P(Dynamics, FactorizationRejectsANonPositiveDefiniteMatrix) {
  const Model& model = robots()[GetParam()].model;
  Data data = model.createData();
  data.M = -Eigen::MatrixXd::Identity(model.nv(), model.nv());
  EXPECT_FALSE(factorizeMassMatrix(model, data));
  data.M = Eigen::MatrixXd::Identity(model.nv(), model.nv());
  data.M(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(factorizeMassMatrix(model, data));
}

TEST_P(Dynamics, FootForcesEnterThroughTheJacobianTranspose) {
  const Model& model = robots()[GetParam()].model;
  Data data = model.createData();
  std::mt19937 rng(6);
  const int nv = model.nv();
  const Eigen::VectorXd q = randomConfiguration(model, rng);
  const Eigen::VectorXd v = randomVector(nv, rng), a = randomVector(nv, rng);
  const Eigen::VectorXd F = randomVector(3 * model.ncontacts(), rng, 10.0);
  computeAll(model, data, q);
  rnea(model, data, v, a);
  const Eigen::VectorXd tau0 = data.tau;
  rnea(model, data, v, a, F);
  EXPECT_LT((tau0 - data.contactJacobian.transpose() * F - data.tau).cwiseAbs().maxCoeff(), 1e-10);
  // Virtual work: the foot force does work F . (J v) = (J^T F) . v.
  EXPECT_NEAR((tau0 - data.tau).dot(v), F.dot(data.contactJacobian * v), 1e-9 * (1.0 + F.norm() * v.norm()));
}

TEST_P(Dynamics, NothingAllocates) {
  const Model& model = robots()[GetParam()].model;
  Data data = model.createData();
  std::mt19937 rng(7);
  const Eigen::VectorXd q = randomConfiguration(model, rng);
  const Eigen::VectorXd v = randomVector(model.nv(), rng), a = randomVector(model.nv(), rng);
  const Eigen::VectorXd F = randomVector(3 * model.ncontacts(), rng);
  Eigen::VectorXd h(model.nv()), b = v;
  const int m = 3 * model.ncontacts();
  Eigen::MatrixXd columns = Eigen::MatrixXd::Ones(model.nv(), 4), rows = Eigen::MatrixXd::Ones(m + 1, model.nv());
  Eigen::MatrixXd JL(m, model.nv()), G(m, m);
  testing::AllocationCounter counter;
  forwardKinematics(model, data, q);
  contactKinematics(model, data);
  crba(model, data);
  rnea(model, data, v, a, F);
  nonlinearEffects(model, data, v, h);
  factorizeMassMatrix(model, data);
  solveMassMatrix(model, data, b);
  solveMassMatrixColumns(model, data, columns);
  solveLTranspose(model, data, b);
  solveL(model, data, b);
  solveLTransposeRows(model, data, rows);
  solveLRows(model, data, rows);
  delassusMatrix(model, data, data.contactJacobian, JL, G);
  EXPECT_EQ(counter.count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Robots, Dynamics, ::testing::Range(0, 10));

}  // namespace
}  // namespace glissade
