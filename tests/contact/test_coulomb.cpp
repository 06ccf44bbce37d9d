// Exact Coulomb friction (FrictionModel::Coulomb, contact/cone_qp.hpp and de_saxce.hpp): the
// modified velocity and its Jacobian, closed-form single contacts, manufactured solutions in every
// regime and their mixes, non-uniqueness, the implicit derivative the stepper will use, random
// problems, robustness and allocation.
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "cone_qp_checks.hpp"
#include "contact_problems.hpp"
#include "glissade/contact/cone_projection.hpp"
#include "glissade/contact/cone_qp.hpp"
#include "glissade/contact/de_saxce.hpp"

namespace glissade {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using testing::ConeQpProblem;
using testing::contactOf;
using testing::expectInCone;
using testing::expectOptimal;
using testing::FootState;
using testing::kAccuracy;
using testing::Manufactured;
using testing::manufacture;
using testing::solveCold;
using testing::SpdKind;
using testing::uniformMu;

constexpr FrictionModel kCoulomb = FrictionModel::Coulomb;
constexpr FrictionModel kRelaxed = FrictionModel::Relaxed;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ConeQpResult solveCoulomb(const ConeQpProblem& p, VectorXd& f, const ConeQpOptions& options = {}) {
  return solveCold(p, f, options, kCoulomb);
}

// ----------------------------------------------------------------------------- modified velocity

TEST(DeSaxce, VelocityAndJacobian) {
  const double mu = 0.7;
  EXPECT_EQ(deSaxceVelocity(Vector3d(3.0, -4.0, 0.5), mu), Vector3d(3.0, -4.0, 0.5 + 0.7 * 5.0));
  EXPECT_EQ(deSaxceVelocity(Vector3d(0.0, 0.0, -0.2), mu), Vector3d(0.0, 0.0, -0.2));
  // The documented choice at y_t = 0: the identity.
  EXPECT_EQ(deSaxceJacobian(Vector3d(0.0, 0.0, 1.0), mu), Matrix3d::Identity());
  std::mt19937 rng(81);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const Vector3d y(g(rng), g(rng), g(rng));
    const Matrix3d J = deSaxceJacobian(y, mu);
    Matrix3d fd;
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      const Vector3d e = h * Vector3d::Unit(j);
      fd.col(j) = (deSaxceVelocity(y + e, mu) - deSaxceVelocity(y - e, mu)) / (2.0 * h);
    }
    EXPECT_LE((J - fd).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_NEAR(J.determinant(), 1.0, 1e-15);
    EXPECT_EQ(J.topRows<2>(), Matrix3d::Identity().topRows<2>());  // only the normal row changes
  }
}

TEST(FrictionModelNames, RoundTrip) {
  for (const FrictionModel m : {FrictionModel::Relaxed, FrictionModel::Coulomb})
    EXPECT_EQ(frictionModelFromString(toString(m)), m);
  EXPECT_EQ(frictionModelFromString("Coulomb"), std::nullopt);
  EXPECT_EQ(frictionModelFromString(""), std::nullopt);
}

TEST(DeSaxce, ProductOfContacts) {
  const double mu = 1.3;
  VectorXd y(9);
  y << 1.0, 2.0, -0.5, 0.0, 0.0, 0.3, -0.2, 0.1, 0.0;
  VectorXd out(9);
  deSaxceVelocities(y, uniformMu(y, mu), out);
  MatrixXd J = MatrixXd::Constant(9, 9, 7.0);
  deSaxceJacobians(y, uniformMu(y, mu), J);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(Vector3d(out.segment<3>(3 * i)), deSaxceVelocity(contactOf(y, i), mu));
    EXPECT_EQ(Matrix3d(J.block<3, 3>(3 * i, 3 * i)), deSaxceJacobian(contactOf(y, i), mu));
    J.block<3, 3>(3 * i, 3 * i).setZero();
  }
  EXPECT_EQ(J, MatrixXd::Zero(9, 9));  // block diagonal
  deSaxceVelocities(y, uniformMu(y, mu), y);         // in place
  EXPECT_EQ(y, out);
}

// ----------------------------------------------------------------------------- residual

// At a Coulomb sliding solution the Coulomb residual vanishes and the relaxed one does not
// (y_n = 0 is outside K* for y_t != 0), and the other way round for the relaxed solution.
TEST(CoulombResidual, TellsTheTwoModelsApart) {
  const double mu = 0.5;
  ConeQpProblem p;
  p.mu = mu;
  p.G = Matrix3d::Identity();
  const Vector3d f(mu, 0.0, 1.0);  // on the surface of K
  const Vector3d yCoulomb(-0.4, 0.0, 0.0), yRelaxed(-0.4, 0.0, 0.2);
  p.c = yCoulomb - f;
  EXPECT_EQ(coneQpResidual(p.G, p.c, uniformMu(p.c, mu), f, kCoulomb).max(), 0.0);
  EXPECT_GT(coneQpResidual(p.G, p.c, uniformMu(p.c, mu), f, kRelaxed).max(), 0.1);
  p.c = yRelaxed - f;
  EXPECT_LE(coneQpResidual(p.G, p.c, uniformMu(p.c, mu), f, kRelaxed).max(), 1e-16);
  const ConeQpResidual r = coneQpResidual(p.G, p.c, uniformMu(p.c, mu), f, kCoulomb);
  // y^ = (-0.4, 0, 0.4) is in K* (y_n >= 0), but f^T y^ = -0.5 0.4 + 0.4 = 0.2 != 0.
  EXPECT_EQ(r.dual, 0.0);
  EXPECT_NEAR(r.complementarity, 0.2, 1e-15);  // F = 1, V = max(|c|, |G||f|) = 1
  // An invalid model value is invalid input.
  EXPECT_EQ(coneQpResidual(p.G, p.c, uniformMu(p.c, mu), f, static_cast<FrictionModel>(7)).max(),
            std::numeric_limits<double>::infinity());
}

// ----------------------------------------------------------------------------- closed forms

// One contact with G = diag(gt, gt, gn) and c = (c_t, c_n), c_n < 0 (approaching). Coulomb:
//   slide (|c_t| > mu gt (-c_n) / gn):  y_n = gn f_n + c_n = 0      =>  f_n = -c_n / gn,
//        f_t = -mu f_n c_t / |c_t|,  y_t = (|c_t| - mu gt f_n) c_t / |c_t|  (same direction as c_t)
//   stick (otherwise):  f = -G^-1 c, |f_t| = |c_t| / gt <= mu f_n = mu (-c_n) / gn.
// The relaxed problem slides with the larger f_n = (mu |c_t| - c_n) / (gn + mu^2 gt) and the
// separating y_n = mu |y_t| > 0.
TEST(CoulombExact, SingleContactSlidesWithoutSeparatingVelocity) {
  for (double mu : {0.05, 0.7, 2.0}) {
    const double gt = 0.9, gn = 0.4;
    ConeQpProblem p;
    p.mu = mu;
    p.G = Vector3d(gt, gt, gn).asDiagonal();
    p.c = Vector3d(1.2, -0.5, -0.2);  // |c_t| = 1.3
    const double ct = 1.3, fn = -p.c[2] / gn;
    ASSERT_GT(ct - mu * gt * fn, 0.0);  // it slides
    const Vector3d expected(-mu * fn * p.c[0] / ct, -mu * fn * p.c[1] / ct, fn);
    VectorXd f;
    const ConeQpResult r = solveCoulomb(p, f);
    ASSERT_TRUE(r.converged()) << toString(r.status);
    EXPECT_LE((f - expected).cwiseAbs().maxCoeff(), 1e-12 * fn) << "mu " << mu;
    expectOptimal(p, f, kAccuracy, kCoulomb);
    const Vector3d y = p.G * f + p.c;
    EXPECT_NEAR(y[2], 0.0, 1e-12);                                      // no hop
    EXPECT_NEAR(Vector3d(f).head<2>().dot(y.head<2>()), -mu * fn * y.head<2>().norm(), 1e-12);  // max. dissipation
    EXPECT_GT(y.head<2>().dot(p.c.head<2>()), 0.0);
    std::array<ContactRegimeInfo, 1> out;
    classifyContacts(p.G, p.c, uniformMu(p.c, mu), f, out, 1e-6, kCoulomb);
    EXPECT_EQ(out[0].regime, ContactRegime::Slide);
    // The relaxed problem on the same data: more normal impulse and a separating velocity.
    VectorXd fr;
    ASSERT_TRUE(solveCold(p, fr).converged());
    EXPECT_NEAR(fr[2], (mu * ct - p.c[2]) / (gn + mu * mu * gt), 1e-12);
    EXPECT_GT(fr[2], f[2]);
    EXPECT_GT((p.G * fr + p.c)[2], 1e-3 * mu);
  }
}

TEST(CoulombExact, SingleContactSticksAndSeparates) {
  for (double mu : {0.05, 0.7, 2.0}) {
    ConeQpProblem p;
    p.mu = mu;
    p.G = Vector3d(0.8, 1.1, 0.3).asDiagonal();
    const Vector3d expected(0.2 * mu, -0.3 * mu, 1.0);  // inside K: stick
    p.c = -p.G * expected;
    VectorXd f;
    ASSERT_TRUE(solveCoulomb(p, f).converged());
    EXPECT_LE((f - expected).cwiseAbs().maxCoeff(), 1e-12);
    std::array<ContactRegimeInfo, 1> out;
    classifyContacts(p.G, p.c, uniformMu(p.c, mu), f, out, 1e-6, kCoulomb);
    EXPECT_EQ(out[0].regime, ContactRegime::Stick);
    // Moving up, however fast sideways: no impulse at all (the relaxed model still slides when
    // mu |c_t| > c_n, see ConeQpExact.FastTangentialMotionWithPositiveNormalVelocityStillSlides).
    p.c = Vector3d(2.0, -1.0, 0.05);
    const ConeQpResult r = solveCoulomb(p, f);
    ASSERT_TRUE(r.converged());
    EXPECT_EQ(f, VectorXd::Zero(3));
    EXPECT_EQ(r.residual, 0.0);
    EXPECT_EQ(r.coulombIterations + r.fixedPointIterations, 0);
    classifyContacts(p.G, p.c, uniformMu(p.c, mu), f, out, 1e-6, kCoulomb);
    EXPECT_EQ(out[0].regime, ContactRegime::Separated);
    VectorXd fr;
    ASSERT_TRUE(solveCold(p, fr).converged());
    EXPECT_GT(fr[2], 0.0);
  }
}

// Tangential-normal coupling in the x-z plane (G_xz = g, no coupling with y), c_t along +x.
// Sliding towards +x: f_x = -mu f_n and y_n = g f_x + G_nn f_n + c_n = 0, so
//   f_n = -c_n / (G_nn - mu g),  y_x = c_x + (g - mu G_xx) f_n > 0,
// valid while G_nn - mu g > 0 (the coupling changes the effective normal inertia).
TEST(CoulombExact, PlanarSlideWithCouplingClosedForm) {
  for (double g : {-0.3, 0.0, 0.3}) {
    for (double mu : {0.3, 0.7, 1.5}) {
      ConeQpProblem p;
      p.mu = mu;
      p.G.resize(3, 3);
      p.G << 1.0, 0.0, g,  //
          0.0, 1.2, 0.0,   //
          g, 0.0, 0.8;
      p.c = Vector3d(2.0, 0.0, -0.5);
      const double fn = -p.c[2] / (p.G(2, 2) - mu * g);
      ASSERT_GT(fn, 0.0);
      ASSERT_GT(p.c[0] + (g - mu * p.G(0, 0)) * fn, 0.0);
      const Vector3d expected(-mu * fn, 0.0, fn);
      VectorXd f;
      const ConeQpResult r = solveCoulomb(p, f);
      ASSERT_TRUE(r.converged()) << toString(r.status);
      EXPECT_LE((f - expected).cwiseAbs().maxCoeff(), 1e-12 * fn) << "g " << g << " mu " << mu;
      expectOptimal(p, f, kAccuracy, kCoulomb);
    }
  }
}

// Painleve-like indeterminacy: with G_nn - mu G_xz < 0 and c_n > 0 (moving up, fast along +x),
// f = 0 is a solution, and so is the slide f = (-1, 0, 1): y = G f + c = (1.6, 0, 0), y^ = (1.6,
// 0, 1.6) on the surface of K*, opposed to f. The problem is not convex; a cold solve returns the
// first (f = 0), a solve warm-started on the second keeps it.
TEST(CoulombExact, TwoSolutionsAndTheWarmStartKeepsItsBranch) {
  ConeQpProblem p;
  p.mu = 1.0;
  p.G.resize(3, 3);
  p.G << 1.0, 0.0, 0.6,  //
      0.0, 1.0, 0.0,     //
      0.6, 0.0, 0.5;
  ASSERT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(p.G).eigenvalues().minCoeff(), 0.0);
  p.c = Vector3d(2.0, 0.0, 0.1);
  const VectorXd slide = Vector3d(-1.0, 0.0, 1.0);
  EXPECT_LE(coneQpResidual(p.G, p.c, uniformMu(p.c, p.mu), slide, kCoulomb).max(), 1e-15);
  EXPECT_EQ(coneQpResidual(p.G, p.c, uniformMu(p.c, p.mu), VectorXd::Zero(3), kCoulomb).max(), 0.0);
  VectorXd f;
  ASSERT_TRUE(solveCoulomb(p, f).converged());
  EXPECT_EQ(f, VectorXd::Zero(3));
  ConeQpSolver solver(1);
  ConeQpOptions warm;
  warm.useInitialGuess = true;
  f = slide;
  ASSERT_TRUE(solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, warm, kCoulomb).converged());
  EXPECT_LE((f - slide).cwiseAbs().maxCoeff(), 1e-15);
  std::array<ContactRegimeInfo, 1> out;
  classifyContacts(p.G, p.c, uniformMu(p.c, p.mu), f, out, 1e-6, kCoulomb);
  EXPECT_EQ(out[0].regime, ContactRegime::Slide);
}

// ----------------------------------------------------------------------------- regimes

TEST(CoulombRegimes, ManufacturedStickSlideSeparatedOnAQuadruped) {
  const MatrixXd G = testing::delassus(testing::standingRobot(4));
  std::mt19937 rng(82);
  for (ContactRegime regime : {ContactRegime::Stick, ContactRegime::Slide, ContactRegime::Separated}) {
    for (int k = 0; k < 20; ++k) {
      const Manufactured m = manufacture(G, 0.7, std::vector<ContactRegime>(4, regime), rng, kCoulomb);
      VectorXd f;
      const ConeQpResult r = solveCoulomb(m.problem, f);
      ASSERT_TRUE(r.converged()) << toString(r.status);
      expectOptimal(m.problem, f, kAccuracy, kCoulomb);
      EXPECT_LE((f - m.f).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, m.f.cwiseAbs().maxCoeff()));
      std::array<ContactRegimeInfo, 4> info;
      classifyContacts(m.problem.G, m.problem.c, uniformMu(m.problem.c, m.problem.mu), f, info, 1e-6, kCoulomb);
      for (const ContactRegimeInfo& c : info) {
        EXPECT_EQ(c.regime, regime) << toString(c.regime) << " margin " << c.margin;
        EXPECT_GT(c.margin, 1e-3);
      }
      const VectorXd y = m.problem.G * f + m.problem.c;
      for (int i = 0; i < 4 && regime == ContactRegime::Slide; ++i) EXPECT_NEAR(y[3 * i + 2], 0.0, 1e-10);
    }
  }
}

// All 3^4 assignments of stick / slide / separated to the four feet. For mu = 0.3 and 0.7 the
// solver finds the manufactured solution every time. For mu = 1.5 the Coulomb problem on this
// (realistic) Delassus matrix often has other solutions: a cold solve may return one of them, a
// solve warm-started on the manufactured solution keeps it.
TEST(CoulombRegimes, EveryMixOfRegimesAcrossFourContacts) {
  const MatrixXd G = testing::delassus(testing::standingRobot(4));
  const std::array<ContactRegime, 3> kinds = {ContactRegime::Stick, ContactRegime::Slide,
                                              ContactRegime::Separated};
  std::mt19937 rng(83);
  ConeQpSolver solver(4);
  ConeQpOptions warm;
  warm.useInitialGuess = true;
  for (double mu : {0.3, 0.7, 1.5}) {
    int others = 0, failures = 0;
    for (int code = 0; code < 81; ++code) {
      std::vector<ContactRegime> regimes(4);
      for (int i = 0, rest = code; i < 4; ++i, rest /= 3) regimes[i] = kinds[rest % 3];
      const Manufactured m = manufacture(G, mu, regimes, rng, kCoulomb);
      const double scale = std::max(1.0, m.f.cwiseAbs().maxCoeff());
      VectorXd f = VectorXd::Zero(12);
      const ConeQpResult r = solver.solve(m.problem.G, m.problem.c, uniformMu(m.problem.c, mu), f, {}, kCoulomb);
      if (mu > 1.0) {
        if (r.converged()) {
          expectOptimal(m.problem, f, kAccuracy, kCoulomb);
          others += (f - m.f).cwiseAbs().maxCoeff() > 1e-9 * scale ? 1 : 0;
        } else {
          ++failures;
          expectInCone(f, mu);
        }
        f = m.f;
        ASSERT_TRUE(solver.solve(m.problem.G, m.problem.c, uniformMu(m.problem.c, mu), f, warm, kCoulomb).converged());
        EXPECT_LE((f - m.f).cwiseAbs().maxCoeff(), 1e-14 * scale);
        continue;
      }
      ASSERT_TRUE(r.converged()) << toString(r.status) << " code " << code << " mu " << mu;
      expectOptimal(m.problem, f, kAccuracy, kCoulomb);
      EXPECT_LE((f - m.f).cwiseAbs().maxCoeff(), 1e-9 * scale);
      std::array<ContactRegimeInfo, 4> info;
      classifyContacts(m.problem.G, m.problem.c, uniformMu(m.problem.c, mu), f, info, 1e-6, kCoulomb);
      for (int i = 0; i < 4; ++i) EXPECT_EQ(info[i].regime, regimes[i]) << "contact " << i;
    }
    if (mu > 1.0) {
      std::cout << "mu " << mu << ": " << others << " of 81 cold solves found another solution, "
                << failures << " did not converge\n";
      EXPECT_GT(others, 0);  // the non-uniqueness is real, and the test would notice it vanish
      EXPECT_LE(failures, 4);
    }
  }
}

// Solutions on regime boundaries (f_i = 0 = y_i; f_i on the edge with y_i = 0; f_i = 0 with
// y_n = 0, y_t != 0, i.e. grazing) are found and flagged.
TEST(CoulombRegimes, DegenerateSolutionsOnRegimeBoundaries) {
  testing::expectDegenerateSolutionsFoundAndFlagged(kCoulomb, 84);
}

// ----------------------------------------------------------------------------- derivative

// What the stepper's implicit derivative needs, checked on df/dc: with rho = F / V (the
// classifier's scales), z = f - rho y^, D = dPi/dz and R = dy^/dy (block diagonal),
//   F2(f; c) = f - Pi_K(f - rho y^(G f + c)) = 0
//   =>  (I - D + rho D R G) df = -rho D R dc,
// against central differences of the solver's solution, in each regime and mixed, for both
// models (R = I for the relaxed one).
TEST(CoulombDerivative, ImplicitDerivativeMatchesCentralDifferences) {
  const MatrixXd G = testing::delassus(testing::standingRobot(4));
  using R = ContactRegime;
  const std::vector<std::vector<R>> cases = {{R::Stick, R::Stick, R::Stick, R::Stick},
                                             {R::Slide, R::Slide, R::Slide, R::Slide},
                                             {R::Separated, R::Separated, R::Separated, R::Separated},
                                             {R::Stick, R::Slide, R::Separated, R::Slide}};
  std::mt19937 rng(85);
  ConeQpOptions precise;
  precise.tolerance = 1e-14;
  precise.useInitialGuess = true;
  ConeQpSolver solver(4);
  for (FrictionModel model : {kCoulomb, kRelaxed}) {
    for (const std::vector<R>& regimes : cases) {
      const Manufactured m = manufacture(G, 0.7, regimes, rng, model);
      const ConeQpProblem& p = m.problem;
      VectorXd f = m.f;
      ASSERT_TRUE(solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, precise, model).converged());
      std::array<ContactRegimeInfo, 4> info;
      classifyContacts(p.G, p.c, uniformMu(p.c, p.mu), f, info, 1e-6, model);
      for (int i = 0; i < 4; ++i) {
        ASSERT_EQ(info[i].regime, regimes[i]);
        ASSERT_GT(info[i].margin, 1e-3);
      }
      const VectorXd y = p.G * f + p.c;
      VectorXd yhat(12);
      MatrixXd Rj(12, 12), D(12, 12);
      if (model == kCoulomb) {
        deSaxceVelocities(y, uniformMu(y, p.mu), yhat);
        deSaxceJacobians(y, uniformMu(y, p.mu), Rj);
      } else {
        yhat = y;
        Rj.setIdentity();
      }
      const ConeQpResidual scales = coneQpResidual(p.G, p.c, uniformMu(p.c, p.mu), f, model);
      const double F = scales.forceScale > 0.0 ? scales.forceScale : 1.0;  // zero scales count as 1
      const double rho = F / scales.velocityScale;
      coneProductProjectionJacobian(f - rho * yhat, uniformMu(f - rho * yhat, p.mu), D);
      const MatrixXd W = MatrixXd::Identity(12, 12) - D + rho * D * Rj * p.G;
      const MatrixXd dfdc = -W.partialPivLu().solve(rho * D * Rj);
      MatrixXd fd(12, 12);
      const double h = 1e-6;
      for (int j = 0; j < 12; ++j) {
        VectorXd cPlus = p.c, cMinus = p.c;
        cPlus[j] += h;
        cMinus[j] -= h;
        VectorXd fPlus = f, fMinus = f;
        ASSERT_TRUE(solver.solve(p.G, cPlus, uniformMu(cPlus, p.mu), fPlus, precise, model).converged());
        ASSERT_TRUE(solver.solve(p.G, cMinus, uniformMu(cMinus, p.mu), fMinus, precise, model).converged());
        fd.col(j) = (fPlus - fMinus) / (2.0 * h);
      }
      EXPECT_LE((dfdc - fd).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, fd.cwiseAbs().maxCoeff()))
          << toString(model) << " " << toString(regimes[0]) << " " << toString(regimes[1]);
    }
  }
}

// ----------------------------------------------------------------------------- random problems

// Realistic robots in random foot states: every solve converges, to the Coulomb conditions.
// Feet that slide do so without a separating velocity.
TEST(CoulombRandom, RealisticRobotsInEveryFootState) {
  std::mt19937 rng(86);
  ConeQpSolver solver(8);
  int sliding = 0;
  for (int k = 0; k < 1000; ++k) {
    const int nc = 1 + static_cast<int>(rng() % 8);
    std::vector<FootState> states(nc);
    for (FootState& s : states) s = static_cast<FootState>(rng() % 4);
    const ConeQpProblem p = testing::contactProblem(k % 2 == 0 ? testing::randomRobot(nc, rng)
                                                               : testing::standingRobot(nc),
                                                    states, rng);
    VectorXd f = VectorXd::Zero(3 * nc);
    const ConeQpResult r = solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, {}, kCoulomb);
    ASSERT_TRUE(r.converged()) << toString(r.status) << " case " << k;
    expectOptimal(p, f, kAccuracy, kCoulomb);
    std::vector<ContactRegimeInfo> info(nc);
    classifyContacts(p.G, p.c, uniformMu(p.c, p.mu), f, info, 1e-6, kCoulomb);
    const VectorXd y = p.G * f + p.c;
    for (int i = 0; i < nc; ++i) {
      if (info[i].regime != ContactRegime::Slide) continue;
      ++sliding;
      EXPECT_LE(std::abs(y[3 * i + 2]), 1e-9 * std::max(1.0, y.cwiseAbs().maxCoeff()));
    }
  }
  EXPECT_GT(sliding, 500);
}

// Random SPD G (well conditioned, condition 1e8 with random eigenvectors, normal diagonal
// 3e-5 .. 300) x random c x mu: not every problem is solved (nonconvex; strong tangential-normal
// coupling with large mu defeats Newton and the fixed point alike, docs/contact_solver.md), but
// every return is finite, in the cones, honestly reported, and well-conditioned problems are all
// solved.
TEST(CoulombRandom, RandomSpdTimesRandomC) {
  std::mt19937 rng(87);
  ConeQpSolver solver(8);
  int solves = 0, converged = 0;
  for (SpdKind kind : {SpdKind::WellConditioned, SpdKind::IllConditioned, SpdKind::ExtremeDiagonal}) {
    for (double mu : {0.05, 0.7, 2.0}) {
      for (int k = 0; k < 150; ++k) {
        ConeQpProblem p;
        const int nc = 1 + k % 8;
        p.mu = mu;
        p.G = testing::randomSpd(nc, kind, rng);
        p.c = testing::randomVector(3 * nc, 1.0, rng);
        VectorXd f = VectorXd::Zero(3 * nc);
        const ConeQpResult r = solver.solve(p.G, p.c, uniformMu(p.c, mu), f, {}, kCoulomb);
        expectInCone(f, mu);
        EXPECT_EQ(r.residual, coneQpResidual(p.G, p.c, uniformMu(p.c, mu), f, kCoulomb).max());
        ++solves;
        if (r.converged()) {
          ++converged;
          expectOptimal(p, f, kAccuracy, kCoulomb);
        } else {
          EXPECT_EQ(r.status, ConeQpStatus::MaxIterations);
          EXPECT_GT(r.residual, ConeQpOptions{}.tolerance);
          EXPECT_NE(kind, SpdKind::WellConditioned) << "mu " << mu;
        }
      }
    }
  }
  std::cout << "coulomb random SPD: " << converged << " of " << solves << " converged\n";
  RecordProperty("converged", converged);
  EXPECT_GT(converged, 0.9 * solves);
}

// ----------------------------------------------------------------------------- robustness

TEST(CoulombRobustness, WarmStarts) {
  std::mt19937 rng(88);
  const testing::RobotSketch robot = testing::standingRobot(4);
  const std::vector<FootState> states = {FootState::Slide, FootState::Stick, FootState::Slide,
                                         FootState::Air};
  std::normal_distribution<double> noise(0.0, 0.01);
  ConeQpSolver solver(4);
  ConeQpOptions warm;
  warm.useInitialGuess = true;
  int coldWork = 0, warmWork = 0;
  for (int k = 0; k < 100; ++k) {
    const ConeQpProblem p = testing::contactProblem(robot, states, rng);
    ConeQpProblem next = p;
    for (Eigen::Index i = 0; i < next.c.size(); ++i) next.c[i] *= 1.0 + noise(rng);
    VectorXd f = VectorXd::Zero(12);
    ASSERT_TRUE(solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, {}, kCoulomb).converged());
    // The exact solution as a guess returns at once.
    const VectorXd solution = f;
    ConeQpResult r = solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, warm, kCoulomb);
    ASSERT_TRUE(r.converged());
    EXPECT_EQ(r.coulombIterations + r.fixedPointIterations, 0);
    EXPECT_LE((f - solution).cwiseAbs().maxCoeff(), 1e-15 * solution.cwiseAbs().maxCoeff());
    // The previous step's solution is a good guess for the next.
    VectorXd fCold = VectorXd::Zero(12);
    const ConeQpResult cold = solver.solve(next.G, next.c, uniformMu(next.c, next.mu), fCold, {}, kCoulomb);
    r = solver.solve(next.G, next.c, uniformMu(next.c, next.mu), f, warm, kCoulomb);
    ASSERT_TRUE(cold.converged() && r.converged());
    expectOptimal(next, f, kAccuracy, kCoulomb);
    EXPECT_LE((f - fCold).cwiseAbs().maxCoeff(), 1e-8 * fCold.cwiseAbs().maxCoeff());
    coldWork += cold.coulombIterations + cold.newtonIterations;
    warmWork += r.coulombIterations + r.newtonIterations;
  }
  EXPECT_LT(warmWork, coldWork);
  // Garbage guesses are harmless.
  const ConeQpProblem p = testing::contactProblem(robot, states, rng);
  for (const VectorXd& guess : {VectorXd(VectorXd::Constant(12, 1e6)), VectorXd(VectorXd::Constant(12, -1.0)),
                                VectorXd(VectorXd::Constant(12, kNaN))}) {
    VectorXd f = guess;
    const ConeQpResult r = solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, warm, kCoulomb);
    ASSERT_TRUE(r.converged()) << toString(r.status);
    expectOptimal(p, f, kAccuracy, kCoulomb);
  }
}

TEST(CoulombRobustness, BadInputsAndLimitsGiveAStatusNeverNaN) {
  std::mt19937 rng(89);
  const ConeQpProblem p = testing::contactProblem(
      testing::standingRobot(4), std::vector<FootState>{FootState::Slide, FootState::Stick,
                                                        FootState::Slide, FootState::Stick},
      rng);
  ConeQpSolver solver(4);
  VectorXd f = VectorXd::Constant(12, 1.0);
  ConeQpProblem bad = p;
  bad.c[4] = kNaN;
  EXPECT_EQ(solver.solve(bad.G, bad.c, uniformMu(bad.c, bad.mu), f, {}, kCoulomb).status, ConeQpStatus::NonFiniteInput);
  EXPECT_EQ(f, VectorXd::Zero(12));
  f.setOnes();
  EXPECT_EQ(solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, {}, static_cast<FrictionModel>(5)).status,
            ConeQpStatus::InvalidInput);
  EXPECT_EQ(f, VectorXd::Zero(12));
  ConeQpOptions negative;
  negative.maxFixedPointIterations = -1;
  EXPECT_EQ(solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, negative, kCoulomb).status, ConeQpStatus::InvalidInput);
  // No iterations allowed: the best candidate (f = 0) with MaxIterations.
  ConeQpOptions none;
  none.maxCoulombIterations = 0;
  none.maxFixedPointIterations = 0;
  ConeQpResult r = solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, none, kCoulomb);
  EXPECT_EQ(r.status, ConeQpStatus::MaxIterations);
  EXPECT_EQ(f, VectorXd::Zero(12));
  EXPECT_EQ(r.residual, coneQpResidual(p.G, p.c, uniformMu(p.c, p.mu), f, kCoulomb).max());
  // The fixed point alone converges here, more slowly than Newton.
  ConeQpOptions fixedPointOnly;
  fixedPointOnly.maxCoulombIterations = 0;
  fixedPointOnly.maxFixedPointIterations = 500;
  r = solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, fixedPointOnly, kCoulomb);
  ASSERT_TRUE(r.converged()) << toString(r.status);
  EXPECT_EQ(r.coulombIterations, 0);
  EXPECT_GT(r.fixedPointIterations, 1);
  expectOptimal(p, f, kAccuracy, kCoulomb);
  // Few fixed-point steps: the best iterate, in the cone.
  fixedPointOnly.maxFixedPointIterations = 2;
  r = solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, fixedPointOnly, kCoulomb);
  EXPECT_EQ(r.status, ConeQpStatus::MaxIterations);
  EXPECT_EQ(r.fixedPointIterations, 2);
  expectInCone(f, p.mu);
  // G not positive definite: finite, in the cone, convergence only when certified.
  int failures = 0;
  for (int k = 0; k < 100; ++k) {
    MatrixXd G = testing::randomSpd(4, SpdKind::WellConditioned, rng);
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(G);
    VectorXd lambda = eig.eigenvalues();
    lambda[k % 12] = -(0.1 + 0.9 * (k % 5));
    G = eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
    const VectorXd c = testing::randomVector(12, 1.0, rng);
    f.setZero();
    r = solver.solve(G, c, uniformMu(c, 0.7), f, {}, kCoulomb);
    expectInCone(f, 0.7);
    EXPECT_EQ(r.residual, coneQpResidual(G, c, uniformMu(c, 0.7), f, kCoulomb).max());
    if (r.converged()) {
      EXPECT_LE(r.residual, ConeQpOptions{}.tolerance);
    }
    failures += r.converged() ? 0 : 1;
  }
  EXPECT_GT(failures, 0);
}

// ----------------------------------------------------------------------------- allocation

TEST(CoulombAllocation, SolveResidualClassifyAndJacobiansDoNotAllocate) {
  std::mt19937 rng(90);
  const ConeQpProblem quad = testing::contactProblem(
      testing::standingRobot(4),
      std::vector<FootState>{FootState::Slide, FootState::Stick, FootState::Air, FootState::Slide}, rng);
  std::vector<FootState> eight(8);
  for (int i = 0; i < 8; ++i) eight[i] = static_cast<FootState>(i % 4);
  const ConeQpProblem oct = testing::contactProblem(testing::standingRobot(8), eight, rng);
  ConeQpSolver solver(8);
  VectorXd f4 = VectorXd::Zero(12), f8 = VectorXd::Zero(24), fp = VectorXd::Zero(12);
  VectorXd yhat(24);
  MatrixXd J(24, 24);
  ConeQpOptions warm, fixedPointOnly;
  warm.useInitialGuess = true;
  fixedPointOnly.maxCoulombIterations = 0;
  fixedPointOnly.maxFixedPointIterations = 500;
  std::array<ContactRegimeInfo, 8> regimes;
  std::array<ConeQpResult, 4> results;
  const VectorXd mu4 = uniformMu(quad.c, quad.mu), mu8 = uniformMu(oct.c, oct.mu);
  testing::AllocationCounter counter;
  results[0] = solver.solve(quad.G, quad.c, mu4, f4, {}, kCoulomb);
  results[1] = solver.solve(quad.G, quad.c, mu4, f4, warm, kCoulomb);
  results[2] = solver.solve(oct.G, oct.c, mu8, f8, {}, kCoulomb);
  results[3] = solver.solve(quad.G, quad.c, mu4, fp, fixedPointOnly, kCoulomb);
  const double r = coneQpResidual(oct.G, oct.c, mu8, f8, kCoulomb).max();
  classifyContacts(oct.G, oct.c, mu8, f8, regimes, 1e-6, kCoulomb);
  deSaxceVelocities(oct.c, mu8, yhat);
  deSaxceJacobians(oct.c, mu8, J);
  EXPECT_EQ(counter.count(), 0u);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(results[k].converged()) << k;
  EXPECT_GT(results[3].fixedPointIterations, 0);
  EXPECT_GT(results[3].newtonIterations, 0);  // the relaxed inner solves ran
  EXPECT_LE(r, kAccuracy);
}

}  // namespace
}  // namespace glissade
