#pragma once
// GoogleTest checks and manufactured solutions shared by the tests of the contact problem, for
// both friction models (contact/cone_qp.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "contact_problems.hpp"
#include "glissade/contact/cone_qp.hpp"
#include "glissade/contact/de_saxce.hpp"

namespace glissade::testing {

constexpr double kAccuracy = 1e-9;  // what every converged solve must meet (options: 1e-11)

inline Eigen::Vector3d contactOf(const Eigen::VectorXd& v, int i) { return v.segment<3>(3 * i); }

/// Every impulse passes the exact floating-point cone test, and nothing is NaN.
inline void expectInCone(const Eigen::VectorXd& f, double mu) {
  ASSERT_TRUE(f.allFinite()) << f.transpose();
  for (int i = 0; i < f.size() / 3; ++i) {
    const Eigen::Vector3d fi = contactOf(f, i);
    EXPECT_TRUE(std::sqrt(fi[0] * fi[0] + fi[1] * fi[1]) <= mu * fi[2]) << fi.transpose();
  }
}

/// Optimality at f, checked directly from the definitions (not through coneQpResidual): v in K*,
/// |f_i^T v_i| small, relative to the scales documented for the residual, where v = y (relaxed)
/// or v = y^ = y + mu |y_t| e_n (Coulomb: v in K* is y_n >= 0). Then the residual itself.
inline void expectOptimal(const ConeQpProblem& p, const Eigen::VectorXd& f, double tol = kAccuracy,
                          FrictionModel model = FrictionModel::Relaxed) {
  expectInCone(f, p.mu);
  const Eigen::VectorXd y = p.G * f + p.c;
  const double F = f.cwiseAbs().maxCoeff();
  const double V = std::max(p.c.cwiseAbs().maxCoeff(), (p.G.cwiseAbs() * f.cwiseAbs()).maxCoeff());
  for (int i = 0; i < p.contacts(); ++i) {
    const Eigen::Vector3d fi = contactOf(f, i);
    const Eigen::Vector3d vi = model == FrictionModel::Coulomb ? deSaxceVelocity(contactOf(y, i), p.mu)
                                                                : contactOf(y, i);
    // distance of v_i to K* is at most max(0, mu |v_t| - v_n), up to a factor
    EXPECT_LE(p.mu * std::hypot(vi[0], vi[1]) - vi[2], tol * V) << "v_" << i << " not in K*";
    EXPECT_LE(std::abs(fi.dot(vi)), tol * F * V) << "complementarity of contact " << i;
  }
  EXPECT_LE(coneQpResidual(p.G, p.c, uniformMu(p.c, p.mu), f, model).max(), tol);
}

struct Manufactured {
  ConeQpProblem problem;
  Eigen::VectorXd f, y;  // the known solution and contact velocity
};

/// A problem with a known solution: choose f_i, y_i satisfying the optimality conditions of
/// `model` in the requested regime, then c = y - G f. (Relaxed: the solution is unique since
/// G > 0. Coulomb: it is a solution; uniqueness is not guaranteed in general.)
///   Stick:     f_i strictly inside K (|f_t| <= mu f_n / 2), y_i = 0
///   Slide:     f_i = f_n (mu e, 1), y_i = g (-e, mu) (relaxed) or g (-e, 0) (Coulomb): f_i and
///              the (modified) velocity on the boundaries, opposed
///   Separated: f_i = 0; y_i strictly inside K* (mu |y_t| <= y_n / 2; relaxed) or any y_t with
///              y_n > 0 (Coulomb; |y_t| up to 2 y_n / mu, beyond K*)
///   Boundary:  f_i = 0 and y_i = 0, or f_i on the edge of K and y_i = 0, or f_i = 0 and the
///              (modified) velocity on the edge of K* (strict complementarity fails)
inline Manufactured manufacture(const Eigen::MatrixXd& G, double mu,
                                const std::vector<ContactRegime>& regimes, std::mt19937& rng,
                                FrictionModel model = FrictionModel::Relaxed) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto in = [&](double a, double b) { return a + (b - a) * u(rng); };
  const bool coulomb = model == FrictionModel::Coulomb;
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  const int nc = static_cast<int>(regimes.size());
  Manufactured m;
  m.f = Eigen::VectorXd::Zero(3 * nc);
  m.y = Eigen::VectorXd::Zero(3 * nc);
  for (int i = 0; i < nc; ++i) {
    const double angle = in(0.0, 6.283185307179586);
    const Eigen::Vector3d e(std::cos(angle), std::sin(angle), 0.0);
    switch (regimes[i]) {
      case ContactRegime::Stick: {
        const double fn = in(0.5, 2.0);
        m.f.segment<3>(3 * i) = fn * n + in(0.0, 0.5) * mu * fn * e;
        break;
      }
      case ContactRegime::Slide: {
        const double fn = in(0.5, 2.0), g = in(0.1, 1.0);
        m.f.segment<3>(3 * i) = fn * (mu * e + n);
        m.y.segment<3>(3 * i) = g * (-e + (coulomb ? 0.0 : mu) * n);
        break;
      }
      case ContactRegime::Separated: {
        const double yn = in(0.1, 1.0);
        m.y.segment<3>(3 * i) = yn * n + in(0.0, coulomb ? 2.0 : 0.5) * yn / mu * e;
        break;
      }
      case ContactRegime::Boundary: {  // degenerate: one of the three corners of the regimes
        const int corner = static_cast<int>(rng() % 3);
        if (corner == 1) m.f.segment<3>(3 * i) = in(0.5, 2.0) * (mu * e + n);
        if (corner == 2) m.y.segment<3>(3 * i) = in(0.1, 1.0) * (coulomb ? e : Eigen::Vector3d(e / mu + n));
        break;  // corner 0: f_i = 0 and y_i = 0
      }
    }
  }
  m.problem.G = G;
  m.problem.mu = mu;
  m.problem.c = m.y - G * m.f;
  return m;
}

inline ConeQpResult solveCold(const ConeQpProblem& p, Eigen::VectorXd& f,
                              const ConeQpOptions& options = {},
                              FrictionModel model = FrictionModel::Relaxed) {
  ConeQpSolver solver(std::max(1, p.contacts()));
  f = Eigen::VectorXd::Zero(p.c.size());
  return solver.solve(p.G, p.c, uniformMu(p.c, p.mu), f, options, model);
}

/// Solutions on regime boundaries (no strict complementarity) under `model`: 200 manufactured
/// problems on the standing quadruped's Delassus matrix, each with at least one contact on a
/// boundary, are solved to full accuracy from a cold start and every contact is classified as
/// manufactured (Boundary included).
inline void expectDegenerateSolutionsFoundAndFlagged(FrictionModel model, unsigned seed) {
  const Eigen::MatrixXd G = delassus(standingRobot(4));
  std::mt19937 rng(seed);
  const std::array<ContactRegime, 4> kinds = {ContactRegime::Stick, ContactRegime::Slide,
                                              ContactRegime::Separated, ContactRegime::Boundary};
  for (int k = 0; k < 200; ++k) {
    std::vector<ContactRegime> regimes(4);
    for (ContactRegime& r : regimes) r = kinds[rng() % 4];
    regimes[k % 4] = ContactRegime::Boundary;
    const Manufactured m = manufacture(G, 0.7, regimes, rng, model);
    Eigen::VectorXd f;
    const ConeQpResult r = solveCold(m.problem, f, {}, model);
    ASSERT_TRUE(r.converged()) << toString(r.status);
    expectOptimal(m.problem, f, kAccuracy, model);
    EXPECT_LE((f - m.f).cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, m.f.cwiseAbs().maxCoeff()));
    std::array<ContactRegimeInfo, 4> info;
    classifyContacts(m.problem.G, m.problem.c, uniformMu(m.problem.c, m.problem.mu), f, info, 1e-6, model);
    for (int i = 0; i < 4; ++i)
      EXPECT_EQ(info[i].regime, regimes[i]) << "contact " << i << " margin " << info[i].margin;
  }
}

}  // namespace glissade::testing
