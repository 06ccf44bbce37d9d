// The cone-constrained QP (1): optimality, exact answers, regimes, robustness, allocation, and a
// fuzz sweep (contact/cone_qp.hpp).
#include "glissade/contact/cone_qp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "cone_qp_checks.hpp"
#include "contact_problems.hpp"
#include "glissade/contact/cone_projection.hpp"

namespace glissade {
namespace {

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
using testing::uniformMu;
using testing::manufacture;
using testing::solveCold;
using testing::SpdKind;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ----------------------------------------------------------------------------- residual

TEST(ConeQpResidual, KnownValuesAndInvariances) {
  const double mu = 0.5;
  const MatrixXd G = MatrixXd::Identity(3, 3);
  VectorXd c(3), f(3);
  c << 0.0, 0.0, 1.0;
  f.setZero();
  EXPECT_EQ(coneQpResidual(G, c, uniformMu(c, mu), f).max(), 0.0);  // f = 0, y = c in K*: exact
  f << 1.0, 0.0, 0.0;  // outside K: its projection is 0.4 (0.5, 0, 1), at distance sqrt(0.8)
  c << 0.0, 0.0, 0.2;  // y = (1, 0, 0.2): outside K* = K_2, at (1 - 2 * 0.2) / sqrt(5) from it
  ConeQpResidual r = coneQpResidual(G, c, uniformMu(c, mu), f);
  EXPECT_NEAR(r.primal, std::sqrt(0.8), 1e-15);
  EXPECT_EQ(r.forceScale, 1.0);
  EXPECT_EQ(r.velocityScale, 1.0);  // max(|c| = 0.2, |G||f| = 1)
  EXPECT_NEAR(r.dual, 0.6 / std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(r.complementarity, 1.0, 1e-15);  // f.y = 1, F V = 1
  // f - Pi(f - y) = (1, 0, 0) - Pi((0, 0, -0.2)) = (1, 0, 0): Pi of a point of the polar cone is 0.
  EXPECT_NEAR(r.naturalMap, 1.0, 1e-15);
  EXPECT_EQ(r.max(), 1.0);
  // Scale invariance: f -> a f, c -> a c and G -> b G, c -> b c.
  const ConeQpResidual scaled = coneQpResidual(3.0 * G, 7.0 * 3.0 * c, uniformMu(c, mu), 7.0 * f);
  EXPECT_NEAR(scaled.primal, r.primal, 1e-15);
  EXPECT_NEAR(scaled.dual, r.dual, 1e-15);
  EXPECT_NEAR(scaled.complementarity, r.complementarity, 1e-15);
  EXPECT_NEAR(scaled.naturalMap, r.naturalMap, 1e-15);
  // c = 0, f = 0: all scales are zero and the residual is 0 (the exact solution).
  EXPECT_EQ(coneQpResidual(G, VectorXd::Zero(3), uniformMu(VectorXd::Zero(3), mu), VectorXd::Zero(3)).max(), 0.0);
  // Non-finite anything, mu <= 0 or inconsistent sizes: +inf.
  EXPECT_EQ(coneQpResidual(G, c, uniformMu(c, 0.0), f).max(), kInf);
  EXPECT_EQ(coneQpResidual(G, c, uniformMu(c, mu), VectorXd::Zero(6)).max(), kInf);
  EXPECT_EQ(coneQpResidual(MatrixXd::Identity(2, 2), VectorXd::Zero(2), uniformMu(VectorXd::Zero(2), mu), VectorXd::Zero(2)).max(),
            kInf);
  f[1] = kNaN;
  EXPECT_EQ(coneQpResidual(G, c, uniformMu(c, mu), f).max(), kInf);
}

// A manufactured sliding solution (f on the surface of K, y on the surface of K*, opposed) with
// f_t then rotated by theta about the normal. With G isotropic in the tangent plane, y moves
// along the surface of K* and f^T y = f_n g mu (1 - cos theta): the conditions as stated (cone
// membership, complementarity) only see theta^2, the natural map sees theta. The solver, warm-
// started at the rotated point, must not return it as converged.
TEST(ConeQpResidual, NaturalMapSeesARotatedSlidingForce) {
  const Vector3d e(0.6, 0.8, 0.0);
  const auto rotated = [&](const Vector3d& f, double theta) {
    return Vector3d(Eigen::AngleAxisd(theta, Vector3d::UnitZ()) * f);
  };
  for (double mu : {0.05, 0.7, 2.0}) {
    ConeQpProblem p;
    p.mu = mu;
    p.G = Vector3d(0.9, 0.9, 0.4).asDiagonal();
    const Vector3d solution = 1.3 * (mu * e + Vector3d::UnitZ());
    p.c = 0.7 * (mu * Vector3d::UnitZ() - e) - p.G * solution;
    ASSERT_LE(coneQpResidual(p.G, p.c, uniformMu(p.c, mu), solution).max(), 1e-15);

    const double theta = 1e-7;
    VectorXd f = rotated(solution, theta);
    const ConeQpResidual r = coneQpResidual(p.G, p.c, uniformMu(p.c, mu), f);
    EXPECT_LE(std::max({r.primal, r.dual, r.complementarity}), 1e-13) << "mu " << mu;  // ~theta^2
    EXPECT_GT(r.naturalMap, 1e-3 * theta) << "mu " << mu;
    EXPECT_EQ(r.max(), r.naturalMap);
    // Orders: 10x the angle gives 10x the natural map and 100x the complementarity.
    const ConeQpResidual r3 = coneQpResidual(p.G, p.c, uniformMu(p.c, mu), rotated(solution, 1e-3));
    const ConeQpResidual r4 = coneQpResidual(p.G, p.c, uniformMu(p.c, mu), rotated(solution, 1e-4));
    EXPECT_NEAR(r3.naturalMap / r4.naturalMap, 10.0, 0.01);
    EXPECT_NEAR(r3.complementarity / r4.complementarity, 100.0, 0.1);

    for (double tolerance : {ConeQpOptions{}.tolerance, 1e-14}) {
      ConeQpOptions warm;
      warm.useInitialGuess = true;
      warm.tolerance = tolerance;
      ConeQpSolver solver(1);
      f = rotated(solution, theta);
      const ConeQpResult result = solver.solve(p.G, p.c, uniformMu(p.c, mu), f, warm);
      ASSERT_TRUE(result.converged()) << toString(result.status);
      EXPECT_GE(result.newtonIterations, 1);
      EXPECT_LE((f - solution).norm(), 1e-12 * solution.norm()) << "mu " << mu;
      EXPECT_LE(result.residual, tolerance);
    }
  }
}

// ----------------------------------------------------------------------------- classification

TEST(ContactRegimes, ClassifierOnHandMadePairs) {
  const double mu = 0.5;
  const double root = std::sqrt(1.25);
  ContactRegimeInfo info = classifyContact({0.1, 0.0, 1.0}, Vector3d::Zero(), mu, 1.0, 1.0);
  EXPECT_EQ(info.regime, ContactRegime::Stick);
  EXPECT_NEAR(info.margin, (0.5 - 0.1) / root, 1e-15);
  info = classifyContact(Vector3d::Zero(), {0.2, 0.0, 1.0}, mu, 1.0, 1.0);
  EXPECT_EQ(info.regime, ContactRegime::Separated);
  EXPECT_NEAR(info.margin, (1.0 - 0.5 * 0.2) / root, 1e-15);
  info = classifyContact({0.5, 0.0, 1.0}, {-0.3, 0.0, 0.15}, mu, 1.0, 1.0);
  EXPECT_EQ(info.regime, ContactRegime::Slide);
  EXPECT_NEAR(info.margin, std::hypot(0.3, 0.15), 1e-15);  // |y| < |f|
  // Scales enter as documented: the same pair with V = 10 has a 10x smaller y-side margin.
  EXPECT_NEAR(classifyContact({0.5, 0.0, 1.0}, {-0.3, 0.0, 0.15}, mu, 1.0, 10.0).margin,
              0.1 * std::hypot(0.3, 0.15), 1e-15);
  // f = 0 and y = 0: the corner of all three regimes.
  EXPECT_EQ(classifyContact(Vector3d::Zero(), Vector3d::Zero(), mu, 1.0, 1.0).regime,
            ContactRegime::Boundary);
  // Force at the edge of the cone with zero velocity: stick/slide boundary.
  EXPECT_EQ(classifyContact({0.5, 0.0, 1.0}, Vector3d::Zero(), mu, 1.0, 1.0).regime,
            ContactRegime::Boundary);
  // Within the tolerance of the boundary.
  EXPECT_EQ(classifyContact({0.5 - 1e-8, 0.0, 1.0}, Vector3d::Zero(), mu, 1.0, 1.0, 1e-6).regime,
            ContactRegime::Boundary);
  EXPECT_EQ(classifyContact({0.5 - 1e-4, 0.0, 1.0}, Vector3d::Zero(), mu, 1.0, 1.0, 1e-6).regime,
            ContactRegime::Stick);
}

// ----------------------------------------------------------------------------- exact answers

TEST(ConeQpExact, SingleContactStick) {
  for (double mu : {0.05, 0.7, 2.0}) {
    ConeQpProblem p;
    p.mu = mu;
    p.G = Vector3d(0.8, 1.1, 0.3).asDiagonal();
    const Vector3d expected(0.2 * mu, -0.3 * mu, 1.0);  // inside K: |f_t| = 0.36 mu
    p.c = -p.G * expected;
    VectorXd f;
    const ConeQpResult r = solveCold(p, f);
    ASSERT_TRUE(r.converged()) << toString(r.status);
    EXPECT_LE((f - expected).cwiseAbs().maxCoeff(), 1e-12);
    expectOptimal(p, f);
    std::array<ContactRegimeInfo, 1> out;
    classifyContacts(p.G, p.c, uniformMu(p.c, mu), f, out);
    EXPECT_EQ(out[0].regime, ContactRegime::Stick);
  }
}

// G = diag(gt, gt, gn), c = (c_t, c_n) with the stick impulse -G^-1 c outside the cone:
//   f_n = (mu |c_t| - c_n) / (gn + mu^2 gt),  f_t = -mu f_n c_t / |c_t|,
//   y_t = (|c_t| - gt mu f_n) c_t/|c_t|,     y_n = mu |y_t| > 0 (Anitescu: separating velocity).
TEST(ConeQpExact, SingleContactSlideClosedForm) {
  for (double mu : {0.05, 0.7, 2.0}) {
    const double gt = 0.9, gn = 0.4;
    ConeQpProblem p;
    p.mu = mu;
    p.G = Vector3d(gt, gt, gn).asDiagonal();
    p.c = Vector3d(1.2, -0.5, -0.2);  // |c_t| = 1.3
    const double ct = 1.3;
    const double fn = (mu * ct - p.c[2]) / (gn + mu * mu * gt);
    ASSERT_GT(ct - gt * mu * fn, 0.0);  // the contact really slides
    const Vector3d expected(-mu * fn * p.c[0] / ct, -mu * fn * p.c[1] / ct, fn);
    VectorXd f;
    const ConeQpResult r = solveCold(p, f);
    ASSERT_TRUE(r.converged()) << toString(r.status);
    EXPECT_LE((f - expected).cwiseAbs().maxCoeff(), 1e-11 * fn);
    expectOptimal(p, f);
    const Vector3d y = p.G * f + p.c;
    EXPECT_NEAR(y[2], mu * std::hypot(y[0], y[1]), 1e-11);
    EXPECT_GT(y[2], 0.0);  // the relaxation's separating normal velocity
    std::array<ContactRegimeInfo, 1> out;
    classifyContacts(p.G, p.c, uniformMu(p.c, mu), f, out);
    EXPECT_EQ(out[0].regime, ContactRegime::Slide);
  }
}

TEST(ConeQpExact, SingleContactSeparatingGetsExactlyZero) {
  ConeQpProblem p;
  p.G = Vector3d(0.9, 0.9, 0.4).asDiagonal();
  p.c = Vector3d(0.1, 0.2, 0.5);  // c_n > 0 and mu |c_t| <= c_n: c in K*
  VectorXd f;
  const ConeQpResult r = solveCold(p, f);
  ASSERT_TRUE(r.converged());
  EXPECT_EQ(f, VectorXd::Zero(3));
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.residual, 0.0);
  std::array<ContactRegimeInfo, 1> out;
  classifyContacts(p.G, p.c, uniformMu(p.c, p.mu), f, out);
  EXPECT_EQ(out[0].regime, ContactRegime::Separated);
}

// c_n > 0 but mu |c_t| > c_n: c is not in K*, so the foot still gets an impulse (the slide
// closed form above with c_n > 0) -- a property of the convex model, reported, not "fixed".
TEST(ConeQpExact, FastTangentialMotionWithPositiveNormalVelocityStillSlides) {
  ConeQpProblem p;
  p.G = Vector3d(0.9, 0.9, 0.4).asDiagonal();
  p.c = Vector3d(2.0, 0.0, 0.3);
  const double fn = (p.mu * 2.0 - 0.3) / (0.4 + p.mu * p.mu * 0.9);
  VectorXd f;
  ASSERT_TRUE(solveCold(p, f).converged());
  EXPECT_NEAR(f[2], fn, 1e-12);
  EXPECT_NEAR(f[0], -p.mu * fn, 1e-12);
  expectOptimal(p, f);
}

// ----------------------------------------------------------------------------- regimes

TEST(ConeQpRegimes, ManufacturedStickSlideSeparatedOnAQuadruped) {
  const MatrixXd G = testing::delassus(testing::standingRobot(4));
  std::mt19937 rng(21);
  for (ContactRegime regime : {ContactRegime::Stick, ContactRegime::Slide, ContactRegime::Separated}) {
    for (int k = 0; k < 20; ++k) {
      const Manufactured m = manufacture(G, 0.7, std::vector<ContactRegime>(4, regime), rng);
      VectorXd f;
      const ConeQpResult r = solveCold(m.problem, f);
      ASSERT_TRUE(r.converged()) << toString(r.status);
      expectOptimal(m.problem, f);
      EXPECT_LE((f - m.f).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, m.f.cwiseAbs().maxCoeff()));
      std::array<ContactRegimeInfo, 4> info;
      classifyContacts(m.problem.G, m.problem.c, uniformMu(m.problem.c, m.problem.mu), f, info);
      for (const ContactRegimeInfo& c : info) {
        EXPECT_EQ(c.regime, regime) << toString(c.regime) << " margin " << c.margin;
        EXPECT_GT(c.margin, 1e-3);
      }
    }
  }
}

// All 3^4 assignments of stick / slide / separated to the four feet.
TEST(ConeQpRegimes, EveryMixOfRegimesAcrossFourContacts) {
  const MatrixXd G = testing::delassus(testing::standingRobot(4));
  const std::array<ContactRegime, 3> kinds = {ContactRegime::Stick, ContactRegime::Slide,
                                              ContactRegime::Separated};
  std::mt19937 rng(22);
  for (double mu : {0.3, 0.7, 1.5}) {
    for (int code = 0; code < 81; ++code) {
      std::vector<ContactRegime> regimes(4);
      for (int i = 0, rest = code; i < 4; ++i, rest /= 3) regimes[i] = kinds[rest % 3];
      const Manufactured m = manufacture(G, mu, regimes, rng);
      VectorXd f;
      const ConeQpResult r = solveCold(m.problem, f);
      ASSERT_TRUE(r.converged()) << toString(r.status) << " code " << code;
      expectOptimal(m.problem, f);
      EXPECT_LE((f - m.f).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, m.f.cwiseAbs().maxCoeff()));
      std::array<ContactRegimeInfo, 4> info;
      classifyContacts(m.problem.G, m.problem.c, uniformMu(m.problem.c, mu), f, info);
      for (int i = 0; i < 4; ++i) EXPECT_EQ(info[i].regime, regimes[i]) << "contact " << i;
    }
  }
}

// Solutions on regime boundaries (no strict complementarity) are still found to full accuracy,
// and the classifier flags them.
TEST(ConeQpRegimes, DegenerateSolutionsOnRegimeBoundaries) {
  testing::expectDegenerateSolutionsFoundAndFlagged(FrictionModel::Relaxed, 23);
}

// ----------------------------------------------------------------------------- random problems

TEST(ConeQpRandom, RandomSpdTimesRandomC) {
  std::mt19937 rng(31);
  int solves = 0, usedInteriorPoint = 0;
  for (SpdKind kind : {SpdKind::WellConditioned, SpdKind::IllConditioned, SpdKind::ExtremeDiagonal}) {
    for (double mu : {0.05, 0.7, 2.0}) {
      for (int k = 0; k < 150; ++k) {
        ConeQpProblem p;
        const int nc = 1 + k % 8;
        p.mu = mu;
        p.G = testing::randomSpd(nc, kind, rng);
        p.c = testing::randomVector(3 * nc, 1.0, rng);
        VectorXd f;
        const ConeQpResult r = solveCold(p, f);
        ASSERT_TRUE(r.converged()) << toString(r.status) << " kind " << static_cast<int>(kind);
        EXPECT_EQ(r.residual, coneQpResidual(p.G, p.c, uniformMu(p.c, mu), f).max());
        expectOptimal(p, f);
        ++solves;
        usedInteriorPoint += r.iterations > 0 ? 1 : 0;
      }
    }
  }
  // Both paths (Newton alone, interior point + polish) must have been exercised.
  EXPECT_GT(usedInteriorPoint, 0);
  EXPECT_LT(usedInteriorPoint, solves);
}

TEST(ConeQpRandom, RealisticRobotsInEveryFootState) {
  std::mt19937 rng(32);
  for (int k = 0; k < 400; ++k) {
    const int nc = k % 2 == 0 ? 4 : 8;
    std::vector<FootState> states(nc);
    for (FootState& s : states) s = static_cast<FootState>(rng() % 4);
    const ConeQpProblem p = testing::contactProblem(testing::randomRobot(nc, rng), states, rng);
    VectorXd f;
    ASSERT_TRUE(solveCold(p, f).converged());
    expectOptimal(p, f);
  }
}

// The interior-point method alone (polish disabled) reaches 1e-6 on realistic problems. Its
// iterates are interior (a separated contact keeps f_i ~ gap / |y_i|, a sliding one is off both
// cone surfaces), so the natural-map measure, first order in the distance to the solution, stalls
// at 1e-9 .. 1e-7 in double precision where the complementarity is already 1e-10: the Newton
// polish does the rest.
TEST(ConeQpRandom, InteriorPointAloneConverges) {
  std::mt19937 rng(33);
  ConeQpOptions options;
  options.maxNewtonIterations = 0;
  options.tolerance = 1e-6;
  int maxIterations = 0;
  for (int k = 0; k < 200; ++k) {
    const int nc = 4;
    std::vector<FootState> states(nc);
    for (FootState& s : states) s = static_cast<FootState>(rng() % 4);
    const ConeQpProblem p = testing::contactProblem(testing::randomRobot(nc, rng), states, rng);
    VectorXd f;
    const ConeQpResult r = solveCold(p, f, options);
    ASSERT_TRUE(r.converged()) << toString(r.status);
    EXPECT_EQ(r.newtonIterations, 0);
    expectOptimal(p, f, 1e-6);
    maxIterations = std::max(maxIterations, r.iterations);
  }
  EXPECT_LE(maxIterations, 40);
}

// ----------------------------------------------------------------------------- warm start

TEST(ConeQpWarmStart, PreviousStepGuessConvergesFaster) {
  const testing::RobotSketch robot = testing::standingRobot(4);
  std::mt19937 rng(41);
  std::normal_distribution<double> noise(0.0, 0.01);
  ConeQpSolver solver(4);
  ConeQpOptions warm;
  warm.useInitialGuess = true;
  int coldWork = 0, warmWork = 0;
  const std::vector<FootState> states = {FootState::Slide, FootState::Stick, FootState::Stick,
                                         FootState::Air};
  for (int k = 0; k < 100; ++k) {
    const ConeQpProblem p = testing::contactProblem(robot, states, rng);
    ConeQpProblem next = p;  // the next time step: c moves by 1%
    for (Eigen::Index i = 0; i < next.c.size(); ++i) next.c[i] *= 1.0 + noise(rng);
    VectorXd f = VectorXd::Zero(12);
    ASSERT_TRUE(solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f).converged());
    VectorXd fCold = VectorXd::Zero(12);
    const ConeQpResult cold = solver.solve(next.G, next.c, uniformMu(next.c, next.mu), fCold);
    const ConeQpResult r = solver.solve(next.G, next.c, uniformMu(next.c, next.mu), f, warm);
    ASSERT_TRUE(cold.converged() && r.converged());
    expectOptimal(next, f);
    EXPECT_LE((f - fCold).cwiseAbs().maxCoeff(), 1e-8 * fCold.cwiseAbs().maxCoeff());
    coldWork += cold.iterations + cold.newtonIterations;
    warmWork += r.iterations + r.newtonIterations;
  }
  EXPECT_LT(warmWork, coldWork);
}

TEST(ConeQpWarmStart, ExactGuessReturnsAtOnceAndBadGuessesAreHarmless) {
  std::mt19937 rng(42);
  const ConeQpProblem p = testing::contactProblem(
      testing::standingRobot(4),
      std::vector<FootState>{FootState::Stick, FootState::Slide, FootState::Air, FootState::Stick},
      rng);
  ConeQpSolver solver(4);
  VectorXd f = VectorXd::Zero(12);
  ASSERT_TRUE(solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f).converged());
  const VectorXd solution = f;
  ConeQpOptions warm;
  warm.useInitialGuess = true;
  ConeQpResult r = solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, warm);
  ASSERT_TRUE(r.converged());
  EXPECT_EQ(r.iterations + r.newtonIterations, 0);
  EXPECT_LE((f - solution).cwiseAbs().maxCoeff(), 1e-15 * solution.cwiseAbs().maxCoeff());
  for (const VectorXd& guess : {VectorXd(VectorXd::Constant(12, 1e6)), VectorXd(-solution),
                                VectorXd(VectorXd::Constant(12, kNaN))}) {
    f = guess;
    r = solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, warm);
    ASSERT_TRUE(r.converged()) << toString(r.status);
    expectOptimal(p, f);
  }
}

// ----------------------------------------------------------------------------- robustness

TEST(ConeQpRobustness, HugeAndTinyScales) {
  std::mt19937 rng(51);
  const ConeQpProblem base = testing::contactProblem(
      testing::standingRobot(4),
      std::vector<FootState>{FootState::Stick, FootState::Slide, FootState::Air, FootState::Separating},
      rng);
  VectorXd f0;
  ASSERT_TRUE(solveCold(base, f0).converged());
  for (double a : {1e-8, 1e-3, 1.0, 1e3, 1e8}) {
    for (double b : {1e-12, 1e-4, 1.0, 1e4, 1e12}) {
      ConeQpProblem p = base;
      p.G *= a;
      p.c *= b;
      VectorXd f;
      const ConeQpResult r = solveCold(p, f);
      ASSERT_TRUE(r.converged()) << "a " << a << " b " << b << " " << toString(r.status);
      expectOptimal(p, f);
      // the solution scales as b / a
      EXPECT_LE((f * (a / b) - f0).cwiseAbs().maxCoeff(), 1e-8 * f0.cwiseAbs().maxCoeff());
    }
  }
}

TEST(ConeQpRobustness, ZeroCGivesZero) {
  ConeQpProblem p;
  std::mt19937 rng(52);
  p.G = testing::randomSpd(4, SpdKind::WellConditioned, rng);
  p.c = VectorXd::Zero(12);
  VectorXd f = VectorXd::Constant(12, 3.0);
  ConeQpSolver solver(4);
  const ConeQpResult r = solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f);
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(f, VectorXd::Zero(12));
  EXPECT_EQ(r.residual, 0.0);
}

TEST(ConeQpRobustness, SmallAndLargeFriction) {
  std::mt19937 rng(53);
  for (double mu : {0.05, 2.0}) {
    for (int k = 0; k < 100; ++k) {
      std::vector<FootState> states(4);
      for (FootState& s : states) s = static_cast<FootState>(rng() % 4);
      ContactOptions options;
      options.mu = mu;
      const ConeQpProblem p = testing::contactProblem(testing::randomRobot(4, rng), states, rng, options);
      VectorXd f;
      ASSERT_TRUE(solveCold(p, f).converged());
      expectOptimal(p, f);
    }
  }
}

TEST(ConeQpRobustness, NonFiniteInputReturnsZeroAndAStatus) {
  std::mt19937 rng(54);
  const ConeQpProblem p = testing::contactProblem(testing::standingRobot(4),
                                                  std::vector<FootState>(4, FootState::Stick), rng);
  ConeQpSolver solver(4);
  for (int which = 0; which < 4; ++which) {
    ConeQpProblem bad = p;
    if (which == 0) bad.G(4, 7) = kNaN;
    if (which == 1) bad.G(0, 0) = kInf;
    if (which == 2) bad.c[5] = kNaN;
    if (which == 3) bad.c[11] = -kInf;
    VectorXd f = VectorXd::Constant(12, 1.0);
    const ConeQpResult r = solver.solve(bad.G, bad.c, uniformMu(bad.c, bad.mu), f);
    EXPECT_EQ(r.status, ConeQpStatus::NonFiniteInput);
    EXPECT_FALSE(r.converged());
    EXPECT_EQ(f, VectorXd::Zero(12));
  }
}

TEST(ConeQpRobustness, InvalidInputReturnsZeroAndAStatus) {
  std::mt19937 rng(55);
  const ConeQpProblem p = testing::contactProblem(testing::standingRobot(4),
                                                  std::vector<FootState>(4, FootState::Stick), rng);
  ConeQpSolver solver(4);
  VectorXd f = VectorXd::Constant(12, 1.0);
  EXPECT_EQ(solver.solve(p.G, p.c, uniformMu(p.c, 0.0), f).status, ConeQpStatus::InvalidInput);
  EXPECT_EQ(f, VectorXd::Zero(12));
  EXPECT_EQ(solver.solve(p.G, p.c, uniformMu(p.c, kNaN), f).status, ConeQpStatus::InvalidInput);
  EXPECT_EQ(solver.solve(p.G.topLeftCorner(9, 9), p.c, uniformMu(p.c, p.mu), f).status, ConeQpStatus::InvalidInput);
  VectorXd wrong = VectorXd::Constant(9, 1.0);
  EXPECT_EQ(solver.solve(p.G, p.c, uniformMu(p.c, p.mu), wrong).status, ConeQpStatus::InvalidInput);
  EXPECT_EQ(wrong, VectorXd::Zero(9));
  ConeQpSolver small(3);  // too many contacts for its workspace
  EXPECT_EQ(small.solve(p.G, p.c, uniformMu(p.c, p.mu), f).status, ConeQpStatus::InvalidInput);
  ConeQpOptions bad;
  bad.tolerance = -1.0;
  EXPECT_EQ(solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, bad).status, ConeQpStatus::InvalidInput);
  VectorXd c10 = VectorXd::Ones(10);
  VectorXd f10(10);
  EXPECT_EQ(solver.solve(MatrixXd::Identity(10, 10), c10, uniformMu(c10, p.mu), f10).status,
            ConeQpStatus::InvalidInput);
  // No contacts at all: trivially solved.
  VectorXd none(0);
  EXPECT_TRUE(solver.solve(MatrixXd(0, 0), VectorXd(0), uniformMu(VectorXd(0), p.mu), none).converged());
}

// G that is not positive definite: whatever the status, f is finite and in the cone, and
// "converged" is only ever claimed with a residual that really is below the tolerance.
TEST(ConeQpRobustness, NotPositiveDefiniteNeverYieldsNaN) {
  std::mt19937 rng(56);
  ConeQpSolver solver(4);
  int failures = 0;
  for (int k = 0; k < 200; ++k) {
    MatrixXd G = testing::randomSpd(4, SpdKind::WellConditioned, rng);
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(G);
    VectorXd lambda = eig.eigenvalues();
    lambda[k % 12] = -(0.1 + 0.9 * (k % 5));  // one negative eigenvalue
    G = eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
    if (k % 7 == 0) G(2, 2) = -1.0;           // and a negative normal diagonal entry
    const VectorXd c = testing::randomVector(12, 1.0, rng);
    VectorXd f = VectorXd::Zero(12);
    const ConeQpResult r = solver.solve(G, c, uniformMu(c, 0.7), f);
    expectInCone(f, 0.7);
    EXPECT_EQ(r.residual, coneQpResidual(G, c, uniformMu(c, 0.7), f).max());
    if (r.converged()) {
      EXPECT_LE(r.residual, ConeQpOptions{}.tolerance);
    }
    failures += r.converged() ? 0 : 1;
  }
  EXPECT_GT(failures, 0);  // unbounded problems exist among these: they must be reported
}

TEST(ConeQpRobustness, IterationLimitReturnsTheBestIterateInTheCone) {
  std::mt19937 rng(57);
  ConeQpOptions options;
  options.maxIterations = 1;
  options.maxNewtonIterations = 0;
  int limited = 0;
  for (int k = 0; k < 50; ++k) {
    ConeQpProblem p;
    p.G = testing::randomSpd(6, SpdKind::IllConditioned, rng);
    p.c = testing::randomVector(18, 1.0, rng);
    VectorXd f;
    const ConeQpResult r = solveCold(p, f, options);
    expectInCone(f, p.mu);
    EXPECT_EQ(r.residual, coneQpResidual(p.G, p.c, uniformMu(p.c, p.mu), f).max());
    if (r.status == ConeQpStatus::MaxIterations) {
      ++limited;
      EXPECT_GT(r.residual, options.tolerance);
      EXPECT_LE(r.iterations, 1);
    }
  }
  EXPECT_GT(limited, 40);
}

// ----------------------------------------------------------------------------- allocation

TEST(ConeQpAllocation, SolveResidualAndClassifyDoNotAllocate) {
  std::mt19937 rng(61);
  const ConeQpProblem quad = testing::contactProblem(
      testing::standingRobot(4),
      std::vector<FootState>{FootState::Stick, FootState::Slide, FootState::Air, FootState::Stick}, rng);
  std::vector<FootState> eight(8);
  for (int i = 0; i < 8; ++i) eight[i] = static_cast<FootState>(i % 4);
  const ConeQpProblem oct = testing::contactProblem(testing::standingRobot(8), eight, rng);
  ConeQpProblem hard;  // needs the interior-point method
  hard.G = testing::randomSpd(8, SpdKind::IllConditioned, rng);
  hard.c = testing::randomVector(24, 1.0, rng);
  ConeQpSolver solver(8);
  VectorXd f4 = VectorXd::Zero(12), f8 = VectorXd::Zero(24), fh = VectorXd::Zero(24);
  VectorXd fi = VectorXd::Zero(24);
  ConeQpOptions warm, ipmOnly;
  warm.useInitialGuess = true;
  ipmOnly.maxNewtonIterations = 0;
  ipmOnly.tolerance = 1e-6;
  std::array<ContactRegimeInfo, 8> regimes;
  std::array<ConeQpResult, 6> results;
  const VectorXd mu4 = uniformMu(quad.c, quad.mu), mu8 = uniformMu(oct.c, oct.mu);
  const VectorXd muHard = uniformMu(hard.c, hard.mu), negative = uniformMu(quad.c, -1.0);
  testing::AllocationCounter counter;
  results[0] = solver.solve(quad.G, quad.c, mu4, f4);
  results[1] = solver.solve(quad.G, quad.c, mu4, f4, warm);
  results[2] = solver.solve(oct.G, oct.c, mu8, f8);
  results[3] = solver.solve(hard.G, hard.c, muHard, fh);
  results[4] = solver.solve(oct.G, oct.c, mu8, fi, ipmOnly);
  results[5] = solver.solve(quad.G, quad.c, negative, f4);  // an error path too
  const double r = coneQpResidual(oct.G, oct.c, mu8, f8).max();
  classifyContacts(oct.G, oct.c, mu8, f8, regimes);
  EXPECT_EQ(counter.count(), 0u);
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(results[k].converged()) << k;
  EXPECT_GT(results[3].iterations + results[4].iterations, 0);  // the interior point ran
  EXPECT_LE(r, kAccuracy);
}

// ----------------------------------------------------------------------------- fuzz

TEST(ConeQpFuzz, TenThousandRandomProblems) {
  std::mt19937 rng(71);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ConeQpSolver solver(8);
  int maxIterations = 0, maxNewton = 0, notConverged = 0;
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    const int nc = 1 + static_cast<int>(rng() % 8);
    ConeQpProblem p;
    const double mu = 0.05 + 1.95 * u(rng);
    if (k % 2 == 0) {
      std::vector<FootState> states(nc);
      for (FootState& s : states) s = static_cast<FootState>(rng() % 4);
      ContactOptions options;
      options.mu = mu;
      p = testing::contactProblem(testing::randomRobot(nc, rng), states, rng, options);
    } else {
      p.mu = mu;
      p.G = testing::randomSpd(nc, static_cast<SpdKind>(rng() % 3), rng);
      p.c = testing::randomVector(3 * nc, std::pow(10.0, 6.0 * u(rng) - 3.0), rng);
    }
    VectorXd f = VectorXd::Zero(3 * nc);
    const ConeQpResult r = solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f);
    ASSERT_TRUE(f.allFinite());
    for (int i = 0; i < nc; ++i) ASSERT_TRUE(insideCone(contactOf(f, i), p.mu));
    if (!r.converged()) ++notConverged;
    worst = std::max(worst, r.residual);
    maxIterations = std::max(maxIterations, r.iterations);
    maxNewton = std::max(maxNewton, r.newtonIterations);
  }
  EXPECT_EQ(notConverged, 0);
  EXPECT_LE(worst, ConeQpOptions{}.tolerance);
  std::cout << "fuzz: max interior-point iterations " << maxIterations
            << ", max Newton iterations " << maxNewton << ", worst residual " << worst << "\n";
  RecordProperty("max_interior_point_iterations", maxIterations);
  RecordProperty("max_newton_iterations", maxNewton);
}

}  // namespace
}  // namespace glissade
