// A Coulomb coefficient per contact (contact/cone_qp.hpp, cone_projection.hpp, de_saxce.hpp):
// exact answers of the cone solver for contacts with different mu under both friction models,
// the classification of each contact under its own mu, the products of cones and De Saxce maps,
// and the checks of the coefficient vector.
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "cone_qp_checks.hpp"
#include "glissade/contact/cone_projection.hpp"
#include "glissade/contact/cone_qp.hpp"
#include "glissade/contact/de_saxce.hpp"

namespace glissade {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using testing::contactOf;
using testing::kAccuracy;

constexpr FrictionModel kRelaxed = FrictionModel::Relaxed;
constexpr FrictionModel kCoulomb = FrictionModel::Coulomb;

// Two decoupled contacts with the same data, G_ii = diag(gt, gt, gn) and c_i = (c_t, c_n) with
// c_n < 0 (approaching), that differ only in mu: |c_t| / gt = 0.556 against -c_n / gn = 1.
//   contact 0, mu 0.7: the stick impulse f = -G^-1 c is inside the cone (|f_t| = 0.556 <= 0.7 f_n),
//                      under both models;
//   contact 1, mu 0.2: it slides, f_t = -mu f_n c_t / |c_t|, with
//                      f_n = (mu |c_t| - c_n) / (gn + mu^2 gt)   (Relaxed: y_n = mu |y_t| > 0)
//                      f_n = -c_n / gn                           (Coulomb: y_n = 0)
// (the single-contact closed forms of test_cone_qp.cpp and test_coulomb.cpp).
struct TwoContacts {
  double gt = 0.9, gn = 0.4;
  Vector3d ci = Vector3d(0.3, -0.4, -0.4);  // |c_t| = 0.5
  VectorXd mu = (VectorXd(2) << 0.7, 0.2).finished();
  MatrixXd G = MatrixXd::Zero(6, 6);
  VectorXd c = VectorXd(6);
  TwoContacts() {
    G.diagonal() << gt, gt, gn, gt, gt, gn;
    c << ci, ci;
  }
  double ct() const { return ci.head<2>().norm(); }
  Vector3d stick() const { return -Vector3d(ci[0] / gt, ci[1] / gt, ci[2] / gn); }
  Vector3d slide(double fn) const { return Vector3d(-mu[1] * fn * ci[0] / ct(), -mu[1] * fn * ci[1] / ct(), fn); }
};

ConeQpResult solve(const TwoContacts& p, VectorXd& f, FrictionModel model, const VectorXd& mu) {
  ConeQpSolver solver(2);
  f = VectorXd::Zero(6);
  return solver.solve(p.G, p.c, mu, f, {}, model);
}

void expectEachInItsCone(const VectorXd& f, const VectorXd& mu) {
  for (int i = 0; i < mu.size(); ++i) EXPECT_TRUE(insideCone(contactOf(f, i), mu[i])) << "contact " << i;
}

TEST(PerContactMuExact, OneContactSticksTheOtherSlidesRelaxed) {
  const TwoContacts p;
  const double mu = p.mu[1];
  ASSERT_LE(p.stick().head<2>().norm(), 0.9 * p.mu[0] * p.stick()[2]);  // inside K_0.7, not on its edge
  const double fn = (mu * p.ct() - p.ci[2]) / (p.gn + mu * mu * p.gt);
  ASSERT_GT(p.ct() - p.gt * mu * fn, 0.1);  // contact 1 really slides
  VectorXd f;
  const ConeQpResult r = solve(p, f, kRelaxed, p.mu);
  ASSERT_TRUE(r.converged()) << toString(r.status);
  EXPECT_LE((contactOf(f, 0) - p.stick()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((contactOf(f, 1) - p.slide(fn)).cwiseAbs().maxCoeff(), 1e-11 * fn);
  expectEachInItsCone(f, p.mu);
  EXPECT_LE(coneQpResidual(p.G, p.c, p.mu, f).max(), kAccuracy);
  const VectorXd y = p.G * f + p.c;
  EXPECT_LE(contactOf(y, 0).norm(), 1e-12);                                  // no slip
  EXPECT_NEAR(y[5], mu * std::hypot(y[3], y[4]), 1e-11);                      // y_n = mu_1 |y_t|
  EXPECT_GT(y[5], 0.0);
  std::array<ContactRegimeInfo, 2> out;
  classifyContacts(p.G, p.c, p.mu, f, out);
  EXPECT_EQ(out[0].regime, ContactRegime::Stick);
  EXPECT_EQ(out[1].regime, ContactRegime::Slide);
}

TEST(PerContactMuExact, OneContactSticksTheOtherSlidesCoulomb) {
  const TwoContacts p;
  const double mu = p.mu[1];
  const double fn = -p.ci[2] / p.gn;
  ASSERT_GT(p.ct() - p.gt * mu * fn, 0.1);  // contact 1 really slides
  VectorXd f;
  const ConeQpResult r = solve(p, f, kCoulomb, p.mu);
  ASSERT_TRUE(r.converged()) << toString(r.status);
  EXPECT_LE((contactOf(f, 0) - p.stick()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((contactOf(f, 1) - p.slide(fn)).cwiseAbs().maxCoeff(), 1e-12 * fn);
  expectEachInItsCone(f, p.mu);
  EXPECT_LE(coneQpResidual(p.G, p.c, p.mu, f, kCoulomb).max(), kAccuracy);
  const VectorXd y = p.G * f + p.c;
  EXPECT_LE(contactOf(y, 0).norm(), 1e-12);
  EXPECT_NEAR(y[5], 0.0, 1e-12);                                                         // no hop
  EXPECT_NEAR(f.segment<2>(3).dot(y.segment<2>(3)), -mu * fn * y.segment<2>(3).norm(), 1e-12);  // max. dissipation
  std::array<ContactRegimeInfo, 2> out;
  classifyContacts(p.G, p.c, p.mu, f, out, 1e-6, kCoulomb);
  EXPECT_EQ(out[0].regime, ContactRegime::Stick);
  EXPECT_EQ(out[1].regime, ContactRegime::Slide);
}

// Each contact's answer is the one of its own coefficient: the problem with the coefficients
// swapped gives the same impulses with the contacts swapped, and a uniform mu gives both
// contacts the answer of that mu.
TEST(PerContactMuExact, EachContactFollowsItsOwnCoefficient) {
  const TwoContacts p;
  const VectorXd swapped = (VectorXd(2) << p.mu[1], p.mu[0]).finished();
  for (const FrictionModel model : {kRelaxed, kCoulomb}) {
    VectorXd f, g;
    ASSERT_TRUE(solve(p, f, model, p.mu).converged());
    ASSERT_TRUE(solve(p, g, model, swapped).converged());
    EXPECT_LE((contactOf(g, 0) - contactOf(f, 1)).cwiseAbs().maxCoeff(), 1e-12) << toString(model);
    EXPECT_LE((contactOf(g, 1) - contactOf(f, 0)).cwiseAbs().maxCoeff(), 1e-12) << toString(model);
    for (int i = 0; i < 2; ++i) {
      VectorXd u;
      ASSERT_TRUE(solve(p, u, model, VectorXd::Constant(2, p.mu[i])).converged());
      EXPECT_LE((contactOf(u, 0) - contactOf(f, i)).cwiseAbs().maxCoeff(), 1e-12) << toString(model);
      EXPECT_LE((contactOf(u, 1) - contactOf(f, i)).cwiseAbs().maxCoeff(), 1e-12) << toString(model);
    }
    // The solution for (0.7, 0.2) is not one for the swapped coefficients.
    EXPECT_GT(coneQpResidual(p.G, p.c, swapped, f, model).max(), 1e-3) << toString(model);
  }
}

// Three decoupled contacts (G = I) at a manufactured solution of the relaxed problem, each in a
// regime that holds for its own mu only: contact 0 sticks with |f_t| = 0.6 f_n (inside K_0.9,
// outside K_0.3), contact 1 slides on K_0.3 (y = g (-e, mu_1)), contact 2 separates with
// y_n = 2 mu_2 |y_t| (inside K_0.25*). classifyContacts reads each with its coefficient, as
// classifyContact does for the single contact.
TEST(PerContactMuRegimes, EachContactClassifiedWithItsCoefficient) {
  const VectorXd mu = (VectorXd(3) << 0.9, 0.3, 0.25).finished();
  VectorXd f(9), y(9);
  f << 0.6, 0.0, 1.0, 0.3 * 0.8, 0.3 * 0.6, 1.0, 0.0, 0.0, 0.0;
  y << 0.0, 0.0, 0.0, -0.5 * 0.8, -0.5 * 0.6, 0.5 * 0.3, 0.2, 0.0, 2.0 * 0.25 * 0.2;
  const MatrixXd G = MatrixXd::Identity(9, 9);
  const VectorXd c = y - G * f;
  EXPECT_LE(coneQpResidual(G, c, mu, f).max(), 1e-14);  // a solution for these coefficients
  const ConeQpResidual scales = coneQpResidual(G, c, mu, f);
  std::array<ContactRegimeInfo, 3> out;
  classifyContacts(G, c, mu, f, out);
  const std::array<ContactRegime, 3> expected = {ContactRegime::Stick, ContactRegime::Slide, ContactRegime::Separated};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(out[i].regime, expected[i]) << "contact " << i;
    const ContactRegimeInfo single =
        classifyContact(contactOf(f, i), contactOf(y, i), mu[i], scales.forceScale, scales.velocityScale);
    EXPECT_EQ(out[i].regime, single.regime);
    EXPECT_EQ(out[i].margin, single.margin);
  }
  // Stick margin (mu f_n - |f_t|) / (F sqrt(1 + mu^2)) with contact 0's own mu (F = 1).
  EXPECT_NEAR(out[0].margin, (0.9 - 0.6) / std::sqrt(1.0 + 0.81), 1e-15);
  // Under a uniform 0.3, contact 0's impulse is outside its cone: not a solution.
  EXPECT_GT(coneQpResidual(G, c, VectorXd::Constant(3, 0.3), f).max(), 0.1);
  // Coulomb: the same contacts with the modified velocity y^ = y + mu_i |y_t| e_n, which is what
  // a sliding contact with y_n = 0 needs; contact 1 slides with y = g (-e, 0).
  VectorXd yc = y;
  yc[5] = 0.0;
  const VectorXd cc = yc - G * f;
  EXPECT_LE(coneQpResidual(G, cc, mu, f, kCoulomb).max(), 1e-14);
  classifyContacts(G, cc, mu, f, out, 1e-6, kCoulomb);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out[i].regime, expected[i]) << "Coulomb contact " << i;
}

TEST(PerContactMuProducts, ConesAndDeSaxceMapsUseEachCoefficient) {
  const VectorXd mu = (VectorXd(3) << 0.2, 1.0, 2.5).finished();
  VectorXd z(9);
  z << 1.0, -0.5, 0.8, 0.3, 0.4, 0.8, -0.1, 0.2, -1.0;
  VectorXd p(9), yhat(9);
  MatrixXd D = MatrixXd::Constant(9, 9, 7.0), J = MatrixXd::Constant(9, 9, 7.0);
  projectOntoConeProduct(z, mu, p);
  coneProductProjectionJacobian(z, mu, D);
  deSaxceVelocities(z, mu, yhat);
  deSaxceJacobians(z, mu, J);
  for (int i = 0; i < 3; ++i) {
    const Vector3d zi = contactOf(z, i);
    EXPECT_EQ(contactOf(p, i), projectOntoCone(zi, mu[i]));
    EXPECT_EQ(Matrix3d(D.block<3, 3>(3 * i, 3 * i)), projectOntoConeWithJacobian(zi, mu[i]).jacobian);
    EXPECT_EQ(contactOf(yhat, i), deSaxceVelocity(zi, mu[i]));
    EXPECT_EQ(Matrix3d(J.block<3, 3>(3 * i, 3 * i)), deSaxceJacobian(zi, mu[i]));
    D.block<3, 3>(3 * i, 3 * i).setZero();
    J.block<3, 3>(3 * i, 3 * i).setZero();
  }
  EXPECT_EQ(D, MatrixXd::Zero(9, 9));
  EXPECT_EQ(J, MatrixXd::Zero(9, 9));
  // The three regions, each for its own cone: boundary of K_0.2, interior of K_1, polar of K_2.5.
  EXPECT_EQ(coneRegion(contactOf(z, 0), mu[0]), ConeRegion::Boundary);
  EXPECT_EQ(coneRegion(contactOf(z, 1), mu[1]), ConeRegion::Interior);
  EXPECT_EQ(coneRegion(contactOf(z, 2), mu[2]), ConeRegion::Polar);
  EXPECT_EQ(coneRegion(contactOf(z, 1), mu[0]), ConeRegion::Boundary);  // not so for K_0.2
  EXPECT_EQ(contactOf(p, 1), contactOf(z, 1));
  EXPECT_EQ(contactOf(p, 2), Vector3d::Zero());
}

// The coefficient vector must have one finite, positive entry per contact.
TEST(PerContactMuInput, CoefficientsAreChecked) {
  const TwoContacts p;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ConeQpSolver solver(2);
  VectorXd f = VectorXd::Ones(6);
  const std::vector<VectorXd> invalid = {VectorXd::Constant(1, 0.7), VectorXd::Constant(3, 0.7), VectorXd(),
                                         (VectorXd(2) << 0.7, 0.0).finished(), (VectorXd(2) << -0.2, 0.7).finished(),
                                         (VectorXd(2) << 0.7, kNaN).finished(), (VectorXd(2) << kInf, 0.7).finished()};
  for (const VectorXd& bad : invalid) {
    for (const FrictionModel model : {kRelaxed, kCoulomb}) {
      f.setOnes();
      EXPECT_EQ(solver.solve(p.G, p.c, bad, f, {}, model).status, ConeQpStatus::InvalidInput) << bad.transpose();
      EXPECT_EQ(f, VectorXd::Zero(6));
      EXPECT_EQ(coneQpResidual(p.G, p.c, bad, VectorXd::Zero(6), model).max(), kInf) << bad.transpose();
    }
  }
  // classifyContacts writes no more contacts than it has coefficients for.
  std::array<ContactRegimeInfo, 2> out;
  out[1].margin = 42.0;
  classifyContacts(p.G, p.c, VectorXd::Constant(1, 0.7), VectorXd::Zero(6), out);
  EXPECT_EQ(out[1].margin, 42.0);
}

}  // namespace
}  // namespace glissade
